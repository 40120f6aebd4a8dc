from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="ToleranceIn")


@_attrs_define
class ToleranceIn:
    """Accepted errors.

    Attributes:
        position (float | None | Unset): Largest position error \\[m\\] (default 1e-6).
        orientation (float | None | Unset): Largest orientation error, the rotation angle (rad, or deg with `angle_unit:
            "deg"`;
            default 1e-6 rad).
    """

    position: float | None | Unset = UNSET
    orientation: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        position: float | None | Unset
        if isinstance(self.position, Unset):
            position = UNSET
        else:
            position = self.position

        orientation: float | None | Unset
        if isinstance(self.orientation, Unset):
            orientation = UNSET
        else:
            orientation = self.orientation

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if position is not UNSET:
            field_dict["position"] = position
        if orientation is not UNSET:
            field_dict["orientation"] = orientation

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_position(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        position = _parse_position(d.pop("position", UNSET))

        def _parse_orientation(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        orientation = _parse_orientation(d.pop("orientation", UNSET))

        tolerance_in = cls(
            position=position,
            orientation=orientation,
        )

        return tolerance_in
