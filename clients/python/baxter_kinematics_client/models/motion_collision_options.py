from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.on_collision import OnCollision
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2


T = TypeVar("T", bound="MotionCollisionOptions")


@_attrs_define
class MotionCollisionOptions:
    """Collision checking of the motion (flattened into the request).

    Attributes:
        check_collisions (bool | Unset): Check the whole motion for collisions (default false): against the robot's own
            body,
            `other_arm`, the head at `head_pan`, `obstacles` and `attached` objects, with `padding`.
            The answer then has `collisions` and `collision_free`; a Cartesian path stops before a
            collision (`stopped_by.reason` `collision`).
        on_collision (None | OnCollision | Unset):
        other_arm (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
        allowed_pairs (list[list[str]] | Unset): Pairs not checked: link, obstacle or attached-object names.
    """

    check_collisions: bool | Unset = UNSET
    on_collision: None | OnCollision | Unset = UNSET
    other_arm: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    allowed_pairs: list[list[str]] | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415

        check_collisions = self.check_collisions

        on_collision: None | str | Unset
        if isinstance(self.on_collision, Unset):
            on_collision = UNSET
        elif isinstance(self.on_collision, OnCollision):
            on_collision = self.on_collision.value
        else:
            on_collision = self.on_collision

        other_arm: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.other_arm, Unset):
            other_arm = UNSET
        elif isinstance(self.other_arm, list):
            other_arm = self.other_arm

        elif isinstance(self.other_arm, JointVectorSchemaType1):
            other_arm = self.other_arm.to_dict()
        elif isinstance(self.other_arm, JointVectorSchemaType2):
            other_arm = self.other_arm.to_dict()
        else:
            other_arm = self.other_arm

        allowed_pairs: list[list[str]] | Unset = UNSET
        if not isinstance(self.allowed_pairs, Unset):
            allowed_pairs = []
            for allowed_pairs_item_data in self.allowed_pairs:
                allowed_pairs_item = allowed_pairs_item_data

                allowed_pairs.append(allowed_pairs_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({})
        if check_collisions is not UNSET:
            field_dict["check_collisions"] = check_collisions
        if on_collision is not UNSET:
            field_dict["on_collision"] = on_collision
        if other_arm is not UNSET:
            field_dict["other_arm"] = other_arm
        if allowed_pairs is not UNSET:
            field_dict["allowed_pairs"] = allowed_pairs

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415

        d = dict(src_dict)
        check_collisions = d.pop("check_collisions", UNSET)

        def _parse_on_collision(data: object) -> None | OnCollision | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                on_collision_type_0 = OnCollision(data)

                return on_collision_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OnCollision | Unset, data)

        on_collision = _parse_on_collision(d.pop("on_collision", UNSET))

        def _parse_other_arm(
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

        other_arm = _parse_other_arm(d.pop("other_arm", UNSET))

        _allowed_pairs = d.pop("allowed_pairs", UNSET)
        allowed_pairs: list[list[str]] | Unset = UNSET
        if _allowed_pairs is not UNSET:
            allowed_pairs = []
            for allowed_pairs_item_data in _allowed_pairs:
                allowed_pairs_item = cast(list[str], allowed_pairs_item_data)

                allowed_pairs.append(allowed_pairs_item)

        motion_collision_options = cls(
            check_collisions=check_collisions,
            on_collision=on_collision,
            other_arm=other_arm,
            allowed_pairs=allowed_pairs,
        )

        motion_collision_options.additional_properties = d
        return motion_collision_options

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
