//! Time-optimal path parameterisation by reachability analysis: Pham & Pham, "A New Approach to
//! Time-Optimal Path Parameterization Based on Reachability Analysis", IEEE Transactions on
//! Robotics 34(3), 2018 (TOPP-RA).
//!
//! The path is cut by a grid `0 = s_0 < … < s_m`; on interval `i` the path acceleration
//! `u_i = s̈` is constant and `x = ṡ²` moves linearly, `x_{i+1} = x_i + 2 Δ_i u_i` (§III, eq. 5).
//! Every constraint, at either end of the interval ("collocation", §VI-A), is linear in
//! `(u_i, x_i)`:
//!
//! ```text
//! lo ≤ a·u_i + b·x_i ≤ hi          (joint accelerations  f′ u + f″ x;
//!                                   torques  a(s) u + b(s) x + c(s),  c moved into lo, hi)
//! 0 ≤ x_i ≤ x_max(s_i)             (joint velocities: x ≤ min_k (V_k/|f′_k|)²)
//! ```
//!
//! The controllable sets are computed backward (§IV, Algorithm 1): `K_m = {0}` (end at rest),
//! `K_i = {x_i : ∃u_i, constraints hold and x_i + 2Δ_i u_i ∈ K_{i+1}}`, an interval. Then the
//! forward pass from `x_0 = 0` picks the largest `u_i` that keeps `x_{i+1}` in `K_{i+1}`
//! (greedy, time-optimal on the grid, §V, Theorem 3).
//!
//! Each stage is a two-variable linear program. Its feasible `x` are those where the largest
//! lower bound on `u` is below the smallest upper bound, `g(x) = min_k U_k(x) − max_j L_j(x) ≥ 0`
//! with `U_k`, `L_j` lines; `g` is concave and piecewise linear, so the extreme feasible `x` are
//! found by Newton steps along the active pair of lines, exact after a few steps (each step
//! uses a supergradient of `g`, so it never passes the root). Nothing in here knows joints: any
//! number of joints, any linear constraints.

use std::ops::Range;

/// One constraint `lo ≤ a·u + b·x ≤ hi` on an interval's path acceleration `u` \[rad/s²\]
/// and squared path speed `x` \[rad²/s²\] (either bound may be infinite).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Row {
    /// Coefficient of `u`.
    pub a: f64,
    /// Coefficient of `x`.
    pub b: f64,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

/// The problem on a grid of `m + 1` points.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Problem {
    /// Grid points `s_0 < … < s_m` \[rad\].
    pub grid: Vec<f64>,
    /// `x_max(s_i)` at each grid point (`f64::INFINITY` for none).
    pub x_max: Vec<f64>,
    /// The rows of every interval, concatenated.
    pub rows: Vec<Row>,
    /// `rows[row_ranges[i].clone()]` are interval `i`'s rows.
    pub row_ranges: Vec<Range<usize>>,
}

/// The solution: `x_i = ṡ²` at every grid point, and the path acceleration of every interval.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// `ṡ²` at each grid point \[rad²/s²\].
    pub x: Vec<f64>,
    /// `s̈` on each interval \[rad/s²\].
    pub u: Vec<f64>,
}

/// Why no parameterisation exists.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ReachabilityError {
    /// No `x` on interval `interval` can reach the end (the constraints leave nothing).
    #[error("no path speed on grid interval {interval} (s = {s}) satisfies the constraints")]
    Infeasible {
        /// Interval index.
        interval: usize,
        /// Its start \[rad\].
        s: f64,
    },
    /// The problem is malformed (sizes disagree).
    #[error("the grid, bounds and rows disagree in size")]
    Malformed,
}

/// Rows with `|a|` below this are constraints on `x` alone.
const A_ZERO: f64 = 1e-12;

/// A line `u = slope·x + icpt`.
#[derive(Clone, Copy)]
struct Line {
    slope: f64,
    icpt: f64,
}

impl Line {
    #[inline(always)]
    fn at(&self, x: f64) -> f64 {
        self.slope * x + self.icpt
    }
}

