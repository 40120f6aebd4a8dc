//! `POST /ik`: inverse kinematics, single target or batch.
//!
//! The request is validated into [`IkProblem`]s (targets moved into the base frame, angles in
//! radians), which are solved on the blocking pool, the targets of a batch in parallel (rayon).
//! Answers are deterministic: random restarts are seeded from the request (`random_seed`), so
//! only a search cut short by its time budget can differ between two runs.

use std::time::{Duration, Instant};

use axum::Json;
use axum::extract::State;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use super::batch::Answers;
use super::error::{ApiError, BodyErrors, Errors, Problem};
use super::extract::ApiJson;
use super::types::{
    AngleUnit, ArmName, FrameName, JointVectorSchema, JointsOut, ModelName, PoseIn, PoseOut, Units,
    limit_errors, parse_joint_values, parse_pose, parse_seed, parse_tool, single_or_batch, yes,
};
use super::{AppState, run_blocking};
use crate::kinematics::ik::geometric::{self, E0, GeometricModel, SphericalWristArm};
use crate::kinematics::ik::{IkMode, IkOutcome, IkProblem, IkSolution, Tolerance, numeric};
use crate::math::Se3;
use crate::model::dh::{EXACT_TABLE, PAPER_TABLE};
use crate::model::{JOINT_NAMES, JointVector, KinematicModel, N_JOINTS};

/// Default time budget of one target \[ms\].
pub const DEFAULT_TIMEOUT_MS: f64 = 50.0;
/// The server's cap on `timeout_ms`.
pub const MAX_TIMEOUT_MS: f64 = 1000.0;
/// The server's cap on `solutions`.
pub const MAX_SOLUTIONS: u32 = 64;
/// Wall-clock cap of a whole batch \[s\]: targets started after it get what one attempt finds
/// (status `timeout` unless that attempt solves them).
pub const MAX_BATCH_SECONDS: f64 = 30.0;

/// What the end-effector must match.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum IkModeName {
    /// Position and orientation (default).
    #[default]
    Pose,
    /// Position only; the orientation is free.
    Position,
}

/// The solver.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum IkMethod {
    /// Damped least squares / Levenberg–Marquardt with joint limits and random restarts (default).
    #[default]
    Numeric,
    /// The seed paper's closed form: E0 fixed, the 10 mm W0–W1 offset taken as zero; every
    /// branch inside the limits with its true error against the exact model.
    Geometric,
}

/// Accepted errors.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ToleranceIn {
    /// Largest position error \[m\] (default 1e-6).
    #[serde(default)]
    pub position: Option<f64>,
    /// Largest orientation error, the rotation angle (rad, or deg with `angle_unit: "deg"`;
    /// default 1e-6 rad).
    #[serde(default)]
    pub orientation: Option<f64>,
}

