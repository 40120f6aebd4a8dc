from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.arm_name import ArmName

if TYPE_CHECKING:
    from ..models.origin import Origin


T = TypeVar("T", bound="ModelPatch")


@_attrs_define
class ModelPatch:
    """A calibrated arm as a request sends it back in `calibration` (`/fk`, `/ik`, `/jacobian`,
    `/velocity`, `/dynamics`, `/trajectory`): the arm's whole kinematic geometry, in m and rad
    whatever the request's `angle_unit`.

        Attributes:
            arm (ArmName): Which arm a request is for (`both`: see [`ArmSelection`]); answers echo it.
            mount (Origin): A joint origin, mount or hand placement: URDF `<origin>` numbers.
            joints (list[Origin]): Each joint's origin at zero reading: s0 in the mount frame, then each in the previous
                joint's frame.
            hand (Origin): A joint origin, mount or hand placement: URDF `<origin>` numbers.
            joint_offsets (list[float]): Encoder offsets, s0 … w2 \\[rad\\]: the joint angle is the reading plus the offset.
    """

    arm: ArmName
    mount: Origin
    joints: list[Origin]
    hand: Origin
    joint_offsets: list[float]

    def to_dict(self) -> dict[str, Any]:
        arm = self.arm.value

        mount = self.mount.to_dict()

        joints = []
        for joints_item_data in self.joints:
            joints_item = joints_item_data.to_dict()
            joints.append(joints_item)

        hand = self.hand.to_dict()

        joint_offsets = self.joint_offsets

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "arm": arm,
                "mount": mount,
                "joints": joints,
                "hand": hand,
                "joint_offsets": joint_offsets,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.origin import Origin  # noqa: PLC0415

        d = dict(src_dict)
        arm = ArmName(d.pop("arm"))

        mount = Origin.from_dict(d.pop("mount"))

        joints = []
        _joints = d.pop("joints")
        for joints_item_data in _joints:
            joints_item = Origin.from_dict(joints_item_data)

            joints.append(joints_item)

        hand = Origin.from_dict(d.pop("hand"))

        joint_offsets = cast(list[float], d.pop("joint_offsets"))

        model_patch = cls(
            arm=arm,
            mount=mount,
            joints=joints,
            hand=hand,
            joint_offsets=joint_offsets,
        )

        return model_patch
