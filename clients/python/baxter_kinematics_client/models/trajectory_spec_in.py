from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.profile_name import ProfileName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.per_joint_schema_type_1_type_1 import PerJointSchemaType1Type1
    from ..models.per_joint_schema_type_1_type_2 import PerJointSchemaType1Type2
    from ..models.waypoint_schema_type_0_type_1 import WaypointSchemaType0Type1
    from ..models.waypoint_schema_type_0_type_2 import WaypointSchemaType0Type2
    from ..models.waypoint_schema_type_1 import WaypointSchemaType1


T = TypeVar("T", bound="TrajectorySpecIn")


@_attrs_define
class TrajectorySpecIn:
    """The reference of `pd` and `computed_torque`: the fields of a `/trajectory` request.

    Attributes:
        waypoints (list[list[float] | WaypointSchemaType0Type1 | WaypointSchemaType0Type2 | WaypointSchemaType1]):
            Waypoints (joint vectors or `{"pose": …}`), at least 2.
        profile (ProfileName | Unset): The time-scaling profile of every segment.
        durations (list[float] | None | Unset): Segment durations \\[s\\]; without them, the shortest within the limits.
        max_acceleration (float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset):
        velocity_scale (float | None | Unset): Fraction of the URDF velocity limits, in (0, 1] (default 1).
    """

    waypoints: list[list[float] | WaypointSchemaType0Type1 | WaypointSchemaType0Type2 | WaypointSchemaType1]
    profile: ProfileName | Unset = UNSET
    durations: list[float] | None | Unset = UNSET
    max_acceleration: float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset = UNSET
    velocity_scale: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.per_joint_schema_type_1_type_1 import PerJointSchemaType1Type1  # noqa: PLC0415
        from ..models.per_joint_schema_type_1_type_2 import PerJointSchemaType1Type2  # noqa: PLC0415
        from ..models.waypoint_schema_type_0_type_1 import WaypointSchemaType0Type1  # noqa: PLC0415
        from ..models.waypoint_schema_type_0_type_2 import WaypointSchemaType0Type2  # noqa: PLC0415

        waypoints = []
        for waypoints_item_data in self.waypoints:
            waypoints_item: dict[str, Any] | list[float]
            if isinstance(waypoints_item_data, list):
                waypoints_item = waypoints_item_data

            elif isinstance(waypoints_item_data, WaypointSchemaType0Type1):
                waypoints_item = waypoints_item_data.to_dict()
            elif isinstance(waypoints_item_data, WaypointSchemaType0Type2):
                waypoints_item = waypoints_item_data.to_dict()
            else:
                waypoints_item = waypoints_item_data.to_dict()

            waypoints.append(waypoints_item)

        profile: str | Unset = UNSET
        if not isinstance(self.profile, Unset):
            profile = self.profile.value

        durations: list[float] | None | Unset
        if isinstance(self.durations, Unset):
            durations = UNSET
        elif isinstance(self.durations, list):
            durations = self.durations

        else:
            durations = self.durations

        max_acceleration: dict[str, Any] | float | list[float] | None | Unset
        if isinstance(self.max_acceleration, Unset):
            max_acceleration = UNSET
        elif isinstance(self.max_acceleration, list):
            max_acceleration = self.max_acceleration

        elif isinstance(self.max_acceleration, PerJointSchemaType1Type1):
            max_acceleration = self.max_acceleration.to_dict()
        elif isinstance(self.max_acceleration, PerJointSchemaType1Type2):
            max_acceleration = self.max_acceleration.to_dict()
        else:
            max_acceleration = self.max_acceleration

        velocity_scale: float | None | Unset
        if isinstance(self.velocity_scale, Unset):
            velocity_scale = UNSET
        else:
            velocity_scale = self.velocity_scale

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "waypoints": waypoints,
            }
        )
        if profile is not UNSET:
            field_dict["profile"] = profile
        if durations is not UNSET:
            field_dict["durations"] = durations
        if max_acceleration is not UNSET:
            field_dict["max_acceleration"] = max_acceleration
        if velocity_scale is not UNSET:
            field_dict["velocity_scale"] = velocity_scale

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.per_joint_schema_type_1_type_1 import PerJointSchemaType1Type1  # noqa: PLC0415
        from ..models.per_joint_schema_type_1_type_2 import PerJointSchemaType1Type2  # noqa: PLC0415
        from ..models.waypoint_schema_type_0_type_1 import WaypointSchemaType0Type1  # noqa: PLC0415
        from ..models.waypoint_schema_type_0_type_2 import WaypointSchemaType0Type2  # noqa: PLC0415
        from ..models.waypoint_schema_type_1 import WaypointSchemaType1  # noqa: PLC0415

        d = dict(src_dict)
        waypoints = []
        _waypoints = d.pop("waypoints")
        for waypoints_item_data in _waypoints:

            def _parse_waypoints_item(
                data: object,
            ) -> list[float] | WaypointSchemaType0Type1 | WaypointSchemaType0Type2 | WaypointSchemaType1:
                try:
                    if not isinstance(data, list):
                        raise TypeError()
                    componentsschemas_waypoint_schema_type_0_type_0 = cast(list[float], data)

                    return componentsschemas_waypoint_schema_type_0_type_0
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_waypoint_schema_type_0_type_1 = WaypointSchemaType0Type1.from_dict(data)

                    return componentsschemas_waypoint_schema_type_0_type_1
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_waypoint_schema_type_0_type_2 = WaypointSchemaType0Type2.from_dict(data)

                    return componentsschemas_waypoint_schema_type_0_type_2
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_waypoint_schema_type_1 = WaypointSchemaType1.from_dict(data)

                return componentsschemas_waypoint_schema_type_1

            waypoints_item = _parse_waypoints_item(waypoints_item_data)

            waypoints.append(waypoints_item)

        _profile = d.pop("profile", UNSET)
        profile: ProfileName | Unset
        if isinstance(_profile, Unset):
            profile = UNSET
        else:
            profile = ProfileName(_profile)

        def _parse_durations(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                durations_type_0 = cast(list[float], data)

                return durations_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        durations = _parse_durations(d.pop("durations", UNSET))

        def _parse_max_acceleration(
            data: object,
        ) -> float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_0 = cast(list[float], data)

                return componentsschemas_per_joint_schema_type_1_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_1 = PerJointSchemaType1Type1.from_dict(data)

                return componentsschemas_per_joint_schema_type_1_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_2 = PerJointSchemaType1Type2.from_dict(data)

                return componentsschemas_per_joint_schema_type_1_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | list[float] | None | PerJointSchemaType1Type1 | PerJointSchemaType1Type2 | Unset, data)

        max_acceleration = _parse_max_acceleration(d.pop("max_acceleration", UNSET))

        def _parse_velocity_scale(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        velocity_scale = _parse_velocity_scale(d.pop("velocity_scale", UNSET))

        trajectory_spec_in = cls(
            waypoints=waypoints,
            profile=profile,
            durations=durations,
            max_acceleration=max_acceleration,
            velocity_scale=velocity_scale,
        )

        return trajectory_spec_in
