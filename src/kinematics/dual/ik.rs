//! Inverse kinematics of both arms: a target pose per hand (either hand may be free), and
//! optionally a relative pose that holds the right end-effector in the left end-effector's
//! frame (`x_left_right`, see [the module above](super)).
//!
//! - **Two hands, no relative pose.** The arms do not constrain each other, so each hand with a
//!   target is solved by the single-arm solver ([`numeric`]) with its own tool, fixed joints and
//!   seed; a free arm stays at its seed (clamped into its limits, fixed joints at their values).
//!   A solution is one pair; with several wanted, the pairs of the arms' distinct solutions are
//!   taken nearest to the seeds first.
//! - **Relative pose.** Both arms are solved together as one 14-joint problem: damped least
//!   squares in the Levenberg–Marquardt form of the single-arm solver (Sugihara 2011) on the
//!   stacked residual
//!
//!   ```text
//!   e = [ e_rel ; e_hand ]        e_rel  = [p_T − p_R ; log(R_T R_Rᵀ)],  x_base_T = x_base_L · x_left_right
//!                                 e_hand = [p* − p ; log(R* Rᵀ)] of the hand with a target (if any)
//!   J = [ −J_T   J_R ]            J_T: the left arm's Jacobian of the point T rigidly attached
//!       [  J_L    0  ]  (left)         to the left end-effector, J_R the right end-effector's
//!    or [  0     J_R ]  (right)
//!   Δq = Jᵀ (J Jᵀ + Λ)⁻¹ e,  Λ = diag(λ_rel I, λ_hand I),  λ_b = ½ e_bᵀe_b + λ₀,
//!   q ← clamp(q + Δq, lower, upper)
//!   ```
//!
//!   Each block of rows is damped by its own error (Sugihara's λ = E + λ₀ per block), so that
//!   the hand converges to its target however far the relative pose still is. The joint limits
//!   of both arms are hard boxes (the same active set as the single-arm solver); the stall test,
//!   the random restarts inside the limits (a SplitMix64 generator seeded from the problem) and
//!   the jump check (a tracking seed does not flip to another branch where a nearby one exists)
//!   are the single-arm solver's. One refinement of the restarts: until the first solution, an
//!   attempt that met the hand's target but not the relative pose holds that arm where it is
//!   for the next attempt (its joints out of the step), and only the other arm restarts: the
//!   other hand's goal is then a fixed pose, any of whose solutions will do. The rows are 6
//!   (relative pose only), 9 (and a hand's position) or 12 (and a hand's pose). A solution is
//!   one pair.
//!
//! A target together with a relative pose for both hands is over-determined and is refused
//! ([`DualIkError::RelativePoseWithBothTargets`]), never silently resolved.
//!
//! **Collision between the arms** enters through a [`PairFilter`]: a pair it refuses is not a
//! solution, and the search goes on (more distinct solutions per arm, or more restarts). When
//! solutions were found but every one was refused, the status is `NoSolution` with
//! [`DualIkOutcome::rejected`] > 0 and `closest` the first refused pair.
//!
//! Errors are the norm of the position difference \[m\] and the rotation angle \[rad\], as for
//! one arm; the relative pose's errors are measured in the left end-effector's frame (the same
//! numbers as in the base frame: a rotation keeps lengths and angles).

use std::time::Instant;

use super::{ArmKinematics, ArmPair, DUAL_JOINTS, DualJointVector, join, split};
use crate::kinematics::ik::lm::{AttemptEnd, Descent, box_step, damped_step, descend};
use crate::kinematics::ik::numeric::{
    self, JUMP, NEAR_ORIENTATION, NEAR_POSITION, NEARBY_ATTEMPTS, NEARBY_SIGMA, NumericSettings, SplitMix64,
};
use crate::kinematics::ik::{
    DISTINCT_SOLUTION_GAP, IkMode, IkProblem, IkSolution, IkStatus, Tolerance, euclidean_distance,
    pose_errors, provably_unreachable, rotation_error_vector,
};
use crate::kinematics::jacobian::ee_pose_and_jacobian;
use crate::math::{Se3, Vec3};
use crate::model::{JointLimit, JointVector, N_JOINTS, Side};

/// What one arm brings to a both-arm problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmOptions {
    /// Tool centre point in the hand frame, if the end-effector is a tool.
    pub x_hand_tool: Option<Se3>,
    /// Joints held at a given value \[rad\]; the others are free.
    pub fixed: [Option<f64>; N_JOINTS],
    /// Where the search starts \[rad\] (clamped into the limits; fixed joints take their value).
    pub seed: JointVector,
}

