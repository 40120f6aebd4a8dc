from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.link_pose import LinkPose
    from ..models.pose_out import PoseOut


T = TypeVar("T", bound="FkResult")


@_attrs_define
class FkResult:
    """The forward kinematics of one configuration.

    Attributes:
        pose (PoseOut): A pose in a response, in every common form.
        links (list[LinkPose] | None | Unset): With `links: true`: every joint frame, then `hand` (and `tool`).
    """

    pose: PoseOut
    links: list[LinkPose] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        pose = self.pose.to_dict()

        links: list[dict[str, Any]] | None | Unset
        if isinstance(self.links, Unset):
            links = UNSET
        elif isinstance(self.links, list):
            links = []
            for links_type_0_item_data in self.links:
                links_type_0_item = links_type_0_item_data.to_dict()
                links.append(links_type_0_item)

        else:
            links = self.links

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "pose": pose,
            }
        )
        if links is not UNSET:
            field_dict["links"] = links

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.link_pose import LinkPose  # noqa: PLC0415
        from ..models.pose_out import PoseOut  # noqa: PLC0415

        d = dict(src_dict)
        pose = PoseOut.from_dict(d.pop("pose"))

        def _parse_links(data: object) -> list[LinkPose] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                links_type_0 = []
                _links_type_0 = data
                for links_type_0_item_data in _links_type_0:
                    links_type_0_item = LinkPose.from_dict(links_type_0_item_data)

                    links_type_0.append(links_type_0_item)

                return links_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[LinkPose] | None | Unset, data)

        links = _parse_links(d.pop("links", UNSET))

        fk_result = cls(
            pose=pose,
            links=links,
        )

        fk_result.additional_properties = d
        return fk_result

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
