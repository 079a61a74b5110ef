from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error import Error
from ...models.job_list import JobList
from ...models.job_status import JobStatus
from ...models.list_jobs_problem import ListJobsProblem
from ...models.list_jobs_response_503 import ListJobsResponse503
from ...models.list_jobs_sort import ListJobsSort
from ...models.list_jobs_study_points import ListJobsStudyPoints
from ...types import UNSET, Unset
from typing import cast
from typing import Literal, cast



def _get_kwargs(
    *,
    status: JobStatus | Literal[''] | Unset = UNSET,
    problem: ListJobsProblem | Unset = UNSET,
    name: str | Unset = UNSET,
    owner: str | Unset = UNSET,
    tag: list[str] | Unset = UNSET,
    study_id: str | Unset = UNSET,
    study_points: ListJobsStudyPoints | Unset = UNSET,
    q: str | Unset = UNSET,
    sort: ListJobsSort | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    json_status: Literal[''] | str | Unset
    if isinstance(status, Unset):
        json_status = UNSET
    elif isinstance(status, JobStatus):
        json_status = status.value
    else:
        json_status = status
    params["status"] = json_status

    json_problem: str | Unset = UNSET
    if not isinstance(problem, Unset):
        json_problem = problem.value

    params["problem"] = json_problem

    params["name"] = name

    params["owner"] = owner

    json_tag: list[str] | Unset = UNSET
    if not isinstance(tag, Unset):
        json_tag = tag


    params["tag"] = json_tag

    params["study_id"] = study_id

    json_study_points: str | Unset = UNSET
    if not isinstance(study_points, Unset):
        json_study_points = study_points.value

    params["study_points"] = json_study_points

    params["q"] = q

    json_sort: str | Unset = UNSET
    if not isinstance(sort, Unset):
        json_sort = sort.value

    params["sort"] = json_sort

    params["limit"] = limit

    params["offset"] = offset


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/jobs",
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Error | JobList | ListJobsResponse503 | None:
    if response.status_code == 200:
        response_200 = JobList.from_dict(response.json())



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

    if response.status_code == 503:
        response_503 = ListJobsResponse503.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Error | JobList | ListJobsResponse503]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    status: JobStatus | Literal[''] | Unset = UNSET,
    problem: ListJobsProblem | Unset = UNSET,
    name: str | Unset = UNSET,
    owner: str | Unset = UNSET,
    tag: list[str] | Unset = UNSET,
    study_id: str | Unset = UNSET,
    study_points: ListJobsStudyPoints | Unset = UNSET,
    q: str | Unset = UNSET,
    sort: ListJobsSort | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,

) -> Response[Error | JobList | ListJobsResponse503]:
    """ List jobs, newest first (or as `sort` says).

    Args:
        status (JobStatus | Literal[''] | Unset):
        problem (ListJobsProblem | Unset):
        name (str | Unset):
        owner (str | Unset):
        tag (list[str] | Unset):
        study_id (str | Unset):
        study_points (ListJobsStudyPoints | Unset):
        q (str | Unset):
        sort (ListJobsSort | Unset):
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | JobList | ListJobsResponse503]
     """


    kwargs = _get_kwargs(
        status=status,
problem=problem,
name=name,
owner=owner,
tag=tag,
study_id=study_id,
study_points=study_points,
q=q,
sort=sort,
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
    status: JobStatus | Literal[''] | Unset = UNSET,
    problem: ListJobsProblem | Unset = UNSET,
    name: str | Unset = UNSET,
    owner: str | Unset = UNSET,
    tag: list[str] | Unset = UNSET,
    study_id: str | Unset = UNSET,
    study_points: ListJobsStudyPoints | Unset = UNSET,
    q: str | Unset = UNSET,
    sort: ListJobsSort | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,

) -> Error | JobList | ListJobsResponse503 | None:
    """ List jobs, newest first (or as `sort` says).

    Args:
        status (JobStatus | Literal[''] | Unset):
        problem (ListJobsProblem | Unset):
        name (str | Unset):
        owner (str | Unset):
        tag (list[str] | Unset):
        study_id (str | Unset):
        study_points (ListJobsStudyPoints | Unset):
        q (str | Unset):
        sort (ListJobsSort | Unset):
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | JobList | ListJobsResponse503
     """


    return sync_detailed(
        client=client,
status=status,
problem=problem,
name=name,
owner=owner,
tag=tag,
study_id=study_id,
study_points=study_points,
q=q,
sort=sort,
limit=limit,
offset=offset,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    status: JobStatus | Literal[''] | Unset = UNSET,
    problem: ListJobsProblem | Unset = UNSET,
    name: str | Unset = UNSET,
    owner: str | Unset = UNSET,
    tag: list[str] | Unset = UNSET,
    study_id: str | Unset = UNSET,
    study_points: ListJobsStudyPoints | Unset = UNSET,
    q: str | Unset = UNSET,
    sort: ListJobsSort | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,

) -> Response[Error | JobList | ListJobsResponse503]:
    """ List jobs, newest first (or as `sort` says).

    Args:
        status (JobStatus | Literal[''] | Unset):
        problem (ListJobsProblem | Unset):
        name (str | Unset):
        owner (str | Unset):
        tag (list[str] | Unset):
        study_id (str | Unset):
        study_points (ListJobsStudyPoints | Unset):
        q (str | Unset):
        sort (ListJobsSort | Unset):
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | JobList | ListJobsResponse503]
     """


    kwargs = _get_kwargs(
        status=status,
problem=problem,
name=name,
owner=owner,
tag=tag,
study_id=study_id,
study_points=study_points,
q=q,
sort=sort,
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
    status: JobStatus | Literal[''] | Unset = UNSET,
    problem: ListJobsProblem | Unset = UNSET,
    name: str | Unset = UNSET,
    owner: str | Unset = UNSET,
    tag: list[str] | Unset = UNSET,
    study_id: str | Unset = UNSET,
    study_points: ListJobsStudyPoints | Unset = UNSET,
    q: str | Unset = UNSET,
    sort: ListJobsSort | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,

) -> Error | JobList | ListJobsResponse503 | None:
    """ List jobs, newest first (or as `sort` says).

    Args:
        status (JobStatus | Literal[''] | Unset):
        problem (ListJobsProblem | Unset):
        name (str | Unset):
        owner (str | Unset):
        tag (list[str] | Unset):
        study_id (str | Unset):
        study_points (ListJobsStudyPoints | Unset):
        q (str | Unset):
        sort (ListJobsSort | Unset):
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | JobList | ListJobsResponse503
     """


    return (await asyncio_detailed(
        client=client,
status=status,
problem=problem,
name=name,
owner=owner,
tag=tag,
study_id=study_id,
study_points=study_points,
q=q,
sort=sort,
limit=limit,
offset=offset,

    )).parsed
