from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.collision_batch_response import CollisionBatchResponse
from ...models.collision_request import CollisionRequest
from ...models.collision_single_response import CollisionSingleResponse
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    *,
    body: CollisionRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/collision",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> CollisionBatchResponse | CollisionSingleResponse | Problem | None:
    if response.status_code == 200:

        def _parse_response_200(data: object) -> CollisionBatchResponse | CollisionSingleResponse:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_collision_response_type_0 = CollisionSingleResponse.from_dict(data)

                return componentsschemas_collision_response_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_collision_response_type_1 = CollisionBatchResponse.from_dict(data)

            return componentsschemas_collision_response_type_1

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
) -> Response[CollisionBatchResponse | CollisionSingleResponse | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: CollisionRequest,
) -> Response[CollisionBatchResponse | CollisionSingleResponse | Problem]:
    """Self-collision and obstacles of the whole robot.

     Both arms (an omitted arm at the SDK's untucked pose), the head at `head_pan`, obstacles,
    attached objects, `padding`, `allowed_pairs`; with `distances`, the minimum distance, the
    closest pair with witness points and the pairs under `distance_threshold`.

    Args:
        body (CollisionRequest): A collision request. Example: {'distances': True, 'joints':
            {'left': [0, -0.55, 0, 0.75, 0, 1.26, 0]}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CollisionBatchResponse | CollisionSingleResponse | Problem]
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
    body: CollisionRequest,
) -> CollisionBatchResponse | CollisionSingleResponse | Problem | None:
    """Self-collision and obstacles of the whole robot.

     Both arms (an omitted arm at the SDK's untucked pose), the head at `head_pan`, obstacles,
    attached objects, `padding`, `allowed_pairs`; with `distances`, the minimum distance, the
    closest pair with witness points and the pairs under `distance_threshold`.

    Args:
        body (CollisionRequest): A collision request. Example: {'distances': True, 'joints':
            {'left': [0, -0.55, 0, 0.75, 0, 1.26, 0]}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CollisionBatchResponse | CollisionSingleResponse | Problem
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: CollisionRequest,
) -> Response[CollisionBatchResponse | CollisionSingleResponse | Problem]:
    """Self-collision and obstacles of the whole robot.

     Both arms (an omitted arm at the SDK's untucked pose), the head at `head_pan`, obstacles,
    attached objects, `padding`, `allowed_pairs`; with `distances`, the minimum distance, the
    closest pair with witness points and the pairs under `distance_threshold`.

    Args:
        body (CollisionRequest): A collision request. Example: {'distances': True, 'joints':
            {'left': [0, -0.55, 0, 0.75, 0, 1.26, 0]}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CollisionBatchResponse | CollisionSingleResponse | Problem]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: CollisionRequest,
) -> CollisionBatchResponse | CollisionSingleResponse | Problem | None:
    """Self-collision and obstacles of the whole robot.

     Both arms (an omitted arm at the SDK's untucked pose), the head at `head_pan`, obstacles,
    attached objects, `padding`, `allowed_pairs`; with `distances`, the minimum distance, the
    closest pair with witness points and the pairs under `distance_threshold`.

    Args:
        body (CollisionRequest): A collision request. Example: {'distances': True, 'joints':
            {'left': [0, -0.55, 0, 0.75, 0, 1.26, 0]}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CollisionBatchResponse | CollisionSingleResponse | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
