//! Jerk-limited smoothing of a time-optimal trajectory by a moving average in time: the FIR
//! filter of Biagiotti & Melchiorri ("FIR filters for online trajectory planning with time- and
//! frequency-domain specifications", Control Engineering Practice 20(12), 2012; *Trajectory
//! Planning for Automatic Machines and Robots*, Springer 2008, §4.5).
//!
//! Each rest-to-rest piece `q(t)`, `t ∈ [0, T]` (held at its ends outside), is replaced by its
//! mean over the last `τ` seconds:
//!
//! ```text
//! q̄(t) = (1/τ) ∫_{t−τ}^{t} q(t′) dt′,      t ∈ [0, T + τ]
//! q̄̇(t) = (q(t) − q(t−τ)) / τ,   q̄̈(t) = (q̇(t) − q̇(t−τ)) / τ,   q̄⃛(t) = (q̈(t) − q̈(t−τ)) / τ
//! ```
//!
//! What that guarantees, joint by joint, from the time-optimal trajectory's own limits:
//! - `|q̄̇_k| ≤ max |q̇_k| ≤ V_k` and `|q̄̈_k| ≤ max |q̈_k| ≤ A_k` (a mean of values within them);
//! - `|q̄⃛_k| ≤ (max q̈_k − min q̈_k)/τ ≤ 2 A_k/τ`: with `τ = max_k 2 A_k / J_k` every joint's jerk
//!   is within its limit `J_k` (the time-optimal accelerations are bang-bang and jump, so their
//!   jerk is unbounded; the path's curvature also jumps where a blend meets a line, which no
//!   retiming along the same path can smooth: the average leaves the path instead);
//! - the duration grows by exactly `τ` per piece, and each piece still starts and ends at rest,
//!   exactly at its waypoints;
//! - the configuration stays near the blended path: `q̄(t)` is the mean of `q` over a window
//!   centred at `t − τ/2`, and with `|q̈_k| ≤ A_k` the linear term of the expansion about the
//!   centre averages out, so `|q̄_k(t) − q_k(t − τ/2)| ≤ A_k τ²/24` (joint-space Euclidean:
//!   `‖A‖ τ²/24`, [`Smoothed::deviation_bound`]).
//!
//! Torques are not linear in `q`: with effort limits the smoothed torques are near the
//! time-optimal ones but not guaranteed within the limits (measure them on the samples).
//!
//! The position needs `∫ q dt`: it is tabulated per piece by Simpson's rule on cells of at
//! most [`CELL`] (the window's ends are then integrated over their partial cells the same way).

use super::time_optimal::{State, TimeOptimalTrajectory};

/// Largest cell of the tabulated integral of `q` \[s\].
pub const CELL: f64 = 1e-3;
/// Largest window \[s\] (bounds the added duration and the tables).
pub const MAX_WINDOW: f64 = 5.0;

/// Why no smoothing was made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SmoothingError {
    /// A jerk limit is not a positive number.
    #[error("the jerk limit of joint {joint} must be a positive number (got {value})")]
    BadJerkLimit {
        /// Joint index.
        joint: usize,
        /// The value.
        value: f64,
    },
    /// The window the jerk limits ask for is longer than [`MAX_WINDOW`].
    #[error("these jerk limits need a smoothing window of {0:.3} s, more than the {MAX_WINDOW} s allowed")]
    WindowTooLong(f64),
}

/// `(∫₀^{t_i} q dt, q(t_i))` at the cell ends of one piece.
type CellTable<const N: usize> = Vec<([f64; N], [f64; N])>;

/// A time-optimal trajectory averaged over a window of `τ` seconds, piece by piece.
#[derive(Clone, Debug, PartialEq)]
pub struct Smoothed<const N: usize> {
    /// The time-optimal trajectory.
    pub base: TimeOptimalTrajectory<N>,
    /// The window `τ` \[s\].
    pub window: f64,
    /// Start time of each smoothed piece \[s\] (each lasts its piece's duration plus `τ`).
    pub offsets: Vec<f64>,
    /// Per piece: the cell width \[s\] and, at the cell ends `t_i`, `∫₀^{t_i} q dt` \[rad·s\]
    /// and `q(t_i)` \[rad\].
    tables: Vec<(f64, CellTable<N>)>,
    /// `‖A‖ τ²/24` \[rad\].
    deviation: f64,
}

