from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error import Error
from ...models.stream_job_events_response_503 import StreamJobEventsResponse503
from ...types import UNSET, Unset
from typing import cast
from uuid import UUID



def _get_kwargs(
    id: UUID,
    *,
    last_event_id: int | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(last_event_id, Unset):
        headers["Last-Event-ID"] = str(last_event_id)




    

    

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/jobs/{id}/events".format(id=quote(str(id), safe=""),),
    }


    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Any | Error | StreamJobEventsResponse503 | None:
    if response.status_code == 200:
        response_200 = cast(Any, None)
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

    if response.status_code == 503:
        response_503 = StreamJobEventsResponse503.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Any | Error | StreamJobEventsResponse503]:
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
    last_event_id: int | Unset = UNSET,

) -> Response[Any | Error | StreamJobEventsResponse503]:
    """ Server-sent events of a job.

     Events (each with a monotone `id`):
    - `status`, data `{"status": ...}`: on connect (the current status) and on each transition;
    - `progress`, data a `ProgressEvent`: coalesced to at most ~10 per second, the latest wins; its
    `stage` says whether a pre-solve or the case itself is iterating;
    - `done`, data `{"status", "result_summary"}`: the job is over; the stream ends.
    A client connecting after the end gets `done` at once. Reconnecting with
    `Last-Event-ID` replays every stored event after that id (every stored
    iteration, then live). Keep-alive comments are sent every 15 s by default.

    Args:
        id (UUID):
        last_event_id (int | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Error | StreamJobEventsResponse503]
     """


    kwargs = _get_kwargs(
        id=id,
last_event_id=last_event_id,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,
    last_event_id: int | Unset = UNSET,

) -> Any | Error | StreamJobEventsResponse503 | None:
    """ Server-sent events of a job.

     Events (each with a monotone `id`):
    - `status`, data `{"status": ...}`: on connect (the current status) and on each transition;
    - `progress`, data a `ProgressEvent`: coalesced to at most ~10 per second, the latest wins; its
    `stage` says whether a pre-solve or the case itself is iterating;
    - `done`, data `{"status", "result_summary"}`: the job is over; the stream ends.
    A client connecting after the end gets `done` at once. Reconnecting with
    `Last-Event-ID` replays every stored event after that id (every stored
    iteration, then live). Keep-alive comments are sent every 15 s by default.

    Args:
        id (UUID):
        last_event_id (int | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Error | StreamJobEventsResponse503
     """


    return sync_detailed(
        id=id,
client=client,
last_event_id=last_event_id,

    ).parsed

async def asyncio_detailed(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,
    last_event_id: int | Unset = UNSET,

) -> Response[Any | Error | StreamJobEventsResponse503]:
    """ Server-sent events of a job.

     Events (each with a monotone `id`):
    - `status`, data `{"status": ...}`: on connect (the current status) and on each transition;
    - `progress`, data a `ProgressEvent`: coalesced to at most ~10 per second, the latest wins; its
    `stage` says whether a pre-solve or the case itself is iterating;
    - `done`, data `{"status", "result_summary"}`: the job is over; the stream ends.
    A client connecting after the end gets `done` at once. Reconnecting with
    `Last-Event-ID` replays every stored event after that id (every stored
    iteration, then live). Keep-alive comments are sent every 15 s by default.

    Args:
        id (UUID):
        last_event_id (int | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Error | StreamJobEventsResponse503]
     """


    kwargs = _get_kwargs(
        id=id,
last_event_id=last_event_id,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,
    last_event_id: int | Unset = UNSET,

) -> Any | Error | StreamJobEventsResponse503 | None:
    """ Server-sent events of a job.

     Events (each with a monotone `id`):
    - `status`, data `{"status": ...}`: on connect (the current status) and on each transition;
    - `progress`, data a `ProgressEvent`: coalesced to at most ~10 per second, the latest wins; its
    `stage` says whether a pre-solve or the case itself is iterating;
    - `done`, data `{"status", "result_summary"}`: the job is over; the stream ends.
    A client connecting after the end gets `done` at once. Reconnecting with
    `Last-Event-ID` replays every stored event after that id (every stored
    iteration, then live). Keep-alive comments are sent every 15 s by default.

    Args:
        id (UUID):
        last_event_id (int | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Error | StreamJobEventsResponse503
     """


    return (await asyncio_detailed(
        id=id,
client=client,
last_event_id=last_event_id,

    )).parsed
