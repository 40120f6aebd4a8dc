from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ResidualOut")


@_attrs_define
class ResidualOut:
    """One measurement's residual (`measured − predicted`, m, in `frame`).

    Attributes:
        before (list[float]): Before the fit.
        after (list[float]): After the fit.
        error (float): Length after the fit.
        weight (float): Its weight in the fit (1 for the squared loss; 0 held out).
        held_out (bool): Kept out of the fit.
        outlier (bool): Flagged as an outlier.
    """

    before: list[float]
    after: list[float]
    error: float
    weight: float
    held_out: bool
    outlier: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        before = self.before

        after = self.after

        error = self.error

        weight = self.weight

        held_out = self.held_out

        outlier = self.outlier

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "before": before,
                "after": after,
                "error": error,
                "weight": weight,
                "held_out": held_out,
                "outlier": outlier,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        before = cast(list[float], d.pop("before"))

        after = cast(list[float], d.pop("after"))

        error = d.pop("error")

        weight = d.pop("weight")

        held_out = d.pop("held_out")

        outlier = d.pop("outlier")

        residual_out = cls(
            before=before,
            after=after,
            error=error,
            weight=weight,
            held_out=held_out,
            outlier=outlier,
        )

        residual_out.additional_properties = d
        return residual_out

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
