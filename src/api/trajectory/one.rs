//! `POST /trajectory` for one arm: validation into a [`TrajectoryJob`], planning (joint
//! waypoints, time-optimal with its smoothing, or a Cartesian line) and the answer (JSON, CSV or a
//! plot). The wire shape is in the parent module; the fields shared with both arms and
//! `/simulate` are read by [`super::fields`].

use std::time::Instant;

use super::convert::{Heading, csv_reply, effort_out, report_error};
use super::fields::{
    CartesianSteps, PlanSpec, Rate, effort_stretches, image_response, parse_caps, parse_gravity_and_payload,
    parse_per_joint, parse_plan, pose_waypoint, position_column, rate_column, resolve_and_plan,
    resolve_waypoints, time_optimal_error, to_unit, torque_column,
};
use super::{
    CARTESIAN_BUDGET, MAX_POSE_WAYPOINTS, MAX_SAMPLES, OutputFormat, PathKind, ProfileName, SmoothingOut,
    StoppedBy, TIME_OPTIMAL, TrajectoryCommon, TrajectoryInclude, TrajectoryRequest, TrajectoryResponse,
    TrajectorySamples,
};
use crate::api::AppState;
use crate::api::dynamics::dynamics_model;
use crate::api::endpoint::Reply;
use crate::api::error::{ApiError, Errors};
use crate::api::motion_collisions::{ChordOutcome, CollisionAnswer, MotionCollisions};
use crate::api::wire::pointer::join as join_pointer;
use crate::api::wire::{AngleUnit, ArmName, Common, FrameName, JointsOut, ModelName, PoseOut};
use crate::dynamics::DynamicsModel;
use crate::math::Se3;
use crate::model::{Arm, Chain, JOINT_NAMES, JointVector, N_JOINTS};
use crate::plot::timeseries::Figure;
use crate::trajectory::cartesian::{self, CartesianSpec, StopReason};
use crate::trajectory::report::{self, PathStop, ReportSpec, StopCause, TrajectoryReport};
use crate::trajectory::smoothing::{self, Smoothed};
use crate::trajectory::time_optimal::{Effort, RigidBodyPath, Settings};
use crate::trajectory::timed::Timed;
use crate::trajectory::{Profile, TimingLimits};

/// What a Cartesian request asks for, validated (poses in the chain's base frame).
pub struct CartesianJob {
    start: JointVector,
    waypoints: Vec<Se3>,
    steps: CartesianSteps,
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

/// Validates a one-arm `/trajectory` request (the common options already read into `c`).
pub fn validate(
    req: TrajectoryRequest,
    state: &AppState,
    c: Common,
    format: OutputFormat,
    mut errors: Errors,
) -> Result<TrajectoryJob, ApiError> {
    if req.relative_pose.is_some() {
        errors
            .push("/relative_pose", "relative_pose holds two hands together: it goes with \"arm\": \"both\"");
    }
    let arm = c.robot(&state.robot).arm(c.side()).clone();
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
        Some(j) => errors.take(parse_per_joint(j, "/jerk_limit", &arm, unit.rad_per_unit(), "a jerk limit")),
    };
    if let (Some(j), Some(spec)) = (&jerk_limit, &spec)
        && let Err(e) = smoothing::window_for(&spec.limits.acceleration, j)
    {
        errors.push("/jerk_limit", e.to_string());
    }
    let collisions =
        req.collisions.validate(&req.world, state, Some(c.side()), unit, c.check_limits, true, &mut errors);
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
    Ok(TrajectoryJob {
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
    })
}

/// Plans, reports ([`report::report`]: samples, torques, peaks) and converts the report into
/// the answer (JSON, CSV or a plot).
pub fn answer(job: TrajectoryJob) -> Result<Reply, ApiError> {
    let (timed, stop_pair) = plan_job(&job)?;
    let collision = match &job.collisions {
        Some(c) => Some(check_collisions(c, &timed, &job.spec.limits, stop_pair.as_ref())?),
        None => None,
    };
    let dynamics = RigidBodyPath::new(job.dynamics_model);
    let effort = Effort { dynamics: &dynamics, limits: job.arm.limits.map(|l| l.effort) };
    let spec = ReportSpec {
        limits: job.spec.limits,
        dt: job.dt,
        max_samples: MAX_SAMPLES,
        effort: (job.with_torques || job.effort_limits).then_some(&effort),
        effort_bounds_timing: job.effort_limits,
    };
    let r = report::report(&timed, &spec).map_err(report_error)?;
    match job.format {
        OutputFormat::Csv => Ok(csv_reply(&JOINT_NAMES, &r, job.unit)),
        OutputFormat::Json => json_answer(&job, r, collision, stop_pair.as_ref()),
        _ => plot(&job, &r),
    }
}