/// An inverse kinematics request: `target` (one pose) or `targets` (a batch).
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({
    "arm": "left",
    "target": {"position": {"x": 0.64, "y": 0.45, "z": 0.16}, "orientation": {"x": 0.0, "y": 1.0, "z": 0.0, "w": 0.0}},
    "solutions": 2
}))]
pub struct IkRequest {
    /// Which arm (default `left`).
    #[serde(default)]
    pub arm: ArmName,
    /// Frame of the target and of every returned pose (default `base`).
    #[serde(default)]
    pub frame: FrameName,
    /// Kinematic model (default `urdf`).
    #[serde(default)]
    pub model: ModelName,
    /// Unit of every angle in the request and response (default `rad`).
    #[serde(default)]
    pub angle_unit: AngleUnit,
    /// Reject a seed or fixed value outside the URDF limits (default true).
    #[serde(default = "yes")]
    pub check_limits: bool,
    /// The end-effector pose to reach.
    #[serde(default)]
    pub target: Option<PoseIn>,
    /// A batch of targets; the response has `results` in the same order. Every other option
    /// applies to each target.
    #[serde(default)]
    pub targets: Option<Vec<PoseIn>>,
    /// A tool centre point relative to the hand frame; the target is the tool's pose.
    #[serde(default)]
    pub tool: Option<PoseIn>,
    /// Where the search starts (default: the middle of every joint range); also the reference
    /// of `distance_from_seed`.
    #[schema(value_type = Option<JointVectorSchema>)]
    #[serde(default)]
    pub seed: Option<Value>,
    /// `pose` (default) or `position`.
    #[serde(default)]
    pub mode: IkModeName,
    /// Joints held at given values, keyed by name (`{"e0": 0.0}`).
    #[schema(value_type = Option<Object>, example = json!({"e0": 0.0}))]
    #[serde(default)]
    pub fixed: Option<Value>,
    /// `numeric` (default) or `geometric`.
    #[serde(default)]
    pub method: IkMethod,
    /// Geometric method: polish every branch to the exact model with the numeric solver.
    #[serde(default)]
    pub refine: bool,
    /// Distinct solutions wanted (default 1, at most 64); at least 0.1 rad apart in the max-norm.
    #[serde(default)]
    pub solutions: Option<u32>,
    /// Accepted errors (default 1e-6 m and 1e-6 rad).
    #[serde(default)]
    pub tolerance: Option<ToleranceIn>,
    /// Time budget of each target \[ms\] (default 50, at most 1000).
    #[serde(default)]
    pub timeout_ms: Option<f64>,
    /// Seeds the random restarts (default 0): the same request always gives the same answer.
    #[serde(default)]
    pub random_seed: Option<u64>,
}

/// One joint solution.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct IkSolutionOut {
    /// Joint angles, inside the limits.
    pub joints: JointsOut,
    /// The end-effector pose they reach (exact model), in `frame`.
    pub pose: PoseOut,
    /// Distance between reached and target position \[m\].
    pub position_error: f64,
    /// Rotation angle between reached and target orientation (rad or deg).
    pub orientation_error: f64,
    /// Euclidean joint-space distance from the seed (rad or deg).
    pub distance_from_seed: f64,
}

/// The closest pose reached when there is no solution.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct IkClosestOut {
    /// Joint angles, inside the limits.
    pub joints: JointsOut,
    /// The end-effector pose they reach, in `frame`.
    pub pose: PoseOut,
    /// Distance between reached and target position \[m\].
    pub position_error: f64,
    /// Rotation angle between reached and target orientation (rad or deg).
    pub orientation_error: f64,
}

/// How the search for one target ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum IkStatusName {
    /// At least one solution within tolerance and limits.
    Solved,
    /// None exists (target out of reach; geometric: no branch inside the limits).
    NoSolution,
    /// The time budget ran out first.
    Timeout,
}

/// The answer for one target.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct IkResult {
    /// How the search ended.
    pub status: IkStatusName,
    /// Solutions, nearest to the seed first (geometric without refine: every branch inside the
    /// limits, with its true error).
    pub solutions: Vec<IkSolutionOut>,
    /// Without a solution: the closest pose reached.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closest: Option<IkClosestOut>,
}

/// The answer to an inverse kinematics request.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct IkResponse {
    /// The arm.
    pub arm: ArmName,
    /// The frame of every pose.
    pub frame: FrameName,
    /// The kinematic model used.
    pub model: ModelName,
    /// The solver used.
    pub method: IkMethod,
    /// Pose or position.
    pub mode: IkModeName,
    /// Units of the response.
    pub units: Units,
    /// Single request: how the search ended.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub status: Option<IkStatusName>,
    /// Single request: the solutions.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solutions: Option<Vec<IkSolutionOut>>,
    /// Single request without a solution: the closest pose reached.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closest: Option<IkClosestOut>,
    /// Batch request: one result per target, in order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub results: Option<Vec<IkResult>>,
}

