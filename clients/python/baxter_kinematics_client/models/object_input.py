from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.object_input_arm import ObjectInputArm
from ..models.object_input_shape import ObjectInputShape
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.pose_in import PoseIn
    from ..models.xyz import Xyz


T = TypeVar("T", bound="ObjectInput")


@_attrs_define
class ObjectInput:
    """An obstacle (base frame) or an attached object (hand frame, with `arm`).

    Example:
        {'name': 'table', 'normal': {'x': 0, 'y': 0, 'z': 1}, 'offset': -0.2, 'shape': 'plane'}

    Attributes:
        name (str): Its name in answers (unique, and not a link's name).
        shape (ObjectInputShape): `box`, `sphere`, `cylinder`, `capsule` or `plane` (obstacles only).
        size (None | Unset | Xyz):
        radius (float | None | Unset): Radius of a sphere, cylinder or capsule \\[m\\].
        length (float | None | Unset): Length of a cylinder, or of a capsule's flat part, along the shape's z axis
            \\[m\\].
        normal (None | Unset | Xyz):
        offset (float | None | Unset): A plane's offset \\[m\\] along the unit normal.
        pose (None | PoseIn | Unset):
        arm (ObjectInputArm | Unset): Attached objects: the hand holding it, `left` or `right`.
    """

    name: str
    shape: ObjectInputShape
    size: None | Unset | Xyz = UNSET
    radius: float | None | Unset = UNSET
    length: float | None | Unset = UNSET
    normal: None | Unset | Xyz = UNSET
    offset: float | None | Unset = UNSET
    pose: None | PoseIn | Unset = UNSET
    arm: ObjectInputArm | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.xyz import Xyz  # noqa: PLC0415

        name = self.name

        shape = self.shape.value

        size: dict[str, Any] | None | Unset
        if isinstance(self.size, Unset):
            size = UNSET
        elif isinstance(self.size, Xyz):
            size = self.size.to_dict()
        else:
            size = self.size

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

        normal: dict[str, Any] | None | Unset
        if isinstance(self.normal, Unset):
            normal = UNSET
        elif isinstance(self.normal, Xyz):
            normal = self.normal.to_dict()
        else:
            normal = self.normal

        offset: float | None | Unset
        if isinstance(self.offset, Unset):
            offset = UNSET
        else:
            offset = self.offset

        pose: dict[str, Any] | None | Unset
        if isinstance(self.pose, Unset):
            pose = UNSET
        elif isinstance(self.pose, PoseIn):
            pose = self.pose.to_dict()
        else:
            pose = self.pose

        arm: str | Unset = UNSET
        if not isinstance(self.arm, Unset):
            arm = self.arm.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "shape": shape,
            }
        )
        if size is not UNSET:
            field_dict["size"] = size
        if radius is not UNSET:
            field_dict["radius"] = radius
        if length is not UNSET:
            field_dict["length"] = length
        if normal is not UNSET:
            field_dict["normal"] = normal
        if offset is not UNSET:
            field_dict["offset"] = offset
        if pose is not UNSET:
            field_dict["pose"] = pose
        if arm is not UNSET:
            field_dict["arm"] = arm

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.xyz import Xyz  # noqa: PLC0415

        d = dict(src_dict)
        name = d.pop("name")

        shape = ObjectInputShape(d.pop("shape"))

        def _parse_size(data: object) -> None | Unset | Xyz:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                size_type_0 = Xyz.from_dict(data)

                return size_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | Xyz, data)

        size = _parse_size(d.pop("size", UNSET))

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

        def _parse_normal(data: object) -> None | Unset | Xyz:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                normal_type_0 = Xyz.from_dict(data)

                return normal_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | Xyz, data)

        normal = _parse_normal(d.pop("normal", UNSET))

        def _parse_offset(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        offset = _parse_offset(d.pop("offset", UNSET))

        def _parse_pose(data: object) -> None | PoseIn | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                pose_type_0 = PoseIn.from_dict(data)

                return pose_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PoseIn | Unset, data)

        pose = _parse_pose(d.pop("pose", UNSET))

        _arm = d.pop("arm", UNSET)
        arm: ObjectInputArm | Unset
        if isinstance(_arm, Unset):
            arm = UNSET
        else:
            arm = ObjectInputArm(_arm)

        object_input = cls(
            name=name,
            shape=shape,
            size=size,
            radius=radius,
            length=length,
            normal=normal,
            offset=offset,
            pose=pose,
            arm=arm,
        )

        return object_input
