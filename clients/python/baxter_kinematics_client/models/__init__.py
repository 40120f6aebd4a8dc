"""Contains all the data models used in inputs/outputs"""

from .angle_unit import AngleUnit
from .arm_frames import ArmFrames
from .arm_info import ArmInfo
from .arm_name import ArmName
from .arm_selection import ArmSelection
from .arms import Arms
from .axis import Axis
from .before_after import BeforeAfter
from .both_arms_by_arm import BothArmsByArm
from .both_arms_joint_state import BothArmsJointState
from .both_arms_name import BothArmsName
from .both_stopped_by import BothStoppedBy
from .both_stopped_by_reason import BothStoppedByReason
from .bounding_box import BoundingBox
from .branches_out import BranchesOut
from .calibrate_request import CalibrateRequest
from .calibrate_request_arm import CalibrateRequestArm
from .calibrate_response import CalibrateResponse
from .closest_out import ClosestOut
from .collision_batch_response import CollisionBatchResponse
from .collision_head import CollisionHead
from .collision_info import CollisionInfo
from .collision_link_info import CollisionLinkInfo
from .collision_out import CollisionOut
from .collision_request import CollisionRequest
from .collision_request_arm import CollisionRequestArm
from .collision_result import CollisionResult
from .collision_single_response import CollisionSingleResponse
from .common_options import CommonOptions
from .contact_out import ContactOut
from .control_name import ControlName
from .damping_in import DampingIn
from .dh_out import DhOut
from .dh_row_info import DhRowInfo
from .dh_row_out import DhRowOut
from .dh_tables import DhTables
from .direction import Direction
from .disabled_pair import DisabledPair
from .dynamics_batch_response import DynamicsBatchResponse
from .dynamics_head import DynamicsHead
from .dynamics_item import DynamicsItem
from .dynamics_model_name import DynamicsModelName
from .dynamics_request import DynamicsRequest
from .dynamics_request_arm import DynamicsRequestArm
from .dynamics_result import DynamicsResult
from .dynamics_single_response import DynamicsSingleResponse
from .effort_per_arm import EffortPerArm
from .effort_report import EffortReport
from .effort_violation import EffortViolation
from .errors_per_arm import ErrorsPerArm
from .expressed_in_name import ExpressedInName
from .field_error import FieldError
from .fk_batch_response import FkBatchResponse
from .fk_both_batch_response import FkBothBatchResponse
from .fk_both_head import FkBothHead
from .fk_both_result import FkBothResult
from .fk_both_single_response import FkBothSingleResponse
from .fk_head import FkHead
from .fk_request import FkRequest
from .fk_result import FkResult
from .fk_single_response import FkSingleResponse
from .frame_name import FrameName
from .gains_in import GainsIn
from .health import Health
from .hold_out import HoldOut
from .holdout_out import HoldoutOut
from .ik_batch_response import IkBatchResponse
from .ik_both_batch_response import IkBothBatchResponse
from .ik_both_head import IkBothHead
from .ik_both_result import IkBothResult
from .ik_both_single_response import IkBothSingleResponse
from .ik_both_solution_out import IkBothSolutionOut
from .ik_closest_out import IkClosestOut
from .ik_head import IkHead
from .ik_method import IkMethod
from .ik_mode_name import IkModeName
from .ik_request import IkRequest
from .ik_request_fixed_type_0 import IkRequestFixedType0
from .ik_result import IkResult
from .ik_service_limb import IkServiceLimb
from .ik_single_response import IkSingleResponse
from .ik_solution_out import IkSolutionOut
from .ik_status_name import IkStatusName
from .include_term import IncludeTerm
from .jacobian_batch_response import JacobianBatchResponse
from .jacobian_header import JacobianHeader
from .jacobian_request import JacobianRequest
from .jacobian_request_arm import JacobianRequestArm
from .jacobian_result import JacobianResult
from .jacobian_single_response import JacobianSingleResponse
from .joint_info import JointInfo
from .joint_ranges import JointRanges
from .joint_trajectory_out import JointTrajectoryOut
from .joint_trajectory_per_arm import JointTrajectoryPerArm
from .joint_trajectory_point_out import JointTrajectoryPointOut
from .joint_vector_schema_type_1 import JointVectorSchemaType1
from .joint_vector_schema_type_2 import JointVectorSchemaType2
from .joints_out import JointsOut
from .joints_per_arm import JointsPerArm
from .limit_stretch import LimitStretch
from .limit_stretch_kind import LimitStretchKind
from .limit_stretches_per_arm import LimitStretchesPerArm
from .link_mass import LinkMass
from .link_pose import LinkPose
from .loss_name import LossName
from .mass_placement_name import MassPlacementName
from .measurement_frame import MeasurementFrame
from .measurement_in import MeasurementIn
from .method_name import MethodName
from .model_name import ModelName
from .model_patch import ModelPatch
from .motion_collision_options import MotionCollisionOptions
from .no_solution_reason import NoSolutionReason
from .null_space_in import NullSpaceIn
from .object_input import ObjectInput
from .object_input_arm import ObjectInputArm
from .object_input_shape import ObjectInputShape
from .objective import Objective
from .on_collision import OnCollision
from .origin import Origin
from .output_format import OutputFormat
from .pair_out import PairOut
from .parameter_group import ParameterGroup
from .parameter_out import ParameterOut
from .path_kind import PathKind
from .payload_in import PayloadIn
from .payload_per_arm import PayloadPerArm
from .per_joint_schema_type_1_type_1 import PerJointSchemaType1Type1
from .per_joint_schema_type_1_type_2 import PerJointSchemaType1Type2
from .plan_batch_response import PlanBatchResponse
from .plan_request import PlanRequest
from .plan_request_goal_pose_type_0 import PlanRequestGoalPoseType0
from .plan_request_problems_type_0_item import PlanRequestProblemsType0Item
from .plan_request_relative_pose_type_0 import PlanRequestRelativePoseType0
from .plan_response import PlanResponse
from .plan_stats import PlanStats
from .plan_status import PlanStatus
from .planning_time_ms import PlanningTimeMs
from .pose_error_out import PoseErrorOut
from .pose_in import PoseIn
from .pose_out import PoseOut
from .pose_per_arm import PosePerArm
from .poses_per_arm import PosesPerArm
from .position import Position
from .problem import Problem
from .profile_name import ProfileName
from .quaternion import Quaternion
from .query_out import QueryOut
from .reach import Reach
from .residual_norm import ResidualNorm
from .residual_out import ResidualOut
from .robot_response import RobotResponse
from .robot_units import RobotUnits
from .ros_duration_out import RosDurationOut
from .ros_header import RosHeader
from .ros_joint_state import RosJointState
from .ros_point import RosPoint
from .ros_pose import RosPose
from .ros_pose_stamped import RosPoseStamped
from .ros_quaternion import RosQuaternion
from .ros_time import RosTime
from .rpy import Rpy
from .saturation_out import SaturationOut
from .shape_info import ShapeInfo
from .simulate_request import SimulateRequest
from .simulate_request_arm import SimulateRequestArm
from .simulate_response import SimulateResponse
from .singular_directions import SingularDirections
from .slice_in import SliceIn
from .slice_out import SliceOut
from .smoothing_out import SmoothingOut
from .solve_position_ik_request import SolvePositionIkRequest
from .solve_position_ik_response import SolvePositionIkResponse
from .stopped_by import StoppedBy
from .stopped_by_reason import StoppedByReason
from .suggestion_out import SuggestionOut
from .tolerance_in import ToleranceIn
from .tracking_error import TrackingError
from .trajectory_both_response import TrajectoryBothResponse
from .trajectory_common import TrajectoryCommon
from .trajectory_include import TrajectoryInclude
from .trajectory_request import TrajectoryRequest
from .trajectory_response import TrajectoryResponse
from .trajectory_samples import TrajectorySamples
from .trajectory_samples_per_arm import TrajectorySamplesPerArm
from .trajectory_spec_in import TrajectorySpecIn
from .twist_dto import TwistDto
from .unidentifiable_out import UnidentifiableOut
from .units import Units
from .velocity_batch_response import VelocityBatchResponse
from .velocity_header import VelocityHeader
from .velocity_item import VelocityItem
from .velocity_request import VelocityRequest
from .velocity_request_arm import VelocityRequestArm
from .velocity_result import VelocityResult
from .velocity_single_response import VelocitySingleResponse
from .voxels import Voxels
from .waypoint_schema_type_0_type_1 import WaypointSchemaType0Type1
from .waypoint_schema_type_0_type_2 import WaypointSchemaType0Type2
from .waypoint_schema_type_1 import WaypointSchemaType1
from .workspace_request import WorkspaceRequest
from .workspace_request_arm import WorkspaceRequestArm
from .workspace_request_fixed_type_0 import WorkspaceRequestFixedType0
from .workspace_request_ranges_type_0 import WorkspaceRequestRangesType0
from .workspace_response import WorkspaceResponse
from .workspace_status import WorkspaceStatus
from .world_options import WorldOptions
from .xyz import Xyz

