from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.angle_unit import AngleUnit
from ..models.collision_request_arm import CollisionRequestArm
from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.both_arms_by_arm import BothArmsByArm
    from ..models.both_arms_joint_state import BothArmsJointState
    from ..models.model_patch import ModelPatch
    from ..models.object_input import ObjectInput
    from ..models.pose_in import PoseIn
    from ..models.pose_per_arm import PosePerArm


T = TypeVar("T", bound="CollisionRequest")


@_attrs_define
class CollisionRequest:
    """A collision request.

    Example:
        {'distances': True, 'joints': {'left': [0, -0.55, 0, 0.75, 0, 1.26, 0]}}

    Attributes:
        arm (CollisionRequestArm | Unset): Only `both` (the default): the whole robot is checked.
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
        joints (BothArmsByArm | BothArmsJointState | list[float] | None | Unset):
        configurations (list[BothArmsByArm | BothArmsJointState | list[float]] | None | Unset): A batch of
            configurations; the answer has `results` in the same order.
        allowed_pairs (list[list[str]] | Unset): Pairs not checked in this request: link, obstacle or attached-object
            names.
        distances (bool | Unset): Also the minimum distance, the closest pair and the near pairs (default false).
        distance_threshold (float | None | Unset): Near pairs are those closer than this \\[m\\] (default 0.05).
        first_contact_only (bool | Unset): Yes/no answers only (default false): each configuration's check stops at its
            first
            contact, `colliding` is left empty, and a batch runs on every core. Not with `distances`.
    """

    arm: CollisionRequestArm | Unset = UNSET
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
    joints: BothArmsByArm | BothArmsJointState | list[float] | None | Unset = UNSET
    configurations: list[BothArmsByArm | BothArmsJointState | list[float]] | None | Unset = UNSET
    allowed_pairs: list[list[str]] | Unset = UNSET
    distances: bool | Unset = UNSET
    distance_threshold: float | None | Unset = UNSET
    first_contact_only: bool | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.both_arms_by_arm import BothArmsByArm  # noqa: PLC0415
        from ..models.both_arms_joint_state import BothArmsJointState  # noqa: PLC0415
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

        joints: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.joints, Unset):
            joints = UNSET
        elif isinstance(self.joints, BothArmsByArm):
            joints = self.joints.to_dict()
        elif isinstance(self.joints, list):
            joints = self.joints

        elif isinstance(self.joints, BothArmsJointState):
            joints = self.joints.to_dict()
        else:
            joints = self.joints

        configurations: list[dict[str, Any] | list[float]] | None | Unset
        if isinstance(self.configurations, Unset):
            configurations = UNSET
        elif isinstance(self.configurations, list):
            configurations = []
            for configurations_type_0_item_data in self.configurations:
                configurations_type_0_item: dict[str, Any] | list[float]
                if isinstance(configurations_type_0_item_data, BothArmsByArm):
                    configurations_type_0_item = configurations_type_0_item_data.to_dict()
                elif isinstance(configurations_type_0_item_data, list):
                    configurations_type_0_item = configurations_type_0_item_data

                else:
                    configurations_type_0_item = configurations_type_0_item_data.to_dict()

                configurations.append(configurations_type_0_item)

        else:
            configurations = self.configurations

        allowed_pairs: list[list[str]] | Unset = UNSET
        if not isinstance(self.allowed_pairs, Unset):
            allowed_pairs = []
            for allowed_pairs_item_data in self.allowed_pairs:
                allowed_pairs_item = allowed_pairs_item_data

                allowed_pairs.append(allowed_pairs_item)

        distances = self.distances

        distance_threshold: float | None | Unset
        if isinstance(self.distance_threshold, Unset):
            distance_threshold = UNSET
        else:
            distance_threshold = self.distance_threshold

        first_contact_only = self.first_contact_only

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
        if joints is not UNSET:
            field_dict["joints"] = joints
        if configurations is not UNSET:
            field_dict["configurations"] = configurations
        if allowed_pairs is not UNSET:
            field_dict["allowed_pairs"] = allowed_pairs
        if distances is not UNSET:
            field_dict["distances"] = distances
        if distance_threshold is not UNSET:
            field_dict["distance_threshold"] = distance_threshold
        if first_contact_only is not UNSET:
            field_dict["first_contact_only"] = first_contact_only

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.both_arms_by_arm import BothArmsByArm  # noqa: PLC0415
        from ..models.both_arms_joint_state import BothArmsJointState  # noqa: PLC0415
        from ..models.model_patch import ModelPatch  # noqa: PLC0415
        from ..models.object_input import ObjectInput  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.pose_per_arm import PosePerArm  # noqa: PLC0415

        d = dict(src_dict)
        _arm = d.pop("arm", UNSET)
        arm: CollisionRequestArm | Unset
        if isinstance(_arm, Unset):
            arm = UNSET
        else:
            arm = CollisionRequestArm(_arm)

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

        def _parse_joints(data: object) -> BothArmsByArm | BothArmsJointState | list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_both_arms_both_arms_by_arm = BothArmsByArm.from_dict(data)

                return componentsschemas_both_arms_both_arms_by_arm
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_both_arms_type_1 = cast(list[float], data)

                return componentsschemas_both_arms_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_both_arms_both_arms_joint_state = BothArmsJointState.from_dict(data)

                return componentsschemas_both_arms_both_arms_joint_state
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BothArmsByArm | BothArmsJointState | list[float] | None | Unset, data)

        joints = _parse_joints(d.pop("joints", UNSET))

        def _parse_configurations(
            data: object,
        ) -> list[BothArmsByArm | BothArmsJointState | list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                configurations_type_0 = []
                _configurations_type_0 = data
                for configurations_type_0_item_data in _configurations_type_0:

                    def _parse_configurations_type_0_item(
                        data: object,
                    ) -> BothArmsByArm | BothArmsJointState | list[float]:
                        try:
                            if not isinstance(data, dict):
                                raise TypeError()
                            componentsschemas_both_arms_both_arms_by_arm = BothArmsByArm.from_dict(data)

                            return componentsschemas_both_arms_both_arms_by_arm
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        try:
                            if not isinstance(data, list):
                                raise TypeError()
                            componentsschemas_both_arms_type_1 = cast(list[float], data)

                            return componentsschemas_both_arms_type_1
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        if not isinstance(data, dict):
                            raise TypeError()
                        componentsschemas_both_arms_both_arms_joint_state = BothArmsJointState.from_dict(data)

                        return componentsschemas_both_arms_both_arms_joint_state

                    configurations_type_0_item = _parse_configurations_type_0_item(configurations_type_0_item_data)

                    configurations_type_0.append(configurations_type_0_item)

                return configurations_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[BothArmsByArm | BothArmsJointState | list[float]] | None | Unset, data)

        configurations = _parse_configurations(d.pop("configurations", UNSET))

        _allowed_pairs = d.pop("allowed_pairs", UNSET)
        allowed_pairs: list[list[str]] | Unset = UNSET
        if _allowed_pairs is not UNSET:
            allowed_pairs = []
            for allowed_pairs_item_data in _allowed_pairs:
                allowed_pairs_item = cast(list[str], allowed_pairs_item_data)

                allowed_pairs.append(allowed_pairs_item)

        distances = d.pop("distances", UNSET)

        def _parse_distance_threshold(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        distance_threshold = _parse_distance_threshold(d.pop("distance_threshold", UNSET))

        first_contact_only = d.pop("first_contact_only", UNSET)

        collision_request = cls(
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
            joints=joints,
            configurations=configurations,
            allowed_pairs=allowed_pairs,
            distances=distances,
            distance_threshold=distance_threshold,
            first_contact_only=first_contact_only,
        )

        collision_request.additional_properties = d
        return collision_request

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
