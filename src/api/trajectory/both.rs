//! `POST /trajectory` with `"arm": "both"`: both arms timed as one 14-joint path, so they start
//! and arrive together. Joint waypoints are both arms' joints (14 numbers, `{"left", "right"}`
//! or a JointState); every profile applies (`quintic`, `cubic`, `trapezoidal`, `time_optimal`).
//! `"path": "cartesian"` from `start` (both arms' joints): with `relative_pose` (the right
//! end-effector in the left one's frame) the waypoints are poses of the left end-effector, the
//! carried object's frame, and the right one follows at the relative pose; without it the
//! waypoints are `{"left": pose, "right": pose}` and each hand follows its own line, in step. A
//! Cartesian path is timed time-optimally along its samples (`profile` left out or
//! `time_optimal`: as one arm's line, by reachability analysis within the joint limits and both
//! hands' Cartesian caps), or by one rest-to-rest scaling of the whole path (`quintic`, `cubic`,
//! `trapezoidal`: every joint paced by the path's largest derivatives anywhere along it). `include: ["torques"]` adds each arm's inverse-dynamics torques
//! (its own rigid-body model, `gravity`, its hand's `payload`); `effort_limits` keeps them within
//! the URDF effort limits in the time-optimal timing. The answer keys each arm's part by arm;
//! `joint_trajectory` is one JointTrajectory per limb, CSV has both arms' columns.
//!
//! The core is [`crate::trajectory::both_arms`]; this file reads the request into it and writes
//! its answer.

use std::ops::Range;
use std::time::Instant;

use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use super::convert::{Heading, csv_reply, effort_out, report_error};
use super::{
    CARTESIAN, CARTESIAN_BUDGET, EffortReport, JointTrajectoryOut, LimitStretch, MAX_POSE_WAYPOINTS,
    MAX_SAMPLES, MAX_WAYPOINTS, OutputFormat, PathKind, ProfileName, TIME_OPTIMAL, TIME_OPTIMAL_NO_DURATIONS,
    TrajectoryCommon, TrajectoryInclude, TrajectoryRequest, TrajectorySamplesPerArm, check_durations,
    effort_stretches, parse_caps, parse_gravity, pose_waypoint, time_optimal_error,
};
use crate::api::AppState;
use crate::api::dynamics::dynamics_model;
use crate::api::endpoint::Reply;
use crate::api::error::{ApiError, Errors};
use crate::api::ik::both::{PoseErrorOut, PosesPerArm};
use crate::api::motion_collisions::{CollisionAnswer, MotionCollisions};
use crate::api::wire::pointer::join as join_pointer;
use crate::api::wire::{AngleUnit, BothArmsName, Common, JointInput, PoseOut, parse_pose};
use crate::kinematics::dual::carry::{
    CarryError, CarryProblem, InStepProblem, Sampling, StopReason as CarryStopReason,
};
use crate::kinematics::dual::ik::{AcceptAll, ArmOptions};
use crate::kinematics::dual::{ArmKinematics, ArmPair, DUAL_JOINTS, DualJointVector, arms, join, split};
use crate::kinematics::ik::Tolerance;
use crate::math::Se3;
use crate::model::N_JOINTS;
use crate::model::{KinematicModel, Robot, Side};
use crate::trajectory::both_arms::{self, BothArmsTrajectory, CartesianCaps, Pace};
use crate::trajectory::report::{self, PathStop, ReportSpec, StopCause, TrajectoryReport};
use crate::trajectory::time_optimal::{BothArms, Effort, RigidBodyPath, Settings};
use crate::trajectory::{Profile, TimingLimits};

crate::api::endpoint::one_or_both_answer! {
    /// The answer of `/trajectory` as JSON: one arm's, or with `"arm": "both"` each arm's part keyed
    /// by arm.
    TrajectoryAnswer = super::TrajectoryResponse | TrajectoryBothResponse
}

