from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.joints_per_arm import JointsPerArm


T = TypeVar("T", bound="TrajectorySamplesPerArm")


@_attrs_define
class TrajectorySamplesPerArm:
    """The waypoints, the caps, the peaks and the samples of a both-arm trajectory, each arm's
    keyed by arm.

        Attributes:
            waypoints (list[JointsPerArm]): The joint waypoints (pose waypoints solved; a Cartesian path: the start, then
                each
                waypoint reached).
            velocity_limits (JointsPerArm): A joint vector per arm.
            acceleration_limits (JointsPerArm): A joint vector per arm.
            peak_velocity (JointsPerArm): A joint vector per arm.
            peak_acceleration (JointsPerArm): A joint vector per arm.
            positions (list[JointsPerArm]): Positions at each sample.
            velocities (list[JointsPerArm]): Velocities at each sample.
            accelerations (list[JointsPerArm]): Accelerations at each sample.
            torques (list[JointsPerArm] | None | Unset): With `include: ["torques"]`: inverse-dynamics torques at each
                sample \\[N·m\\]
                (each arm's own rigid-body model, `gravity` and its hand's `payload`).
    """

    waypoints: list[JointsPerArm]
    velocity_limits: JointsPerArm
    acceleration_limits: JointsPerArm
    peak_velocity: JointsPerArm
    peak_acceleration: JointsPerArm
    positions: list[JointsPerArm]
    velocities: list[JointsPerArm]
    accelerations: list[JointsPerArm]
    torques: list[JointsPerArm] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        waypoints = []
        for waypoints_item_data in self.waypoints:
            waypoints_item = waypoints_item_data.to_dict()
            waypoints.append(waypoints_item)

        velocity_limits = self.velocity_limits.to_dict()

        acceleration_limits = self.acceleration_limits.to_dict()

        peak_velocity = self.peak_velocity.to_dict()

        peak_acceleration = self.peak_acceleration.to_dict()

        positions = []
        for positions_item_data in self.positions:
            positions_item = positions_item_data.to_dict()
            positions.append(positions_item)

        velocities = []
        for velocities_item_data in self.velocities:
            velocities_item = velocities_item_data.to_dict()
            velocities.append(velocities_item)

        accelerations = []
        for accelerations_item_data in self.accelerations:
            accelerations_item = accelerations_item_data.to_dict()
            accelerations.append(accelerations_item)

        torques: list[dict[str, Any]] | None | Unset
        if isinstance(self.torques, Unset):
            torques = UNSET
        elif isinstance(self.torques, list):
            torques = []
            for torques_type_0_item_data in self.torques:
                torques_type_0_item = torques_type_0_item_data.to_dict()
                torques.append(torques_type_0_item)

        else:
            torques = self.torques

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "waypoints": waypoints,
                "velocity_limits": velocity_limits,
                "acceleration_limits": acceleration_limits,
                "peak_velocity": peak_velocity,
                "peak_acceleration": peak_acceleration,
                "positions": positions,
                "velocities": velocities,
                "accelerations": accelerations,
            }
        )
        if torques is not UNSET:
            field_dict["torques"] = torques

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joints_per_arm import JointsPerArm  # noqa: PLC0415

        d = dict(src_dict)
        waypoints = []
        _waypoints = d.pop("waypoints")
        for waypoints_item_data in _waypoints:
            waypoints_item = JointsPerArm.from_dict(waypoints_item_data)

            waypoints.append(waypoints_item)

        velocity_limits = JointsPerArm.from_dict(d.pop("velocity_limits"))

        acceleration_limits = JointsPerArm.from_dict(d.pop("acceleration_limits"))

        peak_velocity = JointsPerArm.from_dict(d.pop("peak_velocity"))

        peak_acceleration = JointsPerArm.from_dict(d.pop("peak_acceleration"))

        positions = []
        _positions = d.pop("positions")
        for positions_item_data in _positions:
            positions_item = JointsPerArm.from_dict(positions_item_data)

            positions.append(positions_item)

        velocities = []
        _velocities = d.pop("velocities")
        for velocities_item_data in _velocities:
            velocities_item = JointsPerArm.from_dict(velocities_item_data)

            velocities.append(velocities_item)

        accelerations = []
        _accelerations = d.pop("accelerations")
        for accelerations_item_data in _accelerations:
            accelerations_item = JointsPerArm.from_dict(accelerations_item_data)

            accelerations.append(accelerations_item)

        def _parse_torques(data: object) -> list[JointsPerArm] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                torques_type_0 = []
                _torques_type_0 = data
                for torques_type_0_item_data in _torques_type_0:
                    torques_type_0_item = JointsPerArm.from_dict(torques_type_0_item_data)

                    torques_type_0.append(torques_type_0_item)

                return torques_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[JointsPerArm] | None | Unset, data)

        torques = _parse_torques(d.pop("torques", UNSET))

        trajectory_samples_per_arm = cls(
            waypoints=waypoints,
            velocity_limits=velocity_limits,
            acceleration_limits=acceleration_limits,
            peak_velocity=peak_velocity,
            peak_acceleration=peak_acceleration,
            positions=positions,
            velocities=velocities,
            accelerations=accelerations,
            torques=torques,
        )

        trajectory_samples_per_arm.additional_properties = d
        return trajectory_samples_per_arm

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