/// The plot of a report: time against position, velocity, acceleration (and torque) with the
/// limits and caps drawn.
fn plot(job: &TrajectoryJob, r: &TrajectoryReport<N_JOINTS>) -> Result<Reply, ApiError> {
    let (arm, unit, limits) = (&job.arm, job.unit, &job.spec.limits);
    let (qu, vu, au) =
        (to_unit(&r.positions, unit), to_unit(&r.velocities, unit), to_unit(&r.accelerations, unit));
    let mut columns = vec![
        position_column(arm, unit, &qu),
        // velocity_scale × the URDF limit is a cap unless the scale is 1.
        rate_column(
            Rate::Velocity,
            unit,
            &vu,
            &limits.velocity,
            (0..N_JOINTS).any(|k| limits.velocity[k] != arm.limits[k].velocity),
        ),
        // The URDF has no acceleration limits: max_acceleration or its default.
        rate_column(Rate::Acceleration, unit, &au, &limits.acceleration, true),
    ];
    let effort = arm.limits.map(|l| l.effort);
    if let (Some(t), true) = (&r.torques, job.with_torques) {
        columns.push(torque_column(t, &effort));
    }
    let figure = Figure {
        title: format!(
            "{} arm, {} {}trajectory through {} waypoints ({:.3} s)",
            arm.side.as_str(),
            job.profile.as_str(),
            if r.path.is_some() { "Cartesian " } else { "" },
            r.waypoints.len(),
            r.duration
        ),
        joint_names: JOINT_NAMES,
        times: &r.times,
        columns,
    };
    image_response(&figure, job.format)
}

/// The JSON answer of a report: its fields in `unit`, the hand path in `frame`, the notes.
fn json_answer(
    job: &TrajectoryJob,
    r: TrajectoryReport<N_JOINTS>,
    collision: Option<CollisionAnswer>,
    stop_pair: Option<&ChordOutcome>,
) -> Result<Reply, ApiError> {
    let unit = job.unit;
    let in_frame = |x_base_ee: &Se3| PoseOut::from_se3(&(job.x_frame_base * *x_base_ee), unit);
    let hand_path = job.with_path.then(|| {
        report::hand_path(&job.chain, job.tool.as_ref(), &r.positions).iter().map(in_frame).collect()
    });
    let joint_trajectory =
        job.with_joint_trajectory.then(|| r.joint_trajectory(&job.arm.joint_names, 0..N_JOINTS).into());
    let mut notes = Vec::new();
    let limited_by = (r.limited_by.as_ref()).map(|active| {
        effort_stretches(active, |_| String::new(), &mut notes).into_iter().map(|(_, s)| s).collect()
    });
    let stopped_by = match r.path.and_then(|p| p.stop) {
        Some(st) => Some(stopped_by(&st, stop_pair, in_frame).ok_or_else(ApiError::internal)?),
        None => None,
    };
    let smoothing = match (&r.smoothing, &job.jerk_limit) {
        (Some(sm), Some(j)) => {
            if job.effort_limits {
                notes.push(JERK_EFFORT_NOTE.into());
            }
            Some(SmoothingOut {
                jerk_limit: JointsOut::from_rad(j, unit),
                window: sm.window,
                added_duration: sm.added_duration,
                max_path_deviation: unit.from_rad(sm.max_path_deviation),
            })
        }
        _ => None,
    };
    let collision_fields = CollisionAnswer::fields(collision, &mut notes);
    let heading = Heading {
        frame: job.frame,
        model: job.model,
        unit,
        profile: job.profile,
        max_deviation: job.max_deviation,
    };
    let resp = TrajectoryResponse {
        arm: job.arm_name,
        common: TrajectoryCommon::from_report(&r, &heading, notes, collision_fields),
        method: r.method.map(|m| m.as_str().to_string()),
        stopped_by,
        limited_by,
        samples: TrajectorySamples::from_report(&r, &job.spec.limits, unit, job.with_torques),
        effort: r.effort.as_ref().filter(|_| job.with_torques).map(|e| effort_out(e, 0..N_JOINTS)),
        segment_durations: r.segment_durations,
        hand_path,
        joint_trajectory,
        smoothing,
    };
    Reply::json(&resp)
}

/// What the answer says when a jerk limit smooths an effort-limited timing.
const JERK_EFFORT_NOTE: &str = "jerk_limit: the smoothing keeps velocities and accelerations within their \
     caps; torques stay near the time-optimal ones but are not guaranteed within the effort limits (see \
     within_limits)";

/// Where and why a Cartesian line stopped short, as the answer shows it (`None`: not a line's
/// stop); `in_frame` writes a base-frame pose in `frame`.
fn stopped_by(
    st: &PathStop,
    stop_pair: Option<&ChordOutcome>,
    in_frame: impl Fn(&Se3) -> PoseOut,
) -> Option<StoppedBy> {
    let (StopCause::Line(reason), Some(reached)) = (st.reason, st.reached) else { return None };
    Some(StoppedBy {
        reason: reason.into(),
        joint: match reason {
            StopReason::JointLimit { joint } => Some(JOINT_NAMES[joint].to_string()),
            _ => None,
        },
        waypoint: st.waypoint,
        pointer: join_pointer("/waypoints", st.waypoint),
        segment_fraction: st.segment_fraction,
        pose: in_frame(&reached),
        pair: match stop_pair {
            Some(ChordOutcome::Contact(p)) if reason == StopReason::Collision => Some(p.clone()),
            _ => None,
        },
    })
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
            Some(c) => c.with_chords(&cj.start, |hook| cartesian::plan_cartesian(&spec, hook))?,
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
    let limits = job.spec.limits;
    let dynamics = RigidBodyPath::new(job.dynamics_model);
    let effort = Effort { dynamics: &dynamics, limits: job.arm.limits.map(|l| l.effort) };
    let effort = job.effort_limits.then_some(&effort);
    let tr = report::time_optimal_timing(&joints, max_deviation, &limits, effort, &Settings::default())
        .map_err(|e| time_optimal_error(e, &|k| JOINT_NAMES[k].to_string()))?;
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
