//! `POST /dynamics`: inverse and forward dynamics, single or batch, with the rigid-body model
//! (Featherstone's algorithms) or the seed paper's point-mass model.

use crate::api::wire::objects::objects_only;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::endpoint::{BLOCKING_BATCH, Endpoint, Reply};
use super::error::{ApiError, Errors, FieldError};
use super::wire::envelope::Pointer;
use super::wire::pointer::join as join_pointer;
use super::wire::{
    AngleUnit, Answer, ArmName, Common, CommonOptions, FrameName, Head, JointInput, JointsOut, Names,
    Position, Problems, Quantity, Takes, Units,
};
use crate::dynamics::evaluate::{Engine, Mode, SingularMassMatrix, TermSet, evaluate, joints_over_effort};
use crate::dynamics::{self, DynamicsModel, JointMatrix, MassPlacement, Payload, PointMassModel};
use crate::math::{Mat3, Vec3};
use crate::model::{Arm, JOINT_NAMES, JointVector, N_JOINTS};

/// The dynamic model.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum DynamicsModelName {
    /// The exact rigid-body model from the URDF inertias (default): RNEA, CRBA, ABA.
    #[default]
    RigidBody,
    /// The seed paper's model: massless links, one point mass per link, Euler–Lagrange.
    PointMass,
}

/// Where the point-mass model puts each link's mass.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum MassPlacementName {
    /// At each link's centre of mass (default).
    #[default]
    Com,
    /// At the end of each link (the next joint; the hand origin for W2), as in the seed paper.
    LinkEnd,
}

impl From<MassPlacementName> for MassPlacement {
    fn from(m: MassPlacementName) -> MassPlacement {
        match m {
            MassPlacementName::Com => MassPlacement::CenterOfMass,
            MassPlacementName::LinkEnd => MassPlacement::LinkEnd,
        }
    }
}

/// A quantity `include` can add to the answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum IncludeTerm {
    /// `M(q)`.
    MassMatrix,
    /// `C(q, q̇)` (Christoffel symbols, `Ṁ = C + Cᵀ`).
    CoriolisMatrix,
    /// `C(q, q̇) q̇` \[N·m\].
    CoriolisTorques,
    /// `g(q)` \[N·m\].
    GravityTorques,
    /// `½ q̇ᵀ M q̇` \[J\].
    KineticEnergy,
    /// `−Σ mᵢ gᵀ cᵢ` \[J\] (zero with every centre of mass at the base origin).
    PotentialEnergy,
}

/// A load rigidly held by the hand.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
#[schema(example = json!({"mass": 1.0, "center_of_mass": {"x": 0.0, "y": 0.0, "z": 0.08}}))]
pub struct PayloadIn {
    /// Mass \[kg\], at least zero.
    pub mass: f64,
    /// Centre of mass in the hand frame \[m\].
    pub center_of_mass: Position,
    /// Rotational inertia about the centre of mass, hand-frame axes, row-major 3×3 \[kg·m²\]:
    /// symmetric, positive semi-definite, principal moments obeying the triangle inequality.
    /// Left out: a point mass.
    pub inertia: Option<[[f64; 3]; 3]>,
}

/// A payload, or (`/trajectory` with `"arm": "both"`) one per arm, as the request gave it: read
/// by [`PayloadOrPerArmIn::read`] with the pointer of every error.
#[derive(Clone, Debug, Deserialize)]
#[serde(transparent)]
pub struct PayloadOrPerArmIn(pub serde_json::Value);

super::wire::options::documented_as!(PayloadOrPerArmIn => PayloadOrPerArm);

/// A load held by the hand, or (with `"arm": "both"`) by each hand: one payload is held by
/// both hands, `{"left", "right"}` gives each its own (an arm left out holds none).
#[allow(dead_code)] // documents the wire shape; requests are read by `PayloadOrPerArmIn::read`
#[derive(Clone, Debug, Deserialize, ToSchema)]
#[serde(untagged)]
pub enum PayloadOrPerArm {
    /// One payload.
    One(PayloadIn),
    /// Each hand's payload.
    PerArm(PayloadPerArm),
}

/// A payload per hand.
#[allow(dead_code)] // documents the wire shape
#[derive(Clone, Debug, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct PayloadPerArm {
    /// The left hand's.
    pub left: Option<PayloadIn>,
    /// The right hand's.
    pub right: Option<PayloadIn>,
}

