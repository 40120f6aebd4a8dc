from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.angle_unit import AngleUnit
from ..models.arm_selection import ArmSelection
from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.model_patch import ModelPatch
    from ..models.pose_in import PoseIn
    from ..models.pose_per_arm import PosePerArm


T = TypeVar("T", bound="CommonOptions")


@_attrs_define
class CommonOptions:
    """The options every request shares (flattened into it). An endpoint that does not use one of
    them (say `tool`) answers 422 naming it.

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
    """

    arm: ArmSelection | Unset = UNSET
    frame: FrameName | Unset = UNSET
    model: ModelName | Unset = UNSET
    angle_unit: AngleUnit | Unset = UNSET
    check_limits: bool | Unset = UNSET
    tool: PoseIn | PosePerArm | Unset = UNSET
    calibration: ModelPatch | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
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

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_patch import ModelPatch  # noqa: PLC0415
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

        common_options = cls(
            arm=arm,
            frame=frame,
            model=model,
            angle_unit=angle_unit,
            check_limits=check_limits,
            tool=tool,
            calibration=calibration,
        )

        common_options.additional_properties = d
        return common_options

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
