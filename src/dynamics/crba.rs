//! The joint-space mass matrix by the composite-rigid-body algorithm (Featherstone 2008, §6.2,
//! Table 6.2; spatial_v2 `HandC.m`), in body coordinates:
//!
//! ```text
//! i = 0..6:   X_i = X_T(i) · Rz(q_i),   I_i^c = I_i
//! i = 6..0:   I_λ^c += ᵏX*_i I_i^c ⁱX_λ                          (eq. 6.22)
//!             F = I_i^c S,   H_ii = Sᵀ F                          (eq. 6.24)
//!             j = i; while j > 0: F = ʲ⁻¹X*_j F, j = j − 1, H_ij = H_ji = Sᵀ F
//! ```
//!
//! With `S = [e_z; 0]`, `F = I S` is the third column of the spatial inertia and `Sᵀ F` is `n_z`.

use nalgebra::SMatrix;

use super::model::DynamicsModel;
use super::spatial::Se3Ext;
use crate::math::Se3;
use crate::model::{JointVector, N_JOINTS};

/// A 7×7 joint-space matrix (mass matrix \[kg·m²\], Coriolis matrix \[kg·m²/s\]).
pub type JointMatrix = SMatrix<f64, N_JOINTS, N_JOINTS>;

/// The symmetric positive-definite mass matrix `M(q)` \[kg·m²\] at `q` \[rad\], both triangles
/// filled.
#[inline]
pub fn mass_matrix(model: &DynamicsModel, q: &JointVector) -> JointMatrix {
    let mut x = [Se3::identity(); N_JOINTS];
    for i in 0..N_JOINTS {
        let (s, c) = q[i].sin_cos();
        x[i] = model.x_parent_joint[i].then_rot_z(s, c);
    }
    let mut m = JointMatrix::zeros();
    let mut composite = model.inertias[N_JOINTS - 1];
    for i in (0..N_JOINTS).rev() {
        let mut f = composite.mul_z();
        m[(i, i)] = f.angular.z;
        for j in (1..=i).rev() {
            f = x[j].force_to_parent(&f);
            m[(i, j - 1)] = f.angular.z;
            m[(j - 1, i)] = f.angular.z;
        }
        if i > 0 {
            let mut parent = model.inertias[i - 1];
            parent += composite.to_parent(&x[i]);
            composite = parent;
        }
    }
    m
}