/// A stage's bounds on `u` as lines in `x`, and its box on `x`.
struct Stage {
    lower: Vec<Line>,
    upper: Vec<Line>,
    x_lo: f64,
    x_hi: f64,
}

impl Stage {
    fn clear(&mut self, x_lo: f64, x_hi: f64) {
        self.lower.clear();
        self.upper.clear();
        self.x_lo = x_lo;
        self.x_hi = x_hi;
    }

    /// Adds `lo ≤ a·u + b·x ≤ hi`.
    #[inline]
    fn add(&mut self, r: &Row) {
        if r.a.abs() <= A_ZERO {
            // b·x ∈ [lo, hi].
            if r.b > 0.0 {
                self.x_hi = self.x_hi.min(r.hi / r.b);
                self.x_lo = self.x_lo.max(r.lo / r.b);
            } else if r.b < 0.0 {
                self.x_hi = self.x_hi.min(r.lo / r.b);
                self.x_lo = self.x_lo.max(r.hi / r.b);
            } else if r.lo > 0.0 || r.hi < 0.0 {
                self.x_hi = f64::NEG_INFINITY;
            }
            return;
        }
        // u ≥ (lo − b x)/a and u ≤ (hi − b x)/a for a > 0 (swapped for a < 0).
        let slope = -r.b / r.a;
        let (low, high) = if r.a > 0.0 { (r.lo, r.hi) } else { (r.hi, r.lo) };
        if low.is_finite() {
            self.lower.push(Line { slope, icpt: low / r.a });
        }
        if high.is_finite() {
            self.upper.push(Line { slope, icpt: high / r.a });
        }
    }

    /// `(max_j L_j(x), its slope, min_k U_k(x), its slope)`.
    #[inline]
    fn bounds(&self, x: f64) -> (f64, f64, f64, f64) {
        let (mut lo, mut lo_slope) = (f64::NEG_INFINITY, 0.0);
        for l in &self.lower {
            let v = l.at(x);
            if v > lo {
                lo = v;
                lo_slope = l.slope;
            }
        }
        let (mut hi, mut hi_slope) = (f64::INFINITY, 0.0);
        for l in &self.upper {
            let v = l.at(x);
            if v < hi {
                hi = v;
                hi_slope = l.slope;
            }
        }
        (lo, lo_slope, hi, hi_slope)
    }

    #[inline]
    fn feasible_at(&self, lo: f64, hi: f64) -> bool {
        hi >= lo - 1e-12 * (1.0 + lo.abs().max(hi.abs()))
    }

    /// The largest (`max`) or smallest feasible `x`, or `None`.
    fn extreme(&self, max: bool) -> Option<f64> {
        if self.x_lo.is_nan() || self.x_hi.is_nan() || self.x_lo > self.x_hi {
            return None;
        }
        let mut x = if max { self.x_hi.min(1e15) } else { self.x_lo };
        for _ in 0..200 {
            let (lo, lo_slope, hi, hi_slope) = self.bounds(x);
            if self.feasible_at(lo, hi) {
                return Some(x);
            }
            // g(x) = hi − lo < 0; a supergradient of g:
            let gs = hi_slope - lo_slope;
            let g = hi - lo;
            if (max && gs >= 0.0) || (!max && gs <= 0.0) {
                return None;
            }
            let next = x - g / gs;
            if !next.is_finite() {
                return None;
            }
            if (next - x).abs() <= 1e-14 * (1.0 + x.abs()) {
                // At the root up to rounding (steep lines cancel to ~1e-12 there).
                return Some(x);
            }
            x = next;
            if x < self.x_lo - 1e-12 * (1.0 + self.x_lo.abs())
                || x > self.x_hi + 1e-12 * (1.0 + self.x_hi.abs())
            {
                return None;
            }
        }
        None
    }
}