/// Inverse kinematics.
///
/// Joint solutions that put the end-effector (hand or tool) at `target`, or at each of
/// `targets`. The numeric solver handles full poses and positions, any fixed joints and several
/// distinct solutions; the geometric one is the seed paper's closed form with its true error.
/// Unreachable targets are answered with HTTP 200, `status` `no_solution` or `timeout`, and the
/// closest pose reached.
#[utoipa::path(
    post,
    path = "/ik",
    tag = "kinematics",
    request_body = IkRequest,
    responses(
        (status = 200, description = "Solutions, or the closest pose reached", body = IkResponse),
        BodyErrors,
        (status = 422, description = "Invalid request (degenerate pose, limits, names, options over the server's caps)", body = Problem, content_type = "application/problem+json"),
    )
)]
pub async fn ik(
    State(state): State<AppState>,
    ApiJson(req): ApiJson<IkRequest>,
) -> Result<Json<IkResponse>, ApiError> {
    let arm = state.robot.arm(req.arm.into());
    let unit = req.angle_unit;
    let (is_batch, items) = single_or_batch(
        req.target.as_ref(),
        req.targets.as_ref(),
        "target",
        "targets",
        state.limits.max_batch,
    )?;
    let mut errors = Errors::default();
    let x_base_frame = arm.x_base_frame(req.frame.into());
    let targets: Vec<Se3> = items
        .iter()
        .filter_map(|(ptr, p)| errors.take(parse_pose(p, ptr, unit)))
        .map(|x_frame_target| x_base_frame * x_frame_target)
        .collect();
    let tool = parse_tool(req.tool.as_ref(), unit, &mut errors);
    let seed = parse_seed(req.seed.as_ref(), arm, unit, req.check_limits, &mut errors);
    let mut fixed = [None; N_JOINTS];
    if let Some(v) = &req.fixed {
        if let Some(parsed) = errors.take(parse_joint_values(v, "/fixed", arm.side, unit, false)) {
            if req.check_limits {
                errors.0.extend(limit_errors(arm, &parsed.values, &parsed.pointers, unit));
            }
            if req.method == IkMethod::Geometric {
                for k in (0..N_JOINTS).filter(|&k| k != E0 && parsed.values[k].is_some()) {
                    errors.push(
                        &parsed.pointers[k],
                        format!("the geometric method holds only e0 fixed, not {}", JOINT_NAMES[k]),
                    );
                }
            }
            fixed = parsed.values;
        }
    }
    let max_solutions = req.solutions.unwrap_or(1);
    if max_solutions == 0 || max_solutions > MAX_SOLUTIONS {
        errors.push(
            "/solutions",
            format!("solutions must be between 1 and {MAX_SOLUTIONS} (the server's cap)"),
        );
    }
    let mut tolerance = Tolerance::default();
    if let Some(t) = &req.tolerance {
        if let Some(p) = t.position {
            if p.is_finite() && p > 0.0 {
                tolerance.position = p;
            } else {
                errors.push(
                    "/tolerance/position",
                    "the position tolerance must be a positive number of metres",
                );
            }
        }
        if let Some(o) = t.orientation {
            if o.is_finite() && o > 0.0 {
                tolerance.orientation = unit.to_rad(o);
            } else {
                errors.push("/tolerance/orientation", "the orientation tolerance must be a positive angle");
            }
        }
    }
    let timeout_ms = req.timeout_ms.unwrap_or(DEFAULT_TIMEOUT_MS);
    if !(timeout_ms.is_finite() && timeout_ms > 0.0 && timeout_ms <= MAX_TIMEOUT_MS) {
        errors.push(
            "/timeout_ms",
            format!("timeout_ms must be above 0 and at most {MAX_TIMEOUT_MS} (the server's cap)"),
        );
    }
    if req.method == IkMethod::Geometric && req.mode == IkModeName::Position {
        errors.push("/mode", "the geometric method solves full poses; use method numeric for mode position");
    }
    errors.finish()?;
    let seed = seed.ok_or_else(ApiError::internal)?;

    let robot = state.robot.clone();
    let side = arm.side;
    let model: KinematicModel = req.model.into();
    let method = req.method;
    let refine = req.refine;
    let mode = match req.mode {
        IkModeName::Pose => IkMode::Pose,
        IkModeName::Position => IkMode::Position,
    };
    let rng_seed = req.random_seed.unwrap_or(0);
    let budget = Duration::from_secs_f64(timeout_ms / 1e3);
    let x_frame_base = x_base_frame.inverse();
    let compute = move || -> Vec<IkResult> {
        let arm = robot.arm(side);
        let chain = arm.chain(model);
        let table = match model {
            KinematicModel::Urdf => &EXACT_TABLE,
            KinematicModel::Dh => &PAPER_TABLE,
        };
        let geometric_model = GeometricModel {
            approx: SphericalWristArm::from_table(table, &arm.x_base_shoulder()),
            exact: chain,
            limits: &arm.limits,
        };
        let batch_deadline = Instant::now() + Duration::from_secs_f64(MAX_BATCH_SECONDS);
        let solve_one = |target: &Se3| -> IkResult {
            let deadline = (Instant::now() + budget).min(batch_deadline);
            let problem = IkProblem {
                x_base_target: *target,
                x_hand_tool: tool,
                mode,
                fixed,
                seed,
                tolerance,
                deadline,
                max_solutions: max_solutions as usize,
                rng_seed,
            };
            let outcome = match method {
                IkMethod::Numeric => numeric::solve(chain, &arm.limits, &problem),
                IkMethod::Geometric => geometric::solve(&geometric_model, &problem, refine),
            };
            ik_result(&outcome, &x_frame_base, unit)
        };
        if targets.len() == 1 {
            vec![solve_one(&targets[0])]
        } else {
            targets.par_iter().map(solve_one).collect()
        }
    };
    let results = run_blocking(compute).await?;

    let mut resp = IkResponse {
        arm: req.arm,
        frame: req.frame,
        model: req.model,
        method: req.method,
        mode: req.mode,
        units: Units::new(unit),
        status: None,
        solutions: None,
        closest: None,
        results: None,
    };
    match Answers::new(is_batch, results)? {
        Answers::Single(r) => {
            resp.status = Some(r.status);
            resp.solutions = Some(r.solutions);
            resp.closest = r.closest;
        }
        Answers::Batch(results) => resp.results = Some(results),
    }
    Ok(Json(resp))
}

