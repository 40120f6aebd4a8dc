from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.pose_out import PoseOut
    from ..models.position import Position


T = TypeVar("T", bound="ShapeInfo")


@_attrs_define
class ShapeInfo:
    """One collision shape of a link, as the URDF gives it.

    Attributes:
        shape (str): `sphere`, `cylinder` (along the shape's z), `capsule`, `box` or `mesh`.
        pose (PoseOut): A pose in a response, in every common form.
        radius (float | None | Unset): Sphere, cylinder, capsule \\[m\\].
        length (float | None | Unset): Cylinder: full length; capsule: length of its flat part \\[m\\].
        size (None | Position | Unset):
        mesh (None | str | Unset): Mesh: the URDF's file name (checked as its triangles, inside solid, with its convex
            pieces as the broad phase).
        pieces (int | None | Unset): Mesh: number of convex pieces.
    """

    shape: str
    pose: PoseOut
    radius: float | None | Unset = UNSET
    length: float | None | Unset = UNSET
    size: None | Position | Unset = UNSET
    mesh: None | str | Unset = UNSET
    pieces: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.position import Position  # noqa: PLC0415

        shape = self.shape

        pose = self.pose.to_dict()

        radius: float | None | Unset
        if isinstance(self.radius, Unset):
            radius = UNSET
        else:
            radius = self.radius

        length: float | None | Unset
        if isinstance(self.length, Unset):
            length = UNSET
        else:
            length = self.length

        size: dict[str, Any] | None | Unset
        if isinstance(self.size, Unset):
            size = UNSET
        elif isinstance(self.size, Position):
            size = self.size.to_dict()
        else:
            size = self.size

        mesh: None | str | Unset
        if isinstance(self.mesh, Unset):
            mesh = UNSET
        else:
            mesh = self.mesh

        pieces: int | None | Unset
        if isinstance(self.pieces, Unset):
            pieces = UNSET
        else:
            pieces = self.pieces

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "shape": shape,
                "pose": pose,
            }
        )
        if radius is not UNSET:
            field_dict["radius"] = radius
        if length is not UNSET:
            field_dict["length"] = length
        if size is not UNSET:
            field_dict["size"] = size
        if mesh is not UNSET:
            field_dict["mesh"] = mesh
        if pieces is not UNSET:
            field_dict["pieces"] = pieces

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose_out import PoseOut  # noqa: PLC0415
        from ..models.position import Position  # noqa: PLC0415

        d = dict(src_dict)
        shape = d.pop("shape")

        pose = PoseOut.from_dict(d.pop("pose"))

        def _parse_radius(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        radius = _parse_radius(d.pop("radius", UNSET))

        def _parse_length(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        length = _parse_length(d.pop("length", UNSET))

        def _parse_size(data: object) -> None | Position | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                size_type_0 = Position.from_dict(data)

                return size_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Position | Unset, data)

        size = _parse_size(d.pop("size", UNSET))

        def _parse_mesh(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        mesh = _parse_mesh(d.pop("mesh", UNSET))

        def _parse_pieces(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        pieces = _parse_pieces(d.pop("pieces", UNSET))

        shape_info = cls(
            shape=shape,
            pose=pose,
            radius=radius,
            length=length,
            size=size,
            mesh=mesh,
            pieces=pieces,
        )

        shape_info.additional_properties = d
        return shape_info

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