impl PayloadOrPerArmIn {
    /// The validated payload of each arm (`[left, right]`), for a request whose arm is `both`
    /// (`both`) or one arm (its payload in both places); errors point below `/payload`.
    pub fn read(&self, both: bool) -> Result<[Option<Payload>; 2], Vec<FieldError>> {
        use super::wire::options::{OneOrPair, read_one_or_per_arm};
        match read_one_or_per_arm::<PayloadIn>(&self.0, "/payload")? {
            OneOrPair::One(one) => {
                let p = parse_payload_at(&one, "/payload")?;
                Ok([Some(p), Some(p)])
            }
            OneOrPair::PerArm(_) if !both => Err(vec![FieldError::new(
                "/payload",
                "a payload keyed by arm (\"left\", \"right\") goes with \"arm\": \"both\"",
            )]),
            OneOrPair::PerArm([l, r]) => {
                let mut errors = Vec::new();
                let mut one = |p: Option<PayloadIn>, key: &str| {
                    parse_payload_at(&p?, &join_pointer("/payload", key)).map_err(|e| errors.extend(e)).ok()
                };
                let out = [one(l, "left"), one(r, "right")];
                if errors.is_empty() { Ok(out) } else { Err(errors) }
            }
        }
    }
}

/// One problem of a batch: the same fields as a single request's.
// A single request's fields are read into one too.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct DynamicsItem {
    /// Joint positions.
    pub joints: JointInput,
    /// Joint velocities (rad/s, or deg/s); zero when left out.
    pub joint_velocities: Option<JointInput>,
    /// Inverse dynamics: joint accelerations (rad/s², or deg/s²).
    pub joint_accelerations: Option<JointInput>,
    /// Forward dynamics: joint torques \[N·m\].
    pub torques: Option<JointInput>,
}

/// A dynamics request. Inverse: `joints`, `joint_velocities`, `joint_accelerations` →
/// `torques`. Forward: `joints`, `joint_velocities`, `torques` → `joint_accelerations`. With
/// neither accelerations nor torques, only the `include`d quantities are returned.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({
    "arm": "left",
    "joints": {"s0": 0.0, "s1": -0.55, "e0": 0.0, "e1": 0.75, "w0": 0.0, "w1": 1.26, "w2": 0.0},
    "joint_velocities": [0.1, 0.0, 0.0, 0.2, 0.0, 0.0, 0.0],
    "joint_accelerations": [0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0],
    "include": ["gravity_torques", "mass_matrix"]
}))]
pub struct DynamicsRequest {
    /// The common options: `arm`, `frame` (the frame `gravity` is given in), `angle_unit` (of joint
    /// positions, velocities and accelerations; torques are always N·m), `check_limits`. This
    /// endpoint takes no `model` or `tool` (422).
    #[serde(flatten)]
    pub common: CommonOptions,
    /// `rigid_body` (default) or `point_mass`.
    #[serde(default)]
    pub dynamics_model: DynamicsModelName,
    /// Point-mass model only: `com` (default) or `link_end`.
    pub mass_placement: Option<MassPlacementName>,
    /// Gravitational acceleration `[gx, gy, gz]` \[m/s²\] in `frame` (default `[0, 0, -9.81]`).
    #[schema(min_items = 3, max_items = 3)]
    pub gravity: Option<[f64; 3]>,
    /// A payload on the hand, added to the W2 body (the point-mass model adds it as one more
    /// point mass and ignores its inertia).
    pub payload: Option<PayloadIn>,
    /// Extra quantities to return.
    #[serde(default)]
    pub include: Vec<IncludeTerm>,
    /// Joint positions (one problem).
    pub joints: Option<JointInput>,
    /// Joint velocities (rad/s, or deg/s); zero when left out.
    pub joint_velocities: Option<JointInput>,
    /// Inverse dynamics: joint accelerations (rad/s², or deg/s²).
    pub joint_accelerations: Option<JointInput>,
    /// Forward dynamics: joint torques \[N·m\].
    pub torques: Option<JointInput>,
    /// A batch: each item has its own `joints`, `joint_velocities` and `joint_accelerations` or
    /// `torques`; the response has `results` in the same order.
    pub configurations: Option<Vec<DynamicsItem>>,
}

