//! Joint-space trajectories through waypoints: the seed paper's future work.
//!
//! A trajectory is a chain of straight joint-space segments, one between each pair of
//! consecutive waypoints, each timed by a rest-to-rest [`TimeScaling`]
//! (`q(t) = q_i + s(t − t_i) (q_{i+1} − q_i)`, Lynch & Park 2017, §9.2). So it starts and ends at
//! rest, passes through every waypoint (at rest), and within a segment every joint follows the
//! same scaling: the joints are synchronised and the path between waypoints is the straight line
//! in joint space.
//!
//! Segment durations are given, or the shortest that keep every joint within its velocity cap
//! `V_k` and acceleration cap `A_k`: with `Δ_k` the joint's travel, the scaling's caps are
//! `ṡ ≤ min_k V_k/|Δ_k|` and `|s̈| ≤ min_k A_k/|Δ_k|`, and [`TimeScaling::shortest`] meets them
//! in closed form, so the slowest joint reaches its cap exactly.
//!
//! | file | what |
//! |---|---|
//! | [`time_scaling`] | cubic, quintic and trapezoidal scalings, their peaks and shortest durations |
//! | this file | [`plan`] (segments and timing), [`Trajectory::sample`], [`sample_times`], for `N` joints (one arm: 7, the default; both arms as one path: 14) |
//! | [`both_arms`] | both arms as one 14-joint path: every profile, the carry, a JointTrajectory per limb |
//! | [`kunz_stilman_path`] | the blended path through waypoints (Kunz & Stilman, RSS 2012, §III) |
//! | [`kunz_stilman_timing`] | time-optimal timing by phase-plane integration (Kunz & Stilman, §IV–VI) |
//! | [`reachability`] | time-optimal timing by reachability analysis (TOPP-RA, Pham & Pham, T-RO 2018) |
//! | [`time_optimal`] | both on the blended path, for `N` joints; rigid-body torque limits |
//! | [`smoothing`] | jerk-limited smoothing of a time-optimal trajectory (a moving average in time) |
//! | [`collisions`] | collision checking of timed motions and of Cartesian paths' chords (conservative advancement) |
//! | [`cartesian`] | straight end-effector lines, tracking IK, jump detection, timing |
//! | [`timed`] | one sampling interface over every planned kind (segments, time-optimal, smoothed, Cartesian) |
//! | [`waypoints`] | joint or pose waypoints, the poses solved by IK from the previous one |
//! | [`effort`] | torques along a sampled path against the effort limits |
//! | [`report`] | a timed trajectory as data: samples, torques, peaks, effort, stop (one arm or both) |
//! | [`output`] | ROS 1 `JointTrajectory` shape and CSV rows of sampled trajectories |
//!
//! Beyond the rest-to-rest segments above, [`time_optimal`] passes the waypoints without
//! stopping (within `max_deviation`) as fast as the velocity, acceleration and, optionally,
//! effort limits allow, and [`cartesian`] moves the end-effector along straight lines.
//!
//! Plots of sampled trajectories are drawn by [`crate::plot::timeseries`]. All angles are
//! radians, times seconds.

pub mod both_arms;
pub mod cartesian;
pub mod collisions;
pub mod effort;
pub mod kunz_stilman_path;
pub mod kunz_stilman_timing;
pub mod output;
pub mod reachability;
pub mod report;
pub mod smoothing;
pub mod time_optimal;
pub mod time_scaling;
pub mod timed;
pub mod waypoints;

pub use time_scaling::{Profile, TimeScaling};

use crate::model::N_JOINTS;

/// Position, velocity and acceleration of every joint at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointState<const N: usize = N_JOINTS> {
    /// Positions \[rad\].
    pub q: [f64; N],
    /// Velocities \[rad/s\].
    pub v: [f64; N],
    /// Accelerations \[rad/s²\].
    pub a: [f64; N],
}

