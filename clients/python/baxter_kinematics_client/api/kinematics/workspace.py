from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.workspace_request import WorkspaceRequest
from ...models.workspace_response import WorkspaceResponse
from ...types import Response


def _get_kwargs(
    *,
    body: WorkspaceRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/workspace",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | WorkspaceResponse | None:
    if response.status_code == 200:
        response_200 = WorkspaceResponse.from_dict(response.json())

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
) -> Response[Problem | WorkspaceResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: WorkspaceRequest,
) -> Response[Problem | WorkspaceResponse]:
    """Samples the reachable workspace.

     Joint vectors are drawn uniformly from the joint box (the limits, or `ranges`, with `fixed`
    joints held), from ChaCha8 streams keyed by `seed`, so the same request always gives the
    same answer. Each sample's end-effector position (hand, or `tool`) marks a voxel of a grid
    of edge `resolution` aligned with `frame`; `volume` is the occupied voxels × resolution³.
    With `"collision_free": true` only the samples free of collision are kept (the whole
    robot, obstacles, attached objects, padding) and `rejected_samples` counts the others. With
    `"format": "svg"` or `"png"` (or an `Accept:
    image/svg+xml` / `image/png` header) the answer is a figure: the top, front and side
    projections of the samples, shaded by density, with the base and shoulder marked; with
    `collision_free` in two rows on one scale, the free-space workspace of every sample drawn
    above the collision-free one (default size 1500 × 1050 for SVG, twice that for PNG).

    Args:
        body (WorkspaceRequest): A workspace request. Every option has a default; `{}` samples the
            left arm's whole joint box. Example: {'arm': 'left', 'fixed': {'e0': 0.0}, 'query': [{'x':
            0.7, 'y': 0.3, 'z': 0.2}], 'samples': 1000000, 'seed': 1}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | WorkspaceResponse]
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
    body: WorkspaceRequest,
) -> Problem | WorkspaceResponse | None:
    """Samples the reachable workspace.

     Joint vectors are drawn uniformly from the joint box (the limits, or `ranges`, with `fixed`
    joints held), from ChaCha8 streams keyed by `seed`, so the same request always gives the
    same answer. Each sample's end-effector position (hand, or `tool`) marks a voxel of a grid
    of edge `resolution` aligned with `frame`; `volume` is the occupied voxels × resolution³.
    With `"collision_free": true` only the samples free of collision are kept (the whole
    robot, obstacles, attached objects, padding) and `rejected_samples` counts the others. With
    `"format": "svg"` or `"png"` (or an `Accept:
    image/svg+xml` / `image/png` header) the answer is a figure: the top, front and side
    projections of the samples, shaded by density, with the base and shoulder marked; with
    `collision_free` in two rows on one scale, the free-space workspace of every sample drawn
    above the collision-free one (default size 1500 × 1050 for SVG, twice that for PNG).

    Args:
        body (WorkspaceRequest): A workspace request. Every option has a default; `{}` samples the
            left arm's whole joint box. Example: {'arm': 'left', 'fixed': {'e0': 0.0}, 'query': [{'x':
            0.7, 'y': 0.3, 'z': 0.2}], 'samples': 1000000, 'seed': 1}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | WorkspaceResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: WorkspaceRequest,
) -> Response[Problem | WorkspaceResponse]:
    """Samples the reachable workspace.

     Joint vectors are drawn uniformly from the joint box (the limits, or `ranges`, with `fixed`
    joints held), from ChaCha8 streams keyed by `seed`, so the same request always gives the
    same answer. Each sample's end-effector position (hand, or `tool`) marks a voxel of a grid
    of edge `resolution` aligned with `frame`; `volume` is the occupied voxels × resolution³.
    With `"collision_free": true` only the samples free of collision are kept (the whole
    robot, obstacles, attached objects, padding) and `rejected_samples` counts the others. With
    `"format": "svg"` or `"png"` (or an `Accept:
    image/svg+xml` / `image/png` header) the answer is a figure: the top, front and side
    projections of the samples, shaded by density, with the base and shoulder marked; with
    `collision_free` in two rows on one scale, the free-space workspace of every sample drawn
    above the collision-free one (default size 1500 × 1050 for SVG, twice that for PNG).

    Args:
        body (WorkspaceRequest): A workspace request. Every option has a default; `{}` samples the
            left arm's whole joint box. Example: {'arm': 'left', 'fixed': {'e0': 0.0}, 'query': [{'x':
            0.7, 'y': 0.3, 'z': 0.2}], 'samples': 1000000, 'seed': 1}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | WorkspaceResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: WorkspaceRequest,
) -> Problem | WorkspaceResponse | None:
    """Samples the reachable workspace.

     Joint vectors are drawn uniformly from the joint box (the limits, or `ranges`, with `fixed`
    joints held), from ChaCha8 streams keyed by `seed`, so the same request always gives the
    same answer. Each sample's end-effector position (hand, or `tool`) marks a voxel of a grid
    of edge `resolution` aligned with `frame`; `volume` is the occupied voxels × resolution³.
    With `"collision_free": true` only the samples free of collision are kept (the whole
    robot, obstacles, attached objects, padding) and `rejected_samples` counts the others. With
    `"format": "svg"` or `"png"` (or an `Accept:
    image/svg+xml` / `image/png` header) the answer is a figure: the top, front and side
    projections of the samples, shaded by density, with the base and shoulder marked; with
    `collision_free` in two rows on one scale, the free-space workspace of every sample drawn
    above the collision-free one (default size 1500 × 1050 for SVG, twice that for PNG).

    Args:
        body (WorkspaceRequest): A workspace request. Every option has a default; `{}` samples the
            left arm's whole joint box. Example: {'arm': 'left', 'fixed': {'e0': 0.0}, 'query': [{'x':
            0.7, 'y': 0.3, 'z': 0.2}], 'samples': 1000000, 'seed': 1}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | WorkspaceResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
