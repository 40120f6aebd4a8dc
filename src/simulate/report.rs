//! What a simulation amounts to, as data: the record, the simulated time, the energy, the
//! deviation from a tracking controller's reference, and whether a controller that adds `g(q)`
//! can hold the start pose within the effort limits. [`steps`] turns a duration, a step and a
//! recording step into step counts within caps; [`simulation_report`] runs [`simulate`] and
//! reports. No HTTP or JSON here. Times in s, joints in rad, torques in N·m, energy in J.

use super::{Control, Diverged, HoldCheck, SimRecord, SimSettings, TrackingError, gravity_hold, simulate};
use crate::dynamics::DynamicsModel;
use crate::model::JointVector;

/// The step counts of a simulation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Steps {
    /// Integration steps (at least 1).
    pub steps: usize,
    /// Record every this many steps (at least 1).
    pub record_every: usize,
}

/// A simulation beyond the caps.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StepsError {
    /// More integration steps than the cap.
    #[error("{duration} s at dt = {dt} s is more than {max_steps} steps (the server's cap); use a larger dt")]
    TooManySteps {
        /// The simulated time asked for \[s\].
        duration: f64,
        /// The integration step \[s\].
        dt: f64,
        /// The cap.
        max_steps: usize,
    },
    /// More recorded samples than the cap.
    #[error("more than {max_records} recorded samples (the server's cap); set a larger sample_dt")]
    TooManyRecords {
        /// The cap.
        max_records: usize,
    },
}

/// The steps of `duration` at `dt` (rounded to a whole number, at least 1), recorded every
/// `sample_dt` (rounded to a whole number of steps; default every step), within `max_steps`
/// steps and `max_records` records (the first and the last state always among them).
pub fn steps(
    duration: f64,
    dt: f64,
    sample_dt: Option<f64>,
    max_steps: usize,
    max_records: usize,
) -> Result<Steps, StepsError> {
    let steps_f = (duration / dt).round();
    if steps_f > max_steps as f64 {
        return Err(StepsError::TooManySteps { duration, dt, max_steps });
    }
    let steps = (steps_f as usize).max(1);
    let record_every = match sample_dt {
        Some(s) => ((s / dt).round() as usize).max(1),
        None => 1,
    };
    if steps / record_every + 2 > max_records {
        return Err(StepsError::TooManyRecords { max_records });
    }
    Ok(Steps { steps, record_every })
}

/// A simulation's outcome.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulationReport {
    /// What was recorded.
    pub record: SimRecord,
    /// The simulated time, `steps · dt` \[s\].
    pub duration: f64,
    /// Total mechanical energy at each record \[J\].
    pub energy: Vec<f64>,
    /// A tracking controller's deviation from its reference.
    pub tracking_error: Option<TrackingError>,
    /// A controller that adds `g(q)` (gravity compensation, PD): the gravity torques the start
    /// pose needs against the effort limits.
    pub hold: Option<HoldCheck>,
}

/// Simulates `model` from `q0`, `v0` under `control` with `settings` ([`simulate`]) and reports
/// it; `effort` are the effort limits the start pose's hold is checked against \[N·m\].
pub fn simulation_report(
    model: &DynamicsModel,
    control: &Control<'_>,
    q0: &JointVector,
    v0: &JointVector,
    settings: &SimSettings,
    effort: &JointVector,
) -> Result<SimulationReport, Diverged> {
    let record = simulate(model, control, q0, v0, settings)?;
    let duration = settings.steps as f64 * settings.dt;
    let tracking_error = match control {
        Control::Pd { reference, .. } | Control::ComputedTorque { reference, .. } => {
            Some(record.tracking_error(reference, duration, q0))
        }
        Control::None | Control::GravityCompensation | Control::Torques(_) => None,
    };
    let hold = matches!(control, Control::GravityCompensation | Control::Pd { .. })
        .then(|| gravity_hold(model, q0, effort));
    Ok(SimulationReport { energy: record.energy(), record, duration, tracking_error, hold })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{N_JOINTS, Robot};
    use crate::simulate::control::Gains;
    use crate::trajectory::{Profile, TimingLimits, plan};

    #[test]
    fn steps_round_and_keep_within_the_caps() {
        assert_eq!(steps(1.0, 0.001, None, 200_000, 20_000), Ok(Steps { steps: 1000, record_every: 1 }));
        assert_eq!(
            steps(1.0, 0.001, Some(0.01), 200_000, 20_000),
            Ok(Steps { steps: 1000, record_every: 10 })
        );
        // A step longer than the duration still takes one.
        assert_eq!(steps(1e-4, 0.001, None, 10, 10).map(|s| s.steps), Ok(1));
        assert!(matches!(steps(60.0, 1e-5, None, 200_000, 20_000), Err(StepsError::TooManySteps { .. })));
        assert!(matches!(steps(10.0, 1e-4, None, 200_000, 20_000), Err(StepsError::TooManyRecords { .. })));
        assert!(steps(10.0, 1e-4, Some(0.01), 200_000, 20_000).is_ok());
    }

    #[test]
    fn a_report_tracks_its_reference_and_checks_the_hold() {
        let robot = Robot::embedded();
        let arm = &robot.left;
        let model = DynamicsModel::new(arm);
        let effort = arm.limits.map(|l| l.effort);
        let a = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];
        let b = [0.3, -0.4, 0.1, 0.9, -0.2, 1.1, 0.2];
        let limits = TimingLimits { velocity: [1.0; N_JOINTS], acceleration: [2.0; N_JOINTS] };
        let reference = plan(&[a, b], Profile::Quintic, None, &limits).expect("a plan");
        let gains = Gains { kp: [400.0; N_JOINTS], kd: [40.0; N_JOINTS] };
        let settings =
            SimSettings { dt: 1e-3, steps: 200, record_every: 10, stops: None, torque_limits: None };
        let control = Control::ComputedTorque { reference: &reference, gains };
        let r = simulation_report(&model, &control, &a, &[0.0; N_JOINTS], &settings, &effort).expect("a run");
        assert!((r.duration - 0.2).abs() < 1e-12);
        assert_eq!(r.record.times.len(), 21);
        assert_eq!(r.energy.len(), 21);
        assert!((r.energy[3] - r.record.kinetic_energy[3] - r.record.potential_energy[3]).abs() < 1e-12);
        // Computed torque with the exact model from the reference's start tracks it closely.
        let e = r.tracking_error.expect("a tracking error");
        assert!(e.max.iter().all(|x| *x < 1e-6), "{e:?}");
        assert!(r.hold.is_none());
        // Gravity compensation: the hold is checked, and no reference is tracked.
        let r = simulation_report(
            &model,
            &Control::GravityCompensation,
            &a,
            &[0.0; N_JOINTS],
            &settings,
            &effort,
        )
        .expect("a run");
        assert!(r.tracking_error.is_none());
        let hold = r.hold.expect("a hold check");
        assert_eq!(hold.limit, effort);
        assert_eq!(hold.needed, crate::dynamics::gravity_torques(&model, &a));
    }
}
