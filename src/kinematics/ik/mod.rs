//! Inverse kinematics of one arm: joint angles that put the end-effector (the hand, or a tool
//! past it) at a target pose.
//!
//! - [`numeric`]: damped least squares / Levenberg–Marquardt (Sugihara 2011) with the joint
//!   limits as hard box constraints and deterministic random restarts. Any mode, any subset of
//!   fixed joints; the default method.
//! - `lm`: the Levenberg–Marquardt step and attempt that both numeric solvers (this one and the
//!   both-arm one of [`crate::kinematics::dual::ik`]) share, generic over the joint count.
//! - [`geometric`]: the seed paper's decoupled closed form (E0 fixed, the 10 mm W0–W1 offset
//!   taken as zero so the wrist is spherical), every branch, with its true error against the exact
//!   chain.
//!
//! The problem types here are independent of HTTP: the API layer turns a request (any frame,
//! degrees, a tool offset, a batch) into an [`IkProblem`] whose target is the end-effector pose
//! in the chain's base frame. Results are [`IkOutcome`]s.
//!
//! Errors are reported as the norm of the position difference \[m\] and the angle of the
//! rotation between the reached and the target orientation \[rad\]; a solution is accepted when
//! both are within the [`Tolerance`] (so every component of the position difference and of the
//! rotation vector is too).

pub mod geometric;
pub(crate) mod lm;
pub mod numeric;

use std::time::Instant;

use crate::math::{Mat3, Se3, Vec3};
use crate::model::{Chain, JointLimit, JointVector, N_JOINTS};

/// What the end-effector has to match.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum IkMode {
    /// Position and orientation (6-D).
    #[default]
    Pose,
    /// Position only (3-D); the orientation is free.
    Position,
}

/// Largest accepted errors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// Largest distance between reached and target position \[m\].
    pub position: f64,
    /// Largest rotation angle between reached and target orientation \[rad\].
    pub orientation: f64,
}

impl Default for Tolerance {
    /// 1 µm and 1 µrad, the API's defaults.
    fn default() -> Self {
        Self { position: 1e-6, orientation: 1e-6 }
    }
}

/// Smallest max-norm distance \[rad\] between two solutions reported as distinct.
pub const DISTINCT_SOLUTION_GAP: f64 = 0.1;

/// One IK problem for one arm, already validated and expressed in the chain's base frame.
#[derive(Clone, Copy, Debug)]
pub struct IkProblem {
    /// Target pose of the end-effector (the hand, or the tool when `x_hand_tool` is given) in the
    /// chain's base frame.
    pub x_base_target: Se3,
    /// Tool centre point in the hand frame, if the end-effector is a tool.
    pub x_hand_tool: Option<Se3>,
    /// Full pose or position only.
    pub mode: IkMode,
    /// Joints held at a given value \[rad\] (`Some(value)`); the others are free.
    pub fixed: [Option<f64>; N_JOINTS],
    /// Where the search starts \[rad\]; also the reference for `distance_from_seed`. Fixed joints
    /// take their fixed value whatever the seed says. Values outside the limits are clamped.
    pub seed: JointVector,
    /// Accepted errors.
    pub tolerance: Tolerance,
    /// The search stops at this instant (the time budget).
    pub deadline: Instant,
    /// How many distinct solutions are wanted (at least 1).
    pub max_solutions: usize,
    /// Seeds the random restarts, so the same problem gives the same answer.
    pub rng_seed: u64,
}

impl IkProblem {
    /// A full-pose problem from the mid-range seed, default tolerance, one solution and RNG
    /// seed 0, ending at `deadline`.
    pub fn new(limits: &[JointLimit; N_JOINTS], x_base_target: Se3, deadline: Instant) -> Self {
        Self {
            x_base_target,
            x_hand_tool: None,
            mode: IkMode::Pose,
            fixed: [None; N_JOINTS],
            seed: std::array::from_fn(|k| limits[k].mid()),
            tolerance: Tolerance::default(),
            deadline,
            max_solutions: 1,
            rng_seed: 0,
        }
    }
}

