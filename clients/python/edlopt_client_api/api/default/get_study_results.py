from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error import Error
from ...models.get_study_results_format import GetStudyResultsFormat
from ...models.study_results import StudyResults
from ...types import UNSET, Unset
from typing import cast
from uuid import UUID



def _get_kwargs(
    id: UUID,
    *,
    format_: GetStudyResultsFormat | Unset = GetStudyResultsFormat.JSON,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/studies/{id}/results".format(id=quote(str(id), safe=""),),
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Error | StudyResults | None:
    if response.status_code == 200:
        response_200 = StudyResults.from_dict(response.json())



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

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Error | StudyResults]:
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
    format_: GetStudyResultsFormat | Unset = GetStudyResultsFormat.JSON,

) -> Response[Error | StudyResults]:
    """ One row per point, JSON or CSV.

     CSV columns: `index`, one column per swept path, `status`, `mass_kg`,
    `cone_half_angle_deg`, `parachute_diameter_m`, `switch_time_s`,
    `max_q_pa`, `iterations`, `wall_s`, `job_id`.

    Args:
        id (UUID):
        format_ (GetStudyResultsFormat | Unset):  Default: GetStudyResultsFormat.JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | StudyResults]
     """


    kwargs = _get_kwargs(
        id=id,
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
    format_: GetStudyResultsFormat | Unset = GetStudyResultsFormat.JSON,

) -> Error | StudyResults | None:
    """ One row per point, JSON or CSV.

     CSV columns: `index`, one column per swept path, `status`, `mass_kg`,
    `cone_half_angle_deg`, `parachute_diameter_m`, `switch_time_s`,
    `max_q_pa`, `iterations`, `wall_s`, `job_id`.

    Args:
        id (UUID):
        format_ (GetStudyResultsFormat | Unset):  Default: GetStudyResultsFormat.JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | StudyResults
     """


    return sync_detailed(
        id=id,
client=client,
format_=format_,

    ).parsed

async def asyncio_detailed(
    id: UUID,
    *,
    client: AuthenticatedClient | Client,
    format_: GetStudyResultsFormat | Unset = GetStudyResultsFormat.JSON,

) -> Response[Error | StudyResults]:
    """ One row per point, JSON or CSV.

     CSV columns: `index`, one column per swept path, `status`, `mass_kg`,
    `cone_half_angle_deg`, `parachute_diameter_m`, `switch_time_s`,
    `max_q_pa`, `iterations`, `wall_s`, `job_id`.

    Args:
        id (UUID):
        format_ (GetStudyResultsFormat | Unset):  Default: GetStudyResultsFormat.JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Error | StudyResults]
     """


    kwargs = _get_kwargs(
        id=id,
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
    format_: GetStudyResultsFormat | Unset = GetStudyResultsFormat.JSON,

) -> Error | StudyResults | None:
    """ One row per point, JSON or CSV.

     CSV columns: `index`, one column per swept path, `status`, `mass_kg`,
    `cone_half_angle_deg`, `parachute_diameter_m`, `switch_time_s`,
    `max_q_pa`, `iterations`, `wall_s`, `job_id`.

    Args:
        id (UUID):
        format_ (GetStudyResultsFormat | Unset):  Default: GetStudyResultsFormat.JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Error | StudyResults
     """


    return (await asyncio_detailed(
        id=id,
client=client,
format_=format_,

    )).parsed
