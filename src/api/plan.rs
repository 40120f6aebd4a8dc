//! `POST /plan`: a collision-free motion from `start` to a goal through the request's world,
//! answered as a path and as `/trajectory`'s time-optimal trajectory along it. The search, the
//! shortcuts and the proof that the blended motion is free are [`crate::planning`]'s; a pose
//! goal is solved by `/ik`'s solver into several goal configurations, and the timing (with every
//! timing option `/trajectory` takes) is `/trajectory`'s own, run on the proven path.

use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value, json};
use utoipa::ToSchema;

use super::AppState;
use super::collision::{ContactOut, contacts_at};
use super::endpoint::{Endpoint, Op, Reply};
use super::error::{ApiError, Errors, FieldError};
use super::extract::parse_json;
use super::wire::joints::JointsOrBothArms;
use super::wire::pointer::join as join_pointer;
use super::wire::world::{WorldInput, WorldOptions};
use super::wire::{AngleUnit, CommonOptions, JointInput, Takes};
use crate::collision::query::{RobotState, Scene, Scratch};
use crate::collision::sweep::SweepBounds;
use crate::collision::{CollisionModel, untucked};
use crate::model::{N_JOINTS, Side};
use crate::planning::check::Checker;
use crate::planning::rrt::SearchFailure;
use crate::planning::space::{Moving, Space, path_length};
use crate::planning::{self, PlanSettings};
use crate::trajectory::collisions::attached_reach;

/// Default search budget \[ms\].
pub const DEFAULT_TIMEOUT_MS: f64 = 1000.0;
/// The server's cap on `timeout_ms` \[ms\].
pub const MAX_TIMEOUT_MS: f64 = 10_000.0;
/// Most `goals`.
pub const MAX_GOALS: usize = 64;
/// Most `problems` in one batch.
pub const MAX_PROBLEMS: usize = 64;
/// Most goal configurations a `goal_pose` is solved into.
pub const POSE_GOAL_SOLUTIONS: u32 = 8;

/// The keys of a request that the timing reads, passed to `/trajectory` as they are.
const TIMING_KEYS: [&str; 8] =
    ["velocity_scale", "max_acceleration", "effort_limits", "payload", "gravity", "dt", "include", "format"];

