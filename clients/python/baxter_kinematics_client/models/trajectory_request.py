from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.angle_unit import AngleUnit
from ..models.arm_selection import ArmSelection
from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..models.on_collision import OnCollision
from ..models.output_format import OutputFormat
from ..models.path_kind import PathKind
from ..models.profile_name import ProfileName
from ..models.trajectory_include import TrajectoryInclude
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.both_arms_by_arm import BothArmsByArm
    from ..models.both_arms_joint_state import BothArmsJointState
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2
    from ..models.model_patch import ModelPatch
    from ..models.object_input import ObjectInput
    from ..models.payload_in import PayloadIn
    from ..models.payload_per_arm import PayloadPerArm
    from ..models.per_joint_schema_type_1_type_1 import PerJointSchemaType1Type1
    from ..models.per_joint_schema_type_1_type_2 import PerJointSchemaType1Type2
    from ..models.pose_in import PoseIn
    from ..models.pose_per_arm import PosePerArm
    from ..models.waypoint_schema_type_0_type_1 import WaypointSchemaType0Type1
    from ..models.waypoint_schema_type_0_type_2 import WaypointSchemaType0Type2
    from ..models.waypoint_schema_type_1 import WaypointSchemaType1


T = TypeVar("T", bound="TrajectoryRequest")


