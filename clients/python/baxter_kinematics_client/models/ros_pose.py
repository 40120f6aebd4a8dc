from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.ros_point import RosPoint
    from ..models.ros_quaternion import RosQuaternion


T = TypeVar("T", bound="RosPose")


@_attrs_define
class RosPose:
    """`geometry_msgs/Pose`.

    Attributes:
        position (RosPoint): `geometry_msgs/Point` \\[m\\].
        orientation (RosQuaternion): `geometry_msgs/Quaternion`, scalar last; within 1e-3 of unit length (it is
            normalised).
    """

    position: RosPoint
    orientation: RosQuaternion

    def to_dict(self) -> dict[str, Any]:
        position = self.position.to_dict()

        orientation = self.orientation.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "position": position,
                "orientation": orientation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.ros_point import RosPoint  # noqa: PLC0415
        from ..models.ros_quaternion import RosQuaternion  # noqa: PLC0415

        d = dict(src_dict)
        position = RosPoint.from_dict(d.pop("position"))

        orientation = RosQuaternion.from_dict(d.pop("orientation"))

        ros_pose = cls(
            position=position,
            orientation=orientation,
        )

        return ros_pose
