//! Cartesian paths: the end-effector along straight lines through pose waypoints (position
//! linear, orientation by slerp), followed by tracking inverse kinematics and timed within the
//! joint limits and the end-effector speed caps (MoveIt's `computeCartesianPath`, Pilz LIN).
//!
//! 1. **Sampling.** Segment `i` (from the start pose, or waypoint `i − 1`, to waypoint `i`) is cut
//!    into `n_i = ⌈max(‖Δp‖/resolution, θ/angular_resolution)⌉` equal steps; step `k` targets
//!    `p(σ) = p₀ + σ Δp` and `R(σ) = R₀ · Exp(σ Log(R₀ᵀ R₁))` (the slerp), `σ = k/n_i`.
//! 2. **Tracking.** Each target is solved by the numeric IK (one local attempt, no restarts) from
//!    the previous sample's joints, within the joint limits.
//! 3. **Jump detection through the Jacobian, not a threshold.** Following the line continuously,
//!    `q̇ = J⁺ ẋ` gives `‖Δq‖ ≤ ‖Δx‖ / σ_min` for a step `Δx = [Δp; Δθ]` of the *reached*
//!    poses, with `σ_min` the smallest singular value along the step. By Weyl's inequality
//!    `σ_min ≥ σ_lo = min(σ_min(J_k), σ_min(J_{k+1})) − ‖J_{k+1} − J_k‖_F`. A step with
//!    `‖Δq‖ ≤ ‖Δx‖/σ_lo` is certified continuous; one larger than even the ends' own bound
//!    `‖Δx‖ / min(σ_min(J_k), σ_min(J_{k+1}))` moved in a way the Cartesian step does not
//!    require: a **jump** (a flip to another IK branch or a self-motion). A step in between (or
//!    `σ_lo ≤ 0`) cannot be resolved at this resolution: a **singularity**.
//! 4. **Stopping short.** The path stops at the last sample that passed, with the reason
//!    ([`StopReason`]): an IK failure against a joint limit, near a singularity or out of reach,
//!    a jump, a collision (the caller's hook), or the time budget. `fraction` is the share of
//!    the steps achieved.
//! 5. **Timing.** The joint samples are joined by cubic Hermite segments (Catmull–Rom tangents
//!    within each line) and timed by reachability analysis ([`super::reachability`]) on the grid
//!    of samples: joint velocity and acceleration limits, `‖ṗ‖ ≤ max_linear_speed` and
//!    `‖ω‖ ≤ max_angular_speed`, at rest at the start, at every waypoint (a corner of the line)
//!    and at the end.

use std::time::Instant;

use nalgebra::Rotation3;

use super::reachability::{self, Row};
use super::time_optimal::{PhaseProfile, State};
use crate::kinematics::analysis::JacobianSvd;
use crate::kinematics::ik::numeric::{self, NumericSettings};
use crate::kinematics::ik::{IkProblem, IkStatus, Tolerance, log_so3, provably_unreachable};
use crate::kinematics::jacobian::{Jacobian, ee_pose_and_jacobian};
use crate::math::{Mat3, Se3, Vec3};
use crate::model::{Chain, JointLimit, JointVector, N_JOINTS};

/// Most samples of one Cartesian path (the cost bound).
pub const MAX_CARTESIAN_SAMPLES: usize = 100_000;

/// A Cartesian path problem, in the chain's base frame.
pub struct CartesianSpec<'a> {
    /// The arm's chain.
    pub chain: &'a Chain,
    /// Joint limits (positions, and velocities for the timing).
    pub limits: &'a [JointLimit; N_JOINTS],
    /// Tool centre point in the hand frame (the end-effector), if any.
    pub x_hand_tool: Option<Se3>,
    /// Joints at the start \[rad\].
    pub start: JointVector,
    /// End-effector pose waypoints in the chain's base frame.
    pub waypoints: &'a [Se3],
    /// Cap on the end-effector's linear speed \[m/s\].
    pub max_linear_speed: f64,
    /// Cap on its angular speed \[rad/s\].
    pub max_angular_speed: f64,
    /// Velocity cap of each joint \[rad/s\].
    pub joint_velocity: JointVector,
    /// Acceleration cap of each joint \[rad/s²\].
    pub joint_acceleration: JointVector,
    /// Largest linear step between samples \[m\].
    pub resolution: f64,
    /// Largest angular step between samples \[rad\].
    pub angular_resolution: f64,
    /// The path stops (reason `Timeout`) when this instant passes.
    pub deadline: Instant,
}

