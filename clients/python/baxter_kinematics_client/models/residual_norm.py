from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ResidualNorm")


@_attrs_define
class ResidualNorm:
    """Norms of the residual twist.

    Attributes:
        linear (float): ‖linear part‖ \\[m/s\\].
        angular (float): ‖angular part‖ \\[rad/s or deg/s\\].
    """

    linear: float
    angular: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        linear = self.linear

        angular = self.angular

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "linear": linear,
                "angular": angular,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        linear = d.pop("linear")

        angular = d.pop("angular")

        residual_norm = cls(
            linear=linear,
            angular=angular,
        )

        residual_norm.additional_properties = d
        return residual_norm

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
