from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.both_arms_name import BothArmsName

if TYPE_CHECKING:
    from ..models.collision_result import CollisionResult
    from ..models.units import Units


T = TypeVar("T", bound="CollisionBatchResponse")


@_attrs_define
class CollisionBatchResponse:
    """A batch

    Attributes:
        arm (BothArmsName): The `arm` a both-arm answer echoes: always `both` (its own type, so that the OpenAPI
            document
            tells a both-arm answer from a one-arm one).
        units (Units): Units used in a response.
        checked_pairs (int): Link pairs and obstacle pairs checked.
        results (list[CollisionResult]): One result per problem, in order
    """

    arm: BothArmsName
    units: Units
    checked_pairs: int
    results: list[CollisionResult]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        arm = self.arm.value

        units = self.units.to_dict()

        checked_pairs = self.checked_pairs

        results = []
        for results_item_data in self.results:
            results_item = results_item_data.to_dict()
            results.append(results_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm": arm,
                "units": units,
                "checked_pairs": checked_pairs,
                "results": results,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.collision_result import CollisionResult  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = BothArmsName(d.pop("arm"))

        units = Units.from_dict(d.pop("units"))

        checked_pairs = d.pop("checked_pairs")

        results = []
        _results = d.pop("results")
        for results_item_data in _results:
            results_item = CollisionResult.from_dict(results_item_data)

            results.append(results_item)

        collision_batch_response = cls(
            arm=arm,
            units=units,
            checked_pairs=checked_pairs,
            results=results,
        )

        collision_batch_response.additional_properties = d
        return collision_batch_response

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
