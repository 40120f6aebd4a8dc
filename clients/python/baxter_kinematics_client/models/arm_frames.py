from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.pose_out import PoseOut


T = TypeVar("T", bound="ArmFrames")


@_attrs_define
class ArmFrames:
    """Named fixed frames of an arm, in the base frame.

    Attributes:
        arm_mount (PoseOut): A pose in a response, in every common form.
        shoulder (PoseOut): A pose in a response, in every common form.
        hand_in_w2 (PoseOut): A pose in a response, in every common form.
    """

    arm_mount: PoseOut
    shoulder: PoseOut
    hand_in_w2: PoseOut
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        arm_mount = self.arm_mount.to_dict()

        shoulder = self.shoulder.to_dict()

        hand_in_w2 = self.hand_in_w2.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm_mount": arm_mount,
                "shoulder": shoulder,
                "hand_in_w2": hand_in_w2,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose_out import PoseOut  # noqa: PLC0415

        d = dict(src_dict)
        arm_mount = PoseOut.from_dict(d.pop("arm_mount"))

        shoulder = PoseOut.from_dict(d.pop("shoulder"))

        hand_in_w2 = PoseOut.from_dict(d.pop("hand_in_w2"))

        arm_frames = cls(
            arm_mount=arm_mount,
            shoulder=shoulder,
            hand_in_w2=hand_in_w2,
        )

        arm_frames.additional_properties = d
        return arm_frames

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