/// The window `τ = max_k 2 A_k / J_k` \[s\] that keeps every joint's jerk within `jerk`
/// \[rad/s³\] under accelerations of at most `acceleration` \[rad/s²\].
pub fn window_for(acceleration: &[f64], jerk: &[f64]) -> Result<f64, SmoothingError> {
    let mut tau: f64 = 0.0;
    for (k, (a, j)) in acceleration.iter().zip(jerk).enumerate() {
        if !(j.is_finite() && *j > 0.0) {
            return Err(SmoothingError::BadJerkLimit { joint: k, value: *j });
        }
        tau = tau.max(2.0 * a / j);
    }
    if tau > MAX_WINDOW {
        return Err(SmoothingError::WindowTooLong(tau));
    }
    Ok(tau)
}

/// Simpson's rule of `q` over `[t0, t1]` with `q(t0)`, `q(mid)`, `q(t1)`.
#[inline]
fn simpson<const N: usize>(h: f64, a: &[f64; N], m: &[f64; N], b: &[f64; N]) -> [f64; N] {
    std::array::from_fn(|k| h / 6.0 * (a[k] + 4.0 * m[k] + b[k]))
}

impl<const N: usize> Smoothed<N> {
    /// Averages `base` over `window` \[s\] (0 leaves it as it is), with `acceleration` the
    /// limits \[rad/s²\] it was timed under (for the deviation bound).
    pub fn new(base: TimeOptimalTrajectory<N>, window: f64, acceleration: &[f64; N]) -> Self {
        let window = if window.is_finite() { window.clamp(0.0, MAX_WINDOW) } else { 0.0 };
        let mut tables = Vec::with_capacity(base.profiles.len());
        let mut offsets = Vec::with_capacity(base.profiles.len());
        let mut t0 = 0.0;
        for (k, profile) in base.profiles.iter().enumerate() {
            offsets.push(t0);
            let duration = profile.duration();
            t0 += duration + window;
            if window == 0.0 {
                tables.push((0.0, Vec::new()));
                continue;
            }
            let cells = (duration / CELL).ceil().max(1.0);
            let h = duration / cells;
            let mut table = Vec::with_capacity(cells as usize + 1);
            let mut acc = [0.0; N];
            let mut left = base.sample_piece(k, 0.0).q;
            table.push((acc, left));
            for i in 0..cells as usize {
                let t = i as f64 * h;
                let mid = base.sample_piece(k, t + 0.5 * h).q;
                let right = base.sample_piece(k, t + h).q;
                let cell = simpson(h, &left, &mid, &right);
                for j in 0..N {
                    acc[j] += cell[j];
                }
                table.push((acc, right));
                left = right;
            }
            tables.push((h, table));
        }
        let norm = acceleration.iter().map(|a| a * a).sum::<f64>().sqrt();
        Self { base, window, offsets, tables, deviation: norm * window * window / 24.0 }
    }

    /// Total duration \[s\]: the time-optimal one plus `τ` per piece.
    pub fn duration(&self) -> f64 {
        self.offsets.last().copied().unwrap_or(0.0)
            + self.base.profiles.last().map_or(0.0, |p| p.duration())
            + self.window
    }

    /// The bound `‖A‖ τ²/24` \[rad\] on the distance of every sample from the blended path.
    pub fn deviation_bound(&self) -> f64 {
        self.deviation
    }

    /// `∫₀^t q dt` of piece `k` \[rad·s\], with `q` held at the piece's ends outside `[0, T]`;
    /// `q_t` is `q(t)`.
    fn integral(&self, k: usize, t: f64, q_t: &[f64; N]) -> [f64; N] {
        let duration = self.base.profiles[k].duration();
        let (h, table) = &self.tables[k];
        let (Some(first), Some(last)) = (table.first(), table.last()) else { return [0.0; N] };
        if t <= 0.0 {
            return first.1.map(|v| v * t);
        }
        if t >= duration {
            return std::array::from_fn(|j| last.0[j] + last.1[j] * (t - duration));
        }
        let i = ((t / h).floor() as usize).min(table.len().saturating_sub(2));
        let ti = i as f64 * h;
        let m = self.base.sample_piece(k, 0.5 * (ti + t)).q;
        let part = simpson(t - ti, &table[i].1, &m, q_t);
        std::array::from_fn(|j| table[i].0[j] + part[j])
    }

