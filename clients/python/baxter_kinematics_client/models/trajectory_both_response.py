from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.both_arms_name import BothArmsName
from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..models.path_kind import PathKind
from ..models.profile_name import ProfileName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.both_stopped_by import BothStoppedBy
    from ..models.collision_out import CollisionOut
    from ..models.effort_per_arm import EffortPerArm
    from ..models.joint_trajectory_per_arm import JointTrajectoryPerArm
    from ..models.joints_per_arm import JointsPerArm
    from ..models.limit_stretches_per_arm import LimitStretchesPerArm
    from ..models.pose_error_out import PoseErrorOut
    from ..models.poses_per_arm import PosesPerArm
    from ..models.units import Units


T = TypeVar("T", bound="TrajectoryBothResponse")


@_attrs_define
class TrajectoryBothResponse:
    """A both-arm trajectory, each arm's part keyed by arm.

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
        arm (BothArmsName): The `arm` a both-arm answer echoes: always `both` (its own type, so that the OpenAPI
            document
            tells a both-arm answer from a one-arm one).
        max_deviation (float | None | Unset): `time_optimal`: the blends' largest deviation (angle unit).
        fraction (float | None | Unset): `cartesian`: the share of the path's steps achieved (1 when all of it).
        notes (list[str] | Unset): Remarks on the answer (with `effort_limits`: the S1-spring caveat, and where s1
            limits
            the timing).
        collisions (list[CollisionOut] | None | Unset): With `check_collisions`: the first contact of each pair along
            the motion, by time.
        collision_free (bool | None | Unset): With `check_collisions`: no contact along the whole motion.
        torques (list[JointsPerArm] | None | Unset): With `include: ["torques"]`: inverse-dynamics torques at each
            sample \\[N·m\\]
            (each arm's own rigid-body model, `gravity` and its hand's `payload`).
        stopped_by (BothStoppedBy | None | Unset):
        max_relative_error (None | PoseErrorOut | Unset):
        hand_path (list[PosesPerArm] | None | Unset): With `include: ["cartesian"]`: both end-effector poses at each
            sample, each in its arm's
            `frame`.
        joint_trajectory (JointTrajectoryPerArm | None | Unset):
        effort (EffortPerArm | None | Unset):
        limited_by (LimitStretchesPerArm | None | Unset):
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
    waypoints: list[JointsPerArm]
    velocity_limits: JointsPerArm
    acceleration_limits: JointsPerArm
    peak_velocity: JointsPerArm
    peak_acceleration: JointsPerArm
    positions: list[JointsPerArm]
    velocities: list[JointsPerArm]
    accelerations: list[JointsPerArm]
    arm: BothArmsName
    max_deviation: float | None | Unset = UNSET
    fraction: float | None | Unset = UNSET
    notes: list[str] | Unset = UNSET
    collisions: list[CollisionOut] | None | Unset = UNSET
    collision_free: bool | None | Unset = UNSET
    torques: list[JointsPerArm] | None | Unset = UNSET
    stopped_by: BothStoppedBy | None | Unset = UNSET
    max_relative_error: None | PoseErrorOut | Unset = UNSET
    hand_path: list[PosesPerArm] | None | Unset = UNSET
    joint_trajectory: JointTrajectoryPerArm | None | Unset = UNSET
    effort: EffortPerArm | None | Unset = UNSET
    limited_by: LimitStretchesPerArm | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.both_stopped_by import BothStoppedBy  # noqa: PLC0415
        from ..models.effort_per_arm import EffortPerArm  # noqa: PLC0415
        from ..models.joint_trajectory_per_arm import JointTrajectoryPerArm  # noqa: PLC0415
        from ..models.limit_stretches_per_arm import LimitStretchesPerArm  # noqa: PLC0415
        from ..models.pose_error_out import PoseErrorOut  # noqa: PLC0415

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

        arm = self.arm.value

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

        stopped_by: dict[str, Any] | None | Unset
        if isinstance(self.stopped_by, Unset):
            stopped_by = UNSET
        elif isinstance(self.stopped_by, BothStoppedBy):
            stopped_by = self.stopped_by.to_dict()
        else:
            stopped_by = self.stopped_by

        max_relative_error: dict[str, Any] | None | Unset
        if isinstance(self.max_relative_error, Unset):
            max_relative_error = UNSET
        elif isinstance(self.max_relative_error, PoseErrorOut):
            max_relative_error = self.max_relative_error.to_dict()
        else:
            max_relative_error = self.max_relative_error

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

        joint_trajectory: dict[str, Any] | None | Unset
        if isinstance(self.joint_trajectory, Unset):
            joint_trajectory = UNSET
        elif isinstance(self.joint_trajectory, JointTrajectoryPerArm):
            joint_trajectory = self.joint_trajectory.to_dict()
        else:
            joint_trajectory = self.joint_trajectory

        effort: dict[str, Any] | None | Unset
        if isinstance(self.effort, Unset):
            effort = UNSET
        elif isinstance(self.effort, EffortPerArm):
            effort = self.effort.to_dict()
        else:
            effort = self.effort

        limited_by: dict[str, Any] | None | Unset
        if isinstance(self.limited_by, Unset):
            limited_by = UNSET
        elif isinstance(self.limited_by, LimitStretchesPerArm):
            limited_by = self.limited_by.to_dict()
        else:
            limited_by = self.limited_by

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
                "waypoints": waypoints,
                "velocity_limits": velocity_limits,
                "acceleration_limits": acceleration_limits,
                "peak_velocity": peak_velocity,
                "peak_acceleration": peak_acceleration,
                "positions": positions,
                "velocities": velocities,
                "accelerations": accelerations,
                "arm": arm,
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
        if torques is not UNSET:
            field_dict["torques"] = torques
        if stopped_by is not UNSET:
            field_dict["stopped_by"] = stopped_by
        if max_relative_error is not UNSET:
            field_dict["max_relative_error"] = max_relative_error
        if hand_path is not UNSET:
            field_dict["hand_path"] = hand_path
        if joint_trajectory is not UNSET:
            field_dict["joint_trajectory"] = joint_trajectory
        if effort is not UNSET:
            field_dict["effort"] = effort
        if limited_by is not UNSET:
            field_dict["limited_by"] = limited_by

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.both_stopped_by import BothStoppedBy  # noqa: PLC0415
        from ..models.collision_out import CollisionOut  # noqa: PLC0415
        from ..models.effort_per_arm import EffortPerArm  # noqa: PLC0415
        from ..models.joint_trajectory_per_arm import JointTrajectoryPerArm  # noqa: PLC0415
        from ..models.joints_per_arm import JointsPerArm  # noqa: PLC0415
        from ..models.limit_stretches_per_arm import LimitStretchesPerArm  # noqa: PLC0415
        from ..models.pose_error_out import PoseErrorOut  # noqa: PLC0415
        from ..models.poses_per_arm import PosesPerArm  # noqa: PLC0415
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

        arm = BothArmsName(d.pop("arm"))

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

        def _parse_stopped_by(data: object) -> BothStoppedBy | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                stopped_by_type_0 = BothStoppedBy.from_dict(data)

                return stopped_by_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BothStoppedBy | None | Unset, data)

        stopped_by = _parse_stopped_by(d.pop("stopped_by", UNSET))

        def _parse_max_relative_error(data: object) -> None | PoseErrorOut | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                max_relative_error_type_0 = PoseErrorOut.from_dict(data)

                return max_relative_error_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PoseErrorOut | Unset, data)

        max_relative_error = _parse_max_relative_error(d.pop("max_relative_error", UNSET))

        def _parse_hand_path(data: object) -> list[PosesPerArm] | None | Unset:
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
                    hand_path_type_0_item = PosesPerArm.from_dict(hand_path_type_0_item_data)

                    hand_path_type_0.append(hand_path_type_0_item)

                return hand_path_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[PosesPerArm] | None | Unset, data)

        hand_path = _parse_hand_path(d.pop("hand_path", UNSET))

        def _parse_joint_trajectory(data: object) -> JointTrajectoryPerArm | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                joint_trajectory_type_0 = JointTrajectoryPerArm.from_dict(data)

                return joint_trajectory_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JointTrajectoryPerArm | None | Unset, data)

        joint_trajectory = _parse_joint_trajectory(d.pop("joint_trajectory", UNSET))

        def _parse_effort(data: object) -> EffortPerArm | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                effort_type_0 = EffortPerArm.from_dict(data)

                return effort_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EffortPerArm | None | Unset, data)

        effort = _parse_effort(d.pop("effort", UNSET))

        def _parse_limited_by(data: object) -> LimitStretchesPerArm | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                limited_by_type_0 = LimitStretchesPerArm.from_dict(data)

                return limited_by_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(LimitStretchesPerArm | None | Unset, data)

        limited_by = _parse_limited_by(d.pop("limited_by", UNSET))

        trajectory_both_response = cls(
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
            waypoints=waypoints,
            velocity_limits=velocity_limits,
            acceleration_limits=acceleration_limits,
            peak_velocity=peak_velocity,
            peak_acceleration=peak_acceleration,
            positions=positions,
            velocities=velocities,
            accelerations=accelerations,
            arm=arm,
            max_deviation=max_deviation,
            fraction=fraction,
            notes=notes,
            collisions=collisions,
            collision_free=collision_free,
            torques=torques,
            stopped_by=stopped_by,
            max_relative_error=max_relative_error,
            hand_path=hand_path,
            joint_trajectory=joint_trajectory,
            effort=effort,
            limited_by=limited_by,
        )

        trajectory_both_response.additional_properties = d
        return trajectory_both_response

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
