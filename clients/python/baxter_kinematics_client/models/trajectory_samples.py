from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.joints_out import JointsOut


T = TypeVar("T", bound="TrajectorySamples")


@_attrs_define
class TrajectorySamples:
    """The waypoints, the caps, the peaks and the samples of one arm's trajectory.

    Attributes:
        waypoints (list[JointsOut]): The joint waypoints (pose waypoints solved; a Cartesian path: the start, then each
            waypoint reached).
        velocity_limits (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        acceleration_limits (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        peak_velocity (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        peak_acceleration (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        positions (list[JointsOut]): Positions at each sample.
        velocities (list[JointsOut]): Velocities at each sample.
        accelerations (list[JointsOut]): Accelerations at each sample.
        torques (list[JointsOut] | None | Unset): With `include: ["torques"]`: inverse-dynamics torques at each sample
            \\[N·m\\]
            (each arm's own rigid-body model, `gravity` and its hand's `payload`).
    """

    waypoints: list[JointsOut]
    velocity_limits: JointsOut
    acceleration_limits: JointsOut
    peak_velocity: JointsOut
    peak_acceleration: JointsOut
    positions: list[JointsOut]
    velocities: list[JointsOut]
    accelerations: list[JointsOut]
    torques: list[JointsOut] | None | Unset = UNSET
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
        from ..models.joints_out import JointsOut  # noqa: PLC0415

        d = dict(src_dict)
        waypoints = []
        _waypoints = d.pop("waypoints")
        for waypoints_item_data in _waypoints:
            waypoints_item = JointsOut.from_dict(waypoints_item_data)

            waypoints.append(waypoints_item)

        velocity_limits = JointsOut.from_dict(d.pop("velocity_limits"))

        acceleration_limits = JointsOut.from_dict(d.pop("acceleration_limits"))

        peak_velocity = JointsOut.from_dict(d.pop("peak_velocity"))

        peak_acceleration = JointsOut.from_dict(d.pop("peak_acceleration"))

        positions = []
        _positions = d.pop("positions")
        for positions_item_data in _positions:
            positions_item = JointsOut.from_dict(positions_item_data)

            positions.append(positions_item)

        velocities = []
        _velocities = d.pop("velocities")
        for velocities_item_data in _velocities:
            velocities_item = JointsOut.from_dict(velocities_item_data)

            velocities.append(velocities_item)

        accelerations = []
        _accelerations = d.pop("accelerations")
        for accelerations_item_data in _accelerations:
            accelerations_item = JointsOut.from_dict(accelerations_item_data)

            accelerations.append(accelerations_item)

        def _parse_torques(data: object) -> list[JointsOut] | None | Unset:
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
                    torques_type_0_item = JointsOut.from_dict(torques_type_0_item_data)

                    torques_type_0.append(torques_type_0_item)

                return torques_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[JointsOut] | None | Unset, data)

        torques = _parse_torques(d.pop("torques", UNSET))

        trajectory_samples = cls(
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

        trajectory_samples.additional_properties = d
        return trajectory_samples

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