/// Why a Cartesian path stops short.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StopReason {
    /// The IK cannot follow the line without passing a joint's limit.
    JointLimit {
        /// The joint.
        joint: usize,
    },
    /// The line passes (too near) a kinematic singularity.
    Singularity,
    /// The joint step is larger than the Cartesian step allows through the Jacobian.
    Jump,
    /// The line leaves the reachable workspace.
    Unreachable,
    /// The caller's collision check refused a sample.
    Collision,
    /// The time budget ran out.
    Timeout,
}

impl StopReason {
    /// `"joint_limit"`, `"singularity"`, `"jump"`, `"unreachable"`, `"collision"`, `"timeout"`.
    pub fn as_str(&self) -> &'static str {
        match self {
            StopReason::JointLimit { .. } => "joint_limit",
            StopReason::Singularity => "singularity",
            StopReason::Jump => "jump",
            StopReason::Unreachable => "unreachable",
            StopReason::Collision => "collision",
            StopReason::Timeout => "timeout",
        }
    }
}

/// Where and why the path stopped short.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stop {
    /// Why.
    pub reason: StopReason,
    /// The waypoint the failing segment leads to (0-based index into the waypoints).
    pub waypoint: usize,
    /// The share of that segment achieved, in \[0, 1).
    pub segment_fraction: f64,
    /// The end-effector pose the arm stops at (base frame).
    pub reached: Se3,
}

/// Why no Cartesian path is made at all.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CartesianError {
    /// No waypoints.
    #[error("a Cartesian path needs at least 1 pose waypoint")]
    NoWaypoints,
    /// A cap or resolution is not a positive finite number.
    #[error("{0} must be a positive finite number")]
    BadParameter(&'static str),
    /// More samples than [`MAX_CARTESIAN_SAMPLES`].
    #[error(
        "the path needs {0} samples at this resolution, more than the server's cap {MAX_CARTESIAN_SAMPLES}"
    )]
    TooManySamples(usize),
    /// The timing failed (should not happen: rest is always feasible).
    #[error("the Cartesian path could not be timed")]
    Timing,
}

/// A timed Cartesian path.
#[derive(Clone, Debug, PartialEq)]
pub struct CartesianTrajectory {
    /// Joint samples along the line(s) \[rad\], the start first.
    pub q: Vec<JointVector>,
    /// The end-effector target of each sample (base frame).
    pub targets: Vec<Se3>,
    /// Hermite tangents `dq/ds` leaving each sample (`s` in samples).
    pub tangent_out: Vec<JointVector>,
    /// Hermite tangents arriving at each sample.
    pub tangent_in: Vec<JointVector>,
    /// The timing over `s` = sample index.
    pub profile: PhaseProfile,
    /// The sample index of the start and of each waypoint reached.
    pub waypoint_samples: Vec<usize>,
    /// Share of the path's steps achieved, in \[0, 1\].
    pub fraction: f64,
    /// Where it stopped short, if it did.
    pub stop: Option<Stop>,
}

/// `R₀ · Exp(σ ω)` with `ω = Log(R₀ᵀ R₁)`: the slerp from `r0` to `r1`.
pub fn slerp(r0: &Mat3, omega_body: &Vec3, sigma: f64) -> Mat3 {
    r0 * Rotation3::new(omega_body * sigma).into_inner()
}

fn sub(a: &JointVector, b: &JointVector) -> JointVector {
    std::array::from_fn(|k| a[k] - b[k])
}

