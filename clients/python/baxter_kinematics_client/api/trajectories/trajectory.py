from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.trajectory_both_response import TrajectoryBothResponse
from ...models.trajectory_request import TrajectoryRequest
from ...models.trajectory_response import TrajectoryResponse
from ...types import Response


def _get_kwargs(
    *,
    body: TrajectoryRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/trajectory",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | TrajectoryBothResponse | TrajectoryResponse | None:
    if response.status_code == 200:

        def _parse_response_200(data: object) -> TrajectoryBothResponse | TrajectoryResponse:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_trajectory_answer_type_0 = TrajectoryResponse.from_dict(data)

                return componentsschemas_trajectory_answer_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_trajectory_answer_type_1 = TrajectoryBothResponse.from_dict(data)

            return componentsschemas_trajectory_answer_type_1

        response_200 = _parse_response_200(response.json())

        return response_200

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())

        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 406:
        response_406 = Problem.from_dict(response.json())

        return response_406

    if response.status_code == 413:
        response_413 = Problem.from_dict(response.json())

        return response_413

    if response.status_code == 415:
        response_415 = Problem.from_dict(response.json())

        return response_415

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())

        return response_422

    if response.status_code == 503:
        response_503 = Problem.from_dict(response.json())

        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[Problem | TrajectoryBothResponse | TrajectoryResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: TrajectoryRequest,
) -> Response[Problem | TrajectoryBothResponse | TrajectoryResponse]:
    """A time-scaled trajectory through waypoints.

     Plans straight joint-space segments through `waypoints` (joint vectors, or `{"pose": …}`
    solved by IK nearest the previous waypoint), each timed by a rest-to-rest quintic, cubic or
    trapezoidal profile: given `durations`, or the shortest that keep every joint within its
    velocity limit (× `velocity_scale`) and `max_acceleration`. Returns positions, velocities and
    accelerations every `dt`, optionally the inverse-dynamics torques (with effort-limit checks)
    and the end-effector path, or an SVG/PNG plot of them with the limits drawn.

    Args:
        body (TrajectoryRequest): A trajectory request. Example: {'dt': 0.05, 'include':
            ['torques'], 'profile': 'quintic', 'waypoints': [[0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0],
            {'e0': 0.2, 'e1': 1.2, 's0': 0.6, 's1': -0.3, 'w0': -0.4, 'w1': 1.0, 'w2': 0.5}]}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | TrajectoryBothResponse | TrajectoryResponse]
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
    client: AuthenticatedClient,
    body: TrajectoryRequest,
) -> Problem | TrajectoryBothResponse | TrajectoryResponse | None:
    """A time-scaled trajectory through waypoints.

     Plans straight joint-space segments through `waypoints` (joint vectors, or `{"pose": …}`
    solved by IK nearest the previous waypoint), each timed by a rest-to-rest quintic, cubic or
    trapezoidal profile: given `durations`, or the shortest that keep every joint within its
    velocity limit (× `velocity_scale`) and `max_acceleration`. Returns positions, velocities and
    accelerations every `dt`, optionally the inverse-dynamics torques (with effort-limit checks)
    and the end-effector path, or an SVG/PNG plot of them with the limits drawn.

    Args:
        body (TrajectoryRequest): A trajectory request. Example: {'dt': 0.05, 'include':
            ['torques'], 'profile': 'quintic', 'waypoints': [[0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0],
            {'e0': 0.2, 'e1': 1.2, 's0': 0.6, 's1': -0.3, 'w0': -0.4, 'w1': 1.0, 'w2': 0.5}]}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | TrajectoryBothResponse | TrajectoryResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: TrajectoryRequest,
) -> Response[Problem | TrajectoryBothResponse | TrajectoryResponse]:
    """A time-scaled trajectory through waypoints.

     Plans straight joint-space segments through `waypoints` (joint vectors, or `{"pose": …}`
    solved by IK nearest the previous waypoint), each timed by a rest-to-rest quintic, cubic or
    trapezoidal profile: given `durations`, or the shortest that keep every joint within its
    velocity limit (× `velocity_scale`) and `max_acceleration`. Returns positions, velocities and
    accelerations every `dt`, optionally the inverse-dynamics torques (with effort-limit checks)
    and the end-effector path, or an SVG/PNG plot of them with the limits drawn.

    Args:
        body (TrajectoryRequest): A trajectory request. Example: {'dt': 0.05, 'include':
            ['torques'], 'profile': 'quintic', 'waypoints': [[0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0],
            {'e0': 0.2, 'e1': 1.2, 's0': 0.6, 's1': -0.3, 'w0': -0.4, 'w1': 1.0, 'w2': 0.5}]}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | TrajectoryBothResponse | TrajectoryResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: TrajectoryRequest,
) -> Problem | TrajectoryBothResponse | TrajectoryResponse | None:
    """A time-scaled trajectory through waypoints.

     Plans straight joint-space segments through `waypoints` (joint vectors, or `{"pose": …}`
    solved by IK nearest the previous waypoint), each timed by a rest-to-rest quintic, cubic or
    trapezoidal profile: given `durations`, or the shortest that keep every joint within its
    velocity limit (× `velocity_scale`) and `max_acceleration`. Returns positions, velocities and
    accelerations every `dt`, optionally the inverse-dynamics torques (with effort-limit checks)
    and the end-effector path, or an SVG/PNG plot of them with the limits drawn.

    Args:
        body (TrajectoryRequest): A trajectory request. Example: {'dt': 0.05, 'include':
            ['torques'], 'profile': 'quintic', 'waypoints': [[0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0],
            {'e0': 0.2, 'e1': 1.2, 's0': 0.6, 's1': -0.3, 'w0': -0.4, 'w1': 1.0, 'w2': 0.5}]}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | TrajectoryBothResponse | TrajectoryResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
