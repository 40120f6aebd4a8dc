from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.angle_unit import AngleUnit
from ..models.arm_name import ArmName
from ..models.expressed_in_name import ExpressedInName
from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.pose_in import PoseIn


T = TypeVar("T", bound="JacobianRequest")


@_attrs_define
class JacobianRequest:
    """A Jacobian request: `joints` (one configuration) or `configurations` (a batch).

    Example:
        {'arm': 'left', 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0, 's1': -0.55, 'w0': 0.0, 'w1': 1.26, 'w2': 0.0}}

    Attributes:
        arm (ArmName | Unset): Which arm.
        frame (FrameName | Unset): The frame poses are expressed in.
        expressed_in (ExpressedInName | Unset): The axes a Jacobian or twist is expressed in; the reference point is
            always the
            end-effector.
        model (ModelName | Unset): The kinematic model.
        angle_unit (AngleUnit | Unset): The unit of every angle in a request and its response.
        check_limits (bool | Unset): Reject joint values outside the URDF limits (default true).
        joints (JointVectorSchemaType1 | list[float] | None | Unset):
        configurations (list[JointVectorSchemaType1 | list[float]] | None | Unset): A batch of joint vectors; the
            response has `results` in the same order.
        tool (None | PoseIn | Unset):
        singular_directions (bool | Unset): Also return the singular directions (default false).
        near_singular_threshold (float | None | Unset): `near_singular` is set when the smallest singular value is below
            this (m/rad, default
            0.04; must be positive). A `tool` offset is at most 1000 m. Example: 0.04.
    """

    arm: ArmName | Unset = UNSET
    frame: FrameName | Unset = UNSET
    expressed_in: ExpressedInName | Unset = UNSET
    model: ModelName | Unset = UNSET
    angle_unit: AngleUnit | Unset = UNSET
    check_limits: bool | Unset = UNSET
    joints: JointVectorSchemaType1 | list[float] | None | Unset = UNSET
    configurations: list[JointVectorSchemaType1 | list[float]] | None | Unset = UNSET
    tool: None | PoseIn | Unset = UNSET
    singular_directions: bool | Unset = UNSET
    near_singular_threshold: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415

        arm: str | Unset = UNSET
        if not isinstance(self.arm, Unset):
            arm = self.arm.value

        frame: str | Unset = UNSET
        if not isinstance(self.frame, Unset):
            frame = self.frame.value

        expressed_in: str | Unset = UNSET
        if not isinstance(self.expressed_in, Unset):
            expressed_in = self.expressed_in.value

        model: str | Unset = UNSET
        if not isinstance(self.model, Unset):
            model = self.model.value

        angle_unit: str | Unset = UNSET
        if not isinstance(self.angle_unit, Unset):
            angle_unit = self.angle_unit.value

        check_limits = self.check_limits

        joints: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.joints, Unset):
            joints = UNSET
        elif isinstance(self.joints, list):
            joints = self.joints

        elif isinstance(self.joints, JointVectorSchemaType1):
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

                else:
                    configurations_type_0_item = configurations_type_0_item_data.to_dict()

                configurations.append(configurations_type_0_item)

        else:
            configurations = self.configurations

        tool: dict[str, Any] | None | Unset
        if isinstance(self.tool, Unset):
            tool = UNSET
        elif isinstance(self.tool, PoseIn):
            tool = self.tool.to_dict()
        else:
            tool = self.tool

        singular_directions = self.singular_directions

        near_singular_threshold: float | None | Unset
        if isinstance(self.near_singular_threshold, Unset):
            near_singular_threshold = UNSET
        else:
            near_singular_threshold = self.near_singular_threshold

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if arm is not UNSET:
            field_dict["arm"] = arm
        if frame is not UNSET:
            field_dict["frame"] = frame
        if expressed_in is not UNSET:
            field_dict["expressed_in"] = expressed_in
        if model is not UNSET:
            field_dict["model"] = model
        if angle_unit is not UNSET:
            field_dict["angle_unit"] = angle_unit
        if check_limits is not UNSET:
            field_dict["check_limits"] = check_limits
        if joints is not UNSET:
            field_dict["joints"] = joints
        if configurations is not UNSET:
            field_dict["configurations"] = configurations
        if tool is not UNSET:
            field_dict["tool"] = tool
        if singular_directions is not UNSET:
            field_dict["singular_directions"] = singular_directions
        if near_singular_threshold is not UNSET:
            field_dict["near_singular_threshold"] = near_singular_threshold

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415

        d = dict(src_dict)
        _arm = d.pop("arm", UNSET)
        arm: ArmName | Unset
        if isinstance(_arm, Unset):
            arm = UNSET
        else:
            arm = ArmName(_arm)

        _frame = d.pop("frame", UNSET)
        frame: FrameName | Unset
        if isinstance(_frame, Unset):
            frame = UNSET
        else:
            frame = FrameName(_frame)

        _expressed_in = d.pop("expressed_in", UNSET)
        expressed_in: ExpressedInName | Unset
        if isinstance(_expressed_in, Unset):
            expressed_in = UNSET
        else:
            expressed_in = ExpressedInName(_expressed_in)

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

        def _parse_joints(data: object) -> JointVectorSchemaType1 | list[float] | None | Unset:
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
            return cast(JointVectorSchemaType1 | list[float] | None | Unset, data)

        joints = _parse_joints(d.pop("joints", UNSET))

        def _parse_configurations(data: object) -> list[JointVectorSchemaType1 | list[float]] | None | Unset:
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

                    def _parse_configurations_type_0_item(data: object) -> JointVectorSchemaType1 | list[float]:
                        try:
                            if not isinstance(data, list):
                                raise TypeError()
                            componentsschemas_joint_vector_schema_type_0 = cast(list[float], data)

                            return componentsschemas_joint_vector_schema_type_0
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        if not isinstance(data, dict):
                            raise TypeError()
                        componentsschemas_joint_vector_schema_type_1 = JointVectorSchemaType1.from_dict(data)

                        return componentsschemas_joint_vector_schema_type_1

                    configurations_type_0_item = _parse_configurations_type_0_item(configurations_type_0_item_data)

                    configurations_type_0.append(configurations_type_0_item)

                return configurations_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[JointVectorSchemaType1 | list[float]] | None | Unset, data)

        configurations = _parse_configurations(d.pop("configurations", UNSET))

        def _parse_tool(data: object) -> None | PoseIn | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                tool_type_0 = PoseIn.from_dict(data)

                return tool_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PoseIn | Unset, data)

        tool = _parse_tool(d.pop("tool", UNSET))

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
            expressed_in=expressed_in,
            model=model,
            angle_unit=angle_unit,
            check_limits=check_limits,
            joints=joints,
            configurations=configurations,
            tool=tool,
            singular_directions=singular_directions,
            near_singular_threshold=near_singular_threshold,
        )

        return jacobian_request
