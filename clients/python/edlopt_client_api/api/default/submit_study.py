from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error import Error
from ...models.invalid_study_error import InvalidStudyError
from ...models.study_detail import StudyDetail
from ...models.study_request import StudyRequest
from ...models.submit_study_response_429 import SubmitStudyResponse429
from ...models.submit_study_response_503 import SubmitStudyResponse503
from typing import cast



def _get_kwargs(
    *,
    body: StudyRequest,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/studies",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Error | InvalidStudyError | StudyDetail | SubmitStudyResponse429 | SubmitStudyResponse503 | None:
    if response.status_code == 201:
        response_201 = StudyDetail.from_dict(response.json())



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
        response_422 = InvalidStudyError.from_dict(response.json())



        return response_422

    if response.status_code == 429:
        response_429 = SubmitStudyResponse429.from_dict(response.json())



        return response_429

    if response.status_code == 503:
        response_503 = SubmitStudyResponse503.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Error | InvalidStudyError | StudyDetail | SubmitStudyResponse429 | SubmitStudyResponse503]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: StudyRequest,

) -> Response[Error | InvalidStudyError | StudyDetail | SubmitStudyResponse429 | SubmitStudyResponse503]:
    """ Submit a study (docs/studies.md) - a grid sweep or a threshold search; its points run as child jobs.

     Validated before anything is queued: an unknown or non-numeric path, a
    non-numeric value, an empty `values`, more than 1000 points, or a point
    whose case fails validation is refused with 422 naming the field
    (`sweep.parameters[0].path`, `sweep.parameters[1].values[3]`, ...).

    Admitted whole or not at all (docs/studies.md, "Admission"): the
    points it queues at once (every point of a parallel grid; one for a
    chained grid or a threshold search) count against `--max-queued-jobs`
    and the owner's `--max-queued-per-owner` like jobs. If they do not
    fit now: 429 with `Retry-After`, nothing stored. More points at once
    than a bound itself: 422 on field `sweep`. Later points of a chained
    grid or a threshold search wait for room when they come due.

    Args:
        body (StudyRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | InvalidStudyError | StudyDetail | SubmitStudyResponse429 | SubmitStudyResponse503]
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
    body: StudyRequest,

) -> Error | InvalidStudyError | StudyDetail | SubmitStudyResponse429 | SubmitStudyResponse503 | None:
    """ Submit a study (docs/studies.md) - a grid sweep or a threshold search; its points run as child jobs.

     Validated before anything is queued: an unknown or non-numeric path, a
    non-numeric value, an empty `values`, more than 1000 points, or a point
    whose case fails validation is refused with 422 naming the field
    (`sweep.parameters[0].path`, `sweep.parameters[1].values[3]`, ...).

    Admitted whole or not at all (docs/studies.md, "Admission"): the
    points it queues at once (every point of a parallel grid; one for a
    chained grid or a threshold search) count against `--max-queued-jobs`
    and the owner's `--max-queued-per-owner` like jobs. If they do not
    fit now: 429 with `Retry-After`, nothing stored. More points at once
    than a bound itself: 422 on field `sweep`. Later points of a chained
    grid or a threshold search wait for room when they come due.

    Args:
        body (StudyRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | InvalidStudyError | StudyDetail | SubmitStudyResponse429 | SubmitStudyResponse503
     """


    return sync_detailed(
        client=client,
body=body,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: StudyRequest,

) -> Response[Error | InvalidStudyError | StudyDetail | SubmitStudyResponse429 | SubmitStudyResponse503]:
    """ Submit a study (docs/studies.md) - a grid sweep or a threshold search; its points run as child jobs.

     Validated before anything is queued: an unknown or non-numeric path, a
    non-numeric value, an empty `values`, more than 1000 points, or a point
    whose case fails validation is refused with 422 naming the field
    (`sweep.parameters[0].path`, `sweep.parameters[1].values[3]`, ...).

    Admitted whole or not at all (docs/studies.md, "Admission"): the
    points it queues at once (every point of a parallel grid; one for a
    chained grid or a threshold search) count against `--max-queued-jobs`
    and the owner's `--max-queued-per-owner` like jobs. If they do not
    fit now: 429 with `Retry-After`, nothing stored. More points at once
    than a bound itself: 422 on field `sweep`. Later points of a chained
    grid or a threshold search wait for room when they come due.

    Args:
        body (StudyRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | InvalidStudyError | StudyDetail | SubmitStudyResponse429 | SubmitStudyResponse503]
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
    body: StudyRequest,

) -> Error | InvalidStudyError | StudyDetail | SubmitStudyResponse429 | SubmitStudyResponse503 | None:
    """ Submit a study (docs/studies.md) - a grid sweep or a threshold search; its points run as child jobs.

     Validated before anything is queued: an unknown or non-numeric path, a
    non-numeric value, an empty `values`, more than 1000 points, or a point
    whose case fails validation is refused with 422 naming the field
    (`sweep.parameters[0].path`, `sweep.parameters[1].values[3]`, ...).

    Admitted whole or not at all (docs/studies.md, "Admission"): the
    points it queues at once (every point of a parallel grid; one for a
    chained grid or a threshold search) count against `--max-queued-jobs`
    and the owner's `--max-queued-per-owner` like jobs. If they do not
    fit now: 429 with `Retry-After`, nothing stored. More points at once
    than a bound itself: 422 on field `sweep`. Later points of a chained
    grid or a threshold search wait for room when they come due.

    Args:
        body (StudyRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | InvalidStudyError | StudyDetail | SubmitStudyResponse429 | SubmitStudyResponse503
     """


    return (await asyncio_detailed(
        client=client,
body=body,

    )).parsed
