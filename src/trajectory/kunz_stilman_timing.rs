//! Time-optimal timing of a path under joint velocity and acceleration limits: the phase-plane
//! method of Kunz & Stilman, "Time-Optimal Trajectory Generation for Path Following with
//! Bounded Acceleration and Velocity", RSS 2012, §IV–VI.
//!
//! The path `q = f(s)` (arc length `s`, [`super::kunz_stilman_path`]) is followed at a path
//! speed `ṡ(s)`; joint `k`'s velocity and acceleration are `f′_k ṡ` and `f′_k s̈ + f″_k ṡ²`.
//! The limits `|q̇_k| ≤ V_k`, `|q̈_k| ≤ A_k` become, in the phase plane `(s, ṡ)`:
//!
//! ```text
//! s̈ ∈ [s̈_min(s, ṡ), s̈_max(s, ṡ)],  s̈_max = min_k (A_k/|f′_k| − f″_k ṡ²/f′_k)      (eq. 22)
//! ṡ ≤ ṡ_max^acc(s) = min_{k<l} √((A_k/|f′_k| + A_l/|f′_l|) / |f″_k/f′_k − f″_l/f′_l|)  (eq. 31)
//!                    (and √(A_k/|f″_k|) for a joint with f′_k = 0)
//! ṡ ≤ ṡ_max^vel(s) = min_k V_k/|f′_k|                                              (eq. 36)
//! ```
//!
//! The fastest profile under the two limit curves is bang-bang: integrate forward at
//! `s̈_max` from `(0, 0)` until the profile meets a limit curve, find the next switching point
//! on the curves (§VI: where the curve's slope lets a trajectory leave it, eq. 38–41 for the
//! acceleration curve, eq. 42–43 for the velocity curve), integrate backward from it at
//! `s̈_min` until the backward profile meets the forward one, and continue forward from the
//! switching point; at the end integrate backward from `(length, 0)`. Where the velocity curve
//! is the binding one, the forward integration follows it (§V-B).
//!
//! This is written from the paper and mirrors the reference implementation's structure (its
//! 1e-6 tolerance `EPS`, bisection at the limit curves), so that the tests reproduce MoveIt's
//! published numbers. The result is a list of phase-plane points `(s, ṡ)` joined by constant
//! path accelerations: timing them gives `t`, and any `t` is sampled exactly
//! ([`super::time_optimal::PhaseProfile`]).
//!
//! ## Where it departs from the reference implementation, for speed
//! - **Straight segments in closed form.** On a line `f′` is constant and `f″ = 0`, so
//!   `s̈_max = −s̈_min = min_k A_k/|f′_k|` and `ṡ_max^vel` are constants and the acceleration
//!   limit curve is infinite: a forward or backward profile there is `ṡ² = ṡ_0² ± 2 s̈ (s − s_0)`
//!   up to the velocity limit and flat along it, taken in one step instead of one per
//!   millisecond. Arcs are integrated at `time_step` as in the paper.
//! - **Profiles meet in `(s, ṡ²)`.** A constant path acceleration is a straight line in
//!   `(s, ṡ²)` (`d(ṡ²)/ds = 2 s̈`), so a backward profile meets the forward one exactly there,
//!   however long the steps (the reference intersects chords in `(s, ṡ)`; at 1 ms steps the
//!   two agree to rounding).
//! - **Each switching point is computed once.** The candidates on the acceleration limit curve
//!   (eq. 38–41) and the switching points of each arc on the velocity limit curve (eq. 42–43:
//!   a scan of the arc at `SCAN_ANGLE` of its turn, at most `SCAN_STEP` of arc length,
//!   then bisection to `EPS`) are memoised per piece, where the reference scans the rest of the
//!   path again after every stop of the forward integration. The velocity scan stops at the next
//!   acceleration switching point (a later one cannot be chosen).
//! - **One evaluation of the path per step**, and the test "above the acceleration limit curve"
//!   (eq. 31, `O(N²)` pairs) as the equivalent `s̈_min(s, ṡ) > s̈_max(s, ṡ)` (`O(N)`).

use super::kunz_stilman_path::{PathPiece, PathPoint, Shape};

