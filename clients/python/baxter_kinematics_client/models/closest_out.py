from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ClosestOut")


@_attrs_define
class ClosestOut:
    """The closest pair.

    Attributes:
        a (str): First party.
        b (str): Second party.
        point_a (list[float]): The point of `a` nearest `b` (base frame) \\[m\\].
        point_b (list[float]): The point of `b` nearest `a` \\[m\\].
        distance (float): Signed distance of the padded shapes \\[m\\].
    """

    a: str
    b: str
    point_a: list[float]
    point_b: list[float]
    distance: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        a = self.a

        b = self.b

        point_a = self.point_a

        point_b = self.point_b

        distance = self.distance

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "a": a,
                "b": b,
                "point_a": point_a,
                "point_b": point_b,
                "distance": distance,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        a = d.pop("a")

        b = d.pop("b")

        point_a = cast(list[float], d.pop("point_a"))

        point_b = cast(list[float], d.pop("point_b"))

        distance = d.pop("distance")

        closest_out = cls(
            a=a,
            b=b,
            point_a=point_a,
            point_b=point_b,
            distance=distance,
        )

        closest_out.additional_properties = d
        return closest_out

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
