//! Simulation: the arm moving under its own rigid-body dynamics and a joint-torque controller.
//!
//! The state `(q, q̇)` follows `q̈ = ABA(q, q̇, τ)` (Featherstone 2008, §7.3), integrated with
//! the classical fourth-order Runge–Kutta method at a fixed step `dt`. RK4 rather than a
//! symplectic scheme: its energy error is `O(dt⁴)` (far below 1e-6 relative over seconds at
//! `dt = 1 ms` on this arm), whereas semi-implicit Euler keeps the energy error bounded but only
//! `O(dt)` (about 1e-3 relative here), and controllers and stops dissipate energy anyway, which
//! removes the symplectic scheme's long-horizon advantage. The controller is evaluated at every
//! RK4 stage, as a continuous-time controller would be.
//!
//! | file | what |
//! |---|---|
//! | this file | [`ArmDynamics`], [`simulate`], joint stops, the record |
//! | [`control`] | the controllers: none, gravity compensation, constant torques, PD, computed torque |
//! | [`report`] | a simulation as data: step counts within caps, the record, energy, tracking error, hold check |
//!
//! **Joint stops.** With stops on, after every step each joint outside `[lower, upper]` is put
//! back on the limit and its velocity *into* the stop is set to zero (a perfectly inelastic
//! stop; a velocity leaving the stop is kept). The stop acts between steps, so within one step
//! a joint may overshoot by `O(dt²)`. Energy is lost at every impact.
//!
//! **Torque limits.** With torque limits on, every control torque is clamped to the joint's
//! effort limit, as the motor drivers would; the record says which joints were clamped, from when
//! to when, and how much torque the controller asked for ([`Saturation`]). [`gravity_hold`]
//! tells beforehand whether gravity compensation within the limits can hold a pose at all.
//!
//! **What the model leaves out.** The URDF has no springs: the real Baxter's S1 joint carries
//! much of the arm's weight on two springs, so a simulated arm needs more S1 torque than the
//! real one, and some poses the real arm holds need more than S1's 50 N·m here.

pub mod control;
pub mod report;

pub use control::Control;

use crate::dynamics::{self, DynamicsModel};
use crate::model::{JointLimit, JointVector, N_JOINTS};

/// The rigid-body model as the simulator sees it; implemented by [`DynamicsModel`] and by
/// simple analytic systems in tests.
pub trait ArmDynamics {
    /// Forward dynamics: `q̈` \[rad/s²\] at `q` \[rad\], `v` \[rad/s\] under joint torques `tau` \[N·m\].
    fn forward(&self, q: &JointVector, v: &JointVector, tau: &JointVector) -> JointVector;
    /// Inverse dynamics: the torques \[N·m\] that give `a` \[rad/s²\] at `q`, `v`.
    fn inverse(&self, q: &JointVector, v: &JointVector, a: &JointVector) -> JointVector;
    /// Gravity torques `g(q)` \[N·m\].
    fn gravity(&self, q: &JointVector) -> JointVector;
    /// Kinetic energy \[J\].
    fn kinetic_energy(&self, q: &JointVector, v: &JointVector) -> f64;
    /// Potential energy \[J\] (any fixed zero).
    fn potential_energy(&self, q: &JointVector) -> f64;
}

impl ArmDynamics for DynamicsModel {
    #[inline]
    fn forward(&self, q: &JointVector, v: &JointVector, tau: &JointVector) -> JointVector {
        dynamics::aba(self, q, v, tau)
    }
    #[inline]
    fn inverse(&self, q: &JointVector, v: &JointVector, a: &JointVector) -> JointVector {
        dynamics::rnea(self, q, v, a)
    }
    #[inline]
    fn gravity(&self, q: &JointVector) -> JointVector {
        dynamics::gravity_torques(self, q)
    }
    #[inline]
    fn kinetic_energy(&self, q: &JointVector, v: &JointVector) -> f64 {
        dynamics::kinetic_energy(self, q, v)
    }
    #[inline]
    fn potential_energy(&self, q: &JointVector) -> f64 {
        dynamics::potential_energy(self, q)
    }
}

/// How to integrate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimSettings {
    /// Integration step \[s\].
    pub dt: f64,
    /// Number of steps (the simulated time is `steps · dt`).
    pub steps: usize,
    /// Record every this many steps (≥ 1); the initial and the final state are always recorded.
    pub record_every: usize,
    /// Joint position limits enforced as stops, if any.
    pub stops: Option<[JointLimit; N_JOINTS]>,
    /// Largest magnitude of each control torque \[N·m\], if torques are clamped.
    pub torque_limits: Option<JointVector>,
}