/// A motion planning request.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({
    "arm": "left",
    "start": [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0],
    "goal": [0.6, -0.3, 0.0, 1.0, 0.0, 0.9, 0.0],
    "obstacles": [{"name": "post", "shape": "box", "size": {"x": 0.1, "y": 0.1, "z": 1.0},
                   "pose": {"position": {"x": 0.75, "y": 0.45, "z": 0.0}}}]
}))]
pub struct PlanRequest {
    /// The common options: `arm` (`left`, `right`: 7 joints move and the other arm is held at
    /// `other_arm`; `both`: 14), `frame` and `tool` (of `goal_pose`), `model` (of `goal_pose`'s
    /// IK), `angle_unit`, `check_limits`.
    #[serde(flatten)]
    pub common: CommonOptions,
    /// The world: `head_pan`, `obstacles`, `attached` (a held object moves with its hand and is
    /// planned with it), `padding`.
    #[serde(flatten)]
    pub world: WorldOptions,
    /// One arm: the other arm's joints, held still (default the SDK's untucked pose).
    #[schema(value_type = Option<JointsOrBothArms>)]
    pub other_arm: Option<JointInput>,
    /// Pairs not checked (link, obstacle or attached-object names), e.g. a can against the
    /// gripper closing around it.
    #[serde(default)]
    pub allowed_pairs: Vec<[String; 2]>,
    /// Where the motion starts: a joint vector (both arms: `{"left", "right"}`, 14 numbers or a
    /// JointState). Required.
    #[schema(value_type = Option<JointsOrBothArms>)]
    pub start: Option<JointInput>,
    /// The goal, a joint vector like `start`. Exactly one of `goal`, `goals`, `goal_pose`.
    #[schema(value_type = Option<JointsOrBothArms>)]
    pub goal: Option<JointInput>,
    /// Several goals (at most 64): reaching any one is success; those in collision are left out.
    #[schema(value_type = Option<Vec<JointsOrBothArms>>)]
    pub goals: Option<Vec<JointInput>>,
    /// A pose of the end-effector (hand or `tool`) in `frame` (one arm: a position alone is a
    /// position goal); both arms: `{"left": pose, "right": pose}` (either may be left out) or
    /// the left hand's with `relative_pose`. Solved
    /// into up to 8 collision-free goal configurations; the planner aims at all of them.
    #[schema(value_type = Option<Object>)]
    pub goal_pose: Option<Value>,
    /// Both arms with `goal_pose`: the right end-effector's pose in the left end-effector's frame.
    #[schema(value_type = Option<Object>)]
    pub relative_pose: Option<Value>,
    /// The search's budget \[ms\] (default 1000, at most 10000).
    #[schema(exclusive_minimum = 0.0, maximum = 10000.0)]
    pub timeout_ms: Option<f64>,
    /// Seeds the search (default 0): the same request with the same seed gives the same answer.
    pub seed: Option<u64>,
    /// Shortcut the path found (default true).
    pub simplify: Option<bool>,
    /// The blends' largest deviation from the path's corners (angle unit, default 0.1 rad), as
    /// `/trajectory`'s; a blend that would touch is shrunk.
    pub max_deviation: Option<f64>,
    /// As `/trajectory`'s: the fraction of the URDF velocity limits used, in (0, 1] (default 1).
    pub velocity_scale: Option<f64>,
    /// As `/trajectory`'s: each joint's acceleration cap (angle unit/s²; default 4 rad/s²).
    #[schema(value_type = Option<crate::api::trajectory::PerJointSchema>)]
    pub max_acceleration: Option<JointInput>,
    /// As `/trajectory`'s: keep the rigid-body torques within the URDF effort limits.
    #[serde(default)]
    pub effort_limits: bool,
    /// As `/trajectory`'s: a load held by the hand (both arms: one each, or `{"left", "right"}`).
    pub payload: Option<crate::api::dynamics::PayloadOrPerArmIn>,
    /// As `/trajectory`'s: gravity for the torques \[m/s², axes of `frame`\].
    #[schema(min_items = 3, max_items = 3)]
    pub gravity: Option<[f64; 3]>,
    /// As `/trajectory`'s: the sampling step \[s\] (default 0.01).
    pub dt: Option<f64>,
    /// As `/trajectory`'s: `"torques"`, `"cartesian"`, `"joint_trajectory"`.
    #[serde(default)]
    pub include: Vec<crate::api::trajectory::TrajectoryInclude>,
    /// `json` (default), `csv`, `svg` or `png` of the timed motion, as `/trajectory`'s (an
    /// `Accept` header also selects one).
    pub format: Option<crate::api::wire::OutputFormat>,
    /// A batch of plans (at most 64), answered as `results` in the same order: each item is a
    /// request of its own whose fields are added to (or replace) this request's. The batch
    /// shares one budget of 10 s (the cap of one plan): a plan that finds it spent answers
    /// `timeout`.
    #[schema(value_type = Option<Vec<Object>>)]
    pub problems: Option<Vec<Value>>,
}

/// A `/plan` body as read: the object, read again as a [`PlanRequest`] per problem.
#[derive(Debug, Deserialize)]
#[serde(transparent)]
pub struct PlanBody(Value);

impl utoipa::PartialSchema for PlanBody {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        PlanRequest::schema()
    }
}

impl ToSchema for PlanBody {
    fn name() -> std::borrow::Cow<'static, str> {
        PlanRequest::name()
    }
}

/// The stages' wall times \[ms\].
#[derive(Clone, Debug, Default, Serialize, Deserialize, ToSchema)]
pub struct PlanningTimeMs {
    /// The search (and the goal pose's IK).
    pub plan: f64,
    /// Shortcuts, and the proof of the final path's edges and blends.
    pub simplify: f64,
    /// The time-optimal timing and its samples.
    pub timing: f64,
    /// All of it.
    pub total: f64,
}

/// What the search did.
#[derive(Clone, Debug, Default, Serialize, Deserialize, ToSchema)]
pub struct PlanStats {
    /// Extensions of the search.
    pub iterations: usize,
    /// Nodes of its trees.
    pub nodes: usize,
    /// Configurations tested for collision.
    pub configurations_checked: u64,
    /// Blends shrunk because they would have touched.
    pub shrunk_blends: usize,
}

