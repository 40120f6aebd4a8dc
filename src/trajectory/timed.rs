//! A planned joint trajectory of any kind the service makes: rest-to-rest segments, time-optimal
//! along a blended path (optionally smoothed for a jerk limit), or a Cartesian line, behind one
//! sampling interface. Times in s, joints in rad (and rad/s, rad/s²).

use crate::model::{JointVector, N_JOINTS};
use crate::trajectory::cartesian::CartesianTrajectory;
use crate::trajectory::smoothing::Smoothed;
use crate::trajectory::time_optimal::{Method, TimeOptimalTrajectory};
use crate::trajectory::{TimingLimits, Trajectory};

/// A planned trajectory of any of the three kinds.
pub enum Timed {
    /// Rest-to-rest segments.
    Segments(Trajectory),
    /// Time-optimal along the blended path, with its waypoints as joints.
    Optimal(TimeOptimalTrajectory<N_JOINTS>),
    /// A Cartesian path.
    Line(CartesianTrajectory),
    /// Time-optimal, smoothed for a jerk limit.
    Smoothed(Smoothed<N_JOINTS>),
}

impl Timed {
    /// The whole motion's duration \[s\].
    pub fn duration(&self) -> f64 {
        match self {
            Timed::Segments(t) => t.duration(),
            Timed::Optimal(t) => t.duration(),
            Timed::Line(t) => t.duration(),
            Timed::Smoothed(t) => t.duration(),
        }
    }

    /// Positions, velocities and accelerations at `t` \[s\].
    pub fn sample(&self, t: f64) -> (JointVector, JointVector, JointVector) {
        match self {
            Timed::Segments(tr) => {
                let s = tr.sample(t);
                (s.q, s.v, s.a)
            }
            Timed::Optimal(tr) => {
                let s = tr.sample(t);
                (s.q, s.v, s.a)
            }
            Timed::Line(tr) => {
                let s = tr.sample(t);
                (s.q, s.v, s.a)
            }
            Timed::Smoothed(tr) => {
                let s = tr.sample(t);
                (s.q, s.v, s.a)
            }
        }
    }

    /// Positions, velocities and accelerations at each of `times` \[s\].
    pub fn samples(&self, times: &[f64]) -> (Vec<JointVector>, Vec<JointVector>, Vec<JointVector>) {
        let (q, (v, a)) = times
            .iter()
            .map(|t| {
                let (q, v, a) = self.sample(*t);
                (q, (v, a))
            })
            .unzip();
        (q, v, a)
    }

    /// The times the motion passes its waypoints \[s\].
    pub fn waypoint_times(&self) -> Vec<f64> {
        match self {
            Timed::Segments(t) => t.waypoint_times(),
            Timed::Optimal(t) => t.waypoint_times(),
            Timed::Line(t) => t.waypoint_times(),
            Timed::Smoothed(t) => t.waypoint_times(),
        }
    }

    /// The waypoints as joint vectors (a Cartesian line's: the samples at its waypoints).
    pub fn waypoints(&self) -> Vec<JointVector> {
        match self {
            Timed::Segments(t) => t.waypoints.clone(),
            Timed::Optimal(t) => t.path.waypoints.clone(),
            Timed::Line(t) => t.waypoint_samples.iter().map(|&i| t.q[i]).collect(),
            Timed::Smoothed(t) => t.base.path.waypoints.clone(),
        }
    }

    /// Each segment's duration \[s\] (waypoint `i` to `i + 1`).
    pub fn segment_durations(&self) -> Vec<f64> {
        match self {
            Timed::Segments(tr) => tr.segments.iter().map(|s| s.scaling.duration).collect(),
            _ => self.waypoint_times().windows(2).map(|w| w[1] - w[0]).collect(),
        }
    }

    /// How the timing was found: the time-optimal method (a Cartesian line's is reachability);
    /// `None` for rest-to-rest segments.
    pub fn method(&self) -> Option<Method> {
        match self {
            Timed::Segments(_) => None,
            Timed::Optimal(tr) | Timed::Smoothed(Smoothed { base: tr, .. }) => Some(tr.method),
            Timed::Line(_) => Some(Method::Reachability),
        }
    }

    /// The largest speed and acceleration magnitude of each joint \[rad/s, rad/s²\], and whether
    /// the motion keeps within `limits`: rest-to-rest segments' closed-form peaks (within 1e-9,
    /// relative); otherwise measured over the samples `v`, `a` ([`TimingLimits::measured_peaks`],
    /// with `torques` checked against their effort limits when given).
    pub fn peaks(
        &self,
        limits: &TimingLimits,
        v: &[JointVector],
        a: &[JointVector],
        torques: Option<(&[JointVector], &JointVector)>,
    ) -> (JointVector, JointVector, bool) {
        let Timed::Segments(tr) = self else {
            return limits.measured_peaks(v, a, torques);
        };
        let (peak_v, peak_a) = tr.peaks();
        let tol = 1.0 + 1e-9;
        let ok = (0..N_JOINTS)
            .all(|k| peak_v[k] <= limits.velocity[k] * tol && peak_a[k] <= limits.acceleration[k] * tol);
        (peak_v, peak_a, ok)
    }

