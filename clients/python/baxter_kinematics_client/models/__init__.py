"""Contains all the data models used in inputs/outputs"""

from .angle_unit import AngleUnit
from .arm_frames import ArmFrames
from .arm_info import ArmInfo
from .arm_name import ArmName
from .arms import Arms
from .axis import Axis
from .bounding_box import BoundingBox
from .control_name import ControlName
from .damping_in import DampingIn
from .dh_row_info import DhRowInfo
from .dh_tables import DhTables
from .direction import Direction
from .dynamics_item import DynamicsItem
from .dynamics_model_name import DynamicsModelName
from .dynamics_request import DynamicsRequest
from .dynamics_response import DynamicsResponse
from .dynamics_result import DynamicsResult
from .effort_report import EffortReport
from .effort_violation import EffortViolation
from .expressed_in_name import ExpressedInName
from .field_error import FieldError
from .fk_request import FkRequest
from .fk_response import FkResponse
from .fk_result import FkResult
from .frame_name import FrameName
from .gains_in import GainsIn
from .health import Health
from .ik_closest_out import IkClosestOut
from .ik_method import IkMethod
from .ik_mode_name import IkModeName
from .ik_request import IkRequest
from .ik_request_fixed_type_0 import IkRequestFixedType0
from .ik_response import IkResponse
from .ik_result import IkResult
from .ik_solution_out import IkSolutionOut
from .ik_status_name import IkStatusName
from .include_term import IncludeTerm
from .jacobian_batch_response import JacobianBatchResponse
from .jacobian_header import JacobianHeader
from .jacobian_request import JacobianRequest
from .jacobian_result import JacobianResult
from .jacobian_single_response import JacobianSingleResponse
from .joint_info import JointInfo
from .joint_ranges import JointRanges
from .joint_vector_schema_type_1 import JointVectorSchemaType1
from .joints_out import JointsOut
from .link_mass import LinkMass
from .link_pose import LinkPose
from .mass_placement_name import MassPlacementName
from .method_name import MethodName
from .model_name import ModelName
from .null_space_in import NullSpaceIn
from .objective import Objective
from .output_format import OutputFormat
from .payload_in import PayloadIn
from .per_joint_schema_type_1_type_1 import PerJointSchemaType1Type1
from .pose_in import PoseIn
from .pose_out import PoseOut
from .position import Position
from .problem import Problem
from .profile_name import ProfileName
from .quaternion import Quaternion
from .query_out import QueryOut
from .reach import Reach
from .residual_norm import ResidualNorm
from .robot_response import RobotResponse
from .rpy import Rpy
from .simulate_request import SimulateRequest
from .simulate_response import SimulateResponse
from .singular_directions import SingularDirections
from .slice_in import SliceIn
from .slice_out import SliceOut
from .tolerance_in import ToleranceIn
from .tracking_error import TrackingError
from .trajectory_include import TrajectoryInclude
from .trajectory_request import TrajectoryRequest
from .trajectory_response import TrajectoryResponse
from .trajectory_spec_in import TrajectorySpecIn
from .twist_dto import TwistDto
from .units import Units
from .velocity_batch_response import VelocityBatchResponse
from .velocity_header import VelocityHeader
from .velocity_item import VelocityItem
from .velocity_request import VelocityRequest
from .velocity_result import VelocityResult
from .velocity_single_response import VelocitySingleResponse
from .voxels import Voxels
from .waypoint_schema_type_0_type_1 import WaypointSchemaType0Type1
from .waypoint_schema_type_1 import WaypointSchemaType1
from .workspace_request import WorkspaceRequest
from .workspace_request_fixed_type_0 import WorkspaceRequestFixedType0
from .workspace_request_ranges_type_0 import WorkspaceRequestRangesType0
from .workspace_response import WorkspaceResponse
from .workspace_status import WorkspaceStatus
from .xyz import Xyz

__all__ = (
    "AngleUnit",
    "ArmFrames",
    "ArmInfo",
    "ArmName",
    "Arms",
    "Axis",
    "BoundingBox",
    "ControlName",
    "DampingIn",
    "DhRowInfo",
    "DhTables",
    "Direction",
    "DynamicsItem",
    "DynamicsModelName",
    "DynamicsRequest",
    "DynamicsResponse",
    "DynamicsResult",
    "EffortReport",
    "EffortViolation",
    "ExpressedInName",
    "FieldError",
    "FkRequest",
    "FkResponse",
    "FkResult",
    "FrameName",
    "GainsIn",
    "Health",
    "IkClosestOut",
    "IkMethod",
    "IkModeName",
    "IkRequest",
    "IkRequestFixedType0",
    "IkResponse",
    "IkResult",
    "IkSolutionOut",
    "IkStatusName",
    "IncludeTerm",
    "JacobianBatchResponse",
    "JacobianHeader",
    "JacobianRequest",
    "JacobianResult",
    "JacobianSingleResponse",
    "JointInfo",
    "JointRanges",
    "JointsOut",
    "JointVectorSchemaType1",
    "LinkMass",
    "LinkPose",
    "MassPlacementName",
    "MethodName",
    "ModelName",
    "NullSpaceIn",
    "Objective",
    "OutputFormat",
    "PayloadIn",
    "PerJointSchemaType1Type1",
    "PoseIn",
    "PoseOut",
    "Position",
    "Problem",
    "ProfileName",
    "Quaternion",
    "QueryOut",
    "Reach",
    "ResidualNorm",
    "RobotResponse",
    "Rpy",
    "SimulateRequest",
    "SimulateResponse",
    "SingularDirections",
    "SliceIn",
    "SliceOut",
    "ToleranceIn",
    "TrackingError",
    "TrajectoryInclude",
    "TrajectoryRequest",
    "TrajectoryResponse",
    "TrajectorySpecIn",
    "TwistDto",
    "Units",
    "VelocityBatchResponse",
    "VelocityHeader",
    "VelocityItem",
    "VelocityRequest",
    "VelocityResult",
    "VelocitySingleResponse",
    "Voxels",
    "WaypointSchemaType0Type1",
    "WaypointSchemaType1",
    "WorkspaceRequest",
    "WorkspaceRequestFixedType0",
    "WorkspaceRequestRangesType0",
    "WorkspaceResponse",
    "WorkspaceStatus",
    "Xyz",
)
