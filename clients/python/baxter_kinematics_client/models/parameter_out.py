from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="ParameterOut")


@_attrs_define
class ParameterOut:
    """One parameter of the answer.

    Attributes:
        name (str): `s1_offset`, `e0_origin_x` (a translation in the parent frame), `e0_origin_rx` (a rotation
            about the parent's x axis through the joint's origin), `hand_z`, `mount_rz`, `point_x`,
            `tracker_x`.
        unit (str): `m` or `rad`.
        nominal (float): Its value before the fit (a rotation's is 0: it is a change).
        value (float): Its value after the fit.
        change (float): `value − nominal`.
        identified (bool): Whether the data identify it.
        estimated (bool): Whether it was estimated: a parameter another one already covers is kept at its nominal
            value (see `unidentifiable`).
        joint (None | str | Unset): The joint it belongs to, if any.
        standard_error (float | None | Unset): The standard error (`null` when not identified).
    """

    name: str
    unit: str
    nominal: float
    value: float
    change: float
    identified: bool
    estimated: bool
    joint: None | str | Unset = UNSET
    standard_error: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        unit = self.unit

        nominal = self.nominal

        value = self.value

        change = self.change

        identified = self.identified

        estimated = self.estimated

        joint: None | str | Unset
        if isinstance(self.joint, Unset):
            joint = UNSET
        else:
            joint = self.joint

        standard_error: float | None | Unset
        if isinstance(self.standard_error, Unset):
            standard_error = UNSET
        else:
            standard_error = self.standard_error

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
                "unit": unit,
                "nominal": nominal,
                "value": value,
                "change": change,
                "identified": identified,
                "estimated": estimated,
            }
        )
        if joint is not UNSET:
            field_dict["joint"] = joint
        if standard_error is not UNSET:
            field_dict["standard_error"] = standard_error

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        unit = d.pop("unit")

        nominal = d.pop("nominal")

        value = d.pop("value")

        change = d.pop("change")

        identified = d.pop("identified")

        estimated = d.pop("estimated")

        def _parse_joint(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        joint = _parse_joint(d.pop("joint", UNSET))

        def _parse_standard_error(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        standard_error = _parse_standard_error(d.pop("standard_error", UNSET))

        parameter_out = cls(
            name=name,
            unit=unit,
            nominal=nominal,
            value=value,
            change=change,
            identified=identified,
            estimated=estimated,
            joint=joint,
            standard_error=standard_error,
        )

        parameter_out.additional_properties = d
        return parameter_out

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
