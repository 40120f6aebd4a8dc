from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.both_stopped_by_reason import BothStoppedByReason

T = TypeVar("T", bound="BothStoppedBy")


@_attrs_define
class BothStoppedBy:
    """Where and why a both-arm Cartesian path stops short.

    Attributes:
        reason (BothStoppedByReason): `joint_limit`, `singularity`, `jump`, `collision` or `deadline`.
        waypoint (int): The waypoint the unfinished line leads to.
        pointer (str): JSON Pointer to that waypoint.
        segment_fraction (float): The share of that line achieved, in \\[0, 1).
    """

    reason: BothStoppedByReason
    waypoint: int
    pointer: str
    segment_fraction: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        reason = self.reason.value

        waypoint = self.waypoint

        pointer = self.pointer

        segment_fraction = self.segment_fraction

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "reason": reason,
                "waypoint": waypoint,
                "pointer": pointer,
                "segment_fraction": segment_fraction,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        reason = BothStoppedByReason(d.pop("reason"))

        waypoint = d.pop("waypoint")

        pointer = d.pop("pointer")

        segment_fraction = d.pop("segment_fraction")

        both_stopped_by = cls(
            reason=reason,
            waypoint=waypoint,
            pointer=pointer,
            segment_fraction=segment_fraction,
        )

        both_stopped_by.additional_properties = d
        return both_stopped_by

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
