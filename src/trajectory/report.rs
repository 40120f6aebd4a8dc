//! What a timed trajectory amounts to, as data: its samples every `dt`, the torques along them
//! (inverse dynamics of each sample), the peaks against the caps, the effort report, the waypoint
//! times, and what is particular to its kind (the time-optimal timing's active limits, a
//! Cartesian path's stop, a smoothing's window). Generic over the number of joints `N`: one
//! arm's 7, or both arms' 14 as one path (left s0…w2, then right).
//!
//! [`report`] builds a [`TrajectoryReport`] from any [`TimedMotion`]: the service's one-arm
//! [`Timed`], the both-arm [`BothArmsTrajectory`], or a bare [`TimeOptimalTrajectory`] of any
//! `N`. [`time_optimal_report`] times a joint-space polyline with the time-optimal profile and
//! reports it in one call (what a motion planner needs for its path). No HTTP or JSON here: the
//! answers' units, names and prose are the API's.
//!
//! Joint angles in rad (rad/s, rad/s²), torques in N·m, times in s.

use std::ops::Range;

use crate::kinematics::dual::carry::StopReason as CarryStopReason;
use crate::kinematics::dual::ik::PoseError;
use crate::kinematics::dual::{ArmKinematics, ArmPair, DUAL_JOINTS, split};
use crate::kinematics::fk::{end_effector, hand_pose};
use crate::math::Se3;
use crate::model::{Chain, JointVector, N_JOINTS};
use crate::trajectory::both_arms::{BothArmsTrajectory, CarryTiming, Pace};
use crate::trajectory::cartesian::StopReason as LineStopReason;
use crate::trajectory::effort::{self, EffortReport};
use crate::trajectory::output::{self, JointTrajectory};
use crate::trajectory::smoothing::Smoothed;
use crate::trajectory::time_optimal::{
    self, ActiveLimit, Effort, LimitKind, Limits, Method, Settings, TimeOptimalError, TimeOptimalTrajectory,
};
use crate::trajectory::timed::Timed;
use crate::trajectory::{JointState, TimingLimits, sample_count, sample_times};

/// A timed joint motion of `N` joints, as [`report`] reads it.
pub trait TimedMotion<const N: usize> {
    /// The whole motion's duration \[s\].
    fn duration(&self) -> f64;
    /// Positions, velocities and accelerations at `t` \[s\].
    fn state(&self, t: f64) -> JointState<N>;
    /// The waypoints as joint vectors \[rad\].
    fn waypoints(&self) -> Vec<[f64; N]>;
    /// When each waypoint is passed \[s\].
    fn waypoint_times(&self) -> Vec<f64>;
    /// Each segment's duration \[s\] (waypoint `i` to `i + 1`).
    fn segment_durations(&self) -> Vec<f64> {
        self.waypoint_times().windows(2).map(|w| w[1] - w[0]).collect()
    }
    /// The peaks and whether they are within `limits` (see [`TimingLimits::measured_peaks`],
    /// which this default is).
    fn peaks(
        &self,
        limits: &TimingLimits<N>,
        v: &[[f64; N]],
        a: &[[f64; N]],
        torques: Option<(&[[f64; N]], &[f64; N])>,
    ) -> ([f64; N], [f64; N], bool) {
        limits.measured_peaks(v, a, torques)
    }
    /// The time-optimal method that timed it, if it is time-optimal (or a Cartesian line).
    fn method(&self) -> Option<Method>;
    /// The time-optimal timing's active limits (`None`: not time-optimally timed along a
    /// blended path).
    fn active_limits(&self) -> Option<&[ActiveLimit]> {
        None
    }
    /// A Cartesian path's outcome (`None`: a joint-space path).
    fn path_outcome(&self) -> Option<PathOutcome> {
        None
    }
    /// A jerk-limited smoothing's figures (`None`: not smoothed).
    fn smoothing(&self) -> Option<SmoothingSummary> {
        None
    }
}

