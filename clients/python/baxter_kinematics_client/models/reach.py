from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.position import Position


T = TypeVar("T", bound="Reach")


@_attrs_define
class Reach:
    """Distances of the sampled positions from the shoulder (the S0 joint frame origin) \\[m\\].

    Attributes:
        min_ (float): Smallest distance.
        max_ (float): Largest distance.
        shoulder (Position): A position \\[m\\].
    """

    min_: float
    max_: float
    shoulder: Position
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        min_ = self.min_

        max_ = self.max_

        shoulder = self.shoulder.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "min": min_,
                "max": max_,
                "shoulder": shoulder,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.position import Position  # noqa: PLC0415

        d = dict(src_dict)
        min_ = d.pop("min")

        max_ = d.pop("max")

        shoulder = Position.from_dict(d.pop("shoulder"))

        reach = cls(
            min_=min_,
            max_=max_,
            shoulder=shoulder,
        )

        reach.additional_properties = d
        return reach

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
