from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.position import Position
    from ..models.quaternion import Quaternion
    from ..models.rpy import Rpy


T = TypeVar("T", bound="PoseOut")


@_attrs_define
class PoseOut:
    """A pose in a response, in every common form.

    Attributes:
        position (Position): A position \\[m\\].
        orientation (Quaternion): A unit quaternion, scalar last, always an object `{"x", "y", "z", "w"}`: an array is
            refused
            (422 at its pointer), because its order — x, y, z, w (ROS, Eigen's coeffs) or w, x, y, z
            (Eigen's constructor, many papers) — cannot be told from the numbers. Positions (`[x, y, z]`)
            and rpy (`[roll, pitch, yaw]`) may be arrays: their order is not ambiguous.
        rotation (list[list[float]]): Rotation matrix, row-major.
        rpy (Rpy): Fixed-axis XYZ angles (roll about x, then pitch about y, then yaw about z), as ROS tf uses.
    """

    position: Position
    orientation: Quaternion
    rotation: list[list[float]]
    rpy: Rpy
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        position = self.position.to_dict()

        orientation = self.orientation.to_dict()

        rotation = []
        for rotation_item_data in self.rotation:
            rotation_item = rotation_item_data

            rotation.append(rotation_item)

        rpy = self.rpy.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "position": position,
                "orientation": orientation,
                "rotation": rotation,
                "rpy": rpy,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.position import Position  # noqa: PLC0415
        from ..models.quaternion import Quaternion  # noqa: PLC0415
        from ..models.rpy import Rpy  # noqa: PLC0415

        d = dict(src_dict)
        position = Position.from_dict(d.pop("position"))

        orientation = Quaternion.from_dict(d.pop("orientation"))

        rotation = []
        _rotation = d.pop("rotation")
        for rotation_item_data in _rotation:
            rotation_item = cast(list[float], rotation_item_data)

            rotation.append(rotation_item)

        rpy = Rpy.from_dict(d.pop("rpy"))

        pose_out = cls(
            position=position,
            orientation=orientation,
            rotation=rotation,
            rpy=rpy,
        )

        pose_out.additional_properties = d
        return pose_out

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
