from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.payload_in import PayloadIn


T = TypeVar("T", bound="PayloadPerArm")


@_attrs_define
class PayloadPerArm:
    """A payload per hand.

    Attributes:
        left (None | PayloadIn | Unset):
        right (None | PayloadIn | Unset):
    """

    left: None | PayloadIn | Unset = UNSET
    right: None | PayloadIn | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.payload_in import PayloadIn  # noqa: PLC0415

        left: dict[str, Any] | None | Unset
        if isinstance(self.left, Unset):
            left = UNSET
        elif isinstance(self.left, PayloadIn):
            left = self.left.to_dict()
        else:
            left = self.left

        right: dict[str, Any] | None | Unset
        if isinstance(self.right, Unset):
            right = UNSET
        elif isinstance(self.right, PayloadIn):
            right = self.right.to_dict()
        else:
            right = self.right

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if left is not UNSET:
            field_dict["left"] = left
        if right is not UNSET:
            field_dict["right"] = right

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.payload_in import PayloadIn  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_left(data: object) -> None | PayloadIn | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                left_type_0 = PayloadIn.from_dict(data)

                return left_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PayloadIn | Unset, data)

        left = _parse_left(d.pop("left", UNSET))

        def _parse_right(data: object) -> None | PayloadIn | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                right_type_0 = PayloadIn.from_dict(data)

                return right_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PayloadIn | Unset, data)

        right = _parse_right(d.pop("right", UNSET))

        payload_per_arm = cls(
            left=left,
            right=right,
        )

        return payload_per_arm
