//! Both arms as one 14-joint path (left s0…w2, then right s0…w2), so that they start and arrive
//! together: every profile of `/trajectory` on the 14-vector, and the both-arm Cartesian paths
//! of [`crate::kinematics::dual::carry`] timed as one path; sampled at a fixed step into a
//! `JointTrajectory` per limb (what Baxter's two joint trajectory action servers take) and one
//! CSV with both arms' columns.
//!
//! | kind | how it is timed |
//! |---|---|
//! | [`joint_space`] | the rest-to-rest segments of [`super::plan`] with `N = 14`: every joint of both arms on one scaling per segment |
//! | [`time_optimal`] | [`super::time_optimal`] with `N = 14` (effort limits through [`BothArms`]) |
//! | [`carry`] | the left end-effector along straight lines, the right one held at the relative pose ([`crate::kinematics::dual::carry::carry`]) |
//! | [`in_step`] | each hand along its own lines, in step ([`crate::kinematics::dual::carry::in_step`]) |
//!
//! The two Cartesian kinds are joint samples `q_i`, `i = 0…N`, solved one after the other
//! along the lines; between samples the joints follow the cubic Hermite curve through them with
//! central-difference tangents (Catmull–Rom), so positions pass through every sample and
//! velocities are continuous. They are timed ([`CarryTiming`]) either time-optimally along the
//! samples, as one arm's Cartesian line is ([`super::cartesian::time_hermite`]: reachability
//! analysis within the joint limits and both hands' speed caps, at rest at every waypoint), or
//! by one rest-to-rest scaling `σ(t)` of the whole path (`σ_i = i/N`, [`time_path_capped`]:
//! `q̇ = q_σ σ̇`, `q̈ = q_σσ σ̇² + q_σ σ̈`), whose pace is set by the path's largest derivatives
//! anywhere along it ([`Pace`]).
//!
//! Joint angles in rad, times in s, Cartesian speeds in m/s and rad/s; no HTTP or JSON here.

use super::cartesian;
use super::output::{self, JointTrajectory};
use super::time_optimal::{
    self as optimal, BothArms, Effort, Limits, PhaseProfile, Settings, TimeOptimalError,
    TimeOptimalTrajectory,
};
use super::{
    JointState, PlanError, Profile, TimeScaling, TimingLimits, Trajectory, plan, sample_count, sample_times,
};
use crate::kinematics::dual::carry::{
    self as dual_carry, CarryError, CarryPath, CarryProblem, InStepProblem,
};
use crate::kinematics::dual::ik::PairFilter;
use crate::kinematics::dual::{ArmKinematics, ArmPair, DUAL_JOINTS, DualJointVector};
use crate::model::{JOINT_NAMES, N_JOINTS, Side};

/// A both-arm trajectory of any kind.
#[derive(Clone, Debug, PartialEq)]
pub enum BothArmsTrajectory {
    /// Rest-to-rest segments through joint waypoints.
    Segments(Trajectory<DUAL_JOINTS>),
    /// Time-optimal along the blended path through joint waypoints.
    Optimal(TimeOptimalTrajectory<DUAL_JOINTS>),
    /// A timed both-arm Cartesian path (a carry, or both hands in step).
    Path(Box<TimedCarry>),
}

/// A both-arm Cartesian path with its timing.
#[derive(Clone, Debug, PartialEq)]
pub struct TimedCarry {
    /// The joint samples, the relative pose held, where it stopped short.
    pub path: CarryPath,
    /// How the samples are timed.
    pub timing: CarryTiming,
}

/// How a both-arm Cartesian path is timed.
#[derive(Clone, Debug, PartialEq)]
pub enum CarryTiming {
    /// Time-optimal along the samples: the cubic Hermite curve through them (Catmull–Rom
    /// tangents within each line) timed by reachability analysis within the joint limits and
    /// both hands' Cartesian speed caps, at rest at the start, at every waypoint and at the end
    /// (as one arm's Cartesian path, [`super::cartesian`]).
    Optimal(HermiteTiming),
    /// One rest-to-rest scaling of the whole path (a `profile`): every joint on the same
    /// scaling, paced by the path's largest derivatives anywhere along it.
    Scaling(TimedPath),
}

/// The Hermite curve through a path's joint samples and its time-optimal timing.
#[derive(Clone, Debug, PartialEq)]
pub struct HermiteTiming {
    /// The joint samples (the path's, as 14-vectors) \[rad\].
    pub q: Vec<DualJointVector>,
    /// Hermite tangents `dq/ds` leaving each sample (`s` in samples).
    pub tangent_out: Vec<DualJointVector>,
    /// Hermite tangents arriving at each sample.
    pub tangent_in: Vec<DualJointVector>,
    /// The timing over `s` = sample index.
    pub profile: PhaseProfile,
}

/// Cartesian speed caps of a both-arm path (each hand's; `f64::INFINITY`: none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartesianCaps {
    /// Largest speed of an end-effector \[m/s\].
    pub linear_speed: f64,
    /// Largest rotation rate of an end-effector \[rad/s\].
    pub angular_speed: f64,
}

