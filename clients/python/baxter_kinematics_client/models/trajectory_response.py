from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.arm_name import ArmName
from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..models.profile_name import ProfileName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.effort_report import EffortReport
    from ..models.joints_out import JointsOut
    from ..models.pose_out import PoseOut
    from ..models.units import Units


T = TypeVar("T", bound="TrajectoryResponse")


@_attrs_define
class TrajectoryResponse:
    """A sampled trajectory.

    Attributes:
        arm (ArmName): Which arm a request is for (`both`: see [`ArmSelection`]); answers echo it.
        frame (FrameName): The frame poses are expressed in.
        model (ModelName): The kinematic model.
        units (Units): Units used in a response.
        profile (ProfileName): The time-scaling profile of every segment.
        duration (float): Total duration \\[s\\].
        dt (float): Sampling step \\[s\\].
        waypoints (list[JointsOut]): The waypoints as joint vectors (pose waypoints solved).
        waypoint_times (list[float]): When each waypoint is reached \\[s\\].
        segment_durations (list[float]): Duration of each segment \\[s\\].
        velocity_limits (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        acceleration_limits (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        peak_velocity (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        peak_acceleration (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        within_limits (bool): Whether every peak is within its cap (always true when auto-timed).
        times (list[float]): Sample times \\[s\\]: `0, dt, 2dt, …` and the end.
        positions (list[JointsOut]): Positions at each sample.
        velocities (list[JointsOut]): Velocities at each sample.
        accelerations (list[JointsOut]): Accelerations at each sample.
        torques (list[JointsOut] | None | Unset): With `include: ["torques"]`: inverse-dynamics torques at each sample
            \\[N·m\\].
        effort (EffortReport | None | Unset):
        hand_path (list[PoseOut] | None | Unset): With `include: ["cartesian"]`: the end-effector pose at each sample,
            in `frame`.
    """

    arm: ArmName
    frame: FrameName
    model: ModelName
    units: Units
    profile: ProfileName
    duration: float
    dt: float
    waypoints: list[JointsOut]
    waypoint_times: list[float]
    segment_durations: list[float]
    velocity_limits: JointsOut
    acceleration_limits: JointsOut
    peak_velocity: JointsOut
    peak_acceleration: JointsOut
    within_limits: bool
    times: list[float]
    positions: list[JointsOut]
    velocities: list[JointsOut]
    accelerations: list[JointsOut]
    torques: list[JointsOut] | None | Unset = UNSET
    effort: EffortReport | None | Unset = UNSET
    hand_path: list[PoseOut] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.effort_report import EffortReport  # noqa: PLC0415

        arm = self.arm.value

        frame = self.frame.value

        model = self.model.value

        units = self.units.to_dict()

        profile = self.profile.value

        duration = self.duration

        dt = self.dt

        waypoints = []
        for waypoints_item_data in self.waypoints:
            waypoints_item = waypoints_item_data.to_dict()
            waypoints.append(waypoints_item)

        waypoint_times = self.waypoint_times

        segment_durations = self.segment_durations

        velocity_limits = self.velocity_limits.to_dict()

        acceleration_limits = self.acceleration_limits.to_dict()

        peak_velocity = self.peak_velocity.to_dict()

        peak_acceleration = self.peak_acceleration.to_dict()

        within_limits = self.within_limits

        times = self.times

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

        effort: dict[str, Any] | None | Unset
        if isinstance(self.effort, Unset):
            effort = UNSET
        elif isinstance(self.effort, EffortReport):
            effort = self.effort.to_dict()
        else:
            effort = self.effort

        hand_path: list[dict[str, Any]] | None | Unset
        if isinstance(self.hand_path, Unset):
            hand_path = UNSET
        elif isinstance(self.hand_path, list):
            hand_path = []
            for hand_path_type_0_item_data in self.hand_path:
                hand_path_type_0_item = hand_path_type_0_item_data.to_dict()
                hand_path.append(hand_path_type_0_item)

        else:
            hand_path = self.hand_path

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm": arm,
                "frame": frame,
                "model": model,
                "units": units,
                "profile": profile,
                "duration": duration,
                "dt": dt,
                "waypoints": waypoints,
                "waypoint_times": waypoint_times,
                "segment_durations": segment_durations,
                "velocity_limits": velocity_limits,
                "acceleration_limits": acceleration_limits,
                "peak_velocity": peak_velocity,
                "peak_acceleration": peak_acceleration,
                "within_limits": within_limits,
                "times": times,
                "positions": positions,
                "velocities": velocities,
                "accelerations": accelerations,
            }
        )
        if torques is not UNSET:
            field_dict["torques"] = torques
        if effort is not UNSET:
            field_dict["effort"] = effort
        if hand_path is not UNSET:
            field_dict["hand_path"] = hand_path

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.effort_report import EffortReport  # noqa: PLC0415
        from ..models.joints_out import JointsOut  # noqa: PLC0415
        from ..models.pose_out import PoseOut  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = ArmName(d.pop("arm"))

        frame = FrameName(d.pop("frame"))

        model = ModelName(d.pop("model"))

        units = Units.from_dict(d.pop("units"))

        profile = ProfileName(d.pop("profile"))

        duration = d.pop("duration")

        dt = d.pop("dt")

        waypoints = []
        _waypoints = d.pop("waypoints")
        for waypoints_item_data in _waypoints:
            waypoints_item = JointsOut.from_dict(waypoints_item_data)

            waypoints.append(waypoints_item)

        waypoint_times = cast(list[float], d.pop("waypoint_times"))

        segment_durations = cast(list[float], d.pop("segment_durations"))

        velocity_limits = JointsOut.from_dict(d.pop("velocity_limits"))

        acceleration_limits = JointsOut.from_dict(d.pop("acceleration_limits"))

        peak_velocity = JointsOut.from_dict(d.pop("peak_velocity"))

        peak_acceleration = JointsOut.from_dict(d.pop("peak_acceleration"))

        within_limits = d.pop("within_limits")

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

        def _parse_effort(data: object) -> EffortReport | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                effort_type_0 = EffortReport.from_dict(data)

                return effort_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EffortReport | None | Unset, data)

        effort = _parse_effort(d.pop("effort", UNSET))

        def _parse_hand_path(data: object) -> list[PoseOut] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                hand_path_type_0 = []
                _hand_path_type_0 = data
                for hand_path_type_0_item_data in _hand_path_type_0:
                    hand_path_type_0_item = PoseOut.from_dict(hand_path_type_0_item_data)

                    hand_path_type_0.append(hand_path_type_0_item)

                return hand_path_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[PoseOut] | None | Unset, data)

        hand_path = _parse_hand_path(d.pop("hand_path", UNSET))

        trajectory_response = cls(
            arm=arm,
            frame=frame,
            model=model,
            units=units,
            profile=profile,
            duration=duration,
            dt=dt,
            waypoints=waypoints,
            waypoint_times=waypoint_times,
            segment_durations=segment_durations,
            velocity_limits=velocity_limits,
            acceleration_limits=acceleration_limits,
            peak_velocity=peak_velocity,
            peak_acceleration=peak_acceleration,
            within_limits=within_limits,
            times=times,
            positions=positions,
            velocities=velocities,
            accelerations=accelerations,
            torques=torques,
            effort=effort,
            hand_path=hand_path,
        )

        trajectory_response.additional_properties = d
        return trajectory_response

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