impl ArmOptions {
    /// No tool, nothing fixed, the mid-range seed.
    pub fn new(limits: &[JointLimit; N_JOINTS]) -> Self {
        Self { x_hand_tool: None, fixed: [None; N_JOINTS], seed: std::array::from_fn(|k| limits[k].mid()) }
    }
}

/// One both-arm IK problem, validated, every pose in the base frame.
#[derive(Clone, Copy, Debug)]
pub struct DualIkProblem {
    /// Target pose of each end-effector in the base frame; `None`: that hand is free.
    pub target: ArmPair<Option<Se3>>,
    /// The right end-effector's pose in the left end-effector's frame, to be held.
    pub x_left_right: Option<Se3>,
    /// Full pose or position only, for the hand targets (the relative pose is always a full
    /// pose).
    pub mode: IkMode,
    /// Tool, fixed joints and seed of each arm.
    pub arm: ArmPair<ArmOptions>,
    /// Accepted errors, for each hand target and for the relative pose.
    pub tolerance: Tolerance,
    /// The search stops at this instant.
    pub deadline: Instant,
    /// Distinct pairs wanted (at least 1): max-norm gap over the 14 joints ≥
    /// [`DISTINCT_SOLUTION_GAP`].
    pub max_solutions: usize,
    /// Seeds the random restarts.
    pub rng_seed: u64,
}

impl DualIkProblem {
    /// A full-pose problem with the given targets and relative pose, mid-range seeds, no tools,
    /// the default tolerance, one solution and RNG seed 0.
    pub fn new(
        arms: &ArmPair<ArmKinematics<'_>>,
        target: ArmPair<Option<Se3>>,
        x_left_right: Option<Se3>,
        deadline: Instant,
    ) -> Self {
        Self {
            target,
            x_left_right,
            mode: IkMode::Pose,
            arm: ArmPair::new(ArmOptions::new(arms.left.limits), ArmOptions::new(arms.right.limits)),
            tolerance: Tolerance::default(),
            deadline,
            max_solutions: 1,
            rng_seed: 0,
        }
    }
}

/// Why a both-arm problem is refused before any search.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DualIkError {
    /// A relative pose with targets for both hands is over-determined.
    #[error("a relative pose goes with a target for one hand or none, not with targets for both")]
    RelativePoseWithBothTargets,
    /// Neither hand has a target and there is no relative pose.
    #[error("nothing to solve: give a target for at least one hand, or a relative pose")]
    NothingToSolve,
}

/// Decides whether a pair of joint vectors is acceptable (the hook for collision between the
/// arms, and with the world). Any `Fn(&JointVector, &JointVector) -> bool` is one.
pub trait PairFilter {
    /// Whether the pair (left, right) \[rad\] may be a solution.
    fn accept(&self, q_left: &JointVector, q_right: &JointVector) -> bool;
}

impl<F: Fn(&JointVector, &JointVector) -> bool> PairFilter for F {
    fn accept(&self, q_left: &JointVector, q_right: &JointVector) -> bool {
        self(q_left, q_right)
    }
}

/// The filter that accepts every pair.
#[derive(Clone, Copy, Debug, Default)]
pub struct AcceptAll;

impl PairFilter for AcceptAll {
    fn accept(&self, _: &JointVector, _: &JointVector) -> bool {
        true
    }
}

/// A position and an orientation error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseError {
    /// Distance \[m\].
    pub position: f64,
    /// Rotation angle \[rad\].
    pub orientation: f64,
}

impl PoseError {
    /// The errors of `x_reached` against `x_target` (both in the same frame).
    pub fn between(x_target: &Se3, x_reached: &Se3) -> Self {
        let (position, orientation) = pose_errors(x_target, x_reached);
        Self { position, orientation }
    }

    /// Whether both are within `tolerance` (the orientation only when `mode` is a pose).
    pub fn within(&self, tolerance: &Tolerance, mode: IkMode) -> bool {
        self.position <= tolerance.position
            && (mode == IkMode::Position || self.orientation <= tolerance.orientation)
    }
}

/// One pair of joint vectors with the errors of its end-effector poses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DualSolution {
    /// Each arm's joint angles \[rad\], inside its limits.
    pub joints: ArmPair<JointVector>,
    /// Each end-effector's pose in the base frame.
    pub pose: ArmPair<Se3>,
    /// Each hand's error against its target (`None` for a free hand).
    pub target_error: ArmPair<Option<PoseError>>,
    /// The relative pose's error, in the left end-effector's frame (with a relative pose).
    pub relative_error: Option<PoseError>,
    /// Euclidean distance from the seeds over the 14 joints \[rad\].
    pub distance_from_seed: f64,
}

