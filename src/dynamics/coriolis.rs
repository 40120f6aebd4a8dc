//! The Coriolis matrix `C(q, q̇)` built from Christoffel symbols, so that `C q̇` are the Coriolis
//! and centrifugal torques and `Ṁ = C + Cᵀ` (Echeandia & Wensing 2021, "Numerical methods to
//! compute the Coriolis matrix and Christoffel symbols for rigid-body systems", Alg. 1; the
//! matrix Pinocchio's `computeCoriolisMatrix` returns). Spatial algebra as Featherstone (2008),
//! ch. 2; all quantities here are in the base frame, about its origin.
//!
//! With `M = Σ_b J_bᵀ I_b J_b`, the matrix `C = Σ_b J_bᵀ (I_b J̇_b + B_b J_b)` with
//! `B_b = ½ [(v_b ×*) I_b − I_b (v_b ×) + (I_b v_b) ×̄*]` (`(f ×̄*) v = v ×* f`) is the
//! Christoffel one. For a serial chain with composites `I_k^c = Σ_{b≥k} I_b`, `B_k^c = Σ_{b≥k} B_b`
//! and `Ṡ_j = v_j × S_j`:
//!
//! ```text
//! C_ij = Ṡ_jᵀ (I_i^c S_i) + S_jᵀ (B_i^cᵀ S_i)     for j < i
//! C_ij = S_iᵀ (I_j^c Ṡ_j + B_j^c S_j)             for j ≥ i
//! ```
//!
//! Writing the body momentum `(n_b, f_b) = I_b v_b`, `B_b = [[½(İ_O − [n_b]×), 0], [−[f_b]×, 0]]`
//! where `İ_O = [ω]× I_O − I_O [ω]× − [v]× [h]× − [h]× [v]×` is the rate of the body's rotational
//! inertia about the base origin, so `B_k^c` is one 3×3 matrix and one 3-vector per subtree.

use super::crba::JointMatrix;
use super::model::DynamicsModel;
use super::spatial::{Force, Motion, RigidInertia, skew};
use crate::math::sincos::sin_cos;
use crate::math::{Mat3, Se3, Vec3};
use crate::model::{JointVector, N_JOINTS};

/// The Christoffel-consistent Coriolis matrix \[kg·m²/s\] at `q` \[rad\], `v` \[rad/s\]:
/// `C(q, q̇) q̇` are the Coriolis and centrifugal torques and `Ṁ = C + Cᵀ`.
#[inline]
pub fn coriolis_matrix(model: &DynamicsModel, q: &JointVector, v: &JointVector) -> JointMatrix {
    let mut s = [Motion::zero(); N_JOINTS];
    let mut sd = [Motion::zero(); N_JOINTS];
    let mut inertia = [RigidInertia::zero(); N_JOINTS];
    let mut a_b = [Mat3::zeros(); N_JOINTS];
    let mut f_b = [Vec3::zeros(); N_JOINTS];
    let mut x = Se3::identity();
    let mut vel = Motion::zero();
    for i in 0..N_JOINTS {
        let (sn, cs) = sin_cos(q[i]);
        x = (x * model.x_parent_joint[i]).then_rot_z(sn, cs);
        let z: Vec3 = x.rotation.column(2).into();
        s[i] = Motion { angular: z, linear: x.translation.cross(&z) };
        vel.angular += z * v[i];
        vel.linear += s[i].linear * v[i];
        sd[i] = vel.cross_motion(&s[i]);
        let ib = model.inertias[i].to_parent(&x);
        let mom = ib.mul_motion(&vel);
        let wx = skew(&vel.angular);
        let vx = skew(&vel.linear);
        let hx = skew(&ib.h);
        let i_dot = wx * ib.i_o - ib.i_o * wx - vx * hx - hx * vx;
        a_b[i] = (i_dot - skew(&mom.angular)) * 0.5;
        f_b[i] = mom.linear;
        inertia[i] = ib;
    }
    // Composites, from the hand back to the shoulder.
    for i in (0..N_JOINTS - 1).rev() {
        let child = inertia[i + 1];
        inertia[i] += child;
        let a = a_b[i + 1];
        a_b[i] += a;
        let f = f_b[i + 1];
        f_b[i] += f;
    }
    let mut c = JointMatrix::zeros();
    for i in 0..N_JOINTS {
        let si = &s[i];
        let f_i: Force = inertia[i].mul_motion(si);
        let g_i = a_b[i].tr_mul(&si.angular) + f_b[i].cross(&si.linear);
        let h_i = inertia[i].mul_motion(&sd[i])
            + Force { angular: a_b[i] * si.angular, linear: -f_b[i].cross(&si.angular) };
        for j in 0..i {
            c[(i, j)] = sd[j].dot(&f_i) + s[j].angular.dot(&g_i);
        }
        for k in 0..=i {
            c[(k, i)] = s[k].dot(&h_i);
        }
    }
    c
}
