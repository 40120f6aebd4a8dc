//! `POST /ik` with `"arm": "both"`: a target per hand (either may be left out), an optional
//! `relative_pose` (the right end-effector in the left one's frame), per-arm `tool`, `seed` and
//! `fixed` keyed by arm; each solution is one pair. The core is
//! [`crate::kinematics::dual::ik`]; this file turns the request into its problems and its
//! answers into JSON.
//!
//! Each arm's poses are in that arm's `frame` (the same for both with `base`, the default); the
//! relative pose is frame-free.

use std::sync::Arc;
use std::time::{Duration, Instant};

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use super::{
    IkMethod, IkModeName, IkRequest, IkStatusName, MAX_BATCH_SECONDS, clearance, parse_fixed, search_settings,
};
use crate::api::AppState;
use crate::api::collision::{ContactOut, contacts_at};
use crate::api::endpoint::Reply;
use crate::api::error::{ApiError, Errors, FieldError};
use crate::api::wire::world::{WorldInput, head_pan_rad};
use crate::api::wire::{
    AngleUnit, Answer, BothArmsName, Common, FrameName, Head, JointInput, JointsOut, ModelName, Names,
    PoseOrPerArm, PoseOrPerArmIn, PoseOut, PosePerArm, Problems, Units, parse_pose,
};
use crate::collision::CollisionModel;
use crate::collision::ik::solve_dual_collision_free;
use crate::collision::query::{RobotState, Scratch};
use crate::kinematics::dual::ik::{
    AcceptAll, DualIkOutcome, DualIkProblem, DualSettings, DualSolution, PoseError,
};
use crate::kinematics::dual::{ArmPair, arms};
use crate::kinematics::ik::{IkMode, IkStatus};
use crate::math::Se3;
use crate::model::{KinematicModel, N_JOINTS, Robot, Side};

/// A position and an orientation error.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct PoseErrorOut {
    /// Distance \[m\].
    pub position: f64,
    /// Rotation angle (rad or deg).
    pub orientation: f64,
}

/// A joint vector per arm.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct JointsPerArm {
    /// The left arm's.
    pub left: JointsOut,
    /// The right arm's.
    pub right: JointsOut,
}

/// A pose per arm.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct PosesPerArm {
    /// The left end-effector's, in the left arm's `frame`.
    pub left: PoseOut,
    /// The right end-effector's, in the right arm's `frame`.
    pub right: PoseOut,
}

/// Each hand's error against its target (a free hand has none).
#[serde_with::skip_serializing_none]
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct ErrorsPerArm {
    /// The left hand's.
    pub left: Option<PoseErrorOut>,
    /// The right hand's.
    pub right: Option<PoseErrorOut>,
}

/// One pair of joint solutions.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct IkBothSolutionOut {
    /// Both arms' joint angles, inside the limits.
    pub joints: JointsPerArm,
    /// Both end-effector poses they reach.
    pub pose: PosesPerArm,
    /// Each hand's error against its target.
    pub target_error: ErrorsPerArm,
    /// With `relative_pose`: its error, in the left end-effector's frame.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub relative_error: Option<PoseErrorOut>,
    /// Euclidean distance from the seeds over the 14 joints (rad or deg).
    pub distance_from_seed: f64,
}

/// The answer for one both-arm problem.
#[serde_with::skip_serializing_none]
#[derive(Debug, Default, Serialize, Deserialize, ToSchema)]
pub struct IkBothResult {
    /// How the search ended.
    pub status: IkStatusName,
    /// Pairs, nearest to the seeds first.
    pub solutions: Vec<IkBothSolutionOut>,
    /// Without a solution: the closest pair reached (with `reason` `collision`: the first pair
    /// found, which collides).
    pub closest: Option<IkBothSolutionOut>,
    /// With `avoid_collisions`, `no_solution` because every pair found collides: `collision`.
    pub reason: Option<String>,
    /// With `reason` `collision`: the pairs in contact at `closest`.
    pub colliding: Option<Vec<ContactOut>>,
}

/// What `avoid_collisions` checks against.
struct CollisionSetup {
    model: Arc<CollisionModel>,
    world: WorldInput,
    /// \[rad\]
    head_pan: f64,
    /// \[m\]
    clearance: f64,
}

