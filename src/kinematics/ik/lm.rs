//! The Levenberg–Marquardt iteration (Sugihara 2011, "Solvability-unconcerned inverse kinematics
//! by the Levenberg–Marquardt method", IEEE T-RO 27(5)) shared by the single-arm solver
//! ([`super::numeric`], 7 joints, 3 or 6 rows) and the both-arm one
//! ([`crate::kinematics::dual::ik`], 14 joints, 6, 9 or 12 rows): the damped least-squares step
//!
//! ```text
//! Δq = Jrᵀ (Jr Jrᵀ + Λ)⁻¹ e          Jr: the columns of the free joints, Λ = diag(λᵢ)
//! ```
//!
//! and its box-constrained form ([`box_step`]): joints at a limit whose step points out of the
//! box are taken out of the problem (an active set) and the step is recomputed without them;
//! and one attempt of the search ([`descend`]): steps clamped into the box until convergence, a
//! stall, the iteration cap or the deadline.
//!
//! Everything is fixed-size (`N` joints, `M` rows in use out of `R` stored) and never allocates:
//! `Jr Jrᵀ = Σₖ cₖ cₖᵀ` over the free columns `cₖ`, so every loop has a constant trip count and
//! unrolls; the Cholesky factor overwrites the lower triangle, and `Δqₖ = cₖ · y` with
//! `y = (Jr Jrᵀ + Λ)⁻¹ e`.

use std::time::Instant;

/// Tuning of the search (the single-arm solver's, [`super::numeric`], and the both-arm one's).
/// The defaults are what the benchmark (`examples/ik_bench.rs`) was tuned with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NumericSettings {
    /// `λ₀`, the constant part of the damping (m², rad²).
    pub damping_bias: f64,
    /// Iterations an attempt may take before it is abandoned.
    pub max_iterations_per_attempt: u32,
    /// An attempt is abandoned when `E` has not fallen below this fraction of its value
    /// `stall_window` iterations earlier.
    pub stall_ratio: f64,
    /// See `stall_ratio`.
    pub stall_window: u32,
    /// Once a solution is found and more are wanted, the search ends after this many
    /// consecutive attempts that bring nothing new, plus `16 × max_solutions`.
    pub fruitless_attempts: u32,
    /// Attempts made for the closest pose when the target is provably out of reach.
    pub unreachable_attempts: u32,
    /// At most this many attempts in all (1: a local polish from the seed, no restarts).
    pub max_attempts: u32,
}

impl Default for NumericSettings {
    fn default() -> Self {
        Self {
            damping_bias: 1e-12,
            max_iterations_per_attempt: 60,
            stall_ratio: 0.5,
            stall_window: 4,
            fruitless_attempts: 64,
            unreachable_attempts: 8,
            max_attempts: u32::MAX,
        }
    }
}

/// Step cap \[rad\] of the nearby attempts (short steps stay in the seed's basin).
pub(crate) const NEARBY_STEP: f64 = 0.1;

/// `Δq = Jrᵀ (Jr Jrᵀ + Λ)⁻¹ e` over the first `M` of the `R` rows of the `N` columns `cols`,
/// `Λ = diag(lambda)`, with the columns of non-free joints left out (their `Δq` is 0).
/// `None` if the system is not positive definite or the step is not finite (non-finite input).
#[inline(always)]
pub(crate) fn damped_step<const M: usize, const N: usize, const R: usize>(
    cols: &[[f64; R]; N],
    e: &[f64; R],
    free: &[bool; N],
    lambda: &[f64; M],
) -> Option<[f64; N]> {
    const { assert!(M <= R) };
    // A = Jr Jrᵀ + Λ; the whole square is summed (constant trip counts vectorise), only the lower
    // triangle is read.
    let mut a = [[0.0f64; M]; M];
    for i in 0..M {
        a[i][i] = lambda[i];
    }
    for k in 0..N {
        if !free[k] {
            continue;
        }
        let ck = &cols[k];
        for i in 0..M {
            for l in 0..M {
                a[i][l] += ck[i] * ck[l];
            }
        }
    }
    // Cholesky A = L Lᵀ in place; the diagonal keeps 1/Lᵢᵢ (one division per row).
    for i in 0..M {
        for l in 0..i {
            let mut s = a[i][l];
            for m in 0..l {
                s -= a[i][m] * a[l][m];
            }
            a[i][l] = s * a[l][l];
        }
        let mut d = a[i][i];
        for m in 0..i {
            d -= a[i][m] * a[i][m];
        }
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        a[i][i] = 1.0 / d.sqrt();
    }
    // y = L⁻ᵀ L⁻¹ e.
    let mut y: [f64; M] = std::array::from_fn(|i| e[i]);
    for i in 0..M {
        let mut s = y[i];
        for m in 0..i {
            s -= a[i][m] * y[m];
        }
        y[i] = s * a[i][i];
    }
    for i in (0..M).rev() {
        let mut s = y[i];
        for m in i + 1..M {
            s -= a[m][i] * y[m];
        }
        y[i] = s * a[i][i];
    }
    let mut dq = [0.0; N];
    for k in 0..N {
        if free[k] {
            let mut s = 0.0;
            for i in 0..M {
                s += cols[k][i] * y[i];
            }
            dq[k] = s;
        }
    }
    if dq.iter().all(|v| v.is_finite()) { Some(dq) } else { None }
}

