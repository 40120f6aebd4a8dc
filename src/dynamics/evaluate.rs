//! One dynamics question of either model at one state: inverse dynamics, forward dynamics, or
//! only the terms asked for (`M`, `C`, `C q̇`, `g`, energies); and the one effort-limit check
//! every answer uses.
//!
//! Units are SI throughout: angles in rad, velocities in rad/s, accelerations in rad/s², torques
//! in N·m, matrices in N·m per rad/s² (`M`) or per rad/s (`C`), energies in J.

pub use super::point_mass::SingularMassMatrix;
use super::point_mass::{PointMassModel, PointMassTerms};
use super::{DynamicsModel, JointMatrix};
use crate::model::{JointVector, N_JOINTS};

/// Slack on an effort limit \[N·m\]: a torque no more than this above its limit is within it
/// (rounding of a torque computed to sit on the limit).
pub const EFFORT_SLACK: f64 = 1e-9;

/// Whether torque `tau` \[N·m\] is beyond the effort limit `limit` \[N·m\]: the one check of
/// `/dynamics`, trajectory effort reports and the simulator's saturation.
#[inline]
pub fn exceeds_effort(tau: f64, limit: f64) -> bool {
    tau.abs() > limit + EFFORT_SLACK
}

/// The joints (indices) whose torque in `tau` is beyond its limit in `limits`.
pub fn joints_over_effort<'a>(
    limits: &'a JointVector,
    tau: &'a JointVector,
) -> impl Iterator<Item = usize> + 'a {
    (0..N_JOINTS).filter(move |&k| exceeds_effort(tau[k], limits[k]))
}

/// The model a question is answered with.
#[derive(Clone, Copy, Debug)]
#[allow(clippy::large_enum_variant)]
pub enum Engine {
    /// The exact rigid-body model (RNEA, CRBA, ABA).
    Rigid(DynamicsModel),
    /// The seed paper's point-mass model.
    PointMass(PointMassModel),
}

/// What is asked besides the terms.
#[derive(Clone, Copy, Debug)]
pub enum Mode {
    /// Inverse dynamics at these joint accelerations \[rad/s²\].
    Inverse(JointVector),
    /// Forward dynamics under these torques \[N·m\].
    Forward(JointVector),
    /// Only the terms.
    TermsOnly,
}

/// Which terms to compute.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TermSet {
    /// `M(q)`.
    pub mass_matrix: bool,
    /// `C(q, q̇)` (Christoffel).
    pub coriolis_matrix: bool,
    /// `C(q, q̇) q̇`.
    pub coriolis_torques: bool,
    /// `g(q)`.
    pub gravity_torques: bool,
    /// Kinetic energy.
    pub kinetic_energy: bool,
    /// Potential energy.
    pub potential_energy: bool,
}

impl TermSet {
    /// Whether any term is asked for.
    pub fn any(&self) -> bool {
        self.mass_matrix
            || self.coriolis_matrix
            || self.coriolis_torques
            || self.gravity_torques
            || self.kinetic_energy
            || self.potential_energy
    }
}

/// The answer to one question; a field is `Some` where it was asked for.
#[derive(Clone, Debug, Default)]
pub struct Evaluation {
    /// Inverse dynamics: the torques \[N·m\].
    pub torques: Option<JointVector>,
    /// Forward dynamics: the joint accelerations \[rad/s²\].
    pub joint_accelerations: Option<JointVector>,
    /// The torques applied (computed or given) \[N·m\], for the effort check.
    pub applied: Option<JointVector>,
    /// `M(q)`.
    pub mass_matrix: Option<JointMatrix>,
    /// `C(q, q̇)`.
    pub coriolis_matrix: Option<JointMatrix>,
    /// `C(q, q̇) q̇` \[N·m\].
    pub coriolis_torques: Option<JointVector>,
    /// `g(q)` \[N·m\].
    pub gravity_torques: Option<JointVector>,
    /// \[J\].
    pub kinetic_energy: Option<f64>,
    /// \[J\].
    pub potential_energy: Option<f64>,
}

impl Evaluation {
    /// Whether every computed number is finite (inputs far out of range overflow).
    pub fn is_finite(&self) -> bool {
        let v = |x: &Option<JointVector>| x.is_none_or(|x| x.iter().all(|v| v.is_finite()));
        let m = |x: &Option<JointMatrix>| x.is_none_or(|x| x.iter().all(|v| v.is_finite()));
        let s = |x: &Option<f64>| x.is_none_or(f64::is_finite);
        v(&self.torques)
            && v(&self.joint_accelerations)
            && v(&self.coriolis_torques)
            && v(&self.gravity_torques)
            && m(&self.mass_matrix)
            && m(&self.coriolis_matrix)
            && s(&self.kinetic_energy)
            && s(&self.potential_energy)
    }
}

/// The terms of one model at one state, computed when asked for.
trait Terms {
    fn mass_matrix(&self) -> JointMatrix;
    fn coriolis_matrix(&self) -> JointMatrix;
    fn coriolis_torques(&self) -> JointVector;
    fn gravity_torques(&self) -> JointVector;
    fn kinetic_energy(&self) -> f64;
    fn potential_energy(&self) -> f64;
}

struct Rigid<'a> {
    model: &'a DynamicsModel,
    q: &'a JointVector,
    v: &'a JointVector,
}

