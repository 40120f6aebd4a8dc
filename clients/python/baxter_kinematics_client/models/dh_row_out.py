from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="DhRowOut")


@_attrs_define
class DhRowOut:
    """A DH row.

    Attributes:
        theta_offset (float): θ offset \\[rad\\].
        d (float): d \\[m\\].
        a (float): a \\[m\\].
        alpha (float): α \\[rad\\].
    """

    theta_offset: float
    d: float
    a: float
    alpha: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        theta_offset = self.theta_offset

        d = self.d

        a = self.a

        alpha = self.alpha

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "theta_offset": theta_offset,
                "d": d,
                "a": a,
                "alpha": alpha,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        src = dict(src_dict)
        theta_offset = src.pop("theta_offset")

        d = src.pop("d")

        a = src.pop("a")

        alpha = src.pop("alpha")

        dh_row_out = cls(
            theta_offset=theta_offset,
            d=d,
            a=a,
            alpha=alpha,
        )

        dh_row_out.additional_properties = src
        return dh_row_out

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