/// What a simulation recorded, one entry per recorded instant.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SimRecord {
    /// Times \[s\].
    pub times: Vec<f64>,
    /// Positions \[rad\].
    pub positions: Vec<JointVector>,
    /// Velocities \[rad/s\].
    pub velocities: Vec<JointVector>,
    /// The control torques at that state \[N·m\] (after clamping).
    pub torques: Vec<JointVector>,
    /// Kinetic energy \[J\].
    pub kinetic_energy: Vec<f64>,
    /// Potential energy \[J\].
    pub potential_energy: Vec<f64>,
    /// Whether any control torque was clamped to its limit at any stage.
    pub saturated: bool,
    /// Per joint, when its control torque was clamped (`None`: never).
    pub saturation: [Option<Saturation>; N_JOINTS],
    /// Whether any joint hit a stop.
    pub hit_stop: bool,
}

/// When and how hard one joint's control torque was clamped to its effort limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Saturation {
    /// Time of the first clamped evaluation \[s\] (an RK4 stage time).
    pub first: f64,
    /// Time of the last clamped evaluation \[s\].
    pub last: f64,
    /// Largest torque magnitude the controller asked for \[N·m\].
    pub peak_demand: f64,
    /// The effort limit it was clamped to \[N·m\].
    pub limit: f64,
}

/// Whether gravity compensation within the effort limits can hold the arm still at a pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoldCheck {
    /// The gravity torques `g(q)` the joints need \[N·m\].
    pub needed: JointVector,
    /// The effort limits \[N·m\].
    pub limit: JointVector,
}

impl HoldCheck {
    /// The joints whose needed torque exceeds their limit (indices, in joint order).
    pub fn short(&self) -> Vec<usize> {
        (0..N_JOINTS)
            .filter(|&k| crate::dynamics::evaluate::exceeds_effort(self.needed[k], self.limit[k]))
            .collect()
    }

    /// Whether every joint can supply its gravity torque.
    pub fn holds(&self) -> bool {
        self.short().is_empty()
    }
}

/// The gravity torques needed at `q` \[rad\] against the effort limits `effort` \[N·m\].
pub fn gravity_hold<S: ArmDynamics>(system: &S, q: &JointVector, effort: &JointVector) -> HoldCheck {
    HoldCheck { needed: system.gravity(q), limit: *effort }
}

/// The state left the finite numbers (the step is too large for the gains or torques).
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("the integration diverged at t = {time} s; use a smaller dt (or smaller gains)")]
pub struct Diverged {
    /// Time of the first non-finite state \[s\].
    pub time: f64,
}

/// Clamps `tau` to `limits` at time `t`, noting each clamped joint in `sat`; returns whether any was.
fn clamp_torques(
    t: f64,
    tau: &mut JointVector,
    limits: &Option<JointVector>,
    sat: &mut [Option<Saturation>; N_JOINTS],
) -> bool {
    let mut clamped = false;
    if let Some(l) = limits {
        for k in 0..N_JOINTS {
            let c = tau[k].clamp(-l[k], l[k]);
            if c != tau[k] {
                clamped = true;
                let demand = tau[k].abs();
                let s =
                    sat[k].get_or_insert(Saturation { first: t, last: t, peak_demand: demand, limit: l[k] });
                s.first = s.first.min(t);
                s.last = s.last.max(t);
                s.peak_demand = s.peak_demand.max(demand);
            }
            tau[k] = c;
        }
    }
    clamped
}

/// Puts joints outside their limits back on them and zeroes their velocity into the stop.
/// Returns whether any joint was at or beyond a stop.
pub fn apply_stops(q: &mut JointVector, v: &mut JointVector, limits: &[JointLimit; N_JOINTS]) -> bool {
    let mut hit = false;
    for k in 0..N_JOINTS {
        let l = limits[k];
        if q[k] < l.lower {
            q[k] = l.lower;
            v[k] = v[k].max(0.0);
            hit = true;
        } else if q[k] > l.upper {
            q[k] = l.upper;
            v[k] = v[k].min(0.0);
            hit = true;
        }
    }
    hit
}

