//! `POST /trajectory`: a time-scaled joint trajectory through waypoints, sampled every `dt`,
//! optionally with its inverse-dynamics torques and the hand path, or plotted.
//!
//! Waypoints are joint vectors or `{"pose": …}` items; a pose is solved by the numeric IK from
//! the previous waypoint (the first from `seed`, default mid-range), so the arm takes the
//! solution nearest to where it already is. Timing and profiles are described in
//! [`crate::trajectory`].

use std::time::{Duration, Instant};

use axum::extract::State;
use axum::http::{HeaderMap, header};
use axum::response::Response;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use super::AppState;
use super::dynamics::{PayloadIn, parse_payload};
use super::endpoint::{Endpoint, Reply, post};
use super::error::{ApiError, BodyErrors, Errors, FieldError, Problem};
use super::extract::JsonObjectBytes;
pub use super::wire::format::OutputFormat;
use super::wire::format::{JSON_OR_PICTURE, choose};
use super::wire::joints::{json_kind, parse_joint_positions, parse_joint_values};
use super::wire::pointer::join as join_pointer;
use super::wire::{
    AngleUnit, ArmName, CommonOptions, FrameName, JointInput, JointVectorSchema, JointsOut, ModelName,
    PoseIn, PoseOut, Quantity, Takes, Units, parse_pose,
};
use crate::dynamics::{self, DynamicsModel};
use crate::kinematics::fk::hand_pose;
use crate::kinematics::ik::{IkProblem, IkStatus, numeric};
use crate::math::{Mat3, Se3, Vec3};
use crate::model::{Arm, Chain, JOINT_NAMES, JointVector, N_JOINTS};
use crate::plot::ImageFormat;
use crate::plot::timeseries::{Column, Figure};
use crate::trajectory::{self, PlanError, Profile, TimingLimits, Trajectory};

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
/// IK time budget of one pose waypoint.
pub const IK_BUDGET_PER_WAYPOINT: Duration = Duration::from_millis(200);
/// IK time budget of all the pose waypoints of one request.
pub const IK_BUDGET_TOTAL: Duration = Duration::from_secs(2);
/// Largest accepted gravity magnitude \[m/s²\].
pub const MAX_GRAVITY: f64 = 100.0;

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
}

impl From<ProfileName> for Profile {
    fn from(p: ProfileName) -> Profile {
        match p {
            ProfileName::Quintic => Profile::Quintic,
            ProfileName::Cubic => Profile::Cubic,
            ProfileName::Trapezoidal => Profile::Trapezoidal,
        }
    }
}

/// Extra outputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum TrajectoryInclude {
    /// Inverse-dynamics torques along the path (RNEA, URDF inertias) and effort-limit checks.
    Torques,
    /// The end-effector (hand or tool) pose along the path, in `frame`.
    Cartesian,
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
    #[schema(value_type = Vec<WaypointSchema>)]
    pub waypoints: Vec<Value>,
    /// Time scaling of every segment (default `quintic`).
    #[serde(default)]
    pub profile: ProfileName,
    /// Duration of each segment \[s\], one per pair of waypoints. Without it every segment takes
    /// the shortest time that keeps each joint within `velocity_scale` × its URDF velocity limit
    /// and `max_acceleration`.
    #[serde(default)]
    pub durations: Option<Vec<f64>>,
    /// Acceleration cap of each joint (angle unit/s²; default 4 rad/s²); it times the segments
    /// and shapes trapezoids.
    #[schema(value_type = Option<PerJointSchema>)]
    #[serde(default)]
    pub max_acceleration: Option<Value>,
    /// Fraction of the URDF velocity limits used for timing, in (0, 1] (default 1).
    #[serde(default)]
    pub velocity_scale: Option<f64>,
    /// Sampling step \[s\] (default 0.01; at least 1e-4; at most 20000 samples).
    #[serde(default)]
    pub dt: Option<f64>,
    /// Extra outputs: `"torques"` (inverse dynamics along the path, effort checks),
    /// `"cartesian"` (the end-effector path).
    #[serde(default)]
    pub include: Vec<TrajectoryInclude>,
    /// Gravity for the torques \[m/s², axes of `frame`\] (default `[0, 0, -9.81]` in the base
    /// frame).
    #[serde(default)]
    pub gravity: Option<[f64; 3]>,
    /// A load held by the hand, for the torques (as in `/dynamics`).
    #[serde(default)]
    pub payload: Option<PayloadIn>,
    /// Where the IK of a first pose waypoint starts (default: mid-range).
    #[schema(value_type = Option<JointVectorSchema>)]
    #[serde(default)]
    pub seed: Option<JointInput>,
    /// `json` (default), or an `svg`/`png` plot of time against position, velocity and
    /// acceleration (and torque with `include: ["torques"]`) of every joint with its limits. An
    /// `Accept: image/svg+xml` or `image/png` header also selects a plot.
    #[serde(default)]
    pub format: Option<OutputFormat>,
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

