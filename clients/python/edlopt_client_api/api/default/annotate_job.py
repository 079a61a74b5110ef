from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.annotation_patch import AnnotationPatch
from ...models.annotations import Annotations
from ...models.error import Error
from ...models.version_conflict_error import VersionConflictError
from typing import cast
from uuid import UUID



def _get_kwargs(
    id: UUID,
    *,
    body: AnnotationPatch,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    

    _kwargs: dict[str, Any] = {
        "method": "patch",
        "url": "/v1/jobs/{id}".format(id=quote(str(id), safe=""),),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Annotations | Error | VersionConflictError | None:
    if response.status_code == 200:
        response_200 = Annotations.from_dict(response.json())



        return response_200

    if response.status_code == 401:
        response_401 = Error.from_dict(response.json())



        return response_401

    if response.status_code == 403:
        response_403 = Error.from_dict(response.json())



        return response_403

    if response.status_code == 404:
        response_404 = Error.from_dict(response.json())



        return response_404

    if response.status_code == 408:
        response_408 = Error.from_dict(response.json())



        return response_408

    if response.status_code == 409:
        response_409 = VersionConflictError.from_dict(response.json())



        return response_409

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Annotations | Error | VersionConflictError]:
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
    body: AnnotationPatch,

) -> Response[Annotations | Error | VersionConflictError]:
    """ Change the job's tags and/or note (owner or admin).

     `version` is the `annotation_version` the change is based on; if the
    annotations changed since, the change is refused with 409 and the
    current annotations, so two people editing never overwrite each
    other silently. Each change increments `annotation_version` and is
    recorded (actor) in the history.

    Args:
        id (UUID):
        body (AnnotationPatch):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Annotations | Error | VersionConflictError]
     """


    kwargs = _get_kwargs(
        id=id,
body=body,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,
    body: AnnotationPatch,

) -> Annotations | Error | VersionConflictError | None:
    """ Change the job's tags and/or note (owner or admin).

     `version` is the `annotation_version` the change is based on; if the
    annotations changed since, the change is refused with 409 and the
    current annotations, so two people editing never overwrite each
    other silently. Each change increments `annotation_version` and is
    recorded (actor) in the history.

    Args:
        id (UUID):
        body (AnnotationPatch):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Annotations | Error | VersionConflictError
     """


    return sync_detailed(
        id=id,
client=client,
body=body,

    ).parsed

async def asyncio_detailed(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,
    body: AnnotationPatch,

) -> Response[Annotations | Error | VersionConflictError]:
    """ Change the job's tags and/or note (owner or admin).

     `version` is the `annotation_version` the change is based on; if the
    annotations changed since, the change is refused with 409 and the
    current annotations, so two people editing never overwrite each
    other silently. Each change increments `annotation_version` and is
    recorded (actor) in the history.

    Args:
        id (UUID):
        body (AnnotationPatch):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Annotations | Error | VersionConflictError]
     """


    kwargs = _get_kwargs(
        id=id,
body=body,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,
    body: AnnotationPatch,

) -> Annotations | Error | VersionConflictError | None:
    """ Change the job's tags and/or note (owner or admin).

     `version` is the `annotation_version` the change is based on; if the
    annotations changed since, the change is refused with 409 and the
    current annotations, so two people editing never overwrite each
    other silently. Each change increments `annotation_version` and is
    recorded (actor) in the history.

    Args:
        id (UUID):
        body (AnnotationPatch):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Annotations | Error | VersionConflictError
     """


    return (await asyncio_detailed(
        id=id,
client=client,
body=body,

    )).parsed