/// How a search ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IkStatus {
    /// At least one solution within tolerance and limits.
    Solved,
    /// None exists: the target is provably out of reach, or (geometric) no branch fits.
    NoSolution,
    /// The time budget ran out before a solution was found.
    Timeout,
}

impl IkStatus {
    /// `"solved"`, `"no_solution"` or `"timeout"`.
    pub fn as_str(self) -> &'static str {
        match self {
            IkStatus::Solved => "solved",
            IkStatus::NoSolution => "no_solution",
            IkStatus::Timeout => "timeout",
        }
    }
}

/// One joint vector with the errors of its end-effector pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolution {
    /// Joint angles \[rad\], inside the limits.
    pub joints: JointVector,
    /// The end-effector pose they reach, in the chain's base frame.
    pub pose: Se3,
    /// Distance between reached and target position \[m\].
    pub position_error: f64,
    /// Rotation angle between reached and target orientation \[rad\] (0 in position mode is
    /// not implied: it is always measured).
    pub orientation_error: f64,
    /// Euclidean distance from the seed in joint space \[rad\].
    pub distance_from_seed: f64,
}

/// The answer to an [`IkProblem`].
#[derive(Clone, Debug, PartialEq)]
pub struct IkOutcome {
    /// How the search ended.
    pub status: IkStatus,
    /// Distinct solutions (max-norm gap ≥ [`DISTINCT_SOLUTION_GAP`]), nearest to the seed first.
    pub solutions: Vec<IkSolution>,
    /// With no solution: the closest pose reached (smallest weighted error).
    pub closest: Option<IkSolution>,
    /// Solver iterations spent (Jacobian evaluations).
    pub iterations: u32,
    /// Starts tried (the seed counts as the first).
    pub restarts: u32,
}

/// Position and orientation error of `x_base_ee` against `x_base_target`: `(|Δp|, angle)`,
/// \[m\] and \[rad\].
pub fn pose_errors(x_base_target: &Se3, x_base_ee: &Se3) -> (f64, f64) {
    let d = x_base_target.translation - x_base_ee.translation;
    let mut dp = d.norm();
    if dp.is_infinite() {
        // A target so far away that the squares overflow: scale by the largest component.
        let m = d.amax();
        dp = m * (d / m).norm();
    }
    let w = rotation_error_vector(&x_base_target.rotation, &x_base_ee.rotation);
    (dp, w.norm())
}

/// The rotation vector (axis × angle, base-frame axes) \[rad\] that turns `r_base_ee` into
/// `r_base_target`: `log(R_target · R_eeᵀ)`. Accurate to machine precision at small angles and
/// well defined up to π.
#[inline]
pub fn rotation_error_vector(r_base_target: &Mat3, r_base_ee: &Mat3) -> Vec3 {
    let r = r_base_target * r_base_ee.transpose();
    log_so3(&r)
}

