from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.angle_unit import AngleUnit
from ..models.expressed_in_name import ExpressedInName
from ..models.frame_name import FrameName
from ..models.jacobian_request_arm import JacobianRequestArm
from ..models.model_name import ModelName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2
    from ..models.model_patch import ModelPatch
    from ..models.pose_in import PoseIn
    from ..models.pose_per_arm import PosePerArm


T = TypeVar("T", bound="JacobianRequest")


@_attrs_define
class JacobianRequest:
    """A Jacobian request: `joints` (one configuration) or `configurations` (a batch).

    Example:
        {'arm': 'left', 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26, 'w2': 0.0}}

    Attributes:
        arm (JacobianRequestArm | Unset): This endpoint computes one arm: `left` (default) or `right`.
        frame (FrameName | Unset): The frame poses are expressed in.
        model (ModelName | Unset): The kinematic model.
        angle_unit (AngleUnit | Unset): The unit of every angle in a request and its response.
        check_limits (bool | Unset): Reject joint values outside the URDF limits (default true).
        tool (PoseIn | PosePerArm | Unset): A pose input, or (with `"arm": "both"`) one per arm: a tool, an IK target.
        calibration (ModelPatch | Unset): A calibrated arm as a request sends it back in `calibration` (`/fk`, `/ik`,
            `/jacobian`,
            `/velocity`, `/dynamics`, `/trajectory`): the arm's whole kinematic geometry, in m and rad
            whatever the request's `angle_unit`.
        expressed_in (ExpressedInName | Unset): The axes a Jacobian or twist is expressed in; the reference point is
            always the
            end-effector.
        joints (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
        configurations (list[JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]] | None | Unset): A batch of
            joint vectors; the response has `results` in the same order.
        singular_directions (bool | Unset): Also return the singular directions (default false).
        near_singular_threshold (float | None | Unset): `near_singular` is set when the smallest singular value is below
            this (m/rad, default
            0.04; must be positive). Example: 0.04.
    """

    arm: JacobianRequestArm | Unset = UNSET
    frame: FrameName | Unset = UNSET
    model: ModelName | Unset = UNSET
    angle_unit: AngleUnit | Unset = UNSET
    check_limits: bool | Unset = UNSET
    tool: PoseIn | PosePerArm | Unset = UNSET
    calibration: ModelPatch | Unset = UNSET
    expressed_in: ExpressedInName | Unset = UNSET
    joints: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    configurations: list[JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]] | None | Unset = UNSET
    singular_directions: bool | Unset = UNSET
    near_singular_threshold: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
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

        expressed_in: str | Unset = UNSET
        if not isinstance(self.expressed_in, Unset):
            expressed_in = self.expressed_in.value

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

        configurations: list[dict[str, Any] | list[float]] | None | Unset
        if isinstance(self.configurations, Unset):
            configurations = UNSET
        elif isinstance(self.configurations, list):
            configurations = []
            for configurations_type_0_item_data in self.configurations:
                configurations_type_0_item: dict[str, Any] | list[float]
                if isinstance(configurations_type_0_item_data, list):
                    configurations_type_0_item = configurations_type_0_item_data

                elif isinstance(configurations_type_0_item_data, JointVectorSchemaType1):
                    configurations_type_0_item = configurations_type_0_item_data.to_dict()
                else:
                    configurations_type_0_item = configurations_type_0_item_data.to_dict()

                configurations.append(configurations_type_0_item)

        else:
            configurations = self.configurations

        singular_directions = self.singular_directions

        near_singular_threshold: float | None | Unset
        if isinstance(self.near_singular_threshold, Unset):
            near_singular_threshold = UNSET
        else:
            near_singular_threshold = self.near_singular_threshold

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
        if expressed_in is not UNSET:
            field_dict["expressed_in"] = expressed_in
        if joints is not UNSET:
            field_dict["joints"] = joints
        if configurations is not UNSET:
            field_dict["configurations"] = configurations
        if singular_directions is not UNSET:
            field_dict["singular_directions"] = singular_directions
        if near_singular_threshold is not UNSET:
            field_dict["near_singular_threshold"] = near_singular_threshold

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.model_patch import ModelPatch  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.pose_per_arm import PosePerArm  # noqa: PLC0415

        d = dict(src_dict)
        _arm = d.pop("arm", UNSET)
        arm: JacobianRequestArm | Unset
        if isinstance(_arm, Unset):
            arm = UNSET
        else:
            arm = JacobianRequestArm(_arm)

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

        _expressed_in = d.pop("expressed_in", UNSET)
        expressed_in: ExpressedInName | Unset
        if isinstance(_expressed_in, Unset):
            expressed_in = UNSET
        else:
            expressed_in = ExpressedInName(_expressed_in)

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

        def _parse_configurations(
            data: object,
        ) -> list[JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]] | None | Unset:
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
                    ) -> JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]:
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
                        if not isinstance(data, dict):
                            raise TypeError()
                        componentsschemas_joint_vector_schema_type_2 = JointVectorSchemaType2.from_dict(data)

                        return componentsschemas_joint_vector_schema_type_2

                    configurations_type_0_item = _parse_configurations_type_0_item(configurations_type_0_item_data)

                    configurations_type_0.append(configurations_type_0_item)

                return configurations_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]] | None | Unset, data)

        configurations = _parse_configurations(d.pop("configurations", UNSET))

        singular_directions = d.pop("singular_directions", UNSET)

        def _parse_near_singular_threshold(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        near_singular_threshold = _parse_near_singular_threshold(d.pop("near_singular_threshold", UNSET))

        jacobian_request = cls(
            arm=arm,
            frame=frame,
            model=model,
            angle_unit=angle_unit,
            check_limits=check_limits,
            tool=tool,
            calibration=calibration,
            expressed_in=expressed_in,
            joints=joints,
            configurations=configurations,
            singular_directions=singular_directions,
            near_singular_threshold=near_singular_threshold,
        )

        jacobian_request.additional_properties = d
        return jacobian_request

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
