//! Joint-torque controllers for the simulator.
//!
//! | control | torque `τ(t, q, q̇)` |
//! |---|---|
//! | none | `0` |
//! | gravity compensation | `g(q)` |
//! | constant torques | `τ_c` |
//! | PD + gravity compensation | `g(q) + K_p (q_d − q) + K_d (q̇_d − q̇)` (Takegaki & Arimoto 1981) |
//! | computed torque | `RNEA(q, q̇, q̈_d + K_d (q̇_d − q̇) + K_p (q_d − q))` (Siciliano et al. 2009, §8.5.2) |
//!
//! `(q_d, q̇_d, q̈_d)` is the reference trajectory at `t`; after its end it holds the last waypoint.
//! PD + gravity compensation needs no model beyond `g(q)` and is what a real Baxter joint
//! controller does; its tracking error grows with the reference's speed and shrinks with the
//! gains. Computed torque cancels the whole model, so with the exact model the error obeys
//! `ë + K_d ė + K_p e = 0` and stays zero from a zero start.

use super::ArmDynamics;
use crate::model::{JointVector, N_JOINTS};
use crate::trajectory::Trajectory;

/// Diagonal joint gains.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// Position gains \[N·m/rad\] (computed torque: \[1/s²\]).
    pub kp: JointVector,
    /// Velocity gains \[N·m·s/rad\] (computed torque: \[1/s\]).
    pub kd: JointVector,
}

/// A controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Control<'a> {
    /// No torque.
    None,
    /// Torques that cancel gravity, `g(q)`.
    GravityCompensation,
    /// The same torques at every instant \[N·m\].
    Torques(JointVector),
    /// PD tracking of `reference` plus gravity compensation.
    Pd {
        /// The trajectory to follow.
        reference: &'a Trajectory,
        /// Gains in N·m/rad and N·m·s/rad.
        gains: Gains,
    },
    /// Computed-torque (inverse dynamics) tracking of `reference`.
    ComputedTorque {
        /// The trajectory to follow.
        reference: &'a Trajectory,
        /// Gains of the error dynamics in 1/s² and 1/s.
        gains: Gains,
    },
}

impl Control<'_> {
    /// The torques \[N·m\] at time `t` \[s\] and state `q` \[rad\], `v` \[rad/s\].
    #[inline]
    pub fn torques<S: ArmDynamics>(
        &self,
        system: &S,
        t: f64,
        q: &JointVector,
        v: &JointVector,
    ) -> JointVector {
        match self {
            Control::None => [0.0; N_JOINTS],
            Control::GravityCompensation => system.gravity(q),
            Control::Torques(tau) => *tau,
            Control::Pd { reference, gains } => {
                let d = reference.sample(t);
                let g = system.gravity(q);
                std::array::from_fn(|k| g[k] + gains.kp[k] * (d.q[k] - q[k]) + gains.kd[k] * (d.v[k] - v[k]))
            }
            Control::ComputedTorque { reference, gains } => {
                let d = reference.sample(t);
                let a: JointVector = std::array::from_fn(|k| {
                    d.a[k] + gains.kd[k] * (d.v[k] - v[k]) + gains.kp[k] * (d.q[k] - q[k])
                });
                system.inverse(q, v, &a)
            }
        }
    }

    /// The reference trajectory, if the controller tracks one.
    pub fn reference(&self) -> Option<&Trajectory> {
        match self {
            Control::Pd { reference, .. } | Control::ComputedTorque { reference, .. } => Some(reference),
            _ => None,
        }
    }
}