/// The rotation vector of a rotation matrix \[rad\] (angle in \[0, π\]).
#[inline]
pub fn log_so3(r: &Mat3) -> Vec3 {
    let v = Vec3::new(r[(2, 1)] - r[(1, 2)], r[(0, 2)] - r[(2, 0)], r[(1, 0)] - r[(0, 1)]) * 0.5;
    let s = v.norm();
    let c = 0.5 * (r[(0, 0)] + r[(1, 1)] + r[(2, 2)] - 1.0);
    if c > 0.0 || s > 1e-3 {
        // Away from π: sin θ = s, cos θ = c; θ/sinθ is well conditioned.
        let theta = s.atan2(c);
        if s < 1e-12 {
            return v; // θ ≈ 0: θ/sinθ = 1 + θ²/6 ≈ 1
        }
        return v * (theta / s);
    }
    // Near π: the axis from the symmetric part, R + Rᵀ = 2 cosθ I + 2 (1 − cosθ) n nᵀ.
    let theta = s.atan2(c);
    let one_minus_c = 1.0 - c;
    let d = [r[(0, 0)], r[(1, 1)], r[(2, 2)]];
    let i = if d[0] >= d[1] && d[0] >= d[2] {
        0
    } else if d[1] >= d[2] {
        1
    } else {
        2
    };
    let mut n = Vec3::zeros();
    n[i] = ((d[i] - c) / one_minus_c).max(0.0).sqrt();
    for j in 0..3 {
        if j != i {
            n[j] = (r[(i, j)] + r[(j, i)]) / (2.0 * one_minus_c * n[i]);
        }
    }
    let n = n.normalize();
    // Sign from the antisymmetric part (sin θ · n = v).
    let n = if n.dot(&v) < 0.0 { -n } else { n };
    n * theta
}

/// Whether `q` is inside `limits` (no slack).
pub fn within_limits(limits: &[JointLimit; N_JOINTS], q: &JointVector) -> bool {
    (0..N_JOINTS).all(|k| q[k] >= limits[k].lower && q[k] <= limits[k].upper)
}

/// Largest absolute joint difference \[rad\].
pub fn max_norm_distance(a: &JointVector, b: &JointVector) -> f64 {
    (0..N_JOINTS).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max)
}

/// Euclidean joint-space distance \[rad\].
pub fn euclidean_distance(a: &JointVector, b: &JointVector) -> f64 {
    (0..N_JOINTS).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>().sqrt()
}

/// An upper bound on how far \[m\] the end-effector can be from the S0 joint origin: the sum of
/// the lengths of the chain's fixed links from S0 on, plus the tool offset. A target farther
/// away is out of reach.
pub fn reach_bound(chain: &Chain, x_hand_tool: Option<&Se3>) -> f64 {
    let links: f64 = chain.x_parent_joint[1..].iter().map(|x| x.translation.norm()).sum();
    links + chain.x_w2_hand.translation.norm() + x_hand_tool.map_or(0.0, |t| t.translation.norm())
}

/// Whether the target position is provably out of reach (beyond [`reach_bound`] from the S0
/// joint origin, with a 1 mm margin).
pub fn provably_unreachable(chain: &Chain, x_hand_tool: Option<&Se3>, p_base_target: &Vec3) -> bool {
    let p_base_s0 = chain.x_parent_joint[0].translation;
    (p_base_target - p_base_s0).norm() > reach_bound(chain, x_hand_tool) + 1e-3
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rotation_from_rpy;
    use crate::math::rotation_vector;

    #[test]
    fn log_so3_matches_nalgebra_everywhere() {
        for &(r, p, y) in &[
            (0.1, -0.4, 2.0),
            (3.1, 0.0, 0.0),
            (0.0, std::f64::consts::PI - 1e-5, 0.0),
            (0.0, 0.0, std::f64::consts::PI),
            (2.0, 1.0, -2.5),
        ] {
            let m = rotation_from_rpy(r, p, y);
            let a = log_so3(&m);
            let b = rotation_vector(&m);
            // At exactly π the sign is arbitrary.
            let ok = (a - b).norm() < 1e-9
                || ((a + b).norm() < 1e-9 && (a.norm() - std::f64::consts::PI).abs() < 1e-6);
            assert!(ok, "{r} {p} {y}: {a:?} vs {b:?}");
        }
    }

    #[test]
    fn log_so3_is_exact_at_tiny_angles() {
        // nalgebra rounds these to zero; the solver needs them to judge convergence.
        let m = rotation_from_rpy(1e-9, -2e-10, 3e-9);
        let a = log_so3(&m);
        assert!((a - Vec3::new(1e-9, -2e-10, 3e-9)).norm() < 1e-17, "{a:?}");
    }
}

