from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.shape_info import ShapeInfo


T = TypeVar("T", bound="CollisionLinkInfo")


@_attrs_define
class CollisionLinkInfo:
    """A link with collision geometry.

    Attributes:
        name (str): The URDF link name.
        frame (str): The frame its shapes are placed in: `base` (fixed), `head` (the head link, turned by
            `head_pan`), or an arm joint's full name (`left_s0` … `right_w2`: that joint's child-link
            frame, as `POST /fk` with `"links": true` answers it).
        shapes (list[ShapeInfo]): Its shapes.
    """

    name: str
    frame: str
    shapes: list[ShapeInfo]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        frame = self.frame

        shapes = []
        for shapes_item_data in self.shapes:
            shapes_item = shapes_item_data.to_dict()
            shapes.append(shapes_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
                "frame": frame,
                "shapes": shapes,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.shape_info import ShapeInfo  # noqa: PLC0415

        d = dict(src_dict)
        name = d.pop("name")

        frame = d.pop("frame")

        shapes = []
        _shapes = d.pop("shapes")
        for shapes_item_data in _shapes:
            shapes_item = ShapeInfo.from_dict(shapes_item_data)

            shapes.append(shapes_item)

        collision_link_info = cls(
            name=name,
            frame=frame,
            shapes=shapes,
        )

        collision_link_info.additional_properties = d
        return collision_link_info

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
