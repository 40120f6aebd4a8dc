from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.limit_stretch import LimitStretch


T = TypeVar("T", bound="LimitStretchesPerArm")


@_attrs_define
class LimitStretchesPerArm:
    """Each arm's stretches of time during which one of its joints' limits bounds the timing.

    Attributes:
        left (list[LimitStretch]): The left arm's (short joint names).
        right (list[LimitStretch]): The right arm's.
    """

    left: list[LimitStretch]
    right: list[LimitStretch]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        left = []
        for left_item_data in self.left:
            left_item = left_item_data.to_dict()
            left.append(left_item)

        right = []
        for right_item_data in self.right:
            right_item = right_item_data.to_dict()
            right.append(right_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "left": left,
                "right": right,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.limit_stretch import LimitStretch  # noqa: PLC0415

        d = dict(src_dict)
        left = []
        _left = d.pop("left")
        for left_item_data in _left:
            left_item = LimitStretch.from_dict(left_item_data)

            left.append(left_item)

        right = []
        _right = d.pop("right")
        for right_item_data in _right:
            right_item = LimitStretch.from_dict(right_item_data)

            right.append(right_item)

        limit_stretches_per_arm = cls(
            left=left,
            right=right,
        )

        limit_stretches_per_arm.additional_properties = d
        return limit_stretches_per_arm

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
