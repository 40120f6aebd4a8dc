//! `POST /jacobian`: the end-effector's geometric Jacobian and its singular value analysis,
//! single or batch. The file to copy for a new endpoint: the request and answer types, an
//! [`Endpoint`] (validation, then the answer from the core), and a thin handler.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::endpoint::{Endpoint, Reply};
use super::error::{ApiError, Errors};
use super::wire::pose::bounded_or_default;
use super::wire::{
    AngleUnit, Answer, ArmName, Common, CommonOptions, FrameName, Head, JointInput, JointsOut, ModelName,
    Names, Problems, Takes, Units,
};
use crate::kinematics::analysis::{JacobianAnalysis, NEAR_SINGULAR_THRESHOLD};
use crate::kinematics::jacobian::{Axes, ExpressedIn, per_degree};
use crate::model::{Chain, JointVector};

/// The axes a Jacobian or twist is expressed in; the reference point is always the
/// end-effector.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ExpressedInName {
    /// The axes of the request's `frame` (the default).
    #[default]
    Frame,
    /// The end-effector's own axes (the hand, or the tool).
    EndEffector,
}

impl From<ExpressedInName> for ExpressedIn {
    fn from(e: ExpressedInName) -> ExpressedIn {
        match e {
            ExpressedInName::Frame => ExpressedIn::Frame,
            ExpressedInName::EndEffector => ExpressedIn::EndEffector,
        }
    }
}

/// A Jacobian request: `joints` (one configuration) or `configurations` (a batch).
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({"arm": "left", "joints": {"s0": 0.0, "s1": -0.55, "e0": 0.0, "e1": 0.75, "w0": 0.0, "w1": 1.26, "w2": 0.0}}))]
pub struct JacobianRequest {
    /// The common options (`arm`, `frame`, `model`, `angle_unit`, `check_limits`, `tool`). With
    /// `"angle_unit": "deg"` the Jacobian maps deg/s to (m/s, deg/s): its linear rows are
    /// multiplied by π/180 and its angular rows are unchanged.
    #[serde(flatten)]
    pub common: CommonOptions,
    /// `frame` (default) or `end_effector`: the axes of the rows.
    #[serde(default)]
    pub expressed_in: ExpressedInName,
    /// One joint vector.
    pub joints: Option<JointInput>,
    /// A batch of joint vectors; the response has `results` in the same order.
    pub configurations: Option<Vec<JointInput>>,
    /// Also return the singular directions (default false).
    #[serde(default)]
    pub singular_directions: bool,
    /// `near_singular` is set when the smallest singular value is below this (m/rad, default
    /// 0.04; must be positive).
    #[schema(example = 0.04)]
    pub near_singular_threshold: Option<f64>,
}

/// The singular directions of a Jacobian, paired with `singular_values` by index.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct SingularDirections {
    /// Left singular vectors: unit twists `[vx, vy, vz, wx, wy, wz]` in the rows' axes (SI).
    pub twists: Vec<[f64; 6]>,
    /// Right singular vectors: unit joint-velocity directions.
    pub joint_velocities: Vec<JointsOut>,
    /// A unit joint-velocity direction that does not move the end-effector (self-motion).
    pub null_space: JointsOut,
}

/// The Jacobian of one configuration and its analysis.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct JacobianResult {
    /// 6×7, rows `[vx, vy, vz, wx, wy, wz]`, columns `s0` … `w2`; reference point the
    /// end-effector; m/rad and rad/rad (m/deg and deg/deg with `angle_unit: deg`).
    pub jacobian: [[f64; 7]; 6],
    /// `σ₁ ≥ … ≥ σ₆` of the SI Jacobian (m/rad; they do not depend on the axes).
    #[schema(min_items = 6, max_items = 6)]
    pub singular_values: [f64; 6],
    /// `√det(J Jᵀ) = σ₁ ⋯ σ₆` of the SI Jacobian.
    pub manipulability: f64,
    /// `σ₁ / σ₆`; `null` when the Jacobian is rank deficient (infinite).
    pub condition_number: Option<f64>,
    /// Numerical rank: singular values above `rank_tolerance`.
    pub rank: usize,
    /// `σ₁ · 7 · ε` (the LAPACK / NumPy `matrix_rank` tolerance).
    pub rank_tolerance: f64,
    /// Whether `σ₆ < near_singular_threshold`.
    pub near_singular: bool,
    /// With `singular_directions: true`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub singular_directions: Option<SingularDirections>,
}

/// The rows of every Jacobian: linear, then angular velocity.
pub const JACOBIAN_ROWS: [&str; 6] = ["vx", "vy", "vz", "wx", "wy", "wz"];

/// What every Jacobian answer echoes.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct JacobianHeader {
    /// The arm.
    pub arm: ArmName,
    /// The frame whose axes the rows use (unless `expressed_in` is `end_effector`).
    pub frame: FrameName,
    /// The axes of the rows.
    pub expressed_in: ExpressedInName,
    /// What the six rows of every Jacobian are: `["vx", "vy", "vz", "wx", "wy", "wz"]` (linear
    /// velocity of the reference point, then angular velocity); columns are `s0` … `w2`.
    pub rows: Vec<String>,
    /// The kinematic model used.
    pub model: ModelName,
    /// Units of the response.
    pub units: Units,
    /// The threshold `near_singular` was decided with (m/rad).
    pub near_singular_threshold: f64,
}