/// Refuses the collision options (`avoid_collisions` and what goes with it) where they do not
/// apply, saying `why`.
pub fn refuse_collision_options(req: &IkRequest, why: &str, errors: &mut Errors) {
    for (given, pointer) in [
        (req.avoid_collisions, "/avoid_collisions"),
        (req.clearance.is_some(), "/clearance"),
        (req.world.head_pan.is_some(), "/head_pan"),
        (!req.world.obstacles.is_empty(), "/obstacles"),
        (req.world.padding.is_some(), "/padding"),
    ] {
        if given {
            errors.push(pointer, format!("{}: {why}", &pointer[1..]));
        }
    }
}

/// What a both-arm IK answer echoes.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct IkBothHead {
    /// `both`.
    pub arm: BothArmsName,
    /// The frame of every pose (`arm_mount` and `shoulder`: each arm's own).
    pub frame: FrameName,
    /// The kinematic model used.
    pub model: ModelName,
    /// Always `numeric`.
    pub method: IkMethod,
    /// Pose or position (of the hand targets; the relative pose is always a full pose).
    pub mode: IkModeName,
    /// Units of the response.
    pub units: Units,
}

impl Head for IkBothHead {
    const ANSWER: &'static str = "IkBothResponse";
}

/// The answer to a both-arm IK request.
pub type IkBothResponse = Answer<IkBothHead, IkBothResult>;

/// One both-arm problem: each hand's target in the base frame.
type Targets = ArmPair<Option<Se3>>;

/// The validated both-arm IK request.
pub struct IkBoth {
    head: IkBothHead,
    robot: Arc<Robot>,
    model: KinematicModel,
    unit: AngleUnit,
    /// Each arm's `x_frame_base`.
    x_frame_base: ArmPair<Se3>,
    template: DualIkProblem,
    budget: Duration,
    targets: Problems<Targets>,
    collision: Option<CollisionSetup>,
}

/// The per-arm form of a joint input `{"left": …, "right": …}`, each part parsed by `f`.
fn per_arm<T>(
    v: &JointInput,
    pointer: &str,
    errors: &mut Errors,
    mut f: impl FnMut(Side, &JointInput, &str, &mut Errors) -> Option<T>,
) -> ArmPair<Option<T>> {
    let mut out = ArmPair::new(None, None);
    match &*v.to_value() {
        Value::Object(map) if map.keys().all(|k| k == "left" || k == "right") => {
            for (key, side) in [("left", Side::Left), ("right", Side::Right)] {
                if let Some(part) = map.get(key) {
                    let p = format!("{pointer}/{key}");
                    *out.get_mut(side) = f(side, &JointInput::Json(part.clone()), &p, errors);
                }
            }
        }
        Value::Object(map) => {
            for k in map.keys().filter(|k| *k != "left" && *k != "right") {
                errors.push(
                    format!("{pointer}/{k}"),
                    format!("with \"arm\": \"both\" this is keyed by arm (\"left\", \"right\"), not \"{k}\""),
                );
            }
        }
        _ => errors
            .push(pointer, "with \"arm\": \"both\" this is an object keyed by arm (\"left\", \"right\")"),
    }
    out
}

/// Validates a both-arm `/ik` request (the common options already read into `c`).
pub fn validate(
    mut req: IkRequest,
    state: &AppState,
    c: Common,
    mut errors: Errors,
) -> Result<IkBoth, ApiError> {
    let robot = &state.robot;
    let (unit, check_limits) = (c.unit, c.check_limits);
    if req.method == IkMethod::Geometric {
        errors.push("/method", "the geometric method solves one arm; both arms use method numeric");
    }
    let frame = c.frame.into();
    let x_base_frame = ArmPair::new(robot.left.x_base_frame(frame), robot.right.x_base_frame(frame));
    let relative =
        req.relative_pose.as_ref().and_then(|p| errors.take(parse_pose(p, "/relative_pose", unit)));
    // A relative pose alone needs no target.
    let (target, targets) = match (req.target.take(), req.targets.take()) {
        (None, None) if req.relative_pose.is_some() => {
            (Some(PoseOrPerArmIn(Value::Object(Default::default()))), None)
        }
        other => other,
    };
    let problems = Problems::select(target, targets, Names::TARGETS, state.limits.max_batch)
        .map_err(|e| errors.fail(e))?;
    let with_relative = req.relative_pose.is_some();
    let targets =
        problems.validate(&mut errors, |p, t| target_of(&p.get(), &t, with_relative, &x_base_frame, unit));
    let kin = arms(robot, c.model.into());
    let mut template = DualIkProblem::new(&kin, ArmPair::new(None, None), relative, Instant::now());
    template.arm.left.x_hand_tool = c.tools[0];
    template.arm.right.x_hand_tool = c.tools[1];
    seeds_and_fixed(&req, robot, unit, check_limits, &mut template, &mut errors);
    let (tolerance, max_solutions, timeout_ms) = search_settings(&req, unit, &mut errors);
    let collision = collision_setup(&req, state, unit, &mut errors);
    errors.finish()?;
    template.tolerance = tolerance;
    template.max_solutions = max_solutions as usize;
    template.rng_seed = req.random_seed.unwrap_or(0);
    template.mode = match req.mode {
        IkModeName::Pose => IkMode::Pose,
        IkModeName::Position => IkMode::Position,
    };
    Ok(IkBoth {
        head: IkBothHead {
            arm: BothArmsName::Both,
            frame: c.frame,
            model: c.model,
            method: IkMethod::Numeric,
            mode: req.mode,
            units: c.units(),
        },
        robot: robot.clone(),
        model: c.model.into(),
        unit,
        x_frame_base: ArmPair::new(x_base_frame.left.inverse(), x_base_frame.right.inverse()),
        template,
        budget: Duration::from_secs_f64(timeout_ms / 1e3),
        targets,
        collision,
    })
}

