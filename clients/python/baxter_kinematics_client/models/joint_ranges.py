from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="JointRanges")


@_attrs_define
class JointRanges:
    """A `[lower, upper]` range per joint, keyed by short name.

    Attributes:
        s0 (list[float]): S0.
        s1 (list[float]): S1.
        e0 (list[float]): E0.
        e1 (list[float]): E1.
        w0 (list[float]): W0.
        w1 (list[float]): W1.
        w2 (list[float]): W2.
    """

    s0: list[float]
    s1: list[float]
    e0: list[float]
    e1: list[float]
    w0: list[float]
    w1: list[float]
    w2: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        s0 = self.s0

        s1 = self.s1

        e0 = self.e0

        e1 = self.e1

        w0 = self.w0

        w1 = self.w1

        w2 = self.w2

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "s0": s0,
                "s1": s1,
                "e0": e0,
                "e1": e1,
                "w0": w0,
                "w1": w1,
                "w2": w2,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        s0 = cast(list[float], d.pop("s0"))

        s1 = cast(list[float], d.pop("s1"))

        e0 = cast(list[float], d.pop("e0"))

        e1 = cast(list[float], d.pop("e1"))

        w0 = cast(list[float], d.pop("w0"))

        w1 = cast(list[float], d.pop("w1"))

        w2 = cast(list[float], d.pop("w2"))

        joint_ranges = cls(
            s0=s0,
            s1=s1,
            e0=e0,
            e1=e1,
            w0=w0,
            w1=w1,
            w2=w2,
        )

        joint_ranges.additional_properties = d
        return joint_ranges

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