/// The dynamics of one problem.
#[serde_with::skip_serializing_none]
#[derive(Debug, Default, Serialize, Deserialize, ToSchema)]
pub struct DynamicsResult {
    /// Inverse dynamics: the joint torques `M q̈ + C q̇ + g` \[N·m\].
    pub torques: Option<JointsOut>,
    /// Forward dynamics: the joint accelerations (rad/s², or deg/s²).
    pub joint_accelerations: Option<JointsOut>,
    /// Joints whose torque (computed, or given for forward dynamics) exceeds the URDF effort
    /// limit in magnitude; empty when all are within. Absent when no torques are involved.
    pub effort_limit_exceeded: Option<Vec<String>>,
    /// `M(q)`, row-major 7×7, in N·m per rad/s² (kg·m²), or per deg/s² with `angle_unit: "deg"`,
    /// so that `τ = M q̈ + C q̇ + g` holds in the request's units.
    pub mass_matrix: Option<Vec<[f64; N_JOINTS]>>,
    /// `C(q, q̇)`, row-major 7×7, in N·m per rad/s (or per deg/s); `Ṁ = C + Cᵀ`.
    pub coriolis_matrix: Option<Vec<[f64; N_JOINTS]>>,
    /// `C(q, q̇) q̇` \[N·m\].
    pub coriolis_torques: Option<JointsOut>,
    /// `g(q)`: the torques that hold the arm still against gravity \[N·m\].
    pub gravity_torques: Option<JointsOut>,
    /// Kinetic energy \[J\].
    pub kinetic_energy: Option<f64>,
    /// Potential energy `−Σ mᵢ gᵀ cᵢ` \[J\], zero with every centre of mass at the base origin.
    pub potential_energy: Option<f64>,
}

/// What every dynamics answer echoes.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct DynamicsHead {
    /// The arm.
    pub arm: ArmName,
    /// The frame `gravity` is given in.
    pub frame: FrameName,
    /// Units of the response.
    pub units: Units,
    /// The dynamic model used.
    pub dynamics_model: DynamicsModelName,
    /// Point-mass model: where the masses sit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_placement: Option<MassPlacementName>,
    /// The gravitational acceleration used, in `frame` \[m/s²\].
    #[schema(min_items = 3, max_items = 3)]
    pub gravity: [f64; 3],
}

impl Head for DynamicsHead {
    const ANSWER: &'static str = "DynamicsResponse";
}

/// The answer to a dynamics request: the head, then one result's fields or `results`.
pub type DynamicsResponse = Answer<DynamicsHead, DynamicsResult>;

/// One validated problem.
#[derive(Clone, Debug)]
struct ProblemIn {
    pointer: String,
    q: JointVector,
    v: JointVector,
    mode: Mode,
}

/// The terms `include` asks for.
fn term_set(terms: &[IncludeTerm]) -> TermSet {
    let mut set = TermSet::default();
    for t in terms {
        match t {
            IncludeTerm::MassMatrix => set.mass_matrix = true,
            IncludeTerm::CoriolisMatrix => set.coriolis_matrix = true,
            IncludeTerm::CoriolisTorques => set.coriolis_torques = true,
            IncludeTerm::GravityTorques => set.gravity_torques = true,
            IncludeTerm::KineticEnergy => set.kinetic_energy = true,
            IncludeTerm::PotentialEnergy => set.potential_energy = true,
        }
    }
    set
}

