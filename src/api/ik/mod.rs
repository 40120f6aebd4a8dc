//! `POST /ik`: inverse kinematics, single target or batch.
//!
//! The request is validated into [`IkProblem`]s (targets moved into the base frame, angles in
//! radians), which are solved on the blocking pool, the targets of a batch in parallel (rayon).
//! Answers are deterministic: random restarts are seeded from the request (`random_seed`), so
//! only a search cut short by its time budget can differ between two runs.

pub mod both;

use crate::api::wire::objects::objects_only;
use std::time::{Duration, Instant};

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::endpoint::{Endpoint, OneOrBoth, Reply};
use super::error::{ApiError, Errors, FieldError};
use super::wire::joints::{JointsOrBothArms, ParsedJoints, limit_errors, parse_joint_values};
use super::wire::{
    AngleUnit, Answer, ArmName, CommonOptions, FrameName, Head, JointInput, JointsOut, ModelName, Names,
    PoseIn, PoseOrPerArm, PoseOrPerArmIn, PoseOut, Problems, Quantity, Takes, Units, parse_pose,
};
use crate::collision::query::RobotState;
use crate::kinematics::ik::geometric::{self, E0, GeometricModel, SphericalWristArm};
use crate::kinematics::ik::{IkMode, IkOutcome, IkProblem, IkSolution, Tolerance, numeric};
use crate::math::Se3;
use crate::model::dh::{EXACT_TABLE, PAPER_TABLE};
use crate::model::{Arm, JOINT_NAMES, KinematicModel, N_JOINTS, Robot};
use std::sync::Arc;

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
#[serde(remote = "Self", deny_unknown_fields)]
pub struct ToleranceIn {
    /// Largest position error \[m\] (default 1e-6).
    #[schema(exclusive_minimum = 0)]
    pub position: Option<f64>,
    /// Largest orientation error, the rotation angle (rad, or deg with `angle_unit: "deg"`;
    /// default 1e-6 rad).
    #[schema(exclusive_minimum = 0)]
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
    /// The common options (`arm`, `frame`: of the target and of every returned pose, `model`,
    /// `angle_unit`, `check_limits`: of `seed` and `fixed`, `tool`: the target is then the tool's
    /// pose).
    #[serde(flatten)]
    pub common: CommonOptions,
    /// The end-effector pose to reach; with `"arm": "both"`, `{"left": pose, "right": pose}`
    /// (either may be left out: that hand is free).
    pub target: Option<PoseOrPerArmIn>,
    /// A batch of targets (1 … 10,000: the server's default cap); the response has `results`
    /// in the same order. Every other option applies to each target.
    #[schema(min_items = 1, max_items = 10000)]
    pub targets: Option<Vec<PoseOrPerArmIn>>,
    /// `"arm": "both"` only: the right end-effector's pose in the left end-effector's frame (each
    /// the hand, or its tool), held as when both hands carry one object. Goes with a target for
    /// one hand or none, never both.
    pub relative_pose: Option<PoseIn>,
    /// Where the search starts (default: the middle of every joint range); also the reference
    /// of `distance_from_seed`. With `"arm": "both"`: `{"left", "right"}`, 14 numbers or a
    /// JointState.
    #[schema(value_type = Option<JointsOrBothArms>)]
    pub seed: Option<JointInput>,
    /// `pose` (default) or `position`.
    #[serde(default)]
    pub mode: IkModeName,
    /// Joints held at given values, keyed by name (`{"e0": 0.0}`); with `"arm": "both"` keyed by
    /// arm first (`{"left": {"e0": 0.0}}`).
    #[schema(value_type = Option<Object>, example = json!({"e0": 0.0}))]
    pub fixed: Option<JointInput>,
    /// `numeric` (default) or `geometric`.
    #[serde(default)]
    pub method: IkMethod,
    /// Geometric method: polish every branch to the exact model with the numeric solver.
    #[serde(default)]
    pub refine: bool,
    /// Distinct solutions wanted (default 1, at most 64); at least 0.1 rad apart in the max-norm.
    #[schema(minimum = 1, maximum = 64)]
    pub solutions: Option<u32>,
    /// Accepted errors (default 1e-6 m and 1e-6 rad).
    pub tolerance: Option<ToleranceIn>,
    /// Time budget of each target \[ms\] (default 50, at most 1000).
    #[schema(exclusive_minimum = 0, maximum = 1000)]
    pub timeout_ms: Option<f64>,
    /// Seeds the random restarts (default 0): the same request always gives the same answer.
    pub random_seed: Option<u64>,
    /// Only solutions free of collision (default false). One arm (numeric method): the whole
    /// robot with the other arm at `other_arm`, the head at `head_pan`, `obstacles`, `attached`
    /// and `padding` as in `POST /collision`. `"arm": "both"`: only pairs free of collision (the
    /// arms against each other, the body, the head, `obstacles`, with `padding`). When solutions
    /// were found but every one collides, the status is `no_solution` with `"reason":
    /// "collision"` and the colliding pairs of the closest one (one arm: the first rejected).
    #[serde(default)]
    pub avoid_collisions: bool,
    /// With `avoid_collisions`: at least this distance \[m\] between every checked pair of the
    /// padded geometry (default 0, at most 10).
    pub clearance: Option<f64>,
    /// With `avoid_collisions`, one arm: the other arm's joints (default the SDK's untucked pose).
    pub other_arm: Option<JointInput>,
    /// With `avoid_collisions`: the world as in `POST /collision` (`head_pan`, `obstacles`,
    /// `attached`: one arm only, `padding`).
    #[serde(flatten)]
    pub world: super::wire::world::WorldOptions,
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
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum IkStatusName {
    /// At least one solution within tolerance and limits.
    Solved,
    /// None exists (target out of reach; geometric: no branch inside the limits).
    #[default]
    NoSolution,
    /// The time budget ran out first.
    Timeout,
}

/// The answer for one target.
#[serde_with::skip_serializing_none]
#[derive(Debug, Default, Serialize, Deserialize, ToSchema)]
pub struct IkResult {
    /// How the search ended.
    pub status: IkStatusName,
    /// Solutions, nearest to the seed first (geometric without refine: every branch inside the
    /// limits, with its true error).
    pub solutions: Vec<IkSolutionOut>,
    /// Without a solution: the closest pose reached.
    pub closest: Option<IkClosestOut>,
    /// Geometric method: how many closed-form branches the target has and how many of them the
    /// joint limits dropped (those inside are the solutions, or the refine's seeds).
    pub branches: Option<BranchesOut>,
    /// Why there is no solution, where it is known: `out_of_reach` (the target is farther from
    /// the shoulder than the arm can ever reach; `detail` says by how much), or, with
    /// `avoid_collisions`, `collision` (solutions were found but every one collides).
    pub reason: Option<String>,
    /// With `reason`: why, in words (for `out_of_reach`, the target's distance from the shoulder,
    /// the arm's reach and the difference, in m).
    pub detail: Option<String>,
    /// With `"reason": "collision"`: the pairs in contact of the first solution rejected.
    pub colliding: Option<Vec<super::collision::ContactOut>>,
    /// With `avoid_collisions`: converged solutions rejected because they collide.
    pub rejected_solutions: Option<u32>,
}

/// The closed-form branches of a target (at most 8).
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct BranchesOut {
    /// Finite branches of the closed form.
    pub found: usize,
    /// Branches inside the joint limits.
    pub within_limits: usize,
    /// Branches outside the joint limits (`found − within_limits`).
    pub dropped_by_limits: usize,
}

/// What every IK answer echoes.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct IkHead {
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
}

