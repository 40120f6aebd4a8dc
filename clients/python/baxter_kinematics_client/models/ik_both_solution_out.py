from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.errors_per_arm import ErrorsPerArm
    from ..models.joints_per_arm import JointsPerArm
    from ..models.pose_error_out import PoseErrorOut
    from ..models.poses_per_arm import PosesPerArm


T = TypeVar("T", bound="IkBothSolutionOut")


@_attrs_define
class IkBothSolutionOut:
    """One pair of joint solutions.

    Attributes:
        joints (JointsPerArm): A joint vector per arm.
        pose (PosesPerArm): A pose per arm.
        target_error (ErrorsPerArm): Each hand's error against its target (a free hand has none).
        distance_from_seed (float): Euclidean distance from the seeds over the 14 joints (rad or deg).
        relative_error (None | PoseErrorOut | Unset):
    """

    joints: JointsPerArm
    pose: PosesPerArm
    target_error: ErrorsPerArm
    distance_from_seed: float
    relative_error: None | PoseErrorOut | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.pose_error_out import PoseErrorOut  # noqa: PLC0415

        joints = self.joints.to_dict()

        pose = self.pose.to_dict()

        target_error = self.target_error.to_dict()

        distance_from_seed = self.distance_from_seed

        relative_error: dict[str, Any] | None | Unset
        if isinstance(self.relative_error, Unset):
            relative_error = UNSET
        elif isinstance(self.relative_error, PoseErrorOut):
            relative_error = self.relative_error.to_dict()
        else:
            relative_error = self.relative_error

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "joints": joints,
                "pose": pose,
                "target_error": target_error,
                "distance_from_seed": distance_from_seed,
            }
        )
        if relative_error is not UNSET:
            field_dict["relative_error"] = relative_error

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.errors_per_arm import ErrorsPerArm  # noqa: PLC0415
        from ..models.joints_per_arm import JointsPerArm  # noqa: PLC0415
        from ..models.pose_error_out import PoseErrorOut  # noqa: PLC0415
        from ..models.poses_per_arm import PosesPerArm  # noqa: PLC0415

        d = dict(src_dict)
        joints = JointsPerArm.from_dict(d.pop("joints"))

        pose = PosesPerArm.from_dict(d.pop("pose"))

        target_error = ErrorsPerArm.from_dict(d.pop("target_error"))

        distance_from_seed = d.pop("distance_from_seed")

        def _parse_relative_error(data: object) -> None | PoseErrorOut | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                relative_error_type_0 = PoseErrorOut.from_dict(data)

                return relative_error_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PoseErrorOut | Unset, data)

        relative_error = _parse_relative_error(d.pop("relative_error", UNSET))

        ik_both_solution_out = cls(
            joints=joints,
            pose=pose,
            target_error=target_error,
            distance_from_seed=distance_from_seed,
            relative_error=relative_error,
        )

        ik_both_solution_out.additional_properties = d
        return ik_both_solution_out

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