impl TimedCarry {
    /// Times `path` with `profile` (`None`: time-optimally) under the joint `limits` and the
    /// Cartesian `caps` (measured on the samples' end-effector poses, both hands).
    pub fn new(
        path: CarryPath,
        profile: Option<Profile>,
        limits: &TimingLimits<DUAL_JOINTS>,
        caps: &CartesianCaps,
    ) -> Self {
        // The distance and rotation of the faster hand between consecutive samples.
        let steps: Vec<(f64, f64)> = path
            .samples
            .windows(2)
            .map(|w| {
                let (mut step, mut turn) = (0.0f64, 0.0f64);
                for side in [Side::Left, Side::Right] {
                    let (a, b) = (w[0].pose.get(side), w[1].pose.get(side));
                    step = step.max((b.translation - a.translation).norm());
                    turn = turn
                        .max(crate::kinematics::ik::log_so3(&(a.rotation.transpose() * b.rotation)).norm());
                }
                (step, turn)
            })
            .collect();
        let joints = path.joint_path();
        let timing = match profile {
            None => {
                let s = &path.samples;
                // At rest at the start, at the end of every segment and at the end.
                let corners: Vec<usize> = std::iter::once(0)
                    .chain((1..s.len()).filter(|&i| i + 1 == s.len() || s[i + 1].segment != s[i].segment))
                    .collect();
                let (tangent_out, tangent_in) = cartesian::hermite_tangents(&joints, &corners);
                // A hand moving `step` per sample at ṡ samples/s moves at `step · ṡ` m/s.
                let speed_cap = |i: usize| {
                    let (step, turn) = steps[i];
                    let mut x = f64::INFINITY;
                    if step > 0.0 {
                        x = x.min((caps.linear_speed / step).powi(2));
                    }
                    if turn > 0.0 {
                        x = x.min((caps.angular_speed / turn).powi(2));
                    }
                    x
                };
                let profile = cartesian::time_hermite(
                    &joints,
                    &tangent_out,
                    &tangent_in,
                    &corners,
                    &limits.velocity,
                    &limits.acceleration,
                    &speed_cap,
                )
                // Rest is always feasible; should the analysis fail, the path stays at its start.
                .unwrap_or_else(|| PhaseProfile::from_points([(0.0, 0.0)]));
                CarryTiming::Optimal(HermiteTiming { q: joints, tangent_out, tangent_in, profile })
            }
            Some(profile) => {
                let n = path.samples.len().saturating_sub(1);
                // The largest distance and rotation of a hand between consecutive samples.
                let (step, turn) =
                    steps.iter().fold((0.0f64, 0.0f64), |acc, (a, b)| (acc.0.max(*a), acc.1.max(*b)));
                // A hand moves `step` per 1/N of σ: speed = step · N · σ̇.
                let cap = |limit: f64, per_sample: f64| {
                    if per_sample > 0.0 && n > 0 { limit / (per_sample * n as f64) } else { f64::INFINITY }
                };
                let rate_cap = cap(caps.linear_speed, step).min(cap(caps.angular_speed, turn));
                CarryTiming::Scaling(time_path_capped(
                    &joints,
                    profile,
                    &limits.velocity,
                    &limits.acceleration,
                    rate_cap,
                ))
            }
        };
        Self { path, timing }
    }

    /// Total duration \[s\].
    pub fn duration(&self) -> f64 {
        match &self.timing {
            CarryTiming::Optimal(h) => h.profile.duration(),
            CarryTiming::Scaling(t) => t.scaling.duration,
        }
    }

