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

use std::time::Instant;

use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use super::{
    CARTESIAN, CARTESIAN_BUDGET, EffortReport, JointTrajectoryOut, LimitStretch, MAX_POSE_WAYPOINTS,
    MAX_SAMPLES, MAX_WAYPOINTS, OutputFormat, PathKind, ProfileName, TIME_OPTIMAL, TIME_OPTIMAL_NO_DURATIONS,
    TrajectoryCommon, TrajectoryInclude, TrajectoryRequest, TrajectorySamplesPerArm, check_durations,
    check_sampling, effort_report, effort_stretches, parse_caps, parse_gravity, pose_waypoint,
    time_optimal_error, to_unit,
};
use crate::api::AppState;
use crate::api::dynamics::dynamics_model;
use crate::api::endpoint::Reply;
use crate::api::error::{ApiError, Errors};
use crate::api::ik::both::{JointsPerArm, PoseErrorOut, PosesPerArm};
use crate::api::motion_collisions::{CollisionAnswer, MotionCollisions};
use crate::api::wire::pointer::join as join_pointer;
use crate::api::wire::{AngleUnit, BothArmsName, Common, JointInput, JointsOut, PoseOut, Units, parse_pose};
use crate::kinematics::dual::carry::{CarryProblem, InStepProblem, Sampling};
use crate::kinematics::dual::ik::{AcceptAll, ArmOptions};
use crate::kinematics::dual::{ArmPair, DUAL_JOINTS, DualJointVector, arms, join, split};
use crate::kinematics::fk::{end_effector, hand_pose};
use crate::kinematics::ik::Tolerance;
use crate::math::Se3;
use crate::model::{JointVector, N_JOINTS};
use crate::model::{KinematicModel, Robot, Side};
use crate::trajectory::both_arms::{self, BothArmsTrajectory, CartesianCaps};
use crate::trajectory::both_arms::{CarryTiming, Pace};
use crate::trajectory::time_optimal::{BothArms, PathDynamics, RigidBodyPath, Settings};
use crate::trajectory::{Profile, TimingLimits};

crate::api::endpoint::one_or_both_answer! {
    /// The answer of `/trajectory` as JSON: one arm's, or with `"arm": "both"` each arm's part keyed
    /// by arm.
    TrajectoryAnswer = super::TrajectoryResponse | TrajectoryBothResponse
}

/// Where and why a both-arm Cartesian path stops short.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct BothStoppedBy {
    /// `joint_limit`, `singularity`, `jump`, `collision` or `deadline`.
    pub reason: String,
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

/// Both arms' values of a 14-vector, in `unit`.
fn per_arm(v: &DualJointVector, unit: AngleUnit) -> JointsPerArm {
    let q = split(v);
    JointsPerArm { left: JointsOut::from_rad(&q.left, unit), right: JointsOut::from_rad(&q.right, unit) }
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
    // Smoothing is for one arm (not yet for both as one path).
    if req.jerk_limit.is_some() {
        errors.push("/jerk_limit", "jerk_limit is for one arm: not yet with \"arm\": \"both\"");
    }
    let not_both = |errors: &mut Errors, given: bool, pointer: &str, why: &str| {
        if given {
            errors.push(pointer, format!("{} does not apply with \"arm\": \"both\": {why}", &pointer[1..]));
        }
    };
    not_both(
        &mut errors,
        req.seed.is_some(),
        "/seed",
        "joint waypoints are joints of both arms (Cartesian paths start from start)",
    );
    if matches!(format, OutputFormat::Svg | OutputFormat::Png) {
        errors.push("/format", "a plot shows one arm; with \"arm\": \"both\" ask for json or csv");
    }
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
        let start = match &req.start {
            Some(v) => both_joints(&v.to_value(), "/start", robot, unit, c.check_limits, &mut errors),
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
                } else if let Some(x) = pose_waypoint(w, &ptr, &x_base_frame.left, unit, &mut errors) {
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
                let l = pose_waypoint(
                    &map["left"],
                    &join_pointer(&ptr, "left"),
                    &x_base_frame.left,
                    unit,
                    &mut errors,
                );
                let r = pose_waypoint(
                    &map["right"],
                    &join_pointer(&ptr, "right"),
                    &x_base_frame.right,
                    unit,
                    &mut errors,
                );
                if let (Some(l), Some(r)) = (l, r) {
                    waypoints.push(ArmPair::new(l, r));
                }
            }
            start.map(|q| BothPath::InStep { start: split(&q), waypoints })
        }
    } else {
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
            } else if let Some(q) = both_joints(w, &ptr, robot, unit, c.check_limits, &mut errors) {
                waypoints.push(q);
            }
        }
        let max_deviation = req.max_deviation_rad(unit, &mut errors);
        if let Some(d) = &req.durations {
            if profile_name == ProfileName::TimeOptimal {
                errors.push("/durations", TIME_OPTIMAL_NO_DURATIONS);
            } else {
                check_durations(d, req.waypoints.len(), "/durations", &mut errors);
            }
        }
        Some(BothPath::Joint {
            waypoints,
            profile: profile_name.scaling(),
            durations: req.durations.clone(),
            max_deviation,
        })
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

