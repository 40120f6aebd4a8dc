//! Forward dynamics by the articulated-body algorithm (Featherstone 2008, §7.3, Table 7.1;
//! spatial_v2 `FDab.m`), in body coordinates:
//!
//! ```text
//! pass 1, i = 0..6:  X_i = X_T(i) · Rz(q_i),  v_i = ⁱX_λ v_λ + S q̇_i,  c_i = v_i × S q̇_i
//!                    I_i^A = I_i,  p_i^A = v_i ×* I_i v_i                        (eq. 7.34–7.35)
//! pass 2, i = 6..0:  U_i = I_i^A S,  D_i = Sᵀ U_i,  u_i = τ_i − Sᵀ p_i^A           (eq. 7.43–7.45)
//!                    I^a = I_i^A − U_i U_iᵀ / D_i,  p^a = p_i^A + I^a c_i + U_i u_i / D_i
//!                    I_λ^A += ᵏX*_i I^a ⁱX_λ,  p_λ^A += ᵏX*_i p^a                (eq. 7.46–7.47)
//! pass 3, i = 0..6:  a' = ⁱX_λ a_λ + c_i,  q̈_i = (u_i − U_iᵀ a') / D_i,  a_i = a' + S q̈_i
//! ```
//!
//! Gravity enters as the base acceleration `a_base = (0, −g)`. `S = [e_z; 0]`, so `U_i` is the
//! third column of `I_i^A` and `D_i` its (2, 2) entry.

use super::model::DynamicsModel;
use super::spatial::{ArticulatedInertia, Force, Motion, Se3Ext};
use crate::math::sincos::sin_cos;
use crate::math::{Se3, Vec3};
use crate::model::{JointVector, N_JOINTS};

/// The joint accelerations `q̈` \[rad/s²\] that torques `tau` \[N·m\] produce at positions `q`
/// \[rad\] and velocities `v` \[rad/s\] under the model's gravity: `M q̈ + C q̇ + g = τ`.
///
/// The model's mass matrix is positive definite (every body of a Baxter arm has rotational
/// inertia), so every `D_i` is positive and the result is finite for finite inputs.
#[inline]
pub fn aba(model: &DynamicsModel, q: &JointVector, v: &JointVector, tau: &JointVector) -> JointVector {
    let mut x = [Se3::identity(); N_JOINTS];
    let mut c = [Motion::zero(); N_JOINTS];
    let mut ia = [ArticulatedInertia::from_rigid(&model.inertias[0]); N_JOINTS];
    let mut pa = [Force::default(); N_JOINTS];
    let mut v_parent = Motion::zero();
    for i in 0..N_JOINTS {
        let (s, co) = sin_cos(q[i]);
        x[i] = model.x_parent_joint[i].then_rot_z(s, co);
        let mut vi = x[i].motion_to_child(&v_parent);
        vi.angular.z += v[i];
        c[i] = vi.cross_z(v[i]);
        let inertia = &model.inertias[i];
        ia[i] = ArticulatedInertia::from_rigid(inertia);
        pa[i] = vi.cross_force(&inertia.mul_motion(&vi));
        v_parent = vi;
    }

    let mut u = [Force::default(); N_JOINTS];
    let mut inv_d = [0.0; N_JOINTS];
    let mut uu = [0.0; N_JOINTS];
    for i in (0..N_JOINTS).rev() {
        u[i] = ia[i].mul_z();
        inv_d[i] = 1.0 / u[i].angular.z;
        uu[i] = tau[i] - pa[i].angular.z;
        if i > 0 {
            let i_small = ia[i].minus_rank_one(&u[i], inv_d[i]);
            let p_small = pa[i] + i_small.mul_motion(&c[i]) + u[i] * (uu[i] * inv_d[i]);
            let up = i_small.to_parent(&x[i]);
            ia[i - 1] += up;
            let pf = x[i].force_to_parent(&p_small);
            pa[i - 1] += pf;
        }
    }

    let mut qdd = [0.0; N_JOINTS];
    let mut a_parent = Motion { angular: Vec3::zeros(), linear: -model.gravity };
    for i in 0..N_JOINTS {
        let mut ai = x[i].motion_to_child(&a_parent) + c[i];
        qdd[i] = (uu[i] - ai.dot(&u[i])) * inv_d[i];
        ai.angular.z += qdd[i];
        a_parent = ai;
    }
    qdd
}