/// Why a both-arm Cartesian path stops short.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BothStopReasonName {
    /// A sample did not converge with a joint at its limit.
    JointLimit,
    /// A sample did not converge inside the limits (a singularity or the workspace's edge).
    Singularity,
    /// Consecutive samples differ by more than the largest joint step.
    Jump,
    /// The collision check refused a sample.
    Collision,
    /// The time budget ran out.
    Deadline,
}

impl BothStopReasonName {
    /// Every value, in the document's order.
    pub const ALL: [Self; 5] =
        [Self::JointLimit, Self::Singularity, Self::Jump, Self::Collision, Self::Deadline];
}

fn both_stop_reason_schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
    let description = "`joint_limit`, `singularity`, `jump`, `collision` or `deadline`.";
    super::convert::enum_schema(&BothStopReasonName::ALL, description)
}

impl From<CarryStopReason> for BothStopReasonName {
    fn from(r: CarryStopReason) -> Self {
        match r {
            CarryStopReason::JointLimit => Self::JointLimit,
            CarryStopReason::Singularity => Self::Singularity,
            CarryStopReason::Jump => Self::Jump,
            CarryStopReason::Collision => Self::Collision,
            CarryStopReason::Deadline => Self::Deadline,
        }
    }
}

/// Where and why a both-arm Cartesian path stops short.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct BothStoppedBy {
    /// `joint_limit`, `singularity`, `jump`, `collision` or `deadline`.
    #[schema(schema_with = both_stop_reason_schema)]
    pub reason: BothStopReasonName,
    /// The waypoint the unfinished line leads to.
    pub waypoint: usize,
    /// JSON Pointer to that waypoint.
    pub pointer: String,
    /// The share of that line achieved, in \[0, 1).
    pub segment_fraction: f64,
}

/// One JointTrajectory per limb (Baxter's action servers take one each).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct JointTrajectoryPerArm {
    /// The left limb's (`left_s0` …).
    pub left: JointTrajectoryOut,
    /// The right limb's (`right_s0` …).
    pub right: JointTrajectoryOut,
}

/// A both-arm trajectory, each arm's part keyed by arm.
#[serde_with::skip_serializing_none]
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct TrajectoryBothResponse {
    /// `both`.
    pub arm: BothArmsName,
    /// Frame, model, units, the timing, the sample times, collisions (against each other, the
    /// body, the head, `obstacles`, `attached`).
    #[serde(flatten)]
    pub common: TrajectoryCommon,
    /// `cartesian`: where and why the path stops short (absent when `fraction` is 1).
    pub stopped_by: Option<BothStoppedBy>,
    /// `cartesian` with `relative_pose`: the largest error of the relative pose over the IK
    /// samples, in the left end-effector's frame.
    pub max_relative_error: Option<PoseErrorOut>,
    /// The waypoints, the caps, the peaks and the samples, each arm's keyed by arm.
    #[serde(flatten)]
    pub samples: TrajectorySamplesPerArm,
    /// With `include: ["cartesian"]`: both end-effector poses at each sample, each in its arm's
    /// `frame`.
    pub hand_path: Option<Vec<PosesPerArm>>,
    /// With `include: ["joint_trajectory"]`: one ROS 1 JointTrajectory per limb (radians).
    pub joint_trajectory: Option<JointTrajectoryPerArm>,
    /// With `include: ["torques"]`: each arm's torques against its effort limits.
    pub effort: Option<EffortPerArm>,
    /// With `effort_limits`: where an effort limit bounds the timing, per arm.
    pub limited_by: Option<LimitStretchesPerArm>,
}

/// Each arm's torques against its effort limits.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct EffortPerArm {
    /// The left arm's.
    pub left: EffortReport,
    /// The right arm's.
    pub right: EffortReport,
}

/// Each arm's stretches of time during which one of its joints' limits bounds the timing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct LimitStretchesPerArm {
    /// The left arm's (short joint names).
    pub left: Vec<LimitStretch>,
    /// The right arm's.
    pub right: Vec<LimitStretch>,
}

