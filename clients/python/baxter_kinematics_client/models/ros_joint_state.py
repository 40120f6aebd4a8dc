from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.ros_header import RosHeader


T = TypeVar("T", bound="RosJointState")


@_attrs_define
class RosJointState:
    """`sensor_msgs/JointState`: names and positions \\[rad\\].

    Attributes:
        name (list[str]): Full joint names (`left_s0` …), any order; other joints are ignored.
        position (list[float]): Positions \\[rad\\], one per name.
        header (RosHeader | Unset): `std_msgs/Header`.
        velocity (list[float] | Unset): Velocities (not used).
        effort (list[float] | Unset): Efforts (not used).
    """

    name: list[str]
    position: list[float]
    header: RosHeader | Unset = UNSET
    velocity: list[float] | Unset = UNSET
    effort: list[float] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        position = self.position

        header: dict[str, Any] | Unset = UNSET
        if not isinstance(self.header, Unset):
            header = self.header.to_dict()

        velocity: list[float] | Unset = UNSET
        if not isinstance(self.velocity, Unset):
            velocity = self.velocity

        effort: list[float] | Unset = UNSET
        if not isinstance(self.effort, Unset):
            effort = self.effort

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "position": position,
            }
        )
        if header is not UNSET:
            field_dict["header"] = header
        if velocity is not UNSET:
            field_dict["velocity"] = velocity
        if effort is not UNSET:
            field_dict["effort"] = effort

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.ros_header import RosHeader  # noqa: PLC0415

        d = dict(src_dict)
        name = cast(list[str], d.pop("name"))

        position = cast(list[float], d.pop("position"))

        _header = d.pop("header", UNSET)
        header: RosHeader | Unset
        if isinstance(_header, Unset):
            header = UNSET
        else:
            header = RosHeader.from_dict(_header)

        velocity = cast(list[float], d.pop("velocity", UNSET))

        effort = cast(list[float], d.pop("effort", UNSET))

        ros_joint_state = cls(
            name=name,
            position=position,
            header=header,
            velocity=velocity,
            effort=effort,
        )

        return ros_joint_state
