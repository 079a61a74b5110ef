from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.entry_result import EntryResult
from ...models.error import Error
from ...models.get_job_result_response_503 import GetJobResultResponse503
from ...models.solve_result import SolveResult
from ...models.status_error import StatusError
from typing import cast
from uuid import UUID



def _get_kwargs(
    id: UUID,

) -> dict[str, Any]:
    

    

    

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/jobs/{id}/result".format(id=quote(str(id), safe=""),),
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> EntryResult | SolveResult | Error | GetJobResultResponse503 | StatusError | None:
    if response.status_code == 200:
        def _parse_response_200(data: object) -> EntryResult | SolveResult:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_any_result_type_0 = SolveResult.from_dict(data)



                return componentsschemas_any_result_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_any_result_type_1 = EntryResult.from_dict(data)



            return componentsschemas_any_result_type_1

        response_200 = _parse_response_200(response.json())

        return response_200

    if response.status_code == 401:
        response_401 = Error.from_dict(response.json())



        return response_401

    if response.status_code == 404:
        response_404 = Error.from_dict(response.json())



        return response_404

    if response.status_code == 409:
        response_409 = StatusError.from_dict(response.json())



        return response_409

    if response.status_code == 503:
        response_503 = GetJobResultResponse503.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[EntryResult | SolveResult | Error | GetJobResultResponse503 | StatusError]:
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

) -> Response[EntryResult | SolveResult | Error | GetJobResultResponse503 | StatusError]:
    """ The full result (docs/cases.md), trajectory included.

    Args:
        id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[EntryResult | SolveResult | Error | GetJobResultResponse503 | StatusError]
     """


    kwargs = _get_kwargs(
        id=id,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,

) -> EntryResult | SolveResult | Error | GetJobResultResponse503 | StatusError | None:
    """ The full result (docs/cases.md), trajectory included.

    Args:
        id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        EntryResult | SolveResult | Error | GetJobResultResponse503 | StatusError
     """


    return sync_detailed(
        id=id,
client=client,

    ).parsed

async def asyncio_detailed(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,

) -> Response[EntryResult | SolveResult | Error | GetJobResultResponse503 | StatusError]:
    """ The full result (docs/cases.md), trajectory included.

    Args:
        id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[EntryResult | SolveResult | Error | GetJobResultResponse503 | StatusError]
     """


    kwargs = _get_kwargs(
        id=id,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,

) -> EntryResult | SolveResult | Error | GetJobResultResponse503 | StatusError | None:
    """ The full result (docs/cases.md), trajectory included.

    Args:
        id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        EntryResult | SolveResult | Error | GetJobResultResponse503 | StatusError
     """


    return (await asyncio_detailed(
        id=id,
client=client,

    )).parsed
