//! `POST /trajectory`: a time-scaled joint trajectory through waypoints, sampled every `dt`,
//! optionally with its inverse-dynamics torques and the hand path, or plotted.
//!
//! Waypoints are joint vectors or `{"pose": …}` items; a pose is solved by the numeric IK from
//! the previous waypoint (the first from `seed`, default mid-range), so the arm takes the
//! solution nearest to where it already is. Timing and profiles are described in
//! [`crate::trajectory`].
//!
//! This file is the endpoint's wire shape: the request, the answers and the handler. [`one`] and
//! [`both`] validate and answer one arm's and both arms' requests; [`fields`] reads the fields they
//! and `/simulate`'s `trajectory` share.

pub mod both;
pub mod convert;
pub mod fields;
pub mod one;

pub use fields::*;

use std::time::Duration;

use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use super::AppState;
use super::dynamics::PayloadOrPerArmIn;
use super::endpoint::{Endpoint, OneOrBoth, Reply};
use super::error::{ApiError, Errors};
use super::ik::both::JointsPerArm;
use super::motion_collisions::{CollisionOut, MotionCollisionOptions};
pub use super::wire::format::OutputFormat;
use super::wire::format::{JSON_PICTURE_OR_CSV, choose};
use super::wire::joints::JointsOrBothArms;
use super::wire::world::WorldOptions;
use super::wire::{
    AngleUnit, ArmName, CommonOptions, FrameName, JointInput, JointVectorSchema, JointsOut, ModelName,
    PoseIn, PoseOut, Takes, Units,
};
use crate::kinematics::dual::DUAL_JOINTS;
use crate::model::N_JOINTS;
use crate::trajectory::cartesian::StopReason as LineStopReason;
use crate::trajectory::output;
use crate::trajectory::report::TrajectoryReport;
use crate::trajectory::time_optimal::LimitKind;
use crate::trajectory::{Profile, TimingLimits};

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
    /// path. A Cartesian path is timed time-optimally within its caps (default); with `"arm":
    /// "both"` a rest-to-rest profile may instead time the whole Cartesian path by one scaling.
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

/// Which limit bounds the timing on a stretch.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LimitKindName {
    /// A joint's effort limit.
    Effort,
    /// A joint's acceleration limit.
    Acceleration,
}

impl LimitKindName {
    /// Every value, in the document's order.
    pub const ALL: [Self; 2] = [Self::Effort, Self::Acceleration];
}

fn limit_kind_schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
    convert::enum_schema(&LimitKindName::ALL, "`\"effort\"` or `\"acceleration\"`.")
}

impl From<LimitKind> for LimitKindName {
    fn from(k: LimitKind) -> Self {
        match k {
            LimitKind::Effort => Self::Effort,
            LimitKind::Acceleration => Self::Acceleration,
        }
    }
}

/// Why one arm's Cartesian path stops short.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReasonName {
    /// The IK cannot follow the line without passing a joint's limit.
    JointLimit,
    /// The line passes (too near) a singularity.
    Singularity,
    /// A joint step larger than the Cartesian step allows.
    Jump,
    /// The line leaves the reachable workspace.
    Unreachable,
    /// The collision check refused a sample.
    Collision,
    /// The time budget ran out.
    Timeout,
}

impl StopReasonName {
    /// Every value, in the document's order.
    pub const ALL: [Self; 6] =
        [Self::JointLimit, Self::Singularity, Self::Jump, Self::Unreachable, Self::Collision, Self::Timeout];
}

fn stop_reason_schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
    let description = "`joint_limit`, `singularity`, `jump`, `unreachable`, `collision` or `timeout`.";
    convert::enum_schema(&StopReasonName::ALL, description)
}

impl From<LineStopReason> for StopReasonName {
    fn from(r: LineStopReason) -> Self {
        match r {
            LineStopReason::JointLimit { .. } => Self::JointLimit,
            LineStopReason::Singularity => Self::Singularity,
            LineStopReason::Jump => Self::Jump,
            LineStopReason::Unreachable => Self::Unreachable,
            LineStopReason::Collision => Self::Collision,
            LineStopReason::Timeout => Self::Timeout,
        }
    }
}

/// A stretch of time during which a joint's limit bounds the timing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct LimitStretch {
    /// Short joint name.
    pub joint: String,
    /// `"effort"` or `"acceleration"`.
    #[schema(schema_with = limit_kind_schema)]
    pub kind: LimitKindName,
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
    #[schema(schema_with = stop_reason_schema)]
    pub reason: StopReasonName,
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
    /// Time scaling of every segment: a rest-to-rest profile, or `time_optimal` (also every
    /// Cartesian path, unless both arms ask for a rest-to-rest profile).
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
    ($($(#[$doc:meta])* $name:ident of $j:ty, $n:expr, by $out:path;)*) => {$(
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

        impl $name {
            /// The waypoints, the caps `limits` \[rad/s, rad/s²\], the peaks and the samples of
            /// `report`, in `unit`; its torques (N·m) with `with_torques`. What any answer with a
            /// timed trajectory (`/trajectory`, a planner's) fills these fields with.
            pub fn from_report(
                report: &TrajectoryReport<$n>,
                limits: &TimingLimits<$n>,
                unit: AngleUnit,
                with_torques: bool,
            ) -> Self {
                let out = |v: &[f64; $n]| $out(v, unit);
                let all = |vs: &[[f64; $n]]| vs.iter().map(out).collect();
                Self {
                    waypoints: all(&report.waypoints),
                    velocity_limits: out(&limits.velocity),
                    acceleration_limits: out(&limits.acceleration),
                    peak_velocity: out(&report.peak_velocity),
                    peak_acceleration: out(&report.peak_acceleration),
                    positions: all(&report.positions),
                    velocities: all(&report.velocities),
                    accelerations: all(&report.accelerations),
                    torques: (report.torques.as_ref().filter(|_| with_torques))
                        .map(|t| t.iter().map(|tau| $out(tau, AngleUnit::Rad)).collect()),
                }
            }
        }
    )*};
}

trajectory_samples! {
    /// The waypoints, the caps, the peaks and the samples of one arm's trajectory.
    TrajectorySamples of JointsOut, N_JOINTS, by JointsOut::from_rad;
    /// The waypoints, the caps, the peaks and the samples of a both-arm trajectory, each arm's
    /// keyed by arm.
    TrajectorySamplesPerArm of JointsPerArm, DUAL_JOINTS, by convert::per_arm;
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

/// `POST /trajectory` as an [`Endpoint`].
pub struct TrajectoryOp;

impl Endpoint for TrajectoryOp {
    const TAKES: Takes = Takes { both_arms: true, calibration: true, ..Takes::ONE_ARM };
    type Request = TrajectoryRequest;
    type Valid = OneOrBoth<Box<one::TrajectoryJob>, both::TrajectoryBothJob>;

    fn validate(req: Self::Request, state: &AppState, accept: Option<&str>) -> Result<Self::Valid, ApiError> {
        let format = choose(req.format, accept, JSON_PICTURE_OR_CSV)?;
        let mut errors = Errors::default();
        let c = req.common.validate(Self::TAKES, &mut errors);
        if c.both {
            both::validate(req, state, c, format, errors).map(|b| OneOrBoth::Both(Box::new(b)))
        } else {
            one::validate(req, state, c, format, errors).map(|j| OneOrBoth::One(Box::new(j)))
        }
    }

    fn answer(job: Self::Valid) -> Result<Reply, ApiError> {
        match job {
            OneOrBoth::One(job) => one::answer(*job),
            OneOrBoth::Both(b) => both::answer(*b),
        }
    }
}
