//! The both-arm Cartesian carry: the carried object's frame (the left end-effector) moved along
//! straight lines through waypoints (position linear, orientation by slerp), with the right
//! end-effector held at the relative pose `x_left_right`, by tracking the 14-joint
//! relative-pose IK ([`super::ik`]) sample by sample; and its relative without a relative
//! pose, each hand along its own line, in step ([`in_step`]).
//!
//! Each segment is cut into `n` equal steps, `n` the smallest count with every step at most
//! `max_step` \[m\] and `max_angle_step` \[rad\] (up to rounding: 0.3 m of 1 mm steps is 300).
//! Each sample is solved from the previous one, one local Levenberg–Marquardt descent and no
//! random restart (a restart would be a jump), so
//! the joint path is continuous where the motion is. The carry stops short, with
//! [`CarryPath::stopped_by`], where a sample does not converge (a joint limit, a singularity or
//! the edge of the workspace), where consecutive samples differ by more than `max_joint_step`
//! (max-norm over 14 joints), where the [`PairFilter`] refuses a sample (collision), or at the
//! deadline.
//!
//! The answer is a path, not a trajectory: joint samples of both arms ([`DualJointVector`]) with
//! the distance and angle travelled, ready to be timed as one 14-joint path
//! (`trajectory::both_arms::TimedCarry` times it time-optimally along the samples, or with one
//! rest-to-rest scaling of the existing trajectory timing).

use std::time::Instant;

use nalgebra::Rotation3;

use super::ik::{ArmOptions, DualIkProblem, DualSettings, PairFilter, PoseError, solve_with};
use super::{ArmKinematics, ArmPair, DualJointVector, relative_pose};
use crate::kinematics::fk::{end_effector, hand_pose};
use crate::kinematics::ik::{IkMode, IkStatus, Tolerance, log_so3};
use crate::math::Se3;
use crate::model::{JointVector, N_JOINTS, Side};

/// Default largest step between samples \[m\] (1 mm).
pub const DEFAULT_MAX_STEP: f64 = 1e-3;
/// Default largest rotation between samples \[rad\] (1°).
pub const DEFAULT_MAX_ANGLE_STEP: f64 = std::f64::consts::PI / 180.0;
/// Default largest joint change between consecutive samples \[rad\] (max-norm).
pub const DEFAULT_MAX_JOINT_STEP: f64 = 0.1;

/// How the path is cut and how far a sample may move the joints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampling {
    /// Largest distance between consecutive samples of a hand's line \[m\].
    pub max_step: f64,
    /// Largest rotation between consecutive samples \[rad\].
    pub max_angle_step: f64,
    /// Largest joint change between consecutive samples, max-norm over both arms \[rad\].
    pub max_joint_step: f64,
    /// At most this many samples in all (the request's cost bound).
    pub max_samples: usize,
}

impl Default for Sampling {
    fn default() -> Self {
        Self {
            max_step: DEFAULT_MAX_STEP,
            max_angle_step: DEFAULT_MAX_ANGLE_STEP,
            max_joint_step: DEFAULT_MAX_JOINT_STEP,
            max_samples: 100_000,
        }
    }
}

/// A carry: the left end-effector through `waypoints`, the right one held at `x_left_right`.
#[derive(Clone, Debug)]
pub struct CarryProblem<'a> {
    /// Both arms' joint angles at the start \[rad\].
    pub start: ArmPair<JointVector>,
    /// Poses of the left end-effector (the carried object's frame) in the base frame.
    pub waypoints: &'a [Se3],
    /// The right end-effector's pose in the left one's frame; `None`: the start's own. When
    /// given and the start does not hold it, the start is first brought onto it (one local
    /// descent, at most `max_joint_step` away).
    pub x_left_right: Option<Se3>,
    /// Each arm's tool and fixed joints (the seeds are not used).
    pub arm: ArmPair<ArmOptions>,
    /// Sampling and continuity.
    pub sampling: Sampling,
    /// Accepted IK errors at every sample.
    pub tolerance: Tolerance,
    /// The carry stops at this instant.
    pub deadline: Instant,
}

