from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="BranchesOut")


@_attrs_define
class BranchesOut:
    """The closed-form branches of a target (at most 8).

    Attributes:
        found (int): Finite branches of the closed form.
        within_limits (int): Branches inside the joint limits.
        dropped_by_limits (int): Branches outside the joint limits (`found − within_limits`).
    """

    found: int
    within_limits: int
    dropped_by_limits: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        found = self.found

        within_limits = self.within_limits

        dropped_by_limits = self.dropped_by_limits

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "found": found,
                "within_limits": within_limits,
                "dropped_by_limits": dropped_by_limits,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        found = d.pop("found")

        within_limits = d.pop("within_limits")

        dropped_by_limits = d.pop("dropped_by_limits")

        branches_out = cls(
            found=found,
            within_limits=within_limits,
            dropped_by_limits=dropped_by_limits,
        )

        branches_out.additional_properties = d
        return branches_out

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