/// What a both-arm path is.
enum BothPath {
    /// Through joint waypoints, rest to rest (`Some(profile)`) or time-optimal (`None`).
    Joint {
        waypoints: Vec<DualJointVector>,
        profile: Option<Profile>,
        durations: Option<Vec<f64>>,
        max_deviation: f64,
    },
    /// The carry: the left end-effector's poses (base frame), the right one at `x_left_right`.
    Carry { start: ArmPair<crate::model::JointVector>, waypoints: Vec<Se3>, x_left_right: Se3 },
    /// Each hand along its own lines (base frame).
    InStep { start: ArmPair<crate::model::JointVector>, waypoints: Vec<ArmPair<Se3>> },
}

/// The validated both-arm trajectory request.
pub struct TrajectoryBothJob {
    format: OutputFormat,
    robot: std::sync::Arc<Robot>,
    model: KinematicModel,
    unit: AngleUnit,
    common: Common,
    profile_name: ProfileName,
    path: BothPath,
    limits: TimingLimits<DUAL_JOINTS>,
    caps: CartesianCaps,
    sampling: Sampling,
    tools: ArmPair<Option<Se3>>,
    dt: f64,
    with_path: bool,
    with_joint_trajectory: bool,
    /// `include: ["torques"]`.
    with_torques: bool,
    /// `effort_limits`: the time-optimal timing keeps each arm's torques within its URDF limits.
    effort_limits: bool,
    /// Each arm's rigid-body model, with torques or effort limits.
    dynamics: Option<BothArms>,
    /// With `check_collisions`.
    collisions: Option<MotionCollisions>,
}

/// Both arms' joints at `pointer`: both must be given.
fn both_joints(
    v: &Value,
    pointer: &str,
    robot: &Robot,
    unit: AngleUnit,
    check_limits: bool,
    errors: &mut Errors,
) -> Option<DualJointVector> {
    let b = errors.take(JointInput::Json(v.clone()).both_positions(
        || pointer.into(),
        robot,
        unit,
        check_limits,
    ))?;
    match (b.left, b.right) {
        (Some(l), Some(r)) => Some(join(&l, &r)),
        (l, _) => {
            let missing = if l.is_none() { "left" } else { "right" };
            errors.push(
                pointer,
                format!("a both-arm trajectory needs both arms' joints here: \"{missing}\" is missing"),
            );
            None
        }
    }
}

/// The joint caps of both arms: `max_acceleration` one number, one joint vector for both arms,
/// or `{"left", "right"}`.
fn caps(
    req: &TrajectoryRequest,
    robot: &Robot,
    unit: AngleUnit,
    errors: &mut Errors,
) -> Option<TimingLimits<DUAL_JOINTS>> {
    let keyed = req.max_acceleration.as_ref().map(|m| m.to_value()).and_then(|v| match v.into_owned() {
        Value::Object(map) if !map.is_empty() && map.keys().all(|k| k == "left" || k == "right") => Some(map),
        _ => None,
    });
    let mut one = |side: Side| {
        let key = if side == Side::Left { "left" } else { "right" };
        let (input, base) = match &keyed {
            Some(map) => {
                (map.get(key).map(|v| JointInput::Json(v.clone())), format!("/max_acceleration/{key}"))
            }
            None => (req.max_acceleration.clone(), "/max_acceleration".to_string()),
        };
        let r = parse_caps(robot.arm(side), "", unit, input.as_ref(), req.velocity_scale).map_err(|e| {
            e.into_iter()
                .map(|mut f| {
                    if let Some(rest) = f.pointer.strip_prefix("/max_acceleration") {
                        f.pointer = format!("{base}{rest}");
                    }
                    f
                })
                .collect()
        });
        errors.take(r)
    };
    // Both arms' caps are read before either is given up on, so that every error is reported.
    let (l, r) = (one(Side::Left), one(Side::Right));
    let (l, r) = (l?, r?);
    Some(TimingLimits {
        velocity: join(&l.velocity, &r.velocity),
        acceleration: join(&l.acceleration, &r.acceleration),
    })
}

