from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.quat import Quat
    from ..models.xyz import Xyz


T = TypeVar("T", bound="ShapePose")


@_attrs_define
class ShapePose:
    """A pose: `position` \\[m\\] and an optional `orientation` (identity when omitted).

    Attributes:
        position (Xyz): `{"x", "y", "z"}`: a 3-vector in the unit its field names (a position or size \\[m\\], a
            direction, a twist's linear or angular velocity).
        orientation (None | Quat | Unset):
    """

    position: Xyz
    orientation: None | Quat | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.quat import Quat  # noqa: PLC0415

        position = self.position.to_dict()

        orientation: dict[str, Any] | None | Unset
        if isinstance(self.orientation, Unset):
            orientation = UNSET
        elif isinstance(self.orientation, Quat):
            orientation = self.orientation.to_dict()
        else:
            orientation = self.orientation

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "position": position,
            }
        )
        if orientation is not UNSET:
            field_dict["orientation"] = orientation

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.quat import Quat  # noqa: PLC0415
        from ..models.xyz import Xyz  # noqa: PLC0415

        d = dict(src_dict)
        position = Xyz.from_dict(d.pop("position"))

        def _parse_orientation(data: object) -> None | Quat | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                orientation_type_0 = Quat.from_dict(data)

                return orientation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Quat | Unset, data)

        orientation = _parse_orientation(d.pop("orientation", UNSET))

        shape_pose = cls(
            position=position,
            orientation=orientation,
        )

        return shape_pose