    /// The state at `t` \[s\] (at rest at the first sample before the start and at the last one
    /// after the end).
    pub fn sample(&self, t: f64) -> JointState<DUAL_JOINTS> {
        let q = &self.path.samples;
        let n = q.len().saturating_sub(1);
        let rest = |i: usize| JointState { q: q[i].joints, v: [0.0; DUAL_JOINTS], a: [0.0; DUAL_JOINTS] };
        if n == 0 || t.is_nan() || t <= 0.0 {
            return rest(0);
        }
        if t >= self.duration() {
            return rest(n);
        }
        let timed = match &self.timing {
            CarryTiming::Optimal(h) => {
                let st = cartesian::hermite_state(&h.q, &h.tangent_out, &h.tangent_in, &h.profile, t);
                return JointState { q: st.q, v: st.v, a: st.a };
            }
            CarryTiming::Scaling(timed) => timed,
        };
        let (sigma, sd, sdd) = timed.scaling.eval(t);
        let u = (sigma * n as f64).clamp(0.0, n as f64);
        let i = (u.floor() as usize).min(n - 1);
        let tau = u - i as f64;
        let at = |k: usize| &q[k.min(n)].joints;
        // Catmull–Rom tangents in u (one-sided at the ends).
        let tangent = |k: usize, j: usize| -> f64 {
            let (a, b) = (k.saturating_sub(1), (k + 1).min(n));
            (at(b)[j] - at(a)[j]) / (b - a) as f64
        };
        let (h00, h10, h01, h11) = (
            2.0 * tau.powi(3) - 3.0 * tau * tau + 1.0,
            tau.powi(3) - 2.0 * tau * tau + tau,
            -2.0 * tau.powi(3) + 3.0 * tau * tau,
            tau.powi(3) - tau * tau,
        );
        let (d00, d10, d01, d11) = (
            6.0 * tau * tau - 6.0 * tau,
            3.0 * tau * tau - 4.0 * tau + 1.0,
            -6.0 * tau * tau + 6.0 * tau,
            3.0 * tau * tau - 2.0 * tau,
        );
        let (s00, s10, s01, s11) = (12.0 * tau - 6.0, 6.0 * tau - 4.0, -12.0 * tau + 6.0, 6.0 * tau - 2.0);
        let nf = n as f64;
        let mut st = JointState { q: [0.0; DUAL_JOINTS], v: [0.0; DUAL_JOINTS], a: [0.0; DUAL_JOINTS] };
        for j in 0..DUAL_JOINTS {
            let (p0, p1, m0, m1) = (at(i)[j], at(i + 1)[j], tangent(i, j), tangent(i + 1, j));
            st.q[j] = h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1;
            // d/dσ = N d/du.
            let q_s = nf * (d00 * p0 + d10 * m0 + d01 * p1 + d11 * m1);
            let q_ss = nf * nf * (s00 * p0 + s10 * m0 + s01 * p1 + s11 * m1);
            st.v[j] = q_s * sd;
            st.a[j] = q_ss * sd * sd + q_s * sdd;
        }
        st
    }

    /// The time at which each segment's last sample is reached \[s\] (the waypoints reached;
    /// fewer than the waypoints when the path stopped short).
    pub fn waypoint_times(&self) -> Vec<f64> {
        let s = &self.path.samples;
        (1..s.len())
            .filter(|&i| i + 1 == s.len() || s[i + 1].segment != s[i].segment)
            .map(|i| match &self.timing {
                CarryTiming::Optimal(h) => h.profile.time_at(i as f64),
                CarryTiming::Scaling(t) => t.times[i],
            })
            .collect()
    }
}

impl BothArmsTrajectory {
    /// Total duration \[s\].
    pub fn duration(&self) -> f64 {
        match self {
            Self::Segments(t) => t.duration(),
            Self::Optimal(t) => t.duration(),
            Self::Path(t) => t.duration(),
        }
    }

    /// Both arms' state at `t` \[s\].
    pub fn sample(&self, t: f64) -> JointState<DUAL_JOINTS> {
        match self {
            Self::Segments(tr) => tr.sample(t),
            Self::Optimal(tr) => {
                let s = tr.sample(t);
                JointState { q: s.q, v: s.v, a: s.a }
            }
            Self::Path(tr) => tr.sample(t),
        }
    }

    /// When each waypoint is reached \[s\], the start's (0) first (a Cartesian path's: then the
    /// waypoints reached).
    pub fn waypoint_times(&self) -> Vec<f64> {
        match self {
            Self::Segments(t) => t.waypoint_times(),
            Self::Optimal(t) => t.waypoint_times(),
            Self::Path(t) => std::iter::once(0.0).chain(t.waypoint_times()).collect(),
        }
    }

    /// The joint waypoints (a Cartesian path's: its start, then the sample ending each segment
    /// reached).
    pub fn waypoints(&self) -> Vec<DualJointVector> {
        match self {
            Self::Segments(t) => t.waypoints.clone(),
            Self::Optimal(t) => t.path.waypoints.clone(),
            Self::Path(t) => {
                let s = &t.path.samples;
                std::iter::once(0)
                    .chain((1..s.len()).filter(|&i| i + 1 == s.len() || s[i + 1].segment != s[i].segment))
                    .map(|i| s[i].joints)
                    .collect()
            }
        }
    }

    /// The polyline segment (waypoint `i` to `i + 1`) at `t` \[s\]: the time-optimal path's own;
    /// otherwise the number of waypoints after the start reached before `t` (at most the last
    /// segment).
    pub fn segment_at(&self, t: f64) -> usize {
        match self {
            Self::Segments(tr) => tr.segments.get(1..).map_or(0, |s| s.partition_point(|s| s.t0 < t)),
            Self::Optimal(tr) => tr.segment_at(t),
            Self::Path(tr) => {
                let ends = tr.waypoint_times();
                ends.partition_point(|w| *w < t).min(ends.len().saturating_sub(1))
            }
        }
    }

    /// A bound of each joint's speed over the whole motion \[rad/s\] (what a collision check
    /// steps by): the closed-form peaks of rest-to-rest scalings; the time-optimal profile's own
    /// bound capped at 1 % over `velocity_limits`; for a Cartesian path, timed within the limits,
    /// 1 % over them.
    pub fn joint_speed_bound(&self, velocity_limits: &DualJointVector) -> DualJointVector {
        match self {
            Self::Segments(t) => t.peaks().0,
            Self::Optimal(t) => {
                let bound = t.joint_speed_bound();
                std::array::from_fn(|k| bound[k].min(1.01 * velocity_limits[k]))
            }
            Self::Path(_) => std::array::from_fn(|k| 1.01 * velocity_limits[k]),
        }
    }
}

