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
//! As in Pinocchio, the inner loop is run column-block-wise: when the backward pass reaches
//! joint `i`, the forces of every column `k ≥ i` are held in frame `i`, row `i` of `H` is read off
//! them, and all of them move to the parent frame together (independent transforms).
//!
//! With `S = [e_z; 0]`, `F = I S` is the third column of the spatial inertia and `Sᵀ F` is `n_z`.

use nalgebra::SMatrix;

use super::model::DynamicsModel;
use super::spatial::{Force, Se3Ext};
use crate::math::Se3;
use crate::math::sincos::sin_cos;
use crate::model::{JointVector, N_JOINTS};

/// A 7×7 joint-space matrix (mass matrix \[kg·m²\], Coriolis matrix \[kg·m²/s\]).
pub type JointMatrix = SMatrix<f64, N_JOINTS, N_JOINTS>;

/// The symmetric positive-definite mass matrix `M(q)` \[kg·m²\] at `q` \[rad\], both triangles
/// filled.
#[inline]
pub fn mass_matrix(model: &DynamicsModel, q: &JointVector) -> JointMatrix {
    // M does not depend on q_0 (the whole arm turns with joint 0), so X_0 is never formed.
    let mut x = [Se3::identity(); N_JOINTS];
    for i in 1..N_JOINTS {
        let (s, c) = sin_cos(q[i]);
        x[i] = model.x_parent_joint[i].then_rot_z(s, c);
    }
    // f[k]: column k's force I_k^c S (k ≥ i), expressed in frame i as i walks back. All columns
    // of a subtree move to the parent frame together, so their transforms are independent.
    let mut f = [Force::default(); N_JOINTS];
    let mut m = JointMatrix::zeros();
    let mut composite = model.inertias[N_JOINTS - 1];
    for i in (1..N_JOINTS).rev() {
        f[i] = composite.mul_z();
        for k in i..N_JOINTS {
            m[(i, k)] = f[k].angular.z;
            m[(k, i)] = f[k].angular.z;
        }
        let xi = &x[i];
        if i > 1 {
            for fk in f[i..].iter_mut() {
                *fk = xi.force_to_parent(fk);
            }
            let mut parent = model.inertias[i - 1];
            parent += composite.to_parent(xi);
            composite = parent;
        } else {
            // Row 0 needs only the z moments in frame 0, and H_00 only I_0^c's zz entry.
            for k in 1..N_JOINTS {
                let v = xi.force_to_parent_nz(&f[k]);
                m[(0, k)] = v;
                m[(k, 0)] = v;
            }
            m[(0, 0)] = model.inertias[0].i_o[(2, 2)] + composite.to_parent_izz(xi);
        }
    }
    m
}
