from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.pose_out import PoseOut


T = TypeVar("T", bound="LinkPose")


@_attrs_define
class LinkPose:
    """A named frame's pose.

    Attributes:
        name (str): `s0` … `w2` (the joint's frame after its rotation: the URDF child link), `hand` or `tool`.
        pose (PoseOut): A pose in a response, in every common form.
    """

    name: str
    pose: PoseOut
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        pose = self.pose.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
                "pose": pose,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose_out import PoseOut  # noqa: PLC0415

        d = dict(src_dict)
        name = d.pop("name")

        pose = PoseOut.from_dict(d.pop("pose"))

        link_pose = cls(
            name=name,
            pose=pose,
        )

        link_pose.additional_properties = d
        return link_pose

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
