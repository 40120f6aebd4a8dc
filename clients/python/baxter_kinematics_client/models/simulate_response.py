from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.arm_name import ArmName
from ..models.control_name import ControlName
from ..models.frame_name import FrameName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.collision_out import CollisionOut
    from ..models.hold_out import HoldOut
    from ..models.joints_out import JointsOut
    from ..models.saturation_out import SaturationOut
    from ..models.tracking_error import TrackingError
    from ..models.units import Units


T = TypeVar("T", bound="SimulateResponse")


@_attrs_define
class SimulateResponse:
    """The simulated motion.

    Attributes:
        arm (ArmName): Which arm a request is for (`both`: see [`ArmSelection`]); answers echo it.
        frame (FrameName): The frame poses are expressed in.
        units (Units): Units used in a response.
        control (ControlName): The controller.
        integrator (str): Always `"rk4"` (classical fourth-order Runge–Kutta, fixed step). Example: rk4.
        dt (float): Integration step \\[s\\].
        duration (float): Simulated time \\[s\\].
        times (list[float]): Recorded times \\[s\\].
        positions (list[JointsOut]): Positions.
        velocities (list[JointsOut]): Velocities.
        torques (list[JointsOut]): Control torques \\[N·m\\] (after clamping).
        energy (list[float]): Total mechanical energy, kinetic + potential \\[J\\] (potential zero with every centre of
            mass at the base origin).
        kinetic_energy (list[float]): Kinetic energy \\[J\\].
        potential_energy (list[float]): Potential energy \\[J\\].
        saturated (bool): Whether a control torque was clamped to its effort limit.
        saturation (list[SaturationOut]): The joints whose control torque was clamped, in joint order: from when to when
            and how
            much torque the controller asked for. Empty when nothing was clamped.
        hit_stop (bool): Whether a joint hit a stop.
        notes (list[str]): What the answer should be read with: warnings (a pose the arm cannot hold) and what the
            model leaves out (S1's springs).
        hold (HoldOut | None | Unset):
        tracking_error (None | TrackingError | Unset):
        collisions (list[CollisionOut] | None | Unset): With `check_collisions`: the first contact of each pair along
            the recorded motion.
        collision_free (bool | None | Unset): With `check_collisions`: no contact along the whole recorded motion.
    """

    arm: ArmName
    frame: FrameName
    units: Units
    control: ControlName
    integrator: str
    dt: float
    duration: float
    times: list[float]
    positions: list[JointsOut]
    velocities: list[JointsOut]
    torques: list[JointsOut]
    energy: list[float]
    kinetic_energy: list[float]
    potential_energy: list[float]
    saturated: bool
    saturation: list[SaturationOut]
    hit_stop: bool
    notes: list[str]
    hold: HoldOut | None | Unset = UNSET
    tracking_error: None | TrackingError | Unset = UNSET
    collisions: list[CollisionOut] | None | Unset = UNSET
    collision_free: bool | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.hold_out import HoldOut  # noqa: PLC0415
        from ..models.tracking_error import TrackingError  # noqa: PLC0415

        arm = self.arm.value

        frame = self.frame.value

        units = self.units.to_dict()

        control = self.control.value

        integrator = self.integrator

        dt = self.dt

        duration = self.duration

        times = self.times

        positions = []
        for positions_item_data in self.positions:
            positions_item = positions_item_data.to_dict()
            positions.append(positions_item)

        velocities = []
        for velocities_item_data in self.velocities:
            velocities_item = velocities_item_data.to_dict()
            velocities.append(velocities_item)

        torques = []
        for torques_item_data in self.torques:
            torques_item = torques_item_data.to_dict()
            torques.append(torques_item)

        energy = self.energy

        kinetic_energy = self.kinetic_energy

        potential_energy = self.potential_energy

        saturated = self.saturated

        saturation = []
        for saturation_item_data in self.saturation:
            saturation_item = saturation_item_data.to_dict()
            saturation.append(saturation_item)

        hit_stop = self.hit_stop

        notes = self.notes

        hold: dict[str, Any] | None | Unset
        if isinstance(self.hold, Unset):
            hold = UNSET
        elif isinstance(self.hold, HoldOut):
            hold = self.hold.to_dict()
        else:
            hold = self.hold

        tracking_error: dict[str, Any] | None | Unset
        if isinstance(self.tracking_error, Unset):
            tracking_error = UNSET
        elif isinstance(self.tracking_error, TrackingError):
            tracking_error = self.tracking_error.to_dict()
        else:
            tracking_error = self.tracking_error

        collisions: list[dict[str, Any]] | None | Unset
        if isinstance(self.collisions, Unset):
            collisions = UNSET
        elif isinstance(self.collisions, list):
            collisions = []
            for collisions_type_0_item_data in self.collisions:
                collisions_type_0_item = collisions_type_0_item_data.to_dict()
                collisions.append(collisions_type_0_item)

        else:
            collisions = self.collisions

        collision_free: bool | None | Unset
        if isinstance(self.collision_free, Unset):
            collision_free = UNSET
        else:
            collision_free = self.collision_free

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm": arm,
                "frame": frame,
                "units": units,
                "control": control,
                "integrator": integrator,
                "dt": dt,
                "duration": duration,
                "times": times,
                "positions": positions,
                "velocities": velocities,
                "torques": torques,
                "energy": energy,
                "kinetic_energy": kinetic_energy,
                "potential_energy": potential_energy,
                "saturated": saturated,
                "saturation": saturation,
                "hit_stop": hit_stop,
                "notes": notes,
            }
        )
        if hold is not UNSET:
            field_dict["hold"] = hold
        if tracking_error is not UNSET:
            field_dict["tracking_error"] = tracking_error
        if collisions is not UNSET:
            field_dict["collisions"] = collisions
        if collision_free is not UNSET:
            field_dict["collision_free"] = collision_free

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.collision_out import CollisionOut  # noqa: PLC0415
        from ..models.hold_out import HoldOut  # noqa: PLC0415
        from ..models.joints_out import JointsOut  # noqa: PLC0415
        from ..models.saturation_out import SaturationOut  # noqa: PLC0415
        from ..models.tracking_error import TrackingError  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = ArmName(d.pop("arm"))

        frame = FrameName(d.pop("frame"))

        units = Units.from_dict(d.pop("units"))

        control = ControlName(d.pop("control"))

        integrator = d.pop("integrator")

        dt = d.pop("dt")

        duration = d.pop("duration")

        times = cast(list[float], d.pop("times"))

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

        torques = []
        _torques = d.pop("torques")
        for torques_item_data in _torques:
            torques_item = JointsOut.from_dict(torques_item_data)

            torques.append(torques_item)

        energy = cast(list[float], d.pop("energy"))

        kinetic_energy = cast(list[float], d.pop("kinetic_energy"))

        potential_energy = cast(list[float], d.pop("potential_energy"))

        saturated = d.pop("saturated")

        saturation = []
        _saturation = d.pop("saturation")
        for saturation_item_data in _saturation:
            saturation_item = SaturationOut.from_dict(saturation_item_data)

            saturation.append(saturation_item)

        hit_stop = d.pop("hit_stop")

        notes = cast(list[str], d.pop("notes"))

        def _parse_hold(data: object) -> HoldOut | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                hold_type_0 = HoldOut.from_dict(data)

                return hold_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(HoldOut | None | Unset, data)

        hold = _parse_hold(d.pop("hold", UNSET))

        def _parse_tracking_error(data: object) -> None | TrackingError | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                tracking_error_type_0 = TrackingError.from_dict(data)

                return tracking_error_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TrackingError | Unset, data)

        tracking_error = _parse_tracking_error(d.pop("tracking_error", UNSET))

        def _parse_collisions(data: object) -> list[CollisionOut] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                collisions_type_0 = []
                _collisions_type_0 = data
                for collisions_type_0_item_data in _collisions_type_0:
                    collisions_type_0_item = CollisionOut.from_dict(collisions_type_0_item_data)

                    collisions_type_0.append(collisions_type_0_item)

                return collisions_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[CollisionOut] | None | Unset, data)

        collisions = _parse_collisions(d.pop("collisions", UNSET))

        def _parse_collision_free(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        collision_free = _parse_collision_free(d.pop("collision_free", UNSET))

        simulate_response = cls(
            arm=arm,
            frame=frame,
            units=units,
            control=control,
            integrator=integrator,
            dt=dt,
            duration=duration,
            times=times,
            positions=positions,
            velocities=velocities,
            torques=torques,
            energy=energy,
            kinetic_energy=kinetic_energy,
            potential_energy=potential_energy,
            saturated=saturated,
            saturation=saturation,
            hit_stop=hit_stop,
            notes=notes,
            hold=hold,
            tracking_error=tracking_error,
            collisions=collisions,
            collision_free=collision_free,
        )

        simulate_response.additional_properties = d
        return simulate_response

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