fn norm(a: &[f64]) -> f64 {
    a.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// The step's twist-like difference `[Δp; Δθ]` between two reached poses (base frame).
fn pose_step(a: &Se3, b: &Se3) -> [f64; 6] {
    let dp = b.translation - a.translation;
    let w = log_so3(&(b.rotation * a.rotation.transpose()));
    [dp.x, dp.y, dp.z, w.x, w.y, w.z]
}

/// What one step's Jacobian check concludes.
enum StepCheck {
    Continuous,
    Singular,
    Jump,
}

fn check_step(dq: &JointVector, dx: &[f64; 6], j0: &Jacobian, s0: f64, j1: &Jacobian, s1: f64) -> StepCheck {
    let step_q = norm(dq);
    let step_x = norm(dx);
    let dj = (j1 - j0).norm();
    let sigma_lo = s0.min(s1) - dj;
    if sigma_lo > 0.0 && step_q <= step_x / sigma_lo {
        return StepCheck::Continuous;
    }
    if step_q > step_x / s0.min(s1) { StepCheck::Jump } else { StepCheck::Singular }
}

/// A tracked sample: joints, the pose they reach, its Jacobian and smallest singular value.
#[derive(Clone, Copy)]
struct Node {
    q: JointVector,
    x: Se3,
    j: Jacobian,
    s: f64,
}

/// Substeps a step is cut into, at most, before an uncertified step is called a singularity.
const MAX_REFINEMENT_DEPTH: u32 = 5;

struct Tracker<'a, 'b> {
    spec: &'a CartesianSpec<'b>,
    settings: &'a NumericSettings,
    tolerance: Tolerance,
    sigma_min: &'a dyn Fn(&Jacobian) -> f64,
}

impl Tracker<'_, '_> {
    /// Tracks the line from `from` (at `σ_a`) to `σ_b`: IK from `from`'s joints, then the
    /// Jacobian check; a step the check cannot certify is halved (up to 2^5 substeps) and
    /// tracked through its midpoint, since the certificate sharpens as the step shrinks.
    fn track(
        &self,
        from: &Node,
        sigma_a: f64,
        sigma_b: f64,
        target_at: &dyn Fn(f64) -> Se3,
        depth: u32,
    ) -> Result<Node, StopReason> {
        let spec = self.spec;
        let tool = spec.x_hand_tool;
        let target = target_at(sigma_b);
        let mut problem = IkProblem::new(spec.limits, target, spec.deadline);
        problem.seed = from.q;
        problem.x_hand_tool = tool;
        problem.tolerance = self.tolerance;
        let outcome = numeric::solve_with(spec.chain, spec.limits, &problem, self.settings);
        let q = match (outcome.status, outcome.solutions.first()) {
            (IkStatus::Solved, Some(s)) => s.joints,
            (status, _) => {
                if depth < MAX_REFINEMENT_DEPTH && status != IkStatus::Timeout {
                    // A local solve may fail on a long step where a shorter one succeeds.
                    let mid = 0.5 * (sigma_a + sigma_b);
                    let half = self.track(from, sigma_a, mid, target_at, depth + 1)?;
                    return self.track(&half, mid, sigma_b, target_at, depth + 1);
                }
                let closest = outcome.closest.map_or(from.q, |c| c.joints);
                let at_limit = (0..N_JOINTS).find(|&j| {
                    closest[j] <= spec.limits[j].lower + 1e-9 || closest[j] >= spec.limits[j].upper - 1e-9
                });
                return Err(if status == IkStatus::Timeout {
                    StopReason::Timeout
                } else if let Some(joint) = at_limit {
                    StopReason::JointLimit { joint }
                } else if provably_unreachable(spec.chain, tool.as_ref(), &target.translation) {
                    StopReason::Unreachable
                } else {
                    StopReason::Singularity
                });
            }
        };
        let (x, j) = ee_pose_and_jacobian(spec.chain, &q, tool.as_ref());
        let s = (self.sigma_min)(&j);
        match check_step(&sub(&q, &from.q), &pose_step(&from.x, &x), &from.j, from.s, &j, s) {
            StepCheck::Continuous => Ok(Node { q, x, j, s }),
            StepCheck::Jump if depth >= MAX_REFINEMENT_DEPTH => Err(StopReason::Jump),
            StepCheck::Singular if depth >= MAX_REFINEMENT_DEPTH => Err(StopReason::Singularity),
            _ => {
                let mid = 0.5 * (sigma_a + sigma_b);
                let half = self.track(from, sigma_a, mid, target_at, depth + 1)?;
                self.track(&half, mid, sigma_b, target_at, depth + 1)
            }
        }
    }
}

/// Plans the Cartesian path of `spec`. `collides` is the collision hook (return `true` to refuse
/// a sample; `|_| false` for none).
pub fn plan_cartesian(
    spec: &CartesianSpec<'_>,
    collides: &mut dyn FnMut(&JointVector) -> bool,
) -> Result<CartesianTrajectory, CartesianError> {
    if spec.waypoints.is_empty() {
        return Err(CartesianError::NoWaypoints);
    }
    for (name, v) in [
        ("max_linear_speed", spec.max_linear_speed),
        ("max_angular_speed", spec.max_angular_speed),
        ("resolution", spec.resolution),
        ("angular_resolution", spec.angular_resolution),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(CartesianError::BadParameter(name));
        }
    }
    let tool = spec.x_hand_tool;
    let (x0, j0) = ee_pose_and_jacobian(spec.chain, &spec.start, tool.as_ref());
    // Segment sample counts.
    let mut from = x0;
    let mut counts = Vec::with_capacity(spec.waypoints.len());
    for w in spec.waypoints {
        let dp = (w.translation - from.translation).norm();
        let dth = log_so3(&(from.rotation.transpose() * w.rotation)).norm();
        let n = (dp / spec.resolution).max(dth / spec.angular_resolution).ceil().max(1.0);
        counts.push(n);
        from = *w;
    }
    let total: f64 = counts.iter().sum();
    if total > MAX_CARTESIAN_SAMPLES as f64 {
        return Err(CartesianError::TooManySamples(total as usize));
    }
    let sigma_min = |j: &Jacobian| JacobianSvd::new(j).map_or(0.0, |s| s.sigma_min());
    let settings = NumericSettings { max_attempts: 1, ..NumericSettings::default() };
    let tolerance = Tolerance { position: 1e-9, orientation: 1e-9 };
    let mut q = vec![spec.start];
    let mut targets = vec![x0];
    let mut corners = vec![0usize];
    let mut stop = None;
    let (mut x_prev, mut j_prev) = (x0, j0);
    let mut s_prev = sigma_min(&j0);
    let mut done = 0usize;
    let mut from = x0;
    'segments: for (wi, w) in spec.waypoints.iter().enumerate() {
        let n = counts[wi] as usize;
        let omega = log_so3(&(from.rotation.transpose() * w.rotation));
        let dp = w.translation - from.translation;
        for k in 1..=n {
            let sigma = k as f64 / n as f64;
            let target = if k == n {
                *w
            } else {
                Se3::new(slerp(&from.rotation, &omega, sigma), from.translation + dp * sigma)
            };
            let seed = *q.last().unwrap_or(&spec.start);
            let fail = |reason| Stop {
                reason,
                waypoint: wi,
                segment_fraction: (k - 1) as f64 / n as f64,
                reached: x_prev,
            };
            if Instant::now() >= spec.deadline {
                stop = Some(fail(StopReason::Timeout));
                break 'segments;
            }
            let target_at = |sig: f64| {
                if sig >= 1.0 {
                    *w
                } else {
                    Se3::new(slerp(&from.rotation, &omega, sig), from.translation + dp * sig)
                }
            };
            let tracker = Tracker { spec, settings: &settings, tolerance, sigma_min: &sigma_min };
            let start_node = Node { q: seed, x: x_prev, j: j_prev, s: s_prev };
            let node = match tracker.track(&start_node, (k - 1) as f64 / n as f64, sigma, &target_at, 0) {
                Ok(node) => node,
                Err(reason) => {
                    stop = Some(fail(reason));
                    break 'segments;
                }
            };
            let solution = node.q;
            let (x_new, j_new, s_new) = (node.x, node.j, node.s);
            if collides(&solution) {
                stop = Some(fail(StopReason::Collision));
                break 'segments;
            }
            q.push(solution);
            targets.push(target);
            (x_prev, j_prev, s_prev) = (x_new, j_new, s_new);
            done += 1;
        }
        corners.push(q.len() - 1);
        from = *w;
    }
    if stop.is_some() && *corners.last().unwrap_or(&0) != q.len() - 1 {
        corners.push(q.len() - 1);
    }
    let fraction = if stop.is_none() { 1.0 } else { done as f64 / total };
    time_samples(spec, q, targets, corners, fraction, stop)
}

