from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2
    from ..models.position import Position


T = TypeVar("T", bound="MeasurementIn")


@_attrs_define
class MeasurementIn:
    """One measurement.

    Attributes:
        joints (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]): A joint vector (rad, or deg with
            angle_unit deg)
        position (Position): A position \\[m\\].
    """

    joints: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]
    position: Position

    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415

        joints: dict[str, Any] | list[float]
        if isinstance(self.joints, list):
            joints = self.joints

        elif isinstance(self.joints, JointVectorSchemaType1):
            joints = self.joints.to_dict()
        else:
            joints = self.joints.to_dict()

        position = self.position.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "joints": joints,
                "position": position,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.position import Position  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_joints(data: object) -> JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]:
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
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_joint_vector_schema_type_2 = JointVectorSchemaType2.from_dict(data)

            return componentsschemas_joint_vector_schema_type_2

        joints = _parse_joints(d.pop("joints"))

        position = Position.from_dict(d.pop("position"))

        measurement_in = cls(
            joints=joints,
            position=position,
        )

        return measurement_in