/// Plans, samples and writes the answer.
pub fn answer(job: TrajectoryBothJob) -> Result<Reply, ApiError> {
    let kin = arms(&job.robot, job.model);
    let mut opts = ArmPair::new(ArmOptions::new(kin.left.limits), ArmOptions::new(kin.right.limits));
    opts.left.x_hand_tool = job.tools.left;
    opts.right.x_hand_tool = job.tools.right;
    let deadline = Instant::now() + CARTESIAN_BUDGET;
    let carry_error = |e: crate::kinematics::dual::carry::CarryError| {
        use crate::kinematics::dual::carry::CarryError;
        match e {
            CarryError::TooManySamples { .. } => ApiError::invalid_field("/resolution", e.to_string()),
            CarryError::StartOffRelativePose { .. } => ApiError::invalid_field("/start", e.to_string()),
            CarryError::BadSampling => ApiError::invalid_field("/resolution", e.to_string()),
        }
    };
    // A Cartesian path's timing: `None` is time-optimal along its samples.
    let profile = job.profile_name.scaling();
    // Each arm's URDF effort limits \[N·m\] (left s0…w2, then right).
    let effort: DualJointVector =
        join(&job.robot.left.limits.map(|l| l.effort), &job.robot.right.limits.map(|l| l.effort));
    let names = both_arms::joint_names();
    let full_name = |k: usize| names[k].as_str();
    let (tr, max_deviation) = match &job.path {
        BothPath::Joint { waypoints, profile: Some(p), durations, .. } => (
            both_arms::joint_space(waypoints, *p, durations.as_deref(), &job.limits)
                .map_err(|e| ApiError::invalid_field("/durations", e.to_string()))?,
            None,
        ),
        BothPath::Joint { waypoints, profile: None, max_deviation, .. } => {
            let effort = job.dynamics.as_ref().filter(|_| job.effort_limits).map(|d| (d, effort));
            (
                both_arms::time_optimal(waypoints, *max_deviation, &job.limits, effort, &Settings::default())
                    .map_err(|e| time_optimal_error(e, &|k| full_name(k).to_string()))?,
                Some(*max_deviation),
            )
        }
        BothPath::Carry { start, waypoints, x_left_right } => {
            let problem = CarryProblem {
                start: *start,
                waypoints,
                x_left_right: Some(*x_left_right),
                arm: opts,
                sampling: job.sampling,
                tolerance: Tolerance::default(),
                deadline,
            };
            (
                both_arms::carry(&kin, &problem, &AcceptAll, profile, &job.limits, &job.caps)
                    .map_err(carry_error)?,
                None,
            )
        }
        BothPath::InStep { start, waypoints } => {
            let problem = InStepProblem {
                start: *start,
                waypoints,
                arm: opts,
                sampling: job.sampling,
                tolerance: Tolerance::default(),
                deadline,
            };
            (
                both_arms::in_step(&kin, &problem, &AcceptAll, profile, &job.limits, &job.caps)
                    .map_err(carry_error)?,
                None,
            )
        }
    };
    let duration = tr.duration();
    check_sampling(duration, job.dt, "/dt", MAX_SAMPLES)?;
    let collision = match &job.collisions {
        Some(c) => Some(check_collisions(c, &tr, &job.limits)?),
        None => None,
    };
    let s = both_arms::sample(&tr, job.dt, MAX_SAMPLES).ok_or_else(ApiError::internal)?;
    let unit = job.unit;
    if job.format == OutputFormat::Csv {
        let su = both_arms::Sampled {
            times: s.times.clone(),
            q: to_unit(&s.q, unit),
            v: to_unit(&s.v, unit),
            a: to_unit(&s.a, unit),
        };
        return Ok(Reply::Media("text/csv", su.csv().into_bytes()));
    }
    // Each sample's torques, each arm's from its own model \[N·m\].
    let torques: Option<Vec<DualJointVector>> = job
        .dynamics
        .as_ref()
        .map(|d| (0..s.times.len()).map(|i| d.torques(&s.q[i], &s.v[i], &s.a[i])).collect());
    let checked = torques.as_deref().filter(|_| job.effort_limits).map(|t| (t, &effort));
    let (peak_v, peak_a, within_limits) = job.limits.measured_peaks(&s.v, &s.a, checked);
    let frame = job.common.frame.into();
    let x_frame_base = ArmPair::new(
        job.robot.left.x_base_frame(frame).inverse(),
        job.robot.right.x_base_frame(frame).inverse(),
    );
    let hand_path = job.with_path.then(|| {
        s.q.iter()
            .map(|q| {
                let qs = split(q);
                let x = ArmPair::new(
                    end_effector(hand_pose(kin.left.chain, &qs.left), job.tools.left.as_ref()),
                    end_effector(hand_pose(kin.right.chain, &qs.right), job.tools.right.as_ref()),
                );
                PosesPerArm {
                    left: PoseOut::from_se3(&(x_frame_base.left * x.left), unit),
                    right: PoseOut::from_se3(&(x_frame_base.right * x.right), unit),
                }
            })
            .collect()
    });
    let joint_trajectory = job.with_joint_trajectory.then(|| {
        let jt = s.joint_trajectories();
        JointTrajectoryPerArm { left: jt.left.into(), right: jt.right.into() }
    });
    let (fraction, stopped_by, max_relative_error) = match &tr {
        BothArmsTrajectory::Segments(_) | BothArmsTrajectory::Optimal(_) => (None, None, None),
        BothArmsTrajectory::Path(t) => {
            let stop = t.path.stopped_by.map(|st| BothStoppedBy {
                reason: st.reason.as_str().to_string(),
                waypoint: st.segment,
                pointer: join_pointer("/waypoints", st.segment),
                segment_fraction: st.segment_fraction,
            });
            let rel = t
                .path
                .max_relative_error
                .map(|e| PoseErrorOut { position: e.position, orientation: unit.from_rad(e.orientation) });
            (Some(t.path.fraction), stop, rel)
        }
    };
    let mut notes = Vec::new();
    if let BothArmsTrajectory::Path(t) = &tr
        && let CarryTiming::Scaling(timed) = &t.timing
        && let Some(pace) = timed.paced_by
    {
        notes.push(pace_note(job.profile_name, pace, t.path.samples.len(), &full_name));
    }
    let (collisions, collision_free) = CollisionAnswer::fields(collision, &mut notes);
    let mut limited_by = None;
    if let (true, BothArmsTrajectory::Optimal(t)) = (job.effort_limits, &tr) {
        let mut per_arm = LimitStretchesPerArm { left: Vec::new(), right: Vec::new() };
        for (k, stretch) in effort_stretches(&t.active_limits, |k| format!("{} ", full_name(k)), &mut notes) {
            if k < N_JOINTS { per_arm.left.push(stretch) } else { per_arm.right.push(stretch) }
        }
        limited_by = Some(per_arm);
    }
    let effort_out = torques.as_ref().filter(|_| job.with_torques).map(|t| {
        let (l, r): (Vec<JointVector>, Vec<JointVector>) =
            t.iter().map(split).map(|p| (p.left, p.right)).unzip();
        let e = split(&effort);
        EffortPerArm {
            left: effort_report(&s.times, &l, &e.left),
            right: effort_report(&s.times, &r, &e.right),
        }
    });
    let torques_out = torques
        .as_ref()
        .filter(|_| job.with_torques)
        .map(|t| t.iter().map(|tau| per_arm(tau, AngleUnit::Rad)).collect());
    let resp = TrajectoryBothResponse {
        arm: BothArmsName::Both,
        common: TrajectoryCommon {
            frame: job.common.frame,
            model: job.common.model,
            units: Units::new(unit),
            profile: job.profile_name,
            path: if matches!(tr, BothArmsTrajectory::Path(_)) {
                PathKind::Cartesian
            } else {
                PathKind::Joint
            },
            max_deviation: max_deviation.map(|d| unit.from_rad(d)),
            fraction,
            notes,
            duration,
            dt: job.dt,
            waypoint_times: tr.waypoint_times(),
            within_limits,
            times: s.times,
            collisions,
            collision_free,
        },
        stopped_by,
        max_relative_error,
        samples: TrajectorySamplesPerArm {
            waypoints: tr.waypoints().iter().map(|w| per_arm(w, unit)).collect(),
            velocity_limits: per_arm(&job.limits.velocity, unit),
            acceleration_limits: per_arm(&job.limits.acceleration, unit),
            peak_velocity: per_arm(&peak_v, unit),
            peak_acceleration: per_arm(&peak_a, unit),
            positions: s.q.iter().map(|v| per_arm(v, unit)).collect(),
            velocities: s.v.iter().map(|v| per_arm(v, unit)).collect(),
            accelerations: s.a.iter().map(|v| per_arm(v, unit)).collect(),
            torques: torques_out,
        },
        effort: effort_out,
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