/// The box-constrained step at `q` inside `[lower, upper]` \[rad\]: `damped(free)` is the damped
/// step over the joints of `free`; a free joint at a limit whose step points out of the box is
/// taken out and the step recomputed, at most three times.
#[inline(always)]
pub(crate) fn box_step<const N: usize>(
    q: &[f64; N],
    lower: &[f64; N],
    upper: &[f64; N],
    free: &[bool; N],
    mut damped: impl FnMut(&[bool; N]) -> Option<[f64; N]>,
) -> Option<[f64; N]> {
    let mut free = *free;
    let mut dq = damped(&free)?;
    for _ in 0..3 {
        let mut changed = false;
        for k in 0..N {
            if free[k] && ((q[k] <= lower[k] && dq[k] < 0.0) || (q[k] >= upper[k] && dq[k] > 0.0)) {
                free[k] = false;
                changed = true;
            }
        }
        if !changed {
            break;
        }
        dq = damped(&free)?;
    }
    Some(dq)
}

/// How one attempt ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum AttemptEnd {
    /// Within tolerance.
    Converged,
    /// Not converged: stalled, failed a step or ran out of iterations.
    GaveUp,
    /// The deadline passed.
    Deadline,
}

/// One problem of `N` joints as [`descend`] sees it: the state at an iterate, and its step.
pub(crate) trait Descent<const N: usize> {
    /// The state at one iterate (joint angles, residual, Jacobian, energy).
    type Iterate;
    /// The joint angles of an iterate \[rad\].
    fn joints(it: &Self::Iterate) -> &[f64; N];
    /// `E = ½ eᵀe` of an iterate.
    fn energy(it: &Self::Iterate) -> f64;
    /// The iterate at `q`.
    fn evaluate(&self, q: [f64; N]) -> Self::Iterate;
    /// Whether an iterate is within tolerance.
    fn converged(&self, it: &Self::Iterate) -> bool;
    /// The step from `it`, moving the joints of `free` only (`None`: no finite step).
    fn step(&self, it: &Self::Iterate, free: &[bool; N]) -> Option<[f64; N]>;
    /// The box of joint limits \[rad\] (a fixed joint has lower = upper).
    fn bounds(&self) -> (&[f64; N], &[f64; N]);
    /// The solver's settings.
    fn settings(&self) -> &NumericSettings;
}