/// The answer of one plan: the plan's fields and, when solved, `/trajectory`'s answer for the
/// motion (its fields flattened in: `duration`, `times`, `positions`, `velocities`,
/// `waypoint_times`, `peak_velocity`, ..., `joint_trajectory` with `include`).
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct PlanResponse {
    /// `left`, `right` or `both`.
    pub arm: String,
    /// `solved`, `no_solution` (see `reason`) or `timeout`.
    pub status: PlanStatus,
    /// With `no_solution`: `goal_unreachable` (no IK solution of `goal_pose`) or
    /// `goal_in_collision` (every IK solution collides).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<NoSolutionReason>,
    /// In words.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub detail: Option<String>,
    /// With `goal_in_collision`: the pairs in contact at the first IK solution.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub colliding: Option<Vec<ContactOut>>,
    /// Which of `goals` the motion reaches (with `goal_pose`: which of its collision-free IK
    /// solutions; with `goal`: 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal_index: Option<usize>,
    /// The joint-space length of the path \[rad, or deg with `angle_unit` deg\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path_length: Option<f64>,
    /// The smallest distance \[m\] between any checked pair (the arms, the body, the head,
    /// obstacles, held objects) at the path's waypoints and at 8 points of each of its edges.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clearance: Option<f64>,
    /// The stages' times.
    pub planning_time_ms: PlanningTimeMs,
    /// What the search did.
    pub stats: PlanStats,
    /// `/trajectory`'s answer for the motion, flattened in (its `waypoints`: the path as timed,
    /// start first and goal last).
    #[serde(flatten)]
    #[schema(value_type = Object)]
    pub trajectory: Map<String, Value>,
}

/// A batch's answer.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct PlanBatchResponse {
    /// One answer per problem, in order.
    pub results: Vec<PlanResponse>,
}

/// How a plan ended.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PlanStatus {
    /// A motion was found, proven free and timed.
    #[default]
    Solved,
    /// The goal cannot be reached (see `reason`).
    NoSolution,
    /// No path within `timeout_ms`.
    Timeout,
}

/// Why a plan has no solution.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum NoSolutionReason {
    /// No IK solution reaches `goal_pose`.
    GoalUnreachable,
    /// Every IK solution of `goal_pose` collides.
    GoalInCollision,
}

/// A plan's answer: one plan's fields, or a batch's `results`.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
#[serde(untagged)]
pub enum PlanAnswer {
    /// One plan.
    One(Box<PlanResponse>),
    /// A batch (`problems`).
    Batch(PlanBatchResponse),
}

/// A goal, validated.
enum Goal<const N: usize> {
    /// Joint goals free of collision \[rad\], each with its index in the request.
    Joints(Vec<(usize, [f64; N])>),
    /// A pose goal: the `/ik` body that solves it.
    Pose(Value),
}

/// One plan, validated.
struct Job<const N: usize> {
    arm: String,
    moving: Moving,
    world: WorldInput,
    rest: RobotState,
    start: [f64; N],
    goal: Goal<N>,
    unit: AngleUnit,
    timeout: Duration,
    seed: u64,
    simplify: bool,
    max_deviation: f64,
    /// The `/trajectory` body's fixed part: `arm`, `angle_unit`, the timing options.
    timing: Map<String, Value>,
}

enum AnyJob {
    One(Job<N_JOINTS>),
    Both(Job<{ 2 * N_JOINTS }>),
}

/// Validated plans.
pub struct PlanJobs {
    state: AppState,
    accept: Option<String>,
    jobs: Vec<AnyJob>,
    batch: bool,
}

/// `POST /plan` as an [`Endpoint`].
pub struct PlanOp;

super::endpoint::post_handler! {
    /// A collision-free motion.
    ///
    /// From `start` to `goal`, any of `goals`, or `goal_pose`, through the world (obstacles,
    /// attached objects, padding, allowed pairs, the head, the held arm): a path found by a
    /// bidirectional search, shortened, and timed time-optimally as `/trajectory` times it. The
    /// whole timed motion, blends included, is proven free on the exact geometry (no contact
    /// stepped over). A start or goal in collision is a 422 at `/start` or `/goal` naming the
    /// pairs.
    negotiated plan: PlanOp, "/plan", tag "trajectories", body PlanRequest,
    ok (status = 200, description = "The plan (or `results`), with its timed trajectory (JSON); the motion's plot (`format` svg/png) or its samples as CSV (`format` csv)", content((PlanAnswer = "application/json"), (String = "image/svg+xml"), (Vec<u8> = "image/png"), (String = "text/csv"))),
    invalid "Invalid request (joints, goals, world, timing options)"
}