/// The reference implementation's tolerance on `s` \[rad\].
const EPS: f64 = 1e-6;
/// The scan step of the velocity switching-point search on an arc, as an angle of its turn
/// \[rad\] (the functions scanned are trigonometric in that angle).
const SCAN_ANGLE: f64 = 4e-3;
/// How far an integration step's end may exceed a limit, as a share of the smallest joint
/// acceleration limit (a joint's excess is at most this share of its own limit, `|f′_k| ≤ 1`).
const STEP_TOLERANCE: f64 = 1e-4;
/// The shortest integration step, as a fraction of `time_step` (next to a switching point).
const MAX_STEP_SPLIT: f64 = 256.0;
/// The scan step's largest arc length \[rad\] (on arcs of radius above 1).
const SCAN_STEP: f64 = 4e-3;

/// One point of the phase-plane profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhaseStep {
    /// Arc length \[rad\].
    pub s: f64,
    /// Path speed `ṡ` \[rad/s\].
    pub sd: f64,
}

/// Why the integration failed (should not happen on a valid path; reported, never a panic).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IntegrationError {
    /// The path speed went negative.
    #[error("the phase-plane integration reached a negative path velocity at s = {0}")]
    NegativeVelocity(f64),
    /// A backward profile never met the forward one.
    #[error("the backward integration from s = {0} did not meet the forward profile")]
    NoIntersection(f64),
    /// More steps than the budget allows.
    #[error("the timing needs more than {0} integration steps")]
    TooManySteps(usize),
}

/// A switching point with the path accelerations before and after it.
type Switch = (PhaseStep, f64, f64);

/// The constants of a straight segment: its velocity limit `min_k V_k/|f′_k|` \[rad/s\] and
/// its path acceleration bound `s̈_max = −s̈_min = min_k A_k/|f′_k|` \[rad/s²\].
#[derive(Clone, Copy, Debug)]
struct Line {
    velocity: f64,
    acceleration: f64,
}

/// The limits the integrator reads, with `f′`, `f″` from the piece.
struct Limits<'a, const N: usize> {
    path: &'a PathPiece<N>,
    vmax: &'a [f64; N],
    amax: &'a [f64; N],
}

