from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2
    from ..models.null_space_in import NullSpaceIn
    from ..models.twist_dto import TwistDto


T = TypeVar("T", bound="VelocityItem")


@_attrs_define
class VelocityItem:
    """One problem of a batch: a configuration with either joint velocities or a twist.

    Attributes:
        joints (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]): A joint vector (rad, or deg with
            angle_unit deg)
        joint_velocities (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
        twist (None | TwistDto | Unset):
        null_space (None | NullSpaceIn | Unset):
    """

    joints: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float]
    joint_velocities: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    twist: None | TwistDto | Unset = UNSET
    null_space: None | NullSpaceIn | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.null_space_in import NullSpaceIn  # noqa: PLC0415
        from ..models.twist_dto import TwistDto  # noqa: PLC0415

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

        twist: dict[str, Any] | None | Unset
        if isinstance(self.twist, Unset):
            twist = UNSET
        elif isinstance(self.twist, TwistDto):
            twist = self.twist.to_dict()
        else:
            twist = self.twist

        null_space: dict[str, Any] | None | Unset
        if isinstance(self.null_space, Unset):
            null_space = UNSET
        elif isinstance(self.null_space, NullSpaceIn):
            null_space = self.null_space.to_dict()
        else:
            null_space = self.null_space

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "joints": joints,
            }
        )
        if joint_velocities is not UNSET:
            field_dict["joint_velocities"] = joint_velocities
        if twist is not UNSET:
            field_dict["twist"] = twist
        if null_space is not UNSET:
            field_dict["null_space"] = null_space

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.null_space_in import NullSpaceIn  # noqa: PLC0415
        from ..models.twist_dto import TwistDto  # noqa: PLC0415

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

        def _parse_twist(data: object) -> None | TwistDto | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                twist_type_0 = TwistDto.from_dict(data)

                return twist_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TwistDto | Unset, data)

        twist = _parse_twist(d.pop("twist", UNSET))

        def _parse_null_space(data: object) -> None | NullSpaceIn | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                null_space_type_0 = NullSpaceIn.from_dict(data)

                return null_space_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | NullSpaceIn | Unset, data)

        null_space = _parse_null_space(d.pop("null_space", UNSET))

        velocity_item = cls(
            joints=joints,
            joint_velocities=joint_velocities,
            twist=twist,
            null_space=null_space,
        )

        return velocity_item
