//! `POST /trajectory`: a time-scaled joint trajectory through waypoints, sampled every `dt`,
//! optionally with its inverse-dynamics torques and the hand path, or plotted.
//!
//! Waypoints are joint vectors or `{"pose": …}` items; a pose is solved by the numeric IK from
//! the previous waypoint (the first from `seed`, default mid-range), so the arm takes the
//! solution nearest to where it already is. Timing and profiles are described in
//! [`crate::trajectory`].

pub mod both;

use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use super::AppState;
use super::collision::WorldOptions;
use super::dynamics::{PayloadIn, PayloadOrPerArmIn, dynamics_model, parse_payload_at};
use super::endpoint::{Endpoint, OneOrBoth, Reply};
use super::error::{ApiError, Errors, FieldError};
use super::ik::both::JointsPerArm;
use super::motion_collisions::{
    ChordOutcome, CollisionAnswer, CollisionOut, MotionCollisionOptions, MotionCollisions,
};
pub use super::wire::format::OutputFormat;
use super::wire::format::{JSON_PICTURE_OR_CSV, choose};
use super::wire::joints::{JointsOrBothArms, json_kind, parse_joint_positions};
use super::wire::pointer::join as join_pointer;
use super::wire::words::serde_detail;
use super::wire::{
    AngleUnit, ArmName, CommonOptions, FrameName, JointInput, JointVectorSchema, JointsOut, ModelName,
    PoseIn, PoseOut, Quantity, Takes, Units, parse_pose,
};
use crate::dynamics::{self, DynamicsModel};
use crate::kinematics::fk::{end_effector, hand_pose};
use crate::math::{Mat3, Se3, Vec3};
use crate::model::{Arm, Chain, JOINT_NAMES, JointVector, N_JOINTS};
use crate::plot::ImageFormat;
use crate::plot::timeseries::{Column, Figure};
use crate::trajectory::cartesian::{self, CartesianSpec, StopReason};
use crate::trajectory::effort;
use crate::trajectory::output;
use crate::trajectory::smoothing::{self, Smoothed};
use crate::trajectory::time_optimal::{
    self, ActiveLimit, Effort, LimitKind, Limits, RigidBodyPath, Settings, TimeOptimalError,
};
use crate::trajectory::timed::Timed;
use crate::trajectory::waypoints::{Waypoint, solve_waypoints};
use crate::trajectory::{self, PlanError, Profile, TimingLimits, Trajectory};

/// What `max_deviation`, `effort_limits` and `jerk_limit` apply to.
pub const TIME_OPTIMAL: &str = "\"profile\": \"time_optimal\"";
/// Why a time-optimal trajectory refuses `durations`.
pub const TIME_OPTIMAL_NO_DURATIONS: &str =
    "a time-optimal trajectory takes no durations (it is as fast as the limits allow)";
/// What the Cartesian path's fields apply to.
pub const CARTESIAN: &str = "\"path\": \"cartesian\"";
/// Most waypoints in one trajectory.
pub const MAX_WAYPOINTS: usize = 1000;
/// Most `{"pose": …}` waypoints in one trajectory (each is an IK solve).
pub const MAX_POSE_WAYPOINTS: usize = 100;
/// Most samples in one response (`duration / dt + 1`).
pub const MAX_SAMPLES: usize = 20_000;
/// Smallest sampling step \[s\].
pub const MIN_DT: f64 = 1e-4;
/// Default sampling step \[s\].
pub const DEFAULT_DT: f64 = 0.01;
/// Default acceleration cap of every joint for auto-timing \[rad/s²\] (the URDF has none).
pub const DEFAULT_MAX_ACCELERATION: f64 = 4.0;
/// Largest accepted gravity magnitude \[m/s²\].
pub const MAX_GRAVITY: f64 = 100.0;
/// Default `max_deviation` of a time-optimal path \[rad\].
pub const DEFAULT_MAX_DEVIATION: f64 = 0.1;
/// Default end-effector linear speed cap of a Cartesian path \[m/s\].
pub const DEFAULT_MAX_LINEAR_SPEED: f64 = 0.25;
/// Default end-effector angular speed cap of a Cartesian path \[rad/s\].
pub const DEFAULT_MAX_ANGULAR_SPEED: f64 = 1.0;
/// Default linear step of a Cartesian path \[m\].
pub const DEFAULT_RESOLUTION: f64 = 1e-3;
/// Default angular step of a Cartesian path \[rad\] (0.5°).
pub const DEFAULT_ANGULAR_RESOLUTION: f64 = 0.008_726_646_259_971_648;
/// Smallest Cartesian linear step \[m\] (bounds the number of IK solves with the sample cap).
pub const MIN_RESOLUTION: f64 = 1e-4;
/// Time budget of a Cartesian path's tracking IK.
pub const CARTESIAN_BUDGET: Duration = Duration::from_secs(2);
/// What the answer says wherever effort limits are used.
pub const S1_SPRING_NOTE: &str = "the URDF does not model the springs on Baxter's S1 joints, so s1's gravity \
     torque here is larger than the one the real robot's motor supplies";

/// The time-scaling profile of every segment.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ProfileName {
    /// `10τ³ − 15τ⁴ + 6τ⁵`: zero velocity and acceleration at every waypoint (default).
    #[default]
    Quintic,
    /// `3τ² − 2τ³`: zero velocity at every waypoint.
    Cubic,
    /// Constant acceleration, cruise, constant deceleration (linear segment with parabolic blends).
    Trapezoidal,
    /// The fastest motion along the blended path (circular blends of at most `max_deviation`,
    /// Kunz & Stilman 2012) within the velocity, acceleration and, with `effort_limits`, effort
    /// limits; the arm does not stop at inner waypoints. Not with `durations`.
    TimeOptimal,
}

impl ProfileName {
    /// The rest-to-rest scaling of the profile (`None` for `time_optimal`).
    pub fn scaling(self) -> Option<Profile> {
        match self {
            ProfileName::Quintic => Some(Profile::Quintic),
            ProfileName::Cubic => Some(Profile::Cubic),
            ProfileName::Trapezoidal => Some(Profile::Trapezoidal),
            ProfileName::TimeOptimal => None,
        }
    }

    fn as_str(self) -> &'static str {
        match self {
            ProfileName::Quintic => "quintic",
            ProfileName::Cubic => "cubic",
            ProfileName::Trapezoidal => "trapezoidal",
            ProfileName::TimeOptimal => "time-optimal",
        }
    }
}

/// The kind of path.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PathKind {
    /// Through joint-space waypoints (default).
    #[default]
    Joint,
    /// The end-effector along straight lines from `start` through pose waypoints (position
    /// linear, orientation by slerp), followed by IK.
    Cartesian,
}

/// Extra outputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum TrajectoryInclude {
    /// Inverse-dynamics torques along the path (RNEA, URDF inertias) and effort-limit checks.
    Torques,
    /// The end-effector (hand or tool) pose along the path, in `frame`.
    Cartesian,
    /// A ROS 1 `trajectory_msgs/JointTrajectory`-shaped object of the samples.
    JointTrajectory,
}

/// The OpenAPI schema of a waypoint: a joint vector or `{"pose": pose}`.
pub struct WaypointSchema;

impl utoipa::PartialSchema for WaypointSchema {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::schema::{ObjectBuilder, OneOfBuilder, Ref};
        OneOfBuilder::new()
            .item(JointVectorSchema::schema())
            .item(
                ObjectBuilder::new()
                    .property("pose", Ref::from_schema_name("PoseIn"))
                    .required("pose")
                    .description(Some(
                        "An end-effector pose in `frame`, solved by IK nearest the previous waypoint",
                    )),
            )
            .description(Some("A waypoint: a joint vector, or {\"pose\": …}"))
            .into()
    }
}

impl utoipa::ToSchema for WaypointSchema {}

/// The OpenAPI schema of a per-joint value: one number for every joint, or a joint vector.
pub struct PerJointSchema;

impl utoipa::PartialSchema for PerJointSchema {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::schema::{ObjectBuilder, OneOfBuilder, Type};
        OneOfBuilder::new()
            .item(
                ObjectBuilder::new().schema_type(Type::Number).description(Some("The same for every joint")),
            )
            .item(JointVectorSchema::schema())
            .description(Some("One number for every joint, or a joint vector"))
            .into()
    }
}

impl utoipa::ToSchema for PerJointSchema {}