impl<const N: usize> Limits<'_, N> {
    #[inline]
    fn at(&self, s: f64) -> PathPoint<N> {
        self.path.eval(s)
    }

    /// `s̈_max` (`max`) or `s̈_min` at the path point `p` and speed `ṡ`, eq. 22.
    #[inline]
    fn path_acceleration(&self, p: &PathPoint<N>, sd: f64, max: bool) -> f64 {
        let factor = if max { 1.0 } else { -1.0 };
        let mut best = f64::MAX;
        for k in 0..N {
            if p.dq[k] != 0.0 {
                best = best.min(self.amax[k] / p.dq[k].abs() - factor * p.ddq[k] * sd * sd / p.dq[k]);
            }
        }
        factor * best
    }

    /// `s̈_max` at `(p, ṡ)` (eq. 22), and whether `ṡ` is at or below the acceleration limit
    /// curve there (eq. 31 is the speed where `s̈_min = s̈_max`): `s̈_min ≤ s̈_max`, and
    /// `|f″_k| ṡ² ≤ A_k` for a joint with `f′_k = 0`. One pass for both.
    #[inline]
    fn max_acceleration_and_below(&self, p: &PathPoint<N>, sd: f64) -> (f64, bool) {
        let (mut lo, mut hi) = (f64::MIN, f64::MAX);
        let mut zero_ok = true;
        for k in 0..N {
            if p.dq[k] != 0.0 {
                let a = self.amax[k] / p.dq[k].abs();
                let r = p.ddq[k] * sd * sd / p.dq[k];
                hi = hi.min(a - r);
                lo = lo.max(-a - r);
            } else if p.ddq[k].abs() * sd * sd > self.amax[k] {
                zero_ok = false;
            }
        }
        (hi, zero_ok && lo <= hi)
    }

    /// Whether `ṡ` is at or below the acceleration limit curve at `p`.
    #[inline]
    fn below_acceleration_curve(&self, p: &PathPoint<N>, sd: f64) -> bool {
        self.max_acceleration_and_below(p, sd).1
    }

    /// The velocity limit curve at `p` and the slope `s̈_min/ṡ` of a profile leaving it there
    /// at `s̈_min`, against the curve's own slope (eq. 42–43): `(ṡ_max^vel, slope, curve slope)`.
    #[inline]
    fn velocity_curve(&self, p: &PathPoint<N>) -> (f64, f64, f64) {
        let mut v = f64::INFINITY;
        let mut active = 0;
        for k in 0..N {
            let vk = self.vmax[k] / p.dq[k].abs();
            if vk < v {
                v = vk;
                active = k;
            }
        }
        let deriv = -(self.vmax[active] * p.ddq[active]) / (p.dq[active] * p.dq[active].abs());
        (v, self.path_acceleration(p, v, false) / v, deriv)
    }

    /// The velocity limit curve `ṡ_max^vel` at `p`, eq. 36.
    #[inline]
    fn velocity_limit(&self, p: &PathPoint<N>) -> f64 {
        (0..N).map(|k| self.vmax[k] / p.dq[k].abs()).fold(f64::INFINITY, f64::min)
    }

    /// `d ṡ_max^vel / ds` of the active joint at `p`, `−V_k f″_k / (f′_k |f′_k|)`, eq. 42.
    #[inline]
    fn velocity_limit_deriv(&self, p: &PathPoint<N>) -> f64 {
        let mut best = f64::INFINITY;
        let mut active = 0;
        for k in 0..N {
            let v = self.vmax[k] / p.dq[k].abs();
            if v < best {
                best = v;
                active = k;
            }
        }
        -(self.vmax[active] * p.ddq[active]) / (p.dq[active] * p.dq[active].abs())
    }

    /// Whether a profile leaving the velocity limit curve at `p` at `s̈_min` turns below it
    /// no more steeply than the curve (eq. 42–43: the curve can be followed there).
    #[inline]
    fn can_follow_velocity_curve(&self, p: &PathPoint<N>) -> bool {
        let (_, slope, deriv) = self.velocity_curve(p);
        slope <= deriv
    }

    /// `s̈_max` or `s̈_min` at `(s, ṡ)`.
    fn min_max_path_acceleration(&self, s: f64, sd: f64, max: bool) -> f64 {
        self.path_acceleration(&self.at(s), sd, max)
    }

    /// The slope `s̈/ṡ` of a profile leaving `(s, ṡ)` at `s̈_max` or `s̈_min`.
    fn min_max_phase_slope(&self, s: f64, sd: f64, max: bool) -> f64 {
        self.min_max_path_acceleration(s, sd, max) / sd
    }

    /// The acceleration limit curve `ṡ_max^acc(s)`, eq. 31.
    fn acceleration_max_path_velocity(&self, s: f64) -> f64 {
        let p = self.at(s);
        let mut best = f64::INFINITY;
        for i in 0..N {
            if p.dq[i] != 0.0 {
                for j in i + 1..N {
                    if p.dq[j] != 0.0 {
                        let a_ij = p.ddq[i] / p.dq[i] - p.ddq[j] / p.dq[j];
                        if a_ij != 0.0 {
                            best = best.min(
                                ((self.amax[i] / p.dq[i].abs() + self.amax[j] / p.dq[j].abs()) / a_ij.abs())
                                    .sqrt(),
                            );
                        }
                    }
                }
            } else if p.ddq[i] != 0.0 {
                best = best.min((self.amax[i] / p.ddq[i].abs()).sqrt());
            }
        }
        best
    }

    /// The velocity limit curve `ṡ_max^vel(s)`, eq. 36.
    fn velocity_max_path_velocity(&self, s: f64) -> f64 {
        self.velocity_limit(&self.at(s))
    }

    /// One integration step from `(s0, ṡ0)`, forward at `s̈_max` or backward at `s̈_min`: its
    /// constant path acceleration and its duration \[s\]. The acceleration starts at `a0`
    /// (the bound at the step's start) and is corrected until it lies within
    /// `[s̈_min, s̈_max]` at the step's other end too, the end cut at `bound` (the end of the
    /// segment the step runs on, where the curvature may jump): on an arc `f′` turns and `ṡ`
    /// changes during a step, so the start's bound alone overshoots the limits at the end (by
    /// about 1 % at 1 ms steps on the blends of a 0.1 rad deviation).
    ///
    /// A forward step whose end lies above the acceleration limit curve is left as it was
    /// (`a0`, `dt`): the forward integration finds the crossing by bisection. A backward one
    /// (from a switching point, along the curve) is halved as below.
    ///
    /// Next to a switching point on the acceleration limit curve `s̈_min = s̈_max` at the start
    /// and no one acceleration holds at both ends of a `dt` step: the step is halved until the
    /// excess is below `STEP_TOLERANCE` of the smallest joint acceleration limit (it shrinks
    /// with the step), at most down to `dt / MAX_STEP_SPLIT`.
    fn step(&self, s0: f64, sd0: f64, a0: f64, dt: f64, bound: f64, forward: bool) -> (f64, f64) {
        let dir = if forward { 1.0 } else { -1.0 };
        let start = if forward { self.path.eval(s0) } else { self.path.eval_left(s0) };
        let (lo_s, hi_s) =
            (self.path_acceleration(&start, sd0, false), self.path_acceleration(&start, sd0, true));
        let tolerance = STEP_TOLERANCE * self.amax.iter().copied().fold(f64::INFINITY, f64::min);
        // `[s̈_min, s̈_max]` at the end of a step of `h` at `a` (the end cut at `bound`).
        let end_bounds = |a: f64, h: f64| {
            let sd1 = sd0 + dir * h * a;
            let s1 = s0 + dir * h * 0.5 * (sd0 + sd1);
            let s_end = if dir * (s1 - bound) > 0.0 { bound } else { s1 };
            let sd_end = (sd0 * sd0 + 2.0 * a * (s_end - s0)).max(0.0).sqrt();
            let end = if forward { self.path.eval_left(s_end) } else { self.path.eval(s_end) };
            (self.path_acceleration(&end, sd_end, false), self.path_acceleration(&end, sd_end, true))
        };
        let mut h = dt;
        loop {
            let mut a = a0;
            for _ in 0..6 {
                let (lo_e, hi_e) = end_bounds(a, h);
                if lo_e > hi_e {
                    if forward {
                        // The end is above the acceleration limit curve: the step crosses it,
                        // which the forward integration finds by bisection.
                        return (a0, dt);
                    }
                    // Backward along the curve from a switching point: a shorter step.
                    break;
                }
                // Forward the largest acceleration both ends allow, backward the smallest (a
                // little inside the end's bound, so that the next pass lands on it, not short),
                // never past the greedy bound `a0` nor, where the start leaves room, past the
                // start's other bound.
                let target = if forward {
                    a0.min(hi_e - 1e-9 * hi_e.abs()).max(lo_s.min(a0))
                } else {
                    a0.max(lo_e + 1e-9 * lo_e.abs()).min(hi_s.max(a0))
                };
                if target == a {
                    break;
                }
                a = target;
            }
            // What this acceleration misses by at the end (the bounds there move with it, so
            // they are taken again), and at the start where the start leaves room at all.
            let (lo_e, hi_e) = end_bounds(a, h);
            let mut excess = (lo_e - a).max(a - hi_e);
            if lo_s <= hi_s {
                excess = excess.max(lo_s - a).max(a - hi_s);
            }
            if excess <= tolerance || h <= dt / MAX_STEP_SPLIT {
                return (a, h);
            }
            h *= 0.5;
        }
    }

    /// `d ṡ_max^acc / ds` by central differences.
    fn acceleration_max_path_velocity_deriv(&self, s: f64) -> f64 {
        (self.acceleration_max_path_velocity(s + EPS) - self.acceleration_max_path_velocity(s - EPS))
            / (2.0 * EPS)
    }
}

