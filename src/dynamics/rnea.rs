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

/// The torques along a path `q = f(s)` as `τ = a(s) s̈ + b(s) ṡ² + c(s)` \[N·m\], from one
/// pass over the joint frames (Pham & Pham 2018, §VI-B; the three RNEA calls
/// `a = RNEA₀(q, 0, f′)`, `b = RNEA₀(q, f′, f″)` without gravity and `c = g(q)`, sharing the
/// transforms `X_i`): `q` \[rad\], `dq = f′(s)` \[rad/rad\], `ddq = f″(s)` \[1/rad\].
///
/// Returns `[a, b, c]`. By linearity of Table 5.1 in `q̈` and in the base acceleration, `a`
/// and `c` are RNEA's at zero velocity with accelerations `S f′_i` and `−g` respectively;
/// `b` is RNEA's at velocity `f′` and acceleration `f″` without gravity.
#[inline]
pub fn path_coefficients(
    model: &DynamicsModel,
    q: &JointVector,
    dq: &JointVector,
    ddq: &JointVector,
) -> [JointVector; 3] {
    let mut x = [Se3::identity(); N_JOINTS];
    let mut f_a = [Force::default(); N_JOINTS];
    let mut f_b = [Force::default(); N_JOINTS];
    let mut f_c = [Force::default(); N_JOINTS];
    let mut acc_a = Motion::zero();
    let mut vel_b = Motion::zero();
    let mut acc_b = Motion::zero();
    let mut acc_c = Motion { angular: Vec3::zeros(), linear: -model.gravity };
    for i in 0..N_JOINTS {
        let (s, c) = sin_cos(q[i]);
        x[i] = model.x_parent_joint[i].then_rot_z(s, c);
        let inertia = &model.inertias[i];
        // a: zero velocity, acceleration S f′.
        acc_a = x[i].motion_to_child(&acc_a);
        acc_a.angular.z += dq[i];
        f_a[i] = inertia.mul_motion(&acc_a);
        // b: velocity f′, acceleration f″, no gravity.
        vel_b = x[i].motion_to_child(&vel_b);
        vel_b.angular.z += dq[i];
        acc_b = x[i].motion_to_child(&acc_b) + vel_b.cross_z(dq[i]);
        acc_b.angular.z += ddq[i];
        f_b[i] = inertia.mul_motion(&acc_b) + vel_b.cross_force(&inertia.mul_motion(&vel_b));
        // c: at rest under gravity (a fictitious base acceleration −g).
        acc_c = x[i].motion_to_child(&acc_c);
        f_c[i] = inertia.mul_motion(&acc_c);
    }
    let mut out = [[0.0; N_JOINTS]; 3];
    for i in (0..N_JOINTS).rev() {
        out[0][i] = f_a[i].angular.z;
        out[1][i] = f_b[i].angular.z;
        out[2][i] = f_c[i].angular.z;
        if i > 0 {
            let (ua, ub, uc) =
                (x[i].force_to_parent(&f_a[i]), x[i].force_to_parent(&f_b[i]), x[i].force_to_parent(&f_c[i]));
            f_a[i - 1] += ua;
            f_b[i - 1] += ub;
            f_c[i - 1] += uc;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::gravity_torques;
    use crate::model::Robot;

    /// One pass gives the three RNEA calls it replaces.
    #[test]
    fn path_coefficients_match_three_rnea_calls() {
        let arm = Robot::embedded().left;
        let model = DynamicsModel::new(&arm);
        let free = model.with_gravity(Vec3::zeros());
        let q = [0.3, -0.4, 0.2, 1.1, -0.7, 0.9, 0.5];
        let dq = [0.2, -0.5, 0.1, 0.6, 0.3, -0.4, 0.25];
        let ddq = [-0.3, 0.1, 0.7, -0.2, 0.05, 0.4, -0.6];
        let [a, b, c] = path_coefficients(&model, &q, &dq, &ddq);
        let a_ref = rnea(&free, &q, &[0.0; N_JOINTS], &dq);
        let b_ref = rnea(&free, &q, &dq, &ddq);
        let c_ref = gravity_torques(&model, &q);
        for k in 0..N_JOINTS {
            assert!((a[k] - a_ref[k]).abs() < 1e-12, "a[{k}]: {} vs {}", a[k], a_ref[k]);
            assert!((b[k] - b_ref[k]).abs() < 1e-12, "b[{k}]: {} vs {}", b[k], b_ref[k]);
            assert!((c[k] - c_ref[k]).abs() < 1e-10, "c[{k}]: {} vs {}", c[k], c_ref[k]);
        }
        // And τ = a s̈ + b ṡ² + c is the full RNEA along the path.
        let (sd, sdd) = (0.8, -1.3);
        let v: JointVector = std::array::from_fn(|k| dq[k] * sd);
        let acc: JointVector = std::array::from_fn(|k| dq[k] * sdd + ddq[k] * sd * sd);
        let tau = rnea(&model, &q, &v, &acc);
        for k in 0..N_JOINTS {
            let t = a[k] * sdd + b[k] * sd * sd + c[k];
            assert!((t - tau[k]).abs() < 1e-10, "τ[{k}]: {t} vs {}", tau[k]);
        }
    }
}
