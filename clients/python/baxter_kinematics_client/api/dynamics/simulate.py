from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.simulate_request import SimulateRequest
from ...models.simulate_response import SimulateResponse
from ...types import Response


def _get_kwargs(
    *,
    body: SimulateRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/simulate",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | SimulateResponse | None:
    if response.status_code == 200:
        response_200 = SimulateResponse.from_dict(response.json())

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
) -> Response[Problem | SimulateResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: SimulateRequest,
) -> Response[Problem | SimulateResponse]:
    """Simulates the arm.

     Integrates the rigid-body forward dynamics (articulated-body algorithm, URDF inertias) from
    `joints` and `joint_velocities` for `duration` at `dt` with the classical Runge–Kutta method,
    under `control`: none, gravity compensation, constant torques, PD + gravity compensation or
    computed-torque tracking of a trajectory. Joint limits act as inelastic stops and torques are
    clamped to the effort limits (both can be switched off). Returns the recorded motion, the
    torques and the mechanical energy, or an SVG/PNG plot.

    Args:
        body (SimulateRequest): A simulation request. Example: {'control': 'gravity_compensation',
            'dt': 0.001, 'duration': 1.0, 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55,
            'w0': 0.0, 'w1': 1.26, 'w2': 0.0}, 'sample_dt': 0.01}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | SimulateResponse]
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
    body: SimulateRequest,
) -> Problem | SimulateResponse | None:
    """Simulates the arm.

     Integrates the rigid-body forward dynamics (articulated-body algorithm, URDF inertias) from
    `joints` and `joint_velocities` for `duration` at `dt` with the classical Runge–Kutta method,
    under `control`: none, gravity compensation, constant torques, PD + gravity compensation or
    computed-torque tracking of a trajectory. Joint limits act as inelastic stops and torques are
    clamped to the effort limits (both can be switched off). Returns the recorded motion, the
    torques and the mechanical energy, or an SVG/PNG plot.

    Args:
        body (SimulateRequest): A simulation request. Example: {'control': 'gravity_compensation',
            'dt': 0.001, 'duration': 1.0, 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55,
            'w0': 0.0, 'w1': 1.26, 'w2': 0.0}, 'sample_dt': 0.01}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | SimulateResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: SimulateRequest,
) -> Response[Problem | SimulateResponse]:
    """Simulates the arm.

     Integrates the rigid-body forward dynamics (articulated-body algorithm, URDF inertias) from
    `joints` and `joint_velocities` for `duration` at `dt` with the classical Runge–Kutta method,
    under `control`: none, gravity compensation, constant torques, PD + gravity compensation or
    computed-torque tracking of a trajectory. Joint limits act as inelastic stops and torques are
    clamped to the effort limits (both can be switched off). Returns the recorded motion, the
    torques and the mechanical energy, or an SVG/PNG plot.

    Args:
        body (SimulateRequest): A simulation request. Example: {'control': 'gravity_compensation',
            'dt': 0.001, 'duration': 1.0, 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55,
            'w0': 0.0, 'w1': 1.26, 'w2': 0.0}, 'sample_dt': 0.01}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | SimulateResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: SimulateRequest,
) -> Problem | SimulateResponse | None:
    """Simulates the arm.

     Integrates the rigid-body forward dynamics (articulated-body algorithm, URDF inertias) from
    `joints` and `joint_velocities` for `duration` at `dt` with the classical Runge–Kutta method,
    under `control`: none, gravity compensation, constant torques, PD + gravity compensation or
    computed-torque tracking of a trajectory. Joint limits act as inelastic stops and torques are
    clamped to the effort limits (both can be switched off). Returns the recorded motion, the
    torques and the mechanical energy, or an SVG/PNG plot.

    Args:
        body (SimulateRequest): A simulation request. Example: {'control': 'gravity_compensation',
            'dt': 0.001, 'duration': 1.0, 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55,
            'w0': 0.0, 'w1': 1.26, 'w2': 0.0}, 'sample_dt': 0.01}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | SimulateResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