/// The integrator's state: the budget and the memoised switching points.
struct Integrator<'a, const N: usize> {
    lim: Limits<'a, N>,
    time_step: f64,
    steps_left: usize,
    /// The constants of each straight segment (`None` for an arc).
    lines: Vec<Option<Line>>,
    /// The outcome of each acceleration switching-point candidate
    /// (`path.switching_points[i]`), once computed.
    acc_memo: Vec<Option<Option<Switch>>>,
    /// The velocity switching points of each arc, once scanned.
    vel_memo: Vec<Option<Vec<Switch>>>,
}

impl<'a, const N: usize> Integrator<'a, N> {
    fn new(lim: Limits<'a, N>, time_step: f64, steps_left: usize) -> Self {
        let path = lim.path;
        let lines = path
            .segments
            .iter()
            .map(|seg| match &seg.shape {
                Shape::Linear { unit, .. } => {
                    let (mut velocity, mut acceleration) = (f64::INFINITY, f64::MAX);
                    for k in 0..N {
                        velocity = velocity.min(lim.vmax[k] / unit[k].abs());
                        if unit[k] != 0.0 {
                            acceleration = acceleration.min(lim.amax[k] / unit[k].abs());
                        }
                    }
                    Some(Line { velocity, acceleration })
                }
                Shape::Circular { .. } => None,
            })
            .collect();
        Self {
            lim,
            time_step,
            steps_left,
            lines,
            acc_memo: vec![None; path.switching_points.len()],
            vel_memo: vec![None; path.segments.len()],
        }
    }

    fn spend(&mut self) -> Result<(), IntegrationError> {
        if self.steps_left == 0 {
            return Err(IntegrationError::TooManySteps(0));
        }
        self.steps_left -= 1;
        Ok(())
    }

