//! Numeric inverse kinematics: damped least squares in the Levenberg–Marquardt form of
//! Sugihara (2011, "Solvability-unconcerned inverse kinematics by the Levenberg–Marquardt
//! method", IEEE T-RO 27(5)), with the joint limits as hard box constraints and deterministic
//! random restarts.
//!
//! One iteration at joint angles `q`, with the end-effector error `e = [p* − p; log(R* Rᵀ)]`
//! (base-frame axes; position rows only in [`IkMode::Position`]) and the Jacobian `J` of the
//! free joints (the columns of fixed joints are zero, so they never move):
//!
//! ```text
//! E  = ½ eᵀe,   λ = E + λ₀
//! Δq = Jᵀ (J Jᵀ + λ I)⁻¹ e            (= (JᵀJ + λI)⁻¹ Jᵀ e, a 6×6 or 3×3 Cholesky solve)
//! q ← clamp(q + Δq, lower, upper)
//! ```
//!
//! The error-dependent damping makes the step a Gauss–Newton step near a solution (quadratic
//! convergence) and a short gradient step far from one. Clamping projects every iterate into the
//! box of joint limits, so no iterate, and no answer, is ever outside them. An attempt that has
//! not converged after a few iterations, or that stalls, is abandoned and the search restarts
//! from joint angles drawn uniformly inside the limits by a SplitMix64 generator seeded from the
//! problem, so the same problem gives the same answer.
//!
//! The jump check: when one solution is wanted, the seed's pose is near the target (within
//! 0.25 m and 1 rad) and the solution found is more than 0.5 rad (max-norm) from the seed, up to
//! six more attempts start at the seed and at growing perturbations of it (±0.05 rad, ±0.1 rad,
//! …) with steps of at most 0.1 rad, and the nearest solution wins; tracking a moving target
//! thus does not flip to another branch where a nearby one exists.
//!
//! The step itself is `super::lm`'s (shared with the both-arm solver). The inner loop works
//! on fixed-size arrays and never allocates.

use std::time::Instant;

use super::lm::{AttemptEnd, Descent, box_step, damped_step, descend};
use super::{
    DISTINCT_SOLUTION_GAP, IkMode, IkOutcome, IkProblem, IkSolution, IkStatus, euclidean_distance,
    max_norm_distance, pose_errors, provably_unreachable, rotation_error_vector,
};
use crate::kinematics::jacobian::{Jacobian, ee_pose_and_jacobian};
use crate::math::Se3;
use crate::model::{Chain, JointLimit, JointVector, N_JOINTS};

pub use super::lm::NumericSettings;

/// SplitMix64 (Steele, Lea & Flood 2014): a tiny, fast, well-mixed deterministic generator.
#[derive(Clone, Copy, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform draw in \[0, 1).
    #[inline]
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// A solution farther than this from the seed (max-norm, rad) is a jump.
pub(crate) const JUMP: f64 = 0.5;
/// The seed's pose is near the target when within this distance \[m\] ...
pub(crate) const NEAR_POSITION: f64 = 0.25;
/// ... and this rotation angle \[rad\]; only then is a jump checked for.
pub(crate) const NEAR_ORIENTATION: f64 = 1.0;
/// Attempts spent looking for a solution nearer than `JUMP`.
pub(crate) const NEARBY_ATTEMPTS: u32 = 6;
/// Perturbation step \[rad\] of the nearby attempts (the n-th is uniform in ±n·σ).
pub(crate) const NEARBY_SIGMA: f64 = 0.05;

/// The fixed part of one problem, shared by every attempt.
struct Lm<'a> {
    chain: &'a Chain,
    tool: Option<Se3>,
    target: Se3,
    mode: IkMode,
    free: [bool; N_JOINTS],
    lower: JointVector,
    upper: JointVector,
    tol_p: f64,
    tol_o: f64,
    settings: NumericSettings,
}

/// The state at one iterate.
#[derive(Clone, Copy)]
struct Iterate {
    q: JointVector,
    x: Se3,
    j: Jacobian,
    e: [f64; 6],
    /// `½ eᵀe` over the rows of the mode.
    energy: f64,
    ep: f64,
    eo: f64,
}

