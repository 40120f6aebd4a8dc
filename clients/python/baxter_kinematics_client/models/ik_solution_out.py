from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.joints_out import JointsOut
    from ..models.pose_out import PoseOut


T = TypeVar("T", bound="IkSolutionOut")


@_attrs_define
class IkSolutionOut:
    """One joint solution.

    Attributes:
        joints (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        pose (PoseOut): A pose in a response, in every common form.
        position_error (float): Distance between reached and target position \\[m\\].
        orientation_error (float): Rotation angle between reached and target orientation (rad or deg).
        distance_from_seed (float): Euclidean joint-space distance from the seed (rad or deg).
    """

    joints: JointsOut
    pose: PoseOut
    position_error: float
    orientation_error: float
    distance_from_seed: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        joints = self.joints.to_dict()

        pose = self.pose.to_dict()

        position_error = self.position_error

        orientation_error = self.orientation_error

        distance_from_seed = self.distance_from_seed

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "joints": joints,
                "pose": pose,
                "position_error": position_error,
                "orientation_error": orientation_error,
                "distance_from_seed": distance_from_seed,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joints_out import JointsOut  # noqa: PLC0415
        from ..models.pose_out import PoseOut  # noqa: PLC0415

        d = dict(src_dict)
        joints = JointsOut.from_dict(d.pop("joints"))

        pose = PoseOut.from_dict(d.pop("pose"))

        position_error = d.pop("position_error")

        orientation_error = d.pop("orientation_error")

        distance_from_seed = d.pop("distance_from_seed")

        ik_solution_out = cls(
            joints=joints,
            pose=pose,
            position_error=position_error,
            orientation_error=orientation_error,
            distance_from_seed=distance_from_seed,
        )

        ik_solution_out.additional_properties = d
        return ik_solution_out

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
