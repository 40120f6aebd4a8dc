from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="SaturationOut")


@_attrs_define
class SaturationOut:
    """One joint's torque clamped to its effort limit during the simulation.

    Attributes:
        joint (str): The joint (`s1`).
        from_ (float): First clamped time \\[s\\].
        to (float): Last clamped time \\[s\\].
        peak_demand (float): Largest torque magnitude the controller asked for \\[N·m\\].
        limit (float): The effort limit \\[N·m\\].
    """

    joint: str
    from_: float
    to: float
    peak_demand: float
    limit: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        joint = self.joint

        from_ = self.from_

        to = self.to

        peak_demand = self.peak_demand

        limit = self.limit

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "joint": joint,
                "from": from_,
                "to": to,
                "peak_demand": peak_demand,
                "limit": limit,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        joint = d.pop("joint")

        from_ = d.pop("from")

        to = d.pop("to")

        peak_demand = d.pop("peak_demand")

        limit = d.pop("limit")

        saturation_out = cls(
            joint=joint,
            from_=from_,
            to=to,
            peak_demand=peak_demand,
            limit=limit,
        )

        saturation_out.additional_properties = d
        return saturation_out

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