/// Hermite tangents and the reachability timing of the samples.
fn time_samples(
    spec: &CartesianSpec<'_>,
    q: Vec<JointVector>,
    targets: Vec<Se3>,
    corners: Vec<usize>,
    fraction: f64,
    stop: Option<Stop>,
) -> Result<CartesianTrajectory, CartesianError> {
    let (tangent_out, tangent_in) = hermite_tangents(&q, &corners);
    // End-effector speed: the line's step per sample.
    let steps: Vec<(f64, f64)> = targets
        .windows(2)
        .map(|w| {
            let dp = (w[1].translation - w[0].translation).norm();
            let dth = log_so3(&(w[0].rotation.transpose() * w[1].rotation)).norm();
            (dp, dth)
        })
        .collect();
    let speed_cap = |i: usize| {
        let (dp, dth) = steps[i];
        let mut x = f64::INFINITY;
        if dp > 0.0 {
            x = x.min((spec.max_linear_speed / dp).powi(2));
        }
        if dth > 0.0 {
            x = x.min((spec.max_angular_speed / dth).powi(2));
        }
        x
    };
    let profile = time_hermite(
        &q,
        &tangent_out,
        &tangent_in,
        &corners,
        &spec.joint_velocity,
        &spec.joint_acceleration,
        &speed_cap,
    )
    .ok_or(CartesianError::Timing)?;
    let waypoint_samples = corners;
    Ok(CartesianTrajectory { q, targets, tangent_out, tangent_in, profile, waypoint_samples, fraction, stop })
}