/// Refuses what is for one arm only: `jerk_limit`, `seed` and a plot.
fn refuse_one_arm_fields(req: &TrajectoryRequest, format: OutputFormat, errors: &mut Errors) {
    // Smoothing is for one arm (not yet for both as one path).
    if req.jerk_limit.is_some() {
        errors.push("/jerk_limit", "jerk_limit is for one arm: not yet with \"arm\": \"both\"");
    }
    if req.seed.is_some() {
        errors.push(
            "/seed",
            "seed does not apply with \"arm\": \"both\": joint waypoints are joints of both arms (Cartesian \
             paths start from start)",
        );
    }
    if matches!(format, OutputFormat::Svg | OutputFormat::Png) {
        errors.push("/format", "a plot shows one arm; with \"arm\": \"both\" ask for json or csv");
    }
}

/// Validates a both-arm `/trajectory` request (the common options already read into `c`).
pub fn validate(
    req: TrajectoryRequest,
    state: &AppState,
    c: Common,
    format: OutputFormat,
    mut errors: Errors,
) -> Result<TrajectoryBothJob, ApiError> {
    let robot = &state.robot;
    let unit = c.unit;
    refuse_one_arm_fields(&req, format, &mut errors);
    let cartesian = req.path == PathKind::Cartesian;
    // A Cartesian path is timed time-optimally along its samples unless a rest-to-rest profile
    // is asked for.
    let profile_name =
        req.profile.unwrap_or(if cartesian { ProfileName::TimeOptimal } else { ProfileName::default() });
    let time_optimal = profile_name == ProfileName::TimeOptimal && !cartesian;
    errors.only(!time_optimal && req.max_deviation.is_some(), "/max_deviation", TIME_OPTIMAL);
    if req.effort_limits && (cartesian || profile_name != ProfileName::TimeOptimal) {
        errors.push(
            "/effort_limits",
            "effort_limits applies to \"profile\": \"time_optimal\" on a joint path only",
        );
    }
    let with_torques = req.include.contains(&TrajectoryInclude::Torques);
    // Each arm's rigid-body model (gravity in the axes of its `frame`, its hand's payload), for
    // the torques and the effort limits.
    let gravity = ArmPair::new(
        errors.take(parse_gravity(
            req.gravity,
            "/gravity",
            &robot.left.x_base_frame(c.frame.into()).rotation,
        )),
        // The same vector turned into the other arm's axes: its errors are the left one's.
        parse_gravity(req.gravity, "/gravity", &robot.right.x_base_frame(c.frame.into()).rotation).ok(),
    );
    let payload = match &req.payload {
        Some(p) => errors.take(p.read(true)),
        None => Some([None, None]),
    };
    errors.only(!cartesian && req.relative_pose.is_some(), "/relative_pose", CARTESIAN);
    req.check_path_fields(&mut errors);
    let max_pointer_waypoints = if cartesian { MAX_POSE_WAYPOINTS } else { MAX_WAYPOINTS };
    if req.waypoints.len() > max_pointer_waypoints {
        errors.push(
            "/waypoints",
            format!(
                "at most {max_pointer_waypoints} waypoints (the server's cap), found {}",
                req.waypoints.len()
            ),
        );
        return Err(ApiError::invalid(errors.0));
    }
    let frame = c.frame.into();
    let x_base_frame = ArmPair::new(robot.left.x_base_frame(frame), robot.right.x_base_frame(frame));
    let steps = req.cartesian_steps(unit, &mut errors);
    let caps_cartesian =
        CartesianCaps { linear_speed: steps.linear_speed, angular_speed: steps.angular_speed };
    let sampling = Sampling {
        max_step: steps.resolution,
        max_angle_step: steps.angular_resolution,
        max_samples: MAX_SAMPLES,
        ..Sampling::default()
    };
    let path = if cartesian {
        cartesian_path(&req, robot, &c, &x_base_frame, &mut errors)
    } else {
        joint_path(&req, robot, &c, profile_name, &mut errors)
    };
    let limits = caps(&req, robot, unit, &mut errors);
    let collisions =
        req.collisions.validate(&req.world, state, None, unit, c.check_limits, true, &mut errors);
    let dt = req.dt(&mut errors);
    errors.finish()?;
    let (Some(path), Some(limits), Some(gl), Some(gr), Some([pl, pr])) =
        (path, limits, gravity.left, gravity.right, payload)
    else {
        return Err(ApiError::internal());
    };
    let dynamics = (with_torques || req.effort_limits)
        .then(|| -> Result<BothArms, ApiError> {
            Ok(BothArms {
                left: RigidBodyPath::new(dynamics_model(&robot.left, gl, pl.as_ref())?),
                right: RigidBodyPath::new(dynamics_model(&robot.right, gr, pr.as_ref())?),
            })
        })
        .transpose()?;
    Ok(TrajectoryBothJob {
        format,
        robot: robot.clone(),
        model: c.model.into(),
        unit,
        common: c,
        profile_name,
        path,
        limits,
        caps: caps_cartesian,
        sampling,
        tools: ArmPair::new(c.tools[0], c.tools[1]),
        dt,
        with_path: req.include.contains(&TrajectoryInclude::Cartesian),
        with_joint_trajectory: req.include.contains(&TrajectoryInclude::JointTrajectory),
        with_torques,
        effort_limits: req.effort_limits,
        dynamics,
        collisions,
    })
}