/// Rest-to-rest segments through both arms' joint waypoints (one scaling per segment for all 14
/// joints; `durations` one per segment, or the shortest within `limits`).
pub fn joint_space(
    waypoints: &[DualJointVector],
    profile: Profile,
    durations: Option<&[f64]>,
    limits: &TimingLimits<DUAL_JOINTS>,
) -> Result<BothArmsTrajectory, PlanError> {
    plan(waypoints, profile, durations, limits).map(BothArmsTrajectory::Segments)
}

/// The time-optimal trajectory through both arms' joint waypoints, blends of at most
/// `max_deviation` \[rad\] (14-joint max-norm), within `limits`; with `effort`, each arm's
/// torques (its own rigid-body model) within `effort_limits` \[N·m\] too.
pub fn time_optimal(
    waypoints: &[DualJointVector],
    max_deviation: f64,
    limits: &TimingLimits<DUAL_JOINTS>,
    effort: Option<(&BothArms, DualJointVector)>,
    settings: &Settings,
) -> Result<BothArmsTrajectory, TimeOptimalError> {
    let limits = Limits { velocity: limits.velocity, acceleration: limits.acceleration };
    match effort {
        Some((dynamics, effort_limits)) => {
            let effort = Effort { dynamics, limits: effort_limits };
            optimal::time_optimal_reachability(waypoints, max_deviation, &limits, Some(&effort), settings)
        }
        None => optimal::time_optimal(waypoints, max_deviation, &limits, settings),
    }
    .map(BothArmsTrajectory::Optimal)
}

/// The carry: the left end-effector through `problem.waypoints`, the right one at the relative
/// pose, timed with `profile` (`None`: time-optimally along the samples) within the joint
/// `limits` and the Cartesian `caps`. A carry that
/// stops short is timed to where it stopped (`path.stopped_by` says why).
pub fn carry(
    arms: &ArmPair<ArmKinematics<'_>>,
    problem: &CarryProblem<'_>,
    filter: &impl PairFilter,
    profile: Option<Profile>,
    limits: &TimingLimits<DUAL_JOINTS>,
    caps: &CartesianCaps,
) -> Result<BothArmsTrajectory, CarryError> {
    let path = dual_carry::carry(arms, problem, filter)?;
    Ok(BothArmsTrajectory::Path(Box::new(TimedCarry::new(path, profile, limits, caps))))
}

/// Both hands along their own lines, in step, timed as [`carry`].
pub fn in_step(
    arms: &ArmPair<ArmKinematics<'_>>,
    problem: &InStepProblem<'_>,
    filter: &impl PairFilter,
    profile: Option<Profile>,
    limits: &TimingLimits<DUAL_JOINTS>,
    caps: &CartesianCaps,
) -> Result<BothArmsTrajectory, CarryError> {
    let path = dual_carry::in_step(arms, problem, filter)?;
    Ok(BothArmsTrajectory::Path(Box::new(TimedCarry::new(path, profile, limits, caps))))
}

/// A both-arm trajectory sampled at a fixed step.
#[derive(Clone, Debug, PartialEq)]
pub struct Sampled {
    /// Sample times \[s\], `0, dt, …`, the last exactly the duration.
    pub times: Vec<f64>,
    /// Positions \[rad\].
    pub q: Vec<DualJointVector>,
    /// Velocities \[rad/s\].
    pub v: Vec<DualJointVector>,
    /// Accelerations \[rad/s²\].
    pub a: Vec<DualJointVector>,
}

/// Samples `trajectory` every `dt` \[s\], at most `max_samples` (`None` beyond, or for a `dt`
/// that is not positive).
pub fn sample(trajectory: &BothArmsTrajectory, dt: f64, max_samples: usize) -> Option<Sampled> {
    let duration = trajectory.duration();
    if sample_count(duration, dt)? > max_samples {
        return None;
    }
    let times = sample_times(duration, dt);
    let (mut q, mut v, mut a) =
        (Vec::with_capacity(times.len()), Vec::with_capacity(times.len()), Vec::with_capacity(times.len()));
    for &t in &times {
        let s = trajectory.sample(t);
        q.push(s.q);
        v.push(s.v);
        a.push(s.a);
    }
    Some(Sampled { times, q, v, a })
}

/// The full joint names of both arms in 14-vector order: `left_s0` … `left_w2`, `right_s0` …
/// `right_w2`.
pub fn joint_names() -> [String; DUAL_JOINTS] {
    std::array::from_fn(|k| {
        let side = if k < N_JOINTS { Side::Left } else { Side::Right };
        format!("{}_{}", side.as_str(), JOINT_NAMES[k % N_JOINTS])
    })
}

