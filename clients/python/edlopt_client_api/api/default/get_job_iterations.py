from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error import Error
from ...models.get_job_iterations_format import GetJobIterationsFormat
from ...models.get_job_iterations_response_503 import GetJobIterationsResponse503
from ...models.iteration_page import IterationPage
from ...types import UNSET, Unset
from typing import cast
from uuid import UUID



def _get_kwargs(
    id: UUID,
    *,
    after: int | Unset = UNSET,
    limit: int | Unset = 1000,
    format_: GetJobIterationsFormat | Unset = GetJobIterationsFormat.JSON,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    params["after"] = after

    params["limit"] = limit

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/jobs/{id}/iterations".format(id=quote(str(id), safe=""),),
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Error | GetJobIterationsResponse503 | IterationPage | None:
    if response.status_code == 200:
        response_200 = IterationPage.from_dict(response.json())



        return response_200

    if response.status_code == 400:
        response_400 = Error.from_dict(response.json())



        return response_400

    if response.status_code == 401:
        response_401 = Error.from_dict(response.json())



        return response_401

    if response.status_code == 404:
        response_404 = Error.from_dict(response.json())



        return response_404

    if response.status_code == 422:
        response_422 = Error.from_dict(response.json())



        return response_422

    if response.status_code == 503:
        response_503 = GetJobIterationsResponse503.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Error | GetJobIterationsResponse503 | IterationPage]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,
    after: int | Unset = UNSET,
    limit: int | Unset = 1000,
    format_: GetJobIterationsFormat | Unset = GetJobIterationsFormat.JSON,

) -> Response[Error | GetJobIterationsResponse503 | IterationPage]:
    """ Stored iteration history, paged by iteration number.

     Iteration numbers are the order key: one row sequence over the job,
    its pre-solve stages first (each row's `stage`, with its own count
    `stage_iteration`), then the case's own iterations (`stage: main`).
    A job re-run after a restart continues numbering after its last
    stored iteration. The CSV adds the columns `stage` and
    `stage_iteration` after `phase`.

    Args:
        id (UUID):
        after (int | Unset):
        limit (int | Unset):  Default: 1000.
        format_ (GetJobIterationsFormat | Unset):  Default: GetJobIterationsFormat.JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | GetJobIterationsResponse503 | IterationPage]
     """


    kwargs = _get_kwargs(
        id=id,
after=after,
limit=limit,
format_=format_,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,
    after: int | Unset = UNSET,
    limit: int | Unset = 1000,
    format_: GetJobIterationsFormat | Unset = GetJobIterationsFormat.JSON,

) -> Error | GetJobIterationsResponse503 | IterationPage | None:
    """ Stored iteration history, paged by iteration number.

     Iteration numbers are the order key: one row sequence over the job,
    its pre-solve stages first (each row's `stage`, with its own count
    `stage_iteration`), then the case's own iterations (`stage: main`).
    A job re-run after a restart continues numbering after its last
    stored iteration. The CSV adds the columns `stage` and
    `stage_iteration` after `phase`.

    Args:
        id (UUID):
        after (int | Unset):
        limit (int | Unset):  Default: 1000.
        format_ (GetJobIterationsFormat | Unset):  Default: GetJobIterationsFormat.JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | GetJobIterationsResponse503 | IterationPage
     """


    return sync_detailed(
        id=id,
client=client,
after=after,
limit=limit,
format_=format_,

    ).parsed

async def asyncio_detailed(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,
    after: int | Unset = UNSET,
    limit: int | Unset = 1000,
    format_: GetJobIterationsFormat | Unset = GetJobIterationsFormat.JSON,

) -> Response[Error | GetJobIterationsResponse503 | IterationPage]:
    """ Stored iteration history, paged by iteration number.

     Iteration numbers are the order key: one row sequence over the job,
    its pre-solve stages first (each row's `stage`, with its own count
    `stage_iteration`), then the case's own iterations (`stage: main`).
    A job re-run after a restart continues numbering after its last
    stored iteration. The CSV adds the columns `stage` and
    `stage_iteration` after `phase`.

    Args:
        id (UUID):
        after (int | Unset):
        limit (int | Unset):  Default: 1000.
        format_ (GetJobIterationsFormat | Unset):  Default: GetJobIterationsFormat.JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | GetJobIterationsResponse503 | IterationPage]
     """


    kwargs = _get_kwargs(
        id=id,
after=after,
limit=limit,
format_=format_,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,
    after: int | Unset = UNSET,
    limit: int | Unset = 1000,
    format_: GetJobIterationsFormat | Unset = GetJobIterationsFormat.JSON,

) -> Error | GetJobIterationsResponse503 | IterationPage | None:
    """ Stored iteration history, paged by iteration number.

     Iteration numbers are the order key: one row sequence over the job,
    its pre-solve stages first (each row's `stage`, with its own count
    `stage_iteration`), then the case's own iterations (`stage: main`).
    A job re-run after a restart continues numbering after its last
    stored iteration. The CSV adds the columns `stage` and
    `stage_iteration` after `phase`.

    Args:
        id (UUID):
        after (int | Unset):
        limit (int | Unset):  Default: 1000.
        format_ (GetJobIterationsFormat | Unset):  Default: GetJobIterationsFormat.JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | GetJobIterationsResponse503 | IterationPage
     """


    return (await asyncio_detailed(
        id=id,
client=client,
after=after,
limit=limit,
format_=format_,

    )).parsed
