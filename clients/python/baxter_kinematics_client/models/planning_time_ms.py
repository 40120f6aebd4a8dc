from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="PlanningTimeMs")


@_attrs_define
class PlanningTimeMs:
    """The stages' wall times \\[ms\\].

    Attributes:
        plan (float): The search (and the goal pose's IK).
        simplify (float): Shortcuts, and the proof of the final path's edges and blends.
        timing (float): The time-optimal timing and its samples.
        total (float): All of it.
    """

    plan: float
    simplify: float
    timing: float
    total: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        plan = self.plan

        simplify = self.simplify

        timing = self.timing

        total = self.total

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "plan": plan,
                "simplify": simplify,
                "timing": timing,
                "total": total,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        plan = d.pop("plan")

        simplify = d.pop("simplify")

        timing = d.pop("timing")

        total = d.pop("total")

        planning_time_ms = cls(
            plan=plan,
            simplify=simplify,
            timing=timing,
            total=total,
        )

        planning_time_ms.additional_properties = d
        return planning_time_ms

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