/// The request's own object and the batch's items merged into it (an item's fields replace
/// the request's).
fn merged_items(body: &Value) -> Vec<Value> {
    let Some(obj) = body.as_object() else { return Vec::new() };
    let Some(Value::Array(items)) = obj.get("problems") else { return Vec::new() };
    items
        .iter()
        .map(|item| {
            let mut m = obj.clone();
            m.remove("problems");
            if let Value::Object(o) = item {
                m.extend(o.iter().map(|(k, v)| (k.clone(), v.clone())));
            }
            Value::Object(m)
        })
        .collect()
}

/// The errors of batch item `i`, their pointers below `/problems/i` when the item gave the field.
fn in_item(e: ApiError, i: usize, item: &Value) -> Vec<FieldError> {
    e.errors
        .into_iter()
        .map(|mut f| {
            let key = f.pointer.trim_start_matches('/').split('/').next().unwrap_or("");
            if item.get(key).is_some() || f.pointer.is_empty() {
                f.pointer = format!("/problems/{i}{}", f.pointer);
            }
            f
        })
        .collect()
}

impl Endpoint for PlanOp {
    const TAKES: Takes = Takes { both_arms: true, ..Takes::ONE_ARM };
    type Request = PlanBody;
    type Valid = PlanJobs;

    fn parse(body: &[u8], _state: &AppState) -> Result<PlanBody, ApiError> {
        // The shape is read as a `PlanRequest` (and again per problem); the object is kept.
        let _: PlanRequest = parse_json(body)?;
        parse_json(body).map(PlanBody)
    }

    fn validate(body: PlanBody, state: &AppState, accept: Option<&str>) -> Result<PlanJobs, ApiError> {
        let body = body.0;
        let items = merged_items(&body);
        let batch = body.get("problems").is_some();
        let mut jobs = Vec::new();
        let mut errors = Errors::default();
        if batch {
            let given = body["problems"].as_array().map_or(0, Vec::len);
            if given == 0 || given > MAX_PROBLEMS {
                errors.push("/problems", format!("problems holds 1 to {MAX_PROBLEMS} plans, found {given}"));
                return Err(errors.fail(ApiError::invalid(Vec::new())));
            }
            for (i, v) in items.iter().enumerate() {
                let item = &body["problems"][i];
                if !item.is_object() {
                    errors.push(format!("/problems/{i}"), "each problem is an object of plan fields");
                    continue;
                }
                match parse_request(v).and_then(|r| validate_one(r, v, state)) {
                    Ok(j) => jobs.push(j),
                    Err(e) => errors.0.extend(in_item(e, i, item)),
                }
            }
        } else {
            jobs.push(validate_one(parse_request(&body)?, &body, state)?);
        }
        errors.finish()?;
        Ok(PlanJobs { state: state.clone(), accept: accept.map(str::to_string), jobs, batch })
    }

    fn answer(v: PlanJobs) -> Result<Reply, ApiError> {
        let PlanJobs { state, accept, jobs, batch } = v;
        let accept = if batch { None } else { accept.as_deref() };
        // A batch shares one budget: the server's cap on one plan's.
        let deadline = Instant::now() + Duration::from_secs_f64(MAX_TIMEOUT_MS / 1e3);
        let mut results = Vec::with_capacity(jobs.len());
        for (i, job) in jobs.into_iter().enumerate() {
            let left = deadline.saturating_duration_since(Instant::now());
            let out = match job {
                AnyJob::One(mut j) => {
                    j.timeout = j.timeout.min(left);
                    run(&state, j, accept)
                }
                AnyJob::Both(mut j) => {
                    j.timeout = j.timeout.min(left);
                    run(&state, j, accept)
                }
            };
            match out {
                Ok(Answered::Media(reply)) if !batch => return Ok(reply),
                Ok(Answered::Media(_)) => {
                    return Err(ApiError::invalid_field("/format", "a batch of plans is answered in JSON"));
                }
                Ok(Answered::Plan(p)) => results.push(*p),
                Err(e) if batch => {
                    let pointer = |p: &str| format!("/problems/{i}{p}");
                    let errors =
                        e.errors.iter().map(|f| FieldError::new(pointer(&f.pointer), &f.detail)).collect();
                    return Err(ApiError { errors, ..e });
                }
                Err(e) => return Err(e),
            }
        }
        if batch { Reply::json(&PlanBatchResponse { results }) } else { Reply::json(&results[0]) }
    }
}

/// The typed request, or the first failure to read it (with the unknown-field help).
fn parse_request(v: &Value) -> Result<PlanRequest, ApiError> {
    let bytes = serde_json::to_vec(v).map_err(|_| ApiError::internal())?;
    parse_json(&bytes)
}

