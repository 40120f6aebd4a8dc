from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2


T = TypeVar("T", bound="DynamicsItem")


@_attrs_define
class DynamicsItem:
    """One problem of a batch: the same fields as a single request's.

    Attributes:
        joints (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]): A joint vector (rad, or deg with
            angle_unit deg)
        joint_velocities (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
        joint_accelerations (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
        torques (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
    """

    joints: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]
    joint_velocities: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    joint_accelerations: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    torques: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415

        joints: dict[str, Any] | list[float]
        if isinstance(self.joints, list):
            joints = self.joints

        elif isinstance(self.joints, JointVectorSchemaType1):
            joints = self.joints.to_dict()
        else:
            joints = self.joints.to_dict()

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

        joint_accelerations: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.joint_accelerations, Unset):
            joint_accelerations = UNSET
        elif isinstance(self.joint_accelerations, list):
            joint_accelerations = self.joint_accelerations

        elif isinstance(self.joint_accelerations, JointVectorSchemaType1):
            joint_accelerations = self.joint_accelerations.to_dict()
        elif isinstance(self.joint_accelerations, JointVectorSchemaType2):
            joint_accelerations = self.joint_accelerations.to_dict()
        else:
            joint_accelerations = self.joint_accelerations

        torques: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.torques, Unset):
            torques = UNSET
        elif isinstance(self.torques, list):
            torques = self.torques

        elif isinstance(self.torques, JointVectorSchemaType1):
            torques = self.torques.to_dict()
        elif isinstance(self.torques, JointVectorSchemaType2):
            torques = self.torques.to_dict()
        else:
            torques = self.torques

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "joints": joints,
            }
        )
        if joint_velocities is not UNSET:
            field_dict["joint_velocities"] = joint_velocities
        if joint_accelerations is not UNSET:
            field_dict["joint_accelerations"] = joint_accelerations
        if torques is not UNSET:
            field_dict["torques"] = torques

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415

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

        def _parse_joint_accelerations(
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

        joint_accelerations = _parse_joint_accelerations(d.pop("joint_accelerations", UNSET))

        def _parse_torques(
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

        torques = _parse_torques(d.pop("torques", UNSET))

        dynamics_item = cls(
            joints=joints,
            joint_velocities=joint_velocities,
            joint_accelerations=joint_accelerations,
            torques=torques,
        )

        return dynamics_item
