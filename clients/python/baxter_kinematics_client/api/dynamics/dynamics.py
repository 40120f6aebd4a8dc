from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.dynamics_batch_response import DynamicsBatchResponse
from ...models.dynamics_request import DynamicsRequest
from ...models.dynamics_single_response import DynamicsSingleResponse
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    *,
    body: DynamicsRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/dynamics",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> DynamicsBatchResponse | DynamicsSingleResponse | Problem | None:
    if response.status_code == 200:

        def _parse_response_200(data: object) -> DynamicsBatchResponse | DynamicsSingleResponse:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_dynamics_response_type_0 = DynamicsSingleResponse.from_dict(data)

                return componentsschemas_dynamics_response_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_dynamics_response_type_1 = DynamicsBatchResponse.from_dict(data)

            return componentsschemas_dynamics_response_type_1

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
) -> Response[DynamicsBatchResponse | DynamicsSingleResponse | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: DynamicsRequest,
) -> Response[DynamicsBatchResponse | DynamicsSingleResponse | Problem]:
    """Inverse and forward dynamics.

     Inverse: `joints`, `joint_velocities`, `joint_accelerations` → `torques` (RNEA). Forward:
    `joints`, `joint_velocities`, `torques` → `joint_accelerations` (ABA). `include` adds the
    mass matrix (CRBA), the Christoffel Coriolis matrix, `C q̇`, gravity torques and energies.
    Torques beyond the URDF effort limits are listed in `effort_limit_exceeded`. A batch gives
    each item of `configurations` its own vectors; every other option applies to all items.

    Args:
        body (DynamicsRequest): A dynamics request. Inverse: `joints`, `joint_velocities`,
            `joint_accelerations` →
            `torques`. Forward: `joints`, `joint_velocities`, `torques` → `joint_accelerations`. With
            neither accelerations nor torques, only the `include`d quantities are returned. Example:
            {'arm': 'left', 'include': ['gravity_torques', 'mass_matrix'], 'joint_accelerations':
            [0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0], 'joint_velocities': [0.1, 0.0, 0.0, 0.2, 0.0, 0.0,
            0.0], 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26,
            'w2': 0.0}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[DynamicsBatchResponse | DynamicsSingleResponse | Problem]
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
    body: DynamicsRequest,
) -> DynamicsBatchResponse | DynamicsSingleResponse | Problem | None:
    """Inverse and forward dynamics.

     Inverse: `joints`, `joint_velocities`, `joint_accelerations` → `torques` (RNEA). Forward:
    `joints`, `joint_velocities`, `torques` → `joint_accelerations` (ABA). `include` adds the
    mass matrix (CRBA), the Christoffel Coriolis matrix, `C q̇`, gravity torques and energies.
    Torques beyond the URDF effort limits are listed in `effort_limit_exceeded`. A batch gives
    each item of `configurations` its own vectors; every other option applies to all items.

    Args:
        body (DynamicsRequest): A dynamics request. Inverse: `joints`, `joint_velocities`,
            `joint_accelerations` →
            `torques`. Forward: `joints`, `joint_velocities`, `torques` → `joint_accelerations`. With
            neither accelerations nor torques, only the `include`d quantities are returned. Example:
            {'arm': 'left', 'include': ['gravity_torques', 'mass_matrix'], 'joint_accelerations':
            [0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0], 'joint_velocities': [0.1, 0.0, 0.0, 0.2, 0.0, 0.0,
            0.0], 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26,
            'w2': 0.0}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        DynamicsBatchResponse | DynamicsSingleResponse | Problem
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: DynamicsRequest,
) -> Response[DynamicsBatchResponse | DynamicsSingleResponse | Problem]:
    """Inverse and forward dynamics.

     Inverse: `joints`, `joint_velocities`, `joint_accelerations` → `torques` (RNEA). Forward:
    `joints`, `joint_velocities`, `torques` → `joint_accelerations` (ABA). `include` adds the
    mass matrix (CRBA), the Christoffel Coriolis matrix, `C q̇`, gravity torques and energies.
    Torques beyond the URDF effort limits are listed in `effort_limit_exceeded`. A batch gives
    each item of `configurations` its own vectors; every other option applies to all items.

    Args:
        body (DynamicsRequest): A dynamics request. Inverse: `joints`, `joint_velocities`,
            `joint_accelerations` →
            `torques`. Forward: `joints`, `joint_velocities`, `torques` → `joint_accelerations`. With
            neither accelerations nor torques, only the `include`d quantities are returned. Example:
            {'arm': 'left', 'include': ['gravity_torques', 'mass_matrix'], 'joint_accelerations':
            [0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0], 'joint_velocities': [0.1, 0.0, 0.0, 0.2, 0.0, 0.0,
            0.0], 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26,
            'w2': 0.0}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[DynamicsBatchResponse | DynamicsSingleResponse | Problem]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: DynamicsRequest,
) -> DynamicsBatchResponse | DynamicsSingleResponse | Problem | None:
    """Inverse and forward dynamics.

     Inverse: `joints`, `joint_velocities`, `joint_accelerations` → `torques` (RNEA). Forward:
    `joints`, `joint_velocities`, `torques` → `joint_accelerations` (ABA). `include` adds the
    mass matrix (CRBA), the Christoffel Coriolis matrix, `C q̇`, gravity torques and energies.
    Torques beyond the URDF effort limits are listed in `effort_limit_exceeded`. A batch gives
    each item of `configurations` its own vectors; every other option applies to all items.

    Args:
        body (DynamicsRequest): A dynamics request. Inverse: `joints`, `joint_velocities`,
            `joint_accelerations` →
            `torques`. Forward: `joints`, `joint_velocities`, `torques` → `joint_accelerations`. With
            neither accelerations nor torques, only the `include`d quantities are returned. Example:
            {'arm': 'left', 'include': ['gravity_torques', 'mass_matrix'], 'joint_accelerations':
            [0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0], 'joint_velocities': [0.1, 0.0, 0.0, 0.2, 0.0, 0.0,
            0.0], 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26,
            'w2': 0.0}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        DynamicsBatchResponse | DynamicsSingleResponse | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