/// Solves `problem`: the greedy forward pass within the controllable sets.
pub fn solve(problem: &Problem) -> Result<Solution, ReachabilityError> {
    let m = problem.grid.len().checked_sub(1).ok_or(ReachabilityError::Malformed)?;
    if problem.x_max.len() != m + 1 || problem.row_ranges.len() != m {
        return Err(ReachabilityError::Malformed);
    }
    let mut stage = Stage { lower: Vec::new(), upper: Vec::new(), x_lo: 0.0, x_hi: 0.0 };
    let build = |stage: &mut Stage, i: usize, k_next: (f64, f64)| {
        let delta = problem.grid[i + 1] - problem.grid[i];
        stage.clear(0.0, problem.x_max[i]);
        for r in &problem.rows[problem.row_ranges[i].clone()] {
            stage.add(r);
        }
        // x + 2Δu ∈ K_{i+1}.
        stage.add(&Row { a: 2.0 * delta, b: 1.0, lo: k_next.0, hi: k_next.1 });
    };
    // Backward: the controllable sets.
    let mut k = vec![(0.0, 0.0); m + 1];
    for i in (0..m).rev() {
        build(&mut stage, i, k[i + 1]);
        let err = ReachabilityError::Infeasible { interval: i, s: problem.grid[i] };
        let hi = stage.extreme(true).ok_or(err.clone())?;
        let lo = stage.extreme(false).ok_or(err)?;
        k[i] = (lo.max(0.0), hi.max(lo.max(0.0)));
    }
    if k[0].0 > 1e-12 {
        return Err(ReachabilityError::Infeasible { interval: 0, s: problem.grid[0] });
    }
    // Forward: the largest u that stays controllable.
    let mut x = vec![0.0; m + 1];
    let mut u = vec![0.0; m];
    for i in 0..m {
        build(&mut stage, i, k[i + 1]);
        let (lo, _, hi, _) = stage.bounds(x[i]);
        let delta = problem.grid[i + 1] - problem.grid[i];
        let ui = if hi.is_finite() { hi.max(lo) } else { lo };
        let next = (x[i] + 2.0 * delta * ui).clamp(k[i + 1].0, k[i + 1].1).max(0.0);
        u[i] = (next - x[i]) / (2.0 * delta);
        x[i + 1] = next;
    }
    x[m] = 0.0;
    if m > 0 {
        let delta = problem.grid[m] - problem.grid[m - 1];
        u[m - 1] = (x[m] - x[m - 1]) / (2.0 * delta);
    }
    Ok(Solution { x, u })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A straight path of length 1 with |s̈| ≤ 1 and ṡ ≤ 10: the bang-bang triangle,
    /// `x = 2 s` then `x = 2 (1 − s)`, peak `ṡ² = 1` at `s = ½`.
    #[test]
    fn double_integrator_is_bang_bang() {
        let m = 100;
        let grid: Vec<f64> = (0..=m).map(|i| i as f64 / m as f64).collect();
        let rows: Vec<Row> = (0..m).map(|_| Row { a: 1.0, b: 0.0, lo: -1.0, hi: 1.0 }).collect();
        let problem = Problem {
            grid: grid.clone(),
            x_max: vec![100.0; m + 1],
            rows,
            row_ranges: (0..m).map(|i| i..i + 1).collect(),
        };
        let sol = solve(&problem).unwrap();
        for (i, s) in grid.iter().enumerate() {
            let expect = 2.0 * s.min(1.0 - s);
            assert!((sol.x[i] - expect).abs() < 1e-12, "{i}: {} vs {expect}", sol.x[i]);
        }
        // A velocity cap below the peak gives a plateau.
        let capped = Problem { x_max: vec![0.25; m + 1], ..problem };
        let sol = solve(&capped).unwrap();
        assert!(sol.x.iter().all(|x| *x <= 0.25 + 1e-12));
        assert!((sol.x[50] - 0.25).abs() < 1e-12);
    }

    #[test]
    fn infeasible_constraints_are_reported() {
        // b·x ≥ 1 with x = 0 at both ends cannot hold.
        let problem = Problem {
            grid: vec![0.0, 0.5, 1.0],
            x_max: vec![1.0; 3],
            rows: vec![Row { a: 0.0, b: 0.0, lo: 1.0, hi: 2.0 }; 2],
            row_ranges: vec![0..1, 1..2],
        };
        assert!(matches!(solve(&problem), Err(ReachabilityError::Infeasible { .. })));
    }
}
