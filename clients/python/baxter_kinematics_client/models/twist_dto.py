from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.xyz import Xyz


T = TypeVar("T", bound="TwistDto")


@_attrs_define
class TwistDto:
    """An end-effector twist: the velocity of the end-effector point \\[m/s\\] and the angular
    velocity \\[rad/s, or deg/s with `angle_unit: deg`\\], in the axes of `frame` (or of the
    end-effector with `expressed_in: end_effector`).

        Attributes:
            linear (Xyz): `{"x", "y", "z"}`: a 3-vector in the unit its field names (a position or size \\[m\\], a
                direction, a twist's linear or angular velocity).
            angular (Xyz): `{"x", "y", "z"}`: a 3-vector in the unit its field names (a position or size \\[m\\], a
                direction, a twist's linear or angular velocity).
    """

    linear: Xyz
    angular: Xyz

    def to_dict(self) -> dict[str, Any]:
        linear = self.linear.to_dict()

        angular = self.angular.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "linear": linear,
                "angular": angular,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.xyz import Xyz  # noqa: PLC0415

        d = dict(src_dict)
        linear = Xyz.from_dict(d.pop("linear"))

        angular = Xyz.from_dict(d.pop("angular"))

        twist_dto = cls(
            linear=linear,
            angular=angular,
        )

        return twist_dto