/// The answer to a [`DualIkProblem`].
#[derive(Clone, Debug, PartialEq)]
pub struct DualIkOutcome {
    /// How the search ended. `NoSolution` with `rejected > 0`: solutions were found, the
    /// filter refused every one.
    pub status: IkStatus,
    /// Distinct accepted pairs, nearest to the seeds first.
    pub solutions: Vec<DualSolution>,
    /// Without a solution: the closest pair reached, or the first refused one.
    pub closest: Option<DualSolution>,
    /// Pairs within tolerance that the filter refused.
    pub rejected: u32,
    /// Solver iterations spent (Jacobian evaluations, both arms together).
    pub iterations: u32,
    /// Starts tried.
    pub restarts: u32,
}

/// Solver settings: the single-arm solver's for hands solved apart, and the coupled solver's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DualSettings {
    /// Each hand solved on its own (no relative pose).
    pub single: NumericSettings,
    /// The 14-joint problem (relative pose). `fruitless_attempts`, `unreachable_attempts` and
    /// `max_attempts` mean what they mean for one arm.
    pub coupled: NumericSettings,
}

impl Default for DualSettings {
    /// The single-arm defaults for both (what `examples/dual_ik_bench.rs` measures).
    fn default() -> Self {
        Self { single: NumericSettings::default(), coupled: NumericSettings::default() }
    }
}

/// Solves `problem` with the default settings.
pub fn solve(
    arms: &ArmPair<ArmKinematics<'_>>,
    problem: &DualIkProblem,
    filter: &impl PairFilter,
) -> Result<DualIkOutcome, DualIkError> {
    solve_with(arms, problem, filter, &DualSettings::default())
}

/// Solves `problem` with explicit settings: hands apart without a relative pose, the 14-joint
/// problem with one.
pub fn solve_with(
    arms: &ArmPair<ArmKinematics<'_>>,
    problem: &DualIkProblem,
    filter: &impl PairFilter,
    settings: &DualSettings,
) -> Result<DualIkOutcome, DualIkError> {
    let both = problem.target.left.is_some() && problem.target.right.is_some();
    match problem.x_left_right {
        Some(_) if both => Err(DualIkError::RelativePoseWithBothTargets),
        Some(x_left_right) => Ok(solve_coupled(arms, problem, x_left_right, filter, &settings.coupled)),
        None if problem.target.left.is_none() && problem.target.right.is_none() => {
            Err(DualIkError::NothingToSolve)
        }
        None => Ok(solve_apart(arms, problem, filter, &settings.single)),
    }
}

/// A seed clamped into the box, fixed joints at their values, non-finite values at mid-range.
fn clamped_seed(limits: &[JointLimit; N_JOINTS], opts: &ArmOptions) -> JointVector {
    std::array::from_fn(|k| match opts.fixed[k] {
        Some(v) => v,
        None if opts.seed[k].is_finite() => opts.seed[k].clamp(limits[k].lower, limits[k].upper),
        None => limits[k].mid(),
    })
}

/// Whether a fixed value lies outside its joint's limits (such a problem has no solution).
fn fixed_outside(limits: &[JointLimit; N_JOINTS], opts: &ArmOptions) -> bool {
    (0..N_JOINTS)
        .any(|k| opts.fixed[k].is_some_and(|v| v.is_nan() || v < limits[k].lower || v > limits[k].upper))
}

// ---------------------------------------------------------------------------------------------
// Hands apart.

/// One arm's candidates: distinct solutions (or its seed when free), and the closest attempt.
struct ArmCandidates {
    solutions: Vec<IkSolution>,
    closest: Option<IkSolution>,
    status: IkStatus,
    iterations: u32,
    restarts: u32,
}

