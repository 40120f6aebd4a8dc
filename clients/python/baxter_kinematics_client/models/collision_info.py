from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.collision_link_info import CollisionLinkInfo
    from ..models.disabled_pair import DisabledPair


T = TypeVar("T", bound="CollisionInfo")


@_attrs_define
class CollisionInfo:
    """The collision model of the whole robot.

    Attributes:
        source (str): `embedded` or the files it was read from.
        links (list[CollisionLinkInfo]): Every link with collision geometry, in URDF order.
        checked_pairs (int): Number of link pairs checked.
        disabled_pairs (list[DisabledPair]): The pairs never checked (SRDF `disable_collisions`, and pairs that cannot
            move
            relative to each other).
    """

    source: str
    links: list[CollisionLinkInfo]
    checked_pairs: int
    disabled_pairs: list[DisabledPair]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        source = self.source

        links = []
        for links_item_data in self.links:
            links_item = links_item_data.to_dict()
            links.append(links_item)

        checked_pairs = self.checked_pairs

        disabled_pairs = []
        for disabled_pairs_item_data in self.disabled_pairs:
            disabled_pairs_item = disabled_pairs_item_data.to_dict()
            disabled_pairs.append(disabled_pairs_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "source": source,
                "links": links,
                "checked_pairs": checked_pairs,
                "disabled_pairs": disabled_pairs,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.collision_link_info import CollisionLinkInfo  # noqa: PLC0415
        from ..models.disabled_pair import DisabledPair  # noqa: PLC0415

        d = dict(src_dict)
        source = d.pop("source")

        links = []
        _links = d.pop("links")
        for links_item_data in _links:
            links_item = CollisionLinkInfo.from_dict(links_item_data)

            links.append(links_item)

        checked_pairs = d.pop("checked_pairs")

        disabled_pairs = []
        _disabled_pairs = d.pop("disabled_pairs")
        for disabled_pairs_item_data in _disabled_pairs:
            disabled_pairs_item = DisabledPair.from_dict(disabled_pairs_item_data)

            disabled_pairs.append(disabled_pairs_item)

        collision_info = cls(
            source=source,
            links=links,
            checked_pairs=checked_pairs,
            disabled_pairs=disabled_pairs,
        )

        collision_info.additional_properties = d
        return collision_info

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