/// One problem's targets: each hand's pose (in its arm's frame, `x_base_frame` of it) in the base
/// frame, from a target at `pointer` keyed by arm; `{}` with a relative pose asks for none.
fn target_of(
    pointer: &str,
    t: &PoseOrPerArmIn,
    with_relative: bool,
    x_base_frame: &ArmPair<Se3>,
    unit: AngleUnit,
) -> Result<Targets, Vec<FieldError>> {
    let empty = t.0.as_object().is_some_and(|m| m.is_empty());
    let t = if empty && with_relative {
        PoseOrPerArm::PerArm(PosePerArm { left: None, right: None })
    } else if empty {
        return Err(vec![FieldError::new(pointer, "give a pose for at least one hand, or a relative_pose")]);
    } else {
        t.read(pointer)?
    };
    let PoseOrPerArm::PerArm(t) = t else {
        return Err(vec![FieldError::new(
            pointer,
            "with \"arm\": \"both\" the target is keyed by arm: {\"left\": pose, \"right\": pose}",
        )]);
    };
    let mut errs = Errors::default();
    let mut one = |side: Side, pose: &Option<crate::api::wire::PoseIn>| {
        let key = if side == Side::Left { "left" } else { "right" };
        let x = errs.take(parse_pose(pose.as_ref()?, &format!("{pointer}/{key}"), unit))?;
        Some(*x_base_frame.get(side) * x)
    };
    let out = ArmPair::new(one(Side::Left, &t.left), one(Side::Right, &t.right));
    if with_relative && t.left.is_some() && t.right.is_some() {
        errs.push(
            "/relative_pose",
            "relative_pose goes with a target for one hand or none, not with targets for both hands",
        );
    }
    if !with_relative && t.left.is_none() && t.right.is_none() {
        errs.push(pointer, "give a pose for at least one hand, or a relative_pose");
    }
    if errs.is_empty() { Ok(out) } else { Err(errs.0) }
}

/// Each arm's `seed` and `fixed` joints of a both-arm request, into `template`.
fn seeds_and_fixed(
    req: &IkRequest,
    robot: &Robot,
    unit: AngleUnit,
    check_limits: bool,
    template: &mut DualIkProblem,
    errors: &mut Errors,
) {
    if let Some(v) = &req.seed {
        if let Some(b) = errors.take(v.both_positions(|| "/seed".into(), robot, unit, check_limits)) {
            if let Some(q) = b.left {
                template.arm.left.seed = q;
            }
            if let Some(q) = b.right {
                template.arm.right.seed = q;
            }
        }
    }
    if let Some(v) = &req.fixed {
        let fixed = per_arm(v, "/fixed", errors, |side, part, pointer, errors| {
            parse_fixed(part, pointer, robot.arm(side), unit, check_limits, errors).map(|p| p.values)
        });
        template.arm.left.fixed = fixed.left.unwrap_or([None; N_JOINTS]);
        template.arm.right.fixed = fixed.right.unwrap_or([None; N_JOINTS]);
    }
}

