from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.axis import Axis

T = TypeVar("T", bound="SliceOut")


@_attrs_define
class SliceOut:
    """One layer of the occupancy grid.

    Attributes:
        axis (Axis): A coordinate axis of the request frame.
        value (float): The value asked for \\[m\\].
        layer (list[float]): The layer's extent along `axis`, `[low, high)` \\[m\\].
        u_axis (Axis): A coordinate axis of the request frame.
        v_axis (Axis): A coordinate axis of the request frame.
        u_min (float): Lower corner of cell (0, 0) along `u_axis` \\[m\\].
        v_min (float): Lower corner of cell (0, 0) along `v_axis` \\[m\\].
        resolution (float): Cell edge \\[m\\].
        occupied (int): Cells hit in this layer.
        occupancy (list[list[int]]): `occupancy[row][column]`: 1 where the voxel was hit; row `r` spans
            `v_min + [r, r+1)·resolution`, column `c` spans `u_min + [c, c+1)·resolution`. Empty when
            the plane misses the grid.
    """

    axis: Axis
    value: float
    layer: list[float]
    u_axis: Axis
    v_axis: Axis
    u_min: float
    v_min: float
    resolution: float
    occupied: int
    occupancy: list[list[int]]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        axis = self.axis.value

        value = self.value

        layer = self.layer

        u_axis = self.u_axis.value

        v_axis = self.v_axis.value

        u_min = self.u_min

        v_min = self.v_min

        resolution = self.resolution

        occupied = self.occupied

        occupancy = []
        for occupancy_item_data in self.occupancy:
            occupancy_item = occupancy_item_data

            occupancy.append(occupancy_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "axis": axis,
                "value": value,
                "layer": layer,
                "u_axis": u_axis,
                "v_axis": v_axis,
                "u_min": u_min,
                "v_min": v_min,
                "resolution": resolution,
                "occupied": occupied,
                "occupancy": occupancy,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        axis = Axis(d.pop("axis"))

        value = d.pop("value")

        layer = cast(list[float], d.pop("layer"))

        u_axis = Axis(d.pop("u_axis"))

        v_axis = Axis(d.pop("v_axis"))

        u_min = d.pop("u_min")

        v_min = d.pop("v_min")

        resolution = d.pop("resolution")

        occupied = d.pop("occupied")

        occupancy = []
        _occupancy = d.pop("occupancy")
        for occupancy_item_data in _occupancy:
            occupancy_item = cast(list[int], occupancy_item_data)

            occupancy.append(occupancy_item)

        slice_out = cls(
            axis=axis,
            value=value,
            layer=layer,
            u_axis=u_axis,
            v_axis=v_axis,
            u_min=u_min,
            v_min=v_min,
            resolution=resolution,
            occupied=occupied,
            occupancy=occupancy,
        )

        slice_out.additional_properties = d
        return slice_out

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
