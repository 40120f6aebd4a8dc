from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.velocity_batch_response import VelocityBatchResponse
from ...models.velocity_request import VelocityRequest
from ...models.velocity_single_response import VelocitySingleResponse
from ...types import Response


def _get_kwargs(
    *,
    body: VelocityRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/velocity",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | VelocityBatchResponse | VelocitySingleResponse | None:
    if response.status_code == 200:

        def _parse_response_200(data: object) -> VelocityBatchResponse | VelocitySingleResponse:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_velocity_response_type_0 = VelocitySingleResponse.from_dict(data)

                return componentsschemas_velocity_response_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_velocity_response_type_1 = VelocityBatchResponse.from_dict(data)

            return componentsschemas_velocity_response_type_1

        response_200 = _parse_response_200(response.json())

        return response_200

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())

        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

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
) -> Response[Problem | VelocityBatchResponse | VelocitySingleResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: VelocityRequest,
) -> Response[Problem | VelocityBatchResponse | VelocitySingleResponse]:
    """Velocity kinematics.

     Forward: `joints` + `joint_velocities` → the end-effector `twist`. Inverse: `joints` +
    `twist` → `joint_velocities`, with the Moore–Penrose pseudo-inverse (minimum norm) or, by
    default, damped least squares whose damping rises smoothly only near singularities
    (Chiaverini 1997: `λ² = (1 − (σ₆/ε)²) λ_max²` while `σ₆ < ε`), an optional secondary task
    projected into the null space, and the twist actually achieved with its residual. Joint
    speeds are compared with the URDF velocity limits; `scale_to_limits` scales the whole vector
    down to fit. Neither or both of `joint_velocities` and `twist` is a 422.

    Args:
        body (VelocityRequest): A velocity request. Single: `joints` with exactly one of
            `joint_velocities` (forward) and
            `twist` (inverse). Batch: `configurations`, a list of such objects. Example: {'arm':
            'left', 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26,
            'w2': 0.0}, 'twist': {'angular': {'x': 0.0, 'y': 0.0, 'z': 0.0}, 'linear': {'x': 0.05,
            'y': 0.0, 'z': 0.0}}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | VelocityBatchResponse | VelocitySingleResponse]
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
    body: VelocityRequest,
) -> Problem | VelocityBatchResponse | VelocitySingleResponse | None:
    """Velocity kinematics.

     Forward: `joints` + `joint_velocities` → the end-effector `twist`. Inverse: `joints` +
    `twist` → `joint_velocities`, with the Moore–Penrose pseudo-inverse (minimum norm) or, by
    default, damped least squares whose damping rises smoothly only near singularities
    (Chiaverini 1997: `λ² = (1 − (σ₆/ε)²) λ_max²` while `σ₆ < ε`), an optional secondary task
    projected into the null space, and the twist actually achieved with its residual. Joint
    speeds are compared with the URDF velocity limits; `scale_to_limits` scales the whole vector
    down to fit. Neither or both of `joint_velocities` and `twist` is a 422.

    Args:
        body (VelocityRequest): A velocity request. Single: `joints` with exactly one of
            `joint_velocities` (forward) and
            `twist` (inverse). Batch: `configurations`, a list of such objects. Example: {'arm':
            'left', 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26,
            'w2': 0.0}, 'twist': {'angular': {'x': 0.0, 'y': 0.0, 'z': 0.0}, 'linear': {'x': 0.05,
            'y': 0.0, 'z': 0.0}}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | VelocityBatchResponse | VelocitySingleResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: VelocityRequest,
) -> Response[Problem | VelocityBatchResponse | VelocitySingleResponse]:
    """Velocity kinematics.

     Forward: `joints` + `joint_velocities` → the end-effector `twist`. Inverse: `joints` +
    `twist` → `joint_velocities`, with the Moore–Penrose pseudo-inverse (minimum norm) or, by
    default, damped least squares whose damping rises smoothly only near singularities
    (Chiaverini 1997: `λ² = (1 − (σ₆/ε)²) λ_max²` while `σ₆ < ε`), an optional secondary task
    projected into the null space, and the twist actually achieved with its residual. Joint
    speeds are compared with the URDF velocity limits; `scale_to_limits` scales the whole vector
    down to fit. Neither or both of `joint_velocities` and `twist` is a 422.

    Args:
        body (VelocityRequest): A velocity request. Single: `joints` with exactly one of
            `joint_velocities` (forward) and
            `twist` (inverse). Batch: `configurations`, a list of such objects. Example: {'arm':
            'left', 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26,
            'w2': 0.0}, 'twist': {'angular': {'x': 0.0, 'y': 0.0, 'z': 0.0}, 'linear': {'x': 0.05,
            'y': 0.0, 'z': 0.0}}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | VelocityBatchResponse | VelocitySingleResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: VelocityRequest,
) -> Problem | VelocityBatchResponse | VelocitySingleResponse | None:
    """Velocity kinematics.

     Forward: `joints` + `joint_velocities` → the end-effector `twist`. Inverse: `joints` +
    `twist` → `joint_velocities`, with the Moore–Penrose pseudo-inverse (minimum norm) or, by
    default, damped least squares whose damping rises smoothly only near singularities
    (Chiaverini 1997: `λ² = (1 − (σ₆/ε)²) λ_max²` while `σ₆ < ε`), an optional secondary task
    projected into the null space, and the twist actually achieved with its residual. Joint
    speeds are compared with the URDF velocity limits; `scale_to_limits` scales the whole vector
    down to fit. Neither or both of `joint_velocities` and `twist` is a 422.

    Args:
        body (VelocityRequest): A velocity request. Single: `joints` with exactly one of
            `joint_velocities` (forward) and
            `twist` (inverse). Batch: `configurations`, a list of such objects. Example: {'arm':
            'left', 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26,
            'w2': 0.0}, 'twist': {'angular': {'x': 0.0, 'y': 0.0, 'z': 0.0}, 'linear': {'x': 0.05,
            'y': 0.0, 'z': 0.0}}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | VelocityBatchResponse | VelocitySingleResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
