//! `POST /dynamics`: inverse and forward dynamics, single or batch, with the rigid-body model
//! (Featherstone's algorithms) or the seed paper's point-mass model.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::endpoint::{BLOCKING_BATCH, Endpoint, Reply};
use super::error::{ApiError, Errors, FieldError};
use super::wire::envelope::Pointer;
use super::wire::pointer::join as join_pointer;
use super::wire::{
    AngleUnit, Answer, ArmName, Common, CommonOptions, FrameName, Head, JointInput, JointVectorSchema,
    JointsOut, Names, Position, Problems, Quantity, Takes, Units,
};
use crate::dynamics::point_mass::PointMassTerms;
use crate::dynamics::{self, DynamicsModel, JointMatrix, MassPlacement, Payload, PointMassModel};
use crate::math::{Mat3, Vec3};
use crate::model::{Arm, JOINT_NAMES, JointVector, N_JOINTS};

/// Slack on effort limits \[N·m\]: a torque this far above its limit is not reported.
const EFFORT_SLACK: f64 = 1e-9;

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
#[serde(deny_unknown_fields)]
#[schema(example = json!({"mass": 1.0, "center_of_mass": {"x": 0.0, "y": 0.0, "z": 0.08}}))]
pub struct PayloadIn {
    /// Mass \[kg\], at least zero.
    pub mass: f64,
    /// Centre of mass in the hand frame \[m\].
    pub center_of_mass: Position,
    /// Rotational inertia about the centre of mass, hand-frame axes, row-major 3×3 \[kg·m²\]:
    /// symmetric, positive semi-definite, principal moments obeying the triangle inequality.
    /// Left out: a point mass.
    #[serde(default)]
    pub inertia: Option<[[f64; 3]; 3]>,
}

/// One problem of a batch: the same fields as a single request's.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct DynamicsItem {
    /// Joint positions.
    #[schema(value_type = JointVectorSchema)]
    pub joints: JointInput,
    /// Joint velocities (rad/s, or deg/s); zero when left out.
    #[schema(value_type = Option<JointVectorSchema>)]
    #[serde(default)]
    pub joint_velocities: Option<JointInput>,
    /// Inverse dynamics: joint accelerations (rad/s², or deg/s²).
    #[schema(value_type = Option<JointVectorSchema>)]
    #[serde(default)]
    pub joint_accelerations: Option<JointInput>,
    /// Forward dynamics: joint torques \[N·m\].
    #[schema(value_type = Option<JointVectorSchema>)]
    #[serde(default)]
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
    #[serde(default)]
    pub mass_placement: Option<MassPlacementName>,
    /// Gravitational acceleration `[gx, gy, gz]` \[m/s²\] in `frame` (default `[0, 0, -9.81]`).
    #[serde(default)]
    pub gravity: Option<[f64; 3]>,
    /// A payload on the hand, added to the W2 body (the point-mass model adds it as one more
    /// point mass and ignores its inertia).
    #[serde(default)]
    pub payload: Option<PayloadIn>,
    /// Extra quantities to return.
    #[serde(default)]
    pub include: Vec<IncludeTerm>,
    /// Joint positions (one problem).
    #[schema(value_type = Option<JointVectorSchema>)]
    #[serde(default)]
    pub joints: Option<JointInput>,
    /// Joint velocities (rad/s, or deg/s); zero when left out.
    #[schema(value_type = Option<JointVectorSchema>)]
    #[serde(default)]
    pub joint_velocities: Option<JointInput>,
    /// Inverse dynamics: joint accelerations (rad/s², or deg/s²).
    #[schema(value_type = Option<JointVectorSchema>)]
    #[serde(default)]
    pub joint_accelerations: Option<JointInput>,
    /// Forward dynamics: joint torques \[N·m\].
    #[schema(value_type = Option<JointVectorSchema>)]
    #[serde(default)]
    pub torques: Option<JointInput>,
    /// A batch: each item has its own `joints`, `joint_velocities` and `joint_accelerations` or
    /// `torques`; the response has `results` in the same order.
    #[serde(default)]
    pub configurations: Option<Vec<DynamicsItem>>,
}