fn arm_candidates(
    arm: &ArmKinematics<'_>,
    side: Side,
    problem: &DualIkProblem,
    wanted: usize,
    deadline: Instant,
    settings: &NumericSettings,
) -> ArmCandidates {
    let opts = problem.arm.get(side);
    match problem.target.get(side) {
        Some(x_base_target) => {
            let p = IkProblem {
                x_base_target: *x_base_target,
                x_hand_tool: opts.x_hand_tool,
                mode: problem.mode,
                fixed: opts.fixed,
                seed: opts.seed,
                tolerance: problem.tolerance,
                deadline,
                max_solutions: wanted,
                rng_seed: problem.rng_seed ^ if side == Side::Left { 0 } else { 0x5851_F42D_4C95_7F2D },
            };
            let out = numeric::solve_with(arm.chain, arm.limits, &p, settings);
            ArmCandidates {
                solutions: out.solutions,
                closest: out.closest,
                status: out.status,
                iterations: out.iterations,
                restarts: out.restarts,
            }
        }
        None => {
            let q = clamped_seed(arm.limits, opts);
            let x = crate::kinematics::fk::end_effector(
                crate::kinematics::fk::hand_pose(arm.chain, &q),
                opts.x_hand_tool.as_ref(),
            );
            let s = IkSolution {
                joints: q,
                pose: x,
                position_error: 0.0,
                orientation_error: 0.0,
                distance_from_seed: euclidean_distance(&q, &opts.seed),
            };
            if fixed_outside(arm.limits, opts) {
                ArmCandidates {
                    solutions: Vec::new(),
                    closest: Some(s),
                    status: IkStatus::NoSolution,
                    iterations: 0,
                    restarts: 0,
                }
            } else {
                ArmCandidates {
                    solutions: vec![s],
                    closest: None,
                    status: IkStatus::Solved,
                    iterations: 0,
                    restarts: 0,
                }
            }
        }
    }
}

fn pair_of(problem: &DualIkProblem, l: &IkSolution, r: &IkSolution) -> DualSolution {
    let err = |side: Side, s: &IkSolution| {
        problem
            .target
            .get(side)
            .map(|_| PoseError { position: s.position_error, orientation: s.orientation_error })
    };
    DualSolution {
        joints: ArmPair::new(l.joints, r.joints),
        pose: ArmPair::new(l.pose, r.pose),
        target_error: ArmPair::new(err(Side::Left, l), err(Side::Right, r)),
        relative_error: None,
        distance_from_seed: (l.distance_from_seed.powi(2) + r.distance_from_seed.powi(2)).sqrt(),
    }
}

fn solve_apart(
    arms: &ArmPair<ArmKinematics<'_>>,
    problem: &DualIkProblem,
    filter: &impl PairFilter,
    settings: &NumericSettings,
) -> DualIkOutcome {
    let wanted = problem.max_solutions.max(1);
    let mut per_arm = wanted;
    let mut iterations = 0;
    let mut restarts = 0;
    loop {
        // With two targets the left arm may take half of the time left, so that a hard (or
        // unreachable) left target does not leave the right arm without any.
        let now = Instant::now();
        let left_deadline = match problem.target.right {
            Some(_) => now + problem.deadline.saturating_duration_since(now) / 2,
            None => problem.deadline,
        };
        let l = arm_candidates(&arms.left, Side::Left, problem, per_arm, left_deadline, settings);
        let r = arm_candidates(&arms.right, Side::Right, problem, per_arm, problem.deadline, settings);
        iterations += l.iterations + r.iterations;
        restarts += l.restarts + r.restarts;
        let mut pairs: Vec<DualSolution> =
            l.solutions.iter().flat_map(|a| r.solutions.iter().map(|b| pair_of(problem, a, b))).collect();
        pairs.sort_by(|a, b| a.distance_from_seed.total_cmp(&b.distance_from_seed));
        let total = pairs.len();
        let first_refused = pairs.iter().find(|p| !filter.accept(&p.joints.left, &p.joints.right)).copied();
        pairs.retain(|p| filter.accept(&p.joints.left, &p.joints.right));
        let rejected = (total - pairs.len()) as u32;
        pairs.truncate(wanted);
        // Refused pairs, too few accepted, and an arm that may have more to give: ask each arm
        // for more distinct solutions once.
        let more = problem.target.left.is_some() || problem.target.right.is_some();
        if pairs.len() < wanted
            && rejected > 0
            && more
            && per_arm < 8 * wanted
            && Instant::now() < problem.deadline
        {
            per_arm = 8 * wanted;
            continue;
        }
        let status = if !pairs.is_empty() {
            IkStatus::Solved
        } else if l.status == IkStatus::Timeout || r.status == IkStatus::Timeout {
            IkStatus::Timeout
        } else {
            IkStatus::NoSolution
        };
        let closest = if !pairs.is_empty() {
            None
        } else if let Some(p) = first_refused {
            Some(p)
        } else {
            let best = |c: &ArmCandidates| c.solutions.first().copied().or(c.closest);
            match (best(&l), best(&r)) {
                (Some(a), Some(b)) => Some(pair_of(problem, &a, &b)),
                _ => None,
            }
        };
        return DualIkOutcome { status, solutions: pairs, closest, rejected, iterations, restarts };
    }
}

