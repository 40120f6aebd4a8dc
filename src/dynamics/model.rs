//! The rigid-body model the dynamics algorithms read: joint placements, link inertias, gravity
//! and an optional payload on the hand.
//!
//! A [`DynamicsModel`] is built from an immutable [`Arm`] (cheaply, on the stack, with no heap
//! allocation) and never changes inside an algorithm, like Pinocchio's `Model`: every algorithm
//! reads `(model, q, v, …)` and returns its result by value.

use super::spatial::RigidInertia;
use crate::math::{Mat3, Se3, Vec3};
use crate::model::{Arm, BodyInertia, N_JOINTS};

/// The default gravity: 9.81 m/s² down the base frame's z axis \[m/s²\].
pub const DEFAULT_GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// A load rigidly attached to the hand: its mass, centre of mass in the hand frame and,
/// optionally, its rotational inertia about that centre (hand-frame axes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Payload {
    /// Mass \[kg\], at least zero.
    pub mass: f64,
    /// Centre of mass in the hand frame \[m\].
    pub com_in_hand: Vec3,
    /// Rotational inertia about the centre of mass, hand-frame axes \[kg·m²\]; `None` is a point
    /// mass.
    pub inertia_about_com: Option<Mat3>,
}

/// Why a payload is not physical.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum PayloadError {
    /// A number is NaN or infinite.
    #[error("the payload's {0} must be finite")]
    NotFinite(&'static str),
    /// The mass is below zero.
    #[error("the payload mass must not be negative (got {0} kg)")]
    NegativeMass(f64),
    /// The inertia matrix is not symmetric.
    #[error("the payload inertia must be symmetric")]
    NotSymmetric,
    /// The inertia matrix has a negative eigenvalue.
    #[error("the payload inertia must be positive semi-definite (smallest principal moment {0} kg·m²)")]
    NotPositiveSemidefinite(f64),
    /// The principal moments violate `I₁ + I₂ ≥ I₃`.
    #[error(
        "the payload's principal moments of inertia must satisfy the triangle inequality \
         (I1 + I2 >= I3; got {0}, {1}, {2} kg·m²)"
    )]
    TriangleInequality(f64, f64, f64),
    /// A massless payload cannot have rotational inertia.
    #[error("a payload without mass cannot have rotational inertia")]
    InertiaWithoutMass,
}

impl Payload {
    /// Checks that the payload is a physical rigid body: finite numbers, mass ≥ 0, and an
    /// inertia that is symmetric, positive semi-definite and whose principal moments satisfy the
    /// triangle inequality (each at most the sum of the other two), with a 1e-9 relative slack.
    pub fn validate(&self) -> Result<(), PayloadError> {
        if !self.mass.is_finite() {
            return Err(PayloadError::NotFinite("mass"));
        }
        if !self.com_in_hand.iter().all(|v| v.is_finite()) {
            return Err(PayloadError::NotFinite("center_of_mass"));
        }
        if self.mass < 0.0 {
            return Err(PayloadError::NegativeMass(self.mass));
        }
        let Some(i) = self.inertia_about_com else { return Ok(()) };
        if !i.iter().all(|v| v.is_finite()) {
            return Err(PayloadError::NotFinite("inertia"));
        }
        let scale = i.abs().max();
        let tol = 1e-9 * scale + 1e-15;
        if (i - i.transpose()).abs().max() > tol {
            return Err(PayloadError::NotSymmetric);
        }
        if scale == 0.0 {
            return Ok(());
        }
        if self.mass == 0.0 {
            return Err(PayloadError::InertiaWithoutMass);
        }
        let sym = (i + i.transpose()) * 0.5;
        let mut e: [f64; 3] = sym.symmetric_eigenvalues().into();
        e.sort_by(f64::total_cmp);
        if e[0] < -tol {
            return Err(PayloadError::NotPositiveSemidefinite(e[0]));
        }
        if e[0] + e[1] < e[2] - tol {
            return Err(PayloadError::TriangleInequality(e[0], e[1], e[2]));
        }
        Ok(())
    }

    /// The payload's mass properties in the W2 joint frame, given the hand's pose there.
    pub fn in_w2_frame(&self, x_w2_hand: &Se3) -> BodyInertia {
        BodyInertia {
            mass: self.mass,
            com_in_joint: self.com_in_hand,
            inertia_about_com: self.inertia_about_com.unwrap_or_else(Mat3::zeros),
        }
        .transformed(x_w2_hand)
    }
}

