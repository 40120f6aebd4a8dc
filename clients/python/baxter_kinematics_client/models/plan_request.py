from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.angle_unit import AngleUnit
from ..models.arm_selection import ArmSelection
from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..models.output_format import OutputFormat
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
    from ..models.plan_request_goal_pose_type_0 import PlanRequestGoalPoseType0
    from ..models.plan_request_problems_type_0_item import PlanRequestProblemsType0Item
    from ..models.plan_request_relative_pose_type_0 import PlanRequestRelativePoseType0
    from ..models.pose_in import PoseIn
    from ..models.pose_per_arm import PosePerArm


T = TypeVar("T", bound="PlanRequest")


@_attrs_define
class PlanRequest:
    """A motion planning request.

    Example:
        {'arm': 'left', 'goal': [0.6, -0.3, 0.0, 1.0, 0.0, 0.9, 0.0], 'obstacles': [{'name': 'post', 'pose':
            {'position': {'x': 0.75, 'y': 0.45, 'z': 0.0}}, 'shape': 'box', 'size': {'x': 0.1, 'y': 0.1, 'z': 1.0}}],
            'start': [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]}

    Attributes:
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
        head_pan (float | None | Unset): The head's pan angle (angle unit; default 0).
        obstacles (list[ObjectInput] | Unset): Obstacles fixed in the base frame (at most 64), checked against the
            moving links and
            attached objects.
        attached (list[ObjectInput] | Unset): Objects held in a hand (at most 8), checked against everything but their
            own gripper.
        padding (float | None | Unset): Growth of every robot shape \\[m\\] (default 0, at most 10).
        other_arm (BothArmsByArm | BothArmsJointState | JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] |
            None | Unset):
        allowed_pairs (list[list[str]] | Unset): Pairs not checked (link, obstacle or attached-object names), e.g. a can
            against the
            gripper closing around it.
        start (BothArmsByArm | BothArmsJointState | JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None
            | Unset):
        goal (BothArmsByArm | BothArmsJointState | JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None
            | Unset):
        goals (list[BothArmsByArm | BothArmsJointState | JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]]
            | None | Unset): Several goals (at most 64): reaching any one is success; those in collision are left out.
        goal_pose (None | PlanRequestGoalPoseType0 | Unset): A pose of the end-effector (hand or `tool`) in `frame` (one
            arm: a position alone is a
            position goal); both arms: `{"left": pose, "right": pose}` (either may be left out) or
            the left hand's with `relative_pose`. Solved
            into up to 8 collision-free goal configurations; the planner aims at all of them.
        relative_pose (None | PlanRequestRelativePoseType0 | Unset): Both arms with `goal_pose`: the right end-
            effector's pose in the left end-effector's frame.
        timeout_ms (float | None | Unset): The search's budget \\[ms\\] (default 1000, at most 10000).
        seed (int | None | Unset): Seeds the search (default 0): the same request with the same seed gives the same
            answer.
        simplify (bool | None | Unset): Shortcut the path found (default true).
        max_deviation (float | None | Unset): The blends' largest deviation from the path's corners (angle unit, default
            0.1 rad), as
            `/trajectory`'s; a blend that would touch is shrunk.
        velocity_scale (float | None | Unset): As `/trajectory`'s: the fraction of the URDF velocity limits used, in (0,
            1] (default 1).
        max_acceleration (float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset):
        effort_limits (bool | Unset): As `/trajectory`'s: keep the rigid-body torques within the URDF effort limits.
        payload (None | PayloadIn | PayloadPerArm | Unset):
        gravity (list[float] | None | Unset): As `/trajectory`'s: gravity for the torques \\[m/s², axes of `frame`\\].
        dt (float | None | Unset): As `/trajectory`'s: the sampling step \\[s\\] (default 0.01).
        include (list[TrajectoryInclude] | Unset): As `/trajectory`'s: `"torques"`, `"cartesian"`, `"joint_trajectory"`.
        format_ (None | OutputFormat | Unset):
        problems (list[PlanRequestProblemsType0Item] | None | Unset): A batch of plans (at most 64), answered as
            `results` in the same order: each item is a
            request of its own whose fields are added to (or replace) this request's. The batch
            shares one budget of 10 s (the cap of one plan): a plan that finds it spent answers
            `timeout`.
    """

    arm: ArmSelection | Unset = UNSET
    frame: FrameName | Unset = UNSET
    model: ModelName | Unset = UNSET
    angle_unit: AngleUnit | Unset = UNSET
    check_limits: bool | Unset = UNSET
    tool: PoseIn | PosePerArm | Unset = UNSET
    calibration: ModelPatch | Unset = UNSET
    head_pan: float | None | Unset = UNSET
    obstacles: list[ObjectInput] | Unset = UNSET
    attached: list[ObjectInput] | Unset = UNSET
    padding: float | None | Unset = UNSET
    other_arm: (
        BothArmsByArm
        | BothArmsJointState
        | JointVectorSchemaType1
        | JointVectorSchemaType2
        | list[float]
        | None
        | Unset
    ) = UNSET
    allowed_pairs: list[list[str]] | Unset = UNSET
    start: (
        BothArmsByArm
        | BothArmsJointState
        | JointVectorSchemaType1
        | JointVectorSchemaType2
        | list[float]
        | None
        | Unset
    ) = UNSET
    goal: (
        BothArmsByArm
        | BothArmsJointState
        | JointVectorSchemaType1
        | JointVectorSchemaType2
        | list[float]
        | None
        | Unset
    ) = UNSET
    goals: (
        list[BothArmsByArm | BothArmsJointState | JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]]
        | None
        | Unset
    ) = UNSET
    goal_pose: None | PlanRequestGoalPoseType0 | Unset = UNSET
    relative_pose: None | PlanRequestRelativePoseType0 | Unset = UNSET
    timeout_ms: float | None | Unset = UNSET
    seed: int | None | Unset = UNSET
    simplify: bool | None | Unset = UNSET
    max_deviation: float | None | Unset = UNSET
    velocity_scale: float | None | Unset = UNSET
    max_acceleration: float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset = UNSET
    effort_limits: bool | Unset = UNSET
    payload: None | PayloadIn | PayloadPerArm | Unset = UNSET
    gravity: list[float] | None | Unset = UNSET
    dt: float | None | Unset = UNSET
    include: list[TrajectoryInclude] | Unset = UNSET
    format_: None | OutputFormat | Unset = UNSET
    problems: list[PlanRequestProblemsType0Item] | None | Unset = UNSET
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
        from ..models.plan_request_goal_pose_type_0 import PlanRequestGoalPoseType0  # noqa: PLC0415
        from ..models.plan_request_relative_pose_type_0 import PlanRequestRelativePoseType0  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415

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

        other_arm: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.other_arm, Unset):
            other_arm = UNSET
        elif isinstance(self.other_arm, list):
            other_arm = self.other_arm

        elif isinstance(self.other_arm, JointVectorSchemaType1):
            other_arm = self.other_arm.to_dict()
        elif isinstance(self.other_arm, JointVectorSchemaType2):
            other_arm = self.other_arm.to_dict()
        elif isinstance(self.other_arm, BothArmsByArm):
            other_arm = self.other_arm.to_dict()
        elif isinstance(self.other_arm, BothArmsJointState):
            other_arm = self.other_arm.to_dict()
        else:
            other_arm = self.other_arm

        allowed_pairs: list[list[str]] | Unset = UNSET
        if not isinstance(self.allowed_pairs, Unset):
            allowed_pairs = []
            for allowed_pairs_item_data in self.allowed_pairs:
                allowed_pairs_item = allowed_pairs_item_data

                allowed_pairs.append(allowed_pairs_item)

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

        goal: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.goal, Unset):
            goal = UNSET
        elif isinstance(self.goal, list):
            goal = self.goal

        elif isinstance(self.goal, JointVectorSchemaType1):
            goal = self.goal.to_dict()
        elif isinstance(self.goal, JointVectorSchemaType2):
            goal = self.goal.to_dict()
        elif isinstance(self.goal, BothArmsByArm):
            goal = self.goal.to_dict()
        elif isinstance(self.goal, BothArmsJointState):
            goal = self.goal.to_dict()
        else:
            goal = self.goal

        goals: list[dict[str, Any] | list[float]] | None | Unset
        if isinstance(self.goals, Unset):
            goals = UNSET
        elif isinstance(self.goals, list):
            goals = []
            for goals_type_0_item_data in self.goals:
                goals_type_0_item: dict[str, Any] | list[float]
                if isinstance(goals_type_0_item_data, list):
                    goals_type_0_item = goals_type_0_item_data

                elif isinstance(goals_type_0_item_data, JointVectorSchemaType1):
                    goals_type_0_item = goals_type_0_item_data.to_dict()
                elif isinstance(goals_type_0_item_data, JointVectorSchemaType2):
                    goals_type_0_item = goals_type_0_item_data.to_dict()
                elif isinstance(goals_type_0_item_data, BothArmsByArm):
                    goals_type_0_item = goals_type_0_item_data.to_dict()
                else:
                    goals_type_0_item = goals_type_0_item_data.to_dict()

                goals.append(goals_type_0_item)

        else:
            goals = self.goals

        goal_pose: dict[str, Any] | None | Unset
        if isinstance(self.goal_pose, Unset):
            goal_pose = UNSET
        elif isinstance(self.goal_pose, PlanRequestGoalPoseType0):
            goal_pose = self.goal_pose.to_dict()
        else:
            goal_pose = self.goal_pose

        relative_pose: dict[str, Any] | None | Unset
        if isinstance(self.relative_pose, Unset):
            relative_pose = UNSET
        elif isinstance(self.relative_pose, PlanRequestRelativePoseType0):
            relative_pose = self.relative_pose.to_dict()
        else:
            relative_pose = self.relative_pose

        timeout_ms: float | None | Unset
        if isinstance(self.timeout_ms, Unset):
            timeout_ms = UNSET
        else:
            timeout_ms = self.timeout_ms

        seed: int | None | Unset
        if isinstance(self.seed, Unset):
            seed = UNSET
        else:
            seed = self.seed

        simplify: bool | None | Unset
        if isinstance(self.simplify, Unset):
            simplify = UNSET
        else:
            simplify = self.simplify

        max_deviation: float | None | Unset
        if isinstance(self.max_deviation, Unset):
            max_deviation = UNSET
        else:
            max_deviation = self.max_deviation

        velocity_scale: float | None | Unset
        if isinstance(self.velocity_scale, Unset):
            velocity_scale = UNSET
        else:
            velocity_scale = self.velocity_scale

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

        effort_limits = self.effort_limits

        payload: dict[str, Any] | None | Unset
        if isinstance(self.payload, Unset):
            payload = UNSET
        elif isinstance(self.payload, PayloadIn):
            payload = self.payload.to_dict()
        elif isinstance(self.payload, PayloadPerArm):
            payload = self.payload.to_dict()
        else:
            payload = self.payload

        gravity: list[float] | None | Unset
        if isinstance(self.gravity, Unset):
            gravity = UNSET
        elif isinstance(self.gravity, list):
            gravity = self.gravity

        else:
            gravity = self.gravity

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

        format_: None | str | Unset
        if isinstance(self.format_, Unset):
            format_ = UNSET
        elif isinstance(self.format_, OutputFormat):
            format_ = self.format_.value
        else:
            format_ = self.format_

        problems: list[dict[str, Any]] | None | Unset
        if isinstance(self.problems, Unset):
            problems = UNSET
        elif isinstance(self.problems, list):
            problems = []
            for problems_type_0_item_data in self.problems:
                problems_type_0_item = problems_type_0_item_data.to_dict()
                problems.append(problems_type_0_item)

        else:
            problems = self.problems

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
        if head_pan is not UNSET:
            field_dict["head_pan"] = head_pan
        if obstacles is not UNSET:
            field_dict["obstacles"] = obstacles
        if attached is not UNSET:
            field_dict["attached"] = attached
        if padding is not UNSET:
            field_dict["padding"] = padding
        if other_arm is not UNSET:
            field_dict["other_arm"] = other_arm
        if allowed_pairs is not UNSET:
            field_dict["allowed_pairs"] = allowed_pairs
        if start is not UNSET:
            field_dict["start"] = start
        if goal is not UNSET:
            field_dict["goal"] = goal
        if goals is not UNSET:
            field_dict["goals"] = goals
        if goal_pose is not UNSET:
            field_dict["goal_pose"] = goal_pose
        if relative_pose is not UNSET:
            field_dict["relative_pose"] = relative_pose
        if timeout_ms is not UNSET:
            field_dict["timeout_ms"] = timeout_ms
        if seed is not UNSET:
            field_dict["seed"] = seed
        if simplify is not UNSET:
            field_dict["simplify"] = simplify
        if max_deviation is not UNSET:
            field_dict["max_deviation"] = max_deviation
        if velocity_scale is not UNSET:
            field_dict["velocity_scale"] = velocity_scale
        if max_acceleration is not UNSET:
            field_dict["max_acceleration"] = max_acceleration
        if effort_limits is not UNSET:
            field_dict["effort_limits"] = effort_limits
        if payload is not UNSET:
            field_dict["payload"] = payload
        if gravity is not UNSET:
            field_dict["gravity"] = gravity
        if dt is not UNSET:
            field_dict["dt"] = dt
        if include is not UNSET:
            field_dict["include"] = include
        if format_ is not UNSET:
            field_dict["format"] = format_
        if problems is not UNSET:
            field_dict["problems"] = problems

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
        from ..models.plan_request_goal_pose_type_0 import PlanRequestGoalPoseType0  # noqa: PLC0415
        from ..models.plan_request_problems_type_0_item import PlanRequestProblemsType0Item  # noqa: PLC0415
        from ..models.plan_request_relative_pose_type_0 import PlanRequestRelativePoseType0  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.pose_per_arm import PosePerArm  # noqa: PLC0415

        d = dict(src_dict)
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

        def _parse_other_arm(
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

        other_arm = _parse_other_arm(d.pop("other_arm", UNSET))

        _allowed_pairs = d.pop("allowed_pairs", UNSET)
        allowed_pairs: list[list[str]] | Unset = UNSET
        if _allowed_pairs is not UNSET:
            allowed_pairs = []
            for allowed_pairs_item_data in _allowed_pairs:
                allowed_pairs_item = cast(list[str], allowed_pairs_item_data)

                allowed_pairs.append(allowed_pairs_item)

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

        def _parse_goal(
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

        goal = _parse_goal(d.pop("goal", UNSET))

        def _parse_goals(
            data: object,
        ) -> (
            list[BothArmsByArm | BothArmsJointState | JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]]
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
                goals_type_0 = []
                _goals_type_0 = data
                for goals_type_0_item_data in _goals_type_0:

                    def _parse_goals_type_0_item(
                        data: object,
                    ) -> (
                        BothArmsByArm
                        | BothArmsJointState
                        | JointVectorSchemaType1
                        | JointVectorSchemaType2
                        | list[float]
                    ):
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
                        if not isinstance(data, dict):
                            raise TypeError()
                        componentsschemas_both_arms_both_arms_joint_state = BothArmsJointState.from_dict(data)

                        return componentsschemas_both_arms_both_arms_joint_state

                    goals_type_0_item = _parse_goals_type_0_item(goals_type_0_item_data)

                    goals_type_0.append(goals_type_0_item)

                return goals_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(
                list[BothArmsByArm | BothArmsJointState | JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]]
                | None
                | Unset,
                data,
            )

        goals = _parse_goals(d.pop("goals", UNSET))

        def _parse_goal_pose(data: object) -> None | PlanRequestGoalPoseType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                goal_pose_type_0 = PlanRequestGoalPoseType0.from_dict(data)

                return goal_pose_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PlanRequestGoalPoseType0 | Unset, data)

        goal_pose = _parse_goal_pose(d.pop("goal_pose", UNSET))

        def _parse_relative_pose(data: object) -> None | PlanRequestRelativePoseType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                relative_pose_type_0 = PlanRequestRelativePoseType0.from_dict(data)

                return relative_pose_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PlanRequestRelativePoseType0 | Unset, data)

        relative_pose = _parse_relative_pose(d.pop("relative_pose", UNSET))

        def _parse_timeout_ms(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        timeout_ms = _parse_timeout_ms(d.pop("timeout_ms", UNSET))

        def _parse_seed(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        seed = _parse_seed(d.pop("seed", UNSET))

        def _parse_simplify(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        simplify = _parse_simplify(d.pop("simplify", UNSET))

        def _parse_max_deviation(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_deviation = _parse_max_deviation(d.pop("max_deviation", UNSET))

        def _parse_velocity_scale(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        velocity_scale = _parse_velocity_scale(d.pop("velocity_scale", UNSET))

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

        effort_limits = d.pop("effort_limits", UNSET)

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

        def _parse_problems(data: object) -> list[PlanRequestProblemsType0Item] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                problems_type_0 = []
                _problems_type_0 = data
                for problems_type_0_item_data in _problems_type_0:
                    problems_type_0_item = PlanRequestProblemsType0Item.from_dict(problems_type_0_item_data)

                    problems_type_0.append(problems_type_0_item)

                return problems_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[PlanRequestProblemsType0Item] | None | Unset, data)

        problems = _parse_problems(d.pop("problems", UNSET))

        plan_request = cls(
            arm=arm,
            frame=frame,
            model=model,
            angle_unit=angle_unit,
            check_limits=check_limits,
            tool=tool,
            calibration=calibration,
            head_pan=head_pan,
            obstacles=obstacles,
            attached=attached,
            padding=padding,
            other_arm=other_arm,
            allowed_pairs=allowed_pairs,
            start=start,
            goal=goal,
            goals=goals,
            goal_pose=goal_pose,
            relative_pose=relative_pose,
            timeout_ms=timeout_ms,
            seed=seed,
            simplify=simplify,
            max_deviation=max_deviation,
            velocity_scale=velocity_scale,
            max_acceleration=max_acceleration,
            effort_limits=effort_limits,
            payload=payload,
            gravity=gravity,
            dt=dt,
            include=include,
            format_=format_,
            problems=problems,
        )

        plan_request.additional_properties = d
        return plan_request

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