/// The dynamics of one problem.
#[derive(Debug, Default, Serialize, Deserialize, ToSchema)]
pub struct DynamicsResult {
    /// Inverse dynamics: the joint torques `M q̈ + C q̇ + g` \[N·m\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub torques: Option<JointsOut>,
    /// Forward dynamics: the joint accelerations (rad/s², or deg/s²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint_accelerations: Option<JointsOut>,
    /// Joints whose torque (computed, or given for forward dynamics) exceeds the URDF effort
    /// limit in magnitude; empty when all are within. Absent when no torques are involved.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub effort_limit_exceeded: Option<Vec<String>>,
    /// `M(q)`, row-major 7×7, in N·m per rad/s² (kg·m²), or per deg/s² with `angle_unit: "deg"`,
    /// so that `τ = M q̈ + C q̇ + g` holds in the request's units.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_matrix: Option<Vec<[f64; N_JOINTS]>>,
    /// `C(q, q̇)`, row-major 7×7, in N·m per rad/s (or per deg/s); `Ṁ = C + Cᵀ`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coriolis_matrix: Option<Vec<[f64; N_JOINTS]>>,
    /// `C(q, q̇) q̇` \[N·m\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coriolis_torques: Option<JointsOut>,
    /// `g(q)`: the torques that hold the arm still against gravity \[N·m\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity_torques: Option<JointsOut>,
    /// Kinetic energy \[J\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kinetic_energy: Option<f64>,
    /// Potential energy `−Σ mᵢ gᵀ cᵢ` \[J\], zero with every centre of mass at the base origin.
    #[serde(default, skip_serializing_if = "Option::is_none")]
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
    pub gravity: [f64; 3],
}

impl Head for DynamicsHead {
    const ANSWER: &'static str = "DynamicsResponse";
}

/// The answer to a dynamics request: the head, then one result's fields or `results`.
pub type DynamicsResponse = Answer<DynamicsHead, DynamicsResult>;

/// What is asked of one problem.
#[derive(Clone, Copy, Debug)]
enum Mode {
    Inverse(JointVector),
    Forward(JointVector),
    TermsOnly,
}

/// One validated problem.
#[derive(Clone, Debug)]
struct ProblemIn {
    pointer: String,
    q: JointVector,
    v: JointVector,
    mode: Mode,
}

/// The model a request computes with (one per request, so its size does not matter).
#[derive(Clone, Copy, Debug)]
#[allow(clippy::large_enum_variant)]
enum Engine {
    Rigid(DynamicsModel),
    PointMass(PointMassModel),
}

#[derive(Clone, Copy, Debug, Default)]
struct Includes {
    mass_matrix: bool,
    coriolis_matrix: bool,
    coriolis_torques: bool,
    gravity_torques: bool,
    kinetic_energy: bool,
    potential_energy: bool,
}

impl Includes {
    fn new(terms: &[IncludeTerm]) -> Self {
        let mut i = Includes::default();
        for t in terms {
            match t {
                IncludeTerm::MassMatrix => i.mass_matrix = true,
                IncludeTerm::CoriolisMatrix => i.coriolis_matrix = true,
                IncludeTerm::CoriolisTorques => i.coriolis_torques = true,
                IncludeTerm::GravityTorques => i.gravity_torques = true,
                IncludeTerm::KineticEnergy => i.kinetic_energy = true,
                IncludeTerm::PotentialEnergy => i.potential_energy = true,
            }
        }
        i
    }

    fn any(&self) -> bool {
        self.mass_matrix
            || self.coriolis_matrix
            || self.coriolis_torques
            || self.gravity_torques
            || self.kinetic_energy
            || self.potential_energy
    }
}

/// The raw vectors of one problem, from the top level or a batch item.
struct RawProblem {
    joints: JointInput,
    velocities: Option<JointInput>,
    accelerations: Option<JointInput>,
    torques: Option<JointInput>,
}