/// A sampled trajectory.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct TrajectoryResponse {
    /// The arm.
    pub arm: ArmName,
    /// Frame of pose waypoints and of the hand path.
    pub frame: FrameName,
    /// Kinematic model of pose waypoints and of the hand path.
    pub model: ModelName,
    /// Units of the response.
    pub units: Units,
    /// Time scaling of every segment.
    pub profile: ProfileName,
    /// Total duration \[s\].
    pub duration: f64,
    /// Sampling step \[s\].
    pub dt: f64,
    /// The waypoints as joint vectors (pose waypoints solved).
    pub waypoints: Vec<JointsOut>,
    /// When each waypoint is reached \[s\].
    pub waypoint_times: Vec<f64>,
    /// Duration of each segment \[s\].
    pub segment_durations: Vec<f64>,
    /// The velocity caps used for timing (`velocity_scale` × URDF limits).
    pub velocity_limits: JointsOut,
    /// The acceleration caps.
    pub acceleration_limits: JointsOut,
    /// Largest speed each joint reaches (closed form, not sampled).
    pub peak_velocity: JointsOut,
    /// Largest acceleration magnitude each joint reaches (closed form).
    pub peak_acceleration: JointsOut,
    /// Whether every peak is within its cap (always true when auto-timed).
    pub within_limits: bool,
    /// Sample times \[s\]: `0, dt, 2dt, …` and the end.
    pub times: Vec<f64>,
    /// Positions at each sample.
    pub positions: Vec<JointsOut>,
    /// Velocities at each sample.
    pub velocities: Vec<JointsOut>,
    /// Accelerations at each sample.
    pub accelerations: Vec<JointsOut>,
    /// With `include: ["torques"]`: inverse-dynamics torques at each sample \[N·m\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub torques: Option<Vec<JointsOut>>,
    /// With `include: ["torques"]`: the torques against the effort limits.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub effort: Option<EffortReport>,
    /// With `include: ["cartesian"]`: the end-effector pose at each sample, in `frame`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hand_path: Option<Vec<PoseOut>>,
}

/// A waypoint after parsing: joints, or a pose still to solve.
#[derive(Clone, Debug)]
pub enum WaypointIn {
    /// Joint angles \[rad\].
    Joints(JointVector),
    /// An end-effector pose in the chain's base frame, and the pointer to it.
    Pose(Se3, String),
}

/// What planning needs besides the waypoints.
#[derive(Clone, Debug)]
pub struct PlanSpec {
    /// Parsed waypoints.
    pub waypoints: Vec<WaypointIn>,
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
    profile: ProfileName,
    durations: Option<&Vec<f64>>,
    max_acceleration: Option<&Value>,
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
                        parsed.push(WaypointIn::Pose(x_base_frame * x_frame_target, pose_ptr));
                    }
                }
                Err(e) => errors.push(&pose_ptr, format!("not a pose: {e}")),
            }
            if w.as_object().is_some_and(|m| m.len() != 1) {
                errors.push(&ptr, "a pose waypoint is {\"pose\": …} with no other field");
            }
        } else if let Some(q) = errors.take(parse_joint_positions(w, &ptr, arm, unit, check_limits)) {
            parsed.push(WaypointIn::Joints(q));
        }
    }
    let n_segments = waypoints.len().saturating_sub(1);
    let durations_pointer = join_pointer(base, "durations");
    if let Some(d) = durations {
        if d.len() != n_segments {
            errors.push(
                &durations_pointer,
                format!("{n_segments} durations are needed (one per pair of waypoints), found {}", d.len()),
            );
        }
        for (i, t) in d.iter().enumerate() {
            if !(t.is_finite() && *t > 0.0) {
                errors.push(
                    join_pointer(&durations_pointer, i),
                    "a duration must be a positive number of seconds",
                );
            }
        }
    }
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
    Ok(PlanSpec {
        waypoints: parsed,
        profile: profile.into(),
        durations: durations.cloned(),
        limits: TimingLimits {
            velocity,
            acceleration: acceleration.unwrap_or([DEFAULT_MAX_ACCELERATION; N_JOINTS]),
        },
        durations_pointer,
    })
}