fn validate_one(req: PlanRequest, raw: &Value, state: &AppState) -> Result<AnyJob, ApiError> {
    let mut errors = Errors::default();
    let common = req.common.validate(PlanOp::TAKES, &mut errors);
    let unit = common.unit;
    let given = [
        ("/goal", req.goal.is_some()),
        ("/goals", req.goals.is_some()),
        ("/goal_pose", req.goal_pose.is_some()),
    ];
    match given.iter().filter(|g| g.1).map(|g| g.0).collect::<Vec<_>>()[..] {
        [_] => {}
        [] => errors.push("/goal", "a plan needs a goal: exactly one of goal, goals and goal_pose"),
        [first, .., last] => errors.push(
            last,
            format!("a plan takes exactly one of goal, goals and goal_pose; {} is given too", &first[1..]),
        ),
    }
    if req.relative_pose.is_some() && !common.both {
        errors
            .push("/relative_pose", "relative_pose holds two hands together: it goes with \"arm\": \"both\"");
    }
    let timeout_ms = req.timeout_ms.unwrap_or(DEFAULT_TIMEOUT_MS);
    if !(timeout_ms > 0.0 && timeout_ms <= MAX_TIMEOUT_MS) {
        errors.push("/timeout_ms", format!("timeout_ms must be in (0, {MAX_TIMEOUT_MS}] (the server's cap)"));
    }
    let max_deviation = unit.to_rad(req.max_deviation.unwrap_or(unit.from_rad(0.1)));
    if !(max_deviation.is_finite() && (0.0..=1.0).contains(&max_deviation)) {
        errors.push("/max_deviation", "max_deviation must be in [0, 1] rad");
    }
    if req.goals.as_ref().is_some_and(|g| g.is_empty() || g.len() > MAX_GOALS) {
        errors.push("/goals", format!("goals holds 1 to {MAX_GOALS} joint vectors"));
    }
    let moving = if common.both { Moving::Both } else { Moving::One(common.side()) };
    let other = match moving {
        Moving::One(side) => Some((side, req.other_arm.as_ref())),
        Moving::Both => {
            if req.other_arm.is_some() {
                errors.push("/other_arm", "with \"arm\": \"both\" both arms move: no other_arm");
            }
            None
        }
    };
    let (world, rest) =
        req.world.validate(state, other, &req.allowed_pairs, unit, common.check_limits, &mut errors);
    let mut timing = Map::new();
    let arm_name = match moving {
        Moving::One(side) => side.as_str(),
        Moving::Both => "both",
    };
    timing.insert("arm".into(), json!(arm_name));
    timing.insert("angle_unit".into(), json!(unit));
    timing.insert("check_limits".into(), json!(common.check_limits));
    for k in TIMING_KEYS {
        if let Some(v) = raw.get(k) {
            timing.insert(k.into(), v.clone());
        }
    }
    let mut seed = req.seed.unwrap_or(0);
    if seed == u64::MAX {
        seed = 0;
    }
    let base = Base {
        state,
        arm: arm_name.to_string(),
        moving,
        world,
        rest,
        unit,
        check_limits: common.check_limits,
        timeout: Duration::from_secs_f64(timeout_ms.clamp(0.0, MAX_TIMEOUT_MS) / 1e3),
        seed,
        simplify: req.simplify.unwrap_or(true),
        max_deviation,
        timing,
    };
    let pose_body = req.goal_pose.as_ref().map(|p| {
        let mut b = Map::new();
        for k in ["arm", "frame", "model", "tool", "angle_unit", "check_limits"] {
            if let Some(v) = raw.get(k) {
                b.insert(k.into(), v.clone());
            }
        }
        b.insert("target".into(), p.clone());
        // A position without an orientation is a position goal (one arm).
        let oriented = |v: &Value| ["orientation", "rotation", "rpy"].iter().any(|k| v.get(*k).is_some());
        if !common.both && p.is_object() && p.get("position").is_some() && !oriented(p) {
            b.insert("mode".into(), json!("position"));
            // The IK reads a whole pose; in position mode its orientation is not used.
            b.insert(
                "target".into(),
                json!({"position": p["position"], "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}),
            );
        }
        if let Some(r) = &req.relative_pose {
            b.insert("relative_pose".into(), r.clone());
        }
        b.insert("solutions".into(), json!(POSE_GOAL_SOLUTIONS));
        b.insert("random_seed".into(), json!(seed));
        Value::Object(b)
    });
    if common.both {
        base.job::<{ 2 * N_JOINTS }>(&req, pose_body, errors).map(AnyJob::Both)
    } else {
        base.job::<N_JOINTS>(&req, pose_body, errors).map(AnyJob::One)
    }
}

/// What a job of either size shares, validated.
struct Base<'s> {
    state: &'s AppState,
    arm: String,
    moving: Moving,
    world: WorldInput,
    rest: RobotState,
    unit: AngleUnit,
    check_limits: bool,
    timeout: Duration,
    seed: u64,
    simplify: bool,
    max_deviation: f64,
    timing: Map<String, Value>,
}

impl Base<'_> {
    /// A joint vector of the moving arms at `pointer`.
    fn joints<const N: usize>(&self, v: &JointInput, pointer: &str, errors: &mut Errors) -> Option<[f64; N]> {
        let robot = &self.state.robot;
        match self.moving {
            Moving::One(side) => {
                let q = errors.take(v.positions(
                    || pointer.into(),
                    robot.arm(side),
                    self.unit,
                    self.check_limits,
                ))?;
                Some(std::array::from_fn(|k| q[k]))
            }
            Moving::Both => {
                let b =
                    errors.take(v.both_positions(|| pointer.into(), robot, self.unit, self.check_limits))?;
                let left = b.left.unwrap_or_else(|| untucked(Side::Left));
                let right = b.right.unwrap_or_else(|| untucked(Side::Right));
                Some(std::array::from_fn(|k| if k < N_JOINTS { left[k] } else { right[k - N_JOINTS] }))
            }
        }
    }

    fn space<const N: usize>(&self, model: &CollisionModel) -> Space<N> {
        let robot = &self.state.robot;
        let reach = [Side::Left, Side::Right]
            .into_iter()
            .filter(|s| matches!(self.moving, Moving::Both) || self.moving == Moving::One(*s))
            .map(|s| attached_reach(&self.world.attached, s))
            .fold(0.0, f64::max);
        let bounds = SweepBounds::new(model, reach);
        let limits = [&robot.arm(Side::Left).limits, &robot.arm(Side::Right).limits];
        Space::new(self.moving, limits, self.rest, &bounds)
    }

    fn job<const N: usize>(
        self,
        req: &PlanRequest,
        pose: Option<Value>,
        mut errors: Errors,
    ) -> Result<Job<N>, ApiError> {
        let start = match &req.start {
            Some(v) => self.joints::<N>(v, "/start", &mut errors),
            None => {
                errors.push("/start", "a plan needs the joints it starts from, \"start\"");
                None
            }
        };
        let goal = req.goal.as_ref().and_then(|g| self.joints::<N>(g, "/goal", &mut errors));
        let goals: Option<Vec<Option<[f64; N]>>> = req.goals.as_ref().map(|gs| {
            gs.iter()
                .enumerate()
                .map(|(i, g)| self.joints::<N>(g, &join_pointer("/goals", i), &mut errors))
                .collect()
        });
        errors.finish()?;
        let model = &self.state.collision;
        let scene = self.world.scene(model)?;
        let space = self.space::<N>(model);
        let mut scratch = Scratch::new(model);
        let start = start.ok_or_else(ApiError::internal)?;
        let mut in_collision = |q: &[f64; N], pointer: &str, what: &str| -> Option<FieldError> {
            let hits = contacts_at(&scene, &mut scratch, &space.state(q));
            (!hits.is_empty())
                .then(|| FieldError::new(pointer, format!("{what} is in collision: {}", pairs(&hits))))
        };
        let mut bad = Vec::new();
        bad.extend(in_collision(&start, "/start", "the start"));
        let goal = if let Some(g) = goal {
            bad.extend(in_collision(&g, "/goal", "the goal"));
            Goal::Joints(vec![(0, g)])
        } else if let Some(gs) = goals {
            let gs: Vec<[f64; N]> = gs.into_iter().flatten().collect();
            let refused: Vec<FieldError> = gs
                .iter()
                .enumerate()
                .filter_map(|(i, g)| in_collision(g, &join_pointer("/goals", i), "this goal"))
                .collect();
            let free: Vec<(usize, [f64; N])> = (gs.iter().copied().enumerate())
                .filter(|(i, _)| !refused.iter().any(|r| r.pointer == join_pointer("/goals", *i)))
                .collect();
            if free.is_empty() {
                bad.extend(refused);
            }
            Goal::Joints(free)
        } else {
            Goal::Pose(pose.ok_or_else(ApiError::internal)?)
        };
        if !bad.is_empty() {
            return Err(ApiError::invalid(bad));
        }
        Ok(Job {
            arm: self.arm,
            moving: self.moving,
            world: self.world,
            rest: self.rest,
            start,
            goal,
            unit: self.unit,
            timeout: self.timeout,
            seed: self.seed,
            simplify: self.simplify,
            max_deviation: self.max_deviation,
            timing: self.timing,
        })
    }
}