/// Each hand along its own line, in step.
#[derive(Clone, Debug)]
pub struct InStepProblem<'a> {
    /// Both arms' joint angles at the start \[rad\].
    pub start: ArmPair<JointVector>,
    /// Poses of both end-effectors in the base frame.
    pub waypoints: &'a [ArmPair<Se3>],
    /// Each arm's tool and fixed joints.
    pub arm: ArmPair<ArmOptions>,
    /// Sampling and continuity (the step counts are the larger of the two hands').
    pub sampling: Sampling,
    /// Accepted IK errors at every sample.
    pub tolerance: Tolerance,
    /// The motion stops at this instant.
    pub deadline: Instant,
}

/// Why a carry stopped short.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StopReason {
    /// A sample did not converge with a joint at its limit.
    JointLimit,
    /// A sample did not converge inside the limits (a singularity or the edge of the workspace).
    Singularity,
    /// Consecutive samples differ by more than `max_joint_step`.
    Jump,
    /// The filter refused a sample (collision).
    Collision,
    /// The deadline passed.
    Deadline,
}

impl StopReason {
    /// `"joint_limit"`, `"singularity"`, `"jump"`, `"collision"` or `"deadline"`.
    pub fn as_str(self) -> &'static str {
        match self {
            StopReason::JointLimit => "joint_limit",
            StopReason::Singularity => "singularity",
            StopReason::Jump => "jump",
            StopReason::Collision => "collision",
            StopReason::Deadline => "deadline",
        }
    }
}

/// Where and why a carry stopped short.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stop {
    /// Why.
    pub reason: StopReason,
    /// The segment (0: start → waypoint 0) whose sample failed.
    pub segment: usize,
    /// The fraction of that segment reached (0 ≤ f < 1).
    pub segment_fraction: f64,
}

/// One sample of a both-arm path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CarrySample {
    /// Both arms' joint angles \[rad\].
    pub joints: DualJointVector,
    /// Both end-effector poses reached, base frame.
    pub pose: ArmPair<Se3>,
    /// The segment this sample ends a step of (0 for the start sample).
    pub segment: usize,
    /// Distance travelled along the path so far \[m\] (the left hand's for a carry, the longer
    /// of the two hands' in step).
    pub distance: f64,
    /// Rotation travelled so far \[rad\] (same convention).
    pub angle: f64,
}

/// A both-arm path: samples from the start on.
#[derive(Clone, Debug, PartialEq)]
pub struct CarryPath {
    /// The samples, the start first.
    pub samples: Vec<CarrySample>,
    /// The relative pose held (carry), `None` in step.
    pub x_left_right: Option<Se3>,
    /// The share of the path achieved (1 when all of it), measured in steps.
    pub fraction: f64,
    /// Where and why it stopped short.
    pub stopped_by: Option<Stop>,
    /// The largest relative-pose error over the samples (carry).
    pub max_relative_error: Option<PoseError>,
}

impl CarryPath {
    /// The joint samples as 14-vectors, for timing as one path.
    pub fn joint_path(&self) -> Vec<DualJointVector> {
        self.samples.iter().map(|s| s.joints).collect()
    }
}

/// Why a carry cannot start.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum CarryError {
    /// The path needs more samples than allowed.
    #[error("the path needs {needed} samples, more than the {max} allowed: fewer waypoints or larger steps")]
    TooManySamples {
        /// Samples needed.
        needed: usize,
        /// The cap.
        max: usize,
    },
    /// The start cannot be brought onto the relative pose.
    #[error(
        "the start does not hold the relative pose (off by {position} m, {orientation} rad) and no nearby configuration does"
    )]
    StartOffRelativePose {
        /// Position error at the start \[m\].
        position: f64,
        /// Orientation error at the start \[rad\].
        orientation: f64,
    },
    /// A sampling parameter is not a positive finite number.
    #[error("the step sizes must be positive finite numbers")]
    BadSampling,
}