impl Descent<N_JOINTS> for Lm<'_> {
    type Iterate = Iterate;

    #[inline(always)]
    fn joints(it: &Iterate) -> &JointVector {
        &it.q
    }

    #[inline(always)]
    fn energy(it: &Iterate) -> f64 {
        it.energy
    }

    #[inline(always)]
    fn bounds(&self) -> (&JointVector, &JointVector) {
        (&self.lower, &self.upper)
    }

    #[inline(always)]
    fn settings(&self) -> &NumericSettings {
        &self.settings
    }

    #[inline(always)]
    fn evaluate(&self, q: JointVector) -> Iterate {
        let (x, j) = ee_pose_and_jacobian(self.chain, &q, self.tool.as_ref());
        let dp = self.target.translation - x.translation;
        let w = rotation_error_vector(&self.target.rotation, &x.rotation);
        let e = [dp.x, dp.y, dp.z, w.x, w.y, w.z];
        let ep2 = dp.norm_squared();
        let eo2 = w.norm_squared();
        let energy = match self.mode {
            IkMode::Pose => 0.5 * (ep2 + eo2),
            IkMode::Position => 0.5 * ep2,
        };
        Iterate { q, x, j, e, energy, ep: ep2.sqrt(), eo: eo2.sqrt() }
    }

    #[inline(always)]
    fn converged(&self, it: &Iterate) -> bool {
        it.ep <= self.tol_p && (self.mode == IkMode::Position || it.eo <= self.tol_o)
    }

    /// The box-constrained step (see [`box_step`]) with `λ = E + λ₀` on every row.
    #[inline(always)]
    fn step(&self, it: &Iterate, free: &[bool; N_JOINTS]) -> Option<JointVector> {
        let lambda = it.energy + self.settings.damping_bias;
        let cols: &[[f64; 6]; N_JOINTS] = &it.j.data.0;
        box_step(&it.q, &self.lower, &self.upper, free, |free| match self.mode {
            IkMode::Pose => damped_step::<6, N_JOINTS, 6>(cols, &it.e, free, &[lambda; 6]),
            IkMode::Position => damped_step::<3, N_JOINTS, 6>(cols, &it.e, free, &[lambda; 3]),
        })
    }
}

/// Solves `problem` for the arm with `chain` and `limits` using the default settings.
pub fn solve(chain: &Chain, limits: &[JointLimit; N_JOINTS], problem: &IkProblem) -> IkOutcome {
    solve_with(chain, limits, problem, &NumericSettings::default())
}

/// Solves `problem` with explicit solver settings.
///
/// The first attempt starts at the seed (clamped into the limits, fixed joints at their
/// values), the next ones at random joint angles. The search ends when `max_solutions` distinct
/// solutions are found, at the deadline, when enough consecutive attempts bring nothing new, or
/// (provably unreachable target) after a few attempts for the closest pose.
pub fn solve_with(
    chain: &Chain,
    limits: &[JointLimit; N_JOINTS],
    problem: &IkProblem,
    settings: &NumericSettings,
) -> IkOutcome {
    solve_filtered(chain, limits, problem, settings, |_| true).outcome
}

/// The answer of [`solve_filtered`]: the outcome over the accepted solutions, and what the
/// filter turned down.
#[derive(Clone, Debug, PartialEq)]
pub struct FilteredOutcome {
    /// Status, solutions and closest pose, counting only accepted solutions.
    pub outcome: IkOutcome,
    /// Converged solutions the filter rejected.
    pub rejected: u32,
    /// The first rejected solution (the nearest to the seed of those seen first).
    pub first_rejected: Option<IkSolution>,
}