/// Catmull–Rom tangents `dq/ds` (`s` in samples) leaving and arriving at each sample of `q`,
/// within each stretch between consecutive `corners` (sample indices, ascending, the first 0
/// and the last `q.len() − 1`), one-sided at a stretch's ends: the curve is continuous in
/// position everywhere and in velocity inside each stretch.
pub fn hermite_tangents<const N: usize>(q: &[[f64; N]], corners: &[usize]) -> (Vec<[f64; N]>, Vec<[f64; N]>) {
    let n = q.len();
    let mut tangent_out = vec![[0.0; N]; n];
    let mut tangent_in = vec![[0.0; N]; n];
    let sub = |a: &[f64; N], b: &[f64; N]| -> [f64; N] { std::array::from_fn(|k| a[k] - b[k]) };
    for c in corners.windows(2) {
        let (a, b) = (c[0], c[1]);
        for i in a..=b {
            let t = if b == a {
                [0.0; N]
            } else if i == a {
                sub(&q[a + 1], &q[a])
            } else if i == b {
                sub(&q[b], &q[b - 1])
            } else {
                std::array::from_fn(|k| 0.5 * (q[i + 1][k] - q[i - 1][k]))
            };
            if i < b {
                tangent_out[i] = t;
            }
            if i > a {
                tangent_in[i] = t;
            }
        }
    }
    (tangent_out, tangent_in)
}

/// Intervals each Hermite segment's acceleration rows divide it into ([`time_hermite`]).
const HERMITE_ROWS: usize = 4;

/// `(H′(τ), H″(τ))` of the cubic Hermite segment from 0 to `d` with end tangents `m0`, `m1`.
#[inline]
fn hermite_derivatives(d: f64, m0: f64, m1: f64, tau: f64) -> (f64, f64) {
    let (c2, c3) = (3.0 * d - 2.0 * m0 - m1, -2.0 * d + m0 + m1);
    (m0 + 2.0 * c2 * tau + 3.0 * c3 * tau * tau, 2.0 * c2 + 6.0 * c3 * tau)
}

