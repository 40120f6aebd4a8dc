//! Inverse dynamics by the recursive Newton–Euler algorithm (Featherstone 2008, §5.3, Table 5.1;
//! spatial_v2 `ID.m`), in body (joint) coordinates:
//!
//! ```text
//! forward,  i = 0..6:  X_i  = X_T(i) · Rz(q_i)                       (pose of joint i in i−1)
//!                      v_i  = ⁱX_λ v_λ + S q̇_i                       (eq. 5.7)
//!                      a_i  = ⁱX_λ a_λ + S q̈_i + v_i × S q̇_i         (eq. 5.8, a_base = −g)
//!                      f_i  = I_i a_i + v_i ×* I_i v_i               (eq. 5.9)
//! backward, i = 6..0:  τ_i  = Sᵀ f_i,   f_λ += ᵏX*_i f_i             (eq. 5.10–5.11)
//! ```
//!
//! `S = [e_z; 0]` for every Baxter joint. Gravity enters as a fictitious base acceleration
//! `a_base = (0, −g)` (§5.3). Torques in N·m, inputs in rad, rad/s, rad/s².

use super::model::DynamicsModel;
use super::spatial::{Force, Motion, Se3Ext};
use crate::math::sincos::sin_cos;
use crate::math::{Se3, Vec3};
use crate::model::{JointVector, N_JOINTS};

/// `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)`: the joint torques \[N·m\] that produce accelerations `a`
/// \[rad/s²\] at positions `q` \[rad\] and velocities `v` \[rad/s\] under the model's gravity.
#[inline]
pub fn rnea(model: &DynamicsModel, q: &JointVector, v: &JointVector, a: &JointVector) -> JointVector {
    rnea_with_gravity(model, q, v, Some(a), &model.gravity)
}

/// `C(q, q̇) q̇ + g(q)`: the torques that hold the arm at zero acceleration \[N·m\]
/// (Pinocchio's `nonLinearEffects`).
#[inline]
pub fn nonlinear_effects(model: &DynamicsModel, q: &JointVector, v: &JointVector) -> JointVector {
    rnea_with_gravity(model, q, v, None, &model.gravity)
}

/// `C(q, q̇) q̇`: the Coriolis and centrifugal torques \[N·m\] (RNEA without gravity and with
/// zero acceleration).
#[inline]
pub fn coriolis_torques(model: &DynamicsModel, q: &JointVector, v: &JointVector) -> JointVector {
    rnea_with_gravity(model, q, v, None, &Vec3::zeros())
}

/// Table 5.1 with an explicit gravity vector (base frame) and optional accelerations.
#[inline(always)]
fn rnea_with_gravity(
    model: &DynamicsModel,
    q: &JointVector,
    v: &JointVector,
    a: Option<&JointVector>,
    gravity: &Vec3,
) -> JointVector {
    let mut x = [Se3::identity(); N_JOINTS];
    let mut f = [Force::default(); N_JOINTS];
    let mut v_parent = Motion::zero();
    let mut a_parent = Motion { angular: Vec3::zeros(), linear: -gravity };
    for i in 0..N_JOINTS {
        let (s, c) = sin_cos(q[i]);
        x[i] = model.x_parent_joint[i].then_rot_z(s, c);
        let mut vi = x[i].motion_to_child(&v_parent);
        vi.angular.z += v[i];
        let mut ai = x[i].motion_to_child(&a_parent) + vi.cross_z(v[i]);
        if let Some(a) = a {
            ai.angular.z += a[i];
        }
        let inertia = &model.inertias[i];
        f[i] = inertia.mul_motion(&ai) + vi.cross_force(&inertia.mul_motion(&vi));
        v_parent = vi;
        a_parent = ai;
    }
    let mut tau = [0.0; N_JOINTS];
    for i in (0..N_JOINTS).rev() {
        tau[i] = f[i].angular.z;
        if i > 0 {
            let up = x[i].force_to_parent(&f[i]);
            f[i - 1] += up;
        }
    }
    tau
}
