//! `POST /simulate`: the arm moving under its rigid-body dynamics (ABA, RK4) and a controller.
//!
//! See [`crate::simulate`] for the integrator, the stops and the controllers.

use crate::api::wire::objects::objects_only;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use super::AppState;
use super::dynamics::{PayloadIn, dynamics_model};
use super::endpoint::{Endpoint, Reply};
use super::error::{ApiError, Errors};
use super::motion_collisions::{CollisionAnswer, CollisionOut, MotionCollisionOptions, MotionCollisions};
use super::trajectory::{
    PerJointSchema, PlanSpec, ProfileName, Rate, WaypointSchema, image_response, parse_gravity_and_payload,
    parse_per_joint, parse_plan, position_column, rate_column, resolve_and_plan, to_unit, torque_column,
};
use super::wire::format::{JSON_OR_PICTURE, choose};
use super::wire::world::WorldOptions;
use super::wire::{
    AngleUnit, ArmName, Common, CommonOptions, FrameName, JointInput, JointsOut, OutputFormat, Quantity,
    Units, yes,
};
use crate::dynamics::DynamicsModel;
use crate::math::Se3;
use crate::model::{Arm, Chain};
use crate::model::{JOINT_NAMES, JointVector, N_JOINTS};
use crate::plot::timeseries::Figure;
use crate::simulate::control::Gains;
use crate::simulate::report::{self, SimulationReport, Steps, StepsError};
use crate::simulate::{Control, SimSettings};
use crate::trajectory::Trajectory;

/// Longest simulated time \[s\].
pub const MAX_DURATION: f64 = 60.0;
/// Most integration steps (`duration / dt`).
pub const MAX_STEPS: usize = 200_000;
/// Most recorded samples (`duration / sample_dt + 1`).
pub const MAX_RECORDS: usize = 20_000;
/// Smallest integration step \[s\].
pub const MIN_DT: f64 = 1e-5;
/// Largest integration step \[s\].
pub const MAX_DT: f64 = 0.05;
/// Default integration step \[s\].
pub const DEFAULT_DT: f64 = 1e-3;

/// The controller.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ControlName {
    /// No torque: the arm falls under gravity (default).
    #[default]
    None,
    /// `τ = g(q)`: cancels gravity.
    GravityCompensation,
    /// `τ = torques`, constant.
    Torques,
    /// PD tracking of `trajectory` plus gravity compensation:
    /// `τ = g(q) + kp (q_d − q) + kd (q̇_d − q̇)`, gains in N·m/rad and N·m·s/rad.
    Pd,
    /// Computed torque: `τ = RNEA(q, q̇, q̈_d + kd (q̇_d − q̇) + kp (q_d − q))`, gains in 1/s²
    /// and 1/s.
    ComputedTorque,
}

/// Gains of `pd` and `computed_torque`.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct GainsIn {
    /// Position gains: one number or a joint vector (always per radian, whatever `angle_unit`).
    #[schema(value_type = PerJointSchema)]
    pub kp: JointInput,
    /// Velocity gains: one number or a joint vector (per rad/s).
    #[schema(value_type = PerJointSchema)]
    pub kd: JointInput,
}

/// The reference of `pd` and `computed_torque`: the fields of a `/trajectory` request.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct TrajectorySpecIn {
    /// Waypoints (joint vectors or `{"pose": …}`), at least 2.
    #[schema(value_type = Vec<WaypointSchema>, min_items = 2)]
    pub waypoints: Vec<Value>,
    /// Time scaling (default `quintic`).
    #[serde(default)]
    pub profile: ProfileName,
    /// Segment durations \[s\]; without them, the shortest within the limits.
    pub durations: Option<Vec<f64>>,
    /// Acceleration cap (angle unit/s², default 4 rad/s²).
    #[schema(value_type = Option<PerJointSchema>)]
    pub max_acceleration: Option<JointInput>,
    /// Fraction of the URDF velocity limits, in (0, 1] (default 1).
    pub velocity_scale: Option<f64>,
}

