from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.position import Position
    from ..models.quaternion import Quaternion
    from ..models.rpy import Rpy


T = TypeVar("T", bound="PoseIn")


@_attrs_define
class PoseIn:
    """A pose given as input: `position` and exactly one of `orientation`, `rotation`, `rpy`.

    Attributes:
        position (Position): A position \\[m\\].
        orientation (None | Quaternion | Unset):
        rotation (list[list[float]] | None | Unset): Rotation matrix, row-major.
        rpy (None | Rpy | Unset):
    """

    position: Position
    orientation: None | Quaternion | Unset = UNSET
    rotation: list[list[float]] | None | Unset = UNSET
    rpy: None | Rpy | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.quaternion import Quaternion  # noqa: PLC0415
        from ..models.rpy import Rpy  # noqa: PLC0415

        position = self.position.to_dict()

        orientation: dict[str, Any] | None | Unset
        if isinstance(self.orientation, Unset):
            orientation = UNSET
        elif isinstance(self.orientation, Quaternion):
            orientation = self.orientation.to_dict()
        else:
            orientation = self.orientation

        rotation: list[list[float]] | None | Unset
        if isinstance(self.rotation, Unset):
            rotation = UNSET
        elif isinstance(self.rotation, list):
            rotation = []
            for rotation_type_0_item_data in self.rotation:
                rotation_type_0_item = rotation_type_0_item_data

                rotation.append(rotation_type_0_item)

        else:
            rotation = self.rotation

        rpy: dict[str, Any] | None | Unset
        if isinstance(self.rpy, Unset):
            rpy = UNSET
        elif isinstance(self.rpy, Rpy):
            rpy = self.rpy.to_dict()
        else:
            rpy = self.rpy

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "position": position,
            }
        )
        if orientation is not UNSET:
            field_dict["orientation"] = orientation
        if rotation is not UNSET:
            field_dict["rotation"] = rotation
        if rpy is not UNSET:
            field_dict["rpy"] = rpy

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.position import Position  # noqa: PLC0415
        from ..models.quaternion import Quaternion  # noqa: PLC0415
        from ..models.rpy import Rpy  # noqa: PLC0415

        d = dict(src_dict)
        position = Position.from_dict(d.pop("position"))

        def _parse_orientation(data: object) -> None | Quaternion | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                orientation_type_0 = Quaternion.from_dict(data)

                return orientation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Quaternion | Unset, data)

        orientation = _parse_orientation(d.pop("orientation", UNSET))

        def _parse_rotation(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                rotation_type_0 = []
                _rotation_type_0 = data
                for rotation_type_0_item_data in _rotation_type_0:
                    rotation_type_0_item = cast(list[float], rotation_type_0_item_data)

                    rotation_type_0.append(rotation_type_0_item)

                return rotation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        rotation = _parse_rotation(d.pop("rotation", UNSET))

        def _parse_rpy(data: object) -> None | Rpy | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                rpy_type_0 = Rpy.from_dict(data)

                return rpy_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Rpy | Unset, data)

        rpy = _parse_rpy(d.pop("rpy", UNSET))

        pose_in = cls(
            position=position,
            orientation=orientation,
            rotation=rotation,
            rpy=rpy,
        )

        pose_in.additional_properties = d
        return pose_in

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