    /// The next switching point after `s` on either limit curve (§VI), with the path
    /// accelerations before and after it; `None` at the end of the path.
    fn next_switching_point(&mut self, s: f64) -> Result<Option<Switch>, IntegrationError> {
        // The first acceleration switching point below the velocity curve; `acc_s` is the last
        // candidate looked at (the reference compares velocity switching points with it).
        let mut acc_s = s;
        let mut acc_result = None;
        while let Some(r) = self.next_acceleration_switching_point(acc_s) {
            acc_s = r.0.s;
            if r.0.sd <= self.lim.velocity_max_path_velocity(r.0.s) {
                acc_result = Some(r);
                break;
            }
        }
        // A velocity switching point after an acceleration one that is chosen cannot win.
        let horizon = if acc_result.is_some() { acc_s } else { f64::INFINITY };
        let mut vel_s = s;
        let mut vel_result = None;
        while let Some(r) = self.next_velocity_switching_point(vel_s, horizon)? {
            vel_s = r.0.s;
            let over = r.0.sd > self.lim.acceleration_max_path_velocity(r.0.s - EPS)
                || r.0.sd > self.lim.acceleration_max_path_velocity(r.0.s + EPS);
            if !(r.0.s <= acc_s && over) {
                vel_result = Some(r);
                break;
            }
        }
        Ok(match (acc_result, vel_result) {
            (None, None) => None,
            (Some(a), None) => Some(a),
            (Some(a), Some(v)) if a.0.s <= v.0.s => Some(a),
            (_, Some(v)) => Some(v),
        })
    }

    /// The next switching point on the acceleration limit curve after `s` (eq. 38–41): at a
    /// discontinuity of the curvature, or where the curve's slope changes sign at a joint's zero
    /// tangent.
    fn next_acceleration_switching_point(&mut self, s: f64) -> Option<Switch> {
        let path = self.lim.path;
        let first = path.switching_points.partition_point(|p| p.0 <= s);
        for i in first..path.switching_points.len() {
            if path.switching_points[i].0 > path.length - EPS {
                return None;
            }
            let outcome = match self.acc_memo[i] {
                Some(o) => o,
                None => {
                    let o = self.acceleration_candidate(path.switching_points[i]);
                    self.acc_memo[i] = Some(o);
                    o
                }
            };
            if outcome.is_some() {
                return outcome;
            }
        }
        None
    }

    /// Whether the candidate `(sw, discontinuity)` is a switching point (eq. 38–41).
    fn acceleration_candidate(&self, (sw, discontinuity): (f64, bool)) -> Option<Switch> {
        let lim = &self.lim;
        if discontinuity {
            let before = lim.acceleration_max_path_velocity(sw - EPS);
            let after = lim.acceleration_max_path_velocity(sw + EPS);
            let sd = before.min(after);
            let before_acc = lim.min_max_path_acceleration(sw - EPS, sd, false);
            let after_acc = lim.min_max_path_acceleration(sw + EPS, sd, true);
            ((before > after
                || lim.min_max_phase_slope(sw - EPS, sd, false)
                    > lim.acceleration_max_path_velocity_deriv(sw - 2.0 * EPS))
                && (before < after
                    || lim.min_max_phase_slope(sw + EPS, sd, true)
                        < lim.acceleration_max_path_velocity_deriv(sw + 2.0 * EPS)))
            .then_some((PhaseStep { s: sw, sd }, before_acc, after_acc))
        } else {
            let sd = lim.acceleration_max_path_velocity(sw);
            (lim.acceleration_max_path_velocity_deriv(sw - EPS) < 0.0
                && lim.acceleration_max_path_velocity_deriv(sw + EPS) > 0.0)
                .then_some((PhaseStep { s: sw, sd }, 0.0, 0.0))
        }
    }

    /// The next switching point on the velocity limit curve after `s` and not after `horizon`
    /// (eq. 42–43): where the slowest deceleration's slope crosses the curve's slope from
    /// below. Straight segments hold none (zero curvature: a constant curve and a negative
    /// slope), so only arcs are scanned, each once.
    fn next_velocity_switching_point(
        &mut self,
        s: f64,
        horizon: f64,
    ) -> Result<Option<Switch>, IntegrationError> {
        let path = self.lim.path;
        for j in path.segment_index(s)..path.segments.len() {
            if path.segments[j].start > horizon {
                break;
            }
            if self.lines[j].is_some() {
                continue;
            }
            if self.vel_memo[j].is_none() {
                let found = self.scan_arc(j)?;
                self.vel_memo[j] = Some(found);
            }
            if let Some(r) = self.vel_memo[j].as_ref().and_then(|v| v.iter().find(|r| r.0.s > s)) {
                return Ok((r.0.s <= horizon).then_some(*r));
            }
        }
        Ok(None)
    }