/// A trajectory request.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({
    "waypoints": [[0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0], {"s0": 0.6, "s1": -0.3, "e0": 0.2, "e1": 1.2, "w0": -0.4, "w1": 1.0, "w2": 0.5}],
    "profile": "quintic", "dt": 0.05, "include": ["torques"]
}))]
pub struct TrajectoryRequest {
    /// The common options (`arm`, `frame`: of pose waypoints and the hand path, `model`: for pose
    /// waypoints and the hand path (the torques always use the URDF inertias), `angle_unit`: then
    /// velocities are in deg/s and accelerations in deg/s², `check_limits`: of joint waypoints,
    /// `tool`: pose waypoints and the path are the tool's).
    #[serde(flatten)]
    pub common: CommonOptions,
    /// The waypoints, at least 2, passed through in order (at rest).
    #[schema(value_type = Vec<WaypointSchema>, min_items = 2)]
    pub waypoints: Vec<Value>,
    /// Time scaling of every segment (default `quintic`), or `time_optimal` along the blended
    /// path. A Cartesian path is always timed time-optimally within its caps.
    pub profile: Option<ProfileName>,
    /// Duration of each segment \[s\], one per pair of waypoints. Without it every segment takes
    /// the shortest time that keeps each joint within `velocity_scale` × its URDF velocity limit
    /// and `max_acceleration`.
    pub durations: Option<Vec<f64>>,
    /// Acceleration cap of each joint (angle unit/s²; default 4 rad/s²); it times the segments
    /// and shapes trapezoids.
    #[schema(value_type = Option<PerJointSchema>)]
    pub max_acceleration: Option<JointInput>,
    /// Fraction of the URDF velocity limits used for timing, in (0, 1] (default 1).
    pub velocity_scale: Option<f64>,
    /// Sampling step \[s\] (default 0.01; at least 1e-4; at most 20000 samples).
    pub dt: Option<f64>,
    /// Extra outputs: `"torques"` (inverse dynamics along the path, effort checks),
    /// `"cartesian"` (the end-effector path).
    #[serde(default)]
    pub include: Vec<TrajectoryInclude>,
    /// Gravity for the torques \[m/s², axes of `frame`\] (default `[0, 0, -9.81]` in the base
    /// frame).
    #[schema(min_items = 3, max_items = 3)]
    pub gravity: Option<[f64; 3]>,
    /// A load held by the hand, for the torques (as in `/dynamics`); with `"arm": "both"` one
    /// held by each hand, or `{"left", "right"}`, each hand's own.
    pub payload: Option<PayloadOrPerArmIn>,
    /// Where the IK of a first pose waypoint starts (default: mid-range).
    pub seed: Option<JointInput>,
    /// `json` (default), an `svg`/`png` plot of time against position, velocity and
    /// acceleration (and torque with `include: ["torques"]`) of every joint with its limits, or
    /// `csv` (a header, then time and each joint's position, velocity and acceleration per
    /// sample). An `Accept: image/svg+xml`, `image/png` or `text/csv` header also selects one.
    pub format: Option<OutputFormat>,
    /// `joint` (default): through joint waypoints; `cartesian`: straight end-effector lines from
    /// `start` through pose waypoints.
    #[serde(default)]
    pub path: PathKind,
    /// `time_optimal` only: the largest distance of a blend from its waypoint (angle unit,
    /// joint-space Euclidean norm; default 0.1 rad; 0 stops at every waypoint).
    #[schema(nullable = false)]
    #[serde(default, deserialize_with = "super::wire::options::present")]
    pub max_deviation: Option<f64>,
    /// `time_optimal` only: also keep the rigid-body torques (with `gravity` and `payload`)
    /// within the URDF effort limits. The URDF does not model the springs on Baxter's S1 joints,
    /// so s1's gravity torque is larger here than the real motor's.
    #[serde(default)]
    pub effort_limits: bool,
    /// `"arm": "both"` with `"path": "cartesian"` only: the right end-effector's pose in the left
    /// end-effector's frame (each the hand, or its tool), held along the path as when both hands
    /// carry one object; the waypoints are then poses of the left end-effector.
    pub relative_pose: Option<PoseIn>,
    /// `cartesian` only: the joints the line starts from (with `"arm": "both"`, both arms').
    #[schema(value_type = Option<JointsOrBothArms>)]
    pub start: Option<JointInput>,
    /// `cartesian` only: cap on the end-effector's linear speed \[m/s\] (default 0.25).
    #[schema(nullable = false)]
    #[serde(default, deserialize_with = "super::wire::options::present")]
    pub max_linear_speed: Option<f64>,
    /// `cartesian` only: cap on its angular speed (angle unit/s; default 1 rad/s).
    #[schema(nullable = false)]
    #[serde(default, deserialize_with = "super::wire::options::present")]
    pub max_angular_speed: Option<f64>,
    /// `cartesian` only: the largest linear step between IK samples \[m\] (default 0.001, at
    /// least 1e-4).
    #[schema(nullable = false)]
    #[serde(default, deserialize_with = "super::wire::options::present")]
    pub resolution: Option<f64>,
    /// `cartesian` only: the largest angular step between IK samples (angle unit; default 0.5°).
    #[schema(nullable = false)]
    #[serde(default, deserialize_with = "super::wire::options::present")]
    pub angular_resolution: Option<f64>,
    /// `time_optimal` only: a jerk limit (angle unit/s³; one number or one per joint). The
    /// time-optimal trajectory is then averaged over a window `τ = max_k 2 A_k / J_k` piece by
    /// piece: velocities and accelerations stay within their caps, each joint's jerk within its
    /// limit, each piece lasts `τ` longer and the path leaves the blended one by at most
    /// `‖A‖ τ² / 24` (the answer's `smoothing`).
    #[schema(value_type = Option<PerJointSchema>)]
    pub jerk_limit: Option<JointInput>,
    /// Collision checking of the motion (`check_collisions`, `on_collision`, `other_arm`,
    /// `allowed_pairs`).
    #[serde(flatten)]
    pub collisions: MotionCollisionOptions,
    /// With `check_collisions`: the world as in `/collision`.
    #[serde(flatten)]
    pub world: WorldOptions,
}

/// The smoothing of a jerk-limited time-optimal trajectory.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct SmoothingOut {
    /// The jerk limits (angle unit/s³).
    pub jerk_limit: JointsOut,
    /// The averaging window `τ` \[s\].
    pub window: f64,
    /// Duration added to the time-optimal one \[s\] (`τ` per rest-to-rest piece).
    pub added_duration: f64,
    /// Bound on the distance of every sample from the blended path (angle unit, joint-space
    /// Euclidean norm).
    pub max_path_deviation: f64,
}

/// One stretch of time during which a joint's torque was above its effort limit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct EffortViolation {
    /// Short joint name.
    pub joint: String,
    /// First sample time above the limit \[s\].
    pub from: f64,
    /// Last sample time above the limit \[s\].
    pub to: f64,
    /// Largest torque magnitude in that stretch \[N·m\].
    pub peak: f64,
    /// The effort limit \[N·m\].
    pub limit: f64,
}

/// Torques along the path against the effort limits.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct EffortReport {
    /// Largest torque magnitude of each joint \[N·m\].
    pub peak: JointsOut,
    /// The URDF effort limits \[N·m\].
    pub limit: JointsOut,
    /// Whether any sample is above a limit.
    pub exceeded: bool,
    /// Every stretch above a limit, by joint then time.
    pub violations: Vec<EffortViolation>,
}

/// A stretch of time during which a joint's limit bounds the timing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct LimitStretch {
    /// Short joint name.
    pub joint: String,
    /// `"effort"` or `"acceleration"`.
    pub kind: String,
    /// Start \[s\].
    pub from: f64,
    /// End \[s\].
    pub to: f64,
}

/// Where and why a Cartesian path stops short.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct StoppedBy {
    /// `joint_limit`, `singularity`, `jump`, `unreachable`, `collision` or `timeout`.
    pub reason: String,
    /// With `joint_limit`: the joint (short name).
    pub joint: Option<String>,
    /// The waypoint the unfinished line leads to.
    pub waypoint: usize,
    /// JSON Pointer to that waypoint.
    pub pointer: String,
    /// The share of that line achieved, in \[0, 1).
    pub segment_fraction: f64,
    /// The end-effector pose the arm stops at, in `frame`.
    pub pose: PoseOut,
    /// With `collision`: the two parties that would meet on the next step.
    pub pair: Option<[String; 2]>,
}

/// ROS 1 `duration`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
pub struct RosDurationOut {
    /// Whole seconds.
    pub secs: i32,
    /// Nanoseconds, below 10⁹.
    pub nsecs: i32,
}

