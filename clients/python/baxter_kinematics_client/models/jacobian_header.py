from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.arm_name import ArmName
from ..models.expressed_in_name import ExpressedInName
from ..models.frame_name import FrameName
from ..models.model_name import ModelName

if TYPE_CHECKING:
    from ..models.units import Units


T = TypeVar("T", bound="JacobianHeader")


@_attrs_define
class JacobianHeader:
    """What every Jacobian answer echoes.

    Attributes:
        arm (ArmName): Which arm a request is for (`both`: see [`ArmSelection`]); answers echo it.
        frame (FrameName): The frame poses are expressed in.
        expressed_in (ExpressedInName): The axes a Jacobian or twist is expressed in; the reference point is always the
            end-effector.
        rows (list[str]): What the six rows of every Jacobian are: `["vx", "vy", "vz", "wx", "wy", "wz"]` (linear
            velocity of the reference point, then angular velocity); columns are `s0` … `w2`.
        model (ModelName): The kinematic model.
        units (Units): Units used in a response.
        near_singular_threshold (float): The threshold `near_singular` was decided with (m/rad).
    """

    arm: ArmName
    frame: FrameName
    expressed_in: ExpressedInName
    rows: list[str]
    model: ModelName
    units: Units
    near_singular_threshold: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        arm = self.arm.value

        frame = self.frame.value

        expressed_in = self.expressed_in.value

        rows = self.rows

        model = self.model.value

        units = self.units.to_dict()

        near_singular_threshold = self.near_singular_threshold

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm": arm,
                "frame": frame,
                "expressed_in": expressed_in,
                "rows": rows,
                "model": model,
                "units": units,
                "near_singular_threshold": near_singular_threshold,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = ArmName(d.pop("arm"))

        frame = FrameName(d.pop("frame"))

        expressed_in = ExpressedInName(d.pop("expressed_in"))

        rows = cast(list[str], d.pop("rows"))

        model = ModelName(d.pop("model"))

        units = Units.from_dict(d.pop("units"))

        near_singular_threshold = d.pop("near_singular_threshold")

        jacobian_header = cls(
            arm=arm,
            frame=frame,
            expressed_in=expressed_in,
            rows=rows,
            model=model,
            units=units,
            near_singular_threshold=near_singular_threshold,
        )

        jacobian_header.additional_properties = d
        return jacobian_header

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