/// The Cartesian path of a both-arm request: `start`, and with `relative_pose` the left
/// end-effector's poses (a carry), else `{"left": pose, "right": pose}` waypoints (in step);
/// poses into each arm's base frame by `x_base_frame`.
fn cartesian_path(
    req: &TrajectoryRequest,
    robot: &Robot,
    c: &Common,
    x_base_frame: &ArmPair<Se3>,
    errors: &mut Errors,
) -> Option<BothPath> {
    let unit = c.unit;

    let start = match &req.start {
        Some(v) => both_joints(&v.to_value(), "/start", robot, unit, c.check_limits, errors),
        None => {
            errors.push("/start", "a Cartesian path needs the joints both arms start from, \"start\"");
            None
        }
    };
    if req.waypoints.is_empty() {
        errors.push("/waypoints", "a Cartesian path needs at least 1 waypoint after start");
    }
    let relative =
        req.relative_pose.as_ref().and_then(|p| errors.take(parse_pose(p, "/relative_pose", unit)));
    if req.relative_pose.is_some() {
        let mut waypoints = Vec::with_capacity(req.waypoints.len());
        for (i, w) in req.waypoints.iter().enumerate() {
            let ptr = join_pointer("/waypoints", i);
            let keyed = w.as_object().is_some_and(|m| m.contains_key("left") || m.contains_key("right"));
            if keyed {
                errors.push(&ptr, "with relative_pose a waypoint is the left end-effector's pose (the right hand follows at relative_pose), not a pose per hand");
            } else if let Some(x) = pose_waypoint(w, &ptr, &x_base_frame.left, unit, errors) {
                waypoints.push(x);
            }
        }
        match (start, relative) {
            (Some(q), Some(x_left_right)) => {
                Some(BothPath::Carry { start: split(&q), waypoints, x_left_right })
            }
            _ => None,
        }
    } else {
        let mut waypoints = Vec::with_capacity(req.waypoints.len());
        for (i, w) in req.waypoints.iter().enumerate() {
            let ptr = join_pointer("/waypoints", i);
            let Some(map) = w.as_object().filter(|m| m.contains_key("left") && m.contains_key("right"))
            else {
                errors.push(&ptr, "without relative_pose a both-arm Cartesian waypoint is {\"left\": pose, \"right\": pose}");
                continue;
            };
            for k in map.keys().filter(|k| *k != "left" && *k != "right") {
                errors.push(
                    join_pointer(&ptr, k.as_str()),
                    format!("a waypoint is keyed by arm (\"left\", \"right\"), not \"{k}\""),
                );
            }
            let l =
                pose_waypoint(&map["left"], &join_pointer(&ptr, "left"), &x_base_frame.left, unit, errors);
            let r =
                pose_waypoint(&map["right"], &join_pointer(&ptr, "right"), &x_base_frame.right, unit, errors);
            if let (Some(l), Some(r)) = (l, r) {
                waypoints.push(ArmPair::new(l, r));
            }
        }
        start.map(|q| BothPath::InStep { start: split(&q), waypoints })
    }
}