/// Per-joint caps for timing (and shaping trapezoids). `f64::INFINITY` means no cap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimingLimits<const N: usize = N_JOINTS> {
    /// Largest speed of each joint \[rad/s\].
    pub velocity: [f64; N],
    /// Largest acceleration of each joint \[rad/s²\].
    pub acceleration: [f64; N],
}

impl<const N: usize> TimingLimits<N> {
    /// The largest speed and acceleration magnitude of each joint over the sampled velocities
    /// `v` \[rad/s\] and accelerations `a` \[rad/s²\], and whether they are within the caps:
    /// velocities and accelerations within 0.1 %, relative; with `torques` (samples and effort
    /// limits \[N·m\]) every torque within 0.1 % of its limit too.
    pub fn measured_peaks(
        &self,
        v: &[[f64; N]],
        a: &[[f64; N]],
        torques: Option<(&[[f64; N]], &[f64; N])>,
    ) -> ([f64; N], [f64; N], bool) {
        let (mut peak_v, mut peak_a) = ([0.0f64; N], [0.0f64; N]);
        for (vi, ai) in v.iter().zip(a) {
            for k in 0..N {
                peak_v[k] = peak_v[k].max(vi[k].abs());
                peak_a[k] = peak_a[k].max(ai[k].abs());
            }
        }
        let torque_ok = torques.is_none_or(|(t, effort)| {
            t.iter().all(|tau| (0..N).all(|k| tau[k].abs() <= effort[k] * (1.0 + 1e-3)))
        });
        let ok = torque_ok
            && (0..N).all(|k| {
                peak_v[k] <= self.velocity[k] * (1.0 + 1e-3)
                    && peak_a[k] <= self.acceleration[k] * (1.0 + 1e-3)
            });
        (peak_v, peak_a, ok)
    }
}

/// One straight segment between two waypoints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment<const N: usize = N_JOINTS> {
    /// The waypoint it starts at \[rad\].
    pub start: [f64; N],
    /// The travel to the next waypoint, `q_{i+1} − q_i` \[rad\].
    pub delta: [f64; N],
    /// Time at which it starts \[s\].
    pub t0: f64,
    /// Its time scaling.
    pub scaling: TimeScaling,
}

impl<const N: usize> Segment<N> {
    /// The state at time `t` \[s\] from the segment start (clamped to the segment).
    #[inline]
    pub fn eval(&self, t: f64) -> JointState<N> {
        let (s, sd, sdd) = self.scaling.eval(t);
        JointState {
            q: std::array::from_fn(|k| self.start[k] + s * self.delta[k]),
            v: std::array::from_fn(|k| sd * self.delta[k]),
            a: std::array::from_fn(|k| sdd * self.delta[k]),
        }
    }
}

/// A planned trajectory.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory<const N: usize = N_JOINTS> {
    /// The waypoints it passes through, in order \[rad\].
    pub waypoints: Vec<[f64; N]>,
    /// One segment per consecutive pair of waypoints.
    pub segments: Vec<Segment<N>>,
}

/// Why a trajectory cannot be planned.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// Fewer than two waypoints.
    #[error("a trajectory needs at least 2 waypoints, found {0}")]
    TooFewWaypoints(usize),
    /// The number of durations is not the number of segments.
    #[error("{expected} segment durations are needed (one per pair of waypoints), found {found}")]
    DurationCount {
        /// Segments.
        expected: usize,
        /// Durations given.
        found: usize,
    },
    /// A duration is not a positive finite number.
    #[error("segment duration {index} must be a positive finite number of seconds")]
    BadDuration {
        /// Which segment.
        index: usize,
    },
}

/// The caps on `ṡ` \[1/s\] and `|s̈|` \[1/s²\] of a segment with travel `delta` under `limits`.
pub fn scaling_caps<const N: usize>(delta: &[f64; N], limits: &TimingLimits<N>) -> (f64, f64) {
    let mut rate = f64::INFINITY;
    let mut accel = f64::INFINITY;
    for k in 0..N {
        let d = delta[k].abs();
        if d > 0.0 {
            rate = rate.min(limits.velocity[k] / d);
            accel = accel.min(limits.acceleration[k] / d);
        }
    }
    (rate, accel)
}

