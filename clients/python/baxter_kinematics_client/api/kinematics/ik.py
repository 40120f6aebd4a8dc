from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.ik_batch_response import IkBatchResponse
from ...models.ik_both_batch_response import IkBothBatchResponse
from ...models.ik_both_single_response import IkBothSingleResponse
from ...models.ik_request import IkRequest
from ...models.ik_single_response import IkSingleResponse
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    *,
    body: IkRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/ik",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> IkBatchResponse | IkBothBatchResponse | IkBothSingleResponse | IkSingleResponse | Problem | None:
    if response.status_code == 200:

        def _parse_response_200(
            data: object,
        ) -> IkBatchResponse | IkBothBatchResponse | IkBothSingleResponse | IkSingleResponse:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_ik_response_type_0 = IkSingleResponse.from_dict(data)

                return componentsschemas_ik_response_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_ik_response_type_1 = IkBatchResponse.from_dict(data)

                return componentsschemas_ik_response_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_ik_both_response_type_0 = IkBothSingleResponse.from_dict(data)

                return componentsschemas_ik_both_response_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_ik_both_response_type_1 = IkBothBatchResponse.from_dict(data)

            return componentsschemas_ik_both_response_type_1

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
) -> Response[IkBatchResponse | IkBothBatchResponse | IkBothSingleResponse | IkSingleResponse | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: IkRequest,
) -> Response[IkBatchResponse | IkBothBatchResponse | IkBothSingleResponse | IkSingleResponse | Problem]:
    """Inverse kinematics.

     Joint solutions that put the end-effector (hand or tool) at `target`, or at each of
    `targets`. The numeric solver handles full poses and positions, any fixed joints and several
    distinct solutions; the geometric one is the seed paper's closed form with its true error.
    Unreachable targets are answered with HTTP 200, `status` `no_solution` or `timeout`, and the
    closest pose reached.

    Args:
        body (IkRequest): An inverse kinematics request: `target` (one pose) or `targets` (a
            batch). Example: {'arm': 'left', 'solutions': 2, 'target': {'orientation': {'w': 0.0, 'x':
            0.0, 'y': 1.0, 'z': 0.0}, 'position': {'x': 0.64, 'y': 0.45, 'z': 0.16}}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[IkBatchResponse | IkBothBatchResponse | IkBothSingleResponse | IkSingleResponse | Problem]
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
    body: IkRequest,
) -> IkBatchResponse | IkBothBatchResponse | IkBothSingleResponse | IkSingleResponse | Problem | None:
    """Inverse kinematics.

     Joint solutions that put the end-effector (hand or tool) at `target`, or at each of
    `targets`. The numeric solver handles full poses and positions, any fixed joints and several
    distinct solutions; the geometric one is the seed paper's closed form with its true error.
    Unreachable targets are answered with HTTP 200, `status` `no_solution` or `timeout`, and the
    closest pose reached.

    Args:
        body (IkRequest): An inverse kinematics request: `target` (one pose) or `targets` (a
            batch). Example: {'arm': 'left', 'solutions': 2, 'target': {'orientation': {'w': 0.0, 'x':
            0.0, 'y': 1.0, 'z': 0.0}, 'position': {'x': 0.64, 'y': 0.45, 'z': 0.16}}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        IkBatchResponse | IkBothBatchResponse | IkBothSingleResponse | IkSingleResponse | Problem
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: IkRequest,
) -> Response[IkBatchResponse | IkBothBatchResponse | IkBothSingleResponse | IkSingleResponse | Problem]:
    """Inverse kinematics.

     Joint solutions that put the end-effector (hand or tool) at `target`, or at each of
    `targets`. The numeric solver handles full poses and positions, any fixed joints and several
    distinct solutions; the geometric one is the seed paper's closed form with its true error.
    Unreachable targets are answered with HTTP 200, `status` `no_solution` or `timeout`, and the
    closest pose reached.

    Args:
        body (IkRequest): An inverse kinematics request: `target` (one pose) or `targets` (a
            batch). Example: {'arm': 'left', 'solutions': 2, 'target': {'orientation': {'w': 0.0, 'x':
            0.0, 'y': 1.0, 'z': 0.0}, 'position': {'x': 0.64, 'y': 0.45, 'z': 0.16}}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[IkBatchResponse | IkBothBatchResponse | IkBothSingleResponse | IkSingleResponse | Problem]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: IkRequest,
) -> IkBatchResponse | IkBothBatchResponse | IkBothSingleResponse | IkSingleResponse | Problem | None:
    """Inverse kinematics.

     Joint solutions that put the end-effector (hand or tool) at `target`, or at each of
    `targets`. The numeric solver handles full poses and positions, any fixed joints and several
    distinct solutions; the geometric one is the seed paper's closed form with its true error.
    Unreachable targets are answered with HTTP 200, `status` `no_solution` or `timeout`, and the
    closest pose reached.

    Args:
        body (IkRequest): An inverse kinematics request: `target` (one pose) or `targets` (a
            batch). Example: {'arm': 'left', 'solutions': 2, 'target': {'orientation': {'w': 0.0, 'x':
            0.0, 'y': 1.0, 'z': 0.0}, 'position': {'x': 0.64, 'y': 0.45, 'z': 0.16}}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        IkBatchResponse | IkBothBatchResponse | IkBothSingleResponse | IkSingleResponse | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