/// Solves `problem`, keeping only the solutions that `accept` takes (a collision check, say).
///
/// A converged solution that `accept` rejects does not count: the search restarts, as after an
/// attempt that did not converge. When no solution has been accepted after
/// `settings.fruitless_attempts` rejections, the search ends (`NoSolution`, with the first
/// rejected solution reported), so a target whose every solution is rejected costs a bounded
/// number of attempts rather than the whole budget.
pub fn solve_filtered(
    chain: &Chain,
    limits: &[JointLimit; N_JOINTS],
    problem: &IkProblem,
    settings: &NumericSettings,
    mut accept: impl FnMut(&IkSolution) -> bool,
) -> FilteredOutcome {
    let mut lower = [0.0; N_JOINTS];
    let mut upper = [0.0; N_JOINTS];
    let mut free = [true; N_JOINTS];
    let mut fixed_outside = false;
    for k in 0..N_JOINTS {
        match problem.fixed[k] {
            Some(v) => {
                free[k] = false;
                lower[k] = v;
                upper[k] = v;
                fixed_outside |= v.is_nan() || v < limits[k].lower || v > limits[k].upper;
            }
            None => {
                lower[k] = limits[k].lower;
                upper[k] = limits[k].upper;
            }
        }
    }
    let lm = Lm {
        chain,
        tool: problem.x_hand_tool,
        target: problem.x_base_target,
        mode: problem.mode,
        free,
        lower,
        upper,
        tol_p: problem.tolerance.position,
        tol_o: problem.tolerance.orientation,
        settings: *settings,
    };
    let mut seed = problem.seed;
    for k in 0..N_JOINTS {
        seed[k] =
            if seed[k].is_finite() { seed[k].clamp(lower[k], upper[k]) } else { 0.5 * (lower[k] + upper[k]) };
    }
    let solution_of = |it: &Iterate| {
        let (position_error, orientation_error) = pose_errors(&lm.target, &it.x);
        IkSolution {
            joints: it.q,
            pose: it.x,
            position_error,
            orientation_error,
            distance_from_seed: euclidean_distance(&it.q, &seed),
        }
    };
    if fixed_outside {
        let it = lm.evaluate(seed);
        let outcome = IkOutcome {
            status: IkStatus::NoSolution,
            solutions: Vec::new(),
            closest: Some(solution_of(&it)),
            iterations: 0,
            restarts: 0,
        };
        return FilteredOutcome { outcome, rejected: 0, first_rejected: None };
    }
    let mut rejected = 0u32;
    let mut first_rejected: Option<IkSolution> = None;

    let unreachable =
        provably_unreachable(chain, problem.x_hand_tool.as_ref(), &problem.x_base_target.translation);
    let wanted = problem.max_solutions.max(1);
    let mut rng = SplitMix64::new(problem.rng_seed ^ 0x6A09_E667_F3BC_C908);
    let mut found: Vec<IkSolution> = Vec::new();
    let mut best: Option<Iterate> = None;
    let mut iterations = 0u32;
    let mut attempts = 0u32;
    let mut fruitless = 0u32;
    let mut timed_out = false;
    let mut start = seed;
    // The jump check (one solution wanted, the seed's pose near the target): while the nearest
    // solution found is more than `JUMP` from the seed, up to `NEARBY_ATTEMPTS` more attempts
    // start at the seed and at small perturbations of it, with short steps and no stall test.
    let mut near_seed = false;
    let mut nearby = 0u32;
    loop {
        attempts += 1;
        let mut it = lm.evaluate(start);
        iterations += 1;
        if attempts == 1 {
            near_seed = wanted == 1
                && it.ep <= NEAR_POSITION
                && (lm.mode == IkMode::Position || it.eo <= NEAR_ORIENTATION);
        }
        let anchor = if nearby > 0 { Some(&seed) } else { None };
        let end = descend(&lm, &mut it, &mut iterations, problem.deadline, anchor.is_some(), &lm.free);
        if best.as_ref().is_none_or(|b| it.energy < b.energy) {
            best = Some(it);
        }
        let mut new = false;
        if end == AttemptEnd::Converged
            && found.iter().all(|s| max_norm_distance(&s.joints, &it.q) >= DISTINCT_SOLUTION_GAP)
        {
            let solution = solution_of(&it);
            if accept(&solution) {
                found.push(solution);
                new = true;
            } else {
                rejected += 1;
                first_rejected.get_or_insert(solution);
            }
        }
        if found.is_empty() && rejected >= settings.fruitless_attempts {
            break;
        }
        let jumped = near_seed
            && nearby < NEARBY_ATTEMPTS
            && found.iter().all(|s| max_norm_distance(&s.joints, &seed) > JUMP);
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
        if !found.is_empty() {
            fruitless = if new { 0 } else { fruitless + 1 };
            if fruitless >= settings.fruitless_attempts + 16 * wanted as u32 {
                break;
            }
        }
        if jumped && !found.is_empty() {
            // Attempt 1 of the check restarts at the seed itself, the next ones at seed ± σ with
            // σ growing from 0.05 rad.
            let sigma = NEARBY_SIGMA * nearby as f64;
            nearby += 1;
            for k in 0..N_JOINTS {
                let u = 2.0 * rng.next_f64() - 1.0;
                start[k] = (seed[k] + sigma * u).clamp(lower[k], upper[k]);
            }
            continue;
        }
        for k in 0..N_JOINTS {
            start[k] = if free[k] { lower[k] + (upper[k] - lower[k]) * rng.next_f64() } else { lower[k] };
        }
    }
    found.sort_by(|a, b| a.distance_from_seed.total_cmp(&b.distance_from_seed));
    found.truncate(wanted);
    let status = if !found.is_empty() {
        IkStatus::Solved
    } else if timed_out && !unreachable {
        IkStatus::Timeout
    } else {
        IkStatus::NoSolution
    };
    let closest = if found.is_empty() { best.as_ref().map(solution_of) } else { None };
    let outcome = IkOutcome { status, solutions: found, closest, iterations, restarts: attempts };
    FilteredOutcome { outcome, rejected, first_rejected }
}