// ---------------------------------------------------------------------------------------------
// The 14-joint problem.

/// Rows of the stacked residual: the relative pose (6), then the hand target's (0, 3 or 6).
const ROWS: usize = 12;

// The jump check's constants are the single-arm solver's (max-norms over the 14 joints here).

/// The fixed part of one coupled problem.
struct Coupled<'a> {
    arms: &'a ArmPair<ArmKinematics<'a>>,
    tool: ArmPair<Option<Se3>>,
    x_left_right: Se3,
    /// The hand with a target, and the target (its end-effector in the base frame).
    hand: Option<(Side, Se3)>,
    mode: IkMode,
    /// Rows in use: 6, 9 or 12.
    rows: usize,
    lower: DualJointVector,
    upper: DualJointVector,
    tolerance: Tolerance,
    settings: NumericSettings,
}

/// The state at one iterate.
#[derive(Clone, Copy)]
struct Iterate {
    q: DualJointVector,
    /// End-effector poses in the base frame.
    x: ArmPair<Se3>,
    /// Jacobian columns of the stacked residual (first `rows` entries used).
    cols: [[f64; ROWS]; DUAL_JOINTS],
    e: [f64; ROWS],
    energy: f64,
    /// The relative pose's part of `energy`.
    energy_rel: f64,
    /// Relative pose error: position \[m\], angle \[rad\].
    rel: (f64, f64),
    /// Hand target error (0 without one).
    hand: (f64, f64),
}

impl Descent<DUAL_JOINTS> for Coupled<'_> {
    type Iterate = Iterate;

    #[inline(always)]
    fn joints(it: &Iterate) -> &DualJointVector {
        &it.q
    }

    #[inline(always)]
    fn energy(it: &Iterate) -> f64 {
        it.energy
    }

    #[inline(always)]
    fn bounds(&self) -> (&DualJointVector, &DualJointVector) {
        (&self.lower, &self.upper)
    }

    #[inline(always)]
    fn settings(&self) -> &NumericSettings {
        &self.settings
    }

    #[inline(always)]
    fn evaluate(&self, q: DualJointVector) -> Iterate {
        let qs = split(&q);
        let (xl, jl) = ee_pose_and_jacobian(self.arms.left.chain, &qs.left, self.tool.left.as_ref());
        let (xr, jr) = ee_pose_and_jacobian(self.arms.right.chain, &qs.right, self.tool.right.as_ref());
        // T: where the right end-effector should be, rigidly attached to the left one.
        let xt = xl * self.x_left_right;
        let d = xt.translation - xl.translation;
        let dp = xt.translation - xr.translation;
        let w = rotation_error_vector(&xt.rotation, &xr.rotation);
        let mut e = [0.0; ROWS];
        e[..6].copy_from_slice(&[dp.x, dp.y, dp.z, w.x, w.y, w.z]);
        let mut cols = [[0.0; ROWS]; DUAL_JOINTS];
        let jl_cols: &[[f64; 6]; N_JOINTS] = &jl.data.0;
        let jr_cols: &[[f64; 6]; N_JOINTS] = &jr.data.0;
        for k in 0..N_JOINTS {
            let c = &jl_cols[k];
            let om = Vec3::new(c[3], c[4], c[5]);
            let vt = Vec3::new(c[0], c[1], c[2]) + om.cross(&d);
            cols[k][..6].copy_from_slice(&[-vt.x, -vt.y, -vt.z, -c[3], -c[4], -c[5]]);
            cols[N_JOINTS + k][..6].copy_from_slice(&jr_cols[k]);
        }
        let rel_p2 = dp.norm_squared();
        let rel_o2 = w.norm_squared();
        let energy_rel = 0.5 * (rel_p2 + rel_o2);
        let mut energy = energy_rel;
        let mut hand = (0.0, 0.0);
        if let Some((side, target)) = &self.hand {
            let (x, jc, off) = match side {
                Side::Left => (&xl, jl_cols, 0),
                Side::Right => (&xr, jr_cols, N_JOINTS),
            };
            let hp = target.translation - x.translation;
            let hw = rotation_error_vector(&target.rotation, &x.rotation);
            e[6..].copy_from_slice(&[hp.x, hp.y, hp.z, hw.x, hw.y, hw.z]);
            for k in 0..N_JOINTS {
                cols[off + k][6..].copy_from_slice(&jc[k]);
            }
            let (p2, o2) = (hp.norm_squared(), hw.norm_squared());
            energy += match self.mode {
                IkMode::Pose => 0.5 * (p2 + o2),
                IkMode::Position => 0.5 * p2,
            };
            hand = (p2.sqrt(), o2.sqrt());
        }
        Iterate {
            q,
            x: ArmPair::new(xl, xr),
            cols,
            e,
            energy,
            energy_rel,
            rel: (rel_p2.sqrt(), rel_o2.sqrt()),
            hand,
        }
    }

    #[inline(always)]
    fn converged(&self, it: &Iterate) -> bool {
        let t = &self.tolerance;
        it.rel.0 <= t.position && it.rel.1 <= t.orientation && self.hand_converged(it)
    }

    /// The box-constrained step ([`box_step`], the single-arm solver's active set, over 14
    /// joints).
    #[inline(always)]
    fn step(&self, it: &Iterate, free: &[bool; DUAL_JOINTS]) -> Option<DualJointVector> {
        // Each block of rows is damped by its own error: the hand with a target converges to it
        // whatever the relative pose's error (and the other way round).
        let b = self.settings.damping_bias;
        let (rel, hand) = (it.energy_rel + b, it.energy - it.energy_rel + b);
        let lambda: [f64; ROWS] = std::array::from_fn(|i| if i < 6 { rel } else { hand });
        box_step(&it.q, &self.lower, &self.upper, free, |free| match self.rows {
            6 => damped_step::<6, DUAL_JOINTS, ROWS>(&it.cols, &it.e, free, &[rel; 6]),
            9 => damped_step::<9, DUAL_JOINTS, ROWS>(&it.cols, &it.e, free, &first(&lambda)),
            _ => damped_step::<12, DUAL_JOINTS, ROWS>(&it.cols, &it.e, free, &lambda),
        })
    }
}