/// `a` moved a fraction `f` of the way to `b`: position linear, orientation by slerp.
pub fn interpolate(a: &Se3, b: &Se3, f: f64) -> Se3 {
    let w = log_so3(&(a.rotation.transpose() * b.rotation));
    Se3 {
        rotation: a.rotation * Rotation3::new(w * f).into_inner(),
        translation: a.translation + (b.translation - a.translation) * f,
    }
}

/// Steps of the segment `a → b` under `sampling`: at least 1.
fn steps(a: &Se3, b: &Se3, sampling: &Sampling) -> (usize, f64, f64) {
    let len = (b.translation - a.translation).norm();
    let angle = log_so3(&(a.rotation.transpose() * b.rotation)).norm();
    // A whole number of steps up to rounding (0.3 m of 1 mm steps) takes that many, not one more.
    let whole = |x: f64| (x * (1.0 - 1e-12)).ceil();
    let n = whole(len / sampling.max_step).max(whole(angle / sampling.max_angle_step)).max(1.0);
    (if n.is_finite() && n < 1e12 { n as usize } else { usize::MAX }, len, angle)
}

fn check_sampling(s: &Sampling) -> Result<(), CarryError> {
    let ok = |v: f64| v.is_finite() && v > 0.0;
    if ok(s.max_step) && ok(s.max_angle_step) && ok(s.max_joint_step) {
        Ok(())
    } else {
        Err(CarryError::BadSampling)
    }
}

fn ee_poses(
    arms: &ArmPair<ArmKinematics<'_>>,
    opts: &ArmPair<ArmOptions>,
    q: &ArmPair<JointVector>,
) -> ArmPair<Se3> {
    ArmPair::new(
        end_effector(hand_pose(arms.left.chain, &q.left), opts.left.x_hand_tool.as_ref()),
        end_effector(hand_pose(arms.right.chain, &q.right), opts.right.x_hand_tool.as_ref()),
    )
}

/// The samples a plan needs (the start included), or the error when more than allowed.
fn samples_needed(plan: &[(usize, f64, f64)], sampling: &Sampling) -> Result<usize, CarryError> {
    let needed = plan.iter().fold(1usize, |a, p| a.saturating_add(p.0));
    if needed > sampling.max_samples {
        return Err(CarryError::TooManySamples { needed, max: sampling.max_samples });
    }
    Ok(needed)
}

/// The IK problem of one sample (full poses, one solution); the walk sets targets and seeds.
fn sample_problem(
    target: ArmPair<Option<Se3>>,
    x_left_right: Option<Se3>,
    arm: ArmPair<ArmOptions>,
    tolerance: Tolerance,
    deadline: Instant,
) -> DualIkProblem {
    DualIkProblem {
        target,
        x_left_right,
        mode: IkMode::Pose,
        arm,
        tolerance,
        deadline,
        max_solutions: 1,
        rng_seed: 0,
    }
}

/// Settings of a local descent: one attempt from the seed, no restart.
fn local() -> DualSettings {
    let mut s = DualSettings::default();
    s.single.max_attempts = 1;
    s.coupled.max_attempts = 1;
    s
}

fn max_norm(a: &DualJointVector, b: &DualJointVector) -> f64 {
    (0..a.len()).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max)
}

/// Whether a failed sample's closest configuration has a free joint at its limit.
fn at_limit(arms: &ArmPair<ArmKinematics<'_>>, opts: &ArmPair<ArmOptions>, q: &ArmPair<JointVector>) -> bool {
    [Side::Left, Side::Right].iter().any(|&side| {
        let l = arms.get(side).limits;
        let o = opts.get(side);
        let q = q.get(side);
        (0..N_JOINTS)
            .any(|k| o.fixed[k].is_none() && (q[k] <= l[k].lower + 1e-9 || q[k] >= l[k].upper - 1e-9))
    })
}

