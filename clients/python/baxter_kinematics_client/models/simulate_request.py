from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.angle_unit import AngleUnit
from ..models.control_name import ControlName
from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..models.on_collision import OnCollision
from ..models.output_format import OutputFormat
from ..models.simulate_request_arm import SimulateRequestArm
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.gains_in import GainsIn
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2
    from ..models.model_patch import ModelPatch
    from ..models.object_input import ObjectInput
    from ..models.payload_in import PayloadIn
    from ..models.pose_in import PoseIn
    from ..models.pose_per_arm import PosePerArm
    from ..models.trajectory_spec_in import TrajectorySpecIn


T = TypeVar("T", bound="SimulateRequest")


@_attrs_define
class SimulateRequest:
    """A simulation request.

    Example:
        {'control': 'gravity_compensation', 'dt': 0.001, 'duration': 1.0, 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0,
            's1': -0.55, 'w0': 0.0, 'w1': 1.26, 'w2': 0.0}, 'sample_dt': 0.01}

    Attributes:
        arm (SimulateRequestArm | Unset): This endpoint computes one arm: `left` (default) or `right`.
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
        joints (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
        joint_velocities (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
        duration (float | None | Unset): Simulated time \\[s\\] (at most 60; default for a tracking controller: the
            trajectory's
            duration).
        dt (float | None | Unset): Integration step \\[s\\], in \\[1e-5, 0.05\\] (default 0.001); at most 200000 steps.
        sample_dt (float | None | Unset): Recording step \\[s\\] (rounded to a whole number of steps; default `dt`); at
            most 20000
            samples.
        control (ControlName | Unset): The controller.
        torques (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
        gains (GainsIn | None | Unset):
        trajectory (None | TrajectorySpecIn | Unset):
        gravity (list[float] | None | Unset): Gravity \\[m/s², axes of `frame`\\] (default `[0, 0, -9.81]` in the base
            frame).
        payload (None | PayloadIn | Unset):
        stops (bool | Unset): Joint position limits act as stops (default true): a joint reaching one stays on it and
            its velocity into the stop is zeroed (inelastic).
        torque_limits (bool | Unset): Clamp every control torque to the joint's URDF effort limit (default true).
        format_ (None | OutputFormat | Unset):
    """

    arm: SimulateRequestArm | Unset = UNSET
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
    joints: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    joint_velocities: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    duration: float | None | Unset = UNSET
    dt: float | None | Unset = UNSET
    sample_dt: float | None | Unset = UNSET
    control: ControlName | Unset = UNSET
    torques: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    gains: GainsIn | None | Unset = UNSET
    trajectory: None | TrajectorySpecIn | Unset = UNSET
    gravity: list[float] | None | Unset = UNSET
    payload: None | PayloadIn | Unset = UNSET
    stops: bool | Unset = UNSET
    torque_limits: bool | Unset = UNSET
    format_: None | OutputFormat | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.gains_in import GainsIn  # noqa: PLC0415
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.payload_in import PayloadIn  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.trajectory_spec_in import TrajectorySpecIn  # noqa: PLC0415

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

        joints: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.joints, Unset):
            joints = UNSET
        elif isinstance(self.joints, list):
            joints = self.joints

        elif isinstance(self.joints, JointVectorSchemaType1):
            joints = self.joints.to_dict()
        elif isinstance(self.joints, JointVectorSchemaType2):
            joints = self.joints.to_dict()
        else:
            joints = self.joints

        joint_velocities: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.joint_velocities, Unset):
            joint_velocities = UNSET
        elif isinstance(self.joint_velocities, list):
            joint_velocities = self.joint_velocities

        elif isinstance(self.joint_velocities, JointVectorSchemaType1):
            joint_velocities = self.joint_velocities.to_dict()
        elif isinstance(self.joint_velocities, JointVectorSchemaType2):
            joint_velocities = self.joint_velocities.to_dict()
        else:
            joint_velocities = self.joint_velocities

        duration: float | None | Unset
        if isinstance(self.duration, Unset):
            duration = UNSET
        else:
            duration = self.duration

        dt: float | None | Unset
        if isinstance(self.dt, Unset):
            dt = UNSET
        else:
            dt = self.dt

        sample_dt: float | None | Unset
        if isinstance(self.sample_dt, Unset):
            sample_dt = UNSET
        else:
            sample_dt = self.sample_dt

        control: str | Unset = UNSET
        if not isinstance(self.control, Unset):
            control = self.control.value

        torques: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.torques, Unset):
            torques = UNSET
        elif isinstance(self.torques, list):
            torques = self.torques

        elif isinstance(self.torques, JointVectorSchemaType1):
            torques = self.torques.to_dict()
        elif isinstance(self.torques, JointVectorSchemaType2):
            torques = self.torques.to_dict()
        else:
            torques = self.torques

        gains: dict[str, Any] | None | Unset
        if isinstance(self.gains, Unset):
            gains = UNSET
        elif isinstance(self.gains, GainsIn):
            gains = self.gains.to_dict()
        else:
            gains = self.gains

        trajectory: dict[str, Any] | None | Unset
        if isinstance(self.trajectory, Unset):
            trajectory = UNSET
        elif isinstance(self.trajectory, TrajectorySpecIn):
            trajectory = self.trajectory.to_dict()
        else:
            trajectory = self.trajectory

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
        else:
            payload = self.payload

        stops = self.stops

        torque_limits = self.torque_limits

        format_: None | str | Unset
        if isinstance(self.format_, Unset):
            format_ = UNSET
        elif isinstance(self.format_, OutputFormat):
            format_ = self.format_.value
        else:
            format_ = self.format_

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({})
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
        if joints is not UNSET:
            field_dict["joints"] = joints
        if joint_velocities is not UNSET:
            field_dict["joint_velocities"] = joint_velocities
        if duration is not UNSET:
            field_dict["duration"] = duration
        if dt is not UNSET:
            field_dict["dt"] = dt
        if sample_dt is not UNSET:
            field_dict["sample_dt"] = sample_dt
        if control is not UNSET:
            field_dict["control"] = control
        if torques is not UNSET:
            field_dict["torques"] = torques
        if gains is not UNSET:
            field_dict["gains"] = gains
        if trajectory is not UNSET:
            field_dict["trajectory"] = trajectory
        if gravity is not UNSET:
            field_dict["gravity"] = gravity
        if payload is not UNSET:
            field_dict["payload"] = payload
        if stops is not UNSET:
            field_dict["stops"] = stops
        if torque_limits is not UNSET:
            field_dict["torque_limits"] = torque_limits
        if format_ is not UNSET:
            field_dict["format"] = format_

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.gains_in import GainsIn  # noqa: PLC0415
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.model_patch import ModelPatch  # noqa: PLC0415
        from ..models.object_input import ObjectInput  # noqa: PLC0415
        from ..models.payload_in import PayloadIn  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.pose_per_arm import PosePerArm  # noqa: PLC0415
        from ..models.trajectory_spec_in import TrajectorySpecIn  # noqa: PLC0415

        d = dict(src_dict)
        _arm = d.pop("arm", UNSET)
        arm: SimulateRequestArm | Unset
        if isinstance(_arm, Unset):
            arm = UNSET
        else:
            arm = SimulateRequestArm(_arm)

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

        def _parse_joints(data: object) -> JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset:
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

        joints = _parse_joints(d.pop("joints", UNSET))

        def _parse_joint_velocities(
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

        joint_velocities = _parse_joint_velocities(d.pop("joint_velocities", UNSET))

        def _parse_duration(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        duration = _parse_duration(d.pop("duration", UNSET))

        def _parse_dt(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        dt = _parse_dt(d.pop("dt", UNSET))

        def _parse_sample_dt(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sample_dt = _parse_sample_dt(d.pop("sample_dt", UNSET))

        _control = d.pop("control", UNSET)
        control: ControlName | Unset
        if isinstance(_control, Unset):
            control = UNSET
        else:
            control = ControlName(_control)

        def _parse_torques(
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

        torques = _parse_torques(d.pop("torques", UNSET))

        def _parse_gains(data: object) -> GainsIn | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                gains_type_0 = GainsIn.from_dict(data)

                return gains_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(GainsIn | None | Unset, data)

        gains = _parse_gains(d.pop("gains", UNSET))

        def _parse_trajectory(data: object) -> None | TrajectorySpecIn | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                trajectory_type_0 = TrajectorySpecIn.from_dict(data)

                return trajectory_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TrajectorySpecIn | Unset, data)

        trajectory = _parse_trajectory(d.pop("trajectory", UNSET))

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

        def _parse_payload(data: object) -> None | PayloadIn | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                payload_type_0 = PayloadIn.from_dict(data)

                return payload_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PayloadIn | Unset, data)

        payload = _parse_payload(d.pop("payload", UNSET))

        stops = d.pop("stops", UNSET)

        torque_limits = d.pop("torque_limits", UNSET)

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

        simulate_request = cls(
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
            joints=joints,
            joint_velocities=joint_velocities,
            duration=duration,
            dt=dt,
            sample_dt=sample_dt,
            control=control,
            torques=torques,
            gains=gains,
            trajectory=trajectory,
            gravity=gravity,
            payload=payload,
            stops=stops,
            torque_limits=torque_limits,
            format_=format_,
        )

        simulate_request.additional_properties = d
        return simulate_request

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
