from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.case import Case
from ...models.entry_3_dof_case import Entry3DofCase
from ...models.error import Error
from ...models.invalid_case_error import InvalidCaseError
from ...models.job_created import JobCreated
from ...models.submit_job_response_429 import SubmitJobResponse429
from ...models.submit_job_response_503 import SubmitJobResponse503
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    *,
    body: Case | Entry3DofCase,
    idempotency_key: str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key



    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/jobs",
    }

    
    if isinstance(body, Case):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()


    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Error | InvalidCaseError | JobCreated | SubmitJobResponse429 | SubmitJobResponse503 | None:
    if response.status_code == 200:
        response_200 = JobCreated.from_dict(response.json())



        return response_200

    if response.status_code == 201:
        response_201 = JobCreated.from_dict(response.json())



        return response_201

    if response.status_code == 400:
        response_400 = Error.from_dict(response.json())



        return response_400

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
        response_422 = InvalidCaseError.from_dict(response.json())



        return response_422

    if response.status_code == 429:
        response_429 = SubmitJobResponse429.from_dict(response.json())



        return response_429

    if response.status_code == 503:
        response_503 = SubmitJobResponse503.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Error | InvalidCaseError | JobCreated | SubmitJobResponse429 | SubmitJobResponse503]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: Case | Entry3DofCase,
    idempotency_key: str | Unset = UNSET,

) -> Response[Error | InvalidCaseError | JobCreated | SubmitJobResponse429 | SubmitJobResponse503]:
    """ Submit a case; it is queued (FIFO).

    Args:
        idempotency_key (str | Unset):
        body (Case | Entry3DofCase): A case of either format, told apart by its `problem`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | InvalidCaseError | JobCreated | SubmitJobResponse429 | SubmitJobResponse503]
     """


    kwargs = _get_kwargs(
        body=body,
idempotency_key=idempotency_key,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient | Client,
    body: Case | Entry3DofCase,
    idempotency_key: str | Unset = UNSET,

) -> Error | InvalidCaseError | JobCreated | SubmitJobResponse429 | SubmitJobResponse503 | None:
    """ Submit a case; it is queued (FIFO).

    Args:
        idempotency_key (str | Unset):
        body (Case | Entry3DofCase): A case of either format, told apart by its `problem`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | InvalidCaseError | JobCreated | SubmitJobResponse429 | SubmitJobResponse503
     """


    return sync_detailed(
        client=client,
body=body,
idempotency_key=idempotency_key,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: Case | Entry3DofCase,
    idempotency_key: str | Unset = UNSET,

) -> Response[Error | InvalidCaseError | JobCreated | SubmitJobResponse429 | SubmitJobResponse503]:
    """ Submit a case; it is queued (FIFO).

    Args:
        idempotency_key (str | Unset):
        body (Case | Entry3DofCase): A case of either format, told apart by its `problem`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | InvalidCaseError | JobCreated | SubmitJobResponse429 | SubmitJobResponse503]
     """


    kwargs = _get_kwargs(
        body=body,
idempotency_key=idempotency_key,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: Case | Entry3DofCase,
    idempotency_key: str | Unset = UNSET,

) -> Error | InvalidCaseError | JobCreated | SubmitJobResponse429 | SubmitJobResponse503 | None:
    """ Submit a case; it is queued (FIFO).

    Args:
        idempotency_key (str | Unset):
        body (Case | Entry3DofCase): A case of either format, told apart by its `problem`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | InvalidCaseError | JobCreated | SubmitJobResponse429 | SubmitJobResponse503
     """


    return (await asyncio_detailed(
        client=client,
body=body,
idempotency_key=idempotency_key,

    )).parsed
