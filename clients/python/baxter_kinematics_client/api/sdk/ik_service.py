from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.ik_service_limb import IkServiceLimb
from ...models.problem import Problem
from ...models.solve_position_ik_request import SolvePositionIkRequest
from ...models.solve_position_ik_response import SolvePositionIkResponse
from ...types import Response


def _get_kwargs(
    limb: IkServiceLimb,
    *,
    body: SolvePositionIkRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/ExternalTools/{limb}/PositionKinematicsNode/IKService".format(
            limb=quote(str(limb), safe=""),
        ),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | SolvePositionIkResponse | None:
    if response.status_code == 200:
        response_200 = SolvePositionIkResponse.from_dict(response.json())

        return response_200

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())

        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())

        return response_404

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
) -> Response[Problem | SolvePositionIkResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    limb: IkServiceLimb,
    *,
    client: AuthenticatedClient,
    body: SolvePositionIkRequest,
) -> Response[Problem | SolvePositionIkResponse]:
    """The Baxter SDK's IK service (SolvePositionIK).

     The robot's ROS service `ExternalTools/<limb>/PositionKinematicsNode/IKService`
    (`baxter_core_msgs/SolvePositionIK`) in JSON, field names as in the messages: `pose_stamp`
    (PoseStamped list, `header.frame_id` `base`, the endpoint `<limb>_gripper` 0.1577 m past the hand),
    `seed_angles` (JointState list, optional), `seed_mode` (0 auto, 1 user, 2 current, 3 null-space map;
    2 and 3 act as auto here, the service being stateless). Answers `joints` (JointState list with full
    joint names), `isValid` and `result_type` (0 invalid, 1 solved from the user seed, 3 from the
    service's own seed). Each pose has a 50 ms budget over its seeds.

    Args:
        limb (IkServiceLimb): The limb of the route.
        body (SolvePositionIkRequest): The `SolvePositionIK` request. Example: {'pose_stamp':
            [{'header': {'frame_id': 'base', 'seq': 0, 'stamp': {'nsecs': 0, 'secs': 0}}, 'pose':
            {'orientation': {'w': 0.262162481772, 'x': -0.366894936773, 'y': 0.885980397775, 'z':
            0.108155782462}, 'position': {'x': 0.657579481614, 'y': 0.851981417433, 'z':
            0.0388352386502}}}], 'seed_angles': [], 'seed_mode': 0}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | SolvePositionIkResponse]
    """

    kwargs = _get_kwargs(
        limb=limb,
        body=body,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    limb: IkServiceLimb,
    *,
    client: AuthenticatedClient,
    body: SolvePositionIkRequest,
) -> Problem | SolvePositionIkResponse | None:
    """The Baxter SDK's IK service (SolvePositionIK).

     The robot's ROS service `ExternalTools/<limb>/PositionKinematicsNode/IKService`
    (`baxter_core_msgs/SolvePositionIK`) in JSON, field names as in the messages: `pose_stamp`
    (PoseStamped list, `header.frame_id` `base`, the endpoint `<limb>_gripper` 0.1577 m past the hand),
    `seed_angles` (JointState list, optional), `seed_mode` (0 auto, 1 user, 2 current, 3 null-space map;
    2 and 3 act as auto here, the service being stateless). Answers `joints` (JointState list with full
    joint names), `isValid` and `result_type` (0 invalid, 1 solved from the user seed, 3 from the
    service's own seed). Each pose has a 50 ms budget over its seeds.

    Args:
        limb (IkServiceLimb): The limb of the route.
        body (SolvePositionIkRequest): The `SolvePositionIK` request. Example: {'pose_stamp':
            [{'header': {'frame_id': 'base', 'seq': 0, 'stamp': {'nsecs': 0, 'secs': 0}}, 'pose':
            {'orientation': {'w': 0.262162481772, 'x': -0.366894936773, 'y': 0.885980397775, 'z':
            0.108155782462}, 'position': {'x': 0.657579481614, 'y': 0.851981417433, 'z':
            0.0388352386502}}}], 'seed_angles': [], 'seed_mode': 0}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | SolvePositionIkResponse
    """

    return sync_detailed(
        limb=limb,
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    limb: IkServiceLimb,
    *,
    client: AuthenticatedClient,
    body: SolvePositionIkRequest,
) -> Response[Problem | SolvePositionIkResponse]:
    """The Baxter SDK's IK service (SolvePositionIK).

     The robot's ROS service `ExternalTools/<limb>/PositionKinematicsNode/IKService`
    (`baxter_core_msgs/SolvePositionIK`) in JSON, field names as in the messages: `pose_stamp`
    (PoseStamped list, `header.frame_id` `base`, the endpoint `<limb>_gripper` 0.1577 m past the hand),
    `seed_angles` (JointState list, optional), `seed_mode` (0 auto, 1 user, 2 current, 3 null-space map;
    2 and 3 act as auto here, the service being stateless). Answers `joints` (JointState list with full
    joint names), `isValid` and `result_type` (0 invalid, 1 solved from the user seed, 3 from the
    service's own seed). Each pose has a 50 ms budget over its seeds.

    Args:
        limb (IkServiceLimb): The limb of the route.
        body (SolvePositionIkRequest): The `SolvePositionIK` request. Example: {'pose_stamp':
            [{'header': {'frame_id': 'base', 'seq': 0, 'stamp': {'nsecs': 0, 'secs': 0}}, 'pose':
            {'orientation': {'w': 0.262162481772, 'x': -0.366894936773, 'y': 0.885980397775, 'z':
            0.108155782462}, 'position': {'x': 0.657579481614, 'y': 0.851981417433, 'z':
            0.0388352386502}}}], 'seed_angles': [], 'seed_mode': 0}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | SolvePositionIkResponse]
    """

    kwargs = _get_kwargs(
        limb=limb,
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    limb: IkServiceLimb,
    *,
    client: AuthenticatedClient,
    body: SolvePositionIkRequest,
) -> Problem | SolvePositionIkResponse | None:
    """The Baxter SDK's IK service (SolvePositionIK).

     The robot's ROS service `ExternalTools/<limb>/PositionKinematicsNode/IKService`
    (`baxter_core_msgs/SolvePositionIK`) in JSON, field names as in the messages: `pose_stamp`
    (PoseStamped list, `header.frame_id` `base`, the endpoint `<limb>_gripper` 0.1577 m past the hand),
    `seed_angles` (JointState list, optional), `seed_mode` (0 auto, 1 user, 2 current, 3 null-space map;
    2 and 3 act as auto here, the service being stateless). Answers `joints` (JointState list with full
    joint names), `isValid` and `result_type` (0 invalid, 1 solved from the user seed, 3 from the
    service's own seed). Each pose has a 50 ms budget over its seeds.

    Args:
        limb (IkServiceLimb): The limb of the route.
        body (SolvePositionIkRequest): The `SolvePositionIK` request. Example: {'pose_stamp':
            [{'header': {'frame_id': 'base', 'seq': 0, 'stamp': {'nsecs': 0, 'secs': 0}}, 'pose':
            {'orientation': {'w': 0.262162481772, 'x': -0.366894936773, 'y': 0.885980397775, 'z':
            0.108155782462}, 'position': {'x': 0.657579481614, 'y': 0.851981417433, 'z':
            0.0388352386502}}}], 'seed_angles': [], 'seed_mode': 0}.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | SolvePositionIkResponse
    """

    return (
        await asyncio_detailed(
            limb=limb,
            client=client,
            body=body,
        )
    ).parsed