/// The model of one arm for the dynamics algorithms (Pinocchio's `Model`).
///
/// Body `k` is joint `k`'s child link with everything rigidly attached to it, in joint frame
/// `k`; the payload, if any, is merged into body 6 (W2). All frames follow [`crate::model::Chain`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DynamicsModel {
    /// Joint frame `k` at `q_k = 0` in joint frame `k − 1` (joint 0: in the base frame).
    pub x_parent_joint: [Se3; N_JOINTS],
    /// The hand frame in the W2 joint frame.
    pub x_w2_hand: Se3,
    /// Mass properties of each body in its joint frame (centre of mass, inertia about it).
    pub bodies: [BodyInertia; N_JOINTS],
    /// The same bodies as spatial inertias about their joint frame's origin.
    pub inertias: [RigidInertia; N_JOINTS],
    /// Gravitational acceleration in the base frame \[m/s²\].
    pub gravity: Vec3,
}

impl DynamicsModel {
    /// The URDF model of `arm` with the default gravity and no payload.
    pub fn new(arm: &Arm) -> Self {
        let bodies = arm.bodies;
        Self {
            x_parent_joint: arm.urdf_chain.x_parent_joint,
            x_w2_hand: arm.urdf_chain.x_w2_hand,
            bodies,
            inertias: std::array::from_fn(|k| {
                RigidInertia::from_com(bodies[k].mass, &bodies[k].com_in_joint, &bodies[k].inertia_about_com)
            }),
            gravity: Vec3::from(DEFAULT_GRAVITY),
        }
    }

    /// The same model under another gravity vector \[m/s², base frame\].
    pub fn with_gravity(mut self, gravity: Vec3) -> Self {
        self.gravity = gravity;
        self
    }

    /// The same model carrying `payload` on the hand (merged into the W2 body). Fails when the
    /// payload is not physical.
    pub fn with_payload(mut self, payload: &Payload) -> Result<Self, PayloadError> {
        payload.validate()?;
        let last = N_JOINTS - 1;
        let body = self.bodies[last].merged(&payload.in_w2_frame(&self.x_w2_hand));
        self.bodies[last] = body;
        self.inertias[last] = RigidInertia::from_com(body.mass, &body.com_in_joint, &body.inertia_about_com);
        Ok(self)
    }

    /// Total moving mass \[kg\].
    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Robot;

    fn payload(mass: f64, inertia: Option<Mat3>) -> Payload {
        Payload { mass, com_in_hand: Vec3::new(0.0, 0.01, 0.05), inertia_about_com: inertia }
    }

    #[test]
    fn non_physical_payloads_are_refused() {
        assert_eq!(payload(-0.1, None).validate(), Err(PayloadError::NegativeMass(-0.1)));
        assert!(matches!(payload(f64::NAN, None).validate(), Err(PayloadError::NotFinite(_))));
        let asym = Mat3::new(1e-3, 2e-4, 0.0, 0.0, 1e-3, 0.0, 0.0, 0.0, 1e-3);
        assert_eq!(payload(1.0, Some(asym)).validate(), Err(PayloadError::NotSymmetric));
        let neg = Mat3::from_diagonal(&Vec3::new(1e-3, -1e-4, 1e-3));
        assert!(matches!(payload(1.0, Some(neg)).validate(), Err(PayloadError::NotPositiveSemidefinite(_))));
        let tri = Mat3::from_diagonal(&Vec3::new(1e-3, 1e-3, 3e-3));
        assert!(matches!(payload(1.0, Some(tri)).validate(), Err(PayloadError::TriangleInequality(..))));
        let rod = Mat3::from_diagonal(&Vec3::new(1e-3, 1e-3, 0.0));
        assert_eq!(payload(1.0, Some(rod)).validate(), Ok(()));
        assert_eq!(payload(0.0, Some(rod)).validate(), Err(PayloadError::InertiaWithoutMass));
        assert_eq!(payload(0.0, None).validate(), Ok(()));
    }

    #[test]
    fn payload_adds_its_mass_to_the_last_body() {
        let robot = Robot::embedded();
        let base = DynamicsModel::new(&robot.left);
        let p = payload(1.5, Some(Mat3::from_diagonal(&Vec3::new(2e-3, 2e-3, 1e-3))));
        let loaded = base.with_payload(&p).unwrap();
        assert!((loaded.total_mass() - base.total_mass() - 1.5).abs() < 1e-12);
        assert_eq!(loaded.bodies[..6], base.bodies[..6]);
        // The combined centre of mass is the weighted mean, the payload's taken through the hand.
        let b = base.bodies[6];
        let c_p = base.x_w2_hand.transform_point(&p.com_in_hand);
        let c = (b.com_in_joint * b.mass + c_p * 1.5) / (b.mass + 1.5);
        assert!((loaded.bodies[6].com_in_joint - c).norm() < 1e-14);
    }
}
