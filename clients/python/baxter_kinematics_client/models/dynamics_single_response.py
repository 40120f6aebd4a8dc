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
    from ..models.joints_out import JointsOut
    from ..models.units import Units


T = TypeVar("T", bound="DynamicsSingleResponse")


@_attrs_define
class DynamicsSingleResponse:
    """One problem

    Attributes:
        arm (ArmName): Which arm a request is for (`both`: see [`ArmSelection`]); answers echo it.
        frame (FrameName): The frame poses are expressed in.
        units (Units): Units used in a response.
        dynamics_model (DynamicsModelName): The dynamic model.
        gravity (list[float]): The gravitational acceleration used, in `frame` \\[m/s²\\].
        mass_placement (MassPlacementName | None | Unset):
        torques (JointsOut | None | Unset):
        joint_accelerations (JointsOut | None | Unset):
        effort_limit_exceeded (list[str] | None | Unset): Joints whose torque (computed, or given for forward dynamics)
            exceeds the URDF effort
            limit in magnitude; empty when all are within. Absent when no torques are involved.
        mass_matrix (list[list[float]] | None | Unset): `M(q)`, row-major 7×7, in N·m per rad/s² (kg·m²), or per deg/s²
            with `angle_unit: "deg"`,
            so that `τ = M q̈ + C q̇ + g` holds in the request's units.
        coriolis_matrix (list[list[float]] | None | Unset): `C(q, q̇)`, row-major 7×7, in N·m per rad/s (or per deg/s);
            `Ṁ = C + Cᵀ`.
        coriolis_torques (JointsOut | None | Unset):
        gravity_torques (JointsOut | None | Unset):
        kinetic_energy (float | None | Unset): Kinetic energy \\[J\\].
        potential_energy (float | None | Unset): Potential energy `−Σ mᵢ gᵀ cᵢ` \\[J\\], zero with every centre of mass
            at the base origin.
    """

    arm: ArmName
    frame: FrameName
    units: Units
    dynamics_model: DynamicsModelName
    gravity: list[float]
    mass_placement: MassPlacementName | None | Unset = UNSET
    torques: JointsOut | None | Unset = UNSET
    joint_accelerations: JointsOut | None | Unset = UNSET
    effort_limit_exceeded: list[str] | None | Unset = UNSET
    mass_matrix: list[list[float]] | None | Unset = UNSET
    coriolis_matrix: list[list[float]] | None | Unset = UNSET
    coriolis_torques: JointsOut | None | Unset = UNSET
    gravity_torques: JointsOut | None | Unset = UNSET
    kinetic_energy: float | None | Unset = UNSET
    potential_energy: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.joints_out import JointsOut  # noqa: PLC0415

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

        torques: dict[str, Any] | None | Unset
        if isinstance(self.torques, Unset):
            torques = UNSET
        elif isinstance(self.torques, JointsOut):
            torques = self.torques.to_dict()
        else:
            torques = self.torques

        joint_accelerations: dict[str, Any] | None | Unset
        if isinstance(self.joint_accelerations, Unset):
            joint_accelerations = UNSET
        elif isinstance(self.joint_accelerations, JointsOut):
            joint_accelerations = self.joint_accelerations.to_dict()
        else:
            joint_accelerations = self.joint_accelerations

        effort_limit_exceeded: list[str] | None | Unset
        if isinstance(self.effort_limit_exceeded, Unset):
            effort_limit_exceeded = UNSET
        elif isinstance(self.effort_limit_exceeded, list):
            effort_limit_exceeded = self.effort_limit_exceeded

        else:
            effort_limit_exceeded = self.effort_limit_exceeded

        mass_matrix: list[list[float]] | None | Unset
        if isinstance(self.mass_matrix, Unset):
            mass_matrix = UNSET
        elif isinstance(self.mass_matrix, list):
            mass_matrix = []
            for mass_matrix_type_0_item_data in self.mass_matrix:
                mass_matrix_type_0_item = mass_matrix_type_0_item_data

                mass_matrix.append(mass_matrix_type_0_item)

        else:
            mass_matrix = self.mass_matrix

        coriolis_matrix: list[list[float]] | None | Unset
        if isinstance(self.coriolis_matrix, Unset):
            coriolis_matrix = UNSET
        elif isinstance(self.coriolis_matrix, list):
            coriolis_matrix = []
            for coriolis_matrix_type_0_item_data in self.coriolis_matrix:
                coriolis_matrix_type_0_item = coriolis_matrix_type_0_item_data

                coriolis_matrix.append(coriolis_matrix_type_0_item)

        else:
            coriolis_matrix = self.coriolis_matrix

        coriolis_torques: dict[str, Any] | None | Unset
        if isinstance(self.coriolis_torques, Unset):
            coriolis_torques = UNSET
        elif isinstance(self.coriolis_torques, JointsOut):
            coriolis_torques = self.coriolis_torques.to_dict()
        else:
            coriolis_torques = self.coriolis_torques

        gravity_torques: dict[str, Any] | None | Unset
        if isinstance(self.gravity_torques, Unset):
            gravity_torques = UNSET
        elif isinstance(self.gravity_torques, JointsOut):
            gravity_torques = self.gravity_torques.to_dict()
        else:
            gravity_torques = self.gravity_torques

        kinetic_energy: float | None | Unset
        if isinstance(self.kinetic_energy, Unset):
            kinetic_energy = UNSET
        else:
            kinetic_energy = self.kinetic_energy

        potential_energy: float | None | Unset
        if isinstance(self.potential_energy, Unset):
            potential_energy = UNSET
        else:
            potential_energy = self.potential_energy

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
        if torques is not UNSET:
            field_dict["torques"] = torques
        if joint_accelerations is not UNSET:
            field_dict["joint_accelerations"] = joint_accelerations
        if effort_limit_exceeded is not UNSET:
            field_dict["effort_limit_exceeded"] = effort_limit_exceeded
        if mass_matrix is not UNSET:
            field_dict["mass_matrix"] = mass_matrix
        if coriolis_matrix is not UNSET:
            field_dict["coriolis_matrix"] = coriolis_matrix
        if coriolis_torques is not UNSET:
            field_dict["coriolis_torques"] = coriolis_torques
        if gravity_torques is not UNSET:
            field_dict["gravity_torques"] = gravity_torques
        if kinetic_energy is not UNSET:
            field_dict["kinetic_energy"] = kinetic_energy
        if potential_energy is not UNSET:
            field_dict["potential_energy"] = potential_energy

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joints_out import JointsOut  # noqa: PLC0415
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

        def _parse_torques(data: object) -> JointsOut | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                torques_type_0 = JointsOut.from_dict(data)

                return torques_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JointsOut | None | Unset, data)

        torques = _parse_torques(d.pop("torques", UNSET))

        def _parse_joint_accelerations(data: object) -> JointsOut | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                joint_accelerations_type_0 = JointsOut.from_dict(data)

                return joint_accelerations_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JointsOut | None | Unset, data)

        joint_accelerations = _parse_joint_accelerations(d.pop("joint_accelerations", UNSET))

        def _parse_effort_limit_exceeded(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                effort_limit_exceeded_type_0 = cast(list[str], data)

                return effort_limit_exceeded_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        effort_limit_exceeded = _parse_effort_limit_exceeded(d.pop("effort_limit_exceeded", UNSET))

        def _parse_mass_matrix(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                mass_matrix_type_0 = []
                _mass_matrix_type_0 = data
                for mass_matrix_type_0_item_data in _mass_matrix_type_0:
                    mass_matrix_type_0_item = cast(list[float], mass_matrix_type_0_item_data)

                    mass_matrix_type_0.append(mass_matrix_type_0_item)

                return mass_matrix_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        mass_matrix = _parse_mass_matrix(d.pop("mass_matrix", UNSET))

        def _parse_coriolis_matrix(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                coriolis_matrix_type_0 = []
                _coriolis_matrix_type_0 = data
                for coriolis_matrix_type_0_item_data in _coriolis_matrix_type_0:
                    coriolis_matrix_type_0_item = cast(list[float], coriolis_matrix_type_0_item_data)

                    coriolis_matrix_type_0.append(coriolis_matrix_type_0_item)

                return coriolis_matrix_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        coriolis_matrix = _parse_coriolis_matrix(d.pop("coriolis_matrix", UNSET))

        def _parse_coriolis_torques(data: object) -> JointsOut | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                coriolis_torques_type_0 = JointsOut.from_dict(data)

                return coriolis_torques_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JointsOut | None | Unset, data)

        coriolis_torques = _parse_coriolis_torques(d.pop("coriolis_torques", UNSET))

        def _parse_gravity_torques(data: object) -> JointsOut | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                gravity_torques_type_0 = JointsOut.from_dict(data)

                return gravity_torques_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JointsOut | None | Unset, data)

        gravity_torques = _parse_gravity_torques(d.pop("gravity_torques", UNSET))

        def _parse_kinetic_energy(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        kinetic_energy = _parse_kinetic_energy(d.pop("kinetic_energy", UNSET))

        def _parse_potential_energy(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        potential_energy = _parse_potential_energy(d.pop("potential_energy", UNSET))

        dynamics_single_response = cls(
            arm=arm,
            frame=frame,
            units=units,
            dynamics_model=dynamics_model,
            gravity=gravity,
            mass_placement=mass_placement,
            torques=torques,
            joint_accelerations=joint_accelerations,
            effort_limit_exceeded=effort_limit_exceeded,
            mass_matrix=mass_matrix,
            coriolis_matrix=coriolis_matrix,
            coriolis_torques=coriolis_torques,
            gravity_torques=gravity_torques,
            kinetic_energy=kinetic_energy,
            potential_energy=potential_energy,
        )

        dynamics_single_response.additional_properties = d
        return dynamics_single_response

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
