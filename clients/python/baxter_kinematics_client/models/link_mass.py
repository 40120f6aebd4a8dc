from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.position import Position


T = TypeVar("T", bound="LinkMass")


@_attrs_define
class LinkMass:
    """The mass properties of one moving body (the joint's child link with every rigidly attached
    link merged in), in the joint's frame.

        Attributes:
            joint (str): The joint that moves the body.
            mass (float): Mass \\[kg\\].
            center_of_mass (Position): A position \\[m\\].
            inertia (list[list[float]]): Inertia about the centre of mass, joint-frame axes \\[kg·m²\\], row-major.
    """

    joint: str
    mass: float
    center_of_mass: Position
    inertia: list[list[float]]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        joint = self.joint

        mass = self.mass

        center_of_mass = self.center_of_mass.to_dict()

        inertia = []
        for inertia_item_data in self.inertia:
            inertia_item = inertia_item_data

            inertia.append(inertia_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "joint": joint,
                "mass": mass,
                "center_of_mass": center_of_mass,
                "inertia": inertia,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.position import Position  # noqa: PLC0415

        d = dict(src_dict)
        joint = d.pop("joint")

        mass = d.pop("mass")

        center_of_mass = Position.from_dict(d.pop("center_of_mass"))

        inertia = []
        _inertia = d.pop("inertia")
        for inertia_item_data in _inertia:
            inertia_item = cast(list[float], inertia_item_data)

            inertia.append(inertia_item)

        link_mass = cls(
            joint=joint,
            mass=mass,
            center_of_mass=center_of_mass,
            inertia=inertia,
        )

        link_mass.additional_properties = d
        return link_mass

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
