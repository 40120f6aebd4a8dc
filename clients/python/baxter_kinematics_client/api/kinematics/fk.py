from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.fk_batch_response import FkBatchResponse
from ...models.fk_both_batch_response import FkBothBatchResponse
from ...models.fk_both_single_response import FkBothSingleResponse
from ...models.fk_request import FkRequest
from ...models.fk_single_response import FkSingleResponse
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    *,
    body: FkRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/fk",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> FkBatchResponse | FkBothBatchResponse | FkBothSingleResponse | FkSingleResponse | Problem | None:
    if response.status_code == 200:

        def _parse_response_200(
            data: object,
        ) -> FkBatchResponse | FkBothBatchResponse | FkBothSingleResponse | FkSingleResponse:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_fk_response_type_0 = FkSingleResponse.from_dict(data)

                return componentsschemas_fk_response_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_fk_response_type_1 = FkBatchResponse.from_dict(data)

                return componentsschemas_fk_response_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_fk_both_response_type_0 = FkBothSingleResponse.from_dict(data)

                return componentsschemas_fk_both_response_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_fk_both_response_type_1 = FkBothBatchResponse.from_dict(data)

            return componentsschemas_fk_both_response_type_1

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
) -> Response[FkBatchResponse | FkBothBatchResponse | FkBothSingleResponse | FkSingleResponse | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: FkRequest,
) -> Response[FkBatchResponse | FkBothBatchResponse | FkBothSingleResponse | FkSingleResponse | Problem]:
    """Forward kinematics.

     The end-effector pose for one joint vector (`joints`) or many (`configurations`), in the
    base, arm-mount or shoulder frame, with the exact URDF model or the paper's DH table.

    Args:
        body (FkRequest): A forward kinematics request: `joints` (one configuration) or
            `configurations` (a batch). Example: {'arm': 'left', 'joints': {'e0': 0.0, 'e1': 0.75,
            's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26, 'w2': 0.0}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[FkBatchResponse | FkBothBatchResponse | FkBothSingleResponse | FkSingleResponse | Problem]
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
    body: FkRequest,
) -> FkBatchResponse | FkBothBatchResponse | FkBothSingleResponse | FkSingleResponse | Problem | None:
    """Forward kinematics.

     The end-effector pose for one joint vector (`joints`) or many (`configurations`), in the
    base, arm-mount or shoulder frame, with the exact URDF model or the paper's DH table.

    Args:
        body (FkRequest): A forward kinematics request: `joints` (one configuration) or
            `configurations` (a batch). Example: {'arm': 'left', 'joints': {'e0': 0.0, 'e1': 0.75,
            's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26, 'w2': 0.0}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        FkBatchResponse | FkBothBatchResponse | FkBothSingleResponse | FkSingleResponse | Problem
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: FkRequest,
) -> Response[FkBatchResponse | FkBothBatchResponse | FkBothSingleResponse | FkSingleResponse | Problem]:
    """Forward kinematics.

     The end-effector pose for one joint vector (`joints`) or many (`configurations`), in the
    base, arm-mount or shoulder frame, with the exact URDF model or the paper's DH table.

    Args:
        body (FkRequest): A forward kinematics request: `joints` (one configuration) or
            `configurations` (a batch). Example: {'arm': 'left', 'joints': {'e0': 0.0, 'e1': 0.75,
            's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26, 'w2': 0.0}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[FkBatchResponse | FkBothBatchResponse | FkBothSingleResponse | FkSingleResponse | Problem]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: FkRequest,
) -> FkBatchResponse | FkBothBatchResponse | FkBothSingleResponse | FkSingleResponse | Problem | None:
    """Forward kinematics.

     The end-effector pose for one joint vector (`joints`) or many (`configurations`), in the
    base, arm-mount or shoulder frame, with the exact URDF model or the paper's DH table.

    Args:
        body (FkRequest): A forward kinematics request: `joints` (one configuration) or
            `configurations` (a batch). Example: {'arm': 'left', 'joints': {'e0': 0.0, 'e1': 0.75,
            's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26, 'w2': 0.0}}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        FkBatchResponse | FkBothBatchResponse | FkBothSingleResponse | FkSingleResponse | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