    /// The polyline segment (waypoint `i` to `i + 1`) at `t` \[s\].
    pub fn segment_at(&self, t: f64) -> usize {
        match self {
            Timed::Segments(tr) => tr.segments.partition_point(|s| s.t0 <= t).saturating_sub(1),
            Timed::Optimal(tr) => tr.segment_at(t),
            Timed::Smoothed(tr) => tr.segment_at(t),
            Timed::Line(tr) => tr.waypoint_times().partition_point(|w| *w <= t).saturating_sub(1),
        }
    }

    /// A bound of each joint's speed over the whole motion \[rad/s\] (what a collision check
    /// steps by): the closed-form peaks of rest-to-rest scalings; the time-optimal profile's own
    /// bound (the smoothing's being no larger), capped at 1 % over `velocity_limits`; for a
    /// Cartesian line, whose samples keep within the limits, 1 % over them.
    pub fn joint_speed_bound(&self, velocity_limits: &JointVector) -> JointVector {
        match self {
            Timed::Segments(tr) => tr.peaks().0,
            Timed::Optimal(tr) | Timed::Smoothed(Smoothed { base: tr, .. }) => {
                let bound = tr.joint_speed_bound();
                std::array::from_fn(|k| bound[k].min(1.01 * velocity_limits[k]))
            }
            Timed::Line(_) => std::array::from_fn(|k| 1.01 * velocity_limits[k]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trajectory::{Profile, TimingLimits, plan};

    #[test]
    fn segments_sample_and_bound_as_the_trajectory_does() {
        let a = [0.0; N_JOINTS];
        let b = [0.5, -0.3, 0.2, 0.8, 0.0, -0.4, 0.1];
        let c = [0.1, 0.2, -0.2, 0.4, 0.3, 0.0, -0.1];
        let limits = TimingLimits { velocity: [1.5; N_JOINTS], acceleration: [4.0; N_JOINTS] };
        let tr = plan(&[a, b, c], Profile::Quintic, None, &limits).expect("a plan");
        let peaks = tr.peaks().0;
        let reference = tr.clone();
        let timed = Timed::Segments(tr);
        assert_eq!(timed.duration(), reference.duration());
        assert_eq!(timed.waypoints(), vec![a, b, c]);
        let times = timed.waypoint_times();
        assert_eq!(times.len(), 3);
        for i in 0..=20 {
            let t = timed.duration() * i as f64 / 20.0;
            let s = reference.sample(t);
            assert_eq!(timed.sample(t), (s.q, s.v, s.a));
            // The segment at t is the one between the waypoint times around it.
            let k = timed.segment_at(t);
            assert!(times[k] <= t && (k + 1 >= times.len() - 1 || t < times[k + 1]), "{t}: segment {k}");
            // No joint goes faster than the bound.
            assert!(s.v.iter().zip(&peaks).all(|(v, p)| v.abs() <= p + 1e-12));
        }
        assert_eq!(timed.joint_speed_bound(&limits.velocity), peaks);
        assert!(peaks.iter().zip(&limits.velocity).all(|(p, l)| p <= &(l + 1e-9)));
        // Rest-to-rest segments: no time-optimal method, their own durations, the closed-form
        // peaks (within the limits, and out of them under tighter ones).
        assert_eq!(timed.method(), None);
        let d = timed.segment_durations();
        assert_eq!(d.len(), 2);
        assert!((d[0] + d[1] - timed.duration()).abs() < 1e-12 && (times[1] - d[0]).abs() < 1e-12);
        let (pv, pa, ok) = timed.peaks(&limits, &[], &[], None);
        assert_eq!((pv, pa, ok), (peaks, reference.peaks().1, true));
        let tighter = TimingLimits { velocity: peaks.map(|p| 0.9 * p), ..limits };
        assert!(!timed.peaks(&tighter, &[], &[], None).2);
    }

    #[test]
    fn a_time_optimal_timing_names_its_method_and_measures_its_peaks() {
        use crate::trajectory::time_optimal::{Limits, Settings, time_optimal};
        let w = [[0.0; N_JOINTS], [0.5, -0.3, 0.2, 0.8, 0.0, -0.4, 0.1]];
        let limits = TimingLimits { velocity: [1.5; N_JOINTS], acceleration: [4.0; N_JOINTS] };
        let caps = Limits { velocity: limits.velocity, acceleration: limits.acceleration };
        let timed = Timed::Optimal(time_optimal(&w, 0.1, &caps, &Settings::default()).expect("a timing"));
        assert_eq!(timed.method(), Some(Method::PhasePlane));
        assert_eq!(timed.segment_durations(), vec![timed.duration()]);
        let times: Vec<f64> = (0..=200).map(|i| timed.duration() * i as f64 / 200.0).collect();
        let (_, v, a) = timed.samples(&times);
        let (pv, _, ok) = timed.peaks(&limits, &v, &a, None);
        assert!(ok && pv.iter().any(|p| *p > 0.5 * 1.5), "{pv:?}");
        let slow = TimingLimits { velocity: [0.5; N_JOINTS], ..limits };
        assert!(!timed.peaks(&slow, &v, &a, None).2);
    }
}