impl Sampled {
    /// One `JointTrajectory` per limb, on the same times.
    pub fn joint_trajectories(&self) -> ArmPair<JointTrajectory> {
        let names = joint_names();
        let limb = |side: Side| {
            let off = if side == Side::Left { 0 } else { N_JOINTS };
            let columns: Vec<usize> = (off..off + N_JOINTS).collect();
            output::joint_trajectory(
                &names[off..off + N_JOINTS],
                &columns,
                &self.times,
                &self.q,
                &self.v,
                &self.a,
            )
        };
        ArmPair::new(limb(Side::Left), limb(Side::Right))
    }

    /// CSV text with both arms' columns (`time,left_s0_position,…,right_w2_acceleration`).
    pub fn csv(&self) -> String {
        let names = joint_names();
        let names: [&str; DUAL_JOINTS] = std::array::from_fn(|k| names[k].as_str());
        output::csv(&names, &self.times, &self.q, &self.v, &self.a)
    }
}

/// A both-arm path timed by one rest-to-rest scaling of its path parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct TimedPath {
    /// The scaling of the path parameter `σ ∈ [0, 1]` (sample `i` of `N + 1` at `σ = i/N`).
    pub scaling: TimeScaling,
    /// The time of each sample \[s\].
    pub times: Vec<f64>,
    /// Bounds on each joint's speed and acceleration over the path \[rad/s, rad/s²\]: from the
    /// path's finite differences and the scaling's peaks.
    pub peak_velocity: DualJointVector,
    /// See `peak_velocity`.
    pub peak_acceleration: DualJointVector,
    /// What sets the scaling's pace (`None` for a path that does not move).
    pub paced_by: Option<Pace>,
}

/// What sets the pace of one rest-to-rest scaling of a whole path: the largest of its caps,
/// found at one sample and applied to all of them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pace {
    /// A hand's Cartesian speed cap (the `rate_cap` given).
    HandSpeed,
    /// Joint `joint`'s velocity limit over its largest rate of travel `|q′|`, at `sample`.
    Velocity {
        /// Joint index (0…13).
        joint: usize,
        /// The sample where `|q′|` is largest.
        sample: usize,
    },
    /// Joint `joint`'s acceleration limit over its largest curvature `|q″|`, at `sample`.
    Curvature {
        /// Joint index (0…13).
        joint: usize,
        /// The sample where `|q″|` is largest.
        sample: usize,
    },
    /// Joint `joint`'s acceleration limit over its largest `|q′|` (the path acceleration).
    Acceleration {
        /// Joint index (0…13).
        joint: usize,
        /// The sample where `|q′|` is largest.
        sample: usize,
    },
}

/// Times a sampled both-arm path (equally spaced in its parameter, as [`dual_carry::carry`] and [`dual_carry::in_step`]
/// give it within a segment) with one rest-to-rest scaling `σ(t)` of the existing
/// [`crate::trajectory`] timing, so that both arms start and arrive together.
///
/// With `q'` and `q''` the path's first and second central differences in `σ`, the joint
/// velocity is `q' σ̇` and the acceleration `q'' σ̇² + q' σ̈`; the caps
/// `σ̇ ≤ min_k V_k / max|q'_k|`, `σ̇² ≤ min_k A_k / (2 max|q''_k|)` and
/// `|σ̈| ≤ min_k A_k / (2 max|q'_k|)` keep every joint within `velocity` and `acceleration`
/// (on the sampled derivatives). The shortest scaling of `profile` within them is taken; each
/// sample's time is where `σ(t) = i/N`. Conservative where the time-optimal timing is not: a
/// path that is slow only in places is slow everywhere.
pub fn time_path(
    path: &[DualJointVector],
    profile: Profile,
    velocity: &DualJointVector,
    acceleration: &DualJointVector,
) -> TimedPath {
    time_path_capped(path, profile, velocity, acceleration, f64::INFINITY)
}

