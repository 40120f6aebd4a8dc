from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="UnidentifiableOut")


@_attrs_define
class UnidentifiableOut:
    """Parameters the data cannot tell apart.

    Attributes:
        parameters (list[str]): The parameters involved.
        combination (list[float]): Their coefficients: for a redundant parameter (first), the change of each other one
            that
            moves the point as a unit change of it does; for a direction the data do not see, its
            components (scaled units).
        reason (str): Why.
    """

    parameters: list[str]
    combination: list[float]
    reason: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        parameters = self.parameters

        combination = self.combination

        reason = self.reason

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "parameters": parameters,
                "combination": combination,
                "reason": reason,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        parameters = cast(list[str], d.pop("parameters"))

        combination = cast(list[float], d.pop("combination"))

        reason = d.pop("reason")

        unidentifiable_out = cls(
            parameters=parameters,
            combination=combination,
            reason=reason,
        )

        unidentifiable_out.additional_properties = d
        return unidentifiable_out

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