/// `a with b, c with d`.
fn pairs(hits: &[ContactOut]) -> String {
    hits.iter().map(|h| format!("{} with {}", h.a, h.b)).collect::<Vec<_>>().join(", ")
}

enum Answered {
    Plan(Box<PlanResponse>),
    Media(Reply),
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// Plans one job and times its path.
fn run<const N: usize>(state: &AppState, job: Job<N>, accept: Option<&str>) -> Result<Answered, ApiError> {
    let t0 = Instant::now();
    let model = &state.collision;
    let scene = job.world.scene(model)?;
    let base = Base {
        state,
        arm: job.arm.clone(),
        moving: job.moving,
        world: WorldInput::default(),
        rest: job.rest,
        unit: job.unit,
        check_limits: false,
        timeout: job.timeout,
        seed: job.seed,
        simplify: job.simplify,
        max_deviation: job.max_deviation,
        timing: Map::new(),
    };
    let space = base.space::<N>(model);
    let mut checker = Checker::new(&scene, &space);
    let mut answer = PlanResponse {
        arm: job.arm.clone(),
        status: PlanStatus::Solved,
        reason: None,
        detail: None,
        colliding: None,
        goal_index: None,
        path_length: None,
        clearance: None,
        planning_time_ms: PlanningTimeMs::default(),
        stats: PlanStats::default(),
        trajectory: Map::new(),
    };
    let (index, goals): (Vec<usize>, Vec<[f64; N]>) = match &job.goal {
        Goal::Joints(g) => g.iter().copied().unzip(),
        Goal::Pose(body) => match pose_goals(state, body, &base, &scene, &mut checker) {
            Ok(g) => ((0..g.len()).collect(), g),
            Err(PoseGoal::Refused(e)) => return Err(e),
            Err(PoseGoal::NoSolution { reason, detail, colliding }) => {
                answer.status = PlanStatus::NoSolution;
                answer.reason = Some(reason);
                answer.detail = Some(detail);
                answer.colliding = colliding;
                answer.planning_time_ms.plan = ms(t0.elapsed());
                answer.planning_time_ms.total = answer.planning_time_ms.plan;
                return Ok(Answered::Plan(Box::new(answer)));
            }
        },
    };
    let mut settings = PlanSettings::new(job.seed, job.timeout.saturating_sub(t0.elapsed()));
    settings.simplify = job.simplify;
    let report = planning::plan(&mut checker, &job.start, &goals, &settings);
    answer.stats = PlanStats {
        iterations: report.iterations,
        nodes: report.nodes,
        configurations_checked: report.counts.configurations,
        shrunk_blends: 0,
    };
    let pose_time = t0.elapsed().saturating_sub(report.search_time + report.simplify_time);
    answer.planning_time_ms.plan = ms(pose_time + report.search_time);
    let path = match report.outcome {
        Ok(p) => p,
        Err(failure) => {
            answer.status = PlanStatus::Timeout;
            answer.detail = Some(match failure {
                SearchFailure::Timeout => {
                    format!("no path found within timeout_ms ({} ms)", job.timeout.as_millis())
                }
                SearchFailure::NodeLimit => "the search reached its node limit without a path".into(),
            });
            answer.planning_time_ms.total = ms(t0.elapsed());
            return Ok(Answered::Plan(Box::new(answer)));
        }
    };
    let t1 = Instant::now();
    let proven = planning::prove_blends(&mut checker, &path, job.max_deviation).map_err(|e| {
        tracing::error!(error = ?e, "a planned path could not be blended");
        ApiError::internal()
    })?;
    let samples: Vec<[f64; N]> = proven
        .waypoints
        .windows(2)
        .flat_map(|w| (0..8).map(move |i| planning::space::lerp(&w[0], &w[1], i as f64 / 8.0)))
        .chain(proven.waypoints.last().copied())
        .collect();
    let clearance = planning::clearance(&scene, &mut checker, &samples);
    answer.planning_time_ms.simplify = ms(report.simplify_time + t1.elapsed());
    answer.stats.shrunk_blends = proven.shrunk_blends;
    answer.stats.configurations_checked = checker.counts.configurations;
    answer.goal_index = index.get(report.goal).copied();
    answer.path_length = Some(job.unit.from_rad(path_length(&path)));
    answer.clearance = clearance.is_finite().then_some(clearance);

    let t2 = Instant::now();
    let mut body = job.timing.clone();
    body.insert(
        "waypoints".into(),
        Value::Array(proven.waypoints.iter().map(|q| joints_value(q, job.moving, job.unit)).collect()),
    );
    body.insert("profile".into(), json!("time_optimal"));
    body.insert("max_deviation".into(), json!(job.unit.from_rad(proven.max_deviation)));
    let bytes = serde_json::to_vec(&Value::Object(body)).map_err(|_| ApiError::internal())?;
    let timed = super::endpoint::run::<super::trajectory::TrajectoryOp>(state, &bytes, accept)?;
    let timed = match timed {
        Reply::Json(b) => b,
        other @ Reply::Media(..) => return Ok(Answered::Media(other)),
        Reply::JsonParts(_) => return Err(ApiError::internal()),
    };
    let Ok(Value::Object(mut timed)) = serde_json::from_slice::<Value>(&timed) else {
        return Err(ApiError::internal());
    };
    timed.remove("arm");
    answer.trajectory = timed;
    answer.status = PlanStatus::Solved;
    answer.planning_time_ms.timing = ms(t2.elapsed());
    answer.planning_time_ms.total = ms(t0.elapsed());
    Ok(Answered::Plan(Box::new(answer)))
}

/// A joint vector of the moving arms as `/trajectory` takes it, in `unit`.
fn joints_value<const N: usize>(q: &[f64; N], moving: Moving, unit: AngleUnit) -> Value {
    let arm = |i: usize| {
        Value::from((0..N_JOINTS).map(|k| unit.from_rad(q[i * N_JOINTS + k])).collect::<Vec<f64>>())
    };
    match moving {
        Moving::One(_) => arm(0),
        Moving::Both => json!({"left": arm(0), "right": arm(1)}),
    }
}

enum PoseGoal {
    Refused(ApiError),
    NoSolution { reason: NoSolutionReason, detail: String, colliding: Option<Vec<ContactOut>> },
}

/// The collision-free goal configurations of a pose goal, by `/ik`.
fn pose_goals<const N: usize>(
    state: &AppState,
    body: &Value,
    base: &Base,
    scene: &Scene,
    checker: &mut Checker<'_, '_, N>,
) -> Result<Vec<[f64; N]>, PoseGoal> {
    let bytes = serde_json::to_vec(body).map_err(|_| PoseGoal::Refused(ApiError::internal()))?;
    let reply = super::run_op(state, Op::Ik, &bytes).map_err(|mut e| {
        for f in &mut e.errors {
            if let Some(rest) = f.pointer.strip_prefix("/target") {
                f.pointer = format!("/goal_pose{rest}");
            }
        }
        PoseGoal::Refused(e)
    })?;
    let v: Value = serde_json::from_slice(&reply.into_bytes()).unwrap_or(Value::Null);
    let solutions = v["solutions"].as_array().cloned().unwrap_or_default();
    if solutions.is_empty() {
        let detail = v["detail"].as_str().map_or("no IK solution reaches goal_pose".to_string(), |d| {
            format!("no IK solution reaches goal_pose: {d}")
        });
        return Err(PoseGoal::NoSolution {
            reason: NoSolutionReason::GoalUnreachable,
            detail,
            colliding: None,
        });
    }
    let mut errors = Errors::default();
    let mut free = Vec::new();
    let mut first_hit = None;
    for s in &solutions {
        let input = JointInput::Json(s["joints"].clone());
        let Some(q) = base.joints::<N>(&input, "/goal_pose", &mut errors) else { continue };
        if checker.free(&q) {
            free.push(q);
        } else if first_hit.is_none() {
            let mut scratch = Scratch::new(scene.model);
            first_hit = Some(contacts_at(scene, &mut scratch, &checker.space().state(&q)));
        }
    }
    if free.is_empty() {
        return Err(PoseGoal::NoSolution {
            reason: NoSolutionReason::GoalInCollision,
            detail: format!("all {} IK solutions of goal_pose are in collision", solutions.len()),
            colliding: first_hit,
        });
    }
    Ok(free)
}
