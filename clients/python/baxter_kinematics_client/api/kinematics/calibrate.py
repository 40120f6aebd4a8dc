from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.calibrate_request import CalibrateRequest
from ...models.calibrate_response import CalibrateResponse
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    *,
    body: CalibrateRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/calibrate",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> CalibrateResponse | Problem | None:
    if response.status_code == 200:
        response_200 = CalibrateResponse.from_dict(response.json())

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
) -> Response[CalibrateResponse | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: CalibrateRequest,
) -> Response[CalibrateResponse | Problem]:
    """Kinematic calibration.

     From measured positions of a point on the hand (in the base frame or a tracker's), the
    arm's kinematic errors: encoder offsets, every identifiable length and angle, the mount's
    pose, the point and the tracker's pose. The answer gives each parameter with its standard
    error and identifiability, what the data cannot tell apart, residuals before and after,
    outliers, held-out accuracy, and the calibrated arm as a DH table, URDF text and a
    `model_patch` that other endpoints take as `calibration`.

    With `"format": "svg"` or `"png"` (or an `Accept: image/svg+xml` / `image/png` header) the
    answer is the figure of each measurement's position error before and after, on a log scale.

    Args:
        body (CalibrateRequest): A calibration request.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CalibrateResponse | Problem]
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
    body: CalibrateRequest,
) -> CalibrateResponse | Problem | None:
    """Kinematic calibration.

     From measured positions of a point on the hand (in the base frame or a tracker's), the
    arm's kinematic errors: encoder offsets, every identifiable length and angle, the mount's
    pose, the point and the tracker's pose. The answer gives each parameter with its standard
    error and identifiability, what the data cannot tell apart, residuals before and after,
    outliers, held-out accuracy, and the calibrated arm as a DH table, URDF text and a
    `model_patch` that other endpoints take as `calibration`.

    With `"format": "svg"` or `"png"` (or an `Accept: image/svg+xml` / `image/png` header) the
    answer is the figure of each measurement's position error before and after, on a log scale.

    Args:
        body (CalibrateRequest): A calibration request.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CalibrateResponse | Problem
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: CalibrateRequest,
) -> Response[CalibrateResponse | Problem]:
    """Kinematic calibration.

     From measured positions of a point on the hand (in the base frame or a tracker's), the
    arm's kinematic errors: encoder offsets, every identifiable length and angle, the mount's
    pose, the point and the tracker's pose. The answer gives each parameter with its standard
    error and identifiability, what the data cannot tell apart, residuals before and after,
    outliers, held-out accuracy, and the calibrated arm as a DH table, URDF text and a
    `model_patch` that other endpoints take as `calibration`.

    With `"format": "svg"` or `"png"` (or an `Accept: image/svg+xml` / `image/png` header) the
    answer is the figure of each measurement's position error before and after, on a log scale.

    Args:
        body (CalibrateRequest): A calibration request.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CalibrateResponse | Problem]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: CalibrateRequest,
) -> CalibrateResponse | Problem | None:
    """Kinematic calibration.

     From measured positions of a point on the hand (in the base frame or a tracker's), the
    arm's kinematic errors: encoder offsets, every identifiable length and angle, the mount's
    pose, the point and the tracker's pose. The answer gives each parameter with its standard
    error and identifiability, what the data cannot tell apart, residuals before and after,
    outliers, held-out accuracy, and the calibrated arm as a DH table, URDF text and a
    `model_patch` that other endpoints take as `calibration`.

    With `"format": "svg"` or `"png"` (or an `Accept: image/svg+xml` / `image/png` header) the
    answer is the figure of each measurement's position error before and after, on a log scale.

    Args:
        body (CalibrateRequest): A calibration request.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CalibrateResponse | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
