from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.stopped_by_reason import StoppedByReason
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.pose_out import PoseOut


T = TypeVar("T", bound="StoppedBy")


@_attrs_define
class StoppedBy:
    """Where and why a Cartesian path stops short.

    Attributes:
        reason (StoppedByReason): `joint_limit`, `singularity`, `jump`, `unreachable`, `collision` or `timeout`.
        waypoint (int): The waypoint the unfinished line leads to.
        pointer (str): JSON Pointer to that waypoint.
        segment_fraction (float): The share of that line achieved, in \\[0, 1).
        pose (PoseOut): A pose in a response, in every common form.
        joint (None | str | Unset): With `joint_limit`: the joint (short name).
        pair (list[str] | None | Unset): With `collision`: the two parties that would meet on the next step.
    """

    reason: StoppedByReason
    waypoint: int
    pointer: str
    segment_fraction: float
    pose: PoseOut
    joint: None | str | Unset = UNSET
    pair: list[str] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        reason = self.reason.value

        waypoint = self.waypoint

        pointer = self.pointer

        segment_fraction = self.segment_fraction

        pose = self.pose.to_dict()

        joint: None | str | Unset
        if isinstance(self.joint, Unset):
            joint = UNSET
        else:
            joint = self.joint

        pair: list[str] | None | Unset
        if isinstance(self.pair, Unset):
            pair = UNSET
        elif isinstance(self.pair, list):
            pair = self.pair

        else:
            pair = self.pair

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "reason": reason,
                "waypoint": waypoint,
                "pointer": pointer,
                "segment_fraction": segment_fraction,
                "pose": pose,
            }
        )
        if joint is not UNSET:
            field_dict["joint"] = joint
        if pair is not UNSET:
            field_dict["pair"] = pair

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose_out import PoseOut  # noqa: PLC0415

        d = dict(src_dict)
        reason = StoppedByReason(d.pop("reason"))

        waypoint = d.pop("waypoint")

        pointer = d.pop("pointer")

        segment_fraction = d.pop("segment_fraction")

        pose = PoseOut.from_dict(d.pop("pose"))

        def _parse_joint(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        joint = _parse_joint(d.pop("joint", UNSET))

        def _parse_pair(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                pair_type_0 = cast(list[str], data)

                return pair_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        pair = _parse_pair(d.pop("pair", UNSET))

        stopped_by = cls(
            reason=reason,
            waypoint=waypoint,
            pointer=pointer,
            segment_fraction=segment_fraction,
            pose=pose,
            joint=joint,
            pair=pair,
        )

        stopped_by.additional_properties = d
        return stopped_by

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
