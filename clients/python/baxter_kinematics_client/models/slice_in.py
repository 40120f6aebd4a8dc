from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..models.axis import Axis

T = TypeVar("T", bound="SliceIn")


@_attrs_define
class SliceIn:
    """An occupancy slice wanted: the layer of voxels containing the plane `axis = value`.

    Attributes:
        axis (Axis): A coordinate axis of the request frame.
        value (float): Where the plane cuts that axis \\[m\\]. Example: 0.3.
    """

    axis: Axis
    value: float

    def to_dict(self) -> dict[str, Any]:
        axis = self.axis.value

        value = self.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "axis": axis,
                "value": value,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        axis = Axis(d.pop("axis"))

        value = d.pop("value")

        slice_in = cls(
            axis=axis,
            value=value,
        )

        return slice_in
