from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error import Error
from ...models.study_list import StudyList
from ...models.study_status import StudyStatus
from ...types import UNSET, Unset
from typing import cast
from typing import Literal, cast



def _get_kwargs(
    *,
    status: Literal[''] | StudyStatus | Unset = UNSET,
    owner: str | Unset = UNSET,
    tag: list[str] | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    json_status: Literal[''] | str | Unset
    if isinstance(status, Unset):
        json_status = UNSET
    elif isinstance(status, StudyStatus):
        json_status = status.value
    else:
        json_status = status
    params["status"] = json_status

    params["owner"] = owner

    json_tag: list[str] | Unset = UNSET
    if not isinstance(tag, Unset):
        json_tag = tag


    params["tag"] = json_tag

    params["limit"] = limit

    params["offset"] = offset


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/studies",
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Error | StudyList | None:
    if response.status_code == 200:
        response_200 = StudyList.from_dict(response.json())



        return response_200

    if response.status_code == 400:
        response_400 = Error.from_dict(response.json())



        return response_400

    if response.status_code == 401:
        response_401 = Error.from_dict(response.json())



        return response_401

    if response.status_code == 422:
        response_422 = Error.from_dict(response.json())



        return response_422

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Error | StudyList]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    status: Literal[''] | StudyStatus | Unset = UNSET,
    owner: str | Unset = UNSET,
    tag: list[str] | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,

) -> Response[Error | StudyList]:
    """ List studies, newest first.

    Args:
        status (Literal[''] | StudyStatus | Unset):
        owner (str | Unset):
        tag (list[str] | Unset):
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | StudyList]
     """


    kwargs = _get_kwargs(
        status=status,
owner=owner,
tag=tag,
limit=limit,
offset=offset,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient | Client,
    status: Literal[''] | StudyStatus | Unset = UNSET,
    owner: str | Unset = UNSET,
    tag: list[str] | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,

) -> Error | StudyList | None:
    """ List studies, newest first.

    Args:
        status (Literal[''] | StudyStatus | Unset):
        owner (str | Unset):
        tag (list[str] | Unset):
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | StudyList
     """


    return sync_detailed(
        client=client,
status=status,
owner=owner,
tag=tag,
limit=limit,
offset=offset,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    status: Literal[''] | StudyStatus | Unset = UNSET,
    owner: str | Unset = UNSET,
    tag: list[str] | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,

) -> Response[Error | StudyList]:
    """ List studies, newest first.

    Args:
        status (Literal[''] | StudyStatus | Unset):
        owner (str | Unset):
        tag (list[str] | Unset):
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | StudyList]
     """


    kwargs = _get_kwargs(
        status=status,
owner=owner,
tag=tag,
limit=limit,
offset=offset,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    status: Literal[''] | StudyStatus | Unset = UNSET,
    owner: str | Unset = UNSET,
    tag: list[str] | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,

) -> Error | StudyList | None:
    """ List studies, newest first.

    Args:
        status (Literal[''] | StudyStatus | Unset):
        owner (str | Unset):
        tag (list[str] | Unset):
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | StudyList
     """


    return (await asyncio_detailed(
        client=client,
status=status,
owner=owner,
tag=tag,
limit=limit,
offset=offset,

    )).parsed