/// One `trajectory_msgs/JointTrajectoryPoint`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct JointTrajectoryPointOut {
    /// Positions \[rad\], in `joint_names` order.
    pub positions: Vec<f64>,
    /// Velocities \[rad/s\].
    pub velocities: Vec<f64>,
    /// Accelerations \[rad/s²\].
    pub accelerations: Vec<f64>,
    /// Time from the start.
    pub time_from_start: RosDurationOut,
}

/// A ROS 1 `trajectory_msgs/JointTrajectory`-shaped object (Baxter runs ROS 1). Its numbers are
/// in radians whatever `angle_unit` says, as ROS messages are.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct JointTrajectoryOut {
    /// Full joint names (`left_s0`, …).
    pub joint_names: Vec<String>,
    /// One point per sample.
    pub points: Vec<JointTrajectoryPointOut>,
}

impl From<output::JointTrajectory> for JointTrajectoryOut {
    fn from(jt: output::JointTrajectory) -> Self {
        Self {
            joint_names: jt.joint_names,
            points: jt
                .points
                .into_iter()
                .map(|p| JointTrajectoryPointOut {
                    positions: p.positions,
                    velocities: p.velocities,
                    accelerations: p.accelerations,
                    time_from_start: RosDurationOut {
                        secs: p.time_from_start.secs,
                        nsecs: p.time_from_start.nsecs,
                    },
                })
                .collect(),
        }
    }
}

/// The fields of every trajectory answer, one arm's or both arms' (flattened into it).
#[serde_with::skip_serializing_none]
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct TrajectoryCommon {
    /// Frame of pose waypoints and of the hand path (with both arms each arm's own for
    /// `arm_mount`, `shoulder`).
    pub frame: FrameName,
    /// Kinematic model of pose waypoints and of the hand path.
    pub model: ModelName,
    /// Units of the response.
    pub units: Units,
    /// Time scaling of every segment: a rest-to-rest profile, or `time_optimal` (one arm: also
    /// every Cartesian path; both arms: joint paths only).
    pub profile: ProfileName,
    /// `joint` or `cartesian`.
    pub path: PathKind,
    /// `time_optimal`: the blends' largest deviation (angle unit).
    pub max_deviation: Option<f64>,
    /// `cartesian`: the share of the path's steps achieved (1 when all of it).
    pub fraction: Option<f64>,
    /// Remarks on the answer (with `effort_limits`: the S1-spring caveat, and where s1 limits
    /// the timing).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
    /// Total duration \[s\] (both arms start at 0 and arrive at this time).
    pub duration: f64,
    /// Sampling step \[s\].
    pub dt: f64,
    /// When each waypoint is reached \[s\] (`time_optimal`: at closest approach; `cartesian`:
    /// the start, then each waypoint reached).
    pub waypoint_times: Vec<f64>,
    /// Whether every peak is within its cap (always true when auto-timed; measured peaks within
    /// 1e-3 of the velocity caps and 1 % of the acceleration and effort caps).
    pub within_limits: bool,
    /// Sample times \[s\]: `0, dt, 2dt, …` and the end.
    pub times: Vec<f64>,
    /// With `check_collisions`: the first contact of each pair along the motion, by time.
    pub collisions: Option<Vec<CollisionOut>>,
    /// With `check_collisions`: no contact along the whole motion.
    pub collision_free: Option<bool>,
}

