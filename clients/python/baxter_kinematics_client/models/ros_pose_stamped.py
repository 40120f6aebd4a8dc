from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.ros_header import RosHeader
    from ..models.ros_pose import RosPose


T = TypeVar("T", bound="RosPoseStamped")


@_attrs_define
class RosPoseStamped:
    """`geometry_msgs/PoseStamped`: the endpoint (`<limb>_gripper`) pose in `base`.

    Attributes:
        pose (RosPose): `geometry_msgs/Pose`.
        header (RosHeader | Unset): `std_msgs/Header`.
    """

    pose: RosPose
    header: RosHeader | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        pose = self.pose.to_dict()

        header: dict[str, Any] | Unset = UNSET
        if not isinstance(self.header, Unset):
            header = self.header.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pose": pose,
            }
        )
        if header is not UNSET:
            field_dict["header"] = header

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.ros_header import RosHeader  # noqa: PLC0415
        from ..models.ros_pose import RosPose  # noqa: PLC0415

        d = dict(src_dict)
        pose = RosPose.from_dict(d.pop("pose"))

        _header = d.pop("header", UNSET)
        header: RosHeader | Unset
        if isinstance(_header, Unset):
            header = UNSET
        else:
            header = RosHeader.from_dict(_header)

        ros_pose_stamped = cls(
            pose=pose,
            header=header,
        )

        return ros_pose_stamped