/// Parses one problem's vectors, each at `<base>/<field>`.
fn parse_problem(
    pointer: Pointer,
    raw: DynamicsItem,
    arm: &Arm,
    unit: AngleUnit,
    check_limits: bool,
    terms_only_allowed: bool,
) -> Result<ProblemIn, Vec<FieldError>> {
    let base = &pointer.get();
    let mut errors = Errors::default();
    let q = errors.take(raw.joints.positions(|| pointer.field("joints"), arm, unit, check_limits));
    let vector = |v: &JointInput, field: &str, unit: AngleUnit| {
        let quantity = if field == "torques" { Quantity::Effort } else { Quantity::Velocity };
        v.vector(&join_pointer(base, field), arm.side, unit, quantity)
    };
    let v = match &raw.joint_velocities {
        Some(v) => errors.take(vector(v, "joint_velocities", unit)),
        None => Some([0.0; N_JOINTS]),
    };
    let mode = match (&raw.joint_accelerations, &raw.torques) {
        (Some(_), Some(_)) => {
            errors.push(
                base.to_string(),
                "give either joint_accelerations (inverse dynamics) or torques (forward dynamics), not both",
            );
            None
        }
        (Some(a), None) => errors.take(vector(a, "joint_accelerations", unit)).map(Mode::Inverse),
        (None, Some(t)) => errors.take(vector(t, "torques", AngleUnit::Rad)).map(Mode::Forward),
        (None, None) if terms_only_allowed => Some(Mode::TermsOnly),
        (None, None) => {
            errors.push(
                base.to_string(),
                "give joint_accelerations (inverse dynamics) or torques (forward dynamics), or ask for \
                 quantities with \"include\"",
            );
            None
        }
    };
    if !errors.is_empty() {
        return Err(errors.0);
    }
    match (q, v, mode) {
        (Some(q), Some(v), Some(mode)) => Ok(ProblemIn { pointer: base.to_string(), q, v, mode }),
        _ => Err(vec![FieldError::new(base, "invalid problem")]),
    }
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

/// Parses the payload at `pointer` into a validated [`Payload`].
pub fn parse_payload_at(p: &PayloadIn, pointer: &str) -> Result<Payload, Vec<FieldError>> {
    let payload = Payload {
        mass: p.mass,
        com_in_hand: p.center_of_mass.to_vec(),
        inertia_about_com: p.inertia.map(|r| Mat3::from_fn(|i, j| r[i][j])),
    };
    payload.validate().map_err(|e| {
        use crate::dynamics::PayloadError as E;
        let field = match e {
            E::NotFinite("mass") | E::NegativeMass(_) => "mass",
            E::NotFinite("center_of_mass") => "center_of_mass",
            _ => "inertia",
        };
        vec![FieldError::new(join_pointer(pointer, field), e.to_string())]
    })?;
    Ok(payload)
}

fn matrix_out(m: &JointMatrix, scale: f64) -> Vec<[f64; N_JOINTS]> {
    (0..N_JOINTS).map(|i| std::array::from_fn(|j| m[(i, j)] * scale)).collect()
}

/// Answers one problem with the core ([`evaluate`]) in the request's units; `Err` is a 422 for
/// a problem the model cannot answer.
fn solve(
    engine: &Engine,
    efforts: &JointVector,
    set: &TermSet,
    unit: AngleUnit,
    p: &ProblemIn,
) -> Result<DynamicsResult, FieldError> {
    let e = evaluate(engine, &p.q, &p.v, p.mode, set).map_err(|SingularMassMatrix(k)| {
        FieldError::new(
            join_pointer(&p.pointer, "joints"),
            format!(
                "the point-mass model's mass matrix is singular here (no point mass moves with joint {}), \
                 so forward dynamics is undefined; use \"mass_placement\": \"com\" or \"dynamics_model\": \
                 \"rigid_body\"",
                JOINT_NAMES[k.min(N_JOINTS - 1)]
            ),
        )
    })?;
    if !e.is_finite() {
        return Err(FieldError::new(
            p.pointer.clone(),
            "the inputs are too large: the result overflows the range of double-precision numbers",
        ));
    }
    // Matrices act on the request's angle unit (N·m per unit/s²): scaled by rad per unit.
    let scale = unit.rad_per_unit();
    let joints = |v: Option<JointVector>| v.map(|v| JointsOut::from_array(&v));
    Ok(DynamicsResult {
        torques: joints(e.torques),
        joint_accelerations: e.joint_accelerations.map(|a| JointsOut::from_rad(&a, unit)),
        mass_matrix: e.mass_matrix.map(|m| matrix_out(&m, scale)),
        coriolis_matrix: e.coriolis_matrix.map(|m| matrix_out(&m, scale)),
        coriolis_torques: joints(e.coriolis_torques),
        gravity_torques: joints(e.gravity_torques),
        kinetic_energy: e.kinetic_energy,
        potential_energy: e.potential_energy,
        effort_limit_exceeded: e
            .applied
            .map(|tau| joints_over_effort(efforts, &tau).map(|k| JOINT_NAMES[k].to_string()).collect()),
    })
}

super::endpoint::post_handler! {
    /// Inverse and forward dynamics.
    ///
    /// Inverse: `joints`, `joint_velocities`, `joint_accelerations` → `torques` (RNEA). Forward:
    /// `joints`, `joint_velocities`, `torques` → `joint_accelerations` (ABA). `include` adds the
    /// mass matrix (CRBA), the Christoffel Coriolis matrix, `C q̇`, gravity torques and energies.
    /// Torques beyond the URDF effort limits are listed in `effort_limit_exceeded`. A batch gives
    /// each item of `configurations` its own vectors; every other option applies to all items.
    dynamics: DynamicsOp, "/dynamics", tag "dynamics", body DynamicsRequest,
    ok (status = 200, description = "The dynamics (or one result per item)", body = DynamicsResponse),
    invalid "Invalid request (limits, lengths, names, a non-physical payload, conflicting fields)"
}

/// The validated dynamics request.
pub struct DynamicsProblems {
    head: DynamicsHead,
    unit: AngleUnit,
    engine: Engine,
    efforts: JointVector,
    inc: TermSet,
    problems: Problems<ProblemIn>,
}

/// `POST /dynamics` as an [`Endpoint`].
pub struct DynamicsOp;

impl Endpoint for DynamicsOp {
    // One arm, the URDF's inertias (no `model`), no `tool`.
    const TAKES: Takes = Takes { model: false, tool: false, calibration: true, ..Takes::ONE_ARM };
    type Request = DynamicsRequest;
    type Valid = DynamicsProblems;

    fn validate(req: Self::Request, state: &AppState, _: Option<&str>) -> Result<Self::Valid, ApiError> {
        let mut errors = Errors::default();
        let c: Common = req.common.validate(Self::TAKES, &mut errors);
        let robot = c.robot(&state.robot);
        let arm = robot.arm(c.side());
        let inc = term_set(&req.include);
        // One problem or a batch; a batch carries its vectors in its items.
        let batch = req.configurations;
        if batch.is_some() {
            for (name, given) in [
                ("joint_velocities", req.joint_velocities.is_some()),
                ("joint_accelerations", req.joint_accelerations.is_some()),
                ("torques", req.torques.is_some()),
            ] {
                if given {
                    errors.push(
                        format!("/{name}"),
                        format!("with \"configurations\", give {name} inside each item"),
                    );
                }
            }
        }
        let (joint_velocities, joint_accelerations, torques) =
            (req.joint_velocities, req.joint_accelerations, req.torques);
        let single =
            req.joints.map(|joints| DynamicsItem { joints, joint_velocities, joint_accelerations, torques });
        let problems = Problems::select(single, batch, Names::FIELDS, state.limits.max_batch)
            .map_err(|e| errors.fail(e))?;
        let problems = problems
            .validate(&mut errors, |p, raw| parse_problem(p, raw, arm, c.unit, c.check_limits, inc.any()));

        let gravity_in_frame = req.gravity.unwrap_or(dynamics::DEFAULT_GRAVITY);
        if !gravity_in_frame.iter().all(|g| g.is_finite()) {
            errors.push("/gravity", "gravity must be three finite numbers [gx, gy, gz] in m/s²");
        }
        let payload = req.payload.as_ref().and_then(|p| errors.take(parse_payload_at(p, "/payload")));
        let rigid_body = req.dynamics_model == DynamicsModelName::RigidBody;
        errors.only(
            rigid_body && req.mass_placement.is_some(),
            "/mass_placement",
            "\"dynamics_model\": \"point_mass\"",
        );
        errors.finish()?;

        let gravity = arm.x_base_frame(c.frame.into()).rotation * Vec3::from(gravity_in_frame);
        let placement = req.mass_placement.unwrap_or_default();
        let engine = match req.dynamics_model {
            DynamicsModelName::RigidBody => Engine::Rigid(dynamics_model(arm, gravity, payload.as_ref())?),
            DynamicsModelName::PointMass => Engine::PointMass(
                PointMassModel::new(arm, placement.into(), gravity, payload.as_ref())
                    .map_err(|e| ApiError::invalid_field("/payload", e.to_string()))?,
            ),
        };
        let head = DynamicsHead {
            arm: c.arm,
            frame: c.frame,
            units: c.units().with_dynamics(),
            dynamics_model: req.dynamics_model,
            mass_placement: (req.dynamics_model == DynamicsModelName::PointMass).then_some(placement),
            gravity: gravity_in_frame,
        };
        let efforts = std::array::from_fn(|k| arm.limits[k].effort);
        Ok(DynamicsProblems { head, unit: c.unit, engine, efforts, inc, problems })
    }

    fn heavy(v: &Self::Valid) -> bool {
        v.problems.len() >= BLOCKING_BATCH
    }

    fn answer(v: Self::Valid) -> Result<Reply, ApiError> {
        let mut results = Vec::with_capacity(v.problems.len());
        let mut errors = Errors::default();
        for p in &v.problems.items {
            match solve(&v.engine, &v.efforts, &v.inc, v.unit, p) {
                Ok(r) => results.push(r),
                Err(e) => errors.0.push(e),
            }
        }
        errors.finish()?;
        let body = v.problems.answer(results)?;
        Reply::json(&DynamicsResponse { head: v.head, body })
    }
}

objects_only!(PayloadPerArm, DynamicsItem; serialize: PayloadIn);
