//! The trajectory fields that the one-arm and both-arm `/trajectory` and `/simulate`'s
//! `trajectory` read and write alike: the waypoints and caps of a plan, gravity, `dt` and the
//! sample cap, the Cartesian steps, the effort report and notes, the plot columns, and the 422s of
//! a failed timing.

use serde_json::Value;

use super::{
    CARTESIAN, DEFAULT_ANGULAR_RESOLUTION, DEFAULT_DT, DEFAULT_MAX_ACCELERATION, DEFAULT_MAX_ANGULAR_SPEED,
    DEFAULT_MAX_DEVIATION, DEFAULT_MAX_LINEAR_SPEED, DEFAULT_RESOLUTION, LimitStretch, MAX_GRAVITY,
    MAX_POSE_WAYPOINTS, MAX_WAYPOINTS, MIN_DT, MIN_RESOLUTION, OutputFormat, PathKind, ProfileName,
    S1_SPRING_NOTE, TIME_OPTIMAL_NO_DURATIONS, TrajectoryRequest,
};
use crate::api::dynamics::{PayloadIn, parse_payload_at};
use crate::api::endpoint::Reply;
use crate::api::error::{ApiError, Errors, FieldError};
use crate::api::wire::joints::{json_kind, parse_joint_positions};
use crate::api::wire::pointer::join as join_pointer;
use crate::api::wire::words::serde_detail;
use crate::api::wire::{AngleUnit, FrameName, JointInput, PoseIn, Quantity, parse_pose};
use crate::dynamics;
use crate::math::{Mat3, Se3, Vec3};
use crate::model::{Arm, Chain, JOINT_NAMES, JointVector, N_JOINTS};
use crate::plot::ImageFormat;
use crate::plot::timeseries::{Column, Figure};
use crate::trajectory::time_optimal::{ActiveLimit, LimitKind, TimeOptimalError};
use crate::trajectory::waypoints::{Waypoint, solve_waypoints};
use crate::trajectory::{self, PlanError, Profile, TimingLimits, Trajectory};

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
        JointInput::Array(_) | JointInput::Arms(_) | JointInput::Json(Value::Array(_) | Value::Object(_)) => {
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
            (l.joint, LimitStretch { joint, kind: l.kind.into(), from: l.from, to: l.to })
        })
        .collect()
}

/// The unit strings of positions, velocities and accelerations.
fn rate_units(unit: AngleUnit) -> (&'static str, &'static str, &'static str) {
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

/// Which rate a plot column shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rate {
    /// Joint velocities.
    Velocity,
    /// Joint accelerations.
    Acceleration,
}

/// The plot column of joint velocities or accelerations `values` (already in `unit`) with
/// `±bound_rad` \[rad/s or rad/s²\] drawn (none where a bound is infinite); `cap`: the bounds are
/// caps of the request or the server rather than the URDF's limits.
pub fn rate_column<'a>(
    rate: Rate,
    unit: AngleUnit,
    values: &'a [JointVector],
    bound_rad: &JointVector,
    cap: bool,
) -> Column<'a> {
    let (_, velocity, acceleration) = rate_units(unit);
    let (name, unit_name) = match rate {
        Rate::Velocity => ("velocity", velocity),
        Rate::Acceleration => ("acceleration", acceleration),
    };
    Column {
        name,
        unit: unit_name,
        values,
        limits: std::array::from_fn(|k| {
            let c = unit.from_rad(bound_rad[k]);
            (c.is_finite().then_some(-c), c.is_finite().then_some(c))
        }),
        cap,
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