fn is_pose_waypoint(v: &Value) -> bool {
    v.as_object().is_some_and(|m| m.contains_key("pose"))
}

/// A per-joint value: one number for all joints, or a joint vector (object entries left out
/// are not allowed), multiplied by `to_si`.
pub fn parse_per_joint(
    v: &Value,
    pointer: &str,
    arm: &Arm,
    to_si: f64,
    what: &str,
) -> Result<JointVector, Vec<FieldError>> {
    match v {
        Value::Number(n) => match n.as_f64() {
            Some(x) if x.is_finite() => Ok([x * to_si; N_JOINTS]),
            _ => Err(vec![FieldError::new(pointer, format!("{what} must be a finite number"))]),
        },
        Value::Array(_) | Value::Object(_) => {
            let parsed = parse_joint_values(v, pointer, arm.side, AngleUnit::Rad, true, Quantity::Position)?;
            Ok(parsed.vector().map(|x| x * to_si))
        }
        other => Err(vec![FieldError::new(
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
    let payload = payload.and_then(|p| errors.take(parse_payload(p)));
    (gravity, payload)
}

/// The URDF dynamics model of `arm` under `gravity` \[m/s², base frame\] carrying `payload`.
pub fn dynamics_model(
    arm: &Arm,
    gravity: Vec3,
    payload: Option<&dynamics::Payload>,
) -> Result<DynamicsModel, ApiError> {
    let model = DynamicsModel::new(arm).with_gravity(gravity);
    match payload {
        Some(p) => model.with_payload(p).map_err(|e| ApiError::invalid_field("/payload", e.to_string())),
        None => Ok(model),
    }
}

/// Solves pose waypoints (each by IK from the previous waypoint; the first from `seed`) and
/// plans the trajectory. Runs the IK (at most [`IK_BUDGET_PER_WAYPOINT`] per pose and
/// [`IK_BUDGET_TOTAL`] in all), so call it off the async workers.
pub fn resolve_and_plan(
    arm: &Arm,
    chain: &Chain,
    tool: Option<&Se3>,
    seed: JointVector,
    spec: &PlanSpec,
) -> Result<Trajectory, ApiError> {
    let mut joints: Vec<JointVector> = Vec::with_capacity(spec.waypoints.len());
    let end_of_budget = Instant::now() + IK_BUDGET_TOTAL;
    for w in &spec.waypoints {
        match w {
            WaypointIn::Joints(q) => joints.push(*q),
            WaypointIn::Pose(x_base_target, ptr) => {
                let from = joints.last().copied().unwrap_or(seed);
                let deadline = (Instant::now() + IK_BUDGET_PER_WAYPOINT).min(end_of_budget);
                let mut problem = IkProblem::new(&arm.limits, *x_base_target, deadline);
                problem.seed = from;
                problem.x_hand_tool = tool.copied();
                let outcome = numeric::solve(chain, &arm.limits, &problem);
                match (outcome.status, outcome.solutions.first()) {
                    (IkStatus::Solved, Some(s)) => joints.push(s.joints),
                    _ => {
                        let why = if outcome.status == IkStatus::Timeout {
                            "no IK solution within the joint limits found in the time budget"
                        } else {
                            "no IK solution within the joint limits"
                        };
                        let detail = match outcome.closest {
                            Some(c) => format!(
                                "{why} (closest: {:.3e} m, {:.3e} rad away)",
                                c.position_error, c.orientation_error
                            ),
                            None => why.to_string(),
                        };
                        return Err(ApiError::invalid_field(ptr.clone(), detail));
                    }
                }
            }
        }
    }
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

/// Finds every stretch of samples whose torque magnitude is above the effort limit.
pub fn effort_report(times: &[f64], torques: &[JointVector], effort: &JointVector) -> EffortReport {
    let mut peak = [0.0f64; N_JOINTS];
    let mut violations = Vec::new();
    for k in 0..N_JOINTS {
        let mut open: Option<EffortViolation> = None;
        for (t, tau) in times.iter().zip(torques) {
            let m = tau[k].abs();
            peak[k] = peak[k].max(m);
            if m > effort[k] {
                let v = open.get_or_insert_with(|| EffortViolation {
                    joint: JOINT_NAMES[k].to_string(),
                    from: *t,
                    to: *t,
                    peak: m,
                    limit: effort[k],
                });
                v.to = *t;
                v.peak = v.peak.max(m);
            } else if let Some(v) = open.take() {
                violations.push(v);
            }
        }
        violations.extend(open);
    }
    EffortReport {
        peak: JointsOut::from_array(&peak),
        limit: JointsOut::from_array(effort),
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
    }
}

/// Joint vectors converted from radians to `unit`.
pub fn to_unit(values: &[JointVector], unit: AngleUnit) -> Vec<JointVector> {
    values.iter().map(|v| v.map(|x| unit.from_rad(x))).collect()
}

/// A time-scaled trajectory through waypoints.
///
/// Plans straight joint-space segments through `waypoints` (joint vectors, or `{"pose": …}`
/// solved by IK nearest the previous waypoint), each timed by a rest-to-rest quintic, cubic or
/// trapezoidal profile: given `durations`, or the shortest that keep every joint within its
/// velocity limit (× `velocity_scale`) and `max_acceleration`. Returns positions, velocities and
/// accelerations every `dt`, optionally the inverse-dynamics torques (with effort-limit checks)
/// and the end-effector path, or an SVG/PNG plot of them with the limits drawn.
#[utoipa::path(
    post,
    path = "/trajectory",
    tag = "trajectories",
    request_body = TrajectoryRequest,
    responses(
        (status = 200, description = "The sampled trajectory (JSON), or its plot (`format` svg/png)",
         content((TrajectoryResponse = "application/json"), (String = "image/svg+xml"), (Vec<u8> = "image/png"))),
        BodyErrors,
        (status = 406, description = "Accept names no supported type", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "Invalid request (waypoints, limits, durations, caps, unreachable pose)", body = Problem, content_type = "application/problem+json"),
    )
)]
pub async fn trajectory(
    State(state): State<AppState>,
    headers: HeaderMap,
    JsonObjectBytes(body): JsonObjectBytes,
) -> Result<Response, ApiError> {
    post::<TrajectoryOp>(state, body, headers.get(header::ACCEPT).and_then(|v| v.to_str().ok())).await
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
    arm_name: ArmName,
    frame: FrameName,
    model: ModelName,
    profile: ProfileName,
}

/// `POST /trajectory` as an [`Endpoint`].
pub struct TrajectoryOp;

impl Endpoint for TrajectoryOp {
    type Request = TrajectoryRequest;
    type Valid = TrajectoryJob;

    fn validate(
        req: TrajectoryRequest,
        state: &AppState,
        accept: Option<&str>,
    ) -> Result<TrajectoryJob, ApiError> {
        let format = choose(req.format, accept, JSON_OR_PICTURE)?;
        let mut errors = Errors::default();
        let c = req.common.validate(Takes::ONE_ARM, &mut errors);
        let arm = state.robot.arm(c.side()).clone();
        let unit = c.unit;
        let spec = errors.take(parse_plan(
            &arm,
            "",
            c.frame,
            unit,
            c.check_limits,
            &req.waypoints,
            req.profile,
            req.durations.as_ref(),
            req.max_acceleration.as_ref(),
            req.velocity_scale,
        ));
        let tool = c.x_hand_tool;
        let seed = match &req.seed {
            Some(v) => errors.take(v.positions(|| "/seed".into(), &arm, unit, false)),
            None => Some(arm.mid_range()),
        };
        let (gravity, payload) =
            parse_gravity_and_payload(&arm, c.frame, req.gravity, req.payload.as_ref(), &mut errors);
        let dt = req.dt.unwrap_or(DEFAULT_DT);
        if !(dt.is_finite() && dt >= MIN_DT) {
            errors.push("/dt", format!("dt must be at least {MIN_DT} s"));
        }
        errors.finish()?;
        let (Some(spec), Some(seed), Some(gravity)) = (spec, seed, gravity) else {
            return Err(ApiError::internal());
        };
        let dynamics_model = dynamics_model(&arm, gravity, payload.as_ref())?;
        let chain = *arm.chain(c.model.into());
        let x_frame_base = arm.x_base_frame(c.frame.into()).inverse();
        let with_torques = req.include.contains(&TrajectoryInclude::Torques);
        let with_path = req.include.contains(&TrajectoryInclude::Cartesian);
        let (arm_name, frame, model, profile) = (c.arm, c.frame, c.model, req.profile);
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
            with_torques,
            with_path,
            arm_name,
            frame,
            model,
            profile,
        })
    }

    fn heavy(_: &TrajectoryJob) -> bool {
        true
    }

    fn answer(job: TrajectoryJob) -> Result<Reply, ApiError> {
        let TrajectoryJob {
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
            with_torques,
            with_path,
            arm_name,
            frame,
            model,
            profile,
        } = job;
        let tr = resolve_and_plan(&arm, &chain, tool.as_ref(), seed, &spec)?;
        let duration = tr.duration();
        check_sampling(duration, dt, "/dt", MAX_SAMPLES)?;
        let times = trajectory::sample_times(duration, dt);
        let states: Vec<_> = times.iter().map(|t| tr.sample(*t)).collect();
        let q: Vec<JointVector> = states.iter().map(|s| s.q).collect();
        let v: Vec<JointVector> = states.iter().map(|s| s.v).collect();
        let a: Vec<JointVector> = states.iter().map(|s| s.a).collect();
        let effort = arm.limits.map(|l| l.effort);
        let torques: Option<Vec<JointVector>> = with_torques
            .then(|| states.iter().map(|s| dynamics::rnea(&dynamics_model, &s.q, &s.v, &s.a)).collect());
        let (peak_v, peak_a) = tr.peaks();
        let tol = 1.0 + 1e-9;
        let within_limits = (0..N_JOINTS).all(|k| {
            peak_v[k] <= spec.limits.velocity[k] * tol && peak_a[k] <= spec.limits.acceleration[k] * tol
        });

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
                },
                Column {
                    name: "acceleration",
                    unit: ua,
                    values: &au,
                    limits: lim(&|k| {
                        let c = unit.from_rad(spec.limits.acceleration[k]);
                        (Some(-c), Some(c))
                    }),
                },
            ];
            if let Some(t) = &torques {
                columns.push(torque_column(t, &effort));
            }
            let figure = Figure {
                title: format!(
                    "{} arm, {} trajectory through {} waypoints ({:.3} s)",
                    arm.side.as_str(),
                    match profile {
                        ProfileName::Quintic => "quintic",
                        ProfileName::Cubic => "cubic",
                        ProfileName::Trapezoidal => "trapezoidal",
                    },
                    tr.waypoints.len(),
                    duration
                ),
                joint_names: JOINT_NAMES,
                times: &times,
                columns,
            };
            return image_response(&figure, format);
        }

        let out = |v: &JointVector| JointsOut::from_rad(v, unit);
        let hand_path = with_path.then(|| {
            q.iter()
                .map(|qi| {
                    let x_base_hand = hand_pose(&chain, qi);
                    let x = match &tool {
                        Some(t) => x_frame_base * x_base_hand * *t,
                        None => x_frame_base * x_base_hand,
                    };
                    PoseOut::from_se3(&x, unit)
                })
                .collect()
        });
        let resp = TrajectoryResponse {
            arm: arm_name,
            frame,
            model,
            units: Units::new(unit),
            profile,
            duration,
            dt,
            waypoints: tr.waypoints.iter().map(out).collect(),
            waypoint_times: tr.waypoint_times(),
            segment_durations: tr.segments.iter().map(|s| s.scaling.duration).collect(),
            velocity_limits: out(&spec.limits.velocity),
            acceleration_limits: out(&spec.limits.acceleration),
            peak_velocity: out(&peak_v),
            peak_acceleration: out(&peak_a),
            within_limits,
            effort: torques.as_ref().map(|t| effort_report(&times, t, &effort)),
            torques: torques.as_ref().map(|t| t.iter().map(JointsOut::from_array).collect()),
            times,
            positions: q.iter().map(out).collect(),
            velocities: v.iter().map(out).collect(),
            accelerations: a.iter().map(out).collect(),
            hand_path,
        };
        Reply::json(&resp)
    }
}
