from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="RobotUnits")


@_attrs_define
class RobotUnits:
    """The units of `/robot`.

    Attributes:
        length (str): Lengths, positions, DH `d` and `a`: `"m"`.
        angle (str): Joint limits, DH angles, rpy: `"rad"`.
        velocity (str): Joint velocity limits: `"rad/s"`.
        effort (str): Effort limits: `"N·m"`.
        mass (str): Masses: `"kg"`.
        inertia (str): Inertia tensors (about the centre of mass, in the joint frame): `"kg·m²"`.
    """

    length: str
    angle: str
    velocity: str
    effort: str
    mass: str
    inertia: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        length = self.length

        angle = self.angle

        velocity = self.velocity

        effort = self.effort

        mass = self.mass

        inertia = self.inertia

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "length": length,
                "angle": angle,
                "velocity": velocity,
                "effort": effort,
                "mass": mass,
                "inertia": inertia,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        length = d.pop("length")

        angle = d.pop("angle")

        velocity = d.pop("velocity")

        effort = d.pop("effort")

        mass = d.pop("mass")

        inertia = d.pop("inertia")

        robot_units = cls(
            length=length,
            angle=angle,
            velocity=velocity,
            effort=effort,
            mass=mass,
            inertia=inertia,
        )

        robot_units.additional_properties = d
        return robot_units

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