/// A simulation request.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({
    "joints": {"s0": 0.0, "s1": -0.55, "e0": 0.0, "e1": 0.75, "w0": 0.0, "w1": 1.26, "w2": 0.0},
    "control": "gravity_compensation", "duration": 1.0, "dt": 0.001, "sample_dt": 0.01
}))]
pub struct SimulateRequest {
    /// The common options (`arm`, `frame`: of pose waypoints of the reference trajectory, `model`:
    /// for pose waypoints (the dynamics are the URDF's), `angle_unit`, `check_limits`: of start
    /// positions and joint waypoints, `tool`: for pose waypoints).
    #[serde(flatten)]
    pub common: CommonOptions,
    /// Start positions (default for `pd`/`computed_torque`: the first waypoint).
    pub joints: Option<JointInput>,
    /// Start velocities (default zero; joints left out of an object are zero).
    pub joint_velocities: Option<JointInput>,
    /// Simulated time \[s\] (at most 60; default for a tracking controller: the trajectory's
    /// duration).
    pub duration: Option<f64>,
    /// Integration step \[s\], in \[1e-5, 0.05\] (default 0.001); at most 200000 steps.
    pub dt: Option<f64>,
    /// Recording step \[s\] (rounded to a whole number of steps; default `dt`); at most 20000
    /// samples.
    pub sample_dt: Option<f64>,
    /// The controller (default `none`).
    #[serde(default)]
    pub control: ControlName,
    /// Constant torques for `control: "torques"` \[N·m\] (joints left out are zero).
    pub torques: Option<JointInput>,
    /// Gains for `pd` and `computed_torque`.
    pub gains: Option<GainsIn>,
    /// The reference for `pd` and `computed_torque` (as in `/trajectory`); after its end it
    /// holds the last waypoint.
    pub trajectory: Option<TrajectorySpecIn>,
    /// Gravity \[m/s², axes of `frame`\] (default `[0, 0, -9.81]` in the base frame).
    #[schema(min_items = 3, max_items = 3)]
    pub gravity: Option<[f64; 3]>,
    /// A load held by the hand (as in `/dynamics`); it is part of the simulated arm and of the
    /// controllers' model.
    pub payload: Option<PayloadIn>,
    /// Joint position limits act as stops (default true): a joint reaching one stays on it and
    /// its velocity into the stop is zeroed (inelastic).
    #[serde(default = "yes")]
    pub stops: bool,
    /// Clamp every control torque to the joint's URDF effort limit (default true).
    #[serde(default = "yes")]
    pub torque_limits: bool,
    /// `json` (default), `svg` or `png`: time against position, velocity and torque of every
    /// joint with the limits drawn (also selected by `Accept: image/svg+xml` or `image/png`).
    pub format: Option<OutputFormat>,
    /// Collision checking of the simulated motion, along the joint-space chords between the
    /// recorded samples (`check_collisions`, `other_arm`, `allowed_pairs`; `on_collision` is
    /// `report` only here).
    #[serde(flatten)]
    pub collisions: MotionCollisionOptions,
    /// With `check_collisions`: the world as in `/collision`.
    #[serde(flatten)]
    pub world: WorldOptions,
}

/// Largest deviation from the reference.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct TrackingError {
    /// Largest `|q − q_d|` of each joint over the recorded samples.
    pub max: JointsOut,
    /// `q − q_d` at the end.
    #[serde(rename = "final")]
    pub final_error: JointsOut,
}

/// One joint's torque clamped to its effort limit during the simulation.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct SaturationOut {
    /// The joint (`s1`).
    pub joint: String,
    /// First clamped time \[s\].
    pub from: f64,
    /// Last clamped time \[s\].
    pub to: f64,
    /// Largest torque magnitude the controller asked for \[N·m\].
    pub peak_demand: f64,
    /// The effort limit \[N·m\].
    pub limit: f64,
}

/// Whether torque-limited gravity compensation can hold the initial pose.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct HoldOut {
    /// Whether every joint's gravity torque is within its effort limit.
    pub holds: bool,
    /// The gravity torques needed at the initial pose \[N·m\].
    pub needed: JointsOut,
    /// The joints that need more than their effort limit.
    pub short: Vec<String>,
}

/// What the model leaves out, in every simulation answer.
pub const S1_SPRINGS_NOTE: &str = "the model has no S1 springs: the real Baxter carries much of the arm's weight on two springs at S1, so S1 needs more torque here than on the robot";

