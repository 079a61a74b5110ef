from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.cancel_job_response_202 import CancelJobResponse202
from ...models.cancel_job_response_503 import CancelJobResponse503
from ...models.error import Error
from ...models.status_error import StatusError
from typing import cast
from uuid import UUID



def _get_kwargs(
    id: UUID,

) -> dict[str, Any]:
    

    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/jobs/{id}/cancel".format(id=quote(str(id), safe=""),),
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> CancelJobResponse202 | CancelJobResponse503 | Error | StatusError | None:
    if response.status_code == 202:
        response_202 = CancelJobResponse202.from_dict(response.json())



        return response_202

    if response.status_code == 401:
        response_401 = Error.from_dict(response.json())



        return response_401

    if response.status_code == 403:
        response_403 = Error.from_dict(response.json())



        return response_403

    if response.status_code == 404:
        response_404 = Error.from_dict(response.json())



        return response_404

    if response.status_code == 409:
        response_409 = StatusError.from_dict(response.json())



        return response_409

    if response.status_code == 415:
        response_415 = Error.from_dict(response.json())



        return response_415

    if response.status_code == 503:
        response_503 = CancelJobResponse503.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[CancelJobResponse202 | CancelJobResponse503 | Error | StatusError]:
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

) -> Response[CancelJobResponse202 | CancelJobResponse503 | Error | StatusError]:
    """ Cancel a job cooperatively.

     A queued job is cancelled at once. A running job is asked to stop: its
    solver stops at the next iteration and the job ends `cancelled`, its
    history and its result so far kept — also when another node runs it
    (PostgreSQL, docs/scale.md), which is asked through the database; if
    that node is gone, the job ends `cancelled` without a result once its
    lease expires. The response shows the job at the time of the request.

    Args:
        id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CancelJobResponse202 | CancelJobResponse503 | Error | StatusError]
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

) -> CancelJobResponse202 | CancelJobResponse503 | Error | StatusError | None:
    """ Cancel a job cooperatively.

     A queued job is cancelled at once. A running job is asked to stop: its
    solver stops at the next iteration and the job ends `cancelled`, its
    history and its result so far kept — also when another node runs it
    (PostgreSQL, docs/scale.md), which is asked through the database; if
    that node is gone, the job ends `cancelled` without a result once its
    lease expires. The response shows the job at the time of the request.

    Args:
        id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CancelJobResponse202 | CancelJobResponse503 | Error | StatusError
     """


    return sync_detailed(
        id=id,
client=client,

    ).parsed

async def asyncio_detailed(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,

) -> Response[CancelJobResponse202 | CancelJobResponse503 | Error | StatusError]:
    """ Cancel a job cooperatively.

     A queued job is cancelled at once. A running job is asked to stop: its
    solver stops at the next iteration and the job ends `cancelled`, its
    history and its result so far kept — also when another node runs it
    (PostgreSQL, docs/scale.md), which is asked through the database; if
    that node is gone, the job ends `cancelled` without a result once its
    lease expires. The response shows the job at the time of the request.

    Args:
        id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CancelJobResponse202 | CancelJobResponse503 | Error | StatusError]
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

) -> CancelJobResponse202 | CancelJobResponse503 | Error | StatusError | None:
    """ Cancel a job cooperatively.

     A queued job is cancelled at once. A running job is asked to stop: its
    solver stops at the next iteration and the job ends `cancelled`, its
    history and its result so far kept — also when another node runs it
    (PostgreSQL, docs/scale.md), which is asked through the database; if
    that node is gone, the job ends `cancelled` without a result once its
    lease expires. The response shows the job at the time of the request.

    Args:
        id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CancelJobResponse202 | CancelJobResponse503 | Error | StatusError
     """


    return (await asyncio_detailed(
        id=id,
client=client,

    )).parsed
