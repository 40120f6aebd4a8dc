//! Time-optimal trajectories along the blended path through waypoints, for any number of joints
//! `N` (one arm: 7; both arms as one path: 14).
//!
//! - Velocity and acceleration limits: the phase-plane method of Kunz & Stilman (RSS 2012,
//!   [`super::kunz_stilman_timing`]) on their blended path ([`super::kunz_stilman_path`]).
//! - With effort limits too: reachability analysis (TOPP-RA, Pham & Pham 2018,
//!   [`super::reachability`]) on the same path, with the rigid-body torques along it written as
//!   `τ(s) = a(s) s̈ + b(s) ṡ² + c(s)` ([`PathDynamics`]): `a = M(q) f′`,
//!   `b = M(q) f″ + C(q, f′) f′`, `c = g(q)` (gravity and payload included).
//!
//! The path is split where it cannot be blended (`max_deviation` 0, a reversal): each piece is
//! timed from rest to rest and the pieces follow each other. Both methods give a list of
//! phase-plane points `(s, ṡ)` joined by constant path accelerations ([`PhaseProfile`]), which
//! is timed by `Δt = 2Δs / (ṡ_i + ṡ_{i+1})` and sampled exactly at any `t`:
//! `q = f(s)`, `q̇ = f′ ṡ`, `q̈ = f′ s̈ + f″ ṡ²`.

use super::kunz_stilman_path::{BlendedPath, PathError, PathPiece, PathPoint, Shape};
use super::kunz_stilman_timing::{IntegrationError, time_piece};
use super::reachability::{self, ReachabilityError, Row};
use crate::dynamics::rnea::path_coefficients;
use crate::dynamics::{DynamicsModel, rnea};
use crate::model::N_JOINTS;

/// Velocity and acceleration caps of each joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits<const N: usize> {
    /// Largest speed \[rad/s\] (positive; may be infinite).
    pub velocity: [f64; N],
    /// Largest acceleration magnitude \[rad/s²\] (positive, finite).
    pub acceleration: [f64; N],
}

/// Numerical settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Integration time step of the phase-plane method \[s\].
    pub time_step: f64,
    /// Budget of integration and scan steps of the phase-plane method (bounds the cost).
    pub max_steps: usize,
    /// Grid intervals of the reachability analysis over the whole path (more on short arcs).
    pub grid_intervals: usize,
}

impl Default for Settings {
    /// 1 ms steps, at most 4 million of them, 1000 grid intervals.
    fn default() -> Self {
        Self { time_step: 1e-3, max_steps: 4_000_000, grid_intervals: 1000 }
    }
}

/// The torques along a path as `τ = a s̈ + b ṡ² + c` \[N·m\].
pub trait PathDynamics<const N: usize> {
    /// `(a, b, c)` at the path point `(q, f′, f″)`.
    fn coefficients(&self, p: &PathPoint<N>) -> ([f64; N], [f64; N], [f64; N]);
    /// Inverse dynamics `τ(q, q̇, q̈)` with gravity \[N·m\].
    fn torques(&self, q: &[f64; N], v: &[f64; N], a: &[f64; N]) -> [f64; N];
}

/// The rigid-body model of one arm (URDF inertias, gravity, payload) for [`PathDynamics`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBodyPath {
    /// The model with its gravity.
    pub model: DynamicsModel,
}

impl RigidBodyPath {
    /// Wraps `model`.
    pub fn new(model: DynamicsModel) -> Self {
        Self { model }
    }
}

impl PathDynamics<N_JOINTS> for RigidBodyPath {
    /// `a = RNEA₀(q, 0, f′)`, `b = RNEA₀(q, f′, f″)` (no gravity), `c = g(q)`, in one pass over
    /// the joint frames ([`path_coefficients`]).
    #[inline]
    fn coefficients(&self, p: &PathPoint<N_JOINTS>) -> ([f64; N_JOINTS], [f64; N_JOINTS], [f64; N_JOINTS]) {
        let [a, b, c] = path_coefficients(&self.model, &p.q, &p.dq, &p.ddq);
        (a, b, c)
    }

    fn torques(&self, q: &[f64; N_JOINTS], v: &[f64; N_JOINTS], a: &[f64; N_JOINTS]) -> [f64; N_JOINTS] {
        rnea(&self.model, q, v, a)
    }
}

/// Both arms as one 14-joint path (left s0…w2, then right s0…w2): each arm's torques from its
/// own model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BothArms {
    /// The left arm.
    pub left: RigidBodyPath,
    /// The right arm.
    pub right: RigidBodyPath,
}

fn halves(x: &[f64; 2 * N_JOINTS]) -> ([f64; N_JOINTS], [f64; N_JOINTS]) {
    (std::array::from_fn(|k| x[k]), std::array::from_fn(|k| x[N_JOINTS + k]))
}

fn join(a: [f64; N_JOINTS], b: [f64; N_JOINTS]) -> [f64; 2 * N_JOINTS] {
    std::array::from_fn(|k| if k < N_JOINTS { a[k] } else { b[k - N_JOINTS] })
}

impl PathDynamics<{ 2 * N_JOINTS }> for BothArms {
    fn coefficients(
        &self,
        p: &PathPoint<{ 2 * N_JOINTS }>,
    ) -> ([f64; 2 * N_JOINTS], [f64; 2 * N_JOINTS], [f64; 2 * N_JOINTS]) {
        let (ql, qr) = halves(&p.q);
        let (dl, dr) = halves(&p.dq);
        let (ddl, ddr) = halves(&p.ddq);
        let (al, bl, cl) = self.left.coefficients(&PathPoint { q: ql, dq: dl, ddq: ddl });
        let (ar, br, cr) = self.right.coefficients(&PathPoint { q: qr, dq: dr, ddq: ddr });
        (join(al, ar), join(bl, br), join(cl, cr))
    }

