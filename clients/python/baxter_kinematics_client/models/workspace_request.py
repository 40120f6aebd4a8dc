from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.angle_unit import AngleUnit
from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..models.output_format import OutputFormat
from ..models.workspace_request_arm import WorkspaceRequestArm
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2
    from ..models.model_patch import ModelPatch
    from ..models.object_input import ObjectInput
    from ..models.pose_in import PoseIn
    from ..models.pose_per_arm import PosePerArm
    from ..models.position import Position
    from ..models.slice_in import SliceIn
    from ..models.workspace_request_fixed_type_0 import WorkspaceRequestFixedType0
    from ..models.workspace_request_ranges_type_0 import WorkspaceRequestRangesType0


T = TypeVar("T", bound="WorkspaceRequest")


@_attrs_define
class WorkspaceRequest:
    """A workspace request. Every option has a default; `{}` samples the left arm's whole joint box.

    Example:
        {'arm': 'left', 'fixed': {'e0': 0.0}, 'query': [{'x': 0.7, 'y': 0.3, 'z': 0.2}], 'samples': 1000000, 'seed': 1}

    Attributes:
        arm (WorkspaceRequestArm | Unset): This endpoint computes one arm: `left` (default) or `right`.
        frame (FrameName | Unset): The frame poses are expressed in.
        model (ModelName | Unset): The kinematic model.
        angle_unit (AngleUnit | Unset): The unit of every angle in a request and its response.
        check_limits (bool | Unset): Reject joint values outside the URDF limits (default true).
        tool (PoseIn | PosePerArm | Unset): A pose input, or (with `"arm": "both"`) one per arm: a tool, an IK target.
        calibration (ModelPatch | Unset): A calibrated arm as a request sends it back in `calibration` (`/fk`, `/ik`,
            `/jacobian`,
            `/velocity`, `/dynamics`, `/trajectory`): the arm's whole kinematic geometry, in m and rad
            whatever the request's `angle_unit`.
        head_pan (float | None | Unset): The head's pan angle (angle unit; default 0).
        obstacles (list[ObjectInput] | Unset): Obstacles fixed in the base frame (at most 64), checked against the
            moving links and
            attached objects.
        attached (list[ObjectInput] | Unset): Objects held in a hand (at most 8), checked against everything but their
            own gripper.
        padding (float | None | Unset): Growth of every robot shape \\[m\\] (default 0, at most 10).
        samples (int | None | Unset): Joint vectors to draw, 1 … 10,000,000 (default 100,000). Example: 1000000.
        seed (int | None | Unset): Seed of the random streams, 0 … 2⁶⁴−1 (default 0): the same request gives the same
            answer, whatever the number of threads. Example: 1.
        ranges (None | Unset | WorkspaceRequestRangesType0): Sampling sub-ranges `{"e1": [lower, upper]}` by joint name;
            joints not named span their
            whole limits. Example: {'s0': [-0.5, 0.5]}.
        fixed (None | Unset | WorkspaceRequestFixedType0): Joints held at a value `{"e0": 0.0}` (or an array of 7).
        resolution (float | None | Unset): Voxel edge of the occupancy grid, 0.01 … 1 m (default 0.05). Example: 0.05.
        max_points (int | None | Unset): Return up to this many occupied voxel centres, spread evenly over the occupied
            voxels
            (0 … 100,000; default 0: none).
        slices (list[SliceIn] | None | Unset): Occupancy slices wanted (at most 16).
        query (list[Position] | None | Unset): Points \\[m\\] to test: each is reachable when its voxel was hit (at most
            100,000).
        format_ (None | OutputFormat | Unset):
        width (int | None | Unset): Figure width, 400 … 4000 px (default 1500 for SVG, 3000 for PNG).
        height (int | None | Unset): Figure height, 200 … 3000 px (default 600 for SVG, 1200 for PNG; with
            `collision_free`, 1050
            and 2100).
        timeout_ms (int | None | Unset): Time budget, 1 … 30,000 ms (default 10,000); sampling stops when it runs out
            and the
            answer says so (`"status": "timeout"`).
        collision_free (bool | Unset): Keep only the samples free of collision (default false): the whole robot, this
            arm at
            the sample, the other arm at `other_arm`, the head at `head_pan`, with `obstacles`,
            `attached` and `padding` as in `POST /collision`. The answer's `rejected_samples` counts
            the others; every number and the figure are of the kept samples only.
        other_arm (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
    """

    arm: WorkspaceRequestArm | Unset = UNSET
    frame: FrameName | Unset = UNSET
    model: ModelName | Unset = UNSET
    angle_unit: AngleUnit | Unset = UNSET
    check_limits: bool | Unset = UNSET
    tool: PoseIn | PosePerArm | Unset = UNSET
    calibration: ModelPatch | Unset = UNSET
    head_pan: float | None | Unset = UNSET
    obstacles: list[ObjectInput] | Unset = UNSET
    attached: list[ObjectInput] | Unset = UNSET
    padding: float | None | Unset = UNSET
    samples: int | None | Unset = UNSET
    seed: int | None | Unset = UNSET
    ranges: None | Unset | WorkspaceRequestRangesType0 = UNSET
    fixed: None | Unset | WorkspaceRequestFixedType0 = UNSET
    resolution: float | None | Unset = UNSET
    max_points: int | None | Unset = UNSET
    slices: list[SliceIn] | None | Unset = UNSET
    query: list[Position] | None | Unset = UNSET
    format_: None | OutputFormat | Unset = UNSET
    width: int | None | Unset = UNSET
    height: int | None | Unset = UNSET
    timeout_ms: int | None | Unset = UNSET
    collision_free: bool | Unset = UNSET
    other_arm: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.workspace_request_fixed_type_0 import WorkspaceRequestFixedType0  # noqa: PLC0415
        from ..models.workspace_request_ranges_type_0 import WorkspaceRequestRangesType0  # noqa: PLC0415

        arm: str | Unset = UNSET
        if not isinstance(self.arm, Unset):
            arm = self.arm.value

        frame: str | Unset = UNSET
        if not isinstance(self.frame, Unset):
            frame = self.frame.value

        model: str | Unset = UNSET
        if not isinstance(self.model, Unset):
            model = self.model.value

        angle_unit: str | Unset = UNSET
        if not isinstance(self.angle_unit, Unset):
            angle_unit = self.angle_unit.value

        check_limits = self.check_limits

        tool: dict[str, Any] | Unset
        if isinstance(self.tool, Unset):
            tool = UNSET
        elif isinstance(self.tool, PoseIn):
            tool = self.tool.to_dict()
        else:
            tool = self.tool.to_dict()

        calibration: dict[str, Any] | Unset = UNSET
        if not isinstance(self.calibration, Unset):
            calibration = self.calibration.to_dict()

        head_pan: float | None | Unset
        if isinstance(self.head_pan, Unset):
            head_pan = UNSET
        else:
            head_pan = self.head_pan

        obstacles: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.obstacles, Unset):
            obstacles = []
            for obstacles_item_data in self.obstacles:
                obstacles_item = obstacles_item_data.to_dict()
                obstacles.append(obstacles_item)

        attached: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.attached, Unset):
            attached = []
            for attached_item_data in self.attached:
                attached_item = attached_item_data.to_dict()
                attached.append(attached_item)

        padding: float | None | Unset
        if isinstance(self.padding, Unset):
            padding = UNSET
        else:
            padding = self.padding

        samples: int | None | Unset
        if isinstance(self.samples, Unset):
            samples = UNSET
        else:
            samples = self.samples

        seed: int | None | Unset
        if isinstance(self.seed, Unset):
            seed = UNSET
        else:
            seed = self.seed

        ranges: dict[str, Any] | None | Unset
        if isinstance(self.ranges, Unset):
            ranges = UNSET
        elif isinstance(self.ranges, WorkspaceRequestRangesType0):
            ranges = self.ranges.to_dict()
        else:
            ranges = self.ranges

        fixed: dict[str, Any] | None | Unset
        if isinstance(self.fixed, Unset):
            fixed = UNSET
        elif isinstance(self.fixed, WorkspaceRequestFixedType0):
            fixed = self.fixed.to_dict()
        else:
            fixed = self.fixed

        resolution: float | None | Unset
        if isinstance(self.resolution, Unset):
            resolution = UNSET
        else:
            resolution = self.resolution

        max_points: int | None | Unset
        if isinstance(self.max_points, Unset):
            max_points = UNSET
        else:
            max_points = self.max_points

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

        format_: None | str | Unset
        if isinstance(self.format_, Unset):
            format_ = UNSET
        elif isinstance(self.format_, OutputFormat):
            format_ = self.format_.value
        else:
            format_ = self.format_

        width: int | None | Unset
        if isinstance(self.width, Unset):
            width = UNSET
        else:
            width = self.width

        height: int | None | Unset
        if isinstance(self.height, Unset):
            height = UNSET
        else:
            height = self.height

        timeout_ms: int | None | Unset
        if isinstance(self.timeout_ms, Unset):
            timeout_ms = UNSET
        else:
            timeout_ms = self.timeout_ms

        collision_free = self.collision_free

        other_arm: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.other_arm, Unset):
            other_arm = UNSET
        elif isinstance(self.other_arm, list):
            other_arm = self.other_arm

        elif isinstance(self.other_arm, JointVectorSchemaType1):
            other_arm = self.other_arm.to_dict()
        elif isinstance(self.other_arm, JointVectorSchemaType2):
            other_arm = self.other_arm.to_dict()
        else:
            other_arm = self.other_arm

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({})
        if arm is not UNSET:
            field_dict["arm"] = arm
        if frame is not UNSET:
            field_dict["frame"] = frame
        if model is not UNSET:
            field_dict["model"] = model
        if angle_unit is not UNSET:
            field_dict["angle_unit"] = angle_unit
        if check_limits is not UNSET:
            field_dict["check_limits"] = check_limits
        if tool is not UNSET:
            field_dict["tool"] = tool
        if calibration is not UNSET:
            field_dict["calibration"] = calibration
        if head_pan is not UNSET:
            field_dict["head_pan"] = head_pan
        if obstacles is not UNSET:
            field_dict["obstacles"] = obstacles
        if attached is not UNSET:
            field_dict["attached"] = attached
        if padding is not UNSET:
            field_dict["padding"] = padding
        if samples is not UNSET:
            field_dict["samples"] = samples
        if seed is not UNSET:
            field_dict["seed"] = seed
        if ranges is not UNSET:
            field_dict["ranges"] = ranges
        if fixed is not UNSET:
            field_dict["fixed"] = fixed
        if resolution is not UNSET:
            field_dict["resolution"] = resolution
        if max_points is not UNSET:
            field_dict["max_points"] = max_points
        if slices is not UNSET:
            field_dict["slices"] = slices
        if query is not UNSET:
            field_dict["query"] = query
        if format_ is not UNSET:
            field_dict["format"] = format_
        if width is not UNSET:
            field_dict["width"] = width
        if height is not UNSET:
            field_dict["height"] = height
        if timeout_ms is not UNSET:
            field_dict["timeout_ms"] = timeout_ms
        if collision_free is not UNSET:
            field_dict["collision_free"] = collision_free
        if other_arm is not UNSET:
            field_dict["other_arm"] = other_arm

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.model_patch import ModelPatch  # noqa: PLC0415
        from ..models.object_input import ObjectInput  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.pose_per_arm import PosePerArm  # noqa: PLC0415
        from ..models.position import Position  # noqa: PLC0415
        from ..models.slice_in import SliceIn  # noqa: PLC0415
        from ..models.workspace_request_fixed_type_0 import WorkspaceRequestFixedType0  # noqa: PLC0415
        from ..models.workspace_request_ranges_type_0 import WorkspaceRequestRangesType0  # noqa: PLC0415

        d = dict(src_dict)
        _arm = d.pop("arm", UNSET)
        arm: WorkspaceRequestArm | Unset
        if isinstance(_arm, Unset):
            arm = UNSET
        else:
            arm = WorkspaceRequestArm(_arm)

        _frame = d.pop("frame", UNSET)
        frame: FrameName | Unset
        if isinstance(_frame, Unset):
            frame = UNSET
        else:
            frame = FrameName(_frame)

        _model = d.pop("model", UNSET)
        model: ModelName | Unset
        if isinstance(_model, Unset):
            model = UNSET
        else:
            model = ModelName(_model)

        _angle_unit = d.pop("angle_unit", UNSET)
        angle_unit: AngleUnit | Unset
        if isinstance(_angle_unit, Unset):
            angle_unit = UNSET
        else:
            angle_unit = AngleUnit(_angle_unit)

        check_limits = d.pop("check_limits", UNSET)

        def _parse_tool(data: object) -> PoseIn | PosePerArm | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_pose_or_per_arm_type_0 = PoseIn.from_dict(data)

                return componentsschemas_pose_or_per_arm_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_pose_or_per_arm_type_1 = PosePerArm.from_dict(data)

            return componentsschemas_pose_or_per_arm_type_1

        tool = _parse_tool(d.pop("tool", UNSET))

        _calibration = d.pop("calibration", UNSET)
        calibration: ModelPatch | Unset
        if isinstance(_calibration, Unset):
            calibration = UNSET
        else:
            calibration = ModelPatch.from_dict(_calibration)

        def _parse_head_pan(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        head_pan = _parse_head_pan(d.pop("head_pan", UNSET))

        _obstacles = d.pop("obstacles", UNSET)
        obstacles: list[ObjectInput] | Unset = UNSET
        if _obstacles is not UNSET:
            obstacles = []
            for obstacles_item_data in _obstacles:
                obstacles_item = ObjectInput.from_dict(obstacles_item_data)

                obstacles.append(obstacles_item)

        _attached = d.pop("attached", UNSET)
        attached: list[ObjectInput] | Unset = UNSET
        if _attached is not UNSET:
            attached = []
            for attached_item_data in _attached:
                attached_item = ObjectInput.from_dict(attached_item_data)

                attached.append(attached_item)

        def _parse_padding(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        padding = _parse_padding(d.pop("padding", UNSET))

        def _parse_samples(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        samples = _parse_samples(d.pop("samples", UNSET))

        def _parse_seed(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        seed = _parse_seed(d.pop("seed", UNSET))

        def _parse_ranges(data: object) -> None | Unset | WorkspaceRequestRangesType0:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                ranges_type_0 = WorkspaceRequestRangesType0.from_dict(data)

                return ranges_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | WorkspaceRequestRangesType0, data)

        ranges = _parse_ranges(d.pop("ranges", UNSET))

        def _parse_fixed(data: object) -> None | Unset | WorkspaceRequestFixedType0:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                fixed_type_0 = WorkspaceRequestFixedType0.from_dict(data)

                return fixed_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | WorkspaceRequestFixedType0, data)

        fixed = _parse_fixed(d.pop("fixed", UNSET))

        def _parse_resolution(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        resolution = _parse_resolution(d.pop("resolution", UNSET))

        def _parse_max_points(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        max_points = _parse_max_points(d.pop("max_points", UNSET))

        def _parse_slices(data: object) -> list[SliceIn] | None | Unset:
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
                    slices_type_0_item = SliceIn.from_dict(slices_type_0_item_data)

                    slices_type_0.append(slices_type_0_item)

                return slices_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[SliceIn] | None | Unset, data)

        slices = _parse_slices(d.pop("slices", UNSET))

        def _parse_query(data: object) -> list[Position] | None | Unset:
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
                    query_type_0_item = Position.from_dict(query_type_0_item_data)

                    query_type_0.append(query_type_0_item)

                return query_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[Position] | None | Unset, data)

        query = _parse_query(d.pop("query", UNSET))

        def _parse_format_(data: object) -> None | OutputFormat | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                format_type_0 = OutputFormat(data)

                return format_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OutputFormat | Unset, data)

        format_ = _parse_format_(d.pop("format", UNSET))

        def _parse_width(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        width = _parse_width(d.pop("width", UNSET))

        def _parse_height(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        height = _parse_height(d.pop("height", UNSET))

        def _parse_timeout_ms(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        timeout_ms = _parse_timeout_ms(d.pop("timeout_ms", UNSET))

        collision_free = d.pop("collision_free", UNSET)

        def _parse_other_arm(
            data: object,
        ) -> JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_0 = cast(list[float], data)

                return componentsschemas_joint_vector_schema_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_1 = JointVectorSchemaType1.from_dict(data)

                return componentsschemas_joint_vector_schema_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_joint_vector_schema_type_2 = JointVectorSchemaType2.from_dict(data)

                return componentsschemas_joint_vector_schema_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset, data)

        other_arm = _parse_other_arm(d.pop("other_arm", UNSET))

        workspace_request = cls(
            arm=arm,
            frame=frame,
            model=model,
            angle_unit=angle_unit,
            check_limits=check_limits,
            tool=tool,
            calibration=calibration,
            head_pan=head_pan,
            obstacles=obstacles,
            attached=attached,
            padding=padding,
            samples=samples,
            seed=seed,
            ranges=ranges,
            fixed=fixed,
            resolution=resolution,
            max_points=max_points,
            slices=slices,
            query=query,
            format_=format_,
            width=width,
            height=height,
            timeout_ms=timeout_ms,
            collision_free=collision_free,
            other_arm=other_arm,
        )

        workspace_request.additional_properties = d
        return workspace_request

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
