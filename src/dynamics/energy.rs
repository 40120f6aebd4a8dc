//! Kinetic and potential energy of the arm (Featherstone 2008, §2.13, eq. 2.72 and §9.4).
//!
//! `T = ½ Σ_b v_bᵀ I_b v_b` with body velocities from the RNEA forward pass (eq. 5.7), equal to
//! `½ q̇ᵀ M q̇`; `U = −Σ_b m_b gᵀ c_b` with `c_b` the centre of mass in the base frame (zero at
//! the base origin, Pinocchio's `computePotentialEnergy`).

use super::model::DynamicsModel;
use super::spatial::{Motion, Se3Ext};
use crate::math::Se3;
use crate::math::sincos::sin_cos;
use crate::model::{JointVector, N_JOINTS};

/// Kinetic energy \[J\] at `q` \[rad\], `v` \[rad/s\].
#[inline]
pub fn kinetic_energy(model: &DynamicsModel, q: &JointVector, v: &JointVector) -> f64 {
    let mut vel = Motion::zero();
    let mut t = 0.0;
    for i in 0..N_JOINTS {
        let (s, c) = sin_cos(q[i]);
        let x = model.x_parent_joint[i].then_rot_z(s, c);
        vel = x.motion_to_child(&vel);
        vel.angular.z += v[i];
        t += vel.dot(&model.inertias[i].mul_motion(&vel));
    }
    0.5 * t
}

/// Potential energy \[J\] in the model's gravity at `q` \[rad\]: `−Σ m_b gᵀ c_b`, zero when every
/// centre of mass is at the base origin.
#[inline]
pub fn potential_energy(model: &DynamicsModel, q: &JointVector) -> f64 {
    let mut x = Se3::identity();
    let mut u = 0.0;
    for i in 0..N_JOINTS {
        let (s, c) = sin_cos(q[i]);
        x = (x * model.x_parent_joint[i]).then_rot_z(s, c);
        let body = &model.bodies[i];
        u -= body.mass * model.gravity.dot(&x.transform_point(&body.com_in_joint));
    }
    u
}