    fn torques(
        &self,
        q: &[f64; 2 * N_JOINTS],
        v: &[f64; 2 * N_JOINTS],
        a: &[f64; 2 * N_JOINTS],
    ) -> [f64; 2 * N_JOINTS] {
        let ((ql, qr), (vl, vr), (al, ar)) = (halves(q), halves(v), halves(a));
        join(self.left.torques(&ql, &vl, &al), self.right.torques(&qr, &vr, &ar))
    }
}

/// Effort limits and the dynamics they apply to.
pub struct Effort<'a, const N: usize> {
    /// The torques along the path.
    pub dynamics: &'a dyn PathDynamics<N>,
    /// Largest torque magnitude of each joint \[N·m\] (positive).
    pub limits: [f64; N],
}

/// What bounds the timing on a stretch of the trajectory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LimitKind {
    /// A joint's acceleration limit.
    Acceleration,
    /// A joint's effort limit.
    Effort,
}

/// A stretch of time during which one joint's limit is active (the timing is as fast as that
/// limit allows).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActiveLimit {
    /// Joint index.
    pub joint: usize,
    /// Which limit.
    pub kind: LimitKind,
    /// Start \[s\].
    pub from: f64,
    /// End \[s\].
    pub to: f64,
}

/// Which method timed the path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Kunz & Stilman's phase-plane integration (velocity and acceleration limits).
    PhasePlane,
    /// Pham & Pham's reachability analysis (any linear limits, torques included).
    Reachability,
}

impl Method {
    /// The name the service's answers give it.
    pub fn as_str(self) -> &'static str {
        match self {
            Method::PhasePlane => "phase_plane",
            Method::Reachability => "reachability",
        }
    }
}

/// Why no time-optimal trajectory was made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TimeOptimalError {
    /// The path itself is invalid.
    #[error(transparent)]
    Path(#[from] PathError),
    /// A velocity, acceleration or effort limit is not positive.
    #[error("the {kind} limit of joint {joint} must be positive (got {value})")]
    BadLimit {
        /// `"velocity"`, `"acceleration"` or `"effort"`.
        kind: &'static str,
        /// Joint index.
        joint: usize,
        /// The value.
        value: f64,
    },
    /// The gravity torque at rest already exceeds an effort limit somewhere on the path.
    #[error(
        "on the segment from waypoint {segment} to {next}, joint {joint}'s gravity torque at rest reaches \
         {torque:.2} N·m, above its effort limit {limit:.2} N·m",
        next = segment + 1
    )]
    StaticGravity {
        /// The polyline segment (waypoint `segment` to `segment + 1`).
        segment: usize,
        /// Joint index.
        joint: usize,
        /// Largest static torque magnitude found there \[N·m\].
        torque: f64,
        /// The limit \[N·m\].
        limit: f64,
    },
    /// The phase-plane integration failed.
    #[error(transparent)]
    Integration(#[from] IntegrationError),
    /// The limits leave no motion (e.g. a torque limit reached by gravity alone).
    #[error("the limits leave no feasible motion on the segment from waypoint {segment} to {next}", next = segment + 1)]
    Infeasible {
        /// The polyline segment.
        segment: usize,
    },
}

/// A phase-plane profile `(s_i, ṡ_i)` of one piece, with times `t_i`; constant `s̈` between.
#[derive(Clone, Debug, PartialEq)]
pub struct PhaseProfile {
    /// Arc length \[rad\], ascending.
    pub s: Vec<f64>,
    /// Path speed \[rad/s\].
    pub sd: Vec<f64>,
    /// Time from the piece's start \[s\].
    pub t: Vec<f64>,
}

impl PhaseProfile {
    /// Times the points `(s, ṡ)` (dropping repeated points).
    pub fn from_points(points: impl IntoIterator<Item = (f64, f64)>) -> Self {
        let mut p = Self { s: Vec::new(), sd: Vec::new(), t: Vec::new() };
        for (s, sd) in points {
            if let (Some(&s0), Some(&sd0), Some(&t0)) = (p.s.last(), p.sd.last(), p.t.last()) {
                let ds = s - s0;
                if ds <= 0.0 || sd + sd0 <= 0.0 {
                    continue;
                }
                p.s.push(s);
                p.sd.push(sd);
                p.t.push(t0 + ds / (0.5 * (sd + sd0)));
            } else {
                p.s.push(s);
                p.sd.push(sd);
                p.t.push(0.0);
            }
        }
        p
    }

    /// Duration \[s\].
    pub fn duration(&self) -> f64 {
        self.t.last().copied().unwrap_or(0.0)
    }

    /// `(s, ṡ, s̈)` at time `t` \[s\] from the piece's start (held at the ends).
    #[inline]
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let n = self.t.len();
        if n < 2 || t <= 0.0 {
            return (self.s.first().copied().unwrap_or(0.0), 0.0, 0.0);
        }
        if t >= self.t[n - 1] {
            return (self.s[n - 1], 0.0, 0.0);
        }
        let i = self.t.partition_point(|x| *x <= t).clamp(1, n - 1) - 1;
        let dt = self.t[i + 1] - self.t[i];
        let sdd = (self.sd[i + 1] - self.sd[i]) / dt;
        let tau = t - self.t[i];
        let s = (self.s[i] + self.sd[i] * tau + 0.5 * sdd * tau * tau).min(self.s[i + 1]);
        (s, self.sd[i] + sdd * tau, sdd)
    }

    /// The time at which the profile passes `s` \[s\].
    pub fn time_at(&self, s: f64) -> f64 {
        let n = self.s.len();
        if n < 2 || s <= self.s[0] {
            return 0.0;
        }
        if s >= self.s[n - 1] {
            return self.t[n - 1];
        }
        let i = self.s.partition_point(|x| *x <= s).clamp(1, n - 1) - 1;
        let ds = s - self.s[i];
        let a =
            (self.sd[i + 1] * self.sd[i + 1] - self.sd[i] * self.sd[i]) / (2.0 * (self.s[i + 1] - self.s[i]));
        let disc = (self.sd[i] * self.sd[i] + 2.0 * a * ds).max(0.0);
        let denom = self.sd[i] + disc.sqrt();
        self.t[i] + if denom > 0.0 { 2.0 * ds / denom } else { 0.0 }
    }
}

