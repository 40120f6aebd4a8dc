from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.before_after import BeforeAfter


T = TypeVar("T", bound="HoldoutOut")


@_attrs_define
class HoldoutOut:
    """Accuracy on the held-out measurements \\[m\\].

    Attributes:
        count (int): How many.
        rms (BeforeAfter): Before and after the fit \\[m\\].
        max_ (BeforeAfter): Before and after the fit \\[m\\].
    """

    count: int
    rms: BeforeAfter
    max_: BeforeAfter
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        count = self.count

        rms = self.rms.to_dict()

        max_ = self.max_.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "count": count,
                "rms": rms,
                "max": max_,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.before_after import BeforeAfter  # noqa: PLC0415

        d = dict(src_dict)
        count = d.pop("count")

        rms = BeforeAfter.from_dict(d.pop("rms"))

        max_ = BeforeAfter.from_dict(d.pop("max"))

        holdout_out = cls(
            count=count,
            rms=rms,
            max_=max_,
        )

        holdout_out.additional_properties = d
        return holdout_out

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