    /// The velocity switching points of arc `j`: a scan at [`SCAN_ANGLE`] of its turn for the
    /// ends of the stretches where `s̈_min/ṡ` is above the curve's slope, each bisected to `EPS`.
    /// The scan's last point is the arc's end (on the next segment), so a stretch ending there
    /// ends at the junction; none is reported at the end of the piece.
    fn scan_arc(&mut self, j: usize) -> Result<Vec<Switch>, IntegrationError> {
        let path = self.lim.path;
        let seg = &path.segments[j];
        let Shape::Circular { radius, .. } = seg.shape else { return Ok(Vec::new()) };
        let end = seg.start + seg.length;
        let h = (SCAN_ANGLE * radius).min(SCAN_STEP);
        let n = (seg.length / h).ceil().max(1.0) as usize;
        let mut out = Vec::new();
        let above = |lim: &Limits<'_, N>, s: f64| {
            let (_, slope, deriv) = lim.velocity_curve(&lim.at(s));
            slope > deriv
        };
        let mut prev = seg.start;
        let mut prev_above = above(&self.lim, prev);
        for k in 1..=n {
            self.spend()?;
            let pos = if k == n { end } else { seg.start + seg.length * k as f64 / n as f64 };
            if pos >= path.length {
                break;
            }
            let now_above = above(&self.lim, pos);
            if prev_above && !now_above {
                let (mut before, mut after) = (prev, pos);
                while after - before > EPS {
                    let mid = 0.5 * (before + after);
                    if above(&self.lim, mid) {
                        before = mid;
                    } else {
                        after = mid;
                    }
                }
                let lim = &self.lim;
                let before_acc =
                    lim.min_max_path_acceleration(before, lim.velocity_max_path_velocity(before), false);
                let after_acc =
                    lim.min_max_path_acceleration(after, lim.velocity_max_path_velocity(after), true);
                out.push((
                    PhaseStep { s: after, sd: lim.velocity_max_path_velocity(after) },
                    before_acc,
                    after_acc,
                ));
            }
            prev = pos;
            prev_above = now_above;
        }
        Ok(out)
    }

    /// Forward integration at `s̈_max` from the profile's last point (§V). Returns `true` at the
    /// end of the path, `false` when it stopped at a limit curve.
    fn integrate_forward(
        &mut self,
        traj: &mut Vec<PhaseStep>,
        mut acceleration: f64,
    ) -> Result<bool, IntegrationError> {
        let last = *traj.last().unwrap_or(&PhaseStep { s: 0.0, sd: 0.0 });
        let (mut s, mut sd) = (last.s, last.sd);
        let dt = self.time_step;
        let path = self.lim.path;
        // The path at `s` (the start of the next step), evaluated once per step.
        let mut here = self.lim.at(s);
        loop {
            self.spend()?;
            let j = path.segment_index(s);
            // The next discontinuity after s: the end of its segment.
            let next_disc = path.segments.get(j + 1).map(|seg| seg.start);
            let seg_end = next_disc.unwrap_or(path.length);
            let lim = &self.lim;
            if let Some(line) = self.lines[j]
                && seg_end - s > EPS
            {
                // A straight segment in closed form: ṡ² grows by 2 s̈_max Δs up to the velocity
                // limit, then the profile follows the (constant) limit.
                let v = line.velocity;
                let sd0 = sd.min(v);
                let x_end = sd0 * sd0 + 2.0 * line.acceleration * (seg_end - s);
                if x_end > v * v {
                    let s_v = s + (v * v - sd0 * sd0) / (2.0 * line.acceleration);
                    if s_v - s > EPS && seg_end - s_v > EPS {
                        traj.push(PhaseStep { s: s_v, sd: v });
                    }
                    sd = v;
                } else {
                    sd = x_end.sqrt();
                }
                s = seg_end;
                here = lim.at(s);
                if next_disc.is_none() {
                    traj.push(PhaseStep { s, sd });
                    return Ok(true);
                }
            } else {
                let (old_s, old_sd) = (s, sd);
                // The step's one path acceleration must hold the limits at its end too, not
                // only where it was chosen: on an arc `f′` turns and `ṡ` grows during the
                // step, so `s̈_max` of its start can exceed `s̈_max` of its end (by ~1 % at
                // 1 ms steps on the blends of a 0.1 rad deviation).
                let h;
                (acceleration, h) = lim.step(old_s, old_sd, acceleration, dt, seg_end, true);
                sd += h * acceleration;
                s += h * 0.5 * (old_sd + sd);
                if let Some(d) = next_disc
                    && s > d
                {
                    // A step landing just past a discontinuity is merged with the next one (a
                    // near-duplicate point would follow otherwise).
                    if s - d < EPS {
                        here = lim.at(s);
                        continue;
                    }
                    // Cut at the discontinuity on the same constant path acceleration (`ṡ²`
                    // is linear in `s` along it).
                    sd = (old_sd * old_sd + 2.0 * acceleration * (d - old_s)).max(0.0).sqrt();
                    s = d;
                }
                if s > path.length {
                    traj.push(PhaseStep { s, sd });
                    return Ok(true);
                } else if sd < 0.0 {
                    return Err(IntegrationError::NegativeVelocity(s));
                }
                let old = here;
                here = lim.at(s);
                let v = lim.velocity_limit(&here);
                if sd > v && lim.can_follow_velocity_curve(&old) {
                    sd = v;
                }
            }
            traj.push(PhaseStep { s, sd });
            let p = here;
            let below;
            (acceleration, below) = lim.max_acceleration_and_below(&p, sd);
            if !below || sd > lim.velocity_limit(&p) {
                // Find the crossing of the limit curve more accurately by bisection.
                let overshoot = traj.pop().unwrap_or(PhaseStep { s, sd });
                let back = *traj.last().unwrap_or(&overshoot);
                let (mut before, mut before_sd) = (back.s, back.sd);
                let (mut after, mut after_sd) = (overshoot.s, overshoot.sd);
                let mut follow = lim.can_follow_velocity_curve(&lim.at(before));
                while after - before > EPS {
                    let mid = 0.5 * (before + after);
                    let mut mid_sd = 0.5 * (before_sd + after_sd);
                    let pm = lim.at(mid);
                    let vm = lim.velocity_limit(&pm);
                    if mid_sd > vm && follow {
                        mid_sd = vm;
                    }
                    if !lim.below_acceleration_curve(&pm, mid_sd) || mid_sd > vm {
                        after = mid;
                        after_sd = mid_sd;
                    } else {
                        before = mid;
                        before_sd = mid_sd;
                        follow = lim.can_follow_velocity_curve(&pm);
                    }
                }
                traj.push(PhaseStep { s: before, sd: before_sd });
                let pa = lim.at(after);
                let pb = lim.at(before);
                if !lim.below_acceleration_curve(&pa, lim.velocity_limit(&pa)) {
                    // The acceleration limit curve is the lower one at `after`.
                    if next_disc.is_some_and(|d| after > d)
                        || lim.path_acceleration(&pb, before_sd, true) / before_sd
                            > lim.acceleration_max_path_velocity_deriv(before)
                    {
                        return Ok(false);
                    }
                } else if lim.path_acceleration(&pb, before_sd, false) / before_sd
                    > lim.velocity_limit_deriv(&pb)
                {
                    return Ok(false);
                }
            }
        }
    }

    /// Backward integration at `s̈_min` from `(s, ṡ)` until it meets the forward profile
    /// `traj`, which is then cut there and continued by the backward profile (§V). The two
    /// meet where their chords cross in `(s, ṡ²)`, where a constant path acceleration is a
    /// straight line.
    fn integrate_backward(
        &mut self,
        traj: &mut Vec<PhaseStep>,
        mut s: f64,
        mut sd: f64,
        mut acceleration: f64,
    ) -> Result<(), IntegrationError> {
        let dt = self.time_step;
        let start_s = s;
        let path = self.lim.path;
        let mut back: Vec<PhaseStep> = Vec::new(); // reversed: back[0] is the latest point
        if traj.len() < 2 {
            return Err(IntegrationError::NoIntersection(start_s));
        }
        // `traj[i2 − 1]`, `traj[i2]`: the forward profile's step that the backward one is
        // checked against (the reference's `start1`, `start2`).
        let mut i2 = traj.len() - 1;
        let mut slope = 0.0; // d(ṡ²)/ds of the latest backward step
        loop {
            let i1 = i2 - 1;
            if i1 == 0 && s < 0.0 {
                return Err(IntegrationError::NoIntersection(start_s));
            }
            if traj[i1].s <= s {
                self.spend()?;
                back.push(PhaseStep { s, sd });
                let front = PhaseStep { s, sd };
                // The segment the step runs on: the one ending at or after `s`.
                let j = path.segments.partition_point(|seg| seg.start < front.s).saturating_sub(1);
                let seg_start = path.segments[j].start;
                if let Some(line) = self.lines[j]
                    && front.s - seg_start > EPS
                {
                    // A straight segment in closed form, back to its start.
                    s = seg_start;
                    sd = (front.sd * front.sd + 2.0 * line.acceleration * (front.s - seg_start)).sqrt();
                    acceleration = self.lim.min_max_path_acceleration(s - EPS, sd, false);
                } else {
                    // A step is cut where it crosses a discontinuity of the curvature, as the
                    // forward integration's are: the deceleration of one segment must not be
                    // applied on the next (the reference implementation does not cut here, and
                    // overshoots the acceleration limits by up to 2× for one step before a blend).
                    let k = path.segments.partition_point(|seg| seg.start < front.s - EPS).saturating_sub(1);
                    let b = path.segments[k].start;
                    // The deceleration holds at the step's earlier end too (as forward).
                    let bound = if k > 0 { b } else { f64::NEG_INFINITY };
                    let h;
                    (acceleration, h) = self.lim.step(front.s, front.sd, acceleration, dt, bound, false);
                    sd -= h * acceleration;
                    s -= h * 0.5 * (sd + front.sd);
                    if k > 0 && b > s {
                        // On the same constant path acceleration: `ṡ²` is linear in `s`.
                        sd = (front.sd * front.sd + 2.0 * acceleration * (b - front.s)).max(0.0).sqrt();
                        s = b;
                        acceleration = self.lim.min_max_path_acceleration(b - EPS, sd, false);
                    } else {
                        acceleration = self.lim.min_max_path_acceleration(s, sd, false);
                    }
                }
                slope = (front.sd * front.sd - sd * sd) / (front.s - s);
                if sd < 0.0 || sd.is_nan() {
                    return Err(IntegrationError::NegativeVelocity(s));
                }
            } else {
                if i1 == 0 {
                    return Err(IntegrationError::NoIntersection(start_s));
                }
                i2 -= 1;
            }
            let (p1, p2) = (traj[i2 - 1], traj[i2]);
            let front = *back.last().unwrap_or(&PhaseStep { s, sd });
            let (x1, x2, x) = (p1.sd * p1.sd, p2.sd * p2.sd, sd * sd);
            let start_slope = (x2 - x1) / (p2.s - p1.s);
            let sigma = (x1 - x + slope * s - start_slope * p1.s) / (slope - start_slope);
            if p1.s.max(s) - EPS <= sigma && sigma <= EPS + p2.s.min(front.s) {
                let x_sigma = (x1 + start_slope * (sigma - p1.s)).max(0.0);
                traj.truncate(i2);
                traj.push(PhaseStep { s: sigma, sd: x_sigma.sqrt() });
                traj.extend(back.iter().rev());
                return Ok(());
            }
        }
    }
}

