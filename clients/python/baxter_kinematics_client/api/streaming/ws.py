from http import HTTPStatus
from typing import Any, cast

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...types import Response


def _get_kwargs() -> dict[str, Any]:

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/ws",
    }

    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Any | Problem | None:
    if response.status_code == 101:
        response_101 = cast(Any, None)
        return response_101

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())

        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 503:
        response_503 = Problem.from_dict(response.json())

        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Any | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
) -> Response[Any | Problem]:
    """A WebSocket stream of compute requests.

     Upgrades to a WebSocket. Each text message is one request `{"id": any, "op": "fk" | "ik" |
    "jacobian" | "velocity" | "dynamics" | "collision" | "workspace" | "trajectory" | "simulate" |
    "calibrate", "body": {...}}` with `body` the POST body of that endpoint; answers come in order as
    `{"id", "status", "body"}` (the HTTP status and the answer or problem+json the POST would have had;
    answers are JSON, so a `format` asking for a picture or CSV is a 422 at `/format`). An `ik` request
    without `seed` is seeded by the stream's previous solution for the same arm (its `closest` after a
    failure). A malformed message is answered with its problem and the stream goes on. Bounded: message
    size, answers held for one write, idle time, open streams (server flags `--ws-*`).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem]
    """

    kwargs = _get_kwargs()

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient,
) -> Any | Problem | None:
    """A WebSocket stream of compute requests.

     Upgrades to a WebSocket. Each text message is one request `{"id": any, "op": "fk" | "ik" |
    "jacobian" | "velocity" | "dynamics" | "collision" | "workspace" | "trajectory" | "simulate" |
    "calibrate", "body": {...}}` with `body` the POST body of that endpoint; answers come in order as
    `{"id", "status", "body"}` (the HTTP status and the answer or problem+json the POST would have had;
    answers are JSON, so a `format` asking for a picture or CSV is a 422 at `/format`). An `ik` request
    without `seed` is seeded by the stream's previous solution for the same arm (its `closest` after a
    failure). A malformed message is answered with its problem and the stream goes on. Bounded: message
    size, answers held for one write, idle time, open streams (server flags `--ws-*`).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem
    """

    return sync_detailed(
        client=client,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
) -> Response[Any | Problem]:
    """A WebSocket stream of compute requests.

     Upgrades to a WebSocket. Each text message is one request `{"id": any, "op": "fk" | "ik" |
    "jacobian" | "velocity" | "dynamics" | "collision" | "workspace" | "trajectory" | "simulate" |
    "calibrate", "body": {...}}` with `body` the POST body of that endpoint; answers come in order as
    `{"id", "status", "body"}` (the HTTP status and the answer or problem+json the POST would have had;
    answers are JSON, so a `format` asking for a picture or CSV is a 422 at `/format`). An `ik` request
    without `seed` is seeded by the stream's previous solution for the same arm (its `closest` after a
    failure). A malformed message is answered with its problem and the stream goes on. Bounded: message
    size, answers held for one write, idle time, open streams (server flags `--ws-*`).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem]
    """

    kwargs = _get_kwargs()

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
) -> Any | Problem | None:
    """A WebSocket stream of compute requests.

     Upgrades to a WebSocket. Each text message is one request `{"id": any, "op": "fk" | "ik" |
    "jacobian" | "velocity" | "dynamics" | "collision" | "workspace" | "trajectory" | "simulate" |
    "calibrate", "body": {...}}` with `body` the POST body of that endpoint; answers come in order as
    `{"id", "status", "body"}` (the HTTP status and the answer or problem+json the POST would have had;
    answers are JSON, so a `format` asking for a picture or CSV is a 422 at `/format`). An `ik` request
    without `seed` is seeded by the stream's previous solution for the same arm (its `closest` after a
    failure). A malformed message is answered with its problem and the stream goes on. Bounded: message
    size, answers held for one write, idle time, open streams (server flags `--ws-*`).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
        )
    ).parsed
