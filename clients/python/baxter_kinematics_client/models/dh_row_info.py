from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="DhRowInfo")


@_attrs_define
class DhRowInfo:
    """One row of a standard DH table: `A = Rz(q + theta_offset) · Tz(d) · Tx(a) · Rx(alpha)`.

    Attributes:
        joint (str): The joint.
        theta_offset (float): Joint-angle offset \\[rad\\].
        d (float): Offset along the previous z \\[m\\].
        a (float): Length along the new x \\[m\\].
        alpha (float): Twist about the new x \\[rad\\].
    """

    joint: str
    theta_offset: float
    d: float
    a: float
    alpha: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        joint = self.joint

        theta_offset = self.theta_offset

        d = self.d

        a = self.a

        alpha = self.alpha

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "joint": joint,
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
        joint = src.pop("joint")

        theta_offset = src.pop("theta_offset")

        d = src.pop("d")

        a = src.pop("a")

        alpha = src.pop("alpha")

        dh_row_info = cls(
            joint=joint,
            theta_offset=theta_offset,
            d=d,
            a=a,
            alpha=alpha,
        )

        dh_row_info.additional_properties = src
        return dh_row_info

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