fn joints_out(q: &JointVector, unit: AngleUnit) -> JointsOut {
    JointsOut::from_rad(q, unit)
}

/// The response shape of one outcome, poses in the frame whose inverse pose is `x_frame_base`.
pub fn ik_result(outcome: &IkOutcome, x_frame_base: &Se3, unit: AngleUnit) -> IkResult {
    let pose = |s: &IkSolution| PoseOut::from_se3(&(*x_frame_base * s.pose), unit);
    IkResult {
        status: match outcome.status {
            crate::kinematics::ik::IkStatus::Solved => IkStatusName::Solved,
            crate::kinematics::ik::IkStatus::NoSolution => IkStatusName::NoSolution,
            crate::kinematics::ik::IkStatus::Timeout => IkStatusName::Timeout,
        },
        solutions: outcome
            .solutions
            .iter()
            .map(|s| IkSolutionOut {
                joints: joints_out(&s.joints, unit),
                pose: pose(s),
                position_error: s.position_error,
                orientation_error: unit.from_rad(s.orientation_error),
                distance_from_seed: unit.from_rad(s.distance_from_seed),
            })
            .collect(),
        closest: outcome.closest.as_ref().map(|s| IkClosestOut {
            joints: joints_out(&s.joints, unit),
            pose: pose(s),
            position_error: s.position_error,
            orientation_error: unit.from_rad(s.orientation_error),
        }),
    }
}