/// Declares the joint-space part of a trajectory answer (the waypoints, the caps, the peaks and
/// the samples), written once for one arm's joint vectors and for both arms' keyed by arm.
macro_rules! trajectory_samples {
    ($($(#[$doc:meta])* $name:ident of $j:ty;)*) => {$(
        $(#[$doc])*
        #[serde_with::skip_serializing_none]
        #[derive(Debug, Serialize, Deserialize, ToSchema)]
        pub struct $name {
            /// The joint waypoints (pose waypoints solved; a Cartesian path: the start, then each
            /// waypoint reached).
            pub waypoints: Vec<$j>,
            /// The velocity caps used for timing (`velocity_scale` × URDF limits).
            pub velocity_limits: $j,
            /// The acceleration caps.
            pub acceleration_limits: $j,
            /// Largest speed each joint reaches (closed form for one arm's rest-to-rest profiles;
            /// otherwise measured over the samples).
            pub peak_velocity: $j,
            /// Largest acceleration magnitude each joint reaches (closed form, or measured).
            pub peak_acceleration: $j,
            /// Positions at each sample.
            pub positions: Vec<$j>,
            /// Velocities at each sample.
            pub velocities: Vec<$j>,
            /// Accelerations at each sample.
            pub accelerations: Vec<$j>,
            /// With `include: ["torques"]`: inverse-dynamics torques at each sample \[N·m\]
            /// (each arm's own rigid-body model, `gravity` and its hand's `payload`).
            pub torques: Option<Vec<$j>>,
        }
    )*};
}

trajectory_samples! {
    /// The waypoints, the caps, the peaks and the samples of one arm's trajectory.
    TrajectorySamples of JointsOut;
    /// The waypoints, the caps, the peaks and the samples of a both-arm trajectory, each arm's
    /// keyed by arm.
    TrajectorySamplesPerArm of JointsPerArm;
}

/// A sampled trajectory.
#[serde_with::skip_serializing_none]
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct TrajectoryResponse {
    /// The arm.
    pub arm: ArmName,
    /// Frame, model, units, the timing, the sample times, collisions.
    #[serde(flatten)]
    pub common: TrajectoryCommon,
    /// `time_optimal` and `cartesian`: how the timing was computed (`phase_plane`: Kunz &
    /// Stilman 2012; `reachability`: TOPP-RA, Pham & Pham 2018).
    pub method: Option<String>,
    /// `cartesian`: where and why the path stops short (absent when `fraction` is 1).
    pub stopped_by: Option<StoppedBy>,
    /// With `effort_limits`: where an effort limit bounds the timing.
    pub limited_by: Option<Vec<LimitStretch>>,
    /// Duration of each segment \[s\].
    pub segment_durations: Vec<f64>,
    /// The waypoints, the caps, the peaks and the samples.
    #[serde(flatten)]
    pub samples: TrajectorySamples,
    /// With `include: ["torques"]`: the torques against the effort limits.
    pub effort: Option<EffortReport>,
    /// With `include: ["cartesian"]`: the end-effector pose at each sample, in `frame`.
    pub hand_path: Option<Vec<PoseOut>>,
    /// With `include: ["joint_trajectory"]`: the samples as a ROS 1 JointTrajectory (radians).
    pub joint_trajectory: Option<JointTrajectoryOut>,
    /// With `jerk_limit`: the smoothing applied.
    pub smoothing: Option<SmoothingOut>,
}

/// What planning needs besides the waypoints.
#[derive(Clone, Debug)]
pub struct PlanSpec {
    /// Parsed waypoints (poses in the chain's base frame).
    pub waypoints: Vec<Waypoint>,
    /// Pointer to the `waypoints` field.
    pub waypoints_pointer: String,
    /// The profile.
    pub profile: Profile,
    /// Segment durations, if given.
    pub durations: Option<Vec<f64>>,
    /// Timing caps \[rad/s, rad/s²\].
    pub limits: TimingLimits,
    /// Pointer to the `durations` field.
    pub durations_pointer: String,
}

/// Parses the trajectory fields (shared by `/trajectory` and `/simulate`'s `trajectory`).
/// `base` is the pointer of the object holding them (`""` or `"/trajectory"`).
pub fn parse_plan(
    arm: &Arm,
    base: &str,
    frame: FrameName,
    unit: AngleUnit,
    check_limits: bool,
    waypoints: &[Value],
    profile: Option<ProfileName>,
    durations: Option<&Vec<f64>>,
    max_acceleration: Option<&JointInput>,
    velocity_scale: Option<f64>,
) -> Result<PlanSpec, Vec<FieldError>> {
    let mut errors = Errors::default();
    let wp_ptr = join_pointer(base, "waypoints");
    if waypoints.len() < 2 {
        errors.push(&wp_ptr, format!("a trajectory needs at least 2 waypoints, found {}", waypoints.len()));
    }
    if waypoints.len() > MAX_WAYPOINTS {
        errors.push(
            &wp_ptr,
            format!("at most {MAX_WAYPOINTS} waypoints (the server's cap), found {}", waypoints.len()),
        );
        return Err(errors.0);
    }
    let n_poses = waypoints.iter().filter(|w| is_pose_waypoint(w)).count();
    if n_poses > MAX_POSE_WAYPOINTS {
        errors.push(
            &wp_ptr,
            format!("at most {MAX_POSE_WAYPOINTS} pose waypoints (the server's cap), found {n_poses}"),
        );
    }
    let x_base_frame = arm.x_base_frame(frame.into());
    let mut parsed = Vec::with_capacity(waypoints.len());
    for (i, w) in waypoints.iter().enumerate() {
        let ptr = join_pointer(&wp_ptr, i);
        if is_pose_waypoint(w) {
            let pose_ptr = join_pointer(&ptr, "pose");
            let pose: Result<PoseIn, _> = serde_json::from_value(w["pose"].clone());
            match pose {
                Ok(p) => {
                    if let Some(x_frame_target) = errors.take(parse_pose(&p, &pose_ptr, unit)) {
                        parsed.push(Waypoint::Pose(x_base_frame * x_frame_target));
                    }
                }
                Err(e) => errors.push(&pose_ptr, format!("not a pose: {}", serde_detail(&e))),
            }
            if w.as_object().is_some_and(|m| m.len() != 1) {
                errors.push(&ptr, "a pose waypoint is {\"pose\": …} with no other field");
            }
        } else if let Some(q) = errors.take(parse_joint_positions(w, &ptr, arm, unit, check_limits)) {
            parsed.push(Waypoint::Joints(q));
        }
    }
    let durations_pointer = join_pointer(base, "durations");
    if let Some(d) = durations {
        check_durations(d, waypoints.len(), &durations_pointer, &mut errors);
    }
    let caps = errors.take(parse_caps(arm, base, unit, max_acceleration, velocity_scale));
    let profile = profile.unwrap_or_default();
    let scaling = match profile.scaling() {
        Some(p) => p,
        None => {
            if !base.is_empty() {
                errors.push(join_pointer(base, "profile"), "time_optimal is available in /trajectory only");
            } else if durations.is_some() {
                errors.push(&durations_pointer, TIME_OPTIMAL_NO_DURATIONS);
            }
            Profile::Quintic
        }
    };
    errors.finish().map_err(|e| e.errors)?;
    Ok(PlanSpec {
        waypoints: parsed,
        waypoints_pointer: wp_ptr,
        profile: scaling,
        durations: durations.cloned(),
        limits: caps.unwrap_or(TimingLimits { velocity: [1.0; N_JOINTS], acceleration: [1.0; N_JOINTS] }),
        durations_pointer,
    })
}

/// Checks segment durations at `pointer`: one per pair of `n_waypoints` waypoints, each a
/// positive number of seconds (every bad one is reported).
pub fn check_durations(durations: &[f64], n_waypoints: usize, pointer: &str, errors: &mut Errors) {
    let n_segments = n_waypoints.saturating_sub(1);
    if durations.len() != n_segments {
        errors.push(
            pointer,
            format!(
                "{n_segments} durations are needed (one per pair of waypoints), found {}",
                durations.len()
            ),
        );
    }
    for (i, t) in durations.iter().enumerate() {
        if !(t.is_finite() && *t > 0.0) {
            errors.push(join_pointer(pointer, i), "a duration must be a positive number of seconds");
        }
    }
}

/// The timing caps: `velocity_scale` × the URDF velocity limits, and `max_acceleration` (one
/// number or one per joint; default 4 rad/s²). `base` is the pointer of the object holding them.
pub fn parse_caps(
    arm: &Arm,
    base: &str,
    unit: AngleUnit,
    max_acceleration: Option<&JointInput>,
    velocity_scale: Option<f64>,
) -> Result<TimingLimits, Vec<FieldError>> {
    let mut errors = Errors::default();
    let scale = velocity_scale.unwrap_or(1.0);
    if !(scale > 0.0 && scale <= 1.0) {
        errors.push(join_pointer(base, "velocity_scale"), "velocity_scale must be in (0, 1]");
    }
    let acc_ptr = join_pointer(base, "max_acceleration");
    let acceleration = match max_acceleration {
        None => Some([DEFAULT_MAX_ACCELERATION; N_JOINTS]),
        Some(v) => errors.take(parse_per_joint(v, &acc_ptr, arm, unit.rad_per_unit(), "an acceleration cap")),
    };
    if let Some(a) = &acceleration {
        for k in 0..N_JOINTS {
            if a[k].is_nan() || a[k] <= 0.0 {
                errors.push(&acc_ptr, format!("the acceleration cap of {} must be positive", JOINT_NAMES[k]));
            }
        }
    }
    errors.finish().map_err(|e| e.errors)?;
    let velocity = std::array::from_fn(|k| {
        let v = arm.limits[k].velocity * scale;
        if v > 0.0 { v } else { f64::INFINITY }
    });
    Ok(TimingLimits { velocity, acceleration: acceleration.unwrap_or([DEFAULT_MAX_ACCELERATION; N_JOINTS]) })
}

fn is_pose_waypoint(v: &Value) -> bool {
    v.as_object().is_some_and(|m| m.contains_key("pose"))
}

/// A per-joint value: one number for all joints, or a joint vector (object entries left out
/// are not allowed), multiplied by `to_si`.
pub fn parse_per_joint(
    v: &JointInput,
    pointer: &str,
    arm: &Arm,
    to_si: f64,
    what: &str,
) -> Result<JointVector, Vec<FieldError>> {
    match v {
        JointInput::Json(Value::Number(n)) => match n.as_f64() {
            Some(x) if x.is_finite() => Ok([x * to_si; N_JOINTS]),
            _ => Err(vec![FieldError::new(pointer, format!("{what} must be a finite number"))]),
        },
        JointInput::Array(_) | JointInput::Json(Value::Array(_) | Value::Object(_)) => {
            Ok(v.vector(pointer, arm.side, AngleUnit::Rad, Quantity::Position)?.map(|x| x * to_si))
        }
        JointInput::Json(other) => Err(vec![FieldError::new(
            pointer,
            format!("{what} is a number or a joint vector, found {}", json_kind(other)),
        )]),
    }
}

/// Parses an optional gravity vector at `pointer` \[m/s²\], given in the frame whose axes are
/// `r_base_frame` (as `/dynamics` takes it), into the base frame.
pub fn parse_gravity(
    g: Option<[f64; 3]>,
    pointer: &str,
    r_base_frame: &Mat3,
) -> Result<Vec3, Vec<FieldError>> {
    let g = g.unwrap_or(dynamics::DEFAULT_GRAVITY);
    let v = r_base_frame * Vec3::new(g[0], g[1], g[2]);
    if !v.iter().all(|x| x.is_finite()) || v.norm() > MAX_GRAVITY {
        return Err(vec![FieldError::new(
            pointer,
            format!("gravity must be finite with magnitude at most {MAX_GRAVITY} m/s²"),
        )]);
    }
    Ok(v)
}

/// Parses the optional `gravity` at `/gravity` \[m/s², axes of `frame`\] into the base frame,
/// and the optional `payload` at `/payload`; their errors go to `errors`.
pub fn parse_gravity_and_payload(
    arm: &Arm,
    frame: FrameName,
    gravity: Option<[f64; 3]>,
    payload: Option<&PayloadIn>,
    errors: &mut Errors,
) -> (Option<Vec3>, Option<dynamics::Payload>) {
    let r_base_frame = arm.x_base_frame(frame.into()).rotation;
    let gravity = errors.take(parse_gravity(gravity, "/gravity", &r_base_frame));
    let payload = payload.and_then(|p| errors.take(parse_payload_at(p, "/payload")));
    (gravity, payload)
}

/// Solves pose waypoints (each by IK from the previous waypoint; the first from `seed`) and
/// plans the trajectory. Runs the IK (within the budgets of [`crate::trajectory::waypoints`]),
/// so call it off the async workers.
pub fn resolve_and_plan(
    arm: &Arm,
    chain: &Chain,
    tool: Option<&Se3>,
    seed: JointVector,
    spec: &PlanSpec,
) -> Result<Trajectory, ApiError> {
    let joints = resolve_waypoints(arm, chain, tool, seed, spec)?;
    trajectory::plan(&joints, spec.profile, spec.durations.as_deref(), &spec.limits).map_err(|e| match e {
        PlanError::TooFewWaypoints(_) => ApiError::invalid_field("/waypoints", e.to_string()),
        PlanError::DurationCount { .. } => {
            ApiError::invalid_field(spec.durations_pointer.clone(), e.to_string())
        }
        PlanError::BadDuration { index } => {
            ApiError::invalid_field(join_pointer(&spec.durations_pointer, index), e.to_string())
        }
    })
}

/// Solves pose waypoints ([`solve_waypoints`]): the waypoints as joint vectors, or a 422 at the
/// unreachable pose. Off the async workers (see [`resolve_and_plan`]).
pub fn resolve_waypoints(
    arm: &Arm,
    chain: &Chain,
    tool: Option<&Se3>,
    seed: JointVector,
    spec: &PlanSpec,
) -> Result<Vec<JointVector>, ApiError> {
    solve_waypoints(chain, &arm.limits, tool, seed, &spec.waypoints).map_err(|e| {
        let pointer = join_pointer(&join_pointer(&spec.waypoints_pointer, e.index), "pose");
        ApiError::invalid_field(pointer, e.to_string())
    })
}

/// A rendered plot as a response: PNG for `format` png, else SVG (500 with nothing leaked if
/// drawing fails).
pub fn image_response(figure: &Figure<'_>, format: OutputFormat) -> Result<Reply, ApiError> {
    let format = format.image().unwrap_or(ImageFormat::Svg);
    match figure.render(format) {
        Ok(bytes) => Ok(Reply::Media(format.media_type(), bytes)),
        Err(e) => {
            tracing::error!(error = %e, "plot failed");
            Err(ApiError::internal())
        }
    }
}

/// Checks a sampling step and the number of samples it gives; errors point at `pointer`.
pub fn check_sampling(duration: f64, dt: f64, pointer: &str, max_samples: usize) -> Result<usize, ApiError> {
    if !(dt.is_finite() && dt >= MIN_DT) {
        return Err(ApiError::invalid_field(pointer, format!("dt must be at least {MIN_DT} s")));
    }
    match trajectory::sample_count(duration, dt) {
        Some(n) if n <= max_samples => Ok(n),
        _ => Err(ApiError::invalid_field(
            pointer,
            format!(
                "{duration:.3} s at dt = {dt} s gives more than {max_samples} samples (the server's cap); use a larger dt"
            ),
        )),
    }
}

/// With `effort_limits`: where an effort limit bounds the timing, each with its joint index of
/// the path (`active`: the time-optimal timing's active limits). Adds the S1-spring caveat to
/// `notes`, and where s1's limit bounds the timing, a note saying so (`label` names joint `k` of
/// the path in it: empty for one arm).
pub fn effort_stretches(
    active: &[ActiveLimit],
    label: impl Fn(usize) -> String,
    notes: &mut Vec<String>,
) -> Vec<(usize, LimitStretch)> {
    notes.push(format!("effort limits: {S1_SPRING_NOTE}"));
    let effort = || active.iter().filter(|l| l.kind == LimitKind::Effort);
    let s1: Vec<String> = effort()
        .filter(|l| l.joint % N_JOINTS == 1)
        .map(|l| format!("{}{:.3}–{:.3} s", label(l.joint), l.from, l.to))
        .collect();
    if !s1.is_empty() {
        notes.push(format!(
            "s1's effort limit bounds the timing at {}; the real arm's S1 springs carry part of that load, \
             so the real robot could move faster there",
            s1.join(", ")
        ));
    }
    effort()
        .map(|l| {
            let joint = JOINT_NAMES[l.joint % N_JOINTS].to_string();
            (l.joint, LimitStretch { joint, kind: "effort".into(), from: l.from, to: l.to })
        })
        .collect()
}

/// The effort report of the core ([`effort::effort_report`]) as the answer shows it.
pub fn effort_report(times: &[f64], torques: &[JointVector], limit: &JointVector) -> EffortReport {
    let r = effort::effort_report(times, torques, limit);
    let violations: Vec<EffortViolation> = r
        .stretches
        .iter()
        .map(|s| EffortViolation {
            joint: JOINT_NAMES[s.joint].to_string(),
            from: s.from,
            to: s.to,
            peak: s.peak,
            limit: limit[s.joint],
        })
        .collect();
    EffortReport {
        peak: JointsOut::from_array(&r.peak),
        limit: JointsOut::from_array(limit),
        exceeded: !violations.is_empty(),
        violations,
    }
}

/// The unit strings of positions, velocities and accelerations.
pub fn rate_units(unit: AngleUnit) -> (&'static str, &'static str, &'static str) {
    match unit {
        AngleUnit::Rad => ("rad", "rad/s", "rad/s²"),
        AngleUnit::Deg => ("deg", "deg/s", "deg/s²"),
    }
}

/// The plot column of joint positions `values` (already in `unit`) with `arm`'s position
/// limits drawn.
pub fn position_column<'a>(arm: &Arm, unit: AngleUnit, values: &'a [JointVector]) -> Column<'a> {
    Column {
        name: "position",
        unit: rate_units(unit).0,
        values,
        limits: std::array::from_fn(|k| {
            (Some(unit.from_rad(arm.limits[k].lower)), Some(unit.from_rad(arm.limits[k].upper)))
        }),
        cap: false,
    }
}

