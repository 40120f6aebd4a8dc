from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.angle_unit import AngleUnit
from ..models.arm_selection import ArmSelection
from ..models.frame_name import FrameName
from ..models.ik_method import IkMethod
from ..models.ik_mode_name import IkModeName
from ..models.model_name import ModelName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.both_arms_by_arm import BothArmsByArm
    from ..models.both_arms_joint_state import BothArmsJointState
    from ..models.ik_request_fixed_type_0 import IkRequestFixedType0
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2
    from ..models.model_patch import ModelPatch
    from ..models.object_input import ObjectInput
    from ..models.pose_in import PoseIn
    from ..models.pose_per_arm import PosePerArm
    from ..models.tolerance_in import ToleranceIn


T = TypeVar("T", bound="IkRequest")


@_attrs_define
class IkRequest:
    """An inverse kinematics request: `target` (one pose) or `targets` (a batch).

    Example:
        {'arm': 'left', 'solutions': 2, 'target': {'orientation': {'w': 0.0, 'x': 0.0, 'y': 1.0, 'z': 0.0}, 'position':
            {'x': 0.64, 'y': 0.45, 'z': 0.16}}}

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
        target (None | PoseIn | PosePerArm | Unset):
        targets (list[PoseIn | PosePerArm] | None | Unset): A batch of targets (1 … 10,000: the server's default cap);
            the response has `results`
            in the same order. Every other option applies to each target.
        relative_pose (None | PoseIn | Unset):
        seed (BothArmsByArm | BothArmsJointState | JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None
            | Unset):
        mode (IkModeName | Unset): What the end-effector must match.
        fixed (IkRequestFixedType0 | None | Unset): Joints held at given values, keyed by name (`{"e0": 0.0}`); with
            `"arm": "both"` keyed by
            arm first (`{"left": {"e0": 0.0}}`).
        method (IkMethod | Unset): The solver.
        refine (bool | Unset): Geometric method: polish every branch to the exact model with the numeric solver.
        solutions (int | None | Unset): Distinct solutions wanted (default 1, at most 64); at least 0.1 rad apart in the
            max-norm.
        tolerance (None | ToleranceIn | Unset):
        timeout_ms (float | None | Unset): Time budget of each target \\[ms\\] (default 50, at most 1000).
        random_seed (int | None | Unset): Seeds the random restarts (default 0): the same request always gives the same
            answer.
        avoid_collisions (bool | Unset): Only solutions free of collision (default false). One arm (numeric method): the
            whole
            robot with the other arm at `other_arm`, the head at `head_pan`, `obstacles`, `attached`
            and `padding` as in `POST /collision`. `"arm": "both"`: only pairs free of collision (the
            arms against each other, the body, the head, `obstacles`, with `padding`). When solutions
            were found but every one collides, the status is `no_solution` with `"reason":
            "collision"` and the colliding pairs of the closest one (one arm: the first rejected).
        clearance (float | None | Unset): With `avoid_collisions`: at least this distance \\[m\\] between every checked
            pair of the
            padded geometry (default 0, at most 10).
        other_arm (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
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
    target: None | PoseIn | PosePerArm | Unset = UNSET
    targets: list[PoseIn | PosePerArm] | None | Unset = UNSET
    relative_pose: None | PoseIn | Unset = UNSET
    seed: (
        BothArmsByArm
        | BothArmsJointState
        | JointVectorSchemaType1
        | JointVectorSchemaType2
        | list[float]
        | None
        | Unset
    ) = UNSET
    mode: IkModeName | Unset = UNSET
    fixed: IkRequestFixedType0 | None | Unset = UNSET
    method: IkMethod | Unset = UNSET
    refine: bool | Unset = UNSET
    solutions: int | None | Unset = UNSET
    tolerance: None | ToleranceIn | Unset = UNSET
    timeout_ms: float | None | Unset = UNSET
    random_seed: int | None | Unset = UNSET
    avoid_collisions: bool | Unset = UNSET
    clearance: float | None | Unset = UNSET
    other_arm: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.both_arms_by_arm import BothArmsByArm  # noqa: PLC0415
        from ..models.both_arms_joint_state import BothArmsJointState  # noqa: PLC0415
        from ..models.ik_request_fixed_type_0 import IkRequestFixedType0  # noqa: PLC0415
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.pose_per_arm import PosePerArm  # noqa: PLC0415
        from ..models.tolerance_in import ToleranceIn  # noqa: PLC0415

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

        target: dict[str, Any] | None | Unset
        if isinstance(self.target, Unset):
            target = UNSET
        elif isinstance(self.target, PoseIn):
            target = self.target.to_dict()
        elif isinstance(self.target, PosePerArm):
            target = self.target.to_dict()
        else:
            target = self.target

        targets: list[dict[str, Any]] | None | Unset
        if isinstance(self.targets, Unset):
            targets = UNSET
        elif isinstance(self.targets, list):
            targets = []
            for targets_type_0_item_data in self.targets:
                targets_type_0_item: dict[str, Any]
                if isinstance(targets_type_0_item_data, PoseIn):
                    targets_type_0_item = targets_type_0_item_data.to_dict()
                else:
                    targets_type_0_item = targets_type_0_item_data.to_dict()

                targets.append(targets_type_0_item)

        else:
            targets = self.targets

        relative_pose: dict[str, Any] | None | Unset
        if isinstance(self.relative_pose, Unset):
            relative_pose = UNSET
        elif isinstance(self.relative_pose, PoseIn):
            relative_pose = self.relative_pose.to_dict()
        else:
            relative_pose = self.relative_pose

        seed: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.seed, Unset):
            seed = UNSET
        elif isinstance(self.seed, list):
            seed = self.seed

        elif isinstance(self.seed, JointVectorSchemaType1):
            seed = self.seed.to_dict()
        elif isinstance(self.seed, JointVectorSchemaType2):
            seed = self.seed.to_dict()
        elif isinstance(self.seed, BothArmsByArm):
            seed = self.seed.to_dict()
        elif isinstance(self.seed, BothArmsJointState):
            seed = self.seed.to_dict()
        else:
            seed = self.seed

        mode: str | Unset = UNSET
        if not isinstance(self.mode, Unset):
            mode = self.mode.value

        fixed: dict[str, Any] | None | Unset
        if isinstance(self.fixed, Unset):
            fixed = UNSET
        elif isinstance(self.fixed, IkRequestFixedType0):
            fixed = self.fixed.to_dict()
        else:
            fixed = self.fixed

        method: str | Unset = UNSET
        if not isinstance(self.method, Unset):
            method = self.method.value

        refine = self.refine

        solutions: int | None | Unset
        if isinstance(self.solutions, Unset):
            solutions = UNSET
        else:
            solutions = self.solutions

        tolerance: dict[str, Any] | None | Unset
        if isinstance(self.tolerance, Unset):
            tolerance = UNSET
        elif isinstance(self.tolerance, ToleranceIn):
            tolerance = self.tolerance.to_dict()
        else:
            tolerance = self.tolerance

        timeout_ms: float | None | Unset
        if isinstance(self.timeout_ms, Unset):
            timeout_ms = UNSET
        else:
            timeout_ms = self.timeout_ms

        random_seed: int | None | Unset
        if isinstance(self.random_seed, Unset):
            random_seed = UNSET
        else:
            random_seed = self.random_seed

        avoid_collisions = self.avoid_collisions

        clearance: float | None | Unset
        if isinstance(self.clearance, Unset):
            clearance = UNSET
        else:
            clearance = self.clearance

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
        if target is not UNSET:
            field_dict["target"] = target
        if targets is not UNSET:
            field_dict["targets"] = targets
        if relative_pose is not UNSET:
            field_dict["relative_pose"] = relative_pose
        if seed is not UNSET:
            field_dict["seed"] = seed
        if mode is not UNSET:
            field_dict["mode"] = mode
        if fixed is not UNSET:
            field_dict["fixed"] = fixed
        if method is not UNSET:
            field_dict["method"] = method
        if refine is not UNSET:
            field_dict["refine"] = refine
        if solutions is not UNSET:
            field_dict["solutions"] = solutions
        if tolerance is not UNSET:
            field_dict["tolerance"] = tolerance
        if timeout_ms is not UNSET:
            field_dict["timeout_ms"] = timeout_ms
        if random_seed is not UNSET:
            field_dict["random_seed"] = random_seed
        if avoid_collisions is not UNSET:
            field_dict["avoid_collisions"] = avoid_collisions
        if clearance is not UNSET:
            field_dict["clearance"] = clearance
        if other_arm is not UNSET:
            field_dict["other_arm"] = other_arm

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.both_arms_by_arm import BothArmsByArm  # noqa: PLC0415
        from ..models.both_arms_joint_state import BothArmsJointState  # noqa: PLC0415
        from ..models.ik_request_fixed_type_0 import IkRequestFixedType0  # noqa: PLC0415
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.model_patch import ModelPatch  # noqa: PLC0415
        from ..models.object_input import ObjectInput  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.pose_per_arm import PosePerArm  # noqa: PLC0415
        from ..models.tolerance_in import ToleranceIn  # noqa: PLC0415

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

        def _parse_target(data: object) -> None | PoseIn | PosePerArm | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_pose_or_per_arm_type_0 = PoseIn.from_dict(data)

                return componentsschemas_pose_or_per_arm_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_pose_or_per_arm_type_1 = PosePerArm.from_dict(data)

                return componentsschemas_pose_or_per_arm_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PoseIn | PosePerArm | Unset, data)

        target = _parse_target(d.pop("target", UNSET))

        def _parse_targets(data: object) -> list[PoseIn | PosePerArm] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                targets_type_0 = []
                _targets_type_0 = data
                for targets_type_0_item_data in _targets_type_0:

                    def _parse_targets_type_0_item(data: object) -> PoseIn | PosePerArm:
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

                    targets_type_0_item = _parse_targets_type_0_item(targets_type_0_item_data)

                    targets_type_0.append(targets_type_0_item)

                return targets_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[PoseIn | PosePerArm] | None | Unset, data)

        targets = _parse_targets(d.pop("targets", UNSET))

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

        def _parse_seed(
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

        seed = _parse_seed(d.pop("seed", UNSET))

        _mode = d.pop("mode", UNSET)
        mode: IkModeName | Unset
        if isinstance(_mode, Unset):
            mode = UNSET
        else:
            mode = IkModeName(_mode)

        def _parse_fixed(data: object) -> IkRequestFixedType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                fixed_type_0 = IkRequestFixedType0.from_dict(data)

                return fixed_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(IkRequestFixedType0 | None | Unset, data)

        fixed = _parse_fixed(d.pop("fixed", UNSET))

        _method = d.pop("method", UNSET)
        method: IkMethod | Unset
        if isinstance(_method, Unset):
            method = UNSET
        else:
            method = IkMethod(_method)

        refine = d.pop("refine", UNSET)

        def _parse_solutions(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        solutions = _parse_solutions(d.pop("solutions", UNSET))

        def _parse_tolerance(data: object) -> None | ToleranceIn | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                tolerance_type_0 = ToleranceIn.from_dict(data)

                return tolerance_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ToleranceIn | Unset, data)

        tolerance = _parse_tolerance(d.pop("tolerance", UNSET))

        def _parse_timeout_ms(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        timeout_ms = _parse_timeout_ms(d.pop("timeout_ms", UNSET))

        def _parse_random_seed(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        random_seed = _parse_random_seed(d.pop("random_seed", UNSET))

        avoid_collisions = d.pop("avoid_collisions", UNSET)

        def _parse_clearance(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        clearance = _parse_clearance(d.pop("clearance", UNSET))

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

        ik_request = cls(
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
            target=target,
            targets=targets,
            relative_pose=relative_pose,
            seed=seed,
            mode=mode,
            fixed=fixed,
            method=method,
            refine=refine,
            solutions=solutions,
            tolerance=tolerance,
            timeout_ms=timeout_ms,
            random_seed=random_seed,
            avoid_collisions=avoid_collisions,
            clearance=clearance,
            other_arm=other_arm,
        )

        ik_request.additional_properties = d
        return ik_request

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
