from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.pose_error_out import PoseErrorOut


T = TypeVar("T", bound="ErrorsPerArm")


@_attrs_define
class ErrorsPerArm:
    """Each hand's error against its target (a free hand has none).

    Attributes:
        left (None | PoseErrorOut | Unset):
        right (None | PoseErrorOut | Unset):
    """

    left: None | PoseErrorOut | Unset = UNSET
    right: None | PoseErrorOut | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.pose_error_out import PoseErrorOut  # noqa: PLC0415

        left: dict[str, Any] | None | Unset
        if isinstance(self.left, Unset):
            left = UNSET
        elif isinstance(self.left, PoseErrorOut):
            left = self.left.to_dict()
        else:
            left = self.left

        right: dict[str, Any] | None | Unset
        if isinstance(self.right, Unset):
            right = UNSET
        elif isinstance(self.right, PoseErrorOut):
            right = self.right.to_dict()
        else:
            right = self.right

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({})
        if left is not UNSET:
            field_dict["left"] = left
        if right is not UNSET:
            field_dict["right"] = right

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose_error_out import PoseErrorOut  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_left(data: object) -> None | PoseErrorOut | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                left_type_0 = PoseErrorOut.from_dict(data)

                return left_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PoseErrorOut | Unset, data)

        left = _parse_left(d.pop("left", UNSET))

        def _parse_right(data: object) -> None | PoseErrorOut | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                right_type_0 = PoseErrorOut.from_dict(data)

                return right_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PoseErrorOut | Unset, data)

        right = _parse_right(d.pop("right", UNSET))

        errors_per_arm = cls(
            left=left,
            right=right,
        )

        errors_per_arm.additional_properties = d
        return errors_per_arm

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