    /// The state at `t` \[s\] (at rest at the first waypoint before the start and at the last
    /// one after the end; exactly those waypoints at the ends).
    pub fn sample(&self, t: f64) -> State<N> {
        if self.window == 0.0 {
            return self.base.sample(t);
        }
        if t.is_nan() || t <= 0.0 {
            return self.base.sample(0.0);
        }
        if t >= self.duration() {
            return self.base.sample(f64::INFINITY);
        }
        let k = self.offsets.partition_point(|o| *o <= t).saturating_sub(1);
        let local = t - self.offsets[k];
        let tau = self.window;
        let piece_end = self.base.profiles[k].duration() + tau;
        if local >= piece_end {
            return self.base.sample_piece(k, f64::INFINITY);
        }
        let (now, then) = (self.base.sample_piece(k, local), self.base.sample_piece(k, local - tau));
        let (q1, q0) = (self.integral(k, local, &now.q), self.integral(k, local - tau, &then.q));
        State {
            q: std::array::from_fn(|j| (q1[j] - q0[j]) / tau),
            v: std::array::from_fn(|j| (now.q[j] - then.q[j]) / tau),
            a: std::array::from_fn(|j| (now.v[j] - then.v[j]) / tau),
        }
    }

    /// The jerk at `t` \[rad/s³\] (`(q̈(t) − q̈(t − τ))/τ`, one-sided where `q̈` jumps).
    pub fn jerk(&self, t: f64) -> [f64; N] {
        if self.window == 0.0 || t.is_nan() || t <= 0.0 || t >= self.duration() {
            return [0.0; N];
        }
        let k = self.offsets.partition_point(|o| *o <= t).saturating_sub(1);
        let local = t - self.offsets[k];
        let (now, then) = (self.base.sample_piece(k, local), self.base.sample_piece(k, local - self.window));
        std::array::from_fn(|j| (now.a[j] - then.a[j]) / self.window)
    }

    /// When the smoothed trajectory passes each waypoint \[s\]: the time-optimal closest
    /// approach delayed by half the window (the window's centre), and the ends exactly.
    pub fn waypoint_times(&self) -> Vec<f64> {
        let n = self.base.path.waypoints.len();
        let mut out: Vec<f64> = self
            .base
            .path
            .waypoint_points
            .iter()
            .map(|w| {
                let local = self.base.profiles[w.piece].time_at(w.s);
                let end = self.base.profiles[w.piece].duration();
                // A piece's own ends are where it rests: at its start, or after the window.
                let shifted = if local <= 0.0 {
                    0.0
                } else if local >= end {
                    end + self.window
                } else {
                    local + 0.5 * self.window
                };
                self.offsets[w.piece] + shifted
            })
            .collect();
        if let Some(first) = out.first_mut() {
            *first = 0.0;
        }
        if n > 1
            && let Some(last) = out.last_mut()
        {
            *last = self.duration();
        }
        out
    }

