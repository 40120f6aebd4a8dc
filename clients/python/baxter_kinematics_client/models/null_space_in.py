from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.objective import Objective
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2


T = TypeVar("T", bound="NullSpaceIn")


@_attrs_define
class NullSpaceIn:
    """A secondary task projected into the null space `(I − J⁺J)`: exactly one of
    `joint_velocities` and `objective`.

        Attributes:
            joint_velocities (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
            objective (None | Objective | Unset):
            gain (float | None | Unset): Step size of the objective (SI, default 1; `z = gain · ∇`).
    """

    joint_velocities: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    objective: None | Objective | Unset = UNSET
    gain: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415

        joint_velocities: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.joint_velocities, Unset):
            joint_velocities = UNSET
        elif isinstance(self.joint_velocities, list):
            joint_velocities = self.joint_velocities

        elif isinstance(self.joint_velocities, JointVectorSchemaType1):
            joint_velocities = self.joint_velocities.to_dict()
        elif isinstance(self.joint_velocities, JointVectorSchemaType2):
            joint_velocities = self.joint_velocities.to_dict()
        else:
            joint_velocities = self.joint_velocities

        objective: None | str | Unset
        if isinstance(self.objective, Unset):
            objective = UNSET
        elif isinstance(self.objective, Objective):
            objective = self.objective.value
        else:
            objective = self.objective

        gain: float | None | Unset
        if isinstance(self.gain, Unset):
            gain = UNSET
        else:
            gain = self.gain

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if joint_velocities is not UNSET:
            field_dict["joint_velocities"] = joint_velocities
        if objective is not UNSET:
            field_dict["objective"] = objective
        if gain is not UNSET:
            field_dict["gain"] = gain

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_joint_velocities(
            data: object,
        ) -> JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_0 = cast(list[float], data)

                return componentsschemas_joint_vector_schema_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_1 = JointVectorSchemaType1.from_dict(data)

                return componentsschemas_joint_vector_schema_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_2 = JointVectorSchemaType2.from_dict(data)

                return componentsschemas_joint_vector_schema_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset, data)

        joint_velocities = _parse_joint_velocities(d.pop("joint_velocities", UNSET))

        def _parse_objective(data: object) -> None | Objective | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                objective_type_0 = Objective(data)

                return objective_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Objective | Unset, data)

        objective = _parse_objective(d.pop("objective", UNSET))

        def _parse_gain(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        gain = _parse_gain(d.pop("gain", UNSET))

        null_space_in = cls(
            joint_velocities=joint_velocities,
            objective=objective,
            gain=gain,
        )

        return null_space_in