/// The plot column of joint torques `values` \[N·m\] with the effort limits `effort` \[N·m\]
/// drawn.
pub fn torque_column<'a>(values: &'a [JointVector], effort: &JointVector) -> Column<'a> {
    Column {
        name: "torque",
        unit: "N·m",
        values,
        limits: std::array::from_fn(|k| (Some(-effort[k]), Some(effort[k]))),
        cap: false,
    }
}

/// Joint vectors converted from radians to `unit`.
pub fn to_unit<const N: usize>(values: &[[f64; N]], unit: AngleUnit) -> Vec<[f64; N]> {
    values.iter().map(|v| v.map(|x| unit.from_rad(x))).collect()
}

super::endpoint::post_handler! {
    /// A time-scaled trajectory through waypoints.
    ///
    /// Plans straight joint-space segments through `waypoints` (joint vectors, or `{"pose": …}`
    /// solved by IK nearest the previous waypoint), each timed by a rest-to-rest quintic, cubic or
    /// trapezoidal profile: given `durations`, or the shortest that keep every joint within its
    /// velocity limit (× `velocity_scale`) and `max_acceleration`. Returns positions, velocities and
    /// accelerations every `dt`, optionally the inverse-dynamics torques (with effort-limit checks)
    /// and the end-effector path, or an SVG/PNG plot of them with the limits drawn.
    negotiated trajectory: TrajectoryOp, "/trajectory", tag "trajectories", body TrajectoryRequest,
    ok (status = 200, description = "The sampled trajectory (JSON), its plot (`format` svg/png) or its samples as CSV (`format` csv)", content((both::TrajectoryAnswer = "application/json"), (String = "image/svg+xml"), (Vec<u8> = "image/png"), (String = "text/csv"))),
    invalid "Invalid request (waypoints, limits, durations, caps, unreachable pose)"
}

/// What a Cartesian request asks for, validated (poses in the chain's base frame).
pub struct CartesianJob {
    start: JointVector,
    waypoints: Vec<Se3>,
    steps: CartesianSteps,
}

/// A Cartesian path's caps and IK steps, validated (SI).
#[derive(Clone, Copy, Debug)]
pub struct CartesianSteps {
    /// `max_linear_speed` \[m/s\].
    pub linear_speed: f64,
    /// `max_angular_speed` \[rad/s\].
    pub angular_speed: f64,
    /// `resolution` \[m\].
    pub resolution: f64,
    /// `angular_resolution` \[rad\].
    pub angular_resolution: f64,
}

impl TrajectoryRequest {
    /// The sampling step \[s\] (default [`DEFAULT_DT`], at least [`MIN_DT`]).
    pub(super) fn dt(&self, errors: &mut Errors) -> f64 {
        let dt = self.dt.unwrap_or(DEFAULT_DT);
        if !(dt.is_finite() && dt >= MIN_DT) {
            errors.push("/dt", format!("dt must be at least {MIN_DT} s"));
        }
        dt
    }

    /// Refuses the fields of the other kind of path: the Cartesian ones on a joint path (but
    /// `relative_pose`, which the caller checks), `durations` on a Cartesian one.
    pub(super) fn check_path_fields(&self, errors: &mut Errors) {
        if self.path == PathKind::Cartesian {
            if self.durations.is_some() {
                errors
                    .push("/durations", "a Cartesian path takes no durations (it is timed within its caps)");
            }
            return;
        }
        for (given, pointer) in [
            (self.start.is_some(), "/start"),
            (self.max_linear_speed.is_some(), "/max_linear_speed"),
            (self.max_angular_speed.is_some(), "/max_angular_speed"),
            (self.resolution.is_some(), "/resolution"),
            (self.angular_resolution.is_some(), "/angular_resolution"),
        ] {
            errors.only(given, pointer, CARTESIAN);
        }
    }