/// One local solve of a sample: `Ok(joints)` or the reason it failed.
fn track(
    arms: &ArmPair<ArmKinematics<'_>>,
    problem: &DualIkProblem,
    filter: &impl PairFilter,
    previous: &DualJointVector,
    max_joint_step: f64,
) -> Result<ArmPair<JointVector>, StopReason> {
    let out = solve_with(arms, problem, filter, &local()).expect("a carry sample is a well-formed problem");
    match out.status {
        IkStatus::Solved => {
            let q = out.solutions[0].joints;
            if max_norm(&q.joined(), previous) > max_joint_step { Err(StopReason::Jump) } else { Ok(q) }
        }
        _ if out.rejected > 0 => Err(StopReason::Collision),
        IkStatus::Timeout => Err(StopReason::Deadline),
        IkStatus::NoSolution => match out.closest {
            Some(c) if at_limit(arms, &problem.arm, &c.joints) => Err(StopReason::JointLimit),
            _ => Err(StopReason::Singularity),
        },
    }
}

/// The carried object's frame (the left end-effector) along straight lines through the
/// waypoints, the right end-effector held at the relative pose.
pub fn carry(
    arms: &ArmPair<ArmKinematics<'_>>,
    problem: &CarryProblem<'_>,
    filter: &impl PairFilter,
) -> Result<CarryPath, CarryError> {
    check_sampling(&problem.sampling)?;
    let mut q = problem.start;
    let mut x = ee_poses(arms, &problem.arm, &q);
    let x_left_right = problem.x_left_right.unwrap_or_else(|| relative_pose(&x.left, &x.right));
    let mut ik = sample_problem(
        ArmPair::new(Some(x.left), None),
        Some(x_left_right),
        problem.arm,
        problem.tolerance,
        problem.deadline,
    );
    let rel_error = |x: &ArmPair<Se3>| PoseError::between(&x_left_right, &relative_pose(&x.left, &x.right));
    let e0 = rel_error(&x);
    if !e0.within(&problem.tolerance, IkMode::Pose) {
        // Bring the start onto the relative pose, the left end-effector where it is.
        ik.arm.left.seed = q.left;
        ik.arm.right.seed = q.right;
        match track(arms, &ik, filter, &q.joined(), problem.sampling.max_joint_step) {
            Ok(q0) => {
                q = q0;
                x = ee_poses(arms, &problem.arm, &q);
            }
            Err(_) => {
                return Err(CarryError::StartOffRelativePose {
                    position: e0.position,
                    orientation: e0.orientation,
                });
            }
        }
    }
    // Plan the steps.
    let mut corners = Vec::with_capacity(problem.waypoints.len() + 1);
    corners.push(x.left);
    corners.extend_from_slice(problem.waypoints);
    let plan: Vec<(usize, f64, f64)> =
        corners.windows(2).map(|w| steps(&w[0], &w[1], &problem.sampling)).collect();
    let needed = samples_needed(&plan, &problem.sampling)?;
    let mut max_rel = rel_error(&x);
    let walk = walk(
        arms,
        &mut ik,
        filter,
        problem.sampling.max_joint_step,
        problem.deadline,
        q,
        &plan,
        |ik, i, f| ik.target.left = Some(interpolate(&corners[i], &corners[i + 1], f)),
        |x| {
            let e = rel_error(x);
            max_rel.position = max_rel.position.max(e.position);
            max_rel.orientation = max_rel.orientation.max(e.orientation);
        },
    );
    Ok(walk.path(needed, Some(x_left_right), Some(max_rel)))
}