impl Head for IkHead {
    const ANSWER: &'static str = "IkResponse";
}

/// The answer to an inverse kinematics request: the head, then one target's result or `results`.
pub type IkResponse = Answer<IkHead, IkResult>;

super::endpoint::one_or_both_answer! {
    /// The answer of inverse kinematics: one arm's, or with `"arm": "both"` each arm's part keyed by arm.
    IkAnswer = IkResponse | both::IkBothResponse
}

super::endpoint::post_handler! {
    /// Inverse kinematics.
    ///
    /// Joint solutions that put the end-effector (hand or tool) at `target`, or at each of
    /// `targets`. The numeric solver handles full poses and positions, any fixed joints and several
    /// distinct solutions; the geometric one is the seed paper's closed form with its true error.
    /// Unreachable targets are answered with HTTP 200, `status` `no_solution` or `timeout`, and the
    /// closest pose reached.
    ik: Ik, "/ik", tag "kinematics", body IkRequest,
    ok (status = 200, description = "Solutions, or the closest pose reached", body = IkAnswer),
    invalid "Invalid request (degenerate pose, limits, names, options over the server's caps)"
}

/// The validated one-arm IK request: the targets in the base frame and the search's settings.
pub struct IkOne {
    head: IkHead,
    robot: Arc<Robot>,
    unit: AngleUnit,
    x_frame_base: Se3,
    template: IkTemplate,
    targets: Problems<Se3>,
    /// With `avoid_collisions`: the model, the world, the rest of the robot and the clearance.
    collision:
        Option<(Arc<crate::collision::CollisionModel>, super::wire::world::WorldInput, RobotState, f64)>,
}

