from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.angle_unit import AngleUnit
from ..types import UNSET, Unset

T = TypeVar("T", bound="Units")


@_attrs_define
class Units:
    """Units used in a response.

    Attributes:
        length (str): Always `"m"`. Example: m.
        angle (AngleUnit): The unit of every angle in a request and its response.
        torque (None | str | Unset): Joint torques (dynamics answers): always `"N·m"`. Example: N·m.
        energy (None | str | Unset): Energies (dynamics answers): always `"J"`. Example: J.
        mass (None | str | Unset): Masses (dynamics, `/robot`): always `"kg"`. Example: kg.
    """

    length: str
    angle: AngleUnit
    torque: None | str | Unset = UNSET
    energy: None | str | Unset = UNSET
    mass: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        length = self.length

        angle = self.angle.value

        torque: None | str | Unset
        if isinstance(self.torque, Unset):
            torque = UNSET
        else:
            torque = self.torque

        energy: None | str | Unset
        if isinstance(self.energy, Unset):
            energy = UNSET
        else:
            energy = self.energy

        mass: None | str | Unset
        if isinstance(self.mass, Unset):
            mass = UNSET
        else:
            mass = self.mass

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "length": length,
                "angle": angle,
            }
        )
        if torque is not UNSET:
            field_dict["torque"] = torque
        if energy is not UNSET:
            field_dict["energy"] = energy
        if mass is not UNSET:
            field_dict["mass"] = mass

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        length = d.pop("length")

        angle = AngleUnit(d.pop("angle"))

        def _parse_torque(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        torque = _parse_torque(d.pop("torque", UNSET))

        def _parse_energy(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        energy = _parse_energy(d.pop("energy", UNSET))

        def _parse_mass(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        mass = _parse_mass(d.pop("mass", UNSET))

        units = cls(
            length=length,
            angle=angle,
            torque=torque,
            energy=energy,
            mass=mass,
        )

        units.additional_properties = d
        return units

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