@_attrs_define
class TrajectoryRequest:
    """A trajectory request.

    Example:
        {'dt': 0.05, 'include': ['torques'], 'profile': 'quintic', 'waypoints': [[0.0, -0.55, 0.0, 0.75, 0.0, 1.26,
            0.0], {'e0': 0.2, 'e1': 1.2, 's0': 0.6, 's1': -0.3, 'w0': -0.4, 'w1': 1.0, 'w2': 0.5}]}

    Attributes:
        waypoints (list[list[float] | WaypointSchemaType0Type1 | WaypointSchemaType0Type2 | WaypointSchemaType1]): The
            waypoints, at least 2, passed through in order (at rest).
        arm (ArmSelection | Unset): The `arm` of a request: one arm, or `both` (only where an endpoint says so;
            elsewhere 422).
        frame (FrameName | Unset): The frame poses are expressed in.
        model (ModelName | Unset): The kinematic model.
        angle_unit (AngleUnit | Unset): The unit of every angle in a request and its response.
        check_limits (bool | Unset): Reject joint values outside the URDF limits (default true).
        tool (PoseIn | PosePerArm | Unset): A pose input, or (with `"arm": "both"`) one per arm: a tool, an IK target.
        calibration (ModelPatch | Unset): A calibrated arm as a request sends it back in `calibration` (`/fk`, `/ik`,
            `/jacobian`,
            `/velocity`, `/dynamics`, `/trajectory`): the arm's whole kinematic geometry, in m and rad
            whatever the request's `angle_unit`.
        check_collisions (bool | Unset): Check the whole motion for collisions (default false): against the robot's own
            body,
            `other_arm`, the head at `head_pan`, `obstacles` and `attached` objects, with `padding`.
            The answer then has `collisions` and `collision_free`; a Cartesian path stops before a
            collision (`stopped_by.reason` `collision`).
        on_collision (None | OnCollision | Unset):
        other_arm (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
        allowed_pairs (list[list[str]] | Unset): Pairs not checked: link, obstacle or attached-object names.
        head_pan (float | None | Unset): The head's pan angle (angle unit; default 0).
        obstacles (list[ObjectInput] | Unset): Obstacles fixed in the base frame (at most 64), checked against the
            moving links and
            attached objects.
        attached (list[ObjectInput] | Unset): Objects held in a hand (at most 8), checked against everything but their
            own gripper.
        padding (float | None | Unset): Growth of every robot shape \\[m\\] (default 0, at most 10).
        profile (None | ProfileName | Unset):
        durations (list[float] | None | Unset): Duration of each segment \\[s\\], one per pair of waypoints. Without it
            every segment takes
            the shortest time that keeps each joint within `velocity_scale` × its URDF velocity limit
            and `max_acceleration`.
        max_acceleration (float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset):
        velocity_scale (float | None | Unset): Fraction of the URDF velocity limits used for timing, in (0, 1] (default
            1).
        dt (float | None | Unset): Sampling step \\[s\\] (default 0.01; at least 1e-4; at most 20000 samples).
        include (list[TrajectoryInclude] | Unset): Extra outputs: `"torques"` (inverse dynamics along the path, effort
            checks),
            `"cartesian"` (the end-effector path).
        gravity (list[float] | None | Unset): Gravity for the torques \\[m/s², axes of `frame`\\] (default `[0, 0,
            -9.81]` in the base
            frame).
        payload (None | PayloadIn | PayloadPerArm | Unset):
        seed (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
        format_ (None | OutputFormat | Unset):
        path (PathKind | Unset): The kind of path.
        max_deviation (float | Unset): `time_optimal` only: the largest distance of a blend from its waypoint (angle
            unit,
            joint-space Euclidean norm; default 0.1 rad; 0 stops at every waypoint).
        effort_limits (bool | Unset): `time_optimal` only: also keep the rigid-body torques (with `gravity` and
            `payload`)
            within the URDF effort limits. The URDF does not model the springs on Baxter's S1 joints,
            so s1's gravity torque is larger here than the real motor's.
        relative_pose (None | PoseIn | Unset):
        start (BothArmsByArm | BothArmsJointState | JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None
            | Unset):
        max_linear_speed (float | Unset): `cartesian` only: cap on the end-effector's linear speed \\[m/s\\] (default
            0.25).
        max_angular_speed (float | Unset): `cartesian` only: cap on its angular speed (angle unit/s; default 1 rad/s).
        resolution (float | Unset): `cartesian` only: the largest linear step between IK samples \\[m\\] (default 0.001,
            at
            least 1e-4).
        angular_resolution (float | Unset): `cartesian` only: the largest angular step between IK samples (angle unit;
            default 0.5°).
        jerk_limit (float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset):
    """

    waypoints: list[list[float] | WaypointSchemaType0Type1 | WaypointSchemaType0Type2 | WaypointSchemaType1]
    arm: ArmSelection | Unset = UNSET
    frame: FrameName | Unset = UNSET
    model: ModelName | Unset = UNSET
    angle_unit: AngleUnit | Unset = UNSET
    check_limits: bool | Unset = UNSET
    tool: PoseIn | PosePerArm | Unset = UNSET
    calibration: ModelPatch | Unset = UNSET
    check_collisions: bool | Unset = UNSET
    on_collision: None | OnCollision | Unset = UNSET
    other_arm: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    allowed_pairs: list[list[str]] | Unset = UNSET
    head_pan: float | None | Unset = UNSET
    obstacles: list[ObjectInput] | Unset = UNSET
    attached: list[ObjectInput] | Unset = UNSET
    padding: float | None | Unset = UNSET
    profile: None | ProfileName | Unset = UNSET
    durations: list[float] | None | Unset = UNSET
    max_acceleration: float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset = UNSET
    velocity_scale: float | None | Unset = UNSET
    dt: float | None | Unset = UNSET
    include: list[TrajectoryInclude] | Unset = UNSET
    gravity: list[float] | None | Unset = UNSET
    payload: None | PayloadIn | PayloadPerArm | Unset = UNSET
    seed: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    format_: None | OutputFormat | Unset = UNSET
    path: PathKind | Unset = UNSET
    max_deviation: float | Unset = UNSET
    effort_limits: bool | Unset = UNSET
    relative_pose: None | PoseIn | Unset = UNSET
    start: (
        BothArmsByArm
        | BothArmsJointState
        | JointVectorSchemaType1
        | JointVectorSchemaType2
        | list[float]
        | None
        | Unset
    ) = UNSET
    max_linear_speed: float | Unset = UNSET
    max_angular_speed: float | Unset = UNSET
    resolution: float | Unset = UNSET
    angular_resolution: float | Unset = UNSET
    jerk_limit: float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.both_arms_by_arm import BothArmsByArm  # noqa: PLC0415
        from ..models.both_arms_joint_state import BothArmsJointState  # noqa: PLC0415
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.payload_in import PayloadIn  # noqa: PLC0415
        from ..models.payload_per_arm import PayloadPerArm  # noqa: PLC0415
        from ..models.per_joint_schema_type_1_type_1 import PerJointSchemaType1Type1  # noqa: PLC0415
        from ..models.per_joint_schema_type_1_type_2 import PerJointSchemaType1Type2  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.waypoint_schema_type_0_type_1 import WaypointSchemaType0Type1  # noqa: PLC0415
        from ..models.waypoint_schema_type_0_type_2 import WaypointSchemaType0Type2  # noqa: PLC0415

        waypoints = []
        for waypoints_item_data in self.waypoints:
            waypoints_item: dict[str, Any] | list[float]
            if isinstance(waypoints_item_data, list):
                waypoints_item = waypoints_item_data

            elif isinstance(waypoints_item_data, WaypointSchemaType0Type1):
                waypoints_item = waypoints_item_data.to_dict()
            elif isinstance(waypoints_item_data, WaypointSchemaType0Type2):
                waypoints_item = waypoints_item_data.to_dict()
            else:
                waypoints_item = waypoints_item_data.to_dict()

            waypoints.append(waypoints_item)

        arm: str | Unset = UNSET
        if not isinstance(self.arm, Unset):
            arm = self.arm.value

        frame: str | Unset = UNSET
        if not isinstance(self.frame, Unset):
            frame = self.frame.value

        model: str | Unset = UNSET
        if not isinstance(self.model, Unset):
            model = self.model.value

        angle_unit: str | Unset = UNSET
        if not isinstance(self.angle_unit, Unset):
            angle_unit = self.angle_unit.value

        check_limits = self.check_limits

        tool: dict[str, Any] | Unset
        if isinstance(self.tool, Unset):
            tool = UNSET
        elif isinstance(self.tool, PoseIn):
            tool = self.tool.to_dict()
        else:
            tool = self.tool.to_dict()

        calibration: dict[str, Any] | Unset = UNSET
        if not isinstance(self.calibration, Unset):
            calibration = self.calibration.to_dict()

        check_collisions = self.check_collisions

        on_collision: None | str | Unset
        if isinstance(self.on_collision, Unset):
            on_collision = UNSET
        elif isinstance(self.on_collision, OnCollision):
            on_collision = self.on_collision.value
        else:
            on_collision = self.on_collision

        other_arm: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.other_arm, Unset):
            other_arm = UNSET
        elif isinstance(self.other_arm, list):
            other_arm = self.other_arm

        elif isinstance(self.other_arm, JointVectorSchemaType1):
            other_arm = self.other_arm.to_dict()
        elif isinstance(self.other_arm, JointVectorSchemaType2):
            other_arm = self.other_arm.to_dict()
        else:
            other_arm = self.other_arm

        allowed_pairs: list[list[str]] | Unset = UNSET
        if not isinstance(self.allowed_pairs, Unset):
            allowed_pairs = []
            for allowed_pairs_item_data in self.allowed_pairs:
                allowed_pairs_item = allowed_pairs_item_data

                allowed_pairs.append(allowed_pairs_item)

        head_pan: float | None | Unset
        if isinstance(self.head_pan, Unset):
            head_pan = UNSET
        else:
            head_pan = self.head_pan

        obstacles: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.obstacles, Unset):
            obstacles = []
            for obstacles_item_data in self.obstacles:
                obstacles_item = obstacles_item_data.to_dict()
                obstacles.append(obstacles_item)

        attached: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.attached, Unset):
            attached = []
            for attached_item_data in self.attached:
                attached_item = attached_item_data.to_dict()
                attached.append(attached_item)

        padding: float | None | Unset
        if isinstance(self.padding, Unset):
            padding = UNSET
        else:
            padding = self.padding

        profile: None | str | Unset
        if isinstance(self.profile, Unset):
            profile = UNSET
        elif isinstance(self.profile, ProfileName):
            profile = self.profile.value
        else:
            profile = self.profile

        durations: list[float] | None | Unset
        if isinstance(self.durations, Unset):
            durations = UNSET
        elif isinstance(self.durations, list):
            durations = self.durations

        else:
            durations = self.durations

        max_acceleration: dict[str, Any] | float | list[float] | None | Unset
        if isinstance(self.max_acceleration, Unset):
            max_acceleration = UNSET
        elif isinstance(self.max_acceleration, list):
            max_acceleration = self.max_acceleration

        elif isinstance(self.max_acceleration, PerJointSchemaType1Type1):
            max_acceleration = self.max_acceleration.to_dict()
        elif isinstance(self.max_acceleration, PerJointSchemaType1Type2):
            max_acceleration = self.max_acceleration.to_dict()
        else:
            max_acceleration = self.max_acceleration

        velocity_scale: float | None | Unset
        if isinstance(self.velocity_scale, Unset):
            velocity_scale = UNSET
        else:
            velocity_scale = self.velocity_scale

        dt: float | None | Unset
        if isinstance(self.dt, Unset):
            dt = UNSET
        else:
            dt = self.dt

        include: list[str] | Unset = UNSET
        if not isinstance(self.include, Unset):
            include = []
            for include_item_data in self.include:
                include_item = include_item_data.value
                include.append(include_item)

        gravity: list[float] | None | Unset
        if isinstance(self.gravity, Unset):
            gravity = UNSET
        elif isinstance(self.gravity, list):
            gravity = self.gravity

        else:
            gravity = self.gravity

        payload: dict[str, Any] | None | Unset
        if isinstance(self.payload, Unset):
            payload = UNSET
        elif isinstance(self.payload, PayloadIn):
            payload = self.payload.to_dict()
        elif isinstance(self.payload, PayloadPerArm):
            payload = self.payload.to_dict()
        else:
            payload = self.payload

        seed: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.seed, Unset):
            seed = UNSET
        elif isinstance(self.seed, list):
            seed = self.seed

        elif isinstance(self.seed, JointVectorSchemaType1):
            seed = self.seed.to_dict()
        elif isinstance(self.seed, JointVectorSchemaType2):
            seed = self.seed.to_dict()
        else:
            seed = self.seed

        format_: None | str | Unset
        if isinstance(self.format_, Unset):
            format_ = UNSET
        elif isinstance(self.format_, OutputFormat):
            format_ = self.format_.value
        else:
            format_ = self.format_

        path: str | Unset = UNSET
        if not isinstance(self.path, Unset):
            path = self.path.value

        max_deviation = self.max_deviation

        effort_limits = self.effort_limits

        relative_pose: dict[str, Any] | None | Unset
        if isinstance(self.relative_pose, Unset):
            relative_pose = UNSET
        elif isinstance(self.relative_pose, PoseIn):
            relative_pose = self.relative_pose.to_dict()
        else:
            relative_pose = self.relative_pose

        start: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.start, Unset):
            start = UNSET
        elif isinstance(self.start, list):
            start = self.start

        elif isinstance(self.start, JointVectorSchemaType1):
            start = self.start.to_dict()
        elif isinstance(self.start, JointVectorSchemaType2):
            start = self.start.to_dict()
        elif isinstance(self.start, BothArmsByArm):
            start = self.start.to_dict()
        elif isinstance(self.start, BothArmsJointState):
            start = self.start.to_dict()
        else:
            start = self.start

        max_linear_speed = self.max_linear_speed

        max_angular_speed = self.max_angular_speed

        resolution = self.resolution

        angular_resolution = self.angular_resolution

        jerk_limit: dict[str, Any] | float | list[float] | None | Unset
        if isinstance(self.jerk_limit, Unset):
            jerk_limit = UNSET
        elif isinstance(self.jerk_limit, list):
            jerk_limit = self.jerk_limit

        elif isinstance(self.jerk_limit, PerJointSchemaType1Type1):
            jerk_limit = self.jerk_limit.to_dict()
        elif isinstance(self.jerk_limit, PerJointSchemaType1Type2):
            jerk_limit = self.jerk_limit.to_dict()
        else:
            jerk_limit = self.jerk_limit

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "waypoints": waypoints,
            }
        )
        if arm is not UNSET:
            field_dict["arm"] = arm
        if frame is not UNSET:
            field_dict["frame"] = frame
        if model is not UNSET:
            field_dict["model"] = model
        if angle_unit is not UNSET:
            field_dict["angle_unit"] = angle_unit
        if check_limits is not UNSET:
            field_dict["check_limits"] = check_limits
        if tool is not UNSET:
            field_dict["tool"] = tool
        if calibration is not UNSET:
            field_dict["calibration"] = calibration
        if check_collisions is not UNSET:
            field_dict["check_collisions"] = check_collisions
        if on_collision is not UNSET:
            field_dict["on_collision"] = on_collision
        if other_arm is not UNSET:
            field_dict["other_arm"] = other_arm
        if allowed_pairs is not UNSET:
            field_dict["allowed_pairs"] = allowed_pairs
        if head_pan is not UNSET:
            field_dict["head_pan"] = head_pan
        if obstacles is not UNSET:
            field_dict["obstacles"] = obstacles
        if attached is not UNSET:
            field_dict["attached"] = attached
        if padding is not UNSET:
            field_dict["padding"] = padding
        if profile is not UNSET:
            field_dict["profile"] = profile
        if durations is not UNSET:
            field_dict["durations"] = durations
        if max_acceleration is not UNSET:
            field_dict["max_acceleration"] = max_acceleration
        if velocity_scale is not UNSET:
            field_dict["velocity_scale"] = velocity_scale
        if dt is not UNSET:
            field_dict["dt"] = dt
        if include is not UNSET:
            field_dict["include"] = include
        if gravity is not UNSET:
            field_dict["gravity"] = gravity
        if payload is not UNSET:
            field_dict["payload"] = payload
        if seed is not UNSET:
            field_dict["seed"] = seed
        if format_ is not UNSET:
            field_dict["format"] = format_
        if path is not UNSET:
            field_dict["path"] = path
        if max_deviation is not UNSET:
            field_dict["max_deviation"] = max_deviation
        if effort_limits is not UNSET:
            field_dict["effort_limits"] = effort_limits
        if relative_pose is not UNSET:
            field_dict["relative_pose"] = relative_pose
        if start is not UNSET:
            field_dict["start"] = start
        if max_linear_speed is not UNSET:
            field_dict["max_linear_speed"] = max_linear_speed
        if max_angular_speed is not UNSET:
            field_dict["max_angular_speed"] = max_angular_speed
        if resolution is not UNSET:
            field_dict["resolution"] = resolution
        if angular_resolution is not UNSET:
            field_dict["angular_resolution"] = angular_resolution
        if jerk_limit is not UNSET:
            field_dict["jerk_limit"] = jerk_limit

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.both_arms_by_arm import BothArmsByArm  # noqa: PLC0415
        from ..models.both_arms_joint_state import BothArmsJointState  # noqa: PLC0415
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.model_patch import ModelPatch  # noqa: PLC0415
        from ..models.object_input import ObjectInput  # noqa: PLC0415
        from ..models.payload_in import PayloadIn  # noqa: PLC0415
        from ..models.payload_per_arm import PayloadPerArm  # noqa: PLC0415
        from ..models.per_joint_schema_type_1_type_1 import PerJointSchemaType1Type1  # noqa: PLC0415
        from ..models.per_joint_schema_type_1_type_2 import PerJointSchemaType1Type2  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.pose_per_arm import PosePerArm  # noqa: PLC0415
        from ..models.waypoint_schema_type_0_type_1 import WaypointSchemaType0Type1  # noqa: PLC0415
        from ..models.waypoint_schema_type_0_type_2 import WaypointSchemaType0Type2  # noqa: PLC0415
        from ..models.waypoint_schema_type_1 import WaypointSchemaType1  # noqa: PLC0415

        d = dict(src_dict)
        waypoints = []
        _waypoints = d.pop("waypoints")
        for waypoints_item_data in _waypoints:

            def _parse_waypoints_item(
                data: object,
            ) -> list[float] | WaypointSchemaType0Type1 | WaypointSchemaType0Type2 | WaypointSchemaType1:
                try:
                    if not isinstance(data, list):
                        raise TypeError()
                    componentsschemas_waypoint_schema_type_0_type_0 = cast(list[float], data)

                    return componentsschemas_waypoint_schema_type_0_type_0
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_waypoint_schema_type_0_type_1 = WaypointSchemaType0Type1.from_dict(data)

                    return componentsschemas_waypoint_schema_type_0_type_1
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_waypoint_schema_type_0_type_2 = WaypointSchemaType0Type2.from_dict(data)

                    return componentsschemas_waypoint_schema_type_0_type_2
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_waypoint_schema_type_1 = WaypointSchemaType1.from_dict(data)

                return componentsschemas_waypoint_schema_type_1

            waypoints_item = _parse_waypoints_item(waypoints_item_data)

            waypoints.append(waypoints_item)

        _arm = d.pop("arm", UNSET)
        arm: ArmSelection | Unset
        if isinstance(_arm, Unset):
            arm = UNSET
        else:
            arm = ArmSelection(_arm)

        _frame = d.pop("frame", UNSET)
        frame: FrameName | Unset
        if isinstance(_frame, Unset):
            frame = UNSET
        else:
            frame = FrameName(_frame)

        _model = d.pop("model", UNSET)
        model: ModelName | Unset
        if isinstance(_model, Unset):
            model = UNSET
        else:
            model = ModelName(_model)

        _angle_unit = d.pop("angle_unit", UNSET)
        angle_unit: AngleUnit | Unset
        if isinstance(_angle_unit, Unset):
            angle_unit = UNSET
        else:
            angle_unit = AngleUnit(_angle_unit)

        check_limits = d.pop("check_limits", UNSET)

        def _parse_tool(data: object) -> PoseIn | PosePerArm | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_pose_or_per_arm_type_0 = PoseIn.from_dict(data)

                return componentsschemas_pose_or_per_arm_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_pose_or_per_arm_type_1 = PosePerArm.from_dict(data)

            return componentsschemas_pose_or_per_arm_type_1

        tool = _parse_tool(d.pop("tool", UNSET))

        _calibration = d.pop("calibration", UNSET)
        calibration: ModelPatch | Unset
        if isinstance(_calibration, Unset):
            calibration = UNSET
        else:
            calibration = ModelPatch.from_dict(_calibration)

        check_collisions = d.pop("check_collisions", UNSET)

        def _parse_on_collision(data: object) -> None | OnCollision | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                on_collision_type_0 = OnCollision(data)

                return on_collision_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OnCollision | Unset, data)

        on_collision = _parse_on_collision(d.pop("on_collision", UNSET))

        def _parse_other_arm(
            data: object,
        ) -> JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_0 = cast(list[float], data)

                return componentsschemas_joint_vector_schema_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_1 = JointVectorSchemaType1.from_dict(data)

                return componentsschemas_joint_vector_schema_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_2 = JointVectorSchemaType2.from_dict(data)

                return componentsschemas_joint_vector_schema_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset, data)

        other_arm = _parse_other_arm(d.pop("other_arm", UNSET))

        _allowed_pairs = d.pop("allowed_pairs", UNSET)
        allowed_pairs: list[list[str]] | Unset = UNSET
        if _allowed_pairs is not UNSET:
            allowed_pairs = []
            for allowed_pairs_item_data in _allowed_pairs:
                allowed_pairs_item = cast(list[str], allowed_pairs_item_data)

                allowed_pairs.append(allowed_pairs_item)

        def _parse_head_pan(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        head_pan = _parse_head_pan(d.pop("head_pan", UNSET))

        _obstacles = d.pop("obstacles", UNSET)
        obstacles: list[ObjectInput] | Unset = UNSET
        if _obstacles is not UNSET:
            obstacles = []
            for obstacles_item_data in _obstacles:
                obstacles_item = ObjectInput.from_dict(obstacles_item_data)

                obstacles.append(obstacles_item)

        _attached = d.pop("attached", UNSET)
        attached: list[ObjectInput] | Unset = UNSET
        if _attached is not UNSET:
            attached = []
            for attached_item_data in _attached:
                attached_item = ObjectInput.from_dict(attached_item_data)

                attached.append(attached_item)

        def _parse_padding(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        padding = _parse_padding(d.pop("padding", UNSET))

        def _parse_profile(data: object) -> None | ProfileName | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                profile_type_0 = ProfileName(data)

                return profile_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ProfileName | Unset, data)

        profile = _parse_profile(d.pop("profile", UNSET))

        def _parse_durations(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                durations_type_0 = cast(list[float], data)

                return durations_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        durations = _parse_durations(d.pop("durations", UNSET))

        def _parse_max_acceleration(
            data: object,
        ) -> float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_0 = cast(list[float], data)

                return componentsschemas_per_joint_schema_type_1_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_1 = PerJointSchemaType1Type1.from_dict(data)

                return componentsschemas_per_joint_schema_type_1_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_2 = PerJointSchemaType1Type2.from_dict(data)

                return componentsschemas_per_joint_schema_type_1_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset, data)

        max_acceleration = _parse_max_acceleration(d.pop("max_acceleration", UNSET))

        def _parse_velocity_scale(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        velocity_scale = _parse_velocity_scale(d.pop("velocity_scale", UNSET))

        def _parse_dt(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        dt = _parse_dt(d.pop("dt", UNSET))

        _include = d.pop("include", UNSET)
        include: list[TrajectoryInclude] | Unset = UNSET
        if _include is not UNSET:
            include = []
            for include_item_data in _include:
                include_item = TrajectoryInclude(include_item_data)

                include.append(include_item)

        def _parse_gravity(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                gravity_type_0 = cast(list[float], data)

                return gravity_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        gravity = _parse_gravity(d.pop("gravity", UNSET))

        def _parse_payload(data: object) -> None | PayloadIn | PayloadPerArm | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_payload_or_per_arm_type_0 = PayloadIn.from_dict(data)

                return componentsschemas_payload_or_per_arm_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_payload_or_per_arm_type_1 = PayloadPerArm.from_dict(data)

                return componentsschemas_payload_or_per_arm_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PayloadIn | PayloadPerArm | Unset, data)

        payload = _parse_payload(d.pop("payload", UNSET))

        def _parse_seed(data: object) -> JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_0 = cast(list[float], data)

                return componentsschemas_joint_vector_schema_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_1 = JointVectorSchemaType1.from_dict(data)

                return componentsschemas_joint_vector_schema_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_2 = JointVectorSchemaType2.from_dict(data)

                return componentsschemas_joint_vector_schema_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset, data)

        seed = _parse_seed(d.pop("seed", UNSET))

        def _parse_format_(data: object) -> None | OutputFormat | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                format_type_0 = OutputFormat(data)

                return format_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OutputFormat | Unset, data)

        format_ = _parse_format_(d.pop("format", UNSET))

        _path = d.pop("path", UNSET)
        path: PathKind | Unset
        if isinstance(_path, Unset):
            path = UNSET
        else:
            path = PathKind(_path)

        max_deviation = d.pop("max_deviation", UNSET)

        effort_limits = d.pop("effort_limits", UNSET)

        def _parse_relative_pose(data: object) -> None | PoseIn | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                relative_pose_type_0 = PoseIn.from_dict(data)

                return relative_pose_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PoseIn | Unset, data)

        relative_pose = _parse_relative_pose(d.pop("relative_pose", UNSET))

        def _parse_start(
            data: object,
        ) -> (
            BothArmsByArm
            | BothArmsJointState
            | JointVectorSchemaType1
            | JointVectorSchemaType2
            | list[float]
            | None
            | Unset
        ):
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_0 = cast(list[float], data)

                return componentsschemas_joint_vector_schema_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_1 = JointVectorSchemaType1.from_dict(data)

                return componentsschemas_joint_vector_schema_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_2 = JointVectorSchemaType2.from_dict(data)

                return componentsschemas_joint_vector_schema_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_both_arms_both_arms_by_arm = BothArmsByArm.from_dict(data)

                return componentsschemas_both_arms_both_arms_by_arm
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_both_arms_both_arms_joint_state = BothArmsJointState.from_dict(data)

                return componentsschemas_both_arms_both_arms_joint_state
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(
                BothArmsByArm
                | BothArmsJointState
                | JointVectorSchemaType1
                | JointVectorSchemaType2
                | list[float]
                | None
                | Unset,
                data,
            )

        start = _parse_start(d.pop("start", UNSET))

        max_linear_speed = d.pop("max_linear_speed", UNSET)

        max_angular_speed = d.pop("max_angular_speed", UNSET)

        resolution = d.pop("resolution", UNSET)

        angular_resolution = d.pop("angular_resolution", UNSET)

        def _parse_jerk_limit(
            data: object,
        ) -> float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_0 = cast(list[float], data)

                return componentsschemas_per_joint_schema_type_1_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_1 = PerJointSchemaType1Type1.from_dict(data)

                return componentsschemas_per_joint_schema_type_1_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_2 = PerJointSchemaType1Type2.from_dict(data)

                return componentsschemas_per_joint_schema_type_1_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset, data)

        jerk_limit = _parse_jerk_limit(d.pop("jerk_limit", UNSET))

        trajectory_request = cls(
            waypoints=waypoints,
            arm=arm,
            frame=frame,
            model=model,
            angle_unit=angle_unit,
            check_limits=check_limits,
            tool=tool,
            calibration=calibration,
            check_collisions=check_collisions,
            on_collision=on_collision,
            other_arm=other_arm,
            allowed_pairs=allowed_pairs,
            head_pan=head_pan,
            obstacles=obstacles,
            attached=attached,
            padding=padding,
            profile=profile,
            durations=durations,
            max_acceleration=max_acceleration,
            velocity_scale=velocity_scale,
            dt=dt,
            include=include,
            gravity=gravity,
            payload=payload,
            seed=seed,
            format_=format_,
            path=path,
            max_deviation=max_deviation,
            effort_limits=effort_limits,
            relative_pose=relative_pose,
            start=start,
            max_linear_speed=max_linear_speed,
            max_angular_speed=max_angular_speed,
            resolution=resolution,
            angular_resolution=angular_resolution,
            jerk_limit=jerk_limit,
        )

        trajectory_request.additional_properties = d
        return trajectory_request

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