/// The simulated motion.
#[serde_with::skip_serializing_none]
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct SimulateResponse {
    /// The arm.
    pub arm: ArmName,
    /// Frame of pose waypoints.
    pub frame: FrameName,
    /// Units of the response.
    pub units: Units,
    /// The controller.
    pub control: ControlName,
    /// Always `"rk4"` (classical fourth-order Runge–Kutta, fixed step).
    #[schema(example = "rk4")]
    pub integrator: String,
    /// Integration step \[s\].
    pub dt: f64,
    /// Simulated time \[s\].
    pub duration: f64,
    /// Recorded times \[s\].
    pub times: Vec<f64>,
    /// Positions.
    pub positions: Vec<JointsOut>,
    /// Velocities.
    pub velocities: Vec<JointsOut>,
    /// Control torques \[N·m\] (after clamping).
    pub torques: Vec<JointsOut>,
    /// Total mechanical energy, kinetic + potential \[J\] (potential zero with every centre of
    /// mass at the base origin).
    pub energy: Vec<f64>,
    /// Kinetic energy \[J\].
    pub kinetic_energy: Vec<f64>,
    /// Potential energy \[J\].
    pub potential_energy: Vec<f64>,
    /// Whether a control torque was clamped to its effort limit.
    pub saturated: bool,
    /// The joints whose control torque was clamped, in joint order: from when to when and how
    /// much torque the controller asked for. Empty when nothing was clamped.
    pub saturation: Vec<SaturationOut>,
    /// Whether a joint hit a stop.
    pub hit_stop: bool,
    /// For gravity compensation and PD (which add `g(q)`): the gravity torque each joint needs
    /// at the start against its effort limit, and whether the arm can hold itself there.
    pub hold: Option<HoldOut>,
    /// What the answer should be read with: warnings (a pose the arm cannot hold) and what the
    /// model leaves out (S1's springs).
    pub notes: Vec<String>,
    /// For `pd`/`computed_torque`: the deviation from the reference.
    pub tracking_error: Option<TrackingError>,
    /// With `check_collisions`: the first contact of each pair along the recorded motion.
    pub collisions: Option<Vec<CollisionOut>>,
    /// With `check_collisions`: no contact along the whole recorded motion.
    pub collision_free: Option<bool>,
}

super::endpoint::post_handler! {
    /// Simulates the arm.
    ///
    /// Integrates the rigid-body forward dynamics (articulated-body algorithm, URDF inertias) from
    /// `joints` and `joint_velocities` for `duration` at `dt` with the classical Runge–Kutta method,
    /// under `control`: none, gravity compensation, constant torques, PD + gravity compensation or
    /// computed-torque tracking of a trajectory. Joint limits act as inelastic stops and torques are
    /// clamped to the effort limits (both can be switched off). Returns the recorded motion, the
    /// torques and the mechanical energy, or an SVG/PNG plot.
    negotiated simulate: SimulateOp, "/simulate", tag "dynamics", body SimulateRequest,
    ok (status = 200, description = "The simulated motion (JSON), or its plot (`format` svg/png)", content((SimulateResponse = "application/json"), (String = "image/svg+xml"), (Vec<u8> = "image/png"))),
    invalid "Invalid request (state, caps, control fields, divergence)"
}

/// The validated simulation request.
pub struct SimulateJob {
    format: OutputFormat,
    arm: Arm,
    unit: AngleUnit,
    q0: Option<JointVector>,
    v0: JointVector,
    model: DynamicsModel,
    chain: Chain,
    tool: Option<Se3>,
    torques: Option<JointVector>,
    gains: Option<Gains>,
    spec: Option<PlanSpec>,
    dt: f64,
    arm_name: ArmName,
    frame: FrameName,
    control_name: ControlName,
    duration_req: Option<f64>,
    sample_dt: Option<f64>,
    stops: bool,
    clamp: bool,
    collisions: Option<MotionCollisions>,
}

/// `POST /simulate` as an [`Endpoint`].
pub struct SimulateOp;

impl Endpoint for SimulateOp {
    type Request = SimulateRequest;
    type Valid = SimulateJob;

