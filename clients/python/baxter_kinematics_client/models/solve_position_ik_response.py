from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.ros_joint_state import RosJointState


T = TypeVar("T", bound="SolvePositionIkResponse")


@_attrs_define
class SolvePositionIkResponse:
    """The `SolvePositionIK` answer.

    Attributes:
        joints (list[RosJointState]): `joints[i]`: the solution for `pose_stamp[i]`, full joint names in chain order
            (all
            positions 0 when invalid).
        is_valid (list[bool]): `isValid[i]`: whether `joints[i]` is a solution.
        result_type (list[int]): `result_type[i]`: 0 `RESULT_INVALID`, 1 a solution from the user seed, 3 from the
            service's own seed (the middle of the joint ranges, then random restarts).
    """

    joints: list[RosJointState]
    is_valid: list[bool]
    result_type: list[int]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        joints = []
        for joints_item_data in self.joints:
            joints_item = joints_item_data.to_dict()
            joints.append(joints_item)

        is_valid = self.is_valid

        result_type = self.result_type

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "joints": joints,
                "isValid": is_valid,
                "result_type": result_type,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.ros_joint_state import RosJointState  # noqa: PLC0415

        d = dict(src_dict)
        joints = []
        _joints = d.pop("joints")
        for joints_item_data in _joints:
            joints_item = RosJointState.from_dict(joints_item_data)

            joints.append(joints_item)

        is_valid = cast(list[bool], d.pop("isValid"))

        result_type = cast(list[int], d.pop("result_type"))

        solve_position_ik_response = cls(
            joints=joints,
            is_valid=is_valid,
            result_type=result_type,
        )

        solve_position_ik_response.additional_properties = d
        return solve_position_ik_response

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