/// Why a Cartesian path stopped short: one arm's line, or both arms' path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StopCause {
    /// One arm's Cartesian line ([`crate::trajectory::cartesian`]).
    Line(LineStopReason),
    /// Both arms' Cartesian path ([`crate::kinematics::dual::carry`]).
    Carry(CarryStopReason),
}

/// Where and why a Cartesian path stopped short.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathStop {
    /// Why.
    pub reason: StopCause,
    /// The waypoint the unfinished line leads to (0-based).
    pub waypoint: usize,
    /// The share of that line achieved, in \[0, 1).
    pub segment_fraction: f64,
    /// One arm's: the end-effector pose it stops at (base frame).
    pub reached: Option<Se3>,
}

/// What a Cartesian path achieved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathOutcome {
    /// The share of the path's steps achieved, in \[0, 1\].
    pub fraction: f64,
    /// Where it stopped short, if it did.
    pub stop: Option<PathStop>,
    /// The number of joint samples the path was solved at (by IK along its lines).
    pub samples: usize,
    /// Both arms' path timed by one rest-to-rest scaling: what sets its pace.
    pub paced_by: Option<Pace>,
    /// Both arms' carry: the largest error of the relative pose over the samples.
    pub max_relative_error: Option<PoseError>,
}

/// The figures of a jerk-limited smoothing ([`crate::trajectory::smoothing`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SmoothingSummary {
    /// The averaging window `τ` \[s\].
    pub window: f64,
    /// Duration added to the time-optimal one \[s\] (`τ` per rest-to-rest piece).
    pub added_duration: f64,
    /// Bound on every sample's distance from the blended path \[rad, joint-space Euclidean\].
    pub max_path_deviation: f64,
}

/// What [`report`] needs besides the motion.
pub struct ReportSpec<'a, const N: usize> {
    /// The caps the peaks are checked against \[rad/s, rad/s²\].
    pub limits: TimingLimits<N>,
    /// Sampling step \[s\].
    pub dt: f64,
    /// Most samples (`duration / dt + 1`).
    pub max_samples: usize,
    /// With torques: the dynamics they are computed by (RNEA per sample) and the effort limits
    /// they are reported against.
    pub effort: Option<&'a Effort<'a, N>>,
    /// Whether the timing kept the torques within the effort limits: `within_limits` then
    /// checks them too (within 0.1 %), and the report has the effort stretches of the timing
    /// (`limited_by`).
    pub effort_bounds_timing: bool,
}

/// A timed trajectory sampled every `dt`, with its torques, peaks and effort report.
#[derive(Clone, Debug, PartialEq)]
pub struct TrajectoryReport<const N: usize> {
    /// Total duration \[s\].
    pub duration: f64,
    /// Sampling step \[s\].
    pub dt: f64,
    /// Sample times \[s\]: `0, dt, 2dt, …` and the end.
    pub times: Vec<f64>,
    /// Positions at each sample \[rad\].
    pub positions: Vec<[f64; N]>,
    /// Velocities at each sample \[rad/s\].
    pub velocities: Vec<[f64; N]>,
    /// Accelerations at each sample \[rad/s²\].
    pub accelerations: Vec<[f64; N]>,
    /// With dynamics: inverse-dynamics torques at each sample \[N·m\].
    pub torques: Option<Vec<[f64; N]>>,
    /// With dynamics: the torques against the effort limits.
    pub effort: Option<EffortReport<N>>,
    /// Largest speed of each joint \[rad/s\].
    pub peak_velocity: [f64; N],
    /// Largest acceleration magnitude of each joint \[rad/s²\].
    pub peak_acceleration: [f64; N],
    /// Whether the peaks (and, when the timing bounds them, the torques) are within the caps.
    pub within_limits: bool,
    /// The waypoints as joint vectors \[rad\].
    pub waypoints: Vec<[f64; N]>,
    /// When each waypoint is passed \[s\].
    pub waypoint_times: Vec<f64>,
    /// Each segment's duration \[s\].
    pub segment_durations: Vec<f64>,
    /// The time-optimal method, if any.
    pub method: Option<Method>,
    /// When the timing bounds the torques: the stretches during which an effort limit is active.
    pub limited_by: Option<Vec<ActiveLimit>>,
    /// A Cartesian path's outcome.
    pub path: Option<PathOutcome>,
    /// A smoothing's figures.
    pub smoothing: Option<SmoothingSummary>,
}

