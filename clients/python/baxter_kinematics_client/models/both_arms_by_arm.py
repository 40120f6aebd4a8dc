from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2


T = TypeVar("T", bound="BothArmsByArm")


@_attrs_define
class BothArmsByArm:
    """Each arm's joint vector keyed by arm; an omitted arm is at the Baxter SDK's untucked pose where the endpoint says so

    Attributes:
        left (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | Unset): A joint vector (rad, or deg with
            angle_unit deg)
        right (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | Unset): A joint vector (rad, or deg with
            angle_unit deg)
    """

    left: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | Unset = UNSET
    right: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415

        left: dict[str, Any] | list[float] | Unset
        if isinstance(self.left, Unset):
            left = UNSET
        elif isinstance(self.left, list):
            left = self.left

        elif isinstance(self.left, JointVectorSchemaType1):
            left = self.left.to_dict()
        else:
            left = self.left.to_dict()

        right: dict[str, Any] | list[float] | Unset
        if isinstance(self.right, Unset):
            right = UNSET
        elif isinstance(self.right, list):
            right = self.right

        elif isinstance(self.right, JointVectorSchemaType1):
            right = self.right.to_dict()
        else:
            right = self.right.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if left is not UNSET:
            field_dict["left"] = left
        if right is not UNSET:
            field_dict["right"] = right

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_left(data: object) -> JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | Unset:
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
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_joint_vector_schema_type_2 = JointVectorSchemaType2.from_dict(data)

            return componentsschemas_joint_vector_schema_type_2

        left = _parse_left(d.pop("left", UNSET))

        def _parse_right(data: object) -> JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | Unset:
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
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_joint_vector_schema_type_2 = JointVectorSchemaType2.from_dict(data)

            return componentsschemas_joint_vector_schema_type_2

        right = _parse_right(d.pop("right", UNSET))

        both_arms_by_arm = cls(
            left=left,
            right=right,
        )

        return both_arms_by_arm
