from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.arm_name import ArmName
from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..models.workspace_status import WorkspaceStatus
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.bounding_box import BoundingBox
    from ..models.joint_ranges import JointRanges
    from ..models.position import Position
    from ..models.query_out import QueryOut
    from ..models.reach import Reach
    from ..models.slice_out import SliceOut
    from ..models.units import Units
    from ..models.voxels import Voxels


T = TypeVar("T", bound="WorkspaceResponse")


@_attrs_define
class WorkspaceResponse:
    """The sampled workspace. Every position is in `frame`.

    Attributes:
        arm (ArmName): Which arm a request is for (`both`: see [`ArmSelection`]); answers echo it.
        frame (FrameName): The frame poses are expressed in.
        model (ModelName): The kinematic model.
        units (Units): Units used in a response.
        status (WorkspaceStatus): Whether the sampling finished.
        samples (int): Samples drawn.
        samples_requested (int): Samples asked for.
        seed (int): The seed.
        joint_ranges (JointRanges): A `[lower, upper]` range per joint, keyed by short name.
        volume (float): Occupied voxels × resolution³ \\[m³\\]. It converges from below as samples grow, to the
            volume of the voxels the workspace touches (slightly above the true volume, by about
            surface × resolution / 2).
        voxels (Voxels): The occupancy grid the volume was counted on.
        bounding_box (BoundingBox | None | Unset):
        reach (None | Reach | Unset):
        points (list[Position] | None | Unset): Up to `max_points` occupied voxel centres (with `max_points` > 0).
        slices (list[SliceOut] | None | Unset): The slices asked for, in order.
        query (list[QueryOut] | None | Unset): The query points, in order, with their answers.
        rejected_samples (int | None | Unset): With `collision_free`: samples drawn but in collision, left out of
            everything else.
    """

    arm: ArmName
    frame: FrameName
    model: ModelName
    units: Units
    status: WorkspaceStatus
    samples: int
    samples_requested: int
    seed: int
    joint_ranges: JointRanges
    volume: float
    voxels: Voxels
    bounding_box: BoundingBox | None | Unset = UNSET
    reach: None | Reach | Unset = UNSET
    points: list[Position] | None | Unset = UNSET
    slices: list[SliceOut] | None | Unset = UNSET
    query: list[QueryOut] | None | Unset = UNSET
    rejected_samples: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.bounding_box import BoundingBox  # noqa: PLC0415
        from ..models.reach import Reach  # noqa: PLC0415

        arm = self.arm.value

        frame = self.frame.value

        model = self.model.value

        units = self.units.to_dict()

        status = self.status.value

        samples = self.samples

        samples_requested = self.samples_requested

        seed = self.seed

        joint_ranges = self.joint_ranges.to_dict()

        volume = self.volume

        voxels = self.voxels.to_dict()

        bounding_box: dict[str, Any] | None | Unset
        if isinstance(self.bounding_box, Unset):
            bounding_box = UNSET
        elif isinstance(self.bounding_box, BoundingBox):
            bounding_box = self.bounding_box.to_dict()
        else:
            bounding_box = self.bounding_box

        reach: dict[str, Any] | None | Unset
        if isinstance(self.reach, Unset):
            reach = UNSET
        elif isinstance(self.reach, Reach):
            reach = self.reach.to_dict()
        else:
            reach = self.reach

        points: list[dict[str, Any]] | None | Unset
        if isinstance(self.points, Unset):
            points = UNSET
        elif isinstance(self.points, list):
            points = []
            for points_type_0_item_data in self.points:
                points_type_0_item = points_type_0_item_data.to_dict()
                points.append(points_type_0_item)

        else:
            points = self.points

        slices: list[dict[str, Any]] | None | Unset
        if isinstance(self.slices, Unset):
            slices = UNSET
        elif isinstance(self.slices, list):
            slices = []
            for slices_type_0_item_data in self.slices:
                slices_type_0_item = slices_type_0_item_data.to_dict()
                slices.append(slices_type_0_item)

        else:
            slices = self.slices

        query: list[dict[str, Any]] | None | Unset
        if isinstance(self.query, Unset):
            query = UNSET
        elif isinstance(self.query, list):
            query = []
            for query_type_0_item_data in self.query:
                query_type_0_item = query_type_0_item_data.to_dict()
                query.append(query_type_0_item)

        else:
            query = self.query

        rejected_samples: int | None | Unset
        if isinstance(self.rejected_samples, Unset):
            rejected_samples = UNSET
        else:
            rejected_samples = self.rejected_samples

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm": arm,
                "frame": frame,
                "model": model,
                "units": units,
                "status": status,
                "samples": samples,
                "samples_requested": samples_requested,
                "seed": seed,
                "joint_ranges": joint_ranges,
                "volume": volume,
                "voxels": voxels,
            }
        )
        if bounding_box is not UNSET:
            field_dict["bounding_box"] = bounding_box
        if reach is not UNSET:
            field_dict["reach"] = reach
        if points is not UNSET:
            field_dict["points"] = points
        if slices is not UNSET:
            field_dict["slices"] = slices
        if query is not UNSET:
            field_dict["query"] = query
        if rejected_samples is not UNSET:
            field_dict["rejected_samples"] = rejected_samples

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.bounding_box import BoundingBox  # noqa: PLC0415
        from ..models.joint_ranges import JointRanges  # noqa: PLC0415
        from ..models.position import Position  # noqa: PLC0415
        from ..models.query_out import QueryOut  # noqa: PLC0415
        from ..models.reach import Reach  # noqa: PLC0415
        from ..models.slice_out import SliceOut  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415
        from ..models.voxels import Voxels  # noqa: PLC0415

        d = dict(src_dict)
        arm = ArmName(d.pop("arm"))

        frame = FrameName(d.pop("frame"))

        model = ModelName(d.pop("model"))

        units = Units.from_dict(d.pop("units"))

        status = WorkspaceStatus(d.pop("status"))

        samples = d.pop("samples")

        samples_requested = d.pop("samples_requested")

        seed = d.pop("seed")

        joint_ranges = JointRanges.from_dict(d.pop("joint_ranges"))

        volume = d.pop("volume")

        voxels = Voxels.from_dict(d.pop("voxels"))

        def _parse_bounding_box(data: object) -> BoundingBox | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                bounding_box_type_0 = BoundingBox.from_dict(data)

                return bounding_box_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BoundingBox | None | Unset, data)

        bounding_box = _parse_bounding_box(d.pop("bounding_box", UNSET))

        def _parse_reach(data: object) -> None | Reach | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                reach_type_0 = Reach.from_dict(data)

                return reach_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Reach | Unset, data)

        reach = _parse_reach(d.pop("reach", UNSET))

        def _parse_points(data: object) -> list[Position] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                points_type_0 = []
                _points_type_0 = data
                for points_type_0_item_data in _points_type_0:
                    points_type_0_item = Position.from_dict(points_type_0_item_data)

                    points_type_0.append(points_type_0_item)

                return points_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[Position] | None | Unset, data)

        points = _parse_points(d.pop("points", UNSET))

        def _parse_slices(data: object) -> list[SliceOut] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                slices_type_0 = []
                _slices_type_0 = data
                for slices_type_0_item_data in _slices_type_0:
                    slices_type_0_item = SliceOut.from_dict(slices_type_0_item_data)

                    slices_type_0.append(slices_type_0_item)

                return slices_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[SliceOut] | None | Unset, data)

        slices = _parse_slices(d.pop("slices", UNSET))

        def _parse_query(data: object) -> list[QueryOut] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                query_type_0 = []
                _query_type_0 = data
                for query_type_0_item_data in _query_type_0:
                    query_type_0_item = QueryOut.from_dict(query_type_0_item_data)

                    query_type_0.append(query_type_0_item)

                return query_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[QueryOut] | None | Unset, data)

        query = _parse_query(d.pop("query", UNSET))

        def _parse_rejected_samples(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        rejected_samples = _parse_rejected_samples(d.pop("rejected_samples", UNSET))

        workspace_response = cls(
            arm=arm,
            frame=frame,
            model=model,
            units=units,
            status=status,
            samples=samples,
            samples_requested=samples_requested,
            seed=seed,
            joint_ranges=joint_ranges,
            volume=volume,
            voxels=voxels,
            bounding_box=bounding_box,
            reach=reach,
            points=points,
            slices=slices,
            query=query,
            rejected_samples=rejected_samples,
        )

        workspace_response.additional_properties = d
        return workspace_response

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