/// Position, velocity and acceleration of `N` joints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State<const N: usize> {
    /// Positions \[rad\].
    pub q: [f64; N],
    /// Velocities \[rad/s\].
    pub v: [f64; N],
    /// Accelerations \[rad/s²\].
    pub a: [f64; N],
}

/// A time-optimal trajectory.
#[derive(Clone, Debug, PartialEq)]
pub struct TimeOptimalTrajectory<const N: usize> {
    /// The blended path.
    pub path: BlendedPath<N>,
    /// One profile per piece.
    pub profiles: Vec<PhaseProfile>,
    /// Start time of each piece \[s\].
    pub offsets: Vec<f64>,
    /// How it was timed.
    pub method: Method,
    /// With the reachability method: where an acceleration or effort limit is active.
    pub active_limits: Vec<ActiveLimit>,
}

impl<const N: usize> TimeOptimalTrajectory<N> {
    /// Total duration \[s\].
    pub fn duration(&self) -> f64 {
        self.offsets.last().copied().unwrap_or(0.0) + self.profiles.last().map_or(0.0, |p| p.duration())
    }

    /// The state at `t` \[s\]: at rest at the first waypoint before the start and at the last one
    /// after the end; exactly the last waypoint at the end.
    pub fn sample(&self, t: f64) -> State<N> {
        let rest = |q: [f64; N]| State { q, v: [0.0; N], a: [0.0; N] };
        if t.is_nan() || t <= 0.0 {
            return rest(self.path.waypoints[0]);
        }
        if t >= self.duration() {
            return rest(*self.path.waypoints.last().unwrap_or(&[0.0; N]));
        }
        let k = self.offsets.partition_point(|o| *o <= t).saturating_sub(1);
        let (s, sd, sdd) = self.profiles[k].at(t - self.offsets[k]);
        let p = self.path.pieces[k].eval(s);
        State {
            q: p.q,
            v: std::array::from_fn(|j| p.dq[j] * sd),
            a: std::array::from_fn(|j| p.dq[j] * sdd + p.ddq[j] * sd * sd),
        }
    }

    /// The state of piece `k` at `t` \[s\] from that piece's start (at rest at its ends before
    /// and after it).
    pub fn sample_piece(&self, k: usize, t: f64) -> State<N> {
        let piece = &self.path.pieces[k];
        let (s, sd, sdd) = self.profiles[k].at(t);
        let mut p = piece.eval(s);
        if t >= self.profiles[k].duration() {
            p.q = piece.end;
        }
        State {
            q: p.q,
            v: std::array::from_fn(|j| p.dq[j] * sd),
            a: std::array::from_fn(|j| p.dq[j] * sdd + p.ddq[j] * sd * sd),
        }
    }

    /// A bound on each joint's speed over the whole trajectory \[rad/s\]: per segment of the
    /// path, the largest path speed `ṡ` there (between profile points `ṡ` is monotone, so the
    /// points inside and the two around it bound it) times the largest `|f′_k|` on it (`|u_k|`
    /// on a line, `√(x_k² + y_k²)` on an arc).
    pub fn joint_speed_bound(&self) -> [f64; N] {
        let mut out = [0.0f64; N];
        for (piece, profile) in self.path.pieces.iter().zip(&self.profiles) {
            let n = profile.s.len();
            for seg in &piece.segments {
                let (a, b) = (seg.start, seg.start + seg.length);
                let lo = profile.s.partition_point(|x| *x < a).saturating_sub(1);
                let hi = (profile.s.partition_point(|x| *x <= b) + 1).min(n);
                let sd = profile.sd[lo.min(hi)..hi].iter().copied().fold(0.0, f64::max);
                for k in 0..N {
                    let tangent = match &seg.shape {
                        Shape::Linear { unit, .. } => unit[k].abs(),
                        Shape::Circular { x, y, .. } => x[k].hypot(y[k]),
                    };
                    out[k] = out[k].max(sd * tangent * (1.0 + 1e-9));
                }
            }
        }
        out
    }

    /// The polyline segment (waypoint `i` to `i + 1`) that the trajectory is on at `t` \[s\].
    pub fn segment_at(&self, t: f64) -> usize {
        if t.is_nan() || t <= 0.0 {
            return self.path.pieces[0].polyline_segment(0.0);
        }
        let k = self.offsets.partition_point(|o| *o <= t).saturating_sub(1);
        let (s, _, _) = self.profiles[k].at(t - self.offsets[k]);
        self.path.pieces[k].polyline_segment(s)
    }

    /// When the trajectory passes closest to each waypoint \[s\].
    pub fn waypoint_times(&self) -> Vec<f64> {
        self.path
            .waypoint_points
            .iter()
            .map(|w| self.offsets[w.piece] + self.profiles[w.piece].time_at(w.s))
            .collect()
    }
}

fn check_limits<const N: usize>(
    limits: &Limits<N>,
    effort: Option<&[f64; N]>,
) -> Result<(), TimeOptimalError> {
    let bad = |kind, joint, value: f64| TimeOptimalError::BadLimit { kind, joint, value };
    for k in 0..N {
        if limits.velocity[k].is_nan() || limits.velocity[k] <= 0.0 {
            return Err(bad("velocity", k, limits.velocity[k]));
        }
        if !(limits.acceleration[k] > 0.0 && limits.acceleration[k].is_finite()) {
            return Err(bad("acceleration", k, limits.acceleration[k]));
        }
        if let Some(e) = effort
            && (e[k].is_nan() || e[k] <= 0.0)
        {
            return Err(bad("effort", k, e[k]));
        }
    }
    Ok(())
}