/// A target farther from the shoulder than the arm can ever reach.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutOfReach {
    /// The target's distance from the S0 joint's origin \[m\].
    pub distance: f64,
    /// The most the end-effector can be from it, whatever the joints \[m\] ([`max_reach`]).
    pub reach: f64,
}

/// An upper bound on the end-effector's distance from the S0 joint's origin, whatever the joints
/// \[m\]: the distances between consecutive joint origins (each fixed by the chain, since joint
/// `k` turns about its own axis through its origin) and from W2's origin to the hand (or tool)
/// point, added up. The bound is sound (the arm never reaches farther) but not tight: it takes
/// every link as if stretched along one line.
pub fn max_reach(chain: &Chain, x_hand_tool: Option<&Se3>) -> f64 {
    let links: f64 = chain.x_parent_joint[1..].iter().map(|x| x.translation.norm()).sum();
    let x_w2_ee = match x_hand_tool {
        Some(tool) => chain.x_w2_hand * *tool,
        None => chain.x_w2_hand,
    };
    links + x_w2_ee.translation.norm()
}

/// `Some` when the problem's target position is farther from the shoulder (the S0 joint's
/// origin, which no joint moves) than [`max_reach`]: then no joint vector reaches it.
pub fn out_of_reach(chain: &Chain, problem: &IkProblem) -> Option<OutOfReach> {
    let shoulder_in_base = chain.x_parent_joint[0].translation;
    let distance = (problem.x_base_target.translation - shoulder_in_base).norm();
    let reach = max_reach(chain, problem.x_hand_tool.as_ref());
    (distance > reach).then_some(OutOfReach { distance, reach })
}

#[cfg(test)]
mod reach_tests {
    use super::*;
    use crate::kinematics::fk::{end_effector, hand_pose};
    use crate::model::Robot;

    #[test]
    fn no_configuration_reaches_past_the_bound_and_the_bound_is_near_the_real_reach() {
        let robot = Robot::embedded();
        let arm = &robot.left;
        let chain = &arm.urdf_chain;
        let tool = Se3 { rotation: Mat3::identity(), translation: Vec3::new(0.0, 0.0, 0.2) };
        let shoulder = chain.x_parent_joint[0].translation;
        let mut farthest: f64 = 0.0;
        let mut state = 7u64;
        for _ in 0..20_000 {
            let q: JointVector = std::array::from_fn(|k| {
                state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                let u = (state >> 11) as f64 / (1u64 << 53) as f64;
                arm.limits[k].lower + u * (arm.limits[k].upper - arm.limits[k].lower)
            });
            for t in [None, Some(&tool)] {
                let d = (end_effector(hand_pose(chain, &q), t).translation - shoulder).norm();
                assert!(d <= max_reach(chain, t) + 1e-12, "{d} > {}", max_reach(chain, t));
                if t.is_none() {
                    farthest = farthest.max(d);
                }
            }
        }
        let bound = max_reach(chain, None);
        // Stretched out, the arm comes within a few centimetres of the bound.
        assert!(bound - farthest < 0.1, "bound {bound}, farthest sampled {farthest}");
    }

    #[test]
    fn a_target_two_metres_away_is_out_of_reach_and_a_near_one_is_not() {
        let robot = Robot::embedded();
        let chain = &robot.left.urdf_chain;
        let deadline = Instant::now();
        let far = Se3 { rotation: Mat3::identity(), translation: Vec3::new(2.0, 0.0, 0.0) };
        let r = out_of_reach(chain, &IkProblem::new(&robot.left.limits, far, deadline)).unwrap();
        assert!(r.distance > r.reach && r.reach > 1.0 && r.reach < 1.5, "{r:?}");
        let near = Se3 { rotation: Mat3::identity(), translation: Vec3::new(0.7, 0.4, 0.2) };
        assert_eq!(out_of_reach(chain, &IkProblem::new(&robot.left.limits, near, deadline)), None);
    }
}