    /// The caps and steps of a Cartesian path, each positive (the resolution at least
    /// [`MIN_RESOLUTION`]) or its default.
    pub(super) fn cartesian_steps(&self, unit: AngleUnit, errors: &mut Errors) -> CartesianSteps {
        let r = unit.rad_per_unit();
        let linear_speed =
            positive(self.max_linear_speed, DEFAULT_MAX_LINEAR_SPEED, 1.0, "/max_linear_speed", errors);
        let angular_speed =
            positive(self.max_angular_speed, DEFAULT_MAX_ANGULAR_SPEED, r, "/max_angular_speed", errors);
        let resolution = positive(self.resolution, DEFAULT_RESOLUTION, 1.0, "/resolution", errors);
        if resolution < MIN_RESOLUTION {
            errors.push("/resolution", format!("resolution must be at least {MIN_RESOLUTION} m"));
        }
        let angular_resolution =
            positive(self.angular_resolution, DEFAULT_ANGULAR_RESOLUTION, r, "/angular_resolution", errors);
        CartesianSteps { linear_speed, angular_speed, resolution, angular_resolution }
    }

    /// `max_deviation` \[rad\], finite and at least 0, or its default.
    pub(super) fn max_deviation_rad(&self, unit: AngleUnit, errors: &mut Errors) -> f64 {
        match self.max_deviation {
            None => DEFAULT_MAX_DEVIATION,
            Some(d) if d.is_finite() && d >= 0.0 => d * unit.rad_per_unit(),
            Some(_) => {
                errors.push("/max_deviation", "max_deviation must be a finite number at least 0");
                DEFAULT_MAX_DEVIATION
            }
        }
    }
}

/// A Cartesian waypoint at `pointer` (a pose, or `{"pose": pose}`) in `frame`, into the base
/// frame by `x_base_frame`.
pub(super) fn pose_waypoint(
    v: &Value,
    pointer: &str,
    x_base_frame: &Se3,
    unit: AngleUnit,
    errors: &mut Errors,
) -> Option<Se3> {
    let (value, ptr) = match v.as_object().and_then(|m| m.get("pose")) {
        Some(p) => (p.clone(), join_pointer(pointer, "pose")),
        None => (v.clone(), pointer.to_string()),
    };
    match serde_json::from_value::<PoseIn>(value) {
        Ok(p) => errors.take(parse_pose(&p, &ptr, unit)).map(|x| *x_base_frame * x),
        Err(e) => {
            errors.push(ptr, format!("a Cartesian waypoint is a pose: {}", serde_detail(&e)));
            None
        }
    }
}

/// The validated trajectory request.
pub struct TrajectoryJob {
    format: OutputFormat,
    arm: Arm,
    unit: AngleUnit,
    spec: PlanSpec,
    tool: Option<Se3>,
    seed: JointVector,
    dt: f64,
    dynamics_model: DynamicsModel,
    chain: Chain,
    x_frame_base: Se3,
    with_torques: bool,
    with_path: bool,
    with_joint_trajectory: bool,
    arm_name: ArmName,
    frame: FrameName,
    model: ModelName,
    profile: ProfileName,
    /// `time_optimal`: the largest blend deviation \[rad\].
    max_deviation: Option<f64>,
    effort_limits: bool,
    cartesian: Option<CartesianJob>,
    /// `time_optimal` with `jerk_limit`: the limits \[rad/s³\].
    jerk_limit: Option<JointVector>,
    /// With `check_collisions`.
    collisions: Option<MotionCollisions>,
}

/// `POST /trajectory` as an [`Endpoint`].
pub struct TrajectoryOp;

/// A positive finite number at `pointer` (times `to_si`), or its default.
fn positive(v: Option<f64>, default: f64, to_si: f64, pointer: &str, errors: &mut Errors) -> f64 {
    match v {
        None => default,
        Some(x) if x.is_finite() && x > 0.0 => x * to_si,
        Some(_) => {
            errors.push(pointer, "must be a positive finite number");
            default
        }
    }
}

/// The Cartesian fields: `start`, pose waypoints (a pose, or `{"pose": pose}`), caps.
fn parse_cartesian(
    req: &TrajectoryRequest,
    arm: &Arm,
    frame: FrameName,
    unit: AngleUnit,
    check_limits: bool,
    errors: &mut Errors,
) -> Option<CartesianJob> {
    let start = match &req.start {
        Some(v) => errors.take(v.positions(|| "/start".into(), arm, unit, check_limits)),
        None => {
            errors.push("/start", "a Cartesian path needs the joints it starts from, \"start\"");
            None
        }
    };
    if req.waypoints.is_empty() {
        errors.push("/waypoints", "a Cartesian path needs at least 1 pose waypoint after start");
    }
    if req.waypoints.len() > MAX_POSE_WAYPOINTS {
        errors.push(
            "/waypoints",
            format!(
                "at most {MAX_POSE_WAYPOINTS} pose waypoints (the server's cap), found {}",
                req.waypoints.len()
            ),
        );
        return None;
    }
    let x_base_frame = arm.x_base_frame(frame.into());
    let waypoints = (req.waypoints.iter().enumerate())
        .filter_map(|(i, w)| pose_waypoint(w, &join_pointer("/waypoints", i), &x_base_frame, unit, errors))
        .collect();
    let steps = req.cartesian_steps(unit, errors);
    Some(CartesianJob { start: start?, waypoints, steps })
}

impl Endpoint for TrajectoryOp {
    const TAKES: Takes = Takes { both_arms: true, ..Takes::ONE_ARM };
    type Request = TrajectoryRequest;
    type Valid = OneOrBoth<Box<TrajectoryJob>, both::TrajectoryBothJob>;

    fn validate(req: Self::Request, state: &AppState, accept: Option<&str>) -> Result<Self::Valid, ApiError> {
        let format = choose(req.format, accept, JSON_PICTURE_OR_CSV)?;
        let mut errors = Errors::default();
        let c = req.common.validate(Self::TAKES, &mut errors);
        if c.both {
            // Smoothing is for one arm (not yet for both as one path).
            if req.jerk_limit.is_some() {
                errors.push("/jerk_limit", "jerk_limit is for one arm: not yet with \"arm\": \"both\"");
            }
            return both::validate(req, state, c, format, errors).map(|b| OneOrBoth::Both(Box::new(b)));
        }
        if req.relative_pose.is_some() {
            errors.push(
                "/relative_pose",
                "relative_pose holds two hands together: it goes with \"arm\": \"both\"",
            );
        }
        let arm = state.robot.arm(c.side()).clone();
        let unit = c.unit;
        let cartesian_path = req.path == PathKind::Cartesian;
        let profile = if cartesian_path {
            if req.profile.is_some_and(|p| p != ProfileName::TimeOptimal) {
                errors.push(
                    "/profile",
                    "a Cartesian path is timed time-optimally: leave profile out or say time_optimal",
                );
            }
            ProfileName::TimeOptimal
        } else {
            req.profile.unwrap_or_default()
        };
        let time_optimal = profile == ProfileName::TimeOptimal && !cartesian_path;
        errors.only(!time_optimal && req.max_deviation.is_some(), "/max_deviation", TIME_OPTIMAL);
        errors.only(!time_optimal && req.effort_limits, "/effort_limits", TIME_OPTIMAL);
        req.check_path_fields(&mut errors);
        let max_deviation = time_optimal.then(|| req.max_deviation_rad(unit, &mut errors));
        let cartesian = if cartesian_path {
            parse_cartesian(&req, &arm, c.frame, unit, c.check_limits, &mut errors)
        } else {
            None
        };
        // The caps (and, for a joint path, the waypoints).
        let spec = if cartesian_path {
            errors.take(parse_caps(&arm, "", unit, req.max_acceleration.as_ref(), req.velocity_scale)).map(
                |limits| PlanSpec {
                    waypoints: Vec::new(),
                    waypoints_pointer: "/waypoints".into(),
                    profile: Profile::Quintic,
                    durations: None,
                    limits,
                    durations_pointer: "/durations".into(),
                },
            )
        } else {
            errors.take(parse_plan(
                &arm,
                "",
                c.frame,
                unit,
                c.check_limits,
                &req.waypoints,
                Some(profile),
                req.durations.as_ref(),
                req.max_acceleration.as_ref(),
                req.velocity_scale,
            ))
        };
        let tool = c.x_hand_tool;
        let seed = match &req.seed {
            Some(v) => errors.take(v.positions(|| "/seed".into(), &arm, unit, false)),
            None => Some(arm.mid_range()),
        };
        let (gravity, _) = parse_gravity_and_payload(&arm, c.frame, req.gravity, None, &mut errors);
        let payload = req.payload.as_ref().and_then(|p| errors.take(p.read(false))).and_then(|[one, _]| one);
        let dt = req.dt(&mut errors);
        let jerk_limit = match &req.jerk_limit {
            None => None,
            Some(_) if !time_optimal => {
                errors.only(true, "/jerk_limit", TIME_OPTIMAL);
                None
            }
            Some(j) => {
                errors.take(parse_per_joint(j, "/jerk_limit", &arm, unit.rad_per_unit(), "a jerk limit"))
            }
        };
        if let (Some(j), Some(spec)) = (&jerk_limit, &spec)
            && let Err(e) = smoothing::window_for(&spec.limits.acceleration, j)
        {
            errors.push("/jerk_limit", e.to_string());
        }
        let collisions = req.collisions.validate(
            &req.world,
            state,
            Some(c.side()),
            unit,
            c.check_limits,
            true,
            &mut errors,
        );
        errors.finish()?;
        let (Some(spec), Some(seed), Some(gravity)) = (spec, seed, gravity) else {
            return Err(ApiError::internal());
        };
        if cartesian_path && cartesian.is_none() {
            return Err(ApiError::internal());
        }
        let dynamics_model = dynamics_model(&arm, gravity, payload.as_ref())?;
        let chain = *arm.chain(c.model.into());
        let x_frame_base = arm.x_base_frame(c.frame.into()).inverse();
        Ok(OneOrBoth::One(Box::new(TrajectoryJob {
            format,
            arm,
            unit,
            spec,
            tool,
            seed,
            dt,
            dynamics_model,
            chain,
            x_frame_base,
            with_torques: req.include.contains(&TrajectoryInclude::Torques),
            with_path: req.include.contains(&TrajectoryInclude::Cartesian),
            with_joint_trajectory: req.include.contains(&TrajectoryInclude::JointTrajectory),
            arm_name: c.arm,
            frame: c.frame,
            model: c.model,
            profile,
            max_deviation,
            effort_limits: req.effort_limits,
            cartesian,
            jerk_limit,
            collisions,
        })))
    }