/// [`time_path`] with `σ̇` also at most `rate_cap` \[1/s\] (a Cartesian speed cap: a hand that
/// travels `d` metres over the path moves at most `d · rate_cap` m/s).
pub fn time_path_capped(
    path: &[DualJointVector],
    profile: Profile,
    velocity: &DualJointVector,
    acceleration: &DualJointVector,
    rate_cap: f64,
) -> TimedPath {
    let n = path.len().saturating_sub(1);
    let mut d1 = [0.0f64; DUAL_JOINTS];
    let mut d2 = [0.0f64; DUAL_JOINTS];
    // Where each joint's |q′| and |q″| are largest.
    let (mut at1, mut at2) = ([0usize; DUAL_JOINTS], [0usize; DUAL_JOINTS]);
    if n >= 1 {
        let h = 1.0 / n as f64;
        for i in 0..=n {
            let (a, b) = (i.saturating_sub(1), (i + 1).min(n));
            for k in 0..DUAL_JOINTS {
                let x1 = ((path[b][k] - path[a][k]) / ((b - a) as f64 * h)).abs();
                if x1 > d1[k] {
                    (d1[k], at1[k]) = (x1, i);
                }
                if i > 0 && i < n {
                    let x2 = ((path[i + 1][k] - 2.0 * path[i][k] + path[i - 1][k]) / (h * h)).abs();
                    if x2 > d2[k] {
                        (d2[k], at2[k]) = (x2, i);
                    }
                }
            }
        }
    }
    let (mut rate_pace, mut accel_pace) = ((rate_cap, Pace::HandSpeed), (f64::INFINITY, None));
    for k in 0..DUAL_JOINTS {
        if d1[k] > 0.0 {
            let (v, a) = (velocity[k] / d1[k], acceleration[k] / (2.0 * d1[k]));
            if v < rate_pace.0 {
                rate_pace = (v, Pace::Velocity { joint: k, sample: at1[k] });
            }
            if a < accel_pace.0 {
                accel_pace = (a, Some(Pace::Acceleration { joint: k, sample: at1[k] }));
            }
        }
        if d2[k] > 0.0 {
            let c = (acceleration[k] / (2.0 * d2[k])).sqrt();
            if c < rate_pace.0 {
                rate_pace = (c, Pace::Curvature { joint: k, sample: at2[k] });
            }
        }
    }
    let (rate_cap, accel_cap) = (rate_pace.0, accel_pace.0);
    let scaling = TimeScaling::shortest(profile, rate_cap, accel_cap);
    // The cap that sets the duration: the one whose scaling alone is the longer.
    let by_rate = TimeScaling::shortest(profile, rate_cap, f64::INFINITY).duration;
    let by_accel = TimeScaling::shortest(profile, f64::INFINITY, accel_cap).duration;
    let paced_by = if scaling.duration <= 0.0 {
        None
    } else if by_rate >= by_accel || accel_pace.1.is_none() {
        Some(rate_pace.1)
    } else {
        accel_pace.1
    };
    let big_t = scaling.duration;
    let times = (0..=n)
        .map(|i| {
            if i == 0 {
                return 0.0;
            }
            if i == n {
                return big_t;
            }
            // σ(t) is monotone: bisection to 1e-12 of the duration.
            let target = i as f64 / n as f64;
            let (mut lo, mut hi) = (0.0, big_t);
            while hi - lo > 1e-12 * big_t.max(1e-300) {
                let mid = 0.5 * (lo + hi);
                if scaling.eval(mid).0 < target { lo = mid } else { hi = mid }
            }
            0.5 * (lo + hi)
        })
        .collect();
    let (rate, accel) = if big_t > 0.0 { (scaling.peak_rate(), scaling.peak_accel()) } else { (0.0, 0.0) };
    TimedPath {
        scaling,
        times,
        peak_velocity: std::array::from_fn(|k| d1[k] * rate),
        peak_acceleration: std::array::from_fn(|k| d2[k] * rate * rate + d1[k] * accel),
        paced_by,
    }
}

#[cfg(test)]
mod tests {
    use std::time::{Duration, Instant};

    use super::*;
    use crate::kinematics::dual::carry::Sampling;
    use crate::kinematics::dual::ik::{AcceptAll, ArmOptions, DualIkProblem, PoseError, solve};
    use crate::kinematics::dual::{arms, hand_poses, relative_pose, split};
    use crate::kinematics::ik::{IkStatus, Tolerance};
    use crate::math::{Mat3, Se3, Vec3};
    use crate::model::{KinematicModel, Robot};