impl Coupled<'_> {
    /// Whether the hand with a target (if any) is within tolerance of it.
    #[inline(always)]
    fn hand_converged(&self, it: &Iterate) -> bool {
        let t = &self.tolerance;
        self.hand.is_none()
            || (it.hand.0 <= t.position && (self.mode == IkMode::Position || it.hand.1 <= t.orientation))
    }

    fn solution_of(&self, it: &Iterate, seed: &DualJointVector) -> DualSolution {
        let xt = it.x.left * self.x_left_right;
        let mut target_error = ArmPair::new(None, None);
        if let Some((side, target)) = &self.hand {
            *target_error.get_mut(*side) = Some(PoseError::between(target, it.x.get(*side)));
        }
        let d: f64 = (0..DUAL_JOINTS).map(|k| (it.q[k] - seed[k]).powi(2)).sum::<f64>().sqrt();
        DualSolution {
            joints: split(&it.q),
            pose: it.x,
            target_error,
            relative_error: Some(PoseError::between(&xt, &it.x.right)),
            distance_from_seed: d,
        }
    }
}

/// The first `M` entries of `v`.
#[inline(always)]
fn first<const M: usize>(v: &[f64; ROWS]) -> [f64; M] {
    std::array::from_fn(|i| v[i])
}

fn solve_coupled(
    arms: &ArmPair<ArmKinematics<'_>>,
    problem: &DualIkProblem,
    x_left_right: Se3,
    filter: &impl PairFilter,
    settings: &NumericSettings,
) -> DualIkOutcome {
    let hand = match (problem.target.left, problem.target.right) {
        (Some(t), None) => Some((Side::Left, t)),
        (None, Some(t)) => Some((Side::Right, t)),
        _ => None,
    };
    let rows = match (hand, problem.mode) {
        (None, _) => 6,
        (Some(_), IkMode::Position) => 9,
        (Some(_), IkMode::Pose) => 12,
    };
    let mut free = [true; DUAL_JOINTS];
    let mut lower = [0.0; DUAL_JOINTS];
    let mut upper = [0.0; DUAL_JOINTS];
    for (side, off) in [(Side::Left, 0), (Side::Right, N_JOINTS)] {
        let limits = arms.get(side).limits;
        let opts = problem.arm.get(side);
        for k in 0..N_JOINTS {
            match opts.fixed[k] {
                Some(v) => {
                    free[off + k] = false;
                    lower[off + k] = v;
                    upper[off + k] = v;
                }
                None => {
                    lower[off + k] = limits[k].lower;
                    upper[off + k] = limits[k].upper;
                }
            }
        }
    }
    let lm = Coupled {
        arms,
        tool: ArmPair::new(problem.arm.left.x_hand_tool, problem.arm.right.x_hand_tool),
        x_left_right,
        hand,
        mode: problem.mode,
        rows,
        lower,
        upper,
        tolerance: problem.tolerance,
        settings: *settings,
    };
    let seed = join(
        &clamped_seed(arms.left.limits, &problem.arm.left),
        &clamped_seed(arms.right.limits, &problem.arm.right),
    );
    if fixed_outside(arms.left.limits, &problem.arm.left)
        || fixed_outside(arms.right.limits, &problem.arm.right)
    {
        let it = lm.evaluate(seed);
        return DualIkOutcome {
            status: IkStatus::NoSolution,
            solutions: Vec::new(),
            closest: Some(lm.solution_of(&it, &seed)),
            rejected: 0,
            iterations: 0,
            restarts: 0,
        };
    }
    // Provably out of reach: the hand target beyond its arm's reach, or the two end-effectors
    // held farther apart than both reaches and the shoulders' distance allow.
    let unreachable = match hand {
        Some((side, t)) => {
            let arm = arms.get(side);
            provably_unreachable(arm.chain, problem.arm.get(side).x_hand_tool.as_ref(), &t.translation)
        }
        None => false,
    } || {
        let reach = |side: Side| {
            crate::kinematics::ik::reach_bound(
                arms.get(side).chain,
                problem.arm.get(side).x_hand_tool.as_ref(),
            )
        };
        let shoulders = (arms.left.chain.x_parent_joint[0].translation
            - arms.right.chain.x_parent_joint[0].translation)
            .norm();
        x_left_right.translation.norm() > reach(Side::Left) + reach(Side::Right) + shoulders + 1e-3
    };

    let wanted = problem.max_solutions.max(1);
    let mut iterations = 0u32;
    // The decoupled start: with a target for one hand, the first attempt starts from that arm
    // solved alone and the other arm solved alone for the pose the relative pose gives it.
    let decoupled = match hand {
        Some((side, target)) if !unreachable => {
            decoupled_start(arms, problem, side, &target, &x_left_right, settings, &mut iterations)
        }
        _ => None,
    };
    let mut rng = SplitMix64::new(problem.rng_seed ^ 0xBB67_AE85_84CA_A73B);
    let mut found: Vec<DualSolution> = Vec::new();
    let mut best: Option<Iterate> = None;
    let mut first_refused: Option<DualSolution> = None;
    let mut rejected = 0u32;
    let mut attempts = 0u32;
    let mut fruitless = 0u32;
    let mut timed_out = false;
    let near_seed = wanted == 1 && {
        let it = lm.evaluate(seed);
        it.rel.0 <= NEAR_POSITION
            && it.rel.1 <= NEAR_ORIENTATION
            && it.hand.0 <= NEAR_POSITION
            && (lm.mode == IkMode::Position || it.hand.1 <= NEAR_ORIENTATION)
    };
    let mut start = decoupled.unwrap_or(seed);
    let mut nearby = 0u32;
    let mut frozen: Option<Side> = None;
    loop {
        attempts += 1;
        let mut it = lm.evaluate(start);
        iterations += 1;
        let mut moving = free;
        if let Some(side) = frozen {
            let off = if side == Side::Left { 0 } else { N_JOINTS };
            moving[off..off + N_JOINTS].fill(false);
        }
        let end = descend(&lm, &mut it, &mut iterations, problem.deadline, nearby > 0, &moving);
        if best.as_ref().is_none_or(|b| it.energy < b.energy) {
            best = Some(it);
        }
        let mut new = false;
        if end == AttemptEnd::Converged
            && found.iter().all(|s| gap(&s.joints, &it.q) >= DISTINCT_SOLUTION_GAP)
        {
            let qs = split(&it.q);
            if filter.accept(&qs.left, &qs.right) {
                found.push(lm.solution_of(&it, &seed));
                new = true;
            } else {
                rejected += 1;
                first_refused.get_or_insert_with(|| lm.solution_of(&it, &seed));
            }
        }
        let jumped = near_seed
            && nearby < NEARBY_ATTEMPTS
            && found.iter().all(|s| max_norm(&s.joints.joined(), &seed) > JUMP);
        if found.len() >= wanted && !jumped {
            break;
        }
        if end == AttemptEnd::Deadline || Instant::now() >= problem.deadline {
            timed_out = true;
            break;
        }
        if (unreachable && attempts >= settings.unreachable_attempts) || attempts >= settings.max_attempts {
            break;
        }
        if !found.is_empty() || rejected > 0 {
            fruitless = if new { 0 } else { fruitless + 1 };
            if fruitless >= settings.fruitless_attempts + 16 * wanted as u32 {
                break;
            }
        }
        if jumped && !found.is_empty() {
            let sigma = NEARBY_SIGMA * nearby as f64;
            nearby += 1;
            frozen = None;
            for k in 0..DUAL_JOINTS {
                let u = 2.0 * rng.next_f64() - 1.0;
                start[k] = (seed[k] + sigma * u).clamp(lower[k], upper[k]);
            }
            continue;
        }
        // Until the first solution: when the hand with a target reached it and only the
        // relative pose failed, that arm is held where it is for the next attempt (its joints out
        // of the step: the other hand's goal is then a fixed pose, any of whose solutions will
        // do) and only the other arm restarts.
        frozen = match lm.hand {
            Some((side, _)) if found.is_empty() && lm.hand_converged(&it) => Some(side),
            _ => None,
        };
        for k in 0..DUAL_JOINTS {
            let side = if k < N_JOINTS { Side::Left } else { Side::Right };
            start[k] = if frozen == Some(side) {
                it.q[k]
            } else if free[k] {
                lower[k] + (upper[k] - lower[k]) * rng.next_f64()
            } else {
                lower[k]
            };
        }
    }
    found.sort_by(|a, b| a.distance_from_seed.total_cmp(&b.distance_from_seed));
    found.truncate(wanted);
    let status = if !found.is_empty() {
        IkStatus::Solved
    } else if timed_out && !unreachable && rejected == 0 {
        IkStatus::Timeout
    } else {
        IkStatus::NoSolution
    };
    let closest = if !found.is_empty() {
        None
    } else {
        first_refused.or_else(|| best.as_ref().map(|b| lm.solution_of(b, &seed)))
    };
    DualIkOutcome { status, solutions: found, closest, rejected, iterations, restarts: attempts }
}