/// The joint path of a both-arm request: both arms' joint waypoints, the profile's fields.
fn joint_path(
    req: &TrajectoryRequest,
    robot: &Robot,
    c: &Common,
    profile_name: ProfileName,
    errors: &mut Errors,
) -> Option<BothPath> {
    let unit = c.unit;

    if req.waypoints.len() < 2 {
        errors.push(
            "/waypoints",
            format!("a trajectory needs at least 2 waypoints, found {}", req.waypoints.len()),
        );
    }
    let mut waypoints = Vec::with_capacity(req.waypoints.len());
    for (i, w) in req.waypoints.iter().enumerate() {
        let ptr = join_pointer("/waypoints", i);
        if w.as_object().is_some_and(|m| m.contains_key("pose")) {
            errors.push(&ptr, "with \"arm\": \"both\" a joint waypoint is both arms' joints; poses go with \"path\": \"cartesian\"");
        } else if let Some(q) = both_joints(w, &ptr, robot, unit, c.check_limits, errors) {
            waypoints.push(q);
        }
    }
    let max_deviation = req.max_deviation_rad(unit, errors);
    if let Some(d) = &req.durations {
        if profile_name == ProfileName::TimeOptimal {
            errors.push("/durations", TIME_OPTIMAL_NO_DURATIONS);
        } else {
            check_durations(d, req.waypoints.len(), "/durations", errors);
        }
    }
    Some(BothPath::Joint {
        waypoints,
        profile: profile_name.scaling(),
        durations: req.durations.clone(),
        max_deviation,
    })
}

/// The collision check of a planned both-arm trajectory at its joint-speed bound, or the 422 of
/// `on_collision: reject` at the segment of the first contact.
fn check_collisions(
    c: &MotionCollisions,
    tr: &BothArmsTrajectory,
    limits: &TimingLimits<DUAL_JOINTS>,
) -> Result<CollisionAnswer, ApiError> {
    let speed = tr.joint_speed_bound(&limits.velocity);
    c.check_both(tr.duration(), &speed, |t| tr.sample(t).q, |t| tr.segment_at(t))
}

/// Plans, reports ([`report::report`]: samples, each arm's torques, peaks) and converts the
/// report into the answer (JSON or CSV).
pub fn answer(job: TrajectoryBothJob) -> Result<Reply, ApiError> {
    let kin = arms(&job.robot, job.model);
    let tr = plan(&job, &kin)?;
    report::check_sample_count(tr.duration(), job.dt, MAX_SAMPLES).map_err(report_error)?;
    let collision = match &job.collisions {
        Some(c) => Some(check_collisions(c, &tr, &job.limits)?),
        None => None,
    };
    let effort = job.dynamics.as_ref().map(|d| Effort { dynamics: d, limits: effort_limits(&job.robot) });
    let spec = ReportSpec {
        limits: job.limits,
        dt: job.dt,
        max_samples: MAX_SAMPLES,
        effort: effort.as_ref(),
        effort_bounds_timing: job.effort_limits,
    };
    let r = report::report(&tr, &spec).map_err(report_error)?;
    if job.format == OutputFormat::Csv {
        let names = both_arms::joint_names();
        return Ok(csv_reply(&std::array::from_fn(|k| names[k].as_str()), &r, job.unit));
    }
    json_answer(&job, &kin, r, collision)
}