/// What every target's search shares.
#[derive(Clone, Copy)]
struct IkTemplate {
    side: crate::model::Side,
    model: KinematicModel,
    method: IkMethod,
    refine: bool,
    /// The problem of every target (its target and deadline are set when it is solved).
    problem: IkProblem,
    budget: Duration,
}

/// `POST /ik` as an [`Endpoint`].
pub struct Ik;

impl Endpoint for Ik {
    const TAKES: Takes = Takes { both_arms: true, calibration: true, ..Takes::ONE_ARM };
    type Request = IkRequest;
    type Valid = OneOrBoth<IkOne, both::IkBoth>;

    fn validate(mut req: Self::Request, state: &AppState, _: Option<&str>) -> Result<Self::Valid, ApiError> {
        let mut errors = Errors::default();
        let c = req.common.validate(Self::TAKES, &mut errors);
        if c.both && (req.other_arm.is_some() || !req.world.attached.is_empty()) {
            let at = if req.other_arm.is_some() { "/other_arm" } else { "/attached" };
            errors
                .push(at, "with \"arm\": \"both\" both arms are solved: no other_arm, and nothing attached");
        }
        if c.both {
            return both::validate(req, state, c, errors).map(|b| OneOrBoth::Both(Box::new(b)));
        }
        if req.relative_pose.is_some() {
            errors.push(
                "/relative_pose",
                "relative_pose holds two hands together: it goes with \"arm\": \"both\"",
            );
        }
        let (unit, check_limits) = (c.unit, c.check_limits);
        let robot = c.robot(&state.robot);
        let arm = robot.arm(c.side());
        let problems =
            Problems::select(req.target.take(), req.targets.take(), Names::TARGETS, state.limits.max_batch)
                .map_err(|e| errors.fail(e))?;
        let x_base_frame = arm.x_base_frame(c.frame.into());
        let targets = problems.validate(&mut errors, |p, pose| match pose.read(&p.get())? {
            PoseOrPerArm::One(pose) => {
                parse_pose(&pose, &p.get(), unit).map(|x_frame_target| x_base_frame * x_frame_target)
            }
            PoseOrPerArm::PerArm(_) => Err(vec![FieldError::new(
                p.get(),
                "a target keyed by arm (\"left\", \"right\") goes with \"arm\": \"both\"",
            )]),
        });
        let seed = match &req.seed {
            Some(v) => errors.take(v.positions(|| "/seed".into(), arm, unit, check_limits)),
            None => Some(arm.mid_range()),
        };
        let mut fixed = [None; N_JOINTS];
        if let Some(v) = &req.fixed {
            if let Some(parsed) = parse_fixed(v, "/fixed", arm, unit, check_limits, &mut errors) {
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
        let (tolerance, max_solutions, timeout_ms) = search_settings(&req, unit, &mut errors);
        let collision = collision_options(&req, state, arm.side, unit, check_limits, &mut errors);
        if req.method == IkMethod::Geometric && req.mode == IkModeName::Position {
            errors.push(
                "/mode",
                "the geometric method solves full poses; use method numeric for mode position",
            );
        }
        errors.finish()?;
        let seed = seed.ok_or_else(ApiError::internal)?;
        let template = IkTemplate {
            side: arm.side,
            model: c.model.into(),
            method: req.method,
            refine: req.refine,
            problem: IkProblem {
                x_base_target: Se3::identity(),
                x_hand_tool: c.x_hand_tool,
                mode: match req.mode {
                    IkModeName::Pose => IkMode::Pose,
                    IkModeName::Position => IkMode::Position,
                },
                fixed,
                seed,
                tolerance,
                deadline: Instant::now(),
                max_solutions: max_solutions as usize,
                rng_seed: req.random_seed.unwrap_or(0),
            },
            budget: Duration::from_secs_f64(timeout_ms / 1e3),
        };
        let head = IkHead {
            arm: c.arm,
            frame: c.frame,
            model: c.model,
            method: req.method,
            mode: req.mode,
            units: c.units(),
        };
        Ok(OneOrBoth::One(IkOne {
            head,
            robot: robot.clone(),
            unit,
            x_frame_base: x_base_frame.inverse(),
            template,
            targets,
            collision,
        }))
    }

    fn answer(v: Self::Valid) -> Result<Reply, ApiError> {
        let v = match v {
            OneOrBoth::One(v) => v,
            OneOrBoth::Both(v) => return both::answer(*v),
        };
        let t = v.template;
        let arm = v.robot.arm(t.side);
        let chain = arm.chain(t.model);
        let table = match t.model {
            KinematicModel::Urdf => &EXACT_TABLE,
            KinematicModel::Dh => &PAPER_TABLE,
        };
        let geometric_model = GeometricModel {
            approx: SphericalWristArm::from_table(table, &arm.x_base_shoulder()),
            exact: chain,
            limits: &arm.limits,
        };
        let batch_deadline = Instant::now() + Duration::from_secs_f64(MAX_BATCH_SECONDS);
        let scene = v.collision.as_ref().map(|(model, world, _, _)| world.scene(model)).transpose()?;
        let solve_one = |target: &Se3| -> IkResult {
            // Field by field: `..t.problem` here is an ICE (broken MIR) of rustc 1.95 in release builds.
            let mut problem = t.problem;
            problem.x_base_target = *target;
            problem.deadline = (Instant::now() + t.budget).min(batch_deadline);
            let mut result = if let (Some(scene), Some((_, _, state, clearance))) = (&scene, &v.collision) {
                collision_free_result(scene, state, *clearance, t.side, chain, &arm.limits, &problem, &v)
            } else {
                let outcome = match t.method {
                    IkMethod::Numeric => numeric::solve(chain, &arm.limits, &problem),
                    IkMethod::Geometric => geometric::solve(&geometric_model, &problem, t.refine),
                };
                let mut result = ik_result(&outcome, &v.x_frame_base, v.unit);
                if t.method == IkMethod::Geometric {
                    let (found, inside) = geometric::branch_counts(&geometric_model, &problem);
                    result.branches =
                        Some(BranchesOut { found, within_limits: inside, dropped_by_limits: found - inside });
                }
                result
            };
            explain_out_of_reach(&mut result, chain, &problem);
            result
        };
        let targets = &v.targets.items;
        let results: Vec<IkResult> = if targets.len() == 1 {
            vec![solve_one(&targets[0])]
        } else {
            targets.par_iter().map(solve_one).collect()
        };
        Reply::json(&IkResponse { head: v.head, body: v.targets.answer(results)? })
    }
}

/// The collision options of a one-arm request, checked (`None` without `avoid_collisions`; the
/// options without it are errors).
fn collision_options(
    req: &IkRequest,
    state: &AppState,
    side: crate::model::Side,
    unit: AngleUnit,
    check_limits: bool,
    errors: &mut Errors,
) -> Option<(Arc<crate::collision::CollisionModel>, super::wire::world::WorldInput, RobotState, f64)> {
    if !req.avoid_collisions {
        let given = [("/clearance", req.clearance.is_some()), ("/other_arm", req.other_arm.is_some())];
        let given = given.into_iter().filter_map(|(p, g)| g.then_some(p)).chain(req.world.given());
        for pointer in given {
            errors.push(pointer, "only with \"avoid_collisions\": true");
        }
        return None;
    }
    if req.method == IkMethod::Geometric {
        errors.push("/avoid_collisions", "avoid_collisions goes with the numeric method");
    }
    let (world, robot_state) =
        req.world.validate(state, Some((side, req.other_arm.as_ref())), &[], unit, check_limits, errors);
    Some((state.collision.clone(), world, robot_state, clearance(req.clearance, errors)))
}

/// The clearance \[m\] of collision-avoiding IK, one arm's or both arms' (default 0, at most
/// [`super::wire::world::MAX_LENGTH`]).
fn clearance(clearance: Option<f64>, errors: &mut Errors) -> f64 {
    match clearance {
        None => 0.0,
        Some(c) if c.is_finite() && (0.0..=super::wire::world::MAX_LENGTH).contains(&c) => c,
        Some(_) => {
            errors.push("/clearance", format!("must be between 0 and {} m", super::wire::world::MAX_LENGTH));
            0.0
        }
    }
}

/// One target solved by the collision-free solver: the solutions free of collision; with none
/// but some rejected, `no_solution`, `"reason": "collision"` and the first rejected one's pairs.
fn collision_free_result(
    scene: &crate::collision::query::Scene,
    state: &RobotState,
    clearance: f64,
    side: crate::model::Side,
    chain: &crate::model::Chain,
    limits: &[crate::model::JointLimit; N_JOINTS],
    problem: &IkProblem,
    v: &IkOne,
) -> IkResult {
    let mut scratch = crate::collision::query::Scratch::new(scene.model);
    let f = crate::collision::ik::solve_collision_free(
        scene,
        &mut scratch,
        state,
        side,
        chain,
        limits,
        problem,
        &numeric::NumericSettings::default(),
        clearance,
    );
    let mut result = ik_result(&f.outcome, &v.x_frame_base, v.unit);
    result.rejected_solutions = Some(f.rejected);
    if f.outcome.solutions.is_empty()
        && let Some(first) = &f.first_rejected
    {
        let mut s = *state;
        *s.arm_mut(side) = first.joints;
        let contacts = super::collision::contacts_at(scene, &mut scratch, &s);
        if !contacts.is_empty() || clearance > 0.0 {
            result.status = IkStatusName::NoSolution;
            result.reason = Some("collision".into());
            result.colliding = Some(contacts);
            let pose = PoseOut::from_se3(&(v.x_frame_base * first.pose), v.unit);
            result.closest = Some(IkClosestOut {
                joints: JointsOut::from_rad(&first.joints, v.unit),
                pose,
                position_error: first.position_error,
                orientation_error: v.unit.from_rad(first.orientation_error),
            });
        }
    }
    result
}

/// The search's settings of a request, checked: tolerance, solutions wanted, time budget \[ms\].
pub(super) fn search_settings(
    req: &IkRequest,
    unit: AngleUnit,
    errors: &mut Errors,
) -> (Tolerance, u32, f64) {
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
    (tolerance, max_solutions, timeout_ms)
}

/// The `fixed` joints of `arm` at `pointer`, with the limit errors when `check_limits`.
fn parse_fixed(
    v: &JointInput,
    pointer: &str,
    arm: &Arm,
    unit: AngleUnit,
    check_limits: bool,
    errors: &mut Errors,
) -> Option<ParsedJoints> {
    let parsed =
        errors.take(parse_joint_values(&v.to_value(), pointer, arm.side, unit, false, Quantity::Position))?;
    if check_limits {
        errors.0.extend(limit_errors(arm, &parsed.values, &parsed.pointers, unit));
    }
    Some(parsed)
}

/// Without a solution, and with no other reason: `"reason": "out_of_reach"` and a `detail` in
/// words when the target is farther from the shoulder than the arm can ever reach.
fn explain_out_of_reach(result: &mut IkResult, chain: &crate::model::Chain, problem: &IkProblem) {
    if result.status == IkStatusName::Solved || result.reason.is_some() {
        return;
    }
    if let Some(r) = crate::kinematics::ik::out_of_reach(chain, problem) {
        result.reason = Some("out_of_reach".into());
        result.detail = Some(format!(
            "the target is {:.3} m from the shoulder (the S0 joint), farther than the {} can ever \
             reach ({:.3} m) by {:.3} m",
            r.distance,
            if problem.x_hand_tool.is_some() { "tool" } else { "hand" },
            r.reach,
            r.distance - r.reach
        ));
    }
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
                joints: JointsOut::from_rad(&s.joints, unit),
                pose: pose(s),
                position_error: s.position_error,
                orientation_error: unit.from_rad(s.orientation_error),
                distance_from_seed: unit.from_rad(s.distance_from_seed),
            })
            .collect(),
        closest: outcome.closest.as_ref().map(|s| IkClosestOut {
            joints: JointsOut::from_rad(&s.joints, unit),
            pose: pose(s),
            position_error: s.position_error,
            orientation_error: unit.from_rad(s.orientation_error),
        }),
        ..Default::default()
    }
}

/// What the request schema cannot say field by field, added to the OpenAPI document: exactly one
/// of `target` (or, with both arms, only a `relative_pose`) and `targets`.
pub(super) fn document(components: &mut utoipa::openapi::Components) {
    use super::wire::schema::{any_of, one_of, required_without, with_all_of};
    let exactly_one = one_of(vec![
        required_without(&["targets"], &["target", "relative_pose"]),
        any_of(vec![
            required_without(&["target"], &["targets"]),
            required_without(&["relative_pose"], &["targets"]),
        ]),
    ]);
    with_all_of(components, "IkRequest", exactly_one);
}

objects_only!(; serialize: ToleranceIn);