/// The time-optimal timing by reachability analysis ([`super::reachability`]) of the cubic
/// Hermite curve through the joint samples `q` with the given tangents, on the grid
/// `s = 0, 1, …, n − 1` (one interval per pair of samples): joint `velocity` \[rad/s\] and
/// `acceleration` \[rad/s²\] limits at both ends of every interval and at three points inside, `ṡ² ≤ speed_cap(i)` at
/// both ends of interval `i` (\[samples²/s²\]: a Cartesian speed cap), at rest at every corner.
/// `None` when the analysis fails (rest is always feasible: it should not).
pub fn time_hermite<const N: usize>(
    q: &[[f64; N]],
    tangent_out: &[[f64; N]],
    tangent_in: &[[f64; N]],
    corners: &[usize],
    velocity: &[f64; N],
    acceleration: &[f64; N],
    speed_cap: &dyn Fn(usize) -> f64,
) -> Option<PhaseProfile> {
    let n = q.len();
    if n < 2 {
        return Some(PhaseProfile::from_points([(0.0, 0.0)]));
    }
    let m = n - 1;
    let mut problem = reachability::Problem {
        grid: (0..n).map(|i| i as f64).collect(),
        x_max: vec![f64::INFINITY; n],
        rows: Vec::with_capacity(m * (HERMITE_ROWS + 1) * N),
        row_ranges: Vec::with_capacity(m),
    };
    let cap = |x_max: &mut f64, d: &[f64; N]| {
        for k in 0..N {
            *x_max = x_max.min((velocity[k] / d[k].abs()).powi(2));
        }
    };
    for i in 0..m {
        let (m0, m1) = (tangent_out[i], tangent_in[i + 1]);
        let d: [f64; N] = std::array::from_fn(|k| q[i + 1][k] - q[i][k]);
        let start = problem.rows.len();
        // Within the interval `q̈(τ) = H′(τ) u + H″(τ) x(τ)` with `x(τ) = x_i + 2uτ` is a
        // quadratic in τ that may bulge past both ends: a row at each τ = j/4,
        // `(H′(τ) + 2τ H″(τ)) u + H″(τ) x_i` (at τ = 1: `x_{i+1} = x_i + 2u`, Δ = 1).
        for j in 0..=HERMITE_ROWS {
            let tau = j as f64 / HERMITE_ROWS as f64;
            for k in 0..N {
                let (tangent, curvature) = hermite_derivatives(d[k], m0[k], m1[k], tau);
                let a = acceleration[k];
                problem.rows.push(Row { a: tangent + 2.0 * tau * curvature, b: curvature, lo: -a, hi: a });
            }
        }
        problem.row_ranges.push(start..problem.rows.len());
        // The speed at the middle too (`x(½)` is between the ends' `x`).
        let tangent_mid: [f64; N] = std::array::from_fn(|k| hermite_derivatives(d[k], m0[k], m1[k], 0.5).0);
        cap(&mut problem.x_max[i], &tangent_mid);
        cap(&mut problem.x_max[i + 1], &tangent_mid);
        cap(&mut problem.x_max[i], &m0);
        cap(&mut problem.x_max[i + 1], &m1);
        let x = speed_cap(i);
        problem.x_max[i] = problem.x_max[i].min(x);
        problem.x_max[i + 1] = problem.x_max[i + 1].min(x);
    }
    for &c in corners {
        problem.x_max[c] = 0.0;
    }
    let sol = reachability::solve(&problem).ok()?;
    Some(PhaseProfile::from_points(problem.grid.iter().zip(&sol.x).map(|(s, x)| (*s, x.max(0.0).sqrt()))))
}

/// The state at `t` \[s\] of the Hermite curve through `q` (tangents `tangent_out`,
/// `tangent_in`) timed by `profile` over `s` = sample index: at rest at the ends, exactly the
/// last sample at the end.
pub fn hermite_state<const N: usize>(
    q: &[[f64; N]],
    tangent_out: &[[f64; N]],
    tangent_in: &[[f64; N]],
    profile: &PhaseProfile,
    t: f64,
) -> State<N> {
    let n = q.len();
    let rest = |q: [f64; N]| State { q, v: [0.0; N], a: [0.0; N] };
    if n < 2 || t.is_nan() || t <= 0.0 {
        return rest(q[0]);
    }
    if t >= profile.duration() {
        return rest(q[n - 1]);
    }
    let (s, sd, sdd) = profile.at(t);
    let i = (s.floor() as usize).min(n - 2);
    let tau = s - i as f64;
    let (p0, p1, m0, m1) = (&q[i], &q[i + 1], &tangent_out[i], &tangent_in[i + 1]);
    let (t2, t3) = (tau * tau, tau * tau * tau);
    let mut st = rest([0.0; N]);
    for k in 0..N {
        let d = p1[k] - p0[k];
        let pos =
            p0[k] + m0[k] * tau + (3.0 * d - 2.0 * m0[k] - m1[k]) * t2 + (-2.0 * d + m0[k] + m1[k]) * t3;
        let d1 = m0[k] + 2.0 * (3.0 * d - 2.0 * m0[k] - m1[k]) * tau + 3.0 * (-2.0 * d + m0[k] + m1[k]) * t2;
        let d2 = 2.0 * (3.0 * d - 2.0 * m0[k] - m1[k]) + 6.0 * (-2.0 * d + m0[k] + m1[k]) * tau;
        st.q[k] = pos;
        st.v[k] = d1 * sd;
        st.a[k] = d1 * sdd + d2 * sd * sd;
    }
    st
}