    fn answer(job: Self::Valid) -> Result<Reply, ApiError> {
        let job = match job {
            OneOrBoth::One(job) => *job,
            OneOrBoth::Both(b) => return both::answer(*b),
        };
        let (timed, stop_pair) = plan_job(&job)?;
        let collision = match &job.collisions {
            Some(c) => Some(check_collisions(c, &timed, &job.spec.limits, stop_pair.as_ref())?),
            None => None,
        };
        let TrajectoryJob {
            format,
            arm,
            unit,
            spec,
            tool,
            dt,
            dynamics_model,
            chain,
            x_frame_base,
            with_torques,
            with_path,
            with_joint_trajectory,
            arm_name,
            frame,
            model,
            profile,
            max_deviation,
            effort_limits,
            jerk_limit: job_jerk,
            ..
        } = job;
        let duration = timed.duration();
        check_sampling(duration, dt, "/dt", MAX_SAMPLES)?;
        let times = trajectory::sample_times(duration, dt);
        let (q, v, a) = timed.samples(&times);
        let effort = arm.limits.map(|l| l.effort);
        let torques: Option<Vec<JointVector>> = (with_torques || effort_limits).then(|| {
            (0..times.len()).map(|i| dynamics::rnea(&dynamics_model, &q[i], &v[i], &a[i])).collect()
        });
        let checked = torques.as_deref().filter(|_| effort_limits).map(|t| (t, &effort));
        let (peak_v, peak_a, within_limits) = timed.peaks(&spec.limits, &v, &a, checked);

        if format == OutputFormat::Csv {
            let (qu, vu, au) = (to_unit(&q, unit), to_unit(&v, unit), to_unit(&a, unit));
            let text = output::csv(&JOINT_NAMES, &times, &qu, &vu, &au);
            return Ok(Reply::Media("text/csv", text.into_bytes()));
        }
        if format != OutputFormat::Json {
            let (_, uv, ua) = rate_units(unit);
            let (qu, vu, au) = (to_unit(&q, unit), to_unit(&v, unit), to_unit(&a, unit));
            let lim = |f: &dyn Fn(usize) -> (Option<f64>, Option<f64>)| std::array::from_fn(f);
            let mut columns = vec![
                position_column(&arm, unit, &qu),
                Column {
                    name: "velocity",
                    unit: uv,
                    values: &vu,
                    limits: lim(&|k| {
                        let c = unit.from_rad(spec.limits.velocity[k]);
                        (c.is_finite().then_some(-c), c.is_finite().then_some(c))
                    }),
                    // velocity_scale × the URDF limit is a cap unless the scale is 1.
                    cap: (0..N_JOINTS).any(|k| spec.limits.velocity[k] != arm.limits[k].velocity),
                },
                Column {
                    name: "acceleration",
                    unit: ua,
                    values: &au,
                    limits: lim(&|k| {
                        let c = unit.from_rad(spec.limits.acceleration[k]);
                        (Some(-c), Some(c))
                    }),
                    // The URDF has no acceleration limits: max_acceleration or its default.
                    cap: true,
                },
            ];
            if let (Some(t), true) = (&torques, with_torques) {
                columns.push(torque_column(t, &effort));
            }
            let figure = Figure {
                title: format!(
                    "{} arm, {} {}trajectory through {} waypoints ({:.3} s)",
                    arm.side.as_str(),
                    profile.as_str(),
                    if matches!(timed, Timed::Line(_)) { "Cartesian " } else { "" },
                    timed.waypoints().len(),
                    duration
                ),
                joint_names: JOINT_NAMES,
                times: &times,
                columns,
            };
            return image_response(&figure, format);
        }

        let out = |v: &JointVector| JointsOut::from_rad(v, unit);
        let ee_in_frame = |x_base_ee: &Se3| x_frame_base * *x_base_ee;
        let hand_path = with_path.then(|| {
            q.iter()
                .map(|qi| {
                    PoseOut::from_se3(&ee_in_frame(&end_effector(hand_pose(&chain, qi), tool.as_ref())), unit)
                })
                .collect()
        });
        let joint_trajectory = with_joint_trajectory.then(|| {
            let columns: Vec<usize> = (0..N_JOINTS).collect();
            output::joint_trajectory(&arm.joint_names, &columns, &times, &q, &v, &a).into()
        });
        let waypoint_times = timed.waypoint_times();
        let mut notes = Vec::new();
        let mut limited_by = None;
        let mut fraction = None;
        let mut stopped_by = None;
        match &timed {
            Timed::Segments(_) => {}
            Timed::Optimal(tr) | Timed::Smoothed(Smoothed { base: tr, .. }) => {
                if effort_limits {
                    let stretches = effort_stretches(&tr.active_limits, |_| String::new(), &mut notes);
                    limited_by = Some(stretches.into_iter().map(|(_, s)| s).collect());
                }
            }
            Timed::Line(tr) => {
                fraction = Some(tr.fraction);
                stopped_by = tr.stop.map(|st| StoppedBy {
                    reason: st.reason.as_str().to_string(),
                    joint: match st.reason {
                        StopReason::JointLimit { joint } => Some(JOINT_NAMES[joint].to_string()),
                        _ => None,
                    },
                    waypoint: st.waypoint,
                    pointer: join_pointer("/waypoints", st.waypoint),
                    segment_fraction: st.segment_fraction,
                    pose: PoseOut::from_se3(&ee_in_frame(&st.reached), unit),
                    pair: match &stop_pair {
                        Some(ChordOutcome::Contact(p)) if st.reason == StopReason::Collision => {
                            Some(p.clone())
                        }
                        _ => None,
                    },
                });
            }
        }
        let smoothing = match (&timed, &job_jerk) {
            (Timed::Smoothed(sm), Some(j)) => {
                if effort_limits {
                    notes.push(
                        "jerk_limit: the smoothing keeps velocities and accelerations within their caps; torques \
                         stay near the time-optimal ones but are not guaranteed within the effort limits (see \
                         within_limits)"
                            .into(),
                    );
                }
                Some(SmoothingOut {
                    jerk_limit: out(j),
                    window: sm.window,
                    added_duration: sm.window * sm.base.profiles.len() as f64,
                    max_path_deviation: unit.from_rad(sm.deviation_bound()),
                })
            }
            _ => None,
        };
        let (collisions, collision_free) = CollisionAnswer::fields(collision, &mut notes);
        let effort_out = torques.as_ref().filter(|_| with_torques).map(|t| effort_report(&times, t, &effort));
        let resp = TrajectoryResponse {
            arm: arm_name,
            common: TrajectoryCommon {
                frame,
                model,
                units: Units::new(unit),
                profile,
                path: if matches!(timed, Timed::Line(_)) { PathKind::Cartesian } else { PathKind::Joint },
                max_deviation: max_deviation.map(|d| unit.from_rad(d)),
                fraction,
                notes,
                duration,
                dt,
                waypoint_times,
                within_limits,
                times,
                collisions,
                collision_free,
            },
            method: timed.method().map(|m| m.as_str().to_string()),
            stopped_by,
            limited_by,
            segment_durations: timed.segment_durations(),
            samples: TrajectorySamples {
                waypoints: timed.waypoints().iter().map(out).collect(),
                velocity_limits: out(&spec.limits.velocity),
                acceleration_limits: out(&spec.limits.acceleration),
                peak_velocity: out(&peak_v),
                peak_acceleration: out(&peak_a),
                positions: q.iter().map(out).collect(),
                velocities: v.iter().map(out).collect(),
                accelerations: a.iter().map(out).collect(),
                torques: torques
                    .as_ref()
                    .filter(|_| with_torques)
                    .map(|t| t.iter().map(JointsOut::from_array).collect()),
            },
            effort: effort_out,
            hand_path,
            joint_trajectory,
            smoothing,
        };
        Reply::json(&resp)
    }
}