    fn validate(req: Self::Request, state: &AppState, accept: Option<&str>) -> Result<Self::Valid, ApiError> {
        let format = choose(req.format, accept, JSON_OR_PICTURE)?;
        let mut errors = Errors::default();
        let c = req.common.validate(Self::TAKES, &mut errors);
        let arm = state.robot.arm(c.side()).clone();
        let unit = c.unit;
        let tracking = matches!(req.control, ControlName::Pd | ControlName::ComputedTorque);

        let q0 = match &req.joints {
            Some(v) => errors.take(v.positions(|| "/joints".into(), &arm, unit, c.check_limits)),
            None if tracking => None,
            None => {
                errors.push("/joints", "the start positions \"joints\" are required");
                None
            }
        };
        let v0 = match &req.joint_velocities {
            Some(v) => errors
                .take(v.partial("/joint_velocities", arm.side, unit, Quantity::Velocity))
                .map(|p| p.vector()),
            None => Some([0.0; N_JOINTS]),
        };
        let (gravity, payload) =
            parse_gravity_and_payload(&arm, c.frame, req.gravity, req.payload.as_ref(), &mut errors);
        let tool = c.x_hand_tool;

        let (torques, gains, spec) = control_fields(&req, &arm, &c, tracking, &mut errors);
        let dt = req.dt.unwrap_or(DEFAULT_DT);
        if !(dt.is_finite() && (MIN_DT..=MAX_DT).contains(&dt)) {
            errors.push("/dt", format!("dt must be in [{MIN_DT}, {MAX_DT}] s"));
        }
        if let Some(d) = req.duration {
            if !(d.is_finite() && d > 0.0 && d <= MAX_DURATION) {
                errors.push(
                    "/duration",
                    format!("duration must be in (0, {MAX_DURATION}] s (the server's cap)"),
                );
            }
        } else if !tracking {
            errors.push("/duration", "\"duration\" is required");
        }
        if let Some(s) = req.sample_dt {
            if !(s.is_finite() && s > 0.0) {
                errors.push("/sample_dt", "sample_dt must be a positive number of seconds");
            }
        }
        let collisions = req.collisions.validate(
            &req.world,
            state,
            Some(c.side()),
            c.unit,
            c.check_limits,
            false,
            &mut errors,
        );
        errors.finish()?;
        let (Some(v0), Some(gravity)) = (v0, gravity) else { return Err(ApiError::internal()) };
        let model = dynamics_model(&arm, gravity, payload.as_ref())?;
        let chain = *arm.chain(c.model.into());
        let (arm_name, frame, control_name) = (c.arm, c.frame, req.control);
        let (duration_req, sample_dt, stops, clamp) =
            (req.duration, req.sample_dt, req.stops, req.torque_limits);
        Ok(SimulateJob {
            format,
            arm,
            unit,
            q0,
            v0,
            model,
            chain,
            tool,
            torques,
            gains,
            spec,
            dt,
            arm_name,
            frame,
            control_name,
            duration_req,
            sample_dt,
            stops,
            clamp,
            collisions,
        })
    }

    fn answer(job: Self::Valid) -> Result<Reply, ApiError> {
        let arm = &job.arm;
        let reference = match &job.spec {
            Some(spec) => {
                let seed = job.q0.unwrap_or(arm.mid_range());
                Some(resolve_and_plan(arm, &job.chain, job.tool.as_ref(), seed, spec)?)
            }
            None => None,
        };
        let (q0, duration) = start_and_duration(&job, reference.as_ref())?;
        let Steps { steps, record_every } =
            report::steps(duration, job.dt, job.sample_dt, MAX_STEPS, MAX_RECORDS).map_err(|e| {
                let records = matches!(e, StepsError::TooManyRecords { .. });
                let ptr = if records && job.sample_dt.is_some() { "/sample_dt" } else { "/dt" };
                ApiError::invalid_field(ptr, e.to_string())
            })?;
        let control = match (job.control_name, &reference, job.gains) {
            (ControlName::None, _, _) => Control::None,
            (ControlName::GravityCompensation, _, _) => Control::GravityCompensation,
            (ControlName::Torques, _, _) => Control::Torques(job.torques.unwrap_or([0.0; N_JOINTS])),
            (ControlName::Pd, Some(r), Some(g)) => Control::Pd { reference: r, gains: g },
            (ControlName::ComputedTorque, Some(r), Some(g)) => {
                Control::ComputedTorque { reference: r, gains: g }
            }
            _ => return Err(ApiError::internal()),
        };
        let effort = arm.limits.map(|l| l.effort);
        let settings = SimSettings {
            dt: job.dt,
            steps,
            record_every,
            stops: job.stops.then_some(arm.limits),
            torque_limits: job.clamp.then_some(effort),
        };
        let r = report::simulation_report(&job.model, &control, &q0, &job.v0, &settings, &effort)
            .map_err(|e| ApiError::invalid_field("/dt", e.to_string()))?;
        if job.format != OutputFormat::Json {
            return plot(&job, &r);
        }
        json_answer(&job, r)
    }
}

