//! `POST /jacobian`: the end-effector's geometric Jacobian and its singular value analysis,
//! single or batch.

use axum::Json;
use axum::extract::State;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use super::AppState;
use super::batch::{Answers, compute_problems};
use super::error::{ApiError, BodyErrors, Errors, Problem};
use super::extract::ApiJson;
use super::types::{
    AngleUnit, ArmName, FrameName, JointVectorSchema, JointsOut, ModelName, PoseIn, Units,
    bounded_or_default, parse_bounded_tool, parse_joint_positions, single_or_batch, yes,
};
use crate::kinematics::analysis::{JacobianAnalysis, NEAR_SINGULAR_THRESHOLD};
use crate::kinematics::jacobian::{ExpressedIn, Jacobian, ee_pose_and_jacobian, per_degree, rotate_rows};
use crate::math::{Mat3, Se3};
use crate::model::{Arm, Chain, JointVector};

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

/// Where the rows of the answers are expressed: `frame` axes (rotation `r_base_frame`) or the
/// end-effector's.
#[derive(Clone, Copy, Debug)]
pub struct Axes {
    /// The request frame's orientation in the base frame.
    pub r_base_frame: Mat3,
    /// Frame or end-effector axes.
    pub expressed_in: ExpressedIn,
}

impl Axes {
    /// The axes of `frame` of `arm`, or the end-effector's.
    pub fn new(arm: &Arm, frame: FrameName, expressed_in: ExpressedInName) -> Self {
        Self { r_base_frame: arm.x_base_frame(frame.into()).rotation, expressed_in: expressed_in.into() }
    }

    /// The end-effector pose and the SI Jacobian (m/rad, rad/rad) with rows in these axes.
    pub fn jacobian(&self, chain: &Chain, q: &JointVector, tool: Option<&Se3>) -> (Se3, Jacobian) {
        let (x_base_ee, j_base) = ee_pose_and_jacobian(chain, q, tool);
        let r = match self.expressed_in {
            ExpressedIn::Frame => self.r_base_frame,
            ExpressedIn::EndEffector => x_base_ee.rotation,
        };
        (x_base_ee, rotate_rows(&j_base, &r))
    }
}

/// A Jacobian request: `joints` (one configuration) or `configurations` (a batch).
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({"arm": "left", "joints": {"s0": 0.0, "s1": -0.55, "e0": 0.0, "e1": 0.75, "w0": 0.0, "w1": 1.26, "w2": 0.0}}))]
pub struct JacobianRequest {
    /// Which arm (default `left`).
    #[serde(default)]
    pub arm: ArmName,
    /// Frame whose axes the rows are expressed in (default `base`).
    #[serde(default)]
    pub frame: FrameName,
    /// `frame` (default) or `end_effector`: the axes of the rows.
    #[serde(default)]
    pub expressed_in: ExpressedInName,
    /// Kinematic model (default `urdf`).
    #[serde(default)]
    pub model: ModelName,
    /// Unit of every angle in the request and response (default `rad`). With `deg` the
    /// Jacobian maps deg/s to (m/s, deg/s): its linear rows are multiplied by π/180 and its
    /// angular rows are unchanged.
    #[serde(default)]
    pub angle_unit: AngleUnit,
    /// Reject joint values outside the URDF limits (default true).
    #[serde(default = "yes")]
    pub check_limits: bool,
    /// One joint vector.
    #[schema(value_type = Option<JointVectorSchema>)]
    #[serde(default)]
    pub joints: Option<Value>,
    /// A batch of joint vectors; the response has `results` in the same order.
    #[schema(value_type = Option<Vec<JointVectorSchema>>)]
    #[serde(default)]
    pub configurations: Option<Vec<Value>>,
    /// A tool centre point relative to the hand frame; the end-effector becomes that point.
    #[serde(default)]
    pub tool: Option<PoseIn>,
    /// Also return the singular directions (default false).
    #[serde(default)]
    pub singular_directions: bool,
    /// `near_singular` is set when the smallest singular value is below this (m/rad, default
    /// 0.04; must be positive). A `tool` offset is at most 1000 m.
    #[serde(default)]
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

/// What every Jacobian answer echoes.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct JacobianHeader {
    /// The arm.
    pub arm: ArmName,
    /// The frame whose axes the rows use (unless `expressed_in` is `end_effector`).
    pub frame: FrameName,
    /// The axes of the rows.
    pub expressed_in: ExpressedInName,
    /// The kinematic model used.
    pub model: ModelName,
    /// Units of the response.
    pub units: Units,
    /// The threshold `near_singular` was decided with (m/rad).
    pub near_singular_threshold: f64,
}