/// The collision check of a planned trajectory, or the 422 of `on_collision: reject`. A
/// Cartesian path was checked chord by chord while it was planned (`stop_pair`: the pair that
/// stopped it); any other motion is checked at its own joint-speed bound (the closed-form peaks
/// of rest-to-rest scalings; the time-optimal profile's own bound, the smoothing's being no
/// larger).
fn check_collisions(
    c: &MotionCollisions,
    timed: &Timed,
    limits: &TimingLimits,
    stop_pair: Option<&ChordOutcome>,
) -> Result<CollisionAnswer, ApiError> {
    if let Timed::Line(tr) = timed {
        let budget = stop_pair == Some(&ChordOutcome::Cap);
        if let (Some(stop), Some(ChordOutcome::Contact(pair)), true) = (&tr.stop, stop_pair, c.reject)
            && stop.reason == StopReason::Collision
        {
            return Err(ApiError::invalid_field(
                join_pointer("/waypoints", stop.waypoint),
                format!(
                    "the line to waypoint {} meets a collision ({} with {}) after {:.1} % of it",
                    stop.waypoint,
                    pair[0],
                    pair[1],
                    100.0 * stop.segment_fraction
                ),
            ));
        }
        return Ok(CollisionAnswer {
            collisions: Vec::new(),
            collision_free: !budget,
            note: budget.then(|| {
                "the collision check reached its cap: the path stops there, not certified free".into()
            }),
            first_segment: None,
        });
    }
    let speed = timed.joint_speed_bound(&limits.velocity);
    c.check(timed.duration(), &speed, |t| timed.sample(t).0, |t| timed.segment_at(t))
}

/// The 422 of a time-optimal timing that failed; `name` names joint `k` of the path.
pub fn time_optimal_error(e: TimeOptimalError, name: &dyn Fn(usize) -> String) -> ApiError {
    use crate::trajectory::kunz_stilman_path::PathError;
    match e {
        TimeOptimalError::Path(PathError::BadMaxDeviation(_)) => {
            ApiError::invalid_field("/max_deviation", e.to_string())
        }
        TimeOptimalError::Path(PathError::NotFinite(i)) => {
            ApiError::invalid_field(join_pointer("/waypoints", i), e.to_string())
        }
        TimeOptimalError::Path(_) => ApiError::invalid_field("/waypoints", e.to_string()),
        TimeOptimalError::BadLimit { kind: "acceleration", .. } => {
            ApiError::invalid_field("/max_acceleration", e.to_string())
        }
        TimeOptimalError::BadLimit { .. } => ApiError::invalid_field("/velocity_scale", e.to_string()),
        TimeOptimalError::StaticGravity { segment, joint, torque, limit } => {
            let mut detail = format!(
                "on the segment from waypoint {segment} to {}, {}'s gravity torque at rest reaches {torque:.2} N·m, \
                 above its effort limit {limit:.2} N·m: no timing can hold it",
                segment + 1,
                name(joint)
            );
            if joint % N_JOINTS == 1 {
                detail.push_str(&format!(" ({S1_SPRING_NOTE}; the real robot may hold this pose)"));
            }
            ApiError::invalid_field(join_pointer("/waypoints", segment), detail)
        }
        TimeOptimalError::Infeasible { segment } => {
            ApiError::invalid_field(join_pointer("/waypoints", segment), e.to_string())
        }
        TimeOptimalError::Integration(_) => {
            tracing::error!(error = %e, "time-optimal integration failed");
            ApiError::invalid_field(
                "/waypoints",
                "the time-optimal timing of this path failed; try another max_deviation",
            )
        }
    }
}

/// Plans the job's trajectory (IK of pose waypoints, then the timing). CPU-bound.
fn plan_job(job: &TrajectoryJob) -> Result<(Timed, Option<ChordOutcome>), ApiError> {
    if let Some(cj) = &job.cartesian {
        let spec = CartesianSpec {
            chain: &job.chain,
            limits: &job.arm.limits,
            x_hand_tool: job.tool,
            start: cj.start,
            waypoints: &cj.waypoints,
            max_linear_speed: cj.steps.linear_speed,
            max_angular_speed: cj.steps.angular_speed,
            joint_velocity: job.spec.limits.velocity,
            joint_acceleration: job.spec.limits.acceleration,
            resolution: cj.steps.resolution,
            angular_resolution: cj.steps.angular_resolution,
            deadline: Instant::now() + CARTESIAN_BUDGET,
        };
        let (planned, stop) = match &job.collisions {
            Some(c) => c.with_chords(&cj.start, |hook| cartesian::plan_cartesian(&spec, hook)),
            None => (cartesian::plan_cartesian(&spec, &mut |_| false), None),
        };
        return planned.map(|t| (Timed::Line(t), stop)).map_err(|e| match e {
            cartesian::CartesianError::TooManySamples(_) => {
                ApiError::invalid_field("/resolution", e.to_string())
            }
            cartesian::CartesianError::NoWaypoints => ApiError::invalid_field("/waypoints", e.to_string()),
            cartesian::CartesianError::BadParameter(name) => {
                ApiError::invalid_field(join_pointer("", name), e.to_string())
            }
            cartesian::CartesianError::Timing => ApiError::internal(),
        });
    }
    let Some(max_deviation) = job.max_deviation else {
        return resolve_and_plan(&job.arm, &job.chain, job.tool.as_ref(), job.seed, &job.spec)
            .map(|t| (Timed::Segments(t), None));
    };
    let joints = resolve_waypoints(&job.arm, &job.chain, job.tool.as_ref(), job.seed, &job.spec)?;
    let limits = Limits { velocity: job.spec.limits.velocity, acceleration: job.spec.limits.acceleration };
    let settings = Settings::default();
    let tr = if job.effort_limits {
        let dynamics = RigidBodyPath::new(job.dynamics_model);
        let effort = Effort { dynamics: &dynamics, limits: job.arm.limits.map(|l| l.effort) };
        time_optimal::time_optimal_reachability(&joints, max_deviation, &limits, Some(&effort), &settings)
    } else {
        time_optimal::time_optimal(&joints, max_deviation, &limits, &settings)
    };
    let tr = tr.map_err(|e| time_optimal_error(e, &|k| JOINT_NAMES[k].to_string()))?;
    Ok((
        match &job.jerk_limit {
            Some(j) => {
                let window = smoothing::window_for(&limits.acceleration, j)
                    .map_err(|e| ApiError::invalid_field("/jerk_limit", e.to_string()))?;
                Timed::Smoothed(Smoothed::new(tr, window, &limits.acceleration))
            }
            None => Timed::Optimal(tr),
        },
        None,
    ))
}