__all__ = (
    "AngleUnit",
    "ArmFrames",
    "ArmInfo",
    "ArmName",
    "Arms",
    "ArmSelection",
    "Axis",
    "BeforeAfter",
    "BothArmsByArm",
    "BothArmsJointState",
    "BothArmsName",
    "BothStoppedBy",
    "BothStoppedByReason",
    "BoundingBox",
    "BranchesOut",
    "CalibrateRequest",
    "CalibrateRequestArm",
    "CalibrateResponse",
    "ClosestOut",
    "CollisionBatchResponse",
    "CollisionHead",
    "CollisionInfo",
    "CollisionLinkInfo",
    "CollisionOut",
    "CollisionRequest",
    "CollisionRequestArm",
    "CollisionResult",
    "CollisionSingleResponse",
    "CommonOptions",
    "ContactOut",
    "ControlName",
    "DampingIn",
    "DhOut",
    "DhRowInfo",
    "DhRowOut",
    "DhTables",
    "Direction",
    "DisabledPair",
    "DynamicsBatchResponse",
    "DynamicsHead",
    "DynamicsItem",
    "DynamicsModelName",
    "DynamicsRequest",
    "DynamicsRequestArm",
    "DynamicsResult",
    "DynamicsSingleResponse",
    "EffortPerArm",
    "EffortReport",
    "EffortViolation",
    "ErrorsPerArm",
    "ExpressedInName",
    "FieldError",
    "FkBatchResponse",
    "FkBothBatchResponse",
    "FkBothHead",
    "FkBothResult",
    "FkBothSingleResponse",
    "FkHead",
    "FkRequest",
    "FkResult",
    "FkSingleResponse",
    "FrameName",
    "GainsIn",
    "Health",
    "HoldOut",
    "HoldoutOut",
    "IkBatchResponse",
    "IkBothBatchResponse",
    "IkBothHead",
    "IkBothResult",
    "IkBothSingleResponse",
    "IkBothSolutionOut",
    "IkClosestOut",
    "IkHead",
    "IkMethod",
    "IkModeName",
    "IkRequest",
    "IkRequestFixedType0",
    "IkResult",
    "IkServiceLimb",
    "IkSingleResponse",
    "IkSolutionOut",
    "IkStatusName",
    "IncludeTerm",
    "JacobianBatchResponse",
    "JacobianHeader",
    "JacobianRequest",
    "JacobianRequestArm",
    "JacobianResult",
    "JacobianSingleResponse",
    "JointInfo",
    "JointRanges",
    "JointsOut",
    "JointsPerArm",
    "JointTrajectoryOut",
    "JointTrajectoryPerArm",
    "JointTrajectoryPointOut",
    "JointVectorSchemaType1",
    "JointVectorSchemaType2",
    "LimitStretch",
    "LimitStretchesPerArm",
    "LimitStretchKind",
    "LinkMass",
    "LinkPose",
    "LossName",
    "MassPlacementName",
    "MeasurementFrame",
    "MeasurementIn",
    "MethodName",
    "ModelName",
    "ModelPatch",
    "MotionCollisionOptions",
    "NoSolutionReason",
    "NullSpaceIn",
    "ObjectInput",
    "ObjectInputArm",
    "ObjectInputShape",
    "Objective",
    "OnCollision",
    "Origin",
    "OutputFormat",
    "PairOut",
    "ParameterGroup",
    "ParameterOut",
    "PathKind",
    "PayloadIn",
    "PayloadPerArm",
    "PerJointSchemaType1Type1",
    "PerJointSchemaType1Type2",
    "PlanBatchResponse",
    "PlanningTimeMs",
    "PlanRequest",
    "PlanRequestGoalPoseType0",
    "PlanRequestProblemsType0Item",
    "PlanRequestRelativePoseType0",
    "PlanResponse",
    "PlanStats",
    "PlanStatus",
    "PoseErrorOut",
    "PoseIn",
    "PoseOut",
    "PosePerArm",
    "PosesPerArm",
    "Position",
    "Problem",
    "ProfileName",
    "Quaternion",
    "QueryOut",
    "Reach",
    "ResidualNorm",
    "ResidualOut",
    "RobotResponse",
    "RobotUnits",
    "RosDurationOut",
    "RosHeader",
    "RosJointState",
    "RosPoint",
    "RosPose",
    "RosPoseStamped",
    "RosQuaternion",
    "RosTime",
    "Rpy",
    "SaturationOut",
    "ShapeInfo",
    "SimulateRequest",
    "SimulateRequestArm",
    "SimulateResponse",
    "SingularDirections",
    "SliceIn",
    "SliceOut",
    "SmoothingOut",
    "SolvePositionIkRequest",
    "SolvePositionIkResponse",
    "StoppedBy",
    "StoppedByReason",
    "SuggestionOut",
    "ToleranceIn",
    "TrackingError",
    "TrajectoryBothResponse",
    "TrajectoryCommon",
    "TrajectoryInclude",
    "TrajectoryRequest",
    "TrajectoryResponse",
    "TrajectorySamples",
    "TrajectorySamplesPerArm",
    "TrajectorySpecIn",
    "TwistDto",
    "UnidentifiableOut",
    "Units",
    "VelocityBatchResponse",
    "VelocityHeader",
    "VelocityItem",
    "VelocityRequest",
    "VelocityRequestArm",
    "VelocityResult",
    "VelocitySingleResponse",
    "Voxels",
    "WaypointSchemaType0Type1",
    "WaypointSchemaType0Type2",
    "WaypointSchemaType1",
    "WorkspaceRequest",
    "WorkspaceRequestArm",
    "WorkspaceRequestFixedType0",
    "WorkspaceRequestRangesType0",
    "WorkspaceResponse",
    "WorkspaceStatus",
    "WorldOptions",
    "Xyz",
)
