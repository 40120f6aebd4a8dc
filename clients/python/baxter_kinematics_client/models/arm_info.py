from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.arm_frames import ArmFrames
    from ..models.joint_info import JointInfo
    from ..models.link_mass import LinkMass


T = TypeVar("T", bound="ArmInfo")


@_attrs_define
class ArmInfo:
    """One arm of the model.

    Attributes:
        joints (list[JointInfo]): Joints in chain order with their limits.
        hand_link (str): Name of the hand link in the URDF.
        frames (ArmFrames): Named fixed frames of an arm, in the base frame.
        links (list[LinkMass]): The moving bodies' mass properties.
        total_mass (float): Total moving mass \\[kg\\].
    """

    joints: list[JointInfo]
    hand_link: str
    frames: ArmFrames
    links: list[LinkMass]
    total_mass: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        joints = []
        for joints_item_data in self.joints:
            joints_item = joints_item_data.to_dict()
            joints.append(joints_item)

        hand_link = self.hand_link

        frames = self.frames.to_dict()

        links = []
        for links_item_data in self.links:
            links_item = links_item_data.to_dict()
            links.append(links_item)

        total_mass = self.total_mass

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "joints": joints,
                "hand_link": hand_link,
                "frames": frames,
                "links": links,
                "total_mass": total_mass,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.arm_frames import ArmFrames  # noqa: PLC0415
        from ..models.joint_info import JointInfo  # noqa: PLC0415
        from ..models.link_mass import LinkMass  # noqa: PLC0415

        d = dict(src_dict)
        joints = []
        _joints = d.pop("joints")
        for joints_item_data in _joints:
            joints_item = JointInfo.from_dict(joints_item_data)

            joints.append(joints_item)

        hand_link = d.pop("hand_link")

        frames = ArmFrames.from_dict(d.pop("frames"))

        links = []
        _links = d.pop("links")
        for links_item_data in _links:
            links_item = LinkMass.from_dict(links_item_data)

            links.append(links_item)

        total_mass = d.pop("total_mass")

        arm_info = cls(
            joints=joints,
            hand_link=hand_link,
            frames=frames,
            links=links,
            total_mass=total_mass,
        )

        arm_info.additional_properties = d
        return arm_info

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