/// One classical RK4 step of `(q, v)` over `dt` from time `t`; `accel(t, q, v)` gives `q̈`.
#[inline]
pub fn rk4_step<F>(
    t: f64,
    dt: f64,
    q: &JointVector,
    v: &JointVector,
    mut accel: F,
) -> (JointVector, JointVector)
where
    F: FnMut(f64, &JointVector, &JointVector) -> JointVector,
{
    let add = |x: &JointVector, y: &JointVector, h: f64| -> JointVector {
        std::array::from_fn(|k| x[k] + h * y[k])
    };
    let h = 0.5 * dt;
    let k1v = accel(t, q, v);
    let k1q = *v;
    let (q2, v2) = (add(q, &k1q, h), add(v, &k1v, h));
    let k2v = accel(t + h, &q2, &v2);
    let k2q = v2;
    let (q3, v3) = (add(q, &k2q, h), add(v, &k2v, h));
    let k3v = accel(t + h, &q3, &v3);
    let k3q = v3;
    let (q4, v4) = (add(q, &k3q, dt), add(v, &k3v, dt));
    let k4v = accel(t + dt, &q4, &v4);
    let k4q = v4;
    let w = dt / 6.0;
    (
        std::array::from_fn(|k| q[k] + w * (k1q[k] + 2.0 * k2q[k] + 2.0 * k3q[k] + k4q[k])),
        std::array::from_fn(|k| v[k] + w * (k1v[k] + 2.0 * k2v[k] + 2.0 * k3v[k] + k4v[k])),
    )
}

/// Simulates `system` from `q0` \[rad\], `v0` \[rad/s\] under `control` with `settings`.
pub fn simulate<S: ArmDynamics>(
    system: &S,
    control: &Control<'_>,
    q0: &JointVector,
    v0: &JointVector,
    settings: &SimSettings,
) -> Result<SimRecord, Diverged> {
    let dt = settings.dt;
    let every = settings.record_every.max(1);
    let n_records = settings.steps / every + 2;
    let mut rec = SimRecord {
        times: Vec::with_capacity(n_records),
        positions: Vec::with_capacity(n_records),
        velocities: Vec::with_capacity(n_records),
        torques: Vec::with_capacity(n_records),
        kinetic_energy: Vec::with_capacity(n_records),
        potential_energy: Vec::with_capacity(n_records),
        saturated: false,
        saturation: [None; N_JOINTS],
        hit_stop: false,
    };
    let (mut q, mut v) = (*q0, *v0);
    if let Some(l) = &settings.stops {
        rec.hit_stop |= apply_stops(&mut q, &mut v, l);
    }
    let mut saturated = false;
    let mut sat = [None; N_JOINTS];
    let record = |rec: &mut SimRecord,
                  t: f64,
                  q: &JointVector,
                  v: &JointVector,
                  saturated: &mut bool,
                  sat: &mut [Option<Saturation>; N_JOINTS]| {
        let mut tau = control.torques(system, t, q, v);
        *saturated |= clamp_torques(t, &mut tau, &settings.torque_limits, sat);
        rec.times.push(t);
        rec.positions.push(*q);
        rec.velocities.push(*v);
        rec.torques.push(tau);
        rec.kinetic_energy.push(system.kinetic_energy(q, v));
        rec.potential_energy.push(system.potential_energy(q));
    };
    record(&mut rec, 0.0, &q, &v, &mut saturated, &mut sat);
    for step in 0..settings.steps {
        let t = step as f64 * dt;
        let (qn, vn) = rk4_step(t, dt, &q, &v, |t, q, v| {
            let mut tau = control.torques(system, t, q, v);
            saturated |= clamp_torques(t, &mut tau, &settings.torque_limits, &mut sat);
            system.forward(q, v, &tau)
        });
        q = qn;
        v = vn;
        let t_next = (step + 1) as f64 * dt;
        if !(q.iter().chain(v.iter()).all(|x| x.is_finite())) {
            return Err(Diverged { time: t_next });
        }
        if let Some(l) = &settings.stops {
            rec.hit_stop |= apply_stops(&mut q, &mut v, l);
        }
        if (step + 1) % every == 0 || step + 1 == settings.steps {
            record(&mut rec, t_next, &q, &v, &mut saturated, &mut sat);
        }
    }
    rec.saturated = saturated;
    rec.saturation = sat;
    Ok(rec)
}

/// The deviation of a recorded motion from its reference \[rad\].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackingError {
    /// Largest `|q − q_d|` of each joint over the recorded samples.
    pub max: JointVector,
    /// `q − q_d` at the end of the simulated time.
    pub final_error: JointVector,
}