/// Each arm's URDF effort limits \[N·m\] (left s0…w2, then right).
fn effort_limits(robot: &Robot) -> DualJointVector {
    join(&robot.left.limits.map(|l| l.effort), &robot.right.limits.map(|l| l.effort))
}

/// Plans the job's both-arm trajectory (the IK of a Cartesian path, then the timing).
/// CPU-bound.
fn plan(job: &TrajectoryBothJob, kin: &ArmPair<ArmKinematics<'_>>) -> Result<BothArmsTrajectory, ApiError> {
    let mut opts = ArmPair::new(ArmOptions::new(kin.left.limits), ArmOptions::new(kin.right.limits));
    opts.left.x_hand_tool = job.tools.left;
    opts.right.x_hand_tool = job.tools.right;
    let deadline = Instant::now() + CARTESIAN_BUDGET;
    let carry_error = |e: CarryError| match e {
        CarryError::TooManySamples { .. } => ApiError::invalid_field("/resolution", e.to_string()),
        CarryError::StartOffRelativePose { .. } => ApiError::invalid_field("/start", e.to_string()),
        CarryError::BadSampling => ApiError::invalid_field("/resolution", e.to_string()),
    };
    // A Cartesian path's timing: `None` is time-optimal along its samples.
    let profile = job.profile_name.scaling();
    let (sampling, tolerance) = (job.sampling, Tolerance::default());
    match &job.path {
        BothPath::Joint { waypoints, profile: Some(p), durations, .. } => {
            both_arms::joint_space(waypoints, *p, durations.as_deref(), &job.limits)
                .map_err(|e| ApiError::invalid_field("/durations", e.to_string()))
        }
        BothPath::Joint { waypoints, profile: None, max_deviation, .. } => {
            let effort =
                job.dynamics.as_ref().filter(|_| job.effort_limits).map(|d| (d, effort_limits(&job.robot)));
            let names = both_arms::joint_names();
            both_arms::time_optimal(waypoints, *max_deviation, &job.limits, effort, &Settings::default())
                .map_err(|e| time_optimal_error(e, &|k| names[k].clone()))
        }
        BothPath::Carry { start, waypoints, x_left_right } => {
            let x_left_right = Some(*x_left_right);
            let problem = CarryProblem {
                start: *start,
                waypoints,
                x_left_right,
                arm: opts,
                sampling,
                tolerance,
                deadline,
            };
            both_arms::carry(kin, &problem, &AcceptAll, profile, &job.limits, &job.caps).map_err(carry_error)
        }
        BothPath::InStep { start, waypoints } => {
            let problem =
                InStepProblem { start: *start, waypoints, arm: opts, sampling, tolerance, deadline };
            both_arms::in_step(kin, &problem, &AcceptAll, profile, &job.limits, &job.caps)
                .map_err(carry_error)
        }
    }
}