/// Runs one attempt from `it`, leaving the last iterate in `it` and counting the iterations.
/// Each step is clamped into the box. The attempt is abandoned when `E` has not fallen below
/// `stall_ratio` of its value `stall_window` iterations earlier, or after
/// `max_iterations_per_attempt`. `anchored` (an attempt of the jump check, near the seed):
/// steps are shortened to [`NEARBY_STEP`] (max-norm), so they stay in the seed's basin, and the
/// stall test is off.
pub(crate) fn descend<const N: usize, P: Descent<N>>(
    p: &P,
    it: &mut P::Iterate,
    iterations: &mut u32,
    deadline: Instant,
    anchored: bool,
    free: &[bool; N],
) -> AttemptEnd {
    let s = p.settings();
    let (lower, upper) = p.bounds();
    let mut window_energy = P::energy(it);
    for n in 1..=s.max_iterations_per_attempt {
        if p.converged(it) {
            return AttemptEnd::Converged;
        }
        if n % 8 == 0 && Instant::now() >= deadline {
            return AttemptEnd::Deadline;
        }
        let Some(mut dq) = p.step(it, free) else {
            return AttemptEnd::GaveUp;
        };
        if anchored {
            let longest = dq.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            if longest > NEARBY_STEP {
                let shrink = NEARBY_STEP / longest;
                dq.iter_mut().for_each(|v| *v *= shrink);
            }
        }
        let mut q = *P::joints(it);
        for k in 0..N {
            q[k] = (q[k] + dq[k]).clamp(lower[k], upper[k]);
        }
        *it = p.evaluate(q);
        *iterations += 1;
        if !anchored && n % s.stall_window == 0 {
            if P::energy(it) > s.stall_ratio * window_energy {
                return if p.converged(it) { AttemptEnd::Converged } else { AttemptEnd::GaveUp };
            }
            window_energy = P::energy(it);
        }
    }
    if p.converged(it) { AttemptEnd::Converged } else { AttemptEnd::GaveUp }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The step against the normal equations solved directly: `(JᵀJ + ...)`: for a full-rank
    /// square case with λ → 0 the step solves `J Δq = e` exactly.
    #[test]
    fn undamped_square_step_solves_the_system() {
        // J (3 × 3, column-major as columns), e.
        let cols = [[2.0, 0.5, 0.0], [0.0, 1.0, -1.0], [1.0, 0.0, 3.0]];
        let e = [1.0, -2.0, 0.5];
        let dq = damped_step::<3, 3, 3>(&cols, &e, &[true; 3], &[1e-14; 3]).unwrap();
        for i in 0..3 {
            let r: f64 = (0..3).map(|k| cols[k][i] * dq[k]).sum();
            assert!((r - e[i]).abs() < 1e-9, "row {i}: {r} vs {}", e[i]);
        }
    }

    #[test]
    fn fixed_columns_do_not_move_and_rows_past_m_are_unused() {
        let cols = [[1.0, 0.0, 7.0], [0.0, 1.0, 7.0], [1.0, 1.0, 7.0], [0.3, -0.2, 7.0]];
        let e = [0.2, -0.1, 1e9];
        let free = [true, false, true, true];
        let dq = damped_step::<2, 4, 3>(&cols, &e, &free, &[0.01, 0.01]).unwrap();
        assert_eq!(dq[1], 0.0);
        // Damped least squares: Δq = Jrᵀ y with (Jr Jrᵀ + λI) y = e; check the residual of y.
        let jj = |i: usize, l: usize| -> f64 { [0, 2, 3].iter().map(|&k| cols[k][i] * cols[k][l]).sum() };
        // Recover y from two free columns (0 and 2): Δq₀ = y₀, Δq₂ = y₀ + y₁.
        let y = [dq[0], dq[2] - dq[0]];
        for i in 0..2 {
            let r = jj(i, 0) * y[0] + jj(i, 1) * y[1] + 0.01 * y[i];
            assert!((r - e[i]).abs() < 1e-12);
        }
    }

    #[test]
    fn non_finite_input_is_refused() {
        let cols = [[f64::NAN, 0.0], [0.0, 1.0]];
        assert_eq!(damped_step::<2, 2, 2>(&cols, &[1.0, 1.0], &[true; 2], &[1e-3; 2]), None);
    }

    #[test]
    fn box_step_drops_joints_pushing_out_of_the_box() {
        // Joint 0 sits at its upper limit and the unconstrained step pushes it further up.
        let cols = [[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]];
        let e = [1.0, 0.5];
        let q = [1.0, 0.0, 0.0];
        let (lower, upper) = ([-1.0; 3], [1.0; 3]);
        let free = [true; 3];
        let raw = damped_step::<2, 3, 2>(&cols, &e, &free, &[1e-6; 2]).unwrap();
        assert!(raw[0] > 0.0);
        let dq = box_step(&q, &lower, &upper, &free, |f| damped_step::<2, 3, 2>(&cols, &e, f, &[1e-6; 2]))
            .unwrap();
        assert_eq!(dq[0], 0.0);
        // The other two still solve the system.
        for i in 0..2 {
            let r: f64 = (1..3).map(|k| cols[k][i] * dq[k]).sum();
            assert!((r - e[i]).abs() < 1e-5);
        }
    }
}