/// Parses one problem's vectors, each at `<base>/<field>`.
fn parse_problem(
    pointer: Pointer,
    raw: RawProblem,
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
    let v = match &raw.velocities {
        Some(v) => errors.take(vector(v, "joint_velocities", unit)),
        None => Some([0.0; N_JOINTS]),
    };
    let mode = match (&raw.accelerations, &raw.torques) {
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

/// Parses the payload at `/payload` into a validated [`Payload`].
pub fn parse_payload(p: &PayloadIn) -> Result<Payload, Vec<FieldError>> {
    let payload = Payload {
        mass: p.mass,
        com_in_hand: p.center_of_mass.to_vec(),
        inertia_about_com: p.inertia.map(|r| Mat3::from_fn(|i, j| r[i][j])),
    };
    payload.validate().map_err(|e| {
        use crate::dynamics::PayloadError as E;
        let pointer = match e {
            E::NotFinite("mass") | E::NegativeMass(_) => "/payload/mass",
            E::NotFinite("center_of_mass") => "/payload/center_of_mass",
            _ => "/payload/inertia",
        };
        vec![FieldError::new(pointer, e.to_string())]
    })?;
    Ok(payload)
}

fn matrix_out(m: &JointMatrix, scale: f64) -> Vec<[f64; N_JOINTS]> {
    (0..N_JOINTS).map(|i| std::array::from_fn(|j| m[(i, j)] * scale)).collect()
}

fn exceeded(efforts: &JointVector, tau: &JointVector) -> Vec<String> {
    (0..N_JOINTS)
        .filter(|&k| tau[k].abs() > efforts[k] + EFFORT_SLACK)
        .map(|k| JOINT_NAMES[k].to_string())
        .collect()
}

/// The quantities `include` can ask for, of one model at one state `(q, q̇)` \[SI: rad, rad/s\].
trait Terms {
    /// `M(q)` \[N·m per rad/s²\].
    fn mass_matrix(&self) -> JointMatrix;
    /// `C(q, q̇)` \[N·m per rad/s\].
    fn coriolis_matrix(&self) -> JointMatrix;
    /// `C(q, q̇) q̇` \[N·m\].
    fn coriolis_torques(&self) -> JointVector;
    /// `g(q)` \[N·m\].
    fn gravity_torques(&self) -> JointVector;
    /// Kinetic energy \[J\].
    fn kinetic_energy(&self) -> f64;
    /// Potential energy \[J\].
    fn potential_energy(&self) -> f64;
}

/// The rigid-body model at `(q, v)`: each term is computed when asked for.
struct RigidBodyTerms<'a> {
    model: &'a DynamicsModel,
    q: &'a JointVector,
    v: &'a JointVector,
}

impl Terms for RigidBodyTerms<'_> {
    fn mass_matrix(&self) -> JointMatrix {
        dynamics::mass_matrix(self.model, self.q)
    }

    fn coriolis_matrix(&self) -> JointMatrix {
        dynamics::coriolis_matrix(self.model, self.q, self.v)
    }

    fn coriolis_torques(&self) -> JointVector {
        dynamics::coriolis_torques(self.model, self.q, self.v)
    }

    fn gravity_torques(&self) -> JointVector {
        dynamics::gravity_torques(self.model, self.q)
    }

    fn kinetic_energy(&self) -> f64 {
        dynamics::kinetic_energy(self.model, self.q, self.v)
    }

    fn potential_energy(&self) -> f64 {
        dynamics::potential_energy(self.model, self.q)
    }
}

/// The point-mass model's terms at `(q, v)`, computed together beforehand.
struct PointMassState<'a> {
    terms: &'a PointMassTerms,
    v: &'a JointVector,
}

impl Terms for PointMassState<'_> {
    fn mass_matrix(&self) -> JointMatrix {
        self.terms.mass_matrix
    }

    fn coriolis_matrix(&self) -> JointMatrix {
        self.terms.coriolis_matrix
    }

    fn coriolis_torques(&self) -> JointVector {
        self.terms.coriolis_torques(self.v)
    }

    fn gravity_torques(&self) -> JointVector {
        self.terms.gravity_torques
    }

    fn kinetic_energy(&self) -> f64 {
        self.terms.kinetic_energy(self.v)
    }

    fn potential_energy(&self) -> f64 {
        self.terms.potential_energy
    }
}

/// Sets the terms `inc` asks for in `r`; matrices are scaled by `scale` (rad per angle unit) so
/// that they act on the request's units.
fn add_terms(r: &mut DynamicsResult, inc: &Includes, t: &impl Terms, scale: f64) {
    if inc.mass_matrix {
        r.mass_matrix = Some(matrix_out(&t.mass_matrix(), scale));
    }
    if inc.coriolis_matrix {
        r.coriolis_matrix = Some(matrix_out(&t.coriolis_matrix(), scale));
    }
    if inc.coriolis_torques {
        r.coriolis_torques = Some(JointsOut::from_array(&t.coriolis_torques()));
    }
    if inc.gravity_torques {
        r.gravity_torques = Some(JointsOut::from_array(&t.gravity_torques()));
    }
    if inc.kinetic_energy {
        r.kinetic_energy = Some(t.kinetic_energy());
    }
    if inc.potential_energy {
        r.potential_energy = Some(t.potential_energy());
    }
}