/// The world to avoid with `"avoid_collisions": true` (obstacles, padding, head pan, clearance);
/// without it, the collision options are refused.
fn collision_setup(
    req: &IkRequest,
    state: &AppState,
    unit: AngleUnit,
    errors: &mut Errors,
) -> Option<CollisionSetup> {
    if req.avoid_collisions {
        let world = WorldInput::validate(
            &state.collision,
            &req.world.obstacles,
            &[],
            req.world.padding,
            &[],
            unit,
            errors,
        );
        // The same bounds as one arm's (and /collision's head).
        let clearance = clearance(req.clearance, errors);
        let head_pan = head_pan_rad(req.world.head_pan, unit, errors).unwrap_or(0.0);
        Some(CollisionSetup { model: state.collision.clone(), world, head_pan, clearance })
    } else {
        refuse_collision_options(req, "it applies with \"avoid_collisions\": true", errors);
        None
    }
}

/// Solves every problem (a batch in parallel) and writes the answer.
pub fn answer(v: IkBoth) -> Result<Reply, ApiError> {
    let kin = arms(&v.robot, v.model);
    let batch_deadline = Instant::now() + Duration::from_secs_f64(MAX_BATCH_SECONDS);
    let solve_one = |target: &Targets| -> Result<IkBothResult, ApiError> {
        let mut problem = v.template;
        problem.target = *target;
        problem.deadline = (Instant::now() + v.budget).min(batch_deadline);
        // Validation refused the over-determined and the empty problem: an error here is a bug.
        let refused = |e: crate::kinematics::dual::ik::DualIkError| {
            tracing::error!(error = %e, "a validated both-arm IK problem was refused");
            ApiError::internal()
        };
        let Some(cs) = &v.collision else {
            let out = crate::kinematics::dual::ik::solve(&kin, &problem, &AcceptAll).map_err(refused)?;
            return Ok(result(&out, &v.x_frame_base, v.unit));
        };
        let scene = cs.world.scene(&cs.model)?;
        let mut scratch = Scratch::new(&cs.model);
        let settings = DualSettings::default();
        let out = solve_dual_collision_free(
            &scene,
            &mut scratch,
            cs.head_pan,
            &kin,
            &problem,
            &settings,
            cs.clearance,
        )
        .map_err(refused)?;
        let mut r = result(&out, &v.x_frame_base, v.unit);
        if out.status == IkStatus::NoSolution && out.rejected > 0 {
            r.reason = Some("collision".into());
            if let Some(c) = &out.closest {
                let state = RobotState { left: c.joints.left, right: c.joints.right, head_pan: cs.head_pan };
                r.colliding = Some(contacts_at(&scene, &mut scratch, &state));
            }
        }
        Ok(r)
    };
    let targets = &v.targets.items;
    let results = if targets.len() == 1 {
        vec![solve_one(&targets[0])?]
    } else {
        targets.par_iter().map(solve_one).collect::<Result<Vec<_>, _>>()?
    };
    Reply::json(&IkBothResponse { head: v.head, body: v.targets.answer(results)? })
}

fn error_out(e: &PoseError, unit: AngleUnit) -> PoseErrorOut {
    PoseErrorOut { position: e.position, orientation: unit.from_rad(e.orientation) }
}

fn solution_out(s: &DualSolution, x_frame_base: &ArmPair<Se3>, unit: AngleUnit) -> IkBothSolutionOut {
    IkBothSolutionOut {
        joints: JointsPerArm {
            left: JointsOut::from_rad(&s.joints.left, unit),
            right: JointsOut::from_rad(&s.joints.right, unit),
        },
        pose: PosesPerArm {
            left: PoseOut::from_se3(&(x_frame_base.left * s.pose.left), unit),
            right: PoseOut::from_se3(&(x_frame_base.right * s.pose.right), unit),
        },
        target_error: ErrorsPerArm {
            left: s.target_error.left.as_ref().map(|e| error_out(e, unit)),
            right: s.target_error.right.as_ref().map(|e| error_out(e, unit)),
        },
        relative_error: s.relative_error.as_ref().map(|e| error_out(e, unit)),
        distance_from_seed: unit.from_rad(s.distance_from_seed),
    }
}

/// The answer of one outcome, poses in each arm's frame.
pub fn result(out: &DualIkOutcome, x_frame_base: &ArmPair<Se3>, unit: AngleUnit) -> IkBothResult {
    IkBothResult {
        status: match out.status {
            IkStatus::Solved => IkStatusName::Solved,
            IkStatus::NoSolution => IkStatusName::NoSolution,
            IkStatus::Timeout => IkStatusName::Timeout,
        },
        solutions: out.solutions.iter().map(|s| solution_out(s, x_frame_base, unit)).collect(),
        closest: out.closest.as_ref().map(|s| solution_out(s, x_frame_base, unit)),
        ..Default::default()
    }
}