/// The answer to a single Jacobian request: the echo and the result's fields side by side.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct JacobianSingleResponse {
    /// The echoed options.
    #[serde(flatten)]
    pub header: JacobianHeader,
    /// The result.
    #[serde(flatten)]
    pub result: JacobianResult,
}

/// The answer to a batch Jacobian request.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct JacobianBatchResponse {
    /// The echoed options.
    #[serde(flatten)]
    pub header: JacobianHeader,
    /// One result per configuration, in order.
    pub results: Vec<JacobianResult>,
}

/// The answer to a Jacobian request: single or batch.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
#[serde(untagged)]
pub enum JacobianResponse {
    /// For `joints`.
    Single(Box<JacobianSingleResponse>),
    /// For `configurations`.
    Batch(JacobianBatchResponse),
}

/// The results, or a 500 (logged) when the SVD of a Jacobian failed.
pub(crate) fn svd_succeeded<T>(results: Option<T>) -> Result<T, ApiError> {
    results.ok_or_else(|| {
        tracing::error!("the SVD of a finite Jacobian failed");
        ApiError::internal()
    })
}

/// The geometric Jacobian.
///
/// The 6×7 Jacobian of the end-effector (the hand, or the tool point), rows `[vx, vy, vz, wx,
/// wy, wz]`, with its singular values, manipulability, condition number and numerical rank.
/// Near a singularity these are reported, finite, and flagged (`near_singular`); the condition
/// number is `null` when the rank drops below 6.
#[utoipa::path(
    post,
    path = "/jacobian",
    tag = "kinematics",
    request_body = JacobianRequest,
    responses(
        (status = 200, description = "The Jacobian (or Jacobians) and analysis", body = JacobianResponse),
        BodyErrors,
        (status = 422, description = "Invalid request (limits, lengths, names, options)", body = Problem, content_type = "application/problem+json"),
    )
)]
pub async fn jacobian(
    State(state): State<AppState>,
    ApiJson(req): ApiJson<JacobianRequest>,
) -> Result<Json<JacobianResponse>, ApiError> {
    let arm = state.robot.arm(req.arm.into());
    let unit = req.angle_unit;
    let (is_batch, items) = single_or_batch(
        req.joints.as_ref(),
        req.configurations.as_ref(),
        "joints",
        "configurations",
        state.limits.max_batch,
    )?;
    let mut errors = Errors::default();
    let threshold = bounded_or_default(
        req.near_singular_threshold,
        NEAR_SINGULAR_THRESHOLD,
        (f64::MIN_POSITIVE, f64::MAX),
        "/near_singular_threshold",
        &mut errors,
    );
    let tool = parse_bounded_tool(req.tool.as_ref(), unit, &mut errors);
    let configs: Vec<JointVector> = items
        .iter()
        .filter_map(|(ptr, v)| errors.take(parse_joint_positions(v, ptr, arm, unit, req.check_limits)))
        .collect();
    errors.finish()?;

    let chain = *arm.chain(req.model.into());
    let axes = Axes::new(arm, req.frame, req.expressed_in);
    let directions = req.singular_directions;
    let compute = move || -> Option<Vec<JacobianResult>> {
        configs
            .iter()
            .map(|q| jacobian_result(&chain, &axes, q, tool.as_ref(), threshold, directions, unit))
            .collect()
    };
    let results = svd_succeeded(compute_problems(items.len(), compute).await?)?;

    let header = JacobianHeader {
        arm: req.arm,
        frame: req.frame,
        expressed_in: req.expressed_in,
        model: req.model,
        units: Units::new(unit),
        near_singular_threshold: threshold,
    };
    Ok(Json(match Answers::new(is_batch, results)? {
        Answers::Single(result) => {
            JacobianResponse::Single(Box::new(JacobianSingleResponse { header, result }))
        }
        Answers::Batch(results) => JacobianResponse::Batch(JacobianBatchResponse { header, results }),
    }))
}

/// The Jacobian answer of one configuration `q` \[rad\]; `None` only if the SVD fails.
pub fn jacobian_result(
    chain: &Chain,
    axes: &Axes,
    q: &JointVector,
    tool: Option<&Se3>,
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