/// Computes one problem; `Err` is a 422 for a problem the model cannot answer.
fn solve(
    engine: &Engine,
    efforts: &JointVector,
    inc: &Includes,
    unit: AngleUnit,
    p: &ProblemIn,
) -> Result<DynamicsResult, FieldError> {
    let (q, v) = (&p.q, &p.v);
    let mut r = DynamicsResult::default();
    let scale = unit.rad_per_unit();
    let applied: Option<JointVector> = match engine {
        Engine::Rigid(model) => {
            let applied = match p.mode {
                Mode::Inverse(a) => {
                    let tau = dynamics::rnea(model, q, v, &a);
                    r.torques = Some(JointsOut::from_array(&tau));
                    Some(tau)
                }
                Mode::Forward(tau) => {
                    let a = dynamics::aba(model, q, v, &tau);
                    r.joint_accelerations = Some(JointsOut::from_rad(&a, unit));
                    Some(tau)
                }
                Mode::TermsOnly => None,
            };
            add_terms(&mut r, inc, &RigidBodyTerms { model, q, v }, scale);
            applied
        }
        Engine::PointMass(model) => {
            let t: PointMassTerms = model.terms(q, v);
            let applied = match p.mode {
                Mode::Inverse(a) => {
                    let tau = t.inverse_dynamics(v, &a);
                    r.torques = Some(JointsOut::from_array(&tau));
                    Some(tau)
                }
                Mode::Forward(tau) => {
                    let a = t.forward_dynamics(v, &tau).map_err(|e| {
                        FieldError::new(
                            join_pointer(&p.pointer, "joints"),
                            format!(
                                "the point-mass model's mass matrix is singular here (no point mass moves \
                                 with joint {}), so forward dynamics is undefined; use \"mass_placement\": \
                                 \"com\" or \"dynamics_model\": \"rigid_body\"",
                                JOINT_NAMES[e.0.min(N_JOINTS - 1)]
                            ),
                        )
                    })?;
                    r.joint_accelerations = Some(JointsOut::from_rad(&a, unit));
                    Some(tau)
                }
                Mode::TermsOnly => None,
            };
            add_terms(&mut r, inc, &PointMassState { terms: &t, v }, scale);
            applied
        }
    };
    r.effort_limit_exceeded = applied.map(|tau| exceeded(efforts, &tau));
    if !result_is_finite(&r) {
        return Err(FieldError::new(
            p.pointer.clone(),
            "the inputs are too large: the result overflows the range of double-precision numbers",
        ));
    }
    Ok(r)
}

fn result_is_finite(r: &DynamicsResult) -> bool {
    let joints =
        |j: &Option<JointsOut>| j.as_ref().is_none_or(|j| j.to_array().iter().all(|v| v.is_finite()));
    let matrix = |m: &Option<Vec<[f64; N_JOINTS]>>| {
        m.as_ref().is_none_or(|m| m.iter().flatten().all(|v| v.is_finite()))
    };
    let scalar = |s: &Option<f64>| s.is_none_or(f64::is_finite);
    joints(&r.torques)
        && joints(&r.joint_accelerations)
        && joints(&r.coriolis_torques)
        && joints(&r.gravity_torques)
        && matrix(&r.mass_matrix)
        && matrix(&r.coriolis_matrix)
        && scalar(&r.kinetic_energy)
        && scalar(&r.potential_energy)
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
    inc: Includes,
    problems: Problems<ProblemIn>,
}

/// `POST /dynamics` as an [`Endpoint`].
pub struct DynamicsOp;

impl Endpoint for DynamicsOp {
    type Request = DynamicsRequest;
    type Valid = DynamicsProblems;

    fn validate(
        req: DynamicsRequest,
        state: &AppState,
        _accept: Option<&str>,
    ) -> Result<DynamicsProblems, ApiError> {
        let mut errors = Errors::default();
        let c: Common =
            req.common.validate(Takes { both_arms: false, model: false, tool: false }, &mut errors);
        let arm = state.robot.arm(c.side());
        let inc = Includes::new(&req.include);
        // One problem or a batch; a batch carries its vectors in its items.
        let batch = req.configurations.map(|items| {
            items
                .into_iter()
                .map(|item| RawProblem {
                    joints: item.joints,
                    velocities: item.joint_velocities,
                    accelerations: item.joint_accelerations,
                    torques: item.torques,
                })
                .collect::<Vec<_>>()
        });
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
        let (velocities, accelerations, torques) =
            (req.joint_velocities, req.joint_accelerations, req.torques);
        let single = req.joints.map(|joints| RawProblem { joints, velocities, accelerations, torques });
        let problems = Problems::select(single, batch, Names::FIELDS, state.limits.max_batch)?;
        let problems = problems
            .validate(&mut errors, |p, raw| parse_problem(p, raw, arm, c.unit, c.check_limits, inc.any()));

        let gravity_in_frame = req.gravity.unwrap_or(dynamics::DEFAULT_GRAVITY);
        if !gravity_in_frame.iter().all(|g| g.is_finite()) {
            errors.push("/gravity", "gravity must be three finite numbers [gx, gy, gz] in m/s²");
        }
        let payload = req.payload.as_ref().and_then(|p| errors.take(parse_payload(p)));
        if req.mass_placement.is_some() && req.dynamics_model == DynamicsModelName::RigidBody {
            errors
                .push("/mass_placement", "mass_placement applies to \"dynamics_model\": \"point_mass\" only");
        }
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

    fn heavy(v: &DynamicsProblems) -> bool {
        v.problems.len() >= BLOCKING_BATCH
    }

    fn answer(v: DynamicsProblems) -> Result<Reply, ApiError> {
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
