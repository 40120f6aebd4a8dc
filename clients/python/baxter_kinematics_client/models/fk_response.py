from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.arm_name import ArmName
from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.fk_result import FkResult
    from ..models.link_pose import LinkPose
    from ..models.pose_out import PoseOut
    from ..models.units import Units


T = TypeVar("T", bound="FkResponse")


@_attrs_define
class FkResponse:
    """The answer to a forward kinematics request.

    Attributes:
        arm (ArmName): Which arm.
        frame (FrameName): The frame poses are expressed in.
        model (ModelName): The kinematic model.
        units (Units): Units used in a response.
        pose (None | PoseOut | Unset):
        links (list[LinkPose] | None | Unset): Single request with `links: true`: every frame.
        results (list[FkResult] | None | Unset): Batch request: one result per configuration, in order.
    """

    arm: ArmName
    frame: FrameName
    model: ModelName
    units: Units
    pose: None | PoseOut | Unset = UNSET
    links: list[LinkPose] | None | Unset = UNSET
    results: list[FkResult] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.pose_out import PoseOut  # noqa: PLC0415

        arm = self.arm.value

        frame = self.frame.value

        model = self.model.value

        units = self.units.to_dict()

        pose: dict[str, Any] | None | Unset
        if isinstance(self.pose, Unset):
            pose = UNSET
        elif isinstance(self.pose, PoseOut):
            pose = self.pose.to_dict()
        else:
            pose = self.pose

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
                "frame": frame,
                "model": model,
                "units": units,
            }
        )
        if pose is not UNSET:
            field_dict["pose"] = pose
        if links is not UNSET:
            field_dict["links"] = links
        if results is not UNSET:
            field_dict["results"] = results

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.fk_result import FkResult  # noqa: PLC0415
        from ..models.link_pose import LinkPose  # noqa: PLC0415
        from ..models.pose_out import PoseOut  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = ArmName(d.pop("arm"))

        frame = FrameName(d.pop("frame"))

        model = ModelName(d.pop("model"))

        units = Units.from_dict(d.pop("units"))

        def _parse_pose(data: object) -> None | PoseOut | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                pose_type_0 = PoseOut.from_dict(data)

                return pose_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PoseOut | Unset, data)

        pose = _parse_pose(d.pop("pose", UNSET))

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

        def _parse_results(data: object) -> list[FkResult] | None | Unset:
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
                    results_type_0_item = FkResult.from_dict(results_type_0_item_data)

                    results_type_0.append(results_type_0_item)

                return results_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[FkResult] | None | Unset, data)

        results = _parse_results(d.pop("results", UNSET))

        fk_response = cls(
            arm=arm,
            frame=frame,
            model=model,
            units=units,
            pose=pose,
            links=links,
            results=results,
        )

        fk_response.additional_properties = d
        return fk_response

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