/// The JSON answer of a both-arm report: its fields in `unit`, each arm's keyed by arm, the hand
/// paths in each arm's `frame`, the notes.
fn json_answer(
    job: &TrajectoryBothJob,
    kin: &ArmPair<ArmKinematics<'_>>,
    r: TrajectoryReport<DUAL_JOINTS>,
    collision: Option<CollisionAnswer>,
) -> Result<Reply, ApiError> {
    let unit = job.unit;
    let names = both_arms::joint_names();
    let full_name = |k: usize| names[k].as_str();
    let frame = job.common.frame.into();
    let x_frame_base = ArmPair::new(
        job.robot.left.x_base_frame(frame).inverse(),
        job.robot.right.x_base_frame(frame).inverse(),
    );
    let hand_path = job.with_path.then(|| {
        (report::hand_paths(kin, &job.tools, &r.positions).iter())
            .map(|x| PosesPerArm {
                left: PoseOut::from_se3(&(x_frame_base.left * x.left), unit),
                right: PoseOut::from_se3(&(x_frame_base.right * x.right), unit),
            })
            .collect()
    });
    let joint_trajectory = job.with_joint_trajectory.then(|| {
        let limb = |k: Range<usize>| r.joint_trajectory(&names[k.clone()], k).into();
        JointTrajectoryPerArm { left: limb(0..N_JOINTS), right: limb(N_JOINTS..DUAL_JOINTS) }
    });
    let stopped_by = match r.path.and_then(|p| p.stop) {
        Some(PathStop { reason: StopCause::Carry(reason), waypoint, segment_fraction, .. }) => {
            let pointer = join_pointer("/waypoints", waypoint);
            Some(BothStoppedBy { reason: reason.into(), waypoint, pointer, segment_fraction })
        }
        Some(_) => return Err(ApiError::internal()),
        None => None,
    };
    let max_relative_error = (r.path.and_then(|p| p.max_relative_error))
        .map(|e| PoseErrorOut { position: e.position, orientation: unit.from_rad(e.orientation) });
    let mut notes = Vec::new();
    if let Some(path) = r.path
        && let Some(pace) = path.paced_by
    {
        notes.push(pace_note(job.profile_name, pace, path.samples, &full_name));
    }
    let collision_fields = CollisionAnswer::fields(collision, &mut notes);
    let limited_by = r.limited_by.as_ref().map(|active| {
        let mut per_arm = LimitStretchesPerArm { left: Vec::new(), right: Vec::new() };
        for (k, stretch) in effort_stretches(active, |k| format!("{} ", full_name(k)), &mut notes) {
            if k < N_JOINTS { per_arm.left.push(stretch) } else { per_arm.right.push(stretch) }
        }
        per_arm
    });
    let effort = (r.effort.as_ref().filter(|_| job.with_torques)).map(|e| EffortPerArm {
        left: effort_out(e, 0..N_JOINTS),
        right: effort_out(e, N_JOINTS..DUAL_JOINTS),
    });
    let max_deviation = match &job.path {
        BothPath::Joint { profile: None, max_deviation, .. } => Some(*max_deviation),
        _ => None,
    };
    let heading = Heading {
        frame: job.common.frame,
        model: job.common.model,
        unit,
        profile: job.profile_name,
        max_deviation,
    };
    let resp = TrajectoryBothResponse {
        arm: BothArmsName::Both,
        common: TrajectoryCommon::from_report(&r, &heading, notes, collision_fields),
        stopped_by,
        max_relative_error,
        samples: TrajectorySamplesPerArm::from_report(&r, &job.limits, unit, job.with_torques),
        effort,
        limited_by,
        hand_path,
        joint_trajectory,
    };
    Reply::json(&resp)
}

/// What sets the pace of a Cartesian path timed by one rest-to-rest `profile`, in words.
fn pace_note<'a>(
    profile: ProfileName,
    pace: Pace,
    samples: usize,
    name: &dyn Fn(usize) -> &'a str,
) -> String {
    let what = match pace {
        Pace::HandSpeed => {
            "the hands' Cartesian speed caps (max_linear_speed, max_angular_speed)".to_string()
        }
        Pace::Velocity { joint, sample } => {
            format!(
                "{}'s velocity limit where the path moves it fastest (sample {sample} of {samples})",
                name(joint)
            )
        }
        Pace::Curvature { joint, sample } => format!(
            "{}'s acceleration limit where the path bends it most (sample {sample} of {samples})",
            name(joint)
        ),
        Pace::Acceleration { joint, sample } => format!(
            "{}'s acceleration limit where the path moves it fastest (sample {sample} of {samples})",
            name(joint)
        ),
    };
    format!(
        "\"profile\": \"{}\" times the whole Cartesian path by one rest-to-rest scaling, paced everywhere \
         by {what}; leave profile out (or say time_optimal) to time it along its samples",
        profile.as_str()
    )
}
