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
//! 1e-6 tolerance `EPS`, the 1e-3 scan step of the velocity switching-point search, bisection
//! at the limit curves), so that the tests reproduce MoveIt's published numbers. The result is a
//! list of phase-plane points `(s, ṡ)` joined by constant path accelerations: timing them gives
//! `t`, and any `t` is sampled exactly ([`super::time_optimal::PhaseProfile`]).

use super::kunz_stilman_path::{PathPiece, PathPoint};

/// The reference implementation's tolerance on `s` \[rad\].
const EPS: f64 = 1e-6;
/// The scan step of the velocity switching-point search \[rad of arc length\].
const SCAN_STEP: f64 = 1e-3;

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

    /// `s̈_max` (`max`) or `s̈_min` at `(s, ṡ)`, eq. 22.
    fn min_max_path_acceleration(&self, s: f64, sd: f64, max: bool) -> f64 {
        let p = self.at(s);
        let factor = if max { 1.0 } else { -1.0 };
        let mut best = f64::MAX;
        for k in 0..N {
            if p.dq[k] != 0.0 {
                best = best.min(self.amax[k] / p.dq[k].abs() - factor * p.ddq[k] * sd * sd / p.dq[k]);
            }
        }
        factor * best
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
        let p = self.at(s);
        (0..N).map(|k| self.vmax[k] / p.dq[k].abs()).fold(f64::INFINITY, f64::min)
    }

    /// `d ṡ_max^acc / ds` by central differences.
    fn acceleration_max_path_velocity_deriv(&self, s: f64) -> f64 {
        (self.acceleration_max_path_velocity(s + EPS) - self.acceleration_max_path_velocity(s - EPS))
            / (2.0 * EPS)
    }

    /// `d ṡ_max^vel / ds` of the active joint, `−V_k f″_k / (f′_k |f′_k|)`, eq. 42.
    fn velocity_max_path_velocity_deriv(&self, s: f64) -> f64 {
        let p = self.at(s);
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
}

/// The integrator's state: the profile so far and its budget.
struct Integrator<'a, const N: usize> {
    lim: Limits<'a, N>,
    time_step: f64,
    steps_left: usize,
}