impl CartesianTrajectory {
    /// Duration \[s\].
    pub fn duration(&self) -> f64 {
        self.profile.duration()
    }

    /// The joint state at `t` \[s\] (at rest at the ends; exactly the last sample at the end).
    pub fn sample(&self, t: f64) -> State<N_JOINTS> {
        hermite_state(&self.q, &self.tangent_out, &self.tangent_in, &self.profile, t)
    }

    /// The time at which each reached waypoint (the start first) is passed \[s\].
    pub fn waypoint_times(&self) -> Vec<f64> {
        self.waypoint_samples.iter().map(|&i| self.profile.time_at(i as f64)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::fk::hand_pose;
    use crate::model::Robot;
    use nalgebra::UnitQuaternion;
    use std::time::Duration;

    fn spec<'a>(arm: &'a crate::model::Arm, start: JointVector, waypoints: &'a [Se3]) -> CartesianSpec<'a> {
        CartesianSpec {
            chain: &arm.urdf_chain,
            limits: &arm.limits,
            x_hand_tool: None,
            start,
            waypoints,
            max_linear_speed: 0.25,
            max_angular_speed: 1.0,
            joint_velocity: arm.limits.map(|l| l.velocity),
            joint_acceleration: [4.0; N_JOINTS],
            resolution: 1e-3,
            angular_resolution: 0.5f64.to_radians(),
            deadline: Instant::now() + Duration::from_secs(5),
        }
    }

    const START: JointVector = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];

    /// FK of every 1 ms sample is on the line (0.1 mm), on the slerp (0.1°), and within the
    /// speed cap; the ends are exact.
    #[test]
    fn samples_follow_the_line_and_the_slerp() {
        let arm = Robot::embedded().left;
        let x0 = hand_pose(&arm.urdf_chain, &START);
        let r1 = x0.rotation * Rotation3::from_euler_angles(0.3, -0.2, 0.4).into_inner();
        let w = [
            Se3::new(r1, x0.translation + Vec3::new(-0.1, 0.1, -0.15)),
            Se3::new(r1, x0.translation + Vec3::new(-0.1, -0.1, -0.15)),
        ];
        let sp = spec(&arm, START, &w);
        let tr = plan_cartesian(&sp, &mut |_| false).unwrap();
        assert_eq!(tr.fraction, 1.0, "{:?}", tr.stop);
        let times = tr.waypoint_times();
        assert_eq!(times.len(), 3);
        let lines = [(x0, w[0]), (w[0], w[1])];
        let dt = 1e-3;
        let steps = (tr.duration() / dt).ceil() as usize;
        let (mut worst_p, mut worst_r, mut worst_v) = (0.0f64, 0.0f64, 0.0f64);
        let mut prev: Option<Se3> = None;
        for i in 0..=steps {
            let t = (i as f64 * dt).min(tr.duration());
            let st = tr.sample(t);
            let x = hand_pose(&arm.urdf_chain, &st.q);
            let seg = if t < times[1] { 0 } else { 1 };
            let (a, b) = lines[seg];
            let d = b.translation - a.translation;
            let sigma = ((x.translation - a.translation).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
            worst_p = worst_p.max((x.translation - (a.translation + d * sigma)).norm());
            // The slerp at the same σ, by nalgebra's own quaternion slerp.
            let qa = UnitQuaternion::from_matrix(&a.rotation);
            let qb = UnitQuaternion::from_matrix(&b.rotation);
            let qs = qa.slerp(&qb, sigma);
            let qx = UnitQuaternion::from_matrix(&x.rotation);
            worst_r = worst_r.max(qs.angle_to(&qx));
            if let Some(p) = prev {
                worst_v = worst_v.max((x.translation - p.translation).norm() / dt);
            }
            prev = Some(x);
            for k in 0..N_JOINTS {
                assert!(st.v[k].abs() <= arm.limits[k].velocity * (1.0 + 1e-3));
            }
        }
        assert!(worst_p < 1e-4, "{worst_p} m off the line");
        assert!(worst_r < 0.1f64.to_radians(), "{worst_r} rad off the slerp");
        assert!(worst_v <= 0.25 * (1.0 + 1e-3), "speed {worst_v} m/s");
        assert!(worst_v > 0.2, "the speed cap should be reached: {worst_v}");
        assert_eq!(tr.sample(0.0).q, START);
        assert_eq!(tr.sample(tr.duration()).q, *tr.q.last().unwrap());
    }

    #[test]
    fn an_unreachable_waypoint_stops_short_with_a_reason() {
        let arm = Robot::embedded().left;
        let x0 = hand_pose(&arm.urdf_chain, &START);
        let w = [Se3::new(x0.rotation, x0.translation + Vec3::new(1.5, 0.0, 0.0))];
        let tr = plan_cartesian(&spec(&arm, START, &w), &mut |_| false).unwrap();
        assert!(tr.fraction > 0.0 && tr.fraction < 1.0, "{}", tr.fraction);
        let stop = tr.stop.unwrap();
        assert_eq!(stop.waypoint, 0);
        assert!((stop.segment_fraction - tr.fraction).abs() < 1e-12);
        assert!(
            matches!(
                stop.reason,
                StopReason::JointLimit { .. } | StopReason::Singularity | StopReason::Unreachable
            ),
            "{stop:?}"
        );
        // What was achieved is timed and ends at rest at the last good sample.
        assert!(tr.duration() > 0.0);
        assert!(tr.sample(tr.duration()).v.iter().all(|v| *v == 0.0));
    }

    #[test]
    fn the_collision_hook_stops_the_path() {
        let arm = Robot::embedded().left;
        let x0 = hand_pose(&arm.urdf_chain, &START);
        let w = [Se3::new(x0.rotation, x0.translation + Vec3::new(0.0, 0.0, -0.1))];
        let mut calls = 0;
        let tr = plan_cartesian(&spec(&arm, START, &w), &mut |_| {
            calls += 1;
            calls > 50
        })
        .unwrap();
        assert_eq!(tr.stop.map(|s| s.reason), Some(StopReason::Collision));
        assert!((tr.fraction - 0.5).abs() < 1e-12, "{}", tr.fraction);
    }

    #[test]
    fn a_branch_flip_is_a_jump_and_smooth_tracking_is_not() {
        let arm = Robot::embedded().left;
        let (x, j) = ee_pose_and_jacobian(&arm.urdf_chain, &START, None);
        let s = JacobianSvd::new(&j).unwrap().sigma_min();
        let q1 = [0.001, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];
        let (x1, j1) = ee_pose_and_jacobian(&arm.urdf_chain, &q1, None);
        let s1 = JacobianSvd::new(&j1).unwrap().sigma_min();
        assert!(matches!(
            check_step(&sub(&q1, &START), &pose_step(&x, &x1), &j, s, &j1, s1),
            StepCheck::Continuous
        ));
        // Same hand pose reached by a 0.3 rad self-motion: far more joint motion than a zero
        // Cartesian step allows.
        let svd = JacobianSvd::new(&j).unwrap();
        let n = svd.null_direction();
        let q2: JointVector = std::array::from_fn(|k| START[k] + 1e-3 * n[k]);
        let (x2, j2) = ee_pose_and_jacobian(&arm.urdf_chain, &q2, None);
        let s2 = JacobianSvd::new(&j2).unwrap().sigma_min();
        assert!(matches!(
            check_step(&sub(&q2, &START), &pose_step(&x, &x2), &j, s, &j2, s2),
            StepCheck::Jump
        ));
    }
}
