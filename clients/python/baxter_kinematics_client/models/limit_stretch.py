from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.limit_stretch_kind import LimitStretchKind

T = TypeVar("T", bound="LimitStretch")


@_attrs_define
class LimitStretch:
    """A stretch of time during which a joint's limit bounds the timing.

    Attributes:
        joint (str): Short joint name.
        kind (LimitStretchKind): `"effort"` or `"acceleration"`.
        from_ (float): Start \\[s\\].
        to (float): End \\[s\\].
    """

    joint: str
    kind: LimitStretchKind
    from_: float
    to: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        joint = self.joint

        kind = self.kind.value

        from_ = self.from_

        to = self.to

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "joint": joint,
                "kind": kind,
                "from": from_,
                "to": to,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        joint = d.pop("joint")

        kind = LimitStretchKind(d.pop("kind"))

        from_ = d.pop("from")

        to = d.pop("to")

        limit_stretch = cls(
            joint=joint,
            kind=kind,
            from_=from_,
            to=to,
        )

        limit_stretch.additional_properties = d
        return limit_stretch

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
