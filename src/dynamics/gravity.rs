//! Gravity torques `g(q)`: the RNEA of Featherstone (2008), §5.3, Table 5.1 at `q̇ = q̈ = 0`
//! (Pinocchio's `computeGeneralizedGravity`).
//!
//! With no motion, body `i`'s force is the weight of its subtree, so the recursion needs only
//! each subtree's mass `m_i^c` and first moment `h_i^c = Σ m_b (c_b − o_i)` in joint frame `i`:
//!
//! ```text
//! forward,  i = 0..6:  R_i = R_T(i) · Rz(q_i),   g_i = R_iᵀ g_λ          (gravity in frame i)
//! backward, i = 6..0:  τ_i = e_z · (h_i^c × (−g_i))
//!                      h_λ^c += R_i h_i^c + m_i^c p_i,  m_λ^c += m_i^c   (eq. 2.66, mass and h only)
//! ```

use super::model::DynamicsModel;
use crate::math::sincos::sin_cos;
use crate::math::{Mat3, Vec3};
use crate::model::{JointVector, N_JOINTS};

/// The torques \[N·m\] that hold the arm still at `q` \[rad\] against the model's gravity
/// (and the payload's weight).
#[inline]
pub fn gravity_torques(model: &DynamicsModel, q: &JointVector) -> JointVector {
    let mut r = [Mat3::identity(); N_JOINTS];
    let mut g = [Vec3::zeros(); N_JOINTS];
    let mut g_parent = model.gravity;
    for i in 0..N_JOINTS {
        let (s, c) = sin_cos(q[i]);
        r[i] = model.x_parent_joint[i].then_rot_z(s, c).rotation;
        g[i] = r[i].tr_mul(&g_parent);
        g_parent = g[i];
    }
    let mut tau = [0.0; N_JOINTS];
    let mut h = Vec3::zeros();
    let mut m = 0.0;
    for i in (0..N_JOINTS).rev() {
        h += model.inertias[i].h;
        m += model.inertias[i].mass;
        // e_z · (h × (−g)) = h_y g_x − h_x g_y.
        tau[i] = h.y * g[i].x - h.x * g[i].y;
        h = r[i] * h + model.x_parent_joint[i].translation * m;
    }
    tau
}
