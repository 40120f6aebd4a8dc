from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.joints_out import JointsOut


T = TypeVar("T", bound="SingularDirections")


@_attrs_define
class SingularDirections:
    """The singular directions of a Jacobian, paired with `singular_values` by index.

    Attributes:
        twists (list[list[float]]): Left singular vectors: unit twists `[vx, vy, vz, wx, wy, wz]` in the rows' axes
            (SI).
        joint_velocities (list[JointsOut]): Right singular vectors: unit joint-velocity directions.
        null_space (JointsOut): A joint vector in a response: keyed by short name, in chain order.
    """

    twists: list[list[float]]
    joint_velocities: list[JointsOut]
    null_space: JointsOut
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        twists = []
        for twists_item_data in self.twists:
            twists_item = twists_item_data

            twists.append(twists_item)

        joint_velocities = []
        for joint_velocities_item_data in self.joint_velocities:
            joint_velocities_item = joint_velocities_item_data.to_dict()
            joint_velocities.append(joint_velocities_item)

        null_space = self.null_space.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "twists": twists,
                "joint_velocities": joint_velocities,
                "null_space": null_space,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joints_out import JointsOut  # noqa: PLC0415

        d = dict(src_dict)
        twists = []
        _twists = d.pop("twists")
        for twists_item_data in _twists:
            twists_item = cast(list[float], twists_item_data)

            twists.append(twists_item)

        joint_velocities = []
        _joint_velocities = d.pop("joint_velocities")
        for joint_velocities_item_data in _joint_velocities:
            joint_velocities_item = JointsOut.from_dict(joint_velocities_item_data)

            joint_velocities.append(joint_velocities_item)

        null_space = JointsOut.from_dict(d.pop("null_space"))

        singular_directions = cls(
            twists=twists,
            joint_velocities=joint_velocities,
            null_space=null_space,
        )

        singular_directions.additional_properties = d
        return singular_directions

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
