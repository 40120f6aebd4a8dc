from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.arm_name import ArmName
from ..models.dynamics_model_name import DynamicsModelName
from ..models.frame_name import FrameName
from ..models.mass_placement_name import MassPlacementName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.units import Units


T = TypeVar("T", bound="DynamicsHead")


@_attrs_define
class DynamicsHead:
    """What every dynamics answer echoes.

    Attributes:
        arm (ArmName): Which arm a request is for (`both`: see [`ArmSelection`]); answers echo it.
        frame (FrameName): The frame poses are expressed in.
        units (Units): Units used in a response.
        dynamics_model (DynamicsModelName): The dynamic model.
        gravity (list[float]): The gravitational acceleration used, in `frame` \\[m/s²\\].
        mass_placement (MassPlacementName | None | Unset):
    """

    arm: ArmName
    frame: FrameName
    units: Units
    dynamics_model: DynamicsModelName
    gravity: list[float]
    mass_placement: MassPlacementName | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        arm = self.arm.value

        frame = self.frame.value

        units = self.units.to_dict()

        dynamics_model = self.dynamics_model.value

        gravity = self.gravity

        mass_placement: None | str | Unset
        if isinstance(self.mass_placement, Unset):
            mass_placement = UNSET
        elif isinstance(self.mass_placement, MassPlacementName):
            mass_placement = self.mass_placement.value
        else:
            mass_placement = self.mass_placement

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm": arm,
                "frame": frame,
                "units": units,
                "dynamics_model": dynamics_model,
                "gravity": gravity,
            }
        )
        if mass_placement is not UNSET:
            field_dict["mass_placement"] = mass_placement

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = ArmName(d.pop("arm"))

        frame = FrameName(d.pop("frame"))

        units = Units.from_dict(d.pop("units"))

        dynamics_model = DynamicsModelName(d.pop("dynamics_model"))

        gravity = cast(list[float], d.pop("gravity"))

        def _parse_mass_placement(data: object) -> MassPlacementName | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                mass_placement_type_0 = MassPlacementName(data)

                return mass_placement_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(MassPlacementName | None | Unset, data)

        mass_placement = _parse_mass_placement(d.pop("mass_placement", UNSET))

        dynamics_head = cls(
            arm=arm,
            frame=frame,
            units=units,
            dynamics_model=dynamics_model,
            gravity=gravity,
            mass_placement=mass_placement,
        )

        dynamics_head.additional_properties = d
        return dynamics_head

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