    fn robot() -> &'static Robot {
        static ROBOT: std::sync::OnceLock<Robot> = std::sync::OnceLock::new();
        ROBOT.get_or_init(Robot::embedded)
    }

    fn kin() -> ArmPair<ArmKinematics<'static>> {
        arms(robot(), KinematicModel::Urdf)
    }

    fn limits() -> TimingLimits<DUAL_JOINTS> {
        let a = kin();
        TimingLimits {
            velocity: std::array::from_fn(|k| {
                if k < N_JOINTS { a.left.limits[k].velocity } else { a.right.limits[k - N_JOINTS].velocity }
            }),
            acceleration: [4.0; DUAL_JOINTS],
        }
    }

    const UNTUCKED: DualJointVector =
        [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5, 0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5];

    fn waypoints() -> Vec<DualJointVector> {
        let mut b = UNTUCKED;
        b[0] += 0.6; // the left arm swings far
        b[N_JOINTS + 3] -= 0.2; // the right one moves a little
        let mut c = b;
        c[N_JOINTS] -= 0.5;
        c[2] += 0.3;
        vec![UNTUCKED, b, c]
    }

    /// Every sample within the caps (a small margin for the sampled derivatives), both arms at
    /// rest at the start and at the end, at the first and last waypoints.
    fn check_start_and_arrival(
        s: &Sampled,
        first: &DualJointVector,
        last: &DualJointVector,
        lim: &TimingLimits<DUAL_JOINTS>,
        margin: f64,
    ) {
        let n = s.times.len() - 1;
        for k in 0..DUAL_JOINTS {
            assert!((s.q[0][k] - first[k]).abs() < 1e-9 && (s.q[n][k] - last[k]).abs() < 1e-9, "joint {k}");
            assert!(s.v[0][k].abs() < 1e-9 && s.v[n][k].abs() < 1e-9, "joint {k} at rest at both ends");
        }
        for i in 0..=n {
            for k in 0..DUAL_JOINTS {
                assert!(s.v[i][k].abs() <= lim.velocity[k] * margin, "sample {i} joint {k}: {}", s.v[i][k]);
                assert!(
                    s.a[i][k].abs() <= lim.acceleration[k] * margin,
                    "sample {i} joint {k}: {}",
                    s.a[i][k]
                );
            }
        }
    }

    /// The joint waypoints come back as given, each with the time it is reached; the segment at a
    /// time between two waypoints is the one between them; the speed bound of rest-to-rest
    /// segments is no lower than any sampled speed.
    #[test]
    fn joint_space_waypoints_segments_and_speed_bound() {
        let w = waypoints();
        let lim = limits();
        let tr = joint_space(&w, Profile::Quintic, None, &lim).unwrap();
        assert_eq!(tr.waypoints(), w);
        let times = tr.waypoint_times();
        assert_eq!(times.len(), 3);
        assert_eq!(times[0], 0.0);
        for i in 0..2 {
            assert_eq!(tr.segment_at(0.5 * (times[i] + times[i + 1])), i);
        }
        assert_eq!(tr.segment_at(times[2] + 1.0), 1);
        let bound = tr.joint_speed_bound(&lim.velocity);
        let s = sample(&tr, 0.005, 100_000).unwrap();
        for v in &s.v {
            assert!((0..DUAL_JOINTS).all(|k| v[k].abs() <= bound[k] * (1.0 + 1e-9)));
        }
    }

    /// Both arms start moving together and arrive together: within a segment every one of the
    /// 14 joints has covered the same fraction of its travel.
    #[test]
    fn joint_space_profiles_move_both_arms_as_one_path() {
        let w = waypoints();
        let lim = limits();
        for profile in [Profile::Quintic, Profile::Cubic, Profile::Trapezoidal] {
            let tr = joint_space(&w, profile, None, &lim).unwrap();
            let BothArmsTrajectory::Segments(seg) = &tr else { panic!() };
            for s in &seg.segments {
                for f in [0.1, 0.5, 0.9] {
                    let st = s.eval(s.scaling.duration * f);
                    let moving: Vec<f64> = (0..DUAL_JOINTS)
                        .filter(|&k| s.delta[k].abs() > 1e-12)
                        .map(|k| (st.q[k] - s.start[k]) / s.delta[k])
                        .collect();
                    assert!(moving.len() >= 2);
                    assert!(moving.iter().all(|x| (x - moving[0]).abs() < 1e-12), "{profile:?}");
                }
            }
            let times = tr.waypoint_times();
            for (i, t) in times.iter().enumerate() {
                let st = tr.sample(*t);
                assert!((0..DUAL_JOINTS).all(|k| (st.q[k] - w[i][k]).abs() < 1e-12));
            }
            let s = sample(&tr, 0.01, 100_000).unwrap();
            check_start_and_arrival(&s, &w[0], &w[2], &lim, 1.0 + 1e-9);
        }
    }

    #[test]
    fn time_optimal_times_the_14_joints_together() {
        let w = waypoints();
        let lim = limits();
        let tr = time_optimal(&w, 0.05, &lim, None, &Settings::default()).unwrap();
        let s = sample(&tr, 0.001, 100_000).unwrap();
        check_start_and_arrival(&s, &w[0], &w[2], &lim, 1.0 + 1e-3);
        // Faster than stopping at the middle waypoint.
        let rest = joint_space(&w, Profile::Trapezoidal, None, &lim).unwrap();
        assert!(tr.duration() < rest.duration());
    }

    #[test]
    fn a_joint_trajectory_per_limb_and_both_arms_in_the_csv() {
        let tr = joint_space(&waypoints(), Profile::Quintic, None, &limits()).unwrap();
        let s = sample(&tr, 0.05, 100_000).unwrap();
        let jt = s.joint_trajectories();
        assert_eq!(jt.left.joint_names[0], "left_s0");
        assert_eq!(jt.right.joint_names[6], "right_w2");
        assert_eq!(jt.left.points.len(), s.times.len());
        assert_eq!(jt.right.points.len(), s.times.len());
        let last = s.times.len() - 1;
        assert_eq!(jt.left.points[last].time_from_start, jt.right.points[last].time_from_start);
        assert_eq!(jt.left.points[last].positions, s.q[last][..N_JOINTS].to_vec());
        assert_eq!(jt.right.points[last].positions, s.q[last][N_JOINTS..].to_vec());
        let csv = s.csv();
        let header = csv.lines().next().unwrap();
        assert_eq!(header.split(',').count(), 1 + 3 * DUAL_JOINTS);
        assert!(header.starts_with("time,left_s0_position,left_s0_velocity"));
        assert!(header.ends_with("right_w2_velocity,right_w2_acceleration"));
        assert_eq!(csv.lines().count(), 1 + s.times.len());
        assert!(sample(&tr, 1e-9, 1000).is_none(), "the sample cap holds");
    }

    fn rot_x(a: f64) -> Mat3 {
        Mat3::new(1.0, 0.0, 0.0, 0.0, a.cos(), -a.sin(), 0.0, a.sin(), a.cos())
    }

    /// A 0.3 m carry timed as one path: at every time sample (between the IK samples too) the
    /// relative pose holds within 0.1 mm and 0.1°, the joints stay within their caps, and both
    /// arms arrive together.
    #[test]
    fn a_timed_carry_holds_the_relative_pose_between_samples_too() {
        let a = kin();
        let x_base_left = Se3::new(rot_x(std::f64::consts::FRAC_PI_2), Vec3::new(0.75, 0.15, 0.05));
        let rel = Se3::new(rot_x(std::f64::consts::PI), Vec3::new(0.0, 0.0, 0.3));
        let far = Instant::now() + Duration::from_secs(60);
        let mut p = DualIkProblem::new(&a, ArmPair::new(Some(x_base_left), None), Some(rel), far);
        p.rng_seed = 1;
        let out = solve(&a, &p, &AcceptAll).unwrap();
        assert_eq!(out.status, IkStatus::Solved);
        let start = out.solutions[0].joints;
        let end = [Se3::new(x_base_left.rotation, x_base_left.translation + Vec3::new(0.0, 0.0, 0.3))];
        let opts = ArmPair::new(ArmOptions::new(a.left.limits), ArmOptions::new(a.right.limits));
        let problem = CarryProblem {
            start,
            waypoints: &end,
            x_left_right: Some(rel),
            arm: opts,
            sampling: Sampling::default(),
            tolerance: Tolerance::default(),
            deadline: far,
        };
        let lim = limits();
        let caps = CartesianCaps { linear_speed: 0.2, angular_speed: 1.0 };
        let mut durations = Vec::new();
        for profile in [None, Some(Profile::Quintic)] {
            let tr = carry(&a, &problem, &AcceptAll, profile, &lim, &caps).unwrap();
            // The scaling's caps come from the samples' central differences, not the Hermite
            // curve's own derivatives: within 2 % there; the time-optimal timing within 0.1 %.
            let margin = if profile.is_none() { 1.0 + 1e-3 } else { 1.02 };
            check_timed_carry(&tr, &start, &rel, &end[0], &lim, margin);
            durations.push(tr.duration());
        }
        // Time-optimal along the samples: about the line at the hand's speed cap (0.3 m at
        // 0.2 m/s, and the ramps), faster than one quintic scaling (1.875 × 0.3 m / 0.2 m/s at
        // best).
        assert!(durations[0] < 1.7 && durations[0] > 1.5, "{durations:?}");
        assert!(durations[0] < durations[1] && durations[1] >= 2.8, "{durations:?}");
    }

    /// The checks of a timed carry: its waypoints and their times, the caps at every sample, the
    /// relative pose held between the IK samples, the hand's speed cap, the arrival.
    fn check_timed_carry(
        tr: &BothArmsTrajectory,
        start: &ArmPair<crate::model::JointVector>,
        rel: &Se3,
        end: &Se3,
        lim: &TimingLimits<DUAL_JOINTS>,
        margin: f64,
    ) {
        let a = kin();
        let start = *start;
        let BothArmsTrajectory::Path(path) = &tr else { panic!() };
        assert_eq!(path.path.stopped_by, None);
        assert_eq!(path.waypoint_times(), vec![tr.duration()]);
        // The answer's view: the start and the one waypoint, at 0 and at the end.
        assert_eq!(tr.waypoint_times(), vec![0.0, tr.duration()]);
        let w = tr.waypoints();
        assert_eq!(w, vec![start.joined(), path.path.samples.last().unwrap().joints]);
        assert_eq!((tr.segment_at(0.0), tr.segment_at(tr.duration() + 1.0)), (0, 0));
        let s = sample(tr, 0.002, 100_000).unwrap();
        check_start_and_arrival(&s, &start.joined(), &path.path.samples.last().unwrap().joints, lim, margin);
        let chains = ArmPair::new(a.left.chain, a.right.chain);
        let mut fastest = 0.0f64;
        for i in 0..s.times.len() {
            let x = hand_poses(chains, &split(&s.q[i]));
            let e = PoseError::between(rel, &relative_pose(&x.left, &x.right));
            assert!(e.position <= 1e-4 && e.orientation <= 0.1f64.to_radians(), "t = {}: {e:?}", s.times[i]);
            if i > 0 {
                let prev = hand_poses(chains, &split(&s.q[i - 1]));
                let speed =
                    (x.left.translation - prev.left.translation).norm() / (s.times[i] - s.times[i - 1]);
                fastest = fastest.max(speed);
            }
        }
        assert!(fastest <= 0.2 * margin, "the hand's speed cap: {fastest} m/s");
        let x_end = hand_poses(chains, &split(s.q.last().unwrap())).left;
        assert!((x_end.translation - end.translation).norm() < 1e-5);
    }
}
