from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.plan_batch_response import PlanBatchResponse
from ...models.plan_request import PlanRequest
from ...models.plan_response import PlanResponse
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    *,
    body: PlanRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/plan",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> PlanBatchResponse | PlanResponse | Problem | None:
    if response.status_code == 200:

        def _parse_response_200(data: object) -> PlanBatchResponse | PlanResponse:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_plan_answer_type_0 = PlanResponse.from_dict(data)

                return componentsschemas_plan_answer_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_plan_answer_type_1 = PlanBatchResponse.from_dict(data)

            return componentsschemas_plan_answer_type_1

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
) -> Response[PlanBatchResponse | PlanResponse | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: PlanRequest,
) -> Response[PlanBatchResponse | PlanResponse | Problem]:
    """A collision-free motion.

     From `start` to `goal`, any of `goals`, or `goal_pose`, through the world (obstacles,
    attached objects, padding, allowed pairs, the head, the held arm): a path found by a
    bidirectional search, shortened, and timed time-optimally as `/trajectory` times it. The
    whole timed motion, blends included, is proven free on the exact geometry (no contact
    stepped over). A start or goal in collision is a 422 at `/start` or `/goal` naming the
    pairs.

    Args:
        body (PlanRequest): A motion planning request. Example: {'arm': 'left', 'goal': [0.6,
            -0.3, 0.0, 1.0, 0.0, 0.9, 0.0], 'obstacles': [{'name': 'post', 'pose': {'position': {'x':
            0.75, 'y': 0.45, 'z': 0.0}}, 'shape': 'box', 'size': {'x': 0.1, 'y': 0.1, 'z': 1.0}}],
            'start': [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[PlanBatchResponse | PlanResponse | Problem]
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
    body: PlanRequest,
) -> PlanBatchResponse | PlanResponse | Problem | None:
    """A collision-free motion.

     From `start` to `goal`, any of `goals`, or `goal_pose`, through the world (obstacles,
    attached objects, padding, allowed pairs, the head, the held arm): a path found by a
    bidirectional search, shortened, and timed time-optimally as `/trajectory` times it. The
    whole timed motion, blends included, is proven free on the exact geometry (no contact
    stepped over). A start or goal in collision is a 422 at `/start` or `/goal` naming the
    pairs.

    Args:
        body (PlanRequest): A motion planning request. Example: {'arm': 'left', 'goal': [0.6,
            -0.3, 0.0, 1.0, 0.0, 0.9, 0.0], 'obstacles': [{'name': 'post', 'pose': {'position': {'x':
            0.75, 'y': 0.45, 'z': 0.0}}, 'shape': 'box', 'size': {'x': 0.1, 'y': 0.1, 'z': 1.0}}],
            'start': [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        PlanBatchResponse | PlanResponse | Problem
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: PlanRequest,
) -> Response[PlanBatchResponse | PlanResponse | Problem]:
    """A collision-free motion.

     From `start` to `goal`, any of `goals`, or `goal_pose`, through the world (obstacles,
    attached objects, padding, allowed pairs, the head, the held arm): a path found by a
    bidirectional search, shortened, and timed time-optimally as `/trajectory` times it. The
    whole timed motion, blends included, is proven free on the exact geometry (no contact
    stepped over). A start or goal in collision is a 422 at `/start` or `/goal` naming the
    pairs.

    Args:
        body (PlanRequest): A motion planning request. Example: {'arm': 'left', 'goal': [0.6,
            -0.3, 0.0, 1.0, 0.0, 0.9, 0.0], 'obstacles': [{'name': 'post', 'pose': {'position': {'x':
            0.75, 'y': 0.45, 'z': 0.0}}, 'shape': 'box', 'size': {'x': 0.1, 'y': 0.1, 'z': 1.0}}],
            'start': [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[PlanBatchResponse | PlanResponse | Problem]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: PlanRequest,
) -> PlanBatchResponse | PlanResponse | Problem | None:
    """A collision-free motion.

     From `start` to `goal`, any of `goals`, or `goal_pose`, through the world (obstacles,
    attached objects, padding, allowed pairs, the head, the held arm): a path found by a
    bidirectional search, shortened, and timed time-optimally as `/trajectory` times it. The
    whole timed motion, blends included, is proven free on the exact geometry (no contact
    stepped over). A start or goal in collision is a 422 at `/start` or `/goal` naming the
    pairs.

    Args:
        body (PlanRequest): A motion planning request. Example: {'arm': 'left', 'goal': [0.6,
            -0.3, 0.0, 1.0, 0.0, 0.9, 0.0], 'obstacles': [{'name': 'post', 'pose': {'position': {'x':
            0.75, 'y': 0.45, 'z': 0.0}}, 'shape': 'box', 'size': {'x': 0.1, 'y': 0.1, 'z': 1.0}}],
            'start': [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        PlanBatchResponse | PlanResponse | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