/// Attempts each arm's single-arm solve of the decoupled start may take.
const DECOUPLED_ATTEMPTS: u32 = 32;

/// The decoupled start of a relative-pose problem with a target for the hand `side`: that arm
/// solved alone for its target, then the other arm solved alone for the end-effector pose the
/// relative pose then asks of it (`x_base_right = x_base_left · x_left_right`, or
/// `x_base_left = x_base_right · x_left_right⁻¹`), each by the single-arm solver from its own
/// seed with at most [`DECOUPLED_ATTEMPTS`] attempts. With a full-pose target this is the
/// whole problem: the other hand's pose does not depend on which solution the first arm took,
/// so the pair meets the relative pose up to the two arms' residuals, and the 14-joint descent
/// that starts from it only polishes. `None` when either arm finds no solution (the coupled
/// search then starts from the seeds).
fn decoupled_start(
    arms: &ArmPair<ArmKinematics<'_>>,
    problem: &DualIkProblem,
    side: Side,
    x_base_target: &Se3,
    x_left_right: &Se3,
    settings: &NumericSettings,
    iterations: &mut u32,
) -> Option<DualJointVector> {
    let mut settings = *settings;
    settings.max_attempts = DECOUPLED_ATTEMPTS;
    let mut one = |side: Side, x_base_target: Se3, mode: IkMode| {
        let opts = problem.arm.get(side);
        let p = IkProblem {
            x_base_target,
            x_hand_tool: opts.x_hand_tool,
            mode,
            fixed: opts.fixed,
            seed: opts.seed,
            tolerance: problem.tolerance,
            deadline: problem.deadline,
            max_solutions: 1,
            rng_seed: problem.rng_seed ^ if side == Side::Left { 0 } else { 0x5851_F42D_4C95_7F2D },
        };
        let arm = arms.get(side);
        let out = numeric::solve_with(arm.chain, arm.limits, &p, &settings);
        *iterations += out.iterations;
        out.solutions.first().map(|s| (s.joints, s.pose))
    };
    let (q_first, x_base_first) = one(side, *x_base_target, problem.mode)?;
    let other = match side {
        Side::Left => Side::Right,
        Side::Right => Side::Left,
    };
    let x_base_other = match side {
        Side::Left => x_base_first * *x_left_right,
        Side::Right => x_base_first * x_left_right.inverse(),
    };
    let (q_other, _) = one(other, x_base_other, IkMode::Pose)?;
    Some(match side {
        Side::Left => join(&q_first, &q_other),
        Side::Right => join(&q_other, &q_first),
    })
}

/// Largest absolute joint difference over both arms \[rad\].
fn gap(a: &ArmPair<JointVector>, q: &DualJointVector) -> f64 {
    max_norm(&a.joined(), q)
}

fn max_norm(a: &DualJointVector, b: &DualJointVector) -> f64 {
    (0..DUAL_JOINTS).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max)
}
