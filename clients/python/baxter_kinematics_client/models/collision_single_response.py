from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.both_arms_name import BothArmsName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.closest_out import ClosestOut
    from ..models.contact_out import ContactOut
    from ..models.pair_out import PairOut
    from ..models.units import Units


T = TypeVar("T", bound="CollisionSingleResponse")


@_attrs_define
class CollisionSingleResponse:
    """One problem

    Attributes:
        arm (BothArmsName): The `arm` a both-arm answer echoes: always `both` (its own type, so that the OpenAPI
            document
            tells a both-arm answer from a one-arm one).
        units (Units): Units used in a response.
        checked_pairs (int): Link pairs and obstacle pairs checked.
        in_collision (bool): Whether any checked pair is in contact.
        colliding (list[ContactOut]): Every pair in contact.
        min_distance (float | None | Unset): With `distances`: the minimum signed distance \\[m\\] (negative: a
            penetration depth).
        closest (ClosestOut | None | Unset):
        pairs (list[PairOut] | None | Unset): With `distances`: every pair closer than `distance_threshold`.
    """

    arm: BothArmsName
    units: Units
    checked_pairs: int
    in_collision: bool
    colliding: list[ContactOut]
    min_distance: float | None | Unset = UNSET
    closest: ClosestOut | None | Unset = UNSET
    pairs: list[PairOut] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.closest_out import ClosestOut  # noqa: PLC0415

        arm = self.arm.value

        units = self.units.to_dict()

        checked_pairs = self.checked_pairs

        in_collision = self.in_collision

        colliding = []
        for colliding_item_data in self.colliding:
            colliding_item = colliding_item_data.to_dict()
            colliding.append(colliding_item)

        min_distance: float | None | Unset
        if isinstance(self.min_distance, Unset):
            min_distance = UNSET
        else:
            min_distance = self.min_distance

        closest: dict[str, Any] | None | Unset
        if isinstance(self.closest, Unset):
            closest = UNSET
        elif isinstance(self.closest, ClosestOut):
            closest = self.closest.to_dict()
        else:
            closest = self.closest

        pairs: list[dict[str, Any]] | None | Unset
        if isinstance(self.pairs, Unset):
            pairs = UNSET
        elif isinstance(self.pairs, list):
            pairs = []
            for pairs_type_0_item_data in self.pairs:
                pairs_type_0_item = pairs_type_0_item_data.to_dict()
                pairs.append(pairs_type_0_item)

        else:
            pairs = self.pairs

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm": arm,
                "units": units,
                "checked_pairs": checked_pairs,
                "in_collision": in_collision,
                "colliding": colliding,
            }
        )
        if min_distance is not UNSET:
            field_dict["min_distance"] = min_distance
        if closest is not UNSET:
            field_dict["closest"] = closest
        if pairs is not UNSET:
            field_dict["pairs"] = pairs

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.closest_out import ClosestOut  # noqa: PLC0415
        from ..models.contact_out import ContactOut  # noqa: PLC0415
        from ..models.pair_out import PairOut  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = BothArmsName(d.pop("arm"))

        units = Units.from_dict(d.pop("units"))

        checked_pairs = d.pop("checked_pairs")

        in_collision = d.pop("in_collision")

        colliding = []
        _colliding = d.pop("colliding")
        for colliding_item_data in _colliding:
            colliding_item = ContactOut.from_dict(colliding_item_data)

            colliding.append(colliding_item)

        def _parse_min_distance(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        min_distance = _parse_min_distance(d.pop("min_distance", UNSET))

        def _parse_closest(data: object) -> ClosestOut | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                closest_type_0 = ClosestOut.from_dict(data)

                return closest_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ClosestOut | None | Unset, data)

        closest = _parse_closest(d.pop("closest", UNSET))

        def _parse_pairs(data: object) -> list[PairOut] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                pairs_type_0 = []
                _pairs_type_0 = data
                for pairs_type_0_item_data in _pairs_type_0:
                    pairs_type_0_item = PairOut.from_dict(pairs_type_0_item_data)

                    pairs_type_0.append(pairs_type_0_item)

                return pairs_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[PairOut] | None | Unset, data)

        pairs = _parse_pairs(d.pop("pairs", UNSET))

        collision_single_response = cls(
            arm=arm,
            units=units,
            checked_pairs=checked_pairs,
            in_collision=in_collision,
            colliding=colliding,
            min_distance=min_distance,
            closest=closest,
            pairs=pairs,
        )

        collision_single_response.additional_properties = d
        return collision_single_response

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
