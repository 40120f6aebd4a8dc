from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.collision_result import CollisionResult
    from ..models.units import Units


T = TypeVar("T", bound="CollisionResponse")


@_attrs_define
class CollisionResponse:
    """The answer: the echo, then one result's fields or `results`.

    Attributes:
        arm (str): Always `both`.
        units (Units): Units used in a response.
        checked_pairs (int): Link pairs and obstacle pairs checked.
        results (list[CollisionResult] | None | Unset): With `configurations`, in the same order.
    """

    arm: str
    units: Units
    checked_pairs: int
    results: list[CollisionResult] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        arm = self.arm

        units = self.units.to_dict()

        checked_pairs = self.checked_pairs

        results: list[dict[str, Any]] | None | Unset
        if isinstance(self.results, Unset):
            results = UNSET
        elif isinstance(self.results, list):
            results = []
            for results_type_0_item_data in self.results:
                results_type_0_item = results_type_0_item_data.to_dict()
                results.append(results_type_0_item)

        else:
            results = self.results

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm": arm,
                "units": units,
                "checked_pairs": checked_pairs,
            }
        )
        if results is not UNSET:
            field_dict["results"] = results

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.collision_result import CollisionResult  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = d.pop("arm")

        units = Units.from_dict(d.pop("units"))

        checked_pairs = d.pop("checked_pairs")

        def _parse_results(data: object) -> list[CollisionResult] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                results_type_0 = []
                _results_type_0 = data
                for results_type_0_item_data in _results_type_0:
                    results_type_0_item = CollisionResult.from_dict(results_type_0_item_data)

                    results_type_0.append(results_type_0_item)

                return results_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[CollisionResult] | None | Unset, data)

        results = _parse_results(d.pop("results", UNSET))

        collision_response = cls(
            arm=arm,
            units=units,
            checked_pairs=checked_pairs,
            results=results,
        )

        collision_response.additional_properties = d
        return collision_response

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