impl<const N: usize> Integrator<'_, N> {
    fn spend(&mut self) -> Result<(), IntegrationError> {
        if self.steps_left == 0 {
            return Err(IntegrationError::TooManySteps(0));
        }
        self.steps_left -= 1;
        Ok(())
    }

    /// The next switching point after `s` on either limit curve (§VI), with the path
    /// accelerations before and after it; `None` at the end of the path.
    fn next_switching_point(&mut self, s: f64) -> Result<Option<(PhaseStep, f64, f64)>, IntegrationError> {
        let mut acc = PhaseStep { s, sd: 0.0 };
        let mut acc_result;
        loop {
            acc_result = self.next_acceleration_switching_point(acc.s);
            match acc_result {
                Some((p, _, _)) => {
                    acc = p;
                    if acc.sd <= self.lim.velocity_max_path_velocity(acc.s) {
                        break;
                    }
                }
                None => break,
            }
        }
        let mut vel = PhaseStep { s, sd: 0.0 };
        let mut vel_result;
        loop {
            vel_result = self.next_velocity_switching_point(vel.s)?;
            match vel_result {
                Some((p, _, _)) => {
                    vel = p;
                    let over = vel.sd > self.lim.acceleration_max_path_velocity(vel.s - EPS)
                        || vel.sd > self.lim.acceleration_max_path_velocity(vel.s + EPS);
                    if !(vel.s <= acc.s && over) {
                        break;
                    }
                }
                None => break,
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
    fn next_acceleration_switching_point(&self, s: f64) -> Option<(PhaseStep, f64, f64)> {
        let lim = &self.lim;
        let mut sw = s;
        loop {
            let (p, discontinuity) = lim.path.next_switching_point(sw);
            sw = p;
            if sw > lim.path.length - EPS {
                return None;
            }
            if discontinuity {
                let before = lim.acceleration_max_path_velocity(sw - EPS);
                let after = lim.acceleration_max_path_velocity(sw + EPS);
                let sd = before.min(after);
                let before_acc = lim.min_max_path_acceleration(sw - EPS, sd, false);
                let after_acc = lim.min_max_path_acceleration(sw + EPS, sd, true);
                if (before > after
                    || lim.min_max_phase_slope(sw - EPS, sd, false)
                        > lim.acceleration_max_path_velocity_deriv(sw - 2.0 * EPS))
                    && (before < after
                        || lim.min_max_phase_slope(sw + EPS, sd, true)
                            < lim.acceleration_max_path_velocity_deriv(sw + 2.0 * EPS))
                {
                    return Some((PhaseStep { s: sw, sd }, before_acc, after_acc));
                }
            } else {
                let sd = lim.acceleration_max_path_velocity(sw);
                if lim.acceleration_max_path_velocity_deriv(sw - EPS) < 0.0
                    && lim.acceleration_max_path_velocity_deriv(sw + EPS) > 0.0
                {
                    return Some((PhaseStep { s: sw, sd }, 0.0, 0.0));
                }
            }
        }
    }

    /// The next switching point on the velocity limit curve after `s` (eq. 42–43): where the
    /// slowest deceleration's slope crosses the curve's slope from below, found by a scan at
    /// [`SCAN_STEP`] and bisection to [`EPS`]. Straight segments (zero curvature, so constant
    /// curve and negative slope) hold none and are skipped.
    fn next_velocity_switching_point(
        &mut self,
        s: f64,
    ) -> Result<Option<(PhaseStep, f64, f64)>, IntegrationError> {
        let lim = &self.lim;
        let path = lim.path;
        let crosses = |s: f64| {
            lim.min_max_phase_slope(s, lim.velocity_max_path_velocity(s), false)
                >= lim.velocity_max_path_velocity_deriv(s)
        };
        let above = |s: f64| {
            lim.min_max_phase_slope(s, lim.velocity_max_path_velocity(s), false)
                > lim.velocity_max_path_velocity_deriv(s)
        };
        let mut start = false;
        let mut pos = s - SCAN_STEP;
        loop {
            pos += SCAN_STEP;
            if !start {
                // Skip straight segments: nothing starts there.
                let seg = &path.segments[path.segment_index(pos)];
                if matches!(seg.shape, super::kunz_stilman_path::Shape::Linear { .. }) && pos < path.length {
                    let next = seg.start + seg.length;
                    if next > pos {
                        pos += ((next - pos) / SCAN_STEP).floor() * SCAN_STEP;
                    }
                }
            }
            if self.steps_left == 0 {
                return Err(IntegrationError::TooManySteps(0));
            }
            self.steps_left -= 1;
            if crosses(pos) {
                start = true;
            }
            if !((!start || above(pos)) && pos < path.length) {
                break;
            }
        }
        if pos >= path.length {
            return Ok(None);
        }
        let mut before = pos - SCAN_STEP;
        let mut after = pos;
        while after - before > EPS {
            let mid = 0.5 * (before + after);
            if above(mid) {
                before = mid;
            } else {
                after = mid;
            }
        }
        let before_acc = lim.min_max_path_acceleration(before, lim.velocity_max_path_velocity(before), false);
        let after_acc = lim.min_max_path_acceleration(after, lim.velocity_max_path_velocity(after), true);
        Ok(Some((PhaseStep { s: after, sd: lim.velocity_max_path_velocity(after) }, before_acc, after_acc)))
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
        loop {
            self.spend()?;
            let lim = &self.lim;
            let path = lim.path;
            // The next discontinuity after s.
            let first = path.switching_points.partition_point(|p| p.0 <= s);
            let next_disc = path.switching_points[first..].iter().find(|p| p.1).map(|p| p.0);
            let (old_s, old_sd) = (s, sd);
            sd += dt * acceleration;
            s += dt * 0.5 * (old_sd + sd);
            if let Some(d) = next_disc
                && s > d
            {
                // A step landing just past a discontinuity is merged with the next one (a
                // near-duplicate point would follow otherwise).
                if s - d < EPS {
                    continue;
                }
                sd = old_sd + (d - old_s) * (sd - old_sd) / (s - old_s);
                s = d;
            }
            if s > path.length {
                traj.push(PhaseStep { s, sd });
                return Ok(true);
            } else if sd < 0.0 {
                return Err(IntegrationError::NegativeVelocity(s));
            }
            if sd > lim.velocity_max_path_velocity(s)
                && lim.min_max_phase_slope(old_s, lim.velocity_max_path_velocity(old_s), false)
                    <= lim.velocity_max_path_velocity_deriv(old_s)
            {
                sd = lim.velocity_max_path_velocity(s);
            }
            traj.push(PhaseStep { s, sd });
            acceleration = lim.min_max_path_acceleration(s, sd, true);
            if sd > lim.acceleration_max_path_velocity(s) || sd > lim.velocity_max_path_velocity(s) {
                // Find the crossing of the limit curve more accurately by bisection.
                let overshoot = traj.pop().unwrap_or(PhaseStep { s, sd });
                let back = *traj.last().unwrap_or(&overshoot);
                let (mut before, mut before_sd) = (back.s, back.sd);
                let (mut after, mut after_sd) = (overshoot.s, overshoot.sd);
                while after - before > EPS {
                    let mid = 0.5 * (before + after);
                    let mut mid_sd = 0.5 * (before_sd + after_sd);
                    if mid_sd > lim.velocity_max_path_velocity(mid)
                        && lim.min_max_phase_slope(before, lim.velocity_max_path_velocity(before), false)
                            <= lim.velocity_max_path_velocity_deriv(before)
                    {
                        mid_sd = lim.velocity_max_path_velocity(mid);
                    }
                    if mid_sd > lim.acceleration_max_path_velocity(mid)
                        || mid_sd > lim.velocity_max_path_velocity(mid)
                    {
                        after = mid;
                        after_sd = mid_sd;
                    } else {
                        before = mid;
                        before_sd = mid_sd;
                    }
                }
                traj.push(PhaseStep { s: before, sd: before_sd });
                if lim.acceleration_max_path_velocity(after) < lim.velocity_max_path_velocity(after) {
                    if next_disc.is_some_and(|d| after > d)
                        || lim.min_max_phase_slope(before, before_sd, true)
                            > lim.acceleration_max_path_velocity_deriv(before)
                    {
                        return Ok(false);
                    }
                } else if lim.min_max_phase_slope(before, before_sd, false)
                    > lim.velocity_max_path_velocity_deriv(before)
                {
                    return Ok(false);
                }
            }
        }
    }

    /// Backward integration at `s̈_min` from `(s, ṡ)` until it meets the forward profile
    /// `traj`, which is then cut there and continued by the backward profile (§V).
    fn integrate_backward(
        &mut self,
        traj: &mut Vec<PhaseStep>,
        mut s: f64,
        mut sd: f64,
        mut acceleration: f64,
    ) -> Result<(), IntegrationError> {
        let dt = self.time_step;
        let start_s = s;
        let mut back: Vec<PhaseStep> = Vec::new(); // reversed: back[0] is the latest point
        if traj.len() < 2 {
            return Err(IntegrationError::NoIntersection(start_s));
        }
        // `traj[i2 − 1]`, `traj[i2]`: the forward profile's step that the backward one is
        // checked against (the reference's `start1`, `start2`).
        let mut i2 = traj.len() - 1;
        let mut slope = 0.0;
        loop {
            let i1 = i2 - 1;
            if i1 == 0 && s < 0.0 {
                return Err(IntegrationError::NoIntersection(start_s));
            }
            if traj[i1].s <= s {
                self.spend()?;
                back.push(PhaseStep { s, sd });
                let front = *back.last().unwrap_or(&PhaseStep { s, sd });
                sd -= dt * acceleration;
                s -= dt * 0.5 * (sd + front.sd);
                // A step is cut where it crosses a discontinuity of the curvature, as the forward
                // integration's are: the deceleration of one segment must not be applied on the
                // next (the reference implementation does not cut here, and overshoots the
                // acceleration limits by up to 2× for one step before a blend).
                let path = self.lim.path;
                let first = path.switching_points.partition_point(|p| p.0 <= s);
                let crossed = path.switching_points[first..]
                    .iter()
                    .take_while(|p| p.0 < front.s - EPS)
                    .filter(|p| p.1)
                    .last()
                    .map(|p| p.0);
                match crossed {
                    Some(d) => {
                        sd = front.sd + (d - front.s) * (sd - front.sd) / (s - front.s);
                        s = d;
                        acceleration = self.lim.min_max_path_acceleration(d - EPS, sd, false);
                    }
                    None => acceleration = self.lim.min_max_path_acceleration(s, sd, false),
                }
                slope = (front.sd - sd) / (front.s - s);
                if sd < 0.0 {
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
            let start_slope = (p2.sd - p1.sd) / (p2.s - p1.s);
            let x = (p1.sd - sd + slope * s - start_slope * p1.s) / (slope - start_slope);
            if p1.s.max(s) - EPS <= x && x <= EPS + p2.s.min(front.s) {
                let x_sd = p1.sd + start_slope * (x - p1.s);
                traj.truncate(i2);
                traj.push(PhaseStep { s: x, sd: x_sd });
                traj.extend(back.iter().rev());
                return Ok(());
            }
        }
    }
}

/// The time-optimal phase-plane profile of `piece` from rest to rest under `vmax` \[rad/s\] and
/// `amax` \[rad/s²\] (every entry positive), integrated at `time_step` \[s\], with at most
/// `max_steps` integration and scan steps. The profile starts at `(0, 0)` and ends at
/// `(length, 0)`.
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
    let mut it = Integrator { lim: Limits { path: piece, vmax, amax }, time_step, steps_left: max_steps };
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