impl Head for JacobianHeader {
    const ANSWER: &'static str = "JacobianResponse";
}

/// The answer to a Jacobian request: the head, then one result's fields or `results`.
pub type JacobianResponse = Answer<JacobianHeader, JacobianResult>;

/// The results, or a 500 (logged) when the SVD of a Jacobian failed.
pub(crate) fn svd_succeeded<T>(results: Option<T>) -> Result<T, ApiError> {
    results.ok_or_else(|| {
        tracing::error!("the SVD of a finite Jacobian failed");
        ApiError::internal()
    })
}

super::endpoint::post_handler! {
    /// The geometric Jacobian.
    ///
    /// The 6×7 Jacobian of the end-effector (the hand, or the tool point), rows `[vx, vy, vz, wx,
    /// wy, wz]`, with its singular values, manipulability, condition number and numerical rank.
    /// Near a singularity these are reported, finite, and flagged (`near_singular`); the condition
    /// number is `null` when the rank drops below 6.
    jacobian: JacobianOp, "/jacobian", tag "kinematics", body JacobianRequest,
    ok (status = 200, description = "The Jacobian (or Jacobians) and analysis", body = JacobianResponse),
    invalid "Invalid request (limits, lengths, names, options)"
}

/// The validated Jacobian request.
pub struct JacobianProblems {
    common: Common,
    expressed_in: ExpressedInName,
    chain: Chain,
    axes: Axes,
    threshold: f64,
    directions: bool,
    configs: Problems<JointVector>,
}

/// `POST /jacobian` as an [`Endpoint`].
pub struct JacobianOp;

impl Endpoint for JacobianOp {
    const TAKES: Takes = Takes { calibration: true, ..Takes::ONE_ARM };
    type Request = JacobianRequest;
    type Valid = JacobianProblems;

    fn validate(req: Self::Request, state: &AppState, _: Option<&str>) -> Result<Self::Valid, ApiError> {
        let mut errors = Errors::default();
        let common = req.common.validate(Self::TAKES, &mut errors);
        let problems =
            Problems::select(req.joints, req.configurations, Names::JOINTS, state.limits.max_batch)
                .map_err(|e| errors.fail(e))?;
        let threshold = bounded_or_default(
            req.near_singular_threshold,
            NEAR_SINGULAR_THRESHOLD,
            (f64::MIN_POSITIVE, f64::MAX),
            "/near_singular_threshold",
            &mut errors,
        );
        let robot = common.robot(&state.robot);
        let arm = robot.arm(common.side());
        let configs = problems
            .validate(&mut errors, |p, q| q.positions(|| p.get(), arm, common.unit, common.check_limits));
        errors.finish()?;
        Ok(JacobianProblems {
            common,
            expressed_in: req.expressed_in,
            chain: *arm.chain(common.model.into()),
            axes: Axes::new(arm, common.frame.into(), req.expressed_in.into()),
            threshold,
            directions: req.singular_directions,
            configs,
        })
    }

    fn heavy(v: &Self::Valid) -> bool {
        v.configs.len() >= super::endpoint::BLOCKING_BATCH
    }

    fn answer(v: Self::Valid) -> Result<Reply, ApiError> {
        let c = v.common;
        let tool = c.x_hand_tool.as_ref();
        let results: Option<Vec<JacobianResult>> = v
            .configs
            .items
            .iter()
            .map(|q| jacobian_result(&v.chain, &v.axes, q, tool, v.threshold, v.directions, c.unit))
            .collect();
        let head = JacobianHeader {
            arm: c.arm,
            frame: c.frame,
            expressed_in: v.expressed_in,
            rows: JACOBIAN_ROWS.iter().map(|r| r.to_string()).collect(),
            model: c.model,
            units: c.units(),
            near_singular_threshold: v.threshold,
        };
        Reply::json(&JacobianResponse { head, body: v.configs.answer(svd_succeeded(results)?)? })
    }
}

/// The Jacobian answer of one configuration `q` \[rad\]; `None` only if the SVD fails.
pub fn jacobian_result(
    chain: &Chain,
    axes: &Axes,
    q: &JointVector,
    tool: Option<&crate::math::Se3>,
    threshold: f64,
    directions: bool,
    unit: AngleUnit,
) -> Option<JacobianResult> {
    let (_, j) = axes.jacobian(chain, q, tool);
    let a = JacobianAnalysis::new(&j, threshold)?;
    let shown = match unit {
        AngleUnit::Rad => j,
        AngleUnit::Deg => per_degree(&j),
    };
    let singular_directions = directions.then(|| SingularDirections {
        twists: (0..6).map(|i| std::array::from_fn(|r| a.svd.u[(r, i)])).collect(),
        joint_velocities: (0..6)
            .map(|i| JointsOut::from_array(&std::array::from_fn(|k| a.svd.v[(k, i)])))
            .collect(),
        null_space: JointsOut::from_array(&a.svd.null_direction()),
    });
    Some(JacobianResult {
        jacobian: std::array::from_fn(|r| std::array::from_fn(|c| shown[(r, c)])),
        singular_values: a.svd.singular_values,
        manipulability: a.manipulability,
        condition_number: a.condition_number,
        rank: a.rank,
        rank_tolerance: a.rank_tolerance,
        near_singular: a.near_singular,
        singular_directions,
    })
}
