from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.effort_report import EffortReport


T = TypeVar("T", bound="EffortPerArm")


@_attrs_define
class EffortPerArm:
    """Each arm's torques against its effort limits.

    Attributes:
        left (EffortReport): Torques along the path against the effort limits.
        right (EffortReport): Torques along the path against the effort limits.
    """

    left: EffortReport
    right: EffortReport
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        left = self.left.to_dict()

        right = self.right.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "left": left,
                "right": right,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.effort_report import EffortReport  # noqa: PLC0415

        d = dict(src_dict)
        left = EffortReport.from_dict(d.pop("left"))

        right = EffortReport.from_dict(d.pop("right"))

        effort_per_arm = cls(
            left=left,
            right=right,
        )

        effort_per_arm.additional_properties = d
        return effort_per_arm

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