/// The time-optimal phase-plane profile of `piece` from rest to rest under `vmax` \[rad/s\] and
/// `amax` \[rad/s²\] (every entry positive), integrated at `time_step` \[s\] on arcs (straight
/// segments in closed form), with at most `max_steps` integration and scan steps. The profile
/// starts at `(0, 0)` and ends at `(length, 0)`.
pub fn time_piece<const N: usize>(
    piece: &PathPiece<N>,
    vmax: &[f64; N],
    amax: &[f64; N],
    time_step: f64,
    max_steps: usize,
) -> Result<Vec<PhaseStep>, IntegrationError> {
    if piece.length <= 0.0 {
        return Ok(vec![PhaseStep { s: 0.0, sd: 0.0 }]);
    }
    let mut it = Integrator::new(Limits { path: piece, vmax, amax }, time_step, max_steps);
    let over = |e: IntegrationError| match e {
        IntegrationError::TooManySteps(_) => IntegrationError::TooManySteps(max_steps),
        other => other,
    };
    let mut traj = vec![PhaseStep { s: 0.0, sd: 0.0 }];
    let mut after = it.lim.min_max_path_acceleration(0.0, 0.0, true);
    loop {
        if it.integrate_forward(&mut traj, after).map_err(over)? {
            break;
        }
        let s = traj.last().map_or(0.0, |p| p.s);
        let Some((sw, before, next_after)) = it.next_switching_point(s).map_err(over)? else { break };
        after = next_after;
        it.integrate_backward(&mut traj, sw.s, sw.sd, before).map_err(over)?;
    }
    let before = it.lim.min_max_path_acceleration(piece.length, 0.0, false);
    it.integrate_backward(&mut traj, piece.length, 0.0, before).map_err(over)?;
    Ok(traj)
}