impl SimRecord {
    /// Total mechanical energy (kinetic + potential) at each recorded instant \[J\].
    pub fn energy(&self) -> Vec<f64> {
        self.kinetic_energy.iter().zip(&self.potential_energy).map(|(t, u)| t + u).collect()
    }

    /// The deviation from `reference` (sampled at each recorded time) and at `end` \[s\]; `q0`
    /// stands for the last position of an empty record.
    pub fn tracking_error(
        &self,
        reference: &crate::trajectory::Trajectory,
        end: f64,
        q0: &JointVector,
    ) -> TrackingError {
        let mut max = [0.0f64; N_JOINTS];
        for (t, q) in self.times.iter().zip(&self.positions) {
            let d = reference.sample(*t);
            for k in 0..N_JOINTS {
                max[k] = max[k].max((q[k] - d.q[k]).abs());
            }
        }
        let last = self.positions.last().unwrap_or(q0);
        let d = reference.sample(end);
        TrackingError { max, final_error: std::array::from_fn(|k| last[k] - d.q[k]) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Robot;
    use crate::trajectory::{self, Profile, TimingLimits};

    /// Seven independent pendulums of unit inertia: `q̈ = τ − ω² sin q`, an analytic check.
    struct Pendulums {
        omega2: f64,
    }

    impl ArmDynamics for Pendulums {
        fn forward(&self, q: &JointVector, _v: &JointVector, tau: &JointVector) -> JointVector {
            std::array::from_fn(|k| tau[k] - self.omega2 * q[k].sin())
        }
        fn inverse(&self, q: &JointVector, _v: &JointVector, a: &JointVector) -> JointVector {
            std::array::from_fn(|k| a[k] + self.omega2 * q[k].sin())
        }
        fn gravity(&self, q: &JointVector) -> JointVector {
            std::array::from_fn(|k| self.omega2 * q[k].sin())
        }
        fn kinetic_energy(&self, _q: &JointVector, v: &JointVector) -> f64 {
            0.5 * v.iter().map(|x| x * x).sum::<f64>()
        }
        fn potential_energy(&self, q: &JointVector) -> f64 {
            q.iter().map(|x| self.omega2 * (1.0 - x.cos())).sum()
        }
    }

    fn settings(dt: f64, duration: f64) -> SimSettings {
        SimSettings {
            dt,
            steps: (duration / dt).round() as usize,
            record_every: 1,
            stops: None,
            torque_limits: None,
        }
    }

    fn max_rel_drift(rec: &SimRecord) -> f64 {
        let e = rec.energy();
        let scale = e[0].abs().max(rec.kinetic_energy[0]).max(1e-12);
        e.iter().map(|x| (x - e[0]).abs() / scale).fold(0.0, f64::max)
    }

    #[test]
    fn rk4_is_fourth_order_on_pendulums() {
        let sys = Pendulums { omega2: 4.0 };
        let q0 = [0.1, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0];
        // Error at t = 1 s against a fine reference: halving dt divides it by about 16.
        let end = |dt: f64| {
            *simulate(&sys, &Control::None, &q0, &[0.0; 7], &settings(dt, 1.0))
                .unwrap()
                .positions
                .last()
                .unwrap()
        };
        let reference = end(1e-4);
        let err = |dt: f64| end(dt).iter().zip(&reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        let ratio = err(0.02) / err(0.01);
        assert!((12.0..20.0).contains(&ratio), "ratio {ratio}");
        // Small-angle pendulum against the closed form q0 cos(ωt).
        let rec = simulate(&sys, &Control::None, &[1e-4; 7], &[0.0; 7], &settings(1e-3, 1.0)).unwrap();
        let exact = 1e-4 * (2.0f64 * 1.0).cos();
        assert!((rec.positions.last().unwrap()[0] - exact).abs() < 1e-10);
    }

    #[test]
    fn energy_is_conserved_without_gravity_and_torques() {
        let robot = Robot::embedded();
        let model = DynamicsModel::new(&robot.left).with_gravity(crate::math::Vec3::zeros());
        let q0 = [0.3, -0.4, 0.5, 1.2, -0.7, 0.9, 0.2];
        let v0 = [0.8, -0.6, 1.0, 0.9, -1.5, 1.2, 2.0];
        let rec = simulate(&model, &Control::None, &q0, &v0, &settings(1e-3, 1.0)).unwrap();
        let drift = max_rel_drift(&rec);
        assert!(drift < 1e-6, "relative energy drift {drift}");
        assert!(rec.kinetic_energy[0] > 0.1, "the test must move the arm");
    }

    #[test]
    fn energy_is_conserved_under_gravity_without_torques() {
        let robot = Robot::embedded();
        let model = DynamicsModel::new(&robot.right);
        let q0 = [0.3, -0.4, 0.5, 1.2, -0.7, 0.9, 0.2];
        let rec = simulate(&model, &Control::None, &q0, &[0.0; 7], &settings(1e-3, 1.0)).unwrap();
        let e = rec.energy();
        // Relative to the energy exchanged (the kinetic energy gained).
        let ke_max = rec.kinetic_energy.iter().copied().fold(0.0, f64::max);
        let drift = e.iter().map(|x| (x - e[0]).abs()).fold(0.0, f64::max) / ke_max;
        assert!(ke_max > 1.0 && drift < 1e-6, "drift {drift} of {ke_max} J");
    }

    #[test]
    fn gravity_compensation_from_rest_holds_still() {
        let robot = Robot::embedded();
        let model = DynamicsModel::new(&robot.left);
        let q0 = [0.2, -0.6, 0.1, 1.1, 0.3, 0.8, -0.4];
        let mut s = settings(1e-3, 2.0);
        s.stops = Some(robot.left.limits);
        s.torque_limits = Some(robot.left.limits.map(|l| l.effort));
        let rec = simulate(&model, &Control::GravityCompensation, &q0, &[0.0; 7], &s).unwrap();
        let q_end = rec.positions.last().unwrap();
        let moved = q_end.iter().zip(&q0).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(moved < 1e-9, "moved {moved} rad");
        assert!(!rec.saturated && !rec.hit_stop);
        // And without compensation it falls.
        let fall = simulate(&model, &Control::None, &q0, &[0.0; 7], &s).unwrap();
        let moved =
            fall.positions.last().unwrap().iter().zip(&q0).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(moved > 0.1, "fell only {moved} rad");
    }

    #[test]
    fn stops_hold_a_falling_joint_on_its_limit() {
        let robot = Robot::embedded();
        let model = DynamicsModel::new(&robot.left);
        let limits = robot.left.limits;
        // S1 starts near its lower limit, flung toward it.
        let mut q0 = [0.0, -0.5, 0.0, 0.5, 0.0, 0.5, 0.0];
        q0[1] = limits[1].lower + 0.01;
        let v0 = [0.0, -3.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let mut s = settings(1e-3, 0.5);
        s.stops = Some(limits);
        let rec = simulate(&model, &Control::None, &q0, &v0, &s).unwrap();
        assert!(rec.hit_stop);
        for q in &rec.positions {
            for k in 0..N_JOINTS {
                assert!(q[k] >= limits[k].lower && q[k] <= limits[k].upper, "joint {k} outside");
            }
        }
    }

    /// Worst and final position error \[rad\] of a controller tracking a two-segment quintic
    /// trajectory (2.5 s) on the left arm, with stops and torque limits on, at dt = 2 ms.
    fn tracking_error(computed_torque: bool) -> (f64, f64, bool) {
        let robot = Robot::embedded();
        let arm = &robot.left;
        let model = DynamicsModel::new(arm);
        let waypoints = vec![
            [0.0, 0.3, 0.0, 1.5, 0.0, 0.5, 0.0],
            [0.5, 0.6, 0.4, 1.2, -0.6, 0.9, 1.0],
            [-0.2, 0.2, -0.3, 1.8, 0.5, 0.2, -0.5],
        ];
        let lim = TimingLimits { velocity: arm.limits.map(|l| 0.5 * l.velocity), acceleration: [2.0; 7] };
        let tr = trajectory::plan(&waypoints, Profile::Quintic, None, &lim).unwrap();
        // PD: about 15 rad/s closed-loop bandwidth, critically damped, for each joint's inertia.
        let inertia = [3.0, 3.0, 1.0, 0.8, 0.03, 0.05, 0.001];
        let (w, zeta) = (15.0, 1.0);
        let gains = if computed_torque {
            control::Gains { kp: [w * w; 7], kd: [2.0 * zeta * w; 7] }
        } else {
            control::Gains { kp: inertia.map(|m| m * w * w), kd: inertia.map(|m| 2.0 * zeta * m * w) }
        };
        let control = if computed_torque {
            Control::ComputedTorque { reference: &tr, gains }
        } else {
            Control::Pd { reference: &tr, gains }
        };
        let mut s = settings(2e-3, tr.duration() + 0.5);
        s.record_every = 5;
        s.stops = Some(arm.limits);
        s.torque_limits = Some(arm.limits.map(|l| l.effort));
        let rec = simulate(&model, &control, &waypoints[0], &[0.0; 7], &s).unwrap();
        let dist = |a: &JointVector, b: &JointVector| {
            a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
        };
        let worst =
            rec.times.iter().zip(&rec.positions).map(|(t, q)| dist(q, &tr.sample(*t).q)).fold(0.0, f64::max);
        let final_err = dist(rec.positions.last().unwrap(), waypoints.last().unwrap());
        (worst, final_err, rec.saturated)
    }

    #[test]
    fn pd_with_gravity_compensation_tracks_a_trajectory() {
        let (worst, final_err, saturated) = tracking_error(false);
        eprintln!("PD + gravity compensation: worst {worst:.2e} rad, final {final_err:.2e} rad");
        assert!(!saturated);
        assert!(worst < 0.02, "worst tracking error {worst} rad");
        assert!(final_err < 1e-3, "final error {final_err} rad");
    }

    #[test]
    fn computed_torque_tracks_a_trajectory_exactly() {
        let (worst, final_err, saturated) = tracking_error(true);
        eprintln!("computed torque: worst {worst:.2e} rad, final {final_err:.2e} rad");
        assert!(!saturated);
        assert!(worst < 1e-6 && final_err < 1e-6, "worst tracking error {worst} rad");
    }

    fn hold_settings(arm: &crate::model::Arm, duration: f64) -> SimSettings {
        let mut s = settings(1e-3, duration);
        s.record_every = 100;
        s.stops = Some(arm.limits);
        s.torque_limits = Some(arm.limits.map(|l| l.effort));
        s
    }

    /// The README's former example: S1 needs 50.06 N·m against its 50 N·m, so gravity
    /// compensation is clamped from the first instant and the arm sags; the record says which
    /// joint and when, and the hold check says so beforehand.
    #[test]
    fn a_pose_beyond_s1s_effort_limit_is_named_and_timed() {
        let robot = Robot::embedded();
        let arm = &robot.left;
        let model = DynamicsModel::new(arm);
        let q0 = [0.0, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0];
        let hold = gravity_hold(&model, &q0, &arm.limits.map(|l| l.effort));
        assert_eq!(hold.short(), vec![1], "only S1 falls short: {:?}", hold.needed);
        assert!(!hold.holds());
        assert!((hold.needed[1].abs() - 50.06).abs() < 0.01, "S1 needs {} N·m", hold.needed[1]);
        let rec = simulate(&model, &Control::GravityCompensation, &q0, &[0.0; 7], &hold_settings(arm, 1.0))
            .unwrap();
        assert!(rec.saturated);
        let s1 = rec.saturation[1].expect("S1 saturates");
        assert_eq!(s1.first, 0.0);
        assert!((s1.last - 1.0).abs() < 1e-9, "still clamped at the end: {s1:?}");
        assert!(s1.peak_demand > 50.06 && s1.limit == 50.0, "{s1:?}");
        for k in [0, 2, 3, 4, 5, 6] {
            assert!(rec.saturation[k].is_none(), "joint {k} clamped: {:?}", rec.saturation[k]);
        }
        let q_end = rec.positions.last().unwrap();
        assert!((q_end[3] - q0[3]).abs() > 0.1, "the arm did not sag: {q_end:?}");
    }

    /// The README's example pose, [0, -0.5, 0, 1.5, 0, 0.5, 0], is held still for a second by
    /// torque-limited gravity compensation (S1 needs 43.7 of its 50 N·m).
    #[test]
    fn the_readme_gravity_compensation_pose_is_held() {
        let robot = Robot::embedded();
        for arm in [&robot.left, &robot.right] {
            let model = DynamicsModel::new(arm);
            let q0 = [0.0, -0.5, 0.0, 1.5, 0.0, 0.5, 0.0];
            let hold = gravity_hold(&model, &q0, &arm.limits.map(|l| l.effort));
            assert!(hold.holds(), "{:?}", hold.needed);
            assert!(hold.needed[1].abs() < 45.0, "S1 needs {} N·m", hold.needed[1]);
            let rec =
                simulate(&model, &Control::GravityCompensation, &q0, &[0.0; 7], &hold_settings(arm, 1.0))
                    .unwrap();
            let q_end = rec.positions.last().unwrap();
            let moved = q_end.iter().zip(&q0).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            assert!(moved < 1e-9, "moved {moved} rad");
            assert!(!rec.saturated && rec.saturation.iter().all(Option::is_none));
        }
    }
}
