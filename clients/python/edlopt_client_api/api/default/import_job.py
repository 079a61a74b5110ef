from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.bundle import Bundle
from ...models.error import Error
from ...models.imported import Imported
from typing import cast



def _get_kwargs(
    *,
    body: Bundle,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/jobs/import",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Error | Imported | None:
    if response.status_code == 201:
        response_201 = Imported.from_dict(response.json())



        return response_201

    if response.status_code == 401:
        response_401 = Error.from_dict(response.json())



        return response_401

    if response.status_code == 403:
        response_403 = Error.from_dict(response.json())



        return response_403

    if response.status_code == 408:
        response_408 = Error.from_dict(response.json())



        return response_408

    if response.status_code == 413:
        response_413 = Error.from_dict(response.json())



        return response_413

    if response.status_code == 415:
        response_415 = Error.from_dict(response.json())



        return response_415

    if response.status_code == 422:
        response_422 = Error.from_dict(response.json())



        return response_422

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Error | Imported]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: Bundle,

) -> Response[Error | Imported]:
    """ Import a bundle as a finished job owned by the importer (editor).

     The server checks the form of every field (typed `source` and
    times, the design in range, trajectory columns of one length with
    times running backward from landing, at most 5001 iterations
    numbered within the case's budget), re-flies the result's design
    and `control_grid` on its case, and compares every re-derived value
    (design, masses, entry miss, peaks, penalty and cost, solver echo,
    bound reports, each trajectory column node by node) with the stated
    one; the stated status must hold what it claims (converged: the
    case's path bounds met; converged or stalled: the entry state met).
    Any refusal is a 422 naming the first field that is malformed or
    disagrees, e.g. `result.mass_kg.total`, `result.max_q_pa`,
    `result.trajectory.y_m`, `case.constraints.q_max_pa`,
    `result.status`, `source.server`, `created_at`, `iterations`, with
    both values in the message; nothing is stored. Tolerances and
    limits: docs/service.md "Sharing". The imported job keeps `source`;
    its tags and note come along.

    Args:
        body (Bundle):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | Imported]
     """


    kwargs = _get_kwargs(
        body=body,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient | Client,
    body: Bundle,

) -> Error | Imported | None:
    """ Import a bundle as a finished job owned by the importer (editor).

     The server checks the form of every field (typed `source` and
    times, the design in range, trajectory columns of one length with
    times running backward from landing, at most 5001 iterations
    numbered within the case's budget), re-flies the result's design
    and `control_grid` on its case, and compares every re-derived value
    (design, masses, entry miss, peaks, penalty and cost, solver echo,
    bound reports, each trajectory column node by node) with the stated
    one; the stated status must hold what it claims (converged: the
    case's path bounds met; converged or stalled: the entry state met).
    Any refusal is a 422 naming the first field that is malformed or
    disagrees, e.g. `result.mass_kg.total`, `result.max_q_pa`,
    `result.trajectory.y_m`, `case.constraints.q_max_pa`,
    `result.status`, `source.server`, `created_at`, `iterations`, with
    both values in the message; nothing is stored. Tolerances and
    limits: docs/service.md "Sharing". The imported job keeps `source`;
    its tags and note come along.

    Args:
        body (Bundle):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | Imported
     """


    return sync_detailed(
        client=client,
body=body,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: Bundle,

) -> Response[Error | Imported]:
    """ Import a bundle as a finished job owned by the importer (editor).

     The server checks the form of every field (typed `source` and
    times, the design in range, trajectory columns of one length with
    times running backward from landing, at most 5001 iterations
    numbered within the case's budget), re-flies the result's design
    and `control_grid` on its case, and compares every re-derived value
    (design, masses, entry miss, peaks, penalty and cost, solver echo,
    bound reports, each trajectory column node by node) with the stated
    one; the stated status must hold what it claims (converged: the
    case's path bounds met; converged or stalled: the entry state met).
    Any refusal is a 422 naming the first field that is malformed or
    disagrees, e.g. `result.mass_kg.total`, `result.max_q_pa`,
    `result.trajectory.y_m`, `case.constraints.q_max_pa`,
    `result.status`, `source.server`, `created_at`, `iterations`, with
    both values in the message; nothing is stored. Tolerances and
    limits: docs/service.md "Sharing". The imported job keeps `source`;
    its tags and note come along.

    Args:
        body (Bundle):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | Imported]
     """


    kwargs = _get_kwargs(
        body=body,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: Bundle,

) -> Error | Imported | None:
    """ Import a bundle as a finished job owned by the importer (editor).

     The server checks the form of every field (typed `source` and
    times, the design in range, trajectory columns of one length with
    times running backward from landing, at most 5001 iterations
    numbered within the case's budget), re-flies the result's design
    and `control_grid` on its case, and compares every re-derived value
    (design, masses, entry miss, peaks, penalty and cost, solver echo,
    bound reports, each trajectory column node by node) with the stated
    one; the stated status must hold what it claims (converged: the
    case's path bounds met; converged or stalled: the entry state met).
    Any refusal is a 422 naming the first field that is malformed or
    disagrees, e.g. `result.mass_kg.total`, `result.max_q_pa`,
    `result.trajectory.y_m`, `case.constraints.q_max_pa`,
    `result.status`, `source.server`, `created_at`, `iterations`, with
    both values in the message; nothing is stored. Tolerances and
    limits: docs/service.md "Sharing". The imported job keeps `source`;
    its tags and note come along.

    Args:
        body (Bundle):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | Imported
     """


    return (await asyncio_detailed(
        client=client,
body=body,

    )).parsed