/// The time-optimal trajectory through `waypoints` with blends of at most `max_deviation`
/// \[rad\], under `limits`, by the phase-plane method.
pub fn time_optimal<const N: usize>(
    waypoints: &[[f64; N]],
    max_deviation: f64,
    limits: &Limits<N>,
    settings: &Settings,
) -> Result<TimeOptimalTrajectory<N>, TimeOptimalError> {
    check_limits(limits, None)?;
    let path = BlendedPath::new(waypoints, max_deviation)?;
    let mut profiles = Vec::with_capacity(path.pieces.len());
    let mut budget = settings.max_steps;
    for piece in &path.pieces {
        let steps = time_piece(piece, &limits.velocity, &limits.acceleration, settings.time_step, budget)?;
        budget = budget.saturating_sub(steps.len());
        // The last point is exactly the end of the piece, at rest.
        let n = steps.len();
        profiles.push(PhaseProfile::from_points(
            steps
                .iter()
                .enumerate()
                .map(|(i, p)| if i + 1 == n { (piece.length, 0.0) } else { (p.s.min(piece.length), p.sd) }),
        ));
    }
    Ok(assemble(path, profiles, Method::PhasePlane, Vec::new()))
}

fn assemble<const N: usize>(
    path: BlendedPath<N>,
    profiles: Vec<PhaseProfile>,
    method: Method,
    active_limits: Vec<ActiveLimit>,
) -> TimeOptimalTrajectory<N> {
    let mut offsets = Vec::with_capacity(profiles.len());
    let mut t = 0.0;
    for p in &profiles {
        offsets.push(t);
        t += p.duration();
    }
    TimeOptimalTrajectory { path, profiles, offsets, method, active_limits }
}

/// The grid of one piece: every segment boundary, and `≈ length/h` intervals per segment (at
/// least one per 0.05 rad of an arc's turn).
fn grid_of<const N: usize>(piece: &PathPiece<N>, h: f64) -> Vec<f64> {
    let mut grid = vec![0.0];
    for seg in &piece.segments {
        let mut n = (seg.length / h).ceil().max(1.0);
        if let Shape::Circular { radius, .. } = seg.shape {
            n = n.max((seg.length / radius / 0.05).ceil());
        }
        let n = n as usize;
        for j in 1..=n {
            grid.push(if j == n {
                seg.start + seg.length
            } else {
                seg.start + seg.length * j as f64 / n as f64
            });
        }
    }
    if let Some(last) = grid.last_mut() {
        *last = piece.length;
    }
    grid.dedup_by(|a, b| *a - *b <= 1e-12);
    grid
}

/// The static gravity check: the largest `|c_k(s)|` on each polyline segment against the effort
/// limits, on `grid`.
fn check_static_gravity<const N: usize>(
    piece: &PathPiece<N>,
    grid: &[f64],
    c: &[[f64; N]],
    effort: &[f64; N],
) -> Result<(), TimeOptimalError> {
    // The first segment where a static torque is over its limit, and the worst one there.
    let over = |ci: &[f64; N]| {
        (0..N)
            .filter(|&k| ci[k].abs() > effort[k])
            .max_by(|&a, &b| (c_ratio(ci, effort, a)).total_cmp(&c_ratio(ci, effort, b)))
    };
    let mut worst: Option<(usize, usize, f64)> = None;
    for (s, ci) in grid.iter().zip(c) {
        let segment = piece.polyline_segment(*s);
        if worst.is_some_and(|w| w.0 != segment) {
            break;
        }
        if let Some(k) = over(ci)
            && worst.is_none_or(|w| ci[k].abs() / effort[k] > w.2 / effort[w.1])
        {
            worst = Some((segment, k, ci[k].abs()));
        }
    }
    match worst {
        Some((segment, joint, torque)) => {
            Err(TimeOptimalError::StaticGravity { segment, joint, torque, limit: effort[joint] })
        }
        None => Ok(()),
    }
}

fn c_ratio<const N: usize>(c: &[f64; N], effort: &[f64; N], k: usize) -> f64 {
    c[k].abs() / effort[k]
}

/// The reachability problem of one piece: velocity caps as `x_max`, acceleration (and effort)
/// rows at both ends of every interval. Returns it with each row's `(joint, kind)` and the
/// gravity torques `c` at the grid points.
fn piece_problem<const N: usize>(
    piece: &PathPiece<N>,
    grid: Vec<f64>,
    limits: &Limits<N>,
    effort: Option<&Effort<'_, N>>,
) -> (reachability::Problem, Vec<(usize, LimitKind)>, Vec<[f64; N]>) {
    let m = grid.len() - 1;
    let per_point = N * if effort.is_some() { 2 } else { 1 };
    let mut rows = Vec::with_capacity(m * 2 * per_point);
    let mut tags = Vec::with_capacity(m * 2 * per_point);
    let mut ranges = Vec::with_capacity(m);
    let mut x_max = vec![f64::INFINITY; m + 1];
    let mut gravity = Vec::with_capacity(if effort.is_some() { m + 1 } else { 0 });
    let x_cap = |p: &PathPoint<N>| {
        (0..N).map(|k| (limits.velocity[k] / p.dq[k].abs()).powi(2)).fold(f64::INFINITY, f64::min)
    };
    let boundaries: Vec<f64> = piece.segments.iter().map(|s| s.start).collect();
    let is_boundary = |s: f64| boundaries.binary_search_by(|b| b.total_cmp(&s)).is_ok();
    // Coefficients at the right side of grid point i (start of interval i) and the left side
    // of i + 1 (its end); they differ only at segment boundaries.
    let coeffs = |p: &PathPoint<N>| effort.map(|e| e.dynamics.coefficients(p));
    let mut right = piece.eval(grid[0]);
    let mut right_c = coeffs(&right);
    if let Some((_, _, c)) = &right_c {
        gravity.push(*c);
    }
    x_max[0] = x_cap(&right);
    for i in 0..m {
        let delta = grid[i + 1] - grid[i];
        let start = rows.len();
        let push_point = |rows: &mut Vec<Row>,
                          tags: &mut Vec<_>,
                          p: &PathPoint<N>,
                          c: &Option<([f64; N], [f64; N], [f64; N])>,
                          at_end: bool| {
            // At the end: x_{i+1} = x_i + 2Δu, so a·u + b·x_{i+1} = (a + 2Δb)·u + b·x_i.
            let e = if at_end { 2.0 * delta } else { 0.0 };
            for k in 0..N {
                let (a, b) = (p.dq[k], p.ddq[k]);
                rows.push(Row { a: a + e * b, b, lo: -limits.acceleration[k], hi: limits.acceleration[k] });
                tags.push((k, LimitKind::Acceleration));
            }
            if let (Some(eff), Some((a, b, cc))) = (effort, c) {
                for k in 0..N {
                    rows.push(Row {
                        a: a[k] + e * b[k],
                        b: b[k],
                        lo: -eff.limits[k] - cc[k],
                        hi: eff.limits[k] - cc[k],
                    });
                    tags.push((k, LimitKind::Effort));
                }
            }
        };
        push_point(&mut rows, &mut tags, &right, &right_c, false);
        let s1 = grid[i + 1];
        let (left, left_c, next_right, next_right_c) = if is_boundary(s1) && i + 1 < m {
            let l = piece.eval_left(s1);
            let lc = coeffs(&l);
            let r = piece.eval(s1);
            let rc = coeffs(&r);
            (l, lc, r, rc)
        } else {
            let r = if i + 1 == m { piece.eval_left(s1) } else { piece.eval(s1) };
            let rc = coeffs(&r);
            (r, rc, r, rc)
        };
        push_point(&mut rows, &mut tags, &left, &left_c, true);
        ranges.push(start..rows.len());
        x_max[i + 1] = x_cap(&left).min(x_cap(&next_right));
        if let Some((_, _, c)) = &next_right_c {
            gravity.push(*c);
        }
        right = next_right;
        right_c = next_right_c;
    }
    (reachability::Problem { grid, x_max, rows, row_ranges: ranges }, tags, gravity)
}