/// The start positions (given, or the reference's first waypoint) and the simulated time
/// (given, or the reference's duration, within the cap).
fn start_and_duration(
    job: &SimulateJob,
    reference: Option<&Trajectory>,
) -> Result<(JointVector, f64), ApiError> {
    let q0 = match (job.q0, reference) {
        (Some(q), _) => q,
        (None, Some(r)) => r.waypoints[0],
        (None, None) => return Err(ApiError::internal()),
    };
    let duration = match (job.duration_req, reference) {
        (Some(d), _) => d,
        (None, Some(r)) => r.duration(),
        (None, None) => return Err(ApiError::internal()),
    };
    if !(duration > 0.0 && duration <= MAX_DURATION) {
        return Err(ApiError::invalid_field(
            "/duration",
            format!(
                "the reference lasts {duration:.3} s; the simulated time must be in (0, {MAX_DURATION}] s"
            ),
        ));
    }
    Ok((q0, duration))
}

/// The plot of a simulation: time against position, velocity and torque with the limits.
fn plot(job: &SimulateJob, r: &SimulationReport) -> Result<Reply, ApiError> {
    let (arm, unit, rec) = (&job.arm, job.unit, &r.record);
    let (qu, vu) = (to_unit(&rec.positions, unit), to_unit(&rec.velocities, unit));
    let velocity_limits = arm.limits.map(|l| l.velocity);
    let columns = vec![
        position_column(arm, unit, &qu),
        rate_column(Rate::Velocity, unit, &vu, &velocity_limits, false),
        torque_column(&rec.torques, &arm.limits.map(|l| l.effort)),
    ];
    let figure = Figure {
        title: format!(
            "{} arm simulated for {:.3} s (RK4, dt = {} s), control: {}",
            arm.side.as_str(),
            r.duration,
            job.dt,
            control_label(job.control_name)
        ),
        joint_names: JOINT_NAMES,
        times: &rec.times,
        columns,
    };
    image_response(&figure, job.format)
}

/// The JSON answer of a simulation report, in the request's unit, with its notes.
fn json_answer(job: &SimulateJob, r: SimulationReport) -> Result<Reply, ApiError> {
    let unit = job.unit;
    let out = |v: &JointVector| JointsOut::from_rad(v, unit);
    let tracking_error =
        r.tracking_error.map(|e| TrackingError { max: out(&e.max), final_error: out(&e.final_error) });
    let rec = r.record;
    let saturation: Vec<SaturationOut> = (rec.saturation.iter().enumerate())
        .filter_map(|(k, s)| {
            s.map(|s| SaturationOut {
                joint: JOINT_NAMES[k].to_string(),
                from: s.first,
                to: s.last,
                peak_demand: s.peak_demand,
                limit: s.limit,
            })
        })
        .collect();
    let mut notes = Vec::new();
    if let Some(g) = r.hold.as_ref().filter(|g| !g.holds()) {
        let what: Vec<String> = (g.short().into_iter())
            .map(|k| {
                format!(
                    "{} needs {:.2} N·m against its {} N·m limit",
                    JOINT_NAMES[k],
                    g.needed[k].abs(),
                    g.limit[k]
                )
            })
            .collect();
        notes.push(format!(
            "the arm cannot hold itself at the initial pose within the effort limits ({}){}",
            what.join(", "),
            if job.clamp { "; the torques are clamped and it sags" } else { "" }
        ));
    }
    let hold = r.hold.map(|g| HoldOut {
        holds: g.holds(),
        needed: JointsOut::from_array(&g.needed),
        short: g.short().into_iter().map(|k| JOINT_NAMES[k].to_string()).collect(),
    });
    notes.push(S1_SPRINGS_NOTE.to_string());
    let collision =
        job.collisions.as_ref().map(|c| c.check_samples(&rec.times, &rec.positions)).transpose()?;
    let (collisions, collision_free) = CollisionAnswer::fields(collision, &mut notes);
    let resp = SimulateResponse {
        arm: job.arm_name,
        frame: job.frame,
        units: Units::new(unit),
        control: job.control_name,
        integrator: "rk4".to_string(),
        dt: job.dt,
        duration: r.duration,
        energy: r.energy,
        positions: rec.positions.iter().map(out).collect(),
        velocities: rec.velocities.iter().map(out).collect(),
        torques: rec.torques.iter().map(JointsOut::from_array).collect(),
        times: rec.times,
        kinetic_energy: rec.kinetic_energy,
        potential_energy: rec.potential_energy,
        saturated: rec.saturated,
        saturation,
        hit_stop: rec.hit_stop,
        hold,
        notes,
        tracking_error,
        collisions,
        collision_free,
    };
    Reply::json(&resp)
}

