from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.ros_duration_out import RosDurationOut


T = TypeVar("T", bound="JointTrajectoryPointOut")


@_attrs_define
class JointTrajectoryPointOut:
    """One `trajectory_msgs/JointTrajectoryPoint`.

    Attributes:
        positions (list[float]): Positions \\[rad\\], in `joint_names` order.
        velocities (list[float]): Velocities \\[rad/s\\].
        accelerations (list[float]): Accelerations \\[rad/s²\\].
        time_from_start (RosDurationOut): ROS 1 `duration`.
    """

    positions: list[float]
    velocities: list[float]
    accelerations: list[float]
    time_from_start: RosDurationOut
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        positions = self.positions

        velocities = self.velocities

        accelerations = self.accelerations

        time_from_start = self.time_from_start.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "positions": positions,
                "velocities": velocities,
                "accelerations": accelerations,
                "time_from_start": time_from_start,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.ros_duration_out import RosDurationOut  # noqa: PLC0415

        d = dict(src_dict)
        positions = cast(list[float], d.pop("positions"))

        velocities = cast(list[float], d.pop("velocities"))

        accelerations = cast(list[float], d.pop("accelerations"))

        time_from_start = RosDurationOut.from_dict(d.pop("time_from_start"))

        joint_trajectory_point_out = cls(
            positions=positions,
            velocities=velocities,
            accelerations=accelerations,
            time_from_start=time_from_start,
        )

        joint_trajectory_point_out.additional_properties = d
        return joint_trajectory_point_out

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