/// Each end-effector along its own straight lines through its waypoints, in step: segment `i`
/// of both hands takes the same number of samples (the larger of the two hands' counts).
pub fn in_step(
    arms: &ArmPair<ArmKinematics<'_>>,
    problem: &InStepProblem<'_>,
    filter: &impl PairFilter,
) -> Result<CarryPath, CarryError> {
    check_sampling(&problem.sampling)?;
    let q = problem.start;
    let x = ee_poses(arms, &problem.arm, &q);
    let mut corners = Vec::with_capacity(problem.waypoints.len() + 1);
    corners.push(x);
    corners.extend_from_slice(problem.waypoints);
    let plan: Vec<(usize, f64, f64)> = corners
        .windows(2)
        .map(|w| {
            let l = steps(&w[0].left, &w[1].left, &problem.sampling);
            let r = steps(&w[0].right, &w[1].right, &problem.sampling);
            (l.0.max(r.0), l.1.max(r.1), l.2.max(r.2))
        })
        .collect();
    let needed = samples_needed(&plan, &problem.sampling)?;
    let mut ik =
        sample_problem(ArmPair::new(None, None), None, problem.arm, problem.tolerance, problem.deadline);
    let walk = walk(
        arms,
        &mut ik,
        filter,
        problem.sampling.max_joint_step,
        problem.deadline,
        q,
        &plan,
        |ik, i, f| {
            let (a, b) = (&corners[i], &corners[i + 1]);
            ik.target = ArmPair::new(
                Some(interpolate(&a.left, &b.left, f)),
                Some(interpolate(&a.right, &b.right, f)),
            );
        },
        |_| {},
    );
    Ok(walk.path(needed, None, None))
}

/// The samples of a walk along planned segments, and where it stopped.
struct Walk {
    samples: Vec<CarrySample>,
    /// Steps taken.
    done: usize,
    stopped_by: Option<Stop>,
}

impl Walk {
    /// The path of a walk whose plan had `needed` samples (the start included).
    fn path(
        self,
        needed: usize,
        x_left_right: Option<Se3>,
        max_relative_error: Option<PoseError>,
    ) -> CarryPath {
        let total = needed - 1;
        let fraction =
            if self.stopped_by.is_none() || total == 0 { 1.0 } else { self.done as f64 / total as f64 };
        CarryPath {
            samples: self.samples,
            x_left_right,
            fraction,
            stopped_by: self.stopped_by,
            max_relative_error,
        }
    }
}

/// Walks the steps of `plan` (per segment: steps, length \[m\], angle \[rad\]) from `q`: step
/// `j` of `n` of segment `i` sets the targets of `ik` by `set_targets(ik, i, j/n)` and is solved
/// by one local descent from the previous sample ([`track`]); `reached` sees each new sample's
/// end-effector poses. The walk stops at the first sample that fails, or at the deadline.
#[allow(clippy::too_many_arguments)]
fn walk(
    arms: &ArmPair<ArmKinematics<'_>>,
    ik: &mut DualIkProblem,
    filter: &impl PairFilter,
    max_joint_step: f64,
    deadline: Instant,
    mut q: ArmPair<JointVector>,
    plan: &[(usize, f64, f64)],
    mut set_targets: impl FnMut(&mut DualIkProblem, usize, f64),
    mut reached: impl FnMut(&ArmPair<Se3>),
) -> Walk {
    let needed = plan.iter().fold(1usize, |a, p| a.saturating_add(p.0));
    let mut samples = Vec::with_capacity(needed);
    let x = ee_poses(arms, &ik.arm, &q);
    samples.push(CarrySample { joints: q.joined(), pose: x, segment: 0, distance: 0.0, angle: 0.0 });
    let (mut distance, mut angle) = (0.0, 0.0);
    let mut done = 0usize;
    for (i, &(n, len, ang)) in plan.iter().enumerate() {
        for j in 1..=n {
            set_targets(ik, i, j as f64 / n as f64);
            ik.arm.left.seed = q.left;
            ik.arm.right.seed = q.right;
            let step = if Instant::now() >= deadline {
                Err(StopReason::Deadline)
            } else {
                track(arms, ik, filter, &q.joined(), max_joint_step)
            };
            match step {
                Ok(qn) => {
                    q = qn;
                    let x = ee_poses(arms, &ik.arm, &q);
                    reached(&x);
                    distance += len / n as f64;
                    angle += ang / n as f64;
                    done += 1;
                    samples.push(CarrySample { joints: q.joined(), pose: x, segment: i, distance, angle });
                }
                Err(reason) => {
                    let stop = Stop { reason, segment: i, segment_fraction: (j - 1) as f64 / n as f64 };
                    return Walk { samples, done, stopped_by: Some(stop) };
                }
            }
        }
    }
    Walk { samples, done, stopped_by: None }
}