/// Why no report was made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ReportError {
    /// The sampling step is not a positive finite number, or gives too many samples.
    #[error(
        "{duration:.3} s at dt = {dt} s gives more than {max_samples} samples (the server's cap); use a larger dt"
    )]
    TooManySamples {
        /// The motion's duration \[s\].
        duration: f64,
        /// The step asked for \[s\].
        dt: f64,
        /// The cap.
        max_samples: usize,
    },
    /// The time-optimal timing failed.
    #[error(transparent)]
    Timing(#[from] TimeOptimalError),
}

/// Samples `motion` every `spec.dt` and reports it: torques by `spec.effort`'s dynamics (RNEA per
/// sample), peaks, effort stretches and what is particular to its kind. Fails, before sampling,
/// when the step gives more than `spec.max_samples` samples (or is not positive).
pub fn report<const N: usize>(
    motion: &impl TimedMotion<N>,
    spec: &ReportSpec<'_, N>,
) -> Result<TrajectoryReport<N>, ReportError> {
    let duration = motion.duration();
    check_sample_count(duration, spec.dt, spec.max_samples)?;
    let times = sample_times(duration, spec.dt);
    let n = times.len();
    let (mut q, mut v, mut a) = (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
    for &t in &times {
        let s = motion.state(t);
        q.push(s.q);
        v.push(s.v);
        a.push(s.a);
    }
    let torques: Option<Vec<[f64; N]>> =
        spec.effort.map(|e| (0..n).map(|i| e.dynamics.torques(&q[i], &v[i], &a[i])).collect());
    let effort_limits = spec.effort.map(|e| e.limits);
    let checked = match (&torques, &effort_limits) {
        (Some(t), Some(l)) if spec.effort_bounds_timing => Some((t.as_slice(), l)),
        _ => None,
    };
    let (peak_velocity, peak_acceleration, within_limits) = motion.peaks(&spec.limits, &v, &a, checked);
    let effort = match (&torques, &effort_limits) {
        (Some(t), Some(l)) => Some(effort::effort_report(&times, t, l)),
        _ => None,
    };
    let limited_by = motion
        .active_limits()
        .filter(|_| spec.effort_bounds_timing)
        .map(|active| active.iter().filter(|l| l.kind == LimitKind::Effort).copied().collect());
    Ok(TrajectoryReport {
        duration,
        dt: spec.dt,
        times,
        positions: q,
        velocities: v,
        accelerations: a,
        torques,
        effort,
        peak_velocity,
        peak_acceleration,
        within_limits,
        waypoints: motion.waypoints(),
        waypoint_times: motion.waypoint_times(),
        segment_durations: motion.segment_durations(),
        method: motion.method(),
        limited_by,
        path: motion.path_outcome(),
        smoothing: motion.smoothing(),
    })
}

/// The number of samples of `duration` \[s\] every `dt` \[s\] ([`sample_count`]), or the
/// error of more than `max_samples` (or of a `dt` that is not positive): what [`report`] checks
/// first, for a caller that must refuse a request before other costly work.
pub fn check_sample_count(duration: f64, dt: f64, max_samples: usize) -> Result<usize, ReportError> {
    match sample_count(duration, dt) {
        Some(n) if n <= max_samples => Ok(n),
        _ => Err(ReportError::TooManySamples { duration, dt, max_samples }),
    }
}

impl<const N: usize> TrajectoryReport<N> {
    /// The ROS 1 `JointTrajectory` of the joints `joints` (indices into each sample: `0..7`
    /// for one arm; `0..7` and `7..14` for each limb of both), named `names` \[rad\].
    pub fn joint_trajectory(&self, names: &[String], joints: Range<usize>) -> JointTrajectory {
        let columns: Vec<usize> = joints.collect();
        output::joint_trajectory(
            names,
            &columns,
            &self.times,
            &self.positions,
            &self.velocities,
            &self.accelerations,
        )
    }
}

/// The time-optimal trajectory through the joint-space polyline `waypoints` \[rad\], blends of
/// at most `max_deviation` \[rad\], within `limits`; with `effort`, the torques within its limits
/// too (reachability analysis, TOPP-RA), else by phase-plane integration (Kunz & Stilman).
pub fn time_optimal_timing<const N: usize>(
    waypoints: &[[f64; N]],
    max_deviation: f64,
    limits: &TimingLimits<N>,
    effort: Option<&Effort<'_, N>>,
    settings: &Settings,
) -> Result<TimeOptimalTrajectory<N>, TimeOptimalError> {
    let caps = Limits { velocity: limits.velocity, acceleration: limits.acceleration };
    match effort {
        Some(e) => {
            time_optimal::time_optimal_reachability(waypoints, max_deviation, &caps, Some(e), settings)
        }
        None => time_optimal::time_optimal(waypoints, max_deviation, &caps, settings),
    }
}

/// Times the joint-space polyline `waypoints` \[rad\] (7 joints for one arm, 14 for both as
/// one path) with the time-optimal profile ([`time_optimal_timing`], default settings) and
/// reports it sampled every `dt` \[s\] (at most `max_samples` samples): the entry point for a
/// caller with a planned path, such as a motion planner. With `effort`, the timing keeps the
/// torques within its limits and the report has the torques, their effort report and the
/// stretches an effort limit bounds. Returns the trajectory too (for collision checks along it:
/// [`TimeOptimalTrajectory::segment_at`], [`TimeOptimalTrajectory::joint_speed_bound`]).
pub fn time_optimal_report<const N: usize>(
    waypoints: &[[f64; N]],
    max_deviation: f64,
    limits: &TimingLimits<N>,
    effort: Option<&Effort<'_, N>>,
    dt: f64,
    max_samples: usize,
) -> Result<(TimeOptimalTrajectory<N>, TrajectoryReport<N>), ReportError> {
    let tr = time_optimal_timing(waypoints, max_deviation, limits, effort, &Settings::default())?;
    let spec =
        ReportSpec { limits: *limits, dt, max_samples, effort, effort_bounds_timing: effort.is_some() };
    let r = report(&tr, &spec)?;
    Ok((tr, r))
}

/// The end-effector (hand, or the tool `x_hand_tool`) pose at each of `positions` \[rad\] by FK,
/// in the chain's base frame.
pub fn hand_path(chain: &Chain, x_hand_tool: Option<&Se3>, positions: &[JointVector]) -> Vec<Se3> {
    positions.iter().map(|q| end_effector(hand_pose(chain, q), x_hand_tool)).collect()
}

/// Both end-effectors' poses at each of both arms' `positions` \[rad\] by FK, each in its
/// chain's base frame.
pub fn hand_paths(
    arms: &ArmPair<ArmKinematics<'_>>,
    x_hand_tools: &ArmPair<Option<Se3>>,
    positions: &[[f64; DUAL_JOINTS]],
) -> Vec<ArmPair<Se3>> {
    positions
        .iter()
        .map(|q| {
            let qs = split(q);
            ArmPair::new(
                end_effector(hand_pose(arms.left.chain, &qs.left), x_hand_tools.left.as_ref()),
                end_effector(hand_pose(arms.right.chain, &qs.right), x_hand_tools.right.as_ref()),
            )
        })
        .collect()
}

impl<const N: usize> TimedMotion<N> for TimeOptimalTrajectory<N> {
    fn duration(&self) -> f64 {
        TimeOptimalTrajectory::duration(self)
    }
    fn state(&self, t: f64) -> JointState<N> {
        let s = self.sample(t);
        JointState { q: s.q, v: s.v, a: s.a }
    }
    fn waypoints(&self) -> Vec<[f64; N]> {
        self.path.waypoints.clone()
    }
    fn waypoint_times(&self) -> Vec<f64> {
        TimeOptimalTrajectory::waypoint_times(self)
    }
    fn method(&self) -> Option<Method> {
        Some(self.method)
    }
    fn active_limits(&self) -> Option<&[ActiveLimit]> {
        Some(&self.active_limits)
    }
}

impl TimedMotion<N_JOINTS> for Timed {
    fn duration(&self) -> f64 {
        Timed::duration(self)
    }
    fn state(&self, t: f64) -> JointState<N_JOINTS> {
        let (q, v, a) = self.sample(t);
        JointState { q, v, a }
    }
    fn waypoints(&self) -> Vec<JointVector> {
        Timed::waypoints(self)
    }
    fn waypoint_times(&self) -> Vec<f64> {
        Timed::waypoint_times(self)
    }
    fn segment_durations(&self) -> Vec<f64> {
        Timed::segment_durations(self)
    }
    fn peaks(
        &self,
        limits: &TimingLimits,
        v: &[JointVector],
        a: &[JointVector],
        torques: Option<(&[JointVector], &JointVector)>,
    ) -> (JointVector, JointVector, bool) {
        Timed::peaks(self, limits, v, a, torques)
    }
    fn method(&self) -> Option<Method> {
        Timed::method(self)
    }
    fn active_limits(&self) -> Option<&[ActiveLimit]> {
        match self {
            Timed::Optimal(tr) | Timed::Smoothed(Smoothed { base: tr, .. }) => Some(&tr.active_limits),
            Timed::Segments(_) | Timed::Line(_) => None,
        }
    }
    fn path_outcome(&self) -> Option<PathOutcome> {
        let Timed::Line(tr) = self else { return None };
        Some(PathOutcome {
            fraction: tr.fraction,
            stop: tr.stop.map(|st| PathStop {
                reason: StopCause::Line(st.reason),
                waypoint: st.waypoint,
                segment_fraction: st.segment_fraction,
                reached: Some(st.reached),
            }),
            samples: tr.q.len(),
            paced_by: None,
            max_relative_error: None,
        })
    }
    fn smoothing(&self) -> Option<SmoothingSummary> {
        let Timed::Smoothed(sm) = self else { return None };
        Some(SmoothingSummary {
            window: sm.window,
            added_duration: sm.window * sm.base.profiles.len() as f64,
            max_path_deviation: sm.deviation_bound(),
        })
    }
}

impl TimedMotion<DUAL_JOINTS> for BothArmsTrajectory {
    fn duration(&self) -> f64 {
        BothArmsTrajectory::duration(self)
    }
    fn state(&self, t: f64) -> JointState<DUAL_JOINTS> {
        self.sample(t)
    }
    fn waypoints(&self) -> Vec<[f64; DUAL_JOINTS]> {
        BothArmsTrajectory::waypoints(self)
    }
    fn waypoint_times(&self) -> Vec<f64> {
        BothArmsTrajectory::waypoint_times(self)
    }
    fn method(&self) -> Option<Method> {
        match self {
            Self::Segments(_) => None,
            Self::Optimal(tr) => Some(tr.method),
            Self::Path(_) => Some(Method::Reachability),
        }
    }
    fn active_limits(&self) -> Option<&[ActiveLimit]> {
        match self {
            Self::Optimal(tr) => Some(&tr.active_limits),
            Self::Segments(_) | Self::Path(_) => None,
        }
    }
    fn path_outcome(&self) -> Option<PathOutcome> {
        let Self::Path(t) = self else { return None };
        Some(PathOutcome {
            fraction: t.path.fraction,
            stop: t.path.stopped_by.map(|st| PathStop {
                reason: StopCause::Carry(st.reason),
                waypoint: st.segment,
                segment_fraction: st.segment_fraction,
                reached: None,
            }),
            samples: t.path.samples.len(),
            paced_by: match &t.timing {
                CarryTiming::Scaling(timed) => timed.paced_by,
                CarryTiming::Optimal(_) => None,
            },
            max_relative_error: t.path.max_relative_error,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Robot;
    use crate::trajectory::time_optimal::{BothArms, RigidBodyPath};
    use crate::trajectory::{Profile, plan};

    fn limits<const N: usize>() -> TimingLimits<N> {
        TimingLimits { velocity: [1.5; N], acceleration: [4.0; N] }
    }

    const A: JointVector = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];
    const B: JointVector = [0.6, -0.3, 0.2, 1.2, -0.4, 1.0, 0.5];

    #[test]
    fn a_rest_to_rest_report_samples_every_dt_and_keeps_the_closed_form_peaks() {
        let tr = plan(&[A, B], Profile::Quintic, None, &limits()).expect("a plan");
        let (peak_v, peak_a) = tr.peaks();
        let timed = Timed::Segments(tr);
        let spec = ReportSpec {
            limits: limits(),
            dt: 0.05,
            max_samples: 10_000,
            effort: None,
            effort_bounds_timing: false,
        };
        let r = report(&timed, &spec).expect("a report");
        assert_eq!(r.times.len(), r.positions.len());
        assert_eq!(r.times[0], 0.0);
        assert_eq!(*r.times.last().unwrap(), r.duration);
        assert!(r.times.windows(2).all(|w| w[1] - w[0] <= 0.05 + 1e-12));
        assert_eq!(r.positions[0], A);
        assert!(r.positions.last().unwrap().iter().zip(&B).all(|(x, y)| (x - y).abs() < 1e-12));
        assert_eq!((r.peak_velocity, r.peak_acceleration, r.within_limits), (peak_v, peak_a, true));
        assert_eq!(r.waypoints, vec![A, B]);
        assert_eq!(r.segment_durations, vec![r.duration]);
        assert_eq!((r.method, r.torques.is_none(), r.effort.is_none()), (None, true, true));
        assert!(r.limited_by.is_none() && r.path.is_none() && r.smoothing.is_none());
        let names: Vec<String> = (0..N_JOINTS).map(|k| format!("j{k}")).collect();
        let jt = r.joint_trajectory(&names[2..4], 2..4);
        assert_eq!((jt.joint_names.len(), jt.points.len()), (2, r.times.len()));
        assert_eq!(jt.points[1].positions, vec![r.positions[1][2], r.positions[1][3]]);
        // Too many samples is refused before sampling, and so is a step that is not positive.
        let tight = ReportSpec { max_samples: 3, ..spec };
        assert!(matches!(report(&timed, &tight), Err(ReportError::TooManySamples { max_samples: 3, .. })));
        let zero = ReportSpec { dt: 0.0, ..tight };
        assert!(report(&timed, &zero).is_err());
    }

    #[test]
    fn torques_are_each_samples_inverse_dynamics_and_reported_against_the_limits() {
        let robot = Robot::embedded();
        let arm = &robot.left;
        let model = crate::dynamics::DynamicsModel::new(arm);
        let dynamics = RigidBodyPath::new(model);
        // Tight limits so that s1's gravity torque is above its limit somewhere.
        let mut limit = arm.limits.map(|l| l.effort);
        limit[1] = 1.0;
        let effort = Effort { dynamics: &dynamics, limits: limit };
        let tr = plan(&[A, B], Profile::Cubic, None, &limits()).expect("a plan");
        let spec = ReportSpec {
            limits: limits(),
            dt: 0.1,
            max_samples: 1000,
            effort: Some(&effort),
            effort_bounds_timing: false,
        };
        let r = report(&Timed::Segments(tr), &spec).expect("a report");
        let torques = r.torques.as_ref().expect("torques");
        for i in [0, r.times.len() / 2, r.times.len() - 1] {
            let tau = crate::dynamics::rnea(&model, &r.positions[i], &r.velocities[i], &r.accelerations[i]);
            assert_eq!(torques[i], tau);
        }
        let e = r.effort.as_ref().expect("an effort report");
        assert_eq!(e.limit, limit);
        assert!(e.stretches.iter().any(|s| s.joint == 1) && e.peak[1] > 1.0);
        // The timing did not bound the torques: within_limits is the caps' only.
        assert!(r.within_limits);
        // Measured peaks (a time-optimal timing's) check the torques when the timing bounds them.
        let bounded = ReportSpec { effort_bounds_timing: true, ..spec };
        let tr = time_optimal_timing(&[A, B], 0.1, &limits(), None, &Settings::default()).expect("a timing");
        assert!(
            report(&tr, &ReportSpec { effort_bounds_timing: false, ..bounded })
                .expect("a report")
                .within_limits
        );
        assert!(!report(&tr, &bounded).expect("a report").within_limits);
    }

    #[test]
    fn a_time_optimal_report_of_seven_and_of_fourteen_joints() {
        let (tr, r) = time_optimal_report(&[A, B, A], 0.1, &limits(), None, 0.01, 20_000).expect("a report");
        assert_eq!(r.method, Some(Method::PhasePlane));
        assert_eq!(r.duration, tr.duration());
        assert_eq!(r.waypoints.len(), 3);
        assert_eq!(r.waypoint_times.len(), 3);
        assert!(r.within_limits && r.torques.is_none() && r.limited_by.is_none());
        assert!(r.peak_velocity.iter().any(|p| *p > 0.5));
        // 14 joints with each arm's torques kept within its limits.
        let robot = Robot::embedded();
        let both = BothArms {
            left: RigidBodyPath::new(crate::dynamics::DynamicsModel::new(&robot.left)),
            right: RigidBodyPath::new(crate::dynamics::DynamicsModel::new(&robot.right)),
        };
        let join = |l: &JointVector, r: &JointVector| crate::kinematics::dual::join(l, r);
        let efforts = join(&robot.left.limits.map(|l| l.effort), &robot.right.limits.map(|l| l.effort));
        let effort = Effort { dynamics: &both, limits: efforts };
        let w = [join(&A, &B), join(&B, &A)];
        let (_, r) = time_optimal_report(&w, 0.1, &limits(), Some(&effort), 0.02, 20_000).expect("a report");
        assert_eq!(r.method, Some(Method::Reachability));
        assert_eq!(r.torques.as_ref().map(Vec::len), Some(r.times.len()));
        assert!(r.limited_by.is_some() && r.within_limits);
        assert!(r.effort.as_ref().is_some_and(|e| e.stretches.is_empty()));
        // The sample cap holds here too.
        assert!(matches!(
            time_optimal_report(&w, 0.1, &limits(), None, 1e-4, 10),
            Err(ReportError::TooManySamples { .. })
        ));
    }

    #[test]
    fn the_hand_path_is_the_fk_of_each_sample() {
        let robot = Robot::embedded();
        let chain = robot.left.chain(crate::model::KinematicModel::Urdf);
        let tool = Se3::from_translation(crate::math::Vec3::new(0.0, 0.0, 0.1));
        let path = hand_path(chain, Some(&tool), &[A, B]);
        assert_eq!(path.len(), 2);
        assert_eq!(path[1], end_effector(hand_pose(chain, &B), Some(&tool)));
        let arms = crate::kinematics::dual::arms(&robot, crate::model::KinematicModel::Urdf);
        let q = crate::kinematics::dual::join(&A, &B);
        let both = hand_paths(&arms, &ArmPair::new(None, Some(tool)), &[q]);
        assert_eq!(both[0].left, hand_pose(arms.left.chain, &A));
        assert_eq!(both[0].right, end_effector(hand_pose(arms.right.chain, &B), Some(&tool)));
    }
}
