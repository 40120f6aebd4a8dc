from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.arm_name import ArmName
from ..models.expressed_in_name import ExpressedInName
from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.singular_directions import SingularDirections
    from ..models.units import Units


T = TypeVar("T", bound="JacobianSingleResponse")


@_attrs_define
class JacobianSingleResponse:
    """One problem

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
        jacobian (list[list[float]]): 6×7, rows `[vx, vy, vz, wx, wy, wz]`, columns `s0` … `w2`; reference point the
            end-effector; m/rad and rad/rad (m/deg and deg/deg with `angle_unit: deg`).
        singular_values (list[float]): `σ₁ ≥ … ≥ σ₆` of the SI Jacobian (m/rad; they do not depend on the axes).
        manipulability (float): `√det(J Jᵀ) = σ₁ ⋯ σ₆` of the SI Jacobian.
        rank (int): Numerical rank: singular values above `rank_tolerance`.
        rank_tolerance (float): `σ₁ · 7 · ε` (the LAPACK / NumPy `matrix_rank` tolerance).
        near_singular (bool): Whether `σ₆ < near_singular_threshold`.
        condition_number (float | None | Unset): `σ₁ / σ₆`; `null` when the Jacobian is rank deficient (infinite).
        singular_directions (None | SingularDirections | Unset):
    """

    arm: ArmName
    frame: FrameName
    expressed_in: ExpressedInName
    rows: list[str]
    model: ModelName
    units: Units
    near_singular_threshold: float
    jacobian: list[list[float]]
    singular_values: list[float]
    manipulability: float
    rank: int
    rank_tolerance: float
    near_singular: bool
    condition_number: float | None | Unset = UNSET
    singular_directions: None | SingularDirections | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.singular_directions import SingularDirections  # noqa: PLC0415

        arm = self.arm.value

        frame = self.frame.value

        expressed_in = self.expressed_in.value

        rows = self.rows

        model = self.model.value

        units = self.units.to_dict()

        near_singular_threshold = self.near_singular_threshold

        jacobian = []
        for jacobian_item_data in self.jacobian:
            jacobian_item = jacobian_item_data

            jacobian.append(jacobian_item)

        singular_values = self.singular_values

        manipulability = self.manipulability

        rank = self.rank

        rank_tolerance = self.rank_tolerance

        near_singular = self.near_singular

        condition_number: float | None | Unset
        if isinstance(self.condition_number, Unset):
            condition_number = UNSET
        else:
            condition_number = self.condition_number

        singular_directions: dict[str, Any] | None | Unset
        if isinstance(self.singular_directions, Unset):
            singular_directions = UNSET
        elif isinstance(self.singular_directions, SingularDirections):
            singular_directions = self.singular_directions.to_dict()
        else:
            singular_directions = self.singular_directions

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
                "jacobian": jacobian,
                "singular_values": singular_values,
                "manipulability": manipulability,
                "rank": rank,
                "rank_tolerance": rank_tolerance,
                "near_singular": near_singular,
            }
        )
        if condition_number is not UNSET:
            field_dict["condition_number"] = condition_number
        if singular_directions is not UNSET:
            field_dict["singular_directions"] = singular_directions

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.singular_directions import SingularDirections  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = ArmName(d.pop("arm"))

        frame = FrameName(d.pop("frame"))

        expressed_in = ExpressedInName(d.pop("expressed_in"))

        rows = cast(list[str], d.pop("rows"))

        model = ModelName(d.pop("model"))

        units = Units.from_dict(d.pop("units"))

        near_singular_threshold = d.pop("near_singular_threshold")

        jacobian = []
        _jacobian = d.pop("jacobian")
        for jacobian_item_data in _jacobian:
            jacobian_item = cast(list[float], jacobian_item_data)

            jacobian.append(jacobian_item)

        singular_values = cast(list[float], d.pop("singular_values"))

        manipulability = d.pop("manipulability")

        rank = d.pop("rank")

        rank_tolerance = d.pop("rank_tolerance")

        near_singular = d.pop("near_singular")

        def _parse_condition_number(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        condition_number = _parse_condition_number(d.pop("condition_number", UNSET))

        def _parse_singular_directions(data: object) -> None | SingularDirections | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                singular_directions_type_0 = SingularDirections.from_dict(data)

                return singular_directions_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SingularDirections | Unset, data)

        singular_directions = _parse_singular_directions(d.pop("singular_directions", UNSET))

        jacobian_single_response = cls(
            arm=arm,
            frame=frame,
            expressed_in=expressed_in,
            rows=rows,
            model=model,
            units=units,
            near_singular_threshold=near_singular_threshold,
            jacobian=jacobian,
            singular_values=singular_values,
            manipulability=manipulability,
            rank=rank,
            rank_tolerance=rank_tolerance,
            near_singular=near_singular,
            condition_number=condition_number,
            singular_directions=singular_directions,
        )

        jacobian_single_response.additional_properties = d
        return jacobian_single_response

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