    /// The polyline segment the smoothed trajectory is near at `t` \[s\] (that of the
    /// time-optimal trajectory at the window's centre).
    pub fn segment_at(&self, t: f64) -> usize {
        if t.is_nan() || t <= 0.0 || self.offsets.is_empty() {
            return self.base.segment_at(0.0);
        }
        let k = self.offsets.partition_point(|o| *o <= t).saturating_sub(1);
        let local = (t - self.offsets[k] - 0.5 * self.window).clamp(0.0, self.base.profiles[k].duration());
        self.base.segment_at(self.base.offsets[k] + local)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{N_JOINTS, Robot};
    use crate::trajectory::kunz_stilman_path::distance_to_polyline;
    use crate::trajectory::time_optimal::{Limits, Settings, time_optimal};

    /// The time-optimal tests' ten waypoints.
    fn ten() -> Vec<[f64; N_JOINTS]> {
        vec![
            [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0],
            [0.4, -0.3, 0.3, 1.0, -0.5, 1.0, 0.8],
            [0.8, -0.6, 0.5, 1.6, -0.2, 0.4, 1.5],
            [0.5, -0.9, 0.0, 2.0, 0.6, 0.2, 0.5],
            [0.0, -0.4, -0.5, 1.4, 1.0, 0.9, -0.4],
            [-0.5, -0.2, -0.8, 0.8, 0.4, 1.4, -1.2],
            [-0.8, -0.7, -0.3, 1.2, -0.6, 1.0, -0.2],
            [-0.3, -1.0, 0.4, 1.8, -1.0, 0.6, 0.7],
            [0.2, -0.5, 0.6, 1.1, -0.3, 1.2, 1.6],
            [0.6, -0.3, 0.2, 0.6, 0.2, 1.5, 0.3],
        ]
    }

    fn limits() -> Limits<N_JOINTS> {
        let arm = Robot::embedded().left;
        Limits { velocity: arm.limits.map(|l| l.velocity), acceleration: [4.0; N_JOINTS] }
    }

    /// On 1 ms samples: velocities and accelerations within the limits, jerk within its limit,
    /// every sample within `max_deviation` plus the bound of the blended path's polyline, the
    /// ends exact, and the duration longer by exactly the window per piece.
    #[test]
    fn smoothing_limits_the_jerk_and_keeps_the_limits() {
        let w = ten();
        let lim = limits();
        for (deviation, jerk) in [(0.1, 50.0), (0.0, 100.0), (0.3, 200.0)] {
            let base = time_optimal(&w, deviation, &lim, &Settings::default()).unwrap();
            let optimal = base.duration();
            let pieces = base.profiles.len() as f64;
            let tau = window_for(&lim.acceleration, &[jerk; N_JOINTS]).unwrap();
            let sm = Smoothed::new(base, tau, &lim.acceleration);
            assert!((sm.duration() - optimal - pieces * tau).abs() < 1e-12);
            let (mut worst_v, mut worst_a, mut worst_j) = (0.0f64, 0.0f64, 0.0f64);
            let mut worst_dev = 0.0f64;
            let n = (sm.duration() / 1e-3).ceil() as usize;
            let mut prev_a: Option<[f64; N_JOINTS]> = None;
            for i in 0..=n {
                let t = (i as f64 * 1e-3).min(sm.duration());
                let st = sm.sample(t);
                for k in 0..N_JOINTS {
                    worst_v = worst_v.max(st.v[k].abs() / lim.velocity[k]);
                    worst_a = worst_a.max(st.a[k].abs() / lim.acceleration[k]);
                }
                // The jerk by differences of the accelerations, against the analytic one.
                if let Some(pa) = prev_a {
                    for k in 0..N_JOINTS {
                        worst_j = worst_j.max((st.a[k] - pa[k]).abs() / 1e-3 / jerk);
                    }
                }
                prev_a = Some(st.a);
                worst_dev = worst_dev.max(distance_to_polyline(&w, &st.q));
            }
            assert!(worst_v <= 1.0 + 1e-3, "{jerk}: velocity at {worst_v} of its limit");
            assert!(worst_a <= 1.0 + 1e-3, "{jerk}: acceleration at {worst_a} of its limit");
            assert!(worst_j <= 1.01, "{jerk}: jerk at {worst_j} of its limit");
            assert!(worst_j > 0.25, "{jerk}: the jerk limit should nearly bind ({worst_j})");
            assert!(
                worst_dev <= deviation + sm.deviation_bound() + 1e-9,
                "{jerk}: {worst_dev} from the polyline (bound {} + {})",
                deviation,
                sm.deviation_bound()
            );
            assert_eq!(sm.sample(0.0).q, w[0]);
            assert_eq!(sm.sample(sm.duration()).q, *w.last().unwrap());
            assert!(sm.sample(sm.duration()).v.iter().all(|v| *v == 0.0));
            // The position is the integral of the velocity (the tabulated integral is exact to
            // Simpson's accuracy): central differences of q against v.
            for t in [0.37, 1.5, 3.3, sm.duration() - 0.05] {
                let h = 1e-5;
                let (a, b, m) = (sm.sample(t - h), sm.sample(t + h), sm.sample(t));
                for k in 0..N_JOINTS {
                    let d = (b.q[k] - a.q[k]) / (2.0 * h);
                    assert!((d - m.v[k]).abs() < 1e-5, "{jerk} t {t} joint {k}: {d} vs {}", m.v[k]);
                }
            }
            // With no blends the arm still stops exactly at every waypoint.
            let times = sm.waypoint_times();
            if deviation == 0.0 {
                for (i, t) in times.iter().enumerate() {
                    let st = sm.sample(*t);
                    let d = st.q.iter().zip(&w[i]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
                    assert!(d < 1e-9, "waypoint {i}: {d}");
                }
            }
            assert!(times.windows(2).all(|p| p[1] > p[0]), "{times:?}");
        }
    }

    #[test]
    fn bad_jerk_limits_are_refused() {
        assert_eq!(
            window_for(&[4.0, 4.0], &[10.0, 0.0]),
            Err(SmoothingError::BadJerkLimit { joint: 1, value: 0.0 })
        );
        assert!(matches!(window_for(&[4.0], &[1.0]), Err(SmoothingError::WindowTooLong(_))));
        assert_eq!(window_for(&[4.0, 2.0], &[80.0, 10.0]), Ok(0.4));
    }
}