impl Terms for Rigid<'_> {
    fn mass_matrix(&self) -> JointMatrix {
        super::mass_matrix(self.model, self.q)
    }
    fn coriolis_matrix(&self) -> JointMatrix {
        super::coriolis_matrix(self.model, self.q, self.v)
    }
    fn coriolis_torques(&self) -> JointVector {
        super::coriolis_torques(self.model, self.q, self.v)
    }
    fn gravity_torques(&self) -> JointVector {
        super::gravity_torques(self.model, self.q)
    }
    fn kinetic_energy(&self) -> f64 {
        super::kinetic_energy(self.model, self.q, self.v)
    }
    fn potential_energy(&self) -> f64 {
        super::potential_energy(self.model, self.q)
    }
}

struct PointMass<'a> {
    terms: &'a PointMassTerms,
    v: &'a JointVector,
}

impl Terms for PointMass<'_> {
    fn mass_matrix(&self) -> JointMatrix {
        self.terms.mass_matrix
    }
    fn coriolis_matrix(&self) -> JointMatrix {
        self.terms.coriolis_matrix
    }
    fn coriolis_torques(&self) -> JointVector {
        self.terms.coriolis_torques(self.v)
    }
    fn gravity_torques(&self) -> JointVector {
        self.terms.gravity_torques
    }
    fn kinetic_energy(&self) -> f64 {
        self.terms.kinetic_energy(self.v)
    }
    fn potential_energy(&self) -> f64 {
        self.terms.potential_energy
    }
}

fn add_terms(e: &mut Evaluation, set: &TermSet, t: &impl Terms) {
    e.mass_matrix = set.mass_matrix.then(|| t.mass_matrix());
    e.coriolis_matrix = set.coriolis_matrix.then(|| t.coriolis_matrix());
    e.coriolis_torques = set.coriolis_torques.then(|| t.coriolis_torques());
    e.gravity_torques = set.gravity_torques.then(|| t.gravity_torques());
    e.kinetic_energy = set.kinetic_energy.then(|| t.kinetic_energy());
    e.potential_energy = set.potential_energy.then(|| t.potential_energy());
}

/// Answers `mode` and the terms of `set` with `engine` at joints `q` \[rad\] and velocities `v`
/// \[rad/s\].
pub fn evaluate(
    engine: &Engine,
    q: &JointVector,
    v: &JointVector,
    mode: Mode,
    set: &TermSet,
) -> Result<Evaluation, SingularMassMatrix> {
    let mut e = Evaluation::default();
    match engine {
        Engine::Rigid(model) => {
            match mode {
                Mode::Inverse(a) => e.torques = Some(super::rnea(model, q, v, &a)),
                Mode::Forward(tau) => e.joint_accelerations = Some(super::aba(model, q, v, &tau)),
                Mode::TermsOnly => {}
            }
            add_terms(&mut e, set, &Rigid { model, q, v });
        }
        Engine::PointMass(model) => {
            let t = model.terms(q, v);
            match mode {
                Mode::Inverse(a) => e.torques = Some(t.inverse_dynamics(v, &a)),
                Mode::Forward(tau) => {
                    let a = t.forward_dynamics(v, &tau)?;
                    e.joint_accelerations = Some(a);
                }
                Mode::TermsOnly => {}
            }
            add_terms(&mut e, set, &PointMass { terms: &t, v });
        }
    }
    e.applied = match mode {
        Mode::Inverse(_) => e.torques,
        Mode::Forward(tau) => Some(tau),
        Mode::TermsOnly => None,
    };
    Ok(e)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Robot;

    #[test]
    fn inverse_then_forward_returns_the_accelerations() {
        let robot = Robot::embedded();
        let engine = Engine::Rigid(DynamicsModel::new(robot.arm(crate::model::Side::Left)));
        let q = [0.1, -0.5, 0.2, 1.2, -0.3, 0.8, 0.4];
        let v = [0.2, -0.1, 0.3, 0.0, 0.5, -0.2, 0.1];
        let a = [1.0, -0.5, 0.25, 0.0, 2.0, -1.0, 0.5];
        let set = TermSet { gravity_torques: true, ..TermSet::default() };
        let inv = evaluate(&engine, &q, &v, Mode::Inverse(a), &set).unwrap();
        let tau = inv.torques.unwrap();
        assert_eq!(inv.applied, Some(tau));
        assert!(inv.gravity_torques.is_some() && inv.mass_matrix.is_none());
        let fwd = evaluate(&engine, &q, &v, Mode::Forward(tau), &TermSet::default()).unwrap();
        let back = fwd.joint_accelerations.unwrap();
        for k in 0..N_JOINTS {
            assert!((back[k] - a[k]).abs() < 1e-9, "joint {k}: {} vs {}", back[k], a[k]);
        }
    }

    #[test]
    fn the_effort_check_has_one_slack() {
        assert!(!exceeds_effort(50.0 + 0.5 * EFFORT_SLACK, 50.0));
        assert!(!exceeds_effort(-50.0, 50.0));
        assert!(exceeds_effort(-50.0 - 2.0 * EFFORT_SLACK, 50.0));
        let limits = [50.0; N_JOINTS];
        let tau = [0.0, 51.0, 0.0, -60.0, 0.0, 0.0, 50.0];
        assert_eq!(joints_over_effort(&limits, &tau).collect::<Vec<_>>(), vec![1, 3]);
    }
}
