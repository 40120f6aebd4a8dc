from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2


T = TypeVar("T", bound="BothArms")


@_attrs_define
class BothArms:
    """Both arms' joints; an omitted arm is at the Baxter SDK's untucked pose.

    Attributes:
        left (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
        right (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
    """

    left: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    right: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415

        left: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.left, Unset):
            left = UNSET
        elif isinstance(self.left, list):
            left = self.left

        elif isinstance(self.left, JointVectorSchemaType1):
            left = self.left.to_dict()
        elif isinstance(self.left, JointVectorSchemaType2):
            left = self.left.to_dict()
        else:
            left = self.left

        right: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.right, Unset):
            right = UNSET
        elif isinstance(self.right, list):
            right = self.right

        elif isinstance(self.right, JointVectorSchemaType1):
            right = self.right.to_dict()
        elif isinstance(self.right, JointVectorSchemaType2):
            right = self.right.to_dict()
        else:
            right = self.right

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

        def _parse_left(data: object) -> JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset:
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

        left = _parse_left(d.pop("left", UNSET))

        def _parse_right(data: object) -> JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset:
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

        right = _parse_right(d.pop("right", UNSET))

        both_arms = cls(
            left=left,
            right=right,
        )

        return both_arms