/// The fields of the controller: `torques` (for `torques`), `gains` and the reference
/// `trajectory` (for `pd` and `computed_torque`), each refused with another controller.
fn control_fields(
    req: &SimulateRequest,
    arm: &Arm,
    c: &Common,
    tracking: bool,
    errors: &mut Errors,
) -> (Option<JointVector>, Option<Gains>, Option<PlanSpec>) {
    let unit = c.unit;
    let torques = for_control(
        (req.control == ControlName::Torques, req.torques.as_ref()),
        "/torques",
        ["control \"torques\" needs \"torques\"", "\"torques\" only goes with control \"torques\""],
        errors,
        |v, errors| {
            errors.take(v.partial("/torques", arm.side, AngleUnit::Rad, Quantity::Effort)).map(|p| p.vector())
        },
    );
    let gains = for_control(
        (tracking, req.gains.as_ref()),
        "/gains",
        [
            "a tracking controller needs \"gains\": {\"kp\", \"kd\"}",
            "\"gains\" only go with control \"pd\" or \"computed_torque\"",
        ],
        errors,
        |g, errors| {
            let kp = errors.take(parse_per_joint(&g.kp, "/gains/kp", arm, 1.0, "a gain"));
            let kd = errors.take(parse_per_joint(&g.kd, "/gains/kd", arm, 1.0, "a gain"));
            let (kp, kd) = (kp?, kd?);
            if kp.iter().chain(kd.iter()).any(|x| *x < 0.0) {
                errors.push("/gains", "gains must not be negative");
            }
            Some(Gains { kp, kd })
        },
    );
    let spec = for_control(
        (tracking, req.trajectory.as_ref()),
        "/trajectory",
        [
            "a tracking controller needs a reference \"trajectory\"",
            "\"trajectory\" only goes with control \"pd\" or \"computed_torque\"",
        ],
        errors,
        |t, errors| {
            errors.take(parse_plan(
                arm,
                "/trajectory",
                c.frame,
                unit,
                c.check_limits,
                &t.waypoints,
                Some(t.profile),
                t.durations.as_ref(),
                t.max_acceleration.as_ref(),
                t.velocity_scale,
            ))
        },
    );
    (torques, gains, spec)
}

/// A field that goes with some controllers only (`wanted`, and the field if given): read by
/// `read` when wanted and given; else, at `pointer`, the error of a missing one or of one given
/// with another controller (`messages`: those two).
fn for_control<T, U>(
    (wanted, given): (bool, Option<T>),
    pointer: &str,
    messages: [&str; 2],
    errors: &mut Errors,
    read: impl FnOnce(T, &mut Errors) -> Option<U>,
) -> Option<U> {
    match (wanted, given) {
        (true, Some(v)) => read(v, errors),
        (true, None) => {
            errors.push(pointer, messages[0]);
            None
        }
        (false, Some(_)) => {
            errors.push(pointer, messages[1]);
            None
        }
        (false, None) => None,
    }
}

fn control_label(c: ControlName) -> &'static str {
    match c {
        ControlName::None => "none",
        ControlName::GravityCompensation => "gravity compensation",
        ControlName::Torques => "constant torques",
        ControlName::Pd => "PD + gravity compensation",
        ControlName::ComputedTorque => "computed torque",
    }
}

objects_only!(GainsIn, TrajectorySpecIn);
