from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..models.path_kind import PathKind
from ..models.profile_name import ProfileName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.collision_out import CollisionOut
    from ..models.units import Units


T = TypeVar("T", bound="TrajectoryCommon")


@_attrs_define
class TrajectoryCommon:
    """The fields of every trajectory answer, one arm's or both arms' (flattened into it).

    Attributes:
        frame (FrameName): The frame poses are expressed in.
        model (ModelName): The kinematic model.
        units (Units): Units used in a response.
        profile (ProfileName): The time-scaling profile of every segment.
        path (PathKind): The kind of path.
        duration (float): Total duration \\[s\\] (both arms start at 0 and arrive at this time).
        dt (float): Sampling step \\[s\\].
        waypoint_times (list[float]): When each waypoint is reached \\[s\\] (`time_optimal`: at closest approach;
            `cartesian`:
            the start, then each waypoint reached).
        within_limits (bool): Whether every peak is within its cap (always true when auto-timed; measured peaks within
            1e-3 of the velocity caps and 1 % of the acceleration and effort caps).
        times (list[float]): Sample times \\[s\\]: `0, dt, 2dt, …` and the end.
        max_deviation (float | None | Unset): `time_optimal`: the blends' largest deviation (angle unit).
        fraction (float | None | Unset): `cartesian`: the share of the path's steps achieved (1 when all of it).
        notes (list[str] | Unset): Remarks on the answer (with `effort_limits`: the S1-spring caveat, and where s1
            limits
            the timing).
        collisions (list[CollisionOut] | None | Unset): With `check_collisions`: the first contact of each pair along
            the motion, by time.
        collision_free (bool | None | Unset): With `check_collisions`: no contact along the whole motion.
    """

    frame: FrameName
    model: ModelName
    units: Units
    profile: ProfileName
    path: PathKind
    duration: float
    dt: float
    waypoint_times: list[float]
    within_limits: bool
    times: list[float]
    max_deviation: float | None | Unset = UNSET
    fraction: float | None | Unset = UNSET
    notes: list[str] | Unset = UNSET
    collisions: list[CollisionOut] | None | Unset = UNSET
    collision_free: bool | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        frame = self.frame.value

        model = self.model.value

        units = self.units.to_dict()

        profile = self.profile.value

        path = self.path.value

        duration = self.duration

        dt = self.dt

        waypoint_times = self.waypoint_times

        within_limits = self.within_limits

        times = self.times

        max_deviation: float | None | Unset
        if isinstance(self.max_deviation, Unset):
            max_deviation = UNSET
        else:
            max_deviation = self.max_deviation

        fraction: float | None | Unset
        if isinstance(self.fraction, Unset):
            fraction = UNSET
        else:
            fraction = self.fraction

        notes: list[str] | Unset = UNSET
        if not isinstance(self.notes, Unset):
            notes = self.notes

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
                "frame": frame,
                "model": model,
                "units": units,
                "profile": profile,
                "path": path,
                "duration": duration,
                "dt": dt,
                "waypoint_times": waypoint_times,
                "within_limits": within_limits,
                "times": times,
            }
        )
        if max_deviation is not UNSET:
            field_dict["max_deviation"] = max_deviation
        if fraction is not UNSET:
            field_dict["fraction"] = fraction
        if notes is not UNSET:
            field_dict["notes"] = notes
        if collisions is not UNSET:
            field_dict["collisions"] = collisions
        if collision_free is not UNSET:
            field_dict["collision_free"] = collision_free

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.collision_out import CollisionOut  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        frame = FrameName(d.pop("frame"))

        model = ModelName(d.pop("model"))

        units = Units.from_dict(d.pop("units"))

        profile = ProfileName(d.pop("profile"))

        path = PathKind(d.pop("path"))

        duration = d.pop("duration")

        dt = d.pop("dt")

        waypoint_times = cast(list[float], d.pop("waypoint_times"))

        within_limits = d.pop("within_limits")

        times = cast(list[float], d.pop("times"))

        def _parse_max_deviation(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_deviation = _parse_max_deviation(d.pop("max_deviation", UNSET))

        def _parse_fraction(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        fraction = _parse_fraction(d.pop("fraction", UNSET))

        notes = cast(list[str], d.pop("notes", UNSET))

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

        trajectory_common = cls(
            frame=frame,
            model=model,
            units=units,
            profile=profile,
            path=path,
            duration=duration,
            dt=dt,
            waypoint_times=waypoint_times,
            within_limits=within_limits,
            times=times,
            max_deviation=max_deviation,
            fraction=fraction,
            notes=notes,
            collisions=collisions,
            collision_free=collision_free,
        )

        trajectory_common.additional_properties = d
        return trajectory_common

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