/// The time-optimal trajectory under velocity, acceleration and (when given) effort limits, by
/// reachability analysis on a grid of about `settings.grid_intervals` intervals. With effort
/// limits the static gravity torque is checked first: where it already exceeds a limit the
/// answer is [`TimeOptimalError::StaticGravity`] naming the segment.
pub fn time_optimal_reachability<const N: usize>(
    waypoints: &[[f64; N]],
    max_deviation: f64,
    limits: &Limits<N>,
    effort: Option<&Effort<'_, N>>,
    settings: &Settings,
) -> Result<TimeOptimalTrajectory<N>, TimeOptimalError> {
    check_limits(limits, effort.map(|e| &e.limits))?;
    let path = BlendedPath::new(waypoints, max_deviation)?;
    let h = (path.length() / settings.grid_intervals.max(1) as f64).max(1e-9);
    let mut profiles = Vec::with_capacity(path.pieces.len());
    let mut stretches: Vec<(usize, LimitKind, usize, f64, f64)> = Vec::new(); // (joint, kind, piece, s0, s1)
    for (pi, piece) in path.pieces.iter().enumerate() {
        if piece.length <= 0.0 {
            profiles.push(PhaseProfile::from_points([(0.0, 0.0)]));
            continue;
        }
        let grid = grid_of(piece, h);
        let (problem, tags, gravity) = piece_problem(piece, grid, limits, effort);
        if let Some(e) = effort {
            check_static_gravity(piece, &problem.grid, &gravity, &e.limits)?;
        }
        let sol = reachability::solve(&problem).map_err(|e| match e {
            ReachabilityError::Infeasible { s, .. } => {
                TimeOptimalError::Infeasible { segment: piece.polyline_segment(s) }
            }
            ReachabilityError::Malformed => TimeOptimalError::Infeasible { segment: 0 },
        })?;
        // Active rows: within 1e-6 (relative) of a bound at the chosen (u, x).
        for (i, range) in problem.row_ranges.iter().enumerate() {
            for r in range.clone() {
                let row = &problem.rows[r];
                let v = row.a * sol.u[i] + row.b * sol.x[i];
                let tol = 1e-6 * (1.0 + row.hi.abs().max(row.lo.abs()));
                if (v - row.hi).abs() <= tol || (v - row.lo).abs() <= tol {
                    let (joint, kind) = tags[r];
                    let (s0, s1) = (problem.grid[i], problem.grid[i + 1]);
                    match stretches.iter_mut().rev().find(|x| x.0 == joint && x.1 == kind && x.2 == pi) {
                        Some(x) if (x.4 - s0).abs() <= 1e-12 => x.4 = s1,
                        _ => stretches.push((joint, kind, pi, s0, s1)),
                    }
                }
            }
        }
        profiles.push(PhaseProfile::from_points(
            problem.grid.iter().zip(&sol.x).map(|(s, x)| (*s, x.max(0.0).sqrt())),
        ));
    }
    let mut tr = assemble(path, profiles, Method::Reachability, Vec::new());
    tr.active_limits = stretches
        .into_iter()
        .map(|(joint, kind, pi, s0, s1)| ActiveLimit {
            joint,
            kind,
            from: tr.offsets[pi] + tr.profiles[pi].time_at(s0),
            to: tr.offsets[pi] + tr.profiles[pi].time_at(s1),
        })
        .collect();
    tr.active_limits.sort_by(|a, b| a.joint.cmp(&b.joint).then(a.from.total_cmp(&b.from)));
    Ok(tr)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::gravity_torques;
    use crate::math::Vec3;
    use crate::model::Robot;
    use crate::trajectory::kunz_stilman_path::distance_to_polyline;

    /// moveit2 `test_time_optimal_trajectory_generation.cpp`, test 1: two waypoints, 10 s
    /// integration steps (as there), duration 40.080256821829849 s.
    #[test]
    fn reproduces_moveit_totg_test_1() {
        let w = [[1424.0, 984.999694824219, 2126.0, 0.0], [1423.0, 985.000244140625, 2126.0, 0.0]];
        let limits = Limits { velocity: [1.3, 0.67, 0.67, 0.5], acceleration: [0.00249; 4] };
        let settings = Settings { time_step: 10.0, ..Settings::default() };
        let tr = time_optimal(&w, 100.0, &limits, &settings).unwrap();
        #[allow(clippy::excessive_precision)]
        let expect = 40.080256821829849;
        assert!((tr.duration() / expect - 1.0).abs() < 1e-3, "{} vs {expect}", tr.duration());
    }

    /// Tests 2 and 3: five waypoints, max deviation 100, duration 1919.5597888812974 s (test 3
    /// integrates at the default 1 ms step, as here; we match it to the last digit or so).
    #[test]
    fn reproduces_moveit_totg_test_2() {
        let w = [
            [1427.0, 368.0, 690.0, 90.0],
            [1427.0, 368.0, 790.0, 90.0],
            [952.499938964844, 433.0, 1051.0, 90.0],
            [452.5, 533.0, 1051.0, 90.0],
            [452.5, 533.0, 951.0, 90.0],
        ];
        let limits = Limits { velocity: [1.3, 0.67, 0.67, 0.5], acceleration: [0.002; 4] };
        let tr = time_optimal(&w, 100.0, &limits, &Settings::default()).unwrap();
        let expect = 1919.5597888812974;
        // Within 2e-8: the reference's steps keep to the limits at their starts only, ours at
        // both ends (a hair slower on its arcs).
        assert!((tr.duration() / expect - 1.0).abs() < 3e-8, "{} vs {expect}", tr.duration());
        // Coarser steps move it a little (at 10 s, MoveIt's test 2 step, we are 0.13 % longer;
        // at 0.1 s within 0.001 %).
        let coarse =
            time_optimal(&w, 100.0, &limits, &Settings { time_step: 0.1, ..Settings::default() }).unwrap();
        assert!((coarse.duration() / expect - 1.0).abs() < 1e-3, "{}", coarse.duration());
    }

    /// The closed form of stopping at every waypoint: per segment of length `L` with path caps
    /// `v = min V_k/|u_k|`, `a = min A_k/|u_k|`, a trapezoid `L/v + v/a` or a triangle `2√(L/a)`.
    fn stop_at_every_waypoint<const N: usize>(w: &[[f64; N]], lim: &Limits<N>) -> f64 {
        w.windows(2)
            .map(|p| {
                let d: [f64; N] = std::array::from_fn(|k| p[1][k] - p[0][k]);
                let l = d.iter().map(|x| x * x).sum::<f64>().sqrt();
                if l == 0.0 {
                    return 0.0;
                }
                let v = (0..N).map(|k| lim.velocity[k] * l / d[k].abs()).fold(f64::INFINITY, f64::min);
                let a = (0..N).map(|k| lim.acceleration[k] * l / d[k].abs()).fold(f64::INFINITY, f64::min);
                if l >= v * v / a { l / v + v / a } else { 2.0 * (l / a).sqrt() }
            })
            .sum()
    }

    fn baxter_limits() -> Limits<N_JOINTS> {
        let arm = Robot::embedded().left;
        Limits { velocity: arm.limits.map(|l| l.velocity), acceleration: [4.0; N_JOINTS] }
    }

    /// Ten waypoints inside the left arm's limits (the benchmark's path).
    pub(crate) fn ten_waypoints() -> Vec<[f64; N_JOINTS]> {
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

    /// The same with S1 lowered by 0.6 rad: the URDF's static S1 torque stays below about 33 N·m
    /// (at the first list it is already near the 50 N·m limit, see the S1-spring note).
    pub(crate) fn ten_waypoints_lowered() -> Vec<[f64; N_JOINTS]> {
        ten_waypoints()
            .into_iter()
            .map(|mut q| {
                q[1] += 0.6;
                q
            })
            .collect()
    }

    #[test]
    fn zero_deviation_equals_stopping_at_every_waypoint() {
        let w = ten_waypoints();
        let lim = baxter_limits();
        let tr = time_optimal(&w, 0.0, &lim, &Settings::default()).unwrap();
        let expect = stop_at_every_waypoint(&w, &lim);
        // Straight segments are timed in closed form: equal to rounding.
        assert!((tr.duration() / expect - 1.0).abs() < 1e-12, "{} vs {expect}", tr.duration());
        // It stops at every waypoint: at rest at each waypoint time.
        for (i, t) in tr.waypoint_times().iter().enumerate() {
            let st = tr.sample(*t);
            let d = st.q.iter().zip(&w[i]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            assert!(d < 1e-9, "waypoint {i}: {d}");
            assert!(st.v.iter().all(|v| v.abs() < 1e-9), "waypoint {i} not at rest: {:?}", st.v);
        }
        let re = time_optimal_reachability(&w, 0.0, &lim, None, &Settings::default()).unwrap();
        assert!((re.duration() / expect - 1.0).abs() < 5e-3, "{} vs {expect}", re.duration());
    }

    /// Samples every `dt` and checks the limits, the corner regions and the ends.
    fn check_samples<const N: usize>(
        tr: &TimeOptimalTrajectory<N>,
        lim: &Limits<N>,
        effort: Option<&Effort<'_, N>>,
        dt: f64,
    ) -> (f64, f64, f64) {
        let w = &tr.path.waypoints;
        let n = (tr.duration() / dt).ceil() as usize;
        let (mut worst_v, mut worst_a, mut worst_tau) = (0.0f64, 0.0f64, 0.0f64);
        for i in 0..=n {
            let t = (i as f64 * dt).min(tr.duration());
            let st = tr.sample(t);
            for k in 0..N {
                worst_v = worst_v.max(st.v[k].abs() / lim.velocity[k]);
                worst_a = worst_a.max(st.a[k].abs() / lim.acceleration[k]);
            }
            if let Some(e) = effort {
                let tau = e.dynamics.torques(&st.q, &st.v, &st.a);
                for k in 0..N {
                    worst_tau = worst_tau.max(tau[k].abs() / e.limits[k]);
                }
            }
            let d = distance_to_polyline(w, &st.q);
            assert!(d <= tr.path.max_deviation + 1e-9, "t = {t}: {d} from the polyline");
        }
        assert_eq!(tr.sample(0.0).q, w[0]);
        assert_eq!(tr.sample(tr.duration()).q, *w.last().unwrap());
        (worst_v, worst_a, worst_tau)
    }

    #[test]
    fn samples_respect_the_limits_and_the_deviation() {
        let w = ten_waypoints();
        let lim = baxter_limits();
        for dev in [0.05, 0.1, 0.5] {
            let tr = time_optimal(&w, dev, &lim, &Settings::default()).unwrap();
            let (v, a, _) = check_samples(&tr, &lim, None, 1e-3);
            assert!(v <= 1.0 + 1e-3, "δ {dev}: velocity at {v} of its limit");
            assert!(a <= 1.0 + 1e-3, "δ {dev}: acceleration at {a} of its limit");
            // Time-optimal: some limit is reached.
            assert!(v > 0.999 || a > 0.99, "δ {dev}: {v} {a}");
            // Blending is faster than stopping.
            assert!(tr.duration() < stop_at_every_waypoint(&w, &lim));
        }
    }

    #[test]
    fn both_methods_agree() {
        let w = ten_waypoints();
        let lim = baxter_limits();
        let pp = time_optimal(&w, 0.1, &lim, &Settings::default()).unwrap();
        let re = time_optimal_reachability(&w, 0.1, &lim, None, &Settings::default()).unwrap();
        let r = re.duration() / pp.duration();
        assert!((r - 1.0).abs() < 5e-3, "reachability {} vs phase plane {}", re.duration(), pp.duration());
        let (v, a, _) = check_samples(&re, &lim, None, 1e-3);
        assert!(v <= 1.0 + 1e-3 && a <= 1.0 + 1e-3, "{v} {a}");
    }

    #[test]
    fn effort_limits_hold_and_slow_the_arm() {
        let arm = Robot::embedded().left;
        let w = ten_waypoints_lowered();
        let lim = Limits { velocity: arm.limits.map(|l| l.velocity), acceleration: [20.0; N_JOINTS] };
        let payload = crate::dynamics::Payload {
            mass: 0.5,
            com_in_hand: Vec3::new(0.0, 0.0, 0.05),
            inertia_about_com: None,
        };
        let model = DynamicsModel::new(&arm).with_payload(&payload).unwrap();
        let dynamics = RigidBodyPath::new(model);
        let effort = Effort { dynamics: &dynamics, limits: arm.limits.map(|l| l.effort) };
        let free = time_optimal_reachability(&w, 0.1, &lim, None, &Settings::default()).unwrap();
        let tr = time_optimal_reachability(&w, 0.1, &lim, Some(&effort), &Settings::default()).unwrap();
        let (v, a, tau) = check_samples(&tr, &lim, Some(&effort), 1e-3);
        assert!(v <= 1.0 + 1e-3 && a <= 1.0 + 1e-3, "{v} {a}");
        assert!(tau <= 1.0 + 1e-3, "torque at {tau} of its limit");
        assert!(tau > 0.99, "an effort limit should bind: {tau}");
        assert!(tr.duration() > free.duration(), "{} vs {}", tr.duration(), free.duration());
        assert!(tr.active_limits.iter().any(|l| l.kind == LimitKind::Effort));
    }

    /// Both arms as one 14-joint path: the same motion on each arm is the 7-joint path scaled by
    /// √2 in arc length, so with `max_deviation` × √2 it takes exactly as long; with effort
    /// limits each arm's torques stay within its own.
    #[test]
    fn both_arms_time_as_one_path() {
        let robot = Robot::embedded();
        let w7 = ten_waypoints_lowered();
        let w14: Vec<[f64; 14]> = w7.iter().map(|q| std::array::from_fn(|k| q[k % N_JOINTS])).collect();
        let lim7 = baxter_limits();
        let lim14 = Limits {
            velocity: std::array::from_fn(|k| lim7.velocity[k % N_JOINTS]),
            acceleration: std::array::from_fn(|k| lim7.acceleration[k % N_JOINTS]),
        };
        let one = time_optimal(&w7, 0.1, &lim7, &Settings::default()).unwrap();
        let both = time_optimal(&w14, 0.1 * 2f64.sqrt(), &lim14, &Settings::default()).unwrap();
        assert!(
            (both.duration() / one.duration() - 1.0).abs() < 1e-3,
            "{} vs {}",
            both.duration(),
            one.duration()
        );
        let dynamics = BothArms {
            left: RigidBodyPath::new(DynamicsModel::new(&robot.left)),
            right: RigidBodyPath::new(DynamicsModel::new(&robot.right)),
        };
        let effort = Effort {
            dynamics: &dynamics,
            limits: std::array::from_fn(|k| robot.left.limits[k % N_JOINTS].effort),
        };
        let tr = time_optimal_reachability(&w14, 0.1, &lim14, Some(&effort), &Settings::default()).unwrap();
        let (v, a, tau) = check_samples(&tr, &lim14, Some(&effort), 1e-3);
        assert!(v <= 1.0 + 1e-3 && a <= 1.0 + 1e-3 && tau <= 1.0 + 1e-3, "{v} {a} {tau}");
    }

    #[test]
    fn static_gravity_over_a_limit_names_the_segment() {
        let arm = Robot::embedded().left;
        let dynamics = RigidBodyPath::new(DynamicsModel::new(&arm));
        let mut limits = arm.limits.map(|l| l.effort);
        // Arm stretched out sideways on the second segment: s1 carries the whole arm.
        let w = [
            [0.0, 0.5, 0.0, 1.5, 0.0, 0.0, 0.0],
            [0.0, 0.4, 0.0, 1.3, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        ];
        let g_end = gravity_torques(&dynamics.model, &w[2]);
        limits[1] = 0.9 * g_end[1].abs();
        let effort = Effort { dynamics: &dynamics, limits };
        let err = time_optimal_reachability(&w, 0.0, &baxter_limits(), Some(&effort), &Settings::default());
        match err {
            Err(TimeOptimalError::StaticGravity { segment: 1, joint: 1, torque, limit }) => {
                assert!(torque > limit);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn bad_limits_are_refused() {
        let w = ten_waypoints();
        let mut lim = baxter_limits();
        lim.acceleration[3] = 0.0;
        assert!(matches!(
            time_optimal(&w, 0.1, &lim, &Settings::default()),
            Err(TimeOptimalError::BadLimit { kind: "acceleration", joint: 3, .. })
        ));
        assert!(matches!(
            time_optimal(&w[..1], 0.1, &baxter_limits(), &Settings::default()),
            Err(TimeOptimalError::Path(PathError::TooFewWaypoints(1)))
        ));
    }

    /// The joint speed bound holds on 1 ms samples.
    #[test]
    fn joint_speed_bound_holds() {
        let w = ten_waypoints();
        let lim = baxter_limits();
        for tr in [
            time_optimal(&w, 0.1, &lim, &Settings::default()).unwrap(),
            time_optimal_reachability(&w, 0.0, &lim, None, &Settings::default()).unwrap(),
        ] {
            let bound = tr.joint_speed_bound();
            let mut peak = [0.0f64; N_JOINTS];
            let n = (tr.duration() / 1e-3).ceil() as usize;
            for i in 0..=n {
                let st = tr.sample((i as f64 * 1e-3).min(tr.duration()));
                for k in 0..N_JOINTS {
                    peak[k] = peak[k].max(st.v[k].abs());
                }
            }
            for k in 0..N_JOINTS {
                assert!(peak[k] <= bound[k], "joint {k}: {} over {}", peak[k], bound[k]);
                // Not absurdly loose (an arc's largest tangent is bounded by its whole circle's).
                assert!(bound[k] <= 2.0 * lim.velocity[k], "joint {k}: {} vs {}", bound[k], lim.velocity[k]);
            }
        }
    }

    #[test]
    fn waypoint_times_are_at_closest_approach() {
        let w = ten_waypoints();
        let tr = time_optimal(&w, 0.1, &baxter_limits(), &Settings::default()).unwrap();
        let times = tr.waypoint_times();
        assert_eq!(times[0], 0.0);
        assert!((times[9] - tr.duration()).abs() < 1e-12);
        for i in 1..9 {
            let d = |t: f64| {
                let q = tr.sample(t).q;
                q.iter().zip(&w[i]).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt()
            };
            let at = d(times[i]);
            assert!(at <= 0.1 + 1e-9);
            assert!(at <= d(times[i] - 0.01) && at <= d(times[i] + 0.01), "waypoint {i}");
            assert!(times[i] > times[i - 1]);
        }
    }

    /// `n` waypoints drawn uniformly from the middle `fraction` of each joint's range of the
    /// left arm (seeded).
    fn random_waypoints(seed: u64, n: usize, fraction: f64) -> Vec<[f64; N_JOINTS]> {
        use rand::{Rng, SeedableRng};
        let arm = Robot::embedded().left;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        (0..n)
            .map(|_| {
                std::array::from_fn(|k| {
                    let l = arm.limits[k];
                    0.5 * (l.lower + l.upper) + fraction * (l.upper - l.lower) * (rng.random::<f64>() - 0.5)
                })
            })
            .collect()
    }

    /// Random paths (five waypoints at 0.8 of each joint's range, blends of 0.1 rad): every
    /// sample, at 1 ms and at an odd step, within 0.1 % of every velocity and acceleration
    /// limit, through the blends, the switching points and the segment ends.
    #[test]
    fn samples_hold_the_limits_on_random_paths() {
        let lim = baxter_limits();
        let mut worst = (0.0f64, 0.0f64);
        for seed in 0..32 {
            let w = random_waypoints(seed, 5, 0.8);
            let tr = time_optimal(&w, 0.1, &lim, &Settings::default()).unwrap();
            let steps: &[f64] = if seed < 4 { &[1e-3, 3.7e-4] } else { &[1e-3] };
            for &dt in steps {
                let (v, a, _) = check_samples(&tr, &lim, None, dt);
                assert!(
                    v <= 1.0 + 1e-3 && a <= 1.0 + 1e-3,
                    "seed {seed}, dt {dt}: velocity {v}, acceleration {a}"
                );
                worst = (worst.0.max(v), worst.1.max(a));
            }
        }
        // Time-optimal: the limits are reached.
        assert!(worst.0 > 0.999 && worst.1 > 0.999, "{worst:?}");
    }

    /// The same by reachability analysis, and with effort limits the torques (the left arm's
    /// model) within 0.1 % of theirs at every 1 ms sample (paths whose gravity torque at rest
    /// already exceeds a limit are refused and skipped).
    #[test]
    fn reachability_holds_the_limits_and_the_efforts_on_random_paths() {
        let arm = Robot::embedded().left;
        let lim = baxter_limits();
        let dynamics = RigidBodyPath::new(DynamicsModel::new(&arm));
        let effort = Effort { dynamics: &dynamics, limits: arm.limits.map(|l| l.effort) };
        let mut with_effort = 0;
        for seed in 0..10 {
            let w = random_waypoints(seed, 5, 0.8);
            let free = time_optimal_reachability(&w, 0.1, &lim, None, &Settings::default()).unwrap();
            let (v, a, _) = check_samples(&free, &lim, None, 1e-3);
            assert!(v <= 1.0 + 1e-3 && a <= 1.0 + 1e-3, "seed {seed}: velocity {v}, acceleration {a}");
            match time_optimal_reachability(&w, 0.1, &lim, Some(&effort), &Settings::default()) {
                Ok(tr) => {
                    let (v, a, tau) = check_samples(&tr, &lim, Some(&effort), 1e-3);
                    assert!(
                        v <= 1.0 + 1e-3 && a <= 1.0 + 1e-3 && tau <= 1.0 + 1e-3,
                        "seed {seed}: {v} {a} {tau}"
                    );
                    with_effort += 1;
                }
                Err(TimeOptimalError::StaticGravity { .. }) => {}
                Err(e) => panic!("seed {seed}: {e}"),
            }
        }
        assert!(with_effort >= 3, "{with_effort} paths with effort limits");
    }
}