/// Plans a trajectory through `waypoints` with `profile`. With `durations` (one per segment)
/// each segment takes that long; without, each takes the shortest time that keeps every joint
/// within `limits` (a segment that does not move takes zero time). `limits.acceleration` also
/// shapes trapezoids of given duration (see [`TimeScaling::trapezoidal`]).
pub fn plan<const N: usize>(
    waypoints: &[[f64; N]],
    profile: Profile,
    durations: Option<&[f64]>,
    limits: &TimingLimits<N>,
) -> Result<Trajectory<N>, PlanError> {
    if waypoints.len() < 2 {
        return Err(PlanError::TooFewWaypoints(waypoints.len()));
    }
    let n = waypoints.len() - 1;
    if let Some(d) = durations {
        if d.len() != n {
            return Err(PlanError::DurationCount { expected: n, found: d.len() });
        }
        if let Some(index) = d.iter().position(|t| !(t.is_finite() && *t > 0.0)) {
            return Err(PlanError::BadDuration { index });
        }
    }
    let mut segments = Vec::with_capacity(n);
    let mut t0 = 0.0;
    for i in 0..n {
        let start = waypoints[i];
        let delta: [f64; N] = std::array::from_fn(|k| waypoints[i + 1][k] - start[k]);
        let (rate_cap, accel_cap) = scaling_caps(&delta, limits);
        let scaling = match durations {
            Some(d) => TimeScaling::with_duration(profile, d[i], accel_cap),
            None => TimeScaling::shortest(profile, rate_cap, accel_cap),
        };
        segments.push(Segment { start, delta, t0, scaling });
        t0 += scaling.duration;
    }
    Ok(Trajectory { waypoints: waypoints.to_vec(), segments })
}

impl<const N: usize> Trajectory<N> {
    /// Total duration \[s\].
    pub fn duration(&self) -> f64 {
        self.segments.last().map_or(0.0, |s| s.t0 + s.scaling.duration)
    }

    /// Times at which the trajectory reaches each waypoint \[s\].
    pub fn waypoint_times(&self) -> Vec<f64> {
        let mut t: Vec<f64> = self.segments.iter().map(|s| s.t0).collect();
        t.push(self.duration());
        t
    }

    /// The state at time `t` \[s\]; before the start it is the first waypoint at rest, after the
    /// end the last one at rest. At a waypoint's time the segment starting there is used.
    pub fn sample(&self, t: f64) -> JointState<N> {
        let rest = |q: [f64; N]| JointState { q, v: [0.0; N], a: [0.0; N] };
        if self.segments.is_empty() || t.is_nan() {
            return rest(self.waypoints.first().copied().unwrap_or([0.0; N]));
        }
        if t >= self.duration() {
            return rest(*self.waypoints.last().unwrap_or(&[0.0; N]));
        }
        if t <= 0.0 {
            return rest(self.waypoints[0]);
        }
        // The last segment starting at or before t.
        let i = self.segments.partition_point(|s| s.t0 <= t).saturating_sub(1);
        let seg = &self.segments[i];
        seg.eval(t - seg.t0)
    }

    /// The largest speed \[rad/s\] and acceleration \[rad/s²\] each joint reaches, from the
    /// scalings' closed-form peaks.
    pub fn peaks(&self) -> ([f64; N], [f64; N]) {
        let mut v = [0.0; N];
        let mut a = [0.0; N];
        for s in &self.segments {
            for k in 0..N {
                let d = s.delta[k].abs();
                if d > 0.0 {
                    v[k] = f64::max(v[k], d * s.scaling.peak_rate());
                    a[k] = f64::max(a[k], d * s.scaling.peak_accel());
                }
            }
        }
        (v, a)
    }
}

