from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="JointsOut")


@_attrs_define
class JointsOut:
    """A joint vector in a response: keyed by short name, in chain order.

    Attributes:
        s0 (float): S0, shoulder twist.
        s1 (float): S1, shoulder bend.
        e0 (float): E0, elbow twist.
        e1 (float): E1, elbow bend.
        w0 (float): W0, wrist twist.
        w1 (float): W1, wrist bend.
        w2 (float): W2, wrist roll.
    """

    s0: float
    s1: float
    e0: float
    e1: float
    w0: float
    w1: float
    w2: float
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
        s0 = d.pop("s0")

        s1 = d.pop("s1")

        e0 = d.pop("e0")

        e1 = d.pop("e1")

        w0 = d.pop("w0")

        w1 = d.pop("w1")

        w2 = d.pop("w2")

        joints_out = cls(
            s0=s0,
            s1=s1,
            e0=e0,
            e1=e1,
            w0=w0,
            w1=w1,
            w2=w2,
        )

        joints_out.additional_properties = d
        return joints_out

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
