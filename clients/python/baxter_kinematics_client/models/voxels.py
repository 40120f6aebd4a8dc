from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.position import Position


T = TypeVar("T", bound="Voxels")


@_attrs_define
class Voxels:
    """The occupancy grid the volume was counted on.

    Attributes:
        resolution (float): Voxel edge \\[m\\].
        occupied (int): Voxels hit by at least one sample.
        hit_once (int): Voxels hit by exactly one sample: `hit_once / samples` estimates the chance that one more
            sample finds a new voxel (Good–Turing), so a large share means more samples would still
            grow the volume.
        origin (Position): A position \\[m\\].
        dims (list[int]): Voxels along x, y, z.
    """

    resolution: float
    occupied: int
    hit_once: int
    origin: Position
    dims: list[int]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        resolution = self.resolution

        occupied = self.occupied

        hit_once = self.hit_once

        origin = self.origin.to_dict()

        dims = self.dims

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "resolution": resolution,
                "occupied": occupied,
                "hit_once": hit_once,
                "origin": origin,
                "dims": dims,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.position import Position  # noqa: PLC0415

        d = dict(src_dict)
        resolution = d.pop("resolution")

        occupied = d.pop("occupied")

        hit_once = d.pop("hit_once")

        origin = Position.from_dict(d.pop("origin"))

        dims = cast(list[int], d.pop("dims"))

        voxels = cls(
            resolution=resolution,
            occupied=occupied,
            hit_once=hit_once,
            origin=origin,
            dims=dims,
        )

        voxels.additional_properties = d
        return voxels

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