/// The number of samples [`sample_times`] gives for `duration` and `dt` (`None` when `dt` is
/// not positive or the count does not fit a `usize`).
pub fn sample_count(duration: f64, dt: f64) -> Option<usize> {
    if !(dt > 0.0 && duration >= 0.0 && duration.is_finite()) {
        return None;
    }
    let steps = (duration / dt * (1.0 + 1e-12)).floor();
    if steps > 1e15 {
        return None;
    }
    let steps = steps as usize;
    let extra = usize::from(duration - steps as f64 * dt > 1e-9 * dt);
    Some(steps + 1 + extra)
}

/// Sample times `0, dt, 2 dt, …` up to `duration`, ending exactly at `duration` (the last
/// interval may be shorter than `dt`).
pub fn sample_times(duration: f64, dt: f64) -> Vec<f64> {
    let Some(n) = sample_count(duration, dt) else { return vec![0.0] };
    let mut t: Vec<f64> = (0..n).map(|i| (i as f64 * dt).min(duration)).collect();
    if let Some(last) = t.last_mut() {
        *last = duration;
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::JointVector;

    const PROFILES: [Profile; 3] = [Profile::Quintic, Profile::Cubic, Profile::Trapezoidal];

    fn limits() -> TimingLimits {
        TimingLimits {
            velocity: [2.0, 2.0, 2.0, 2.0, 4.0, 4.0, 4.0],
            acceleration: [3.0, 3.0, 3.0, 3.0, 6.0, 6.0, 6.0],
        }
    }

    fn waypoints() -> Vec<JointVector> {
        vec![
            [0.0, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0],
            [0.8, -0.2, 0.3, 1.5, -1.0, 1.0, 2.0],
            [0.8, -0.2, 0.3, 1.5, -1.0, 1.0, 2.0],
            [-0.4, 0.1, -0.6, 0.5, 1.2, 0.0, -1.0],
        ]
    }

    #[test]
    fn passes_through_waypoints_at_rest() {
        for p in PROFILES {
            for durations in [None, Some(&[1.0, 0.5, 2.0][..])] {
                let tr = plan(&waypoints(), p, durations, &limits()).unwrap();
                for (i, t) in tr.waypoint_times().iter().enumerate() {
                    let st = tr.sample(*t);
                    for k in 0..N_JOINTS {
                        assert!((st.q[k] - tr.waypoints[i][k]).abs() < 1e-12, "{p:?} waypoint {i}");
                        assert!(st.v[k].abs() < 1e-12, "{p:?} velocity at waypoint {i}");
                    }
                    // Just before the waypoint too (continuity from the left).
                    let before = tr.sample(t - 1e-9);
                    assert!(
                        before.q.iter().zip(&tr.waypoints[i]).all(|(a, b)| (a - b).abs() < 1e-6),
                        "{p:?} left limit at waypoint {i}"
                    );
                }
            }
        }
    }

    #[test]
    fn auto_timing_respects_limits_and_is_tight() {
        let lim = limits();
        for p in PROFILES {
            let tr = plan(&waypoints(), p, None, &lim).unwrap();
            let n = 20_000;
            let mut vmax = [0.0f64; N_JOINTS];
            let mut amax = [0.0f64; N_JOINTS];
            for i in 0..=n {
                let st = tr.sample(tr.duration() * i as f64 / n as f64);
                for k in 0..N_JOINTS {
                    vmax[k] = vmax[k].max(st.v[k].abs());
                    amax[k] = amax[k].max(st.a[k].abs());
                }
            }
            for k in 0..N_JOINTS {
                assert!(vmax[k] <= lim.velocity[k] * (1.0 + 1e-9), "{p:?} joint {k} speed {}", vmax[k]);
                assert!(amax[k] <= lim.acceleration[k] * (1.0 + 1e-9), "{p:?} joint {k} accel {}", amax[k]);
            }
            // In every moving segment some joint is exactly at one of its caps.
            for s in tr.segments.iter().filter(|s| s.scaling.duration > 0.0) {
                let at_cap = (0..N_JOINTS).any(|k| {
                    let d = s.delta[k].abs();
                    (d * s.scaling.peak_rate() / lim.velocity[k] - 1.0).abs() < 1e-12
                        || (d * s.scaling.peak_accel() / lim.acceleration[k] - 1.0).abs() < 1e-12
                });
                assert!(at_cap, "{p:?}: a segment is slower than it needs to be");
            }
            let (pv, pa) = tr.peaks();
            for k in 0..N_JOINTS {
                assert!((pv[k] - vmax[k]).abs() < 1e-3 * lim.velocity[k], "{p:?} closed-form speed peak");
                assert!((pa[k] - amax[k]).abs() < 1e-2 * lim.acceleration[k], "{p:?} closed-form accel peak");
            }
        }
    }

    #[test]
    fn joints_are_synchronised() {
        let tr = plan(&waypoints(), Profile::Quintic, None, &limits()).unwrap();
        let seg = &tr.segments[0];
        // Every joint covers the same fraction of its travel at every instant.
        for i in 1..10 {
            let st = seg.eval(seg.scaling.duration * i as f64 / 10.0);
            let frac: Vec<f64> = (0..N_JOINTS).map(|k| (st.q[k] - seg.start[k]) / seg.delta[k]).collect();
            assert!(frac.iter().all(|f| (f - frac[0]).abs() < 1e-12));
        }
    }

    #[test]
    fn bad_plans_are_refused() {
        let w = waypoints();
        assert_eq!(plan(&w[..1], Profile::Cubic, None, &limits()), Err(PlanError::TooFewWaypoints(1)));
        assert!(matches!(
            plan(&w, Profile::Cubic, Some(&[1.0]), &limits()),
            Err(PlanError::DurationCount { expected: 3, found: 1 })
        ));
        assert_eq!(
            plan(&w, Profile::Cubic, Some(&[1.0, 0.0, 1.0]), &limits()),
            Err(PlanError::BadDuration { index: 1 })
        );
    }

    #[test]
    fn sample_times_end_exactly() {
        assert_eq!(sample_times(1.0, 0.25), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
        let t = sample_times(1.0, 0.3);
        assert_eq!(t.len(), 5);
        assert_eq!(*t.last().unwrap(), 1.0);
        assert_eq!(sample_count(1.0, 0.001), Some(1001));
        assert_eq!(sample_count(1.0, 0.0), None);
        assert_eq!(sample_times(0.0, 0.1), vec![0.0]);
    }

    mod properties {
        use super::*;
        use proptest::prelude::*;

        fn joint_vector() -> impl Strategy<Value = JointVector> {
            proptest::array::uniform7(-3.0f64..3.0)
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(64))]

            /// Any waypoints, any caps, any profile: auto-timed trajectories pass through every
            /// waypoint at rest and never exceed a cap (checked on 400 samples per segment).
            #[test]
            fn auto_timed_trajectories_respect_caps(
                waypoints in proptest::collection::vec(joint_vector(), 2..5),
                velocity in proptest::array::uniform7(0.1f64..5.0),
                acceleration in proptest::array::uniform7(0.1f64..20.0),
                which in 0usize..3,
            ) {
                let profile = PROFILES[which];
                let lim = TimingLimits { velocity, acceleration };
                let tr = plan(&waypoints, profile, None, &lim).unwrap();
                for (i, t) in tr.waypoint_times().iter().enumerate() {
                    let st = tr.sample(*t);
                    for k in 0..N_JOINTS {
                        prop_assert!((st.q[k] - waypoints[i][k]).abs() < 1e-9);
                        prop_assert!(st.v[k].abs() < 1e-9);
                    }
                }
                for seg in &tr.segments {
                    for j in 0..=400 {
                        let st = seg.eval(seg.scaling.duration * j as f64 / 400.0);
                        for k in 0..N_JOINTS {
                            prop_assert!(st.v[k].abs() <= velocity[k] * (1.0 + 1e-9));
                            prop_assert!(st.a[k].abs() <= acceleration[k] * (1.0 + 1e-9));
                        }
                    }
                }
            }
        }
    }
}
