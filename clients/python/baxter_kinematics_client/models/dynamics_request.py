from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.angle_unit import AngleUnit
from ..models.dynamics_model_name import DynamicsModelName
from ..models.dynamics_request_arm import DynamicsRequestArm
from ..models.frame_name import FrameName
from ..models.include_term import IncludeTerm
from ..models.mass_placement_name import MassPlacementName
from ..models.model_name import ModelName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.dynamics_item import DynamicsItem
    from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1
    from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2
    from ..models.model_patch import ModelPatch
    from ..models.payload_in import PayloadIn
    from ..models.pose_in import PoseIn
    from ..models.pose_per_arm import PosePerArm


T = TypeVar("T", bound="DynamicsRequest")


@_attrs_define
class DynamicsRequest:
    """A dynamics request. Inverse: `joints`, `joint_velocities`, `joint_accelerations` →
    `torques`. Forward: `joints`, `joint_velocities`, `torques` → `joint_accelerations`. With
    neither accelerations nor torques, only the `include`d quantities are returned.

        Example:
            {'arm': 'left', 'include': ['gravity_torques', 'mass_matrix'], 'joint_accelerations': [0.0, 0.5, 0.0, 0.0, 0.0,
                0.0, 0.0], 'joint_velocities': [0.1, 0.0, 0.0, 0.2, 0.0, 0.0, 0.0], 'joints': {'e0': 0.0, 'e1': 0.75, 's0': 0.0,
                's1': -0.55, 'w0': 0.0, 'w1': 1.26, 'w2': 0.0}}

        Attributes:
            arm (DynamicsRequestArm | Unset): This endpoint computes one arm: `left` (default) or `right`.
            frame (FrameName | Unset): The frame poses are expressed in.
            model (ModelName | Unset): The kinematic model.
            angle_unit (AngleUnit | Unset): The unit of every angle in a request and its response.
            check_limits (bool | Unset): Reject joint values outside the URDF limits (default true).
            tool (PoseIn | PosePerArm | Unset): A pose input, or (with `"arm": "both"`) one per arm: a tool, an IK target.
            calibration (ModelPatch | Unset): A calibrated arm as a request sends it back in `calibration` (`/fk`, `/ik`,
                `/jacobian`,
                `/velocity`, `/dynamics`, `/trajectory`): the arm's whole kinematic geometry, in m and rad
                whatever the request's `angle_unit`.
            dynamics_model (DynamicsModelName | Unset): The dynamic model.
            mass_placement (MassPlacementName | None | Unset):
            gravity (list[float] | None | Unset): Gravitational acceleration `[gx, gy, gz]` \\[m/s²\\] in `frame` (default
                `[0, 0, -9.81]`).
            payload (None | PayloadIn | Unset):
            include (list[IncludeTerm] | Unset): Extra quantities to return.
            joints (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
            joint_velocities (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
            joint_accelerations (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
            torques (JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset):
            configurations (list[DynamicsItem] | None | Unset): A batch: each item has its own `joints`, `joint_velocities`
                and `joint_accelerations` or
                `torques`; the response has `results` in the same order.
    """

    arm: DynamicsRequestArm | Unset = UNSET
    frame: FrameName | Unset = UNSET
    model: ModelName | Unset = UNSET
    angle_unit: AngleUnit | Unset = UNSET
    check_limits: bool | Unset = UNSET
    tool: PoseIn | PosePerArm | Unset = UNSET
    calibration: ModelPatch | Unset = UNSET
    dynamics_model: DynamicsModelName | Unset = UNSET
    mass_placement: MassPlacementName | None | Unset = UNSET
    gravity: list[float] | None | Unset = UNSET
    payload: None | PayloadIn | Unset = UNSET
    include: list[IncludeTerm] | Unset = UNSET
    joints: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    joint_velocities: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    joint_accelerations: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    torques: JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset = UNSET
    configurations: list[DynamicsItem] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.payload_in import PayloadIn  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415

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

        dynamics_model: str | Unset = UNSET
        if not isinstance(self.dynamics_model, Unset):
            dynamics_model = self.dynamics_model.value

        mass_placement: None | str | Unset
        if isinstance(self.mass_placement, Unset):
            mass_placement = UNSET
        elif isinstance(self.mass_placement, MassPlacementName):
            mass_placement = self.mass_placement.value
        else:
            mass_placement = self.mass_placement

        gravity: list[float] | None | Unset
        if isinstance(self.gravity, Unset):
            gravity = UNSET
        elif isinstance(self.gravity, list):
            gravity = self.gravity

        else:
            gravity = self.gravity

        payload: dict[str, Any] | None | Unset
        if isinstance(self.payload, Unset):
            payload = UNSET
        elif isinstance(self.payload, PayloadIn):
            payload = self.payload.to_dict()
        else:
            payload = self.payload

        include: list[str] | Unset = UNSET
        if not isinstance(self.include, Unset):
            include = []
            for include_item_data in self.include:
                include_item = include_item_data.value
                include.append(include_item)

        joints: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.joints, Unset):
            joints = UNSET
        elif isinstance(self.joints, list):
            joints = self.joints

        elif isinstance(self.joints, JointVectorSchemaType1):
            joints = self.joints.to_dict()
        elif isinstance(self.joints, JointVectorSchemaType2):
            joints = self.joints.to_dict()
        else:
            joints = self.joints

        joint_velocities: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.joint_velocities, Unset):
            joint_velocities = UNSET
        elif isinstance(self.joint_velocities, list):
            joint_velocities = self.joint_velocities

        elif isinstance(self.joint_velocities, JointVectorSchemaType1):
            joint_velocities = self.joint_velocities.to_dict()
        elif isinstance(self.joint_velocities, JointVectorSchemaType2):
            joint_velocities = self.joint_velocities.to_dict()
        else:
            joint_velocities = self.joint_velocities

        joint_accelerations: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.joint_accelerations, Unset):
            joint_accelerations = UNSET
        elif isinstance(self.joint_accelerations, list):
            joint_accelerations = self.joint_accelerations

        elif isinstance(self.joint_accelerations, JointVectorSchemaType1):
            joint_accelerations = self.joint_accelerations.to_dict()
        elif isinstance(self.joint_accelerations, JointVectorSchemaType2):
            joint_accelerations = self.joint_accelerations.to_dict()
        else:
            joint_accelerations = self.joint_accelerations

        torques: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.torques, Unset):
            torques = UNSET
        elif isinstance(self.torques, list):
            torques = self.torques

        elif isinstance(self.torques, JointVectorSchemaType1):
            torques = self.torques.to_dict()
        elif isinstance(self.torques, JointVectorSchemaType2):
            torques = self.torques.to_dict()
        else:
            torques = self.torques

        configurations: list[dict[str, Any]] | None | Unset
        if isinstance(self.configurations, Unset):
            configurations = UNSET
        elif isinstance(self.configurations, list):
            configurations = []
            for configurations_type_0_item_data in self.configurations:
                configurations_type_0_item = configurations_type_0_item_data.to_dict()
                configurations.append(configurations_type_0_item)

        else:
            configurations = self.configurations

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
        if dynamics_model is not UNSET:
            field_dict["dynamics_model"] = dynamics_model
        if mass_placement is not UNSET:
            field_dict["mass_placement"] = mass_placement
        if gravity is not UNSET:
            field_dict["gravity"] = gravity
        if payload is not UNSET:
            field_dict["payload"] = payload
        if include is not UNSET:
            field_dict["include"] = include
        if joints is not UNSET:
            field_dict["joints"] = joints
        if joint_velocities is not UNSET:
            field_dict["joint_velocities"] = joint_velocities
        if joint_accelerations is not UNSET:
            field_dict["joint_accelerations"] = joint_accelerations
        if torques is not UNSET:
            field_dict["torques"] = torques
        if configurations is not UNSET:
            field_dict["configurations"] = configurations

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.dynamics_item import DynamicsItem  # noqa: PLC0415
        from ..models.joint_vector_schema_type_1 import JointVectorSchemaType1  # noqa: PLC0415
        from ..models.joint_vector_schema_type_2 import JointVectorSchemaType2  # noqa: PLC0415
        from ..models.model_patch import ModelPatch  # noqa: PLC0415
        from ..models.payload_in import PayloadIn  # noqa: PLC0415
        from ..models.pose_in import PoseIn  # noqa: PLC0415
        from ..models.pose_per_arm import PosePerArm  # noqa: PLC0415

        d = dict(src_dict)
        _arm = d.pop("arm", UNSET)
        arm: DynamicsRequestArm | Unset
        if isinstance(_arm, Unset):
            arm = UNSET
        else:
            arm = DynamicsRequestArm(_arm)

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

        _dynamics_model = d.pop("dynamics_model", UNSET)
        dynamics_model: DynamicsModelName | Unset
        if isinstance(_dynamics_model, Unset):
            dynamics_model = UNSET
        else:
            dynamics_model = DynamicsModelName(_dynamics_model)

        def _parse_mass_placement(data: object) -> MassPlacementName | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                mass_placement_type_0 = MassPlacementName(data)

                return mass_placement_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(MassPlacementName | None | Unset, data)

        mass_placement = _parse_mass_placement(d.pop("mass_placement", UNSET))

        def _parse_gravity(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                gravity_type_0 = cast(list[float], data)

                return gravity_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        gravity = _parse_gravity(d.pop("gravity", UNSET))

        def _parse_payload(data: object) -> None | PayloadIn | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                payload_type_0 = PayloadIn.from_dict(data)

                return payload_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PayloadIn | Unset, data)

        payload = _parse_payload(d.pop("payload", UNSET))

        _include = d.pop("include", UNSET)
        include: list[IncludeTerm] | Unset = UNSET
        if _include is not UNSET:
            include = []
            for include_item_data in _include:
                include_item = IncludeTerm(include_item_data)

                include.append(include_item)

        def _parse_joints(data: object) -> JointVectorSchemaType1 | JointVectorSchemaType2 | list[float] | None | Unset:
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

        joints = _parse_joints(d.pop("joints", UNSET))

        def _parse_joint_velocities(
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

        joint_velocities = _parse_joint_velocities(d.pop("joint_velocities", UNSET))

        def _parse_joint_accelerations(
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

        joint_accelerations = _parse_joint_accelerations(d.pop("joint_accelerations", UNSET))

        def _parse_torques(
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

        torques = _parse_torques(d.pop("torques", UNSET))

        def _parse_configurations(data: object) -> list[DynamicsItem] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                configurations_type_0 = []
                _configurations_type_0 = data
                for configurations_type_0_item_data in _configurations_type_0:
                    configurations_type_0_item = DynamicsItem.from_dict(configurations_type_0_item_data)

                    configurations_type_0.append(configurations_type_0_item)

                return configurations_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[DynamicsItem] | None | Unset, data)

        configurations = _parse_configurations(d.pop("configurations", UNSET))

        dynamics_request = cls(
            arm=arm,
            frame=frame,
            model=model,
            angle_unit=angle_unit,
            check_limits=check_limits,
            tool=tool,
            calibration=calibration,
            dynamics_model=dynamics_model,
            mass_placement=mass_placement,
            gravity=gravity,
            payload=payload,
            include=include,
            joints=joints,
            joint_velocities=joint_velocities,
            joint_accelerations=joint_accelerations,
            torques=torques,
            configurations=configurations,
        )

        dynamics_request.additional_properties = d
        return dynamics_request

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
