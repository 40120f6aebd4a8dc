//! The seed paper's dynamic model: massless links, one point mass per link, equations of motion
//! from the Euler–Lagrange equations (Spong, Hutchinson & Vidyasagar 2006, §7.1–7.3; Siciliano
//! et al. 2009, §7.1–7.2). It shares no code with the rigid-body algorithms.
//!
//! Point mass `b` (mass `m_b`, on link `k(b)`) sits at `p_b(q)` in the base frame. Its point
//! Jacobian has columns `a_j = z_j × (p_b − o_j)` for joints `j ≤ k(b)` (joint axis `z_j` through
//! `o_j`) and zero past it; the second derivatives are `∂a_j/∂q_l = z_min × (z_max × (p_b − o_max))`
//! with `min, max` of `(j, l)`, both `≤ k(b)`. Then, with `T = ½ Σ m_b |ṗ_b|²` and
//! `U = −Σ m_b gᵀ p_b`:
//!
//! ```text
//! M_ij      = Σ_b m_b a_iᵀ a_j                                    (eq. 7.47 of Spong et al.)
//! ∂M_ij/∂q_l = Σ_b m_b (∂a_i/∂q_lᵀ a_j + a_iᵀ ∂a_j/∂q_l)
//! Γ_ijl     = ½ (∂M_ij/∂q_l + ∂M_il/∂q_j − ∂M_jl/∂q_i)            (Christoffel symbols, eq. 7.59)
//! C_ij      = Σ_l Γ_ijl q̇_l,     g_i = ∂U/∂q_i = −Σ_b m_b gᵀ a_i
//! ```
//!
//! so that `τ = M q̈ + C q̇ + g`. By default the masses sit at each link's centre of mass
//! ([`MassPlacement::CenterOfMass`]); the paper puts them at the end of each link, the next joint's
//! origin (the hand origin for W2: [`MassPlacement::LinkEnd`]). A payload becomes one more point mass
//! at its own centre of mass (its rotational inertia is ignored, as the model has none).

use nalgebra::Cholesky;

use super::crba::JointMatrix;
use super::model::{Payload, PayloadError};
use crate::math::{Se3, Vec3};
use crate::model::{Arm, JointVector, N_JOINTS};

/// Where each link's point mass sits.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum MassPlacement {
    /// At the link's centre of mass (its URDF inertial origin).
    #[default]
    CenterOfMass,
    /// At the end of the link: the next joint's origin, the hand origin for W2 (the seed paper).
    LinkEnd,
}

/// One point mass fixed to a link.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointMass {
    /// The link (joint index) it is fixed to.
    pub link: usize,
    /// Mass \[kg\].
    pub mass: f64,
    /// Position in the link's joint frame \[m\].
    pub p_joint: Vec3,
}

/// The most point masses a model holds: one per link and one payload.
pub const MAX_POINTS: usize = N_JOINTS + 1;

/// The point-mass model of one arm.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointMassModel {
    /// Joint frame `k` at `q_k = 0` in joint frame `k − 1` (joint 0: in the base frame).
    pub x_parent_joint: [Se3; N_JOINTS],
    /// The point masses; the first `count` are used.
    pub points: [PointMass; MAX_POINTS],
    /// How many of `points` are used.
    pub count: usize,
    /// Gravitational acceleration in the base frame \[m/s²\].
    pub gravity: Vec3,
}

/// `M`, `C` and `g` of the point-mass model at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointMassTerms {
    /// Mass matrix \[kg·m²\].
    pub mass_matrix: JointMatrix,
    /// Christoffel Coriolis matrix \[kg·m²/s\].
    pub coriolis_matrix: JointMatrix,
    /// Gravity torques \[N·m\].
    pub gravity_torques: JointVector,
    /// Potential energy `−Σ m gᵀ p` \[J\].
    pub potential_energy: f64,
}

/// Forward dynamics of the point-mass model is undefined where its mass matrix is singular
/// (a joint that moves no point mass, e.g. W2 with the masses at the link ends).
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("the point-mass model's mass matrix is singular at this configuration (joint {0} moves no mass)")]
pub struct SingularMassMatrix(pub usize);

impl PointMassModel {
    /// The point masses of `arm`'s links (URDF masses), placed as `placement` says, in `gravity`
    /// \[m/s², base frame\], with an optional payload point mass on the hand.
    pub fn new(
        arm: &Arm,
        placement: MassPlacement,
        gravity: Vec3,
        payload: Option<&Payload>,
    ) -> Result<Self, PayloadError> {
        let chain = &arm.urdf_chain;
        let mut points = [PointMass { link: 0, mass: 0.0, p_joint: Vec3::zeros() }; MAX_POINTS];
        for k in 0..N_JOINTS {
            let p_joint = match placement {
                MassPlacement::CenterOfMass => arm.bodies[k].com_in_joint,
                MassPlacement::LinkEnd if k + 1 < N_JOINTS => chain.x_parent_joint[k + 1].translation,
                MassPlacement::LinkEnd => chain.x_w2_hand.translation,
            };
            points[k] = PointMass { link: k, mass: arm.bodies[k].mass, p_joint };
        }
        let mut count = N_JOINTS;
        if let Some(p) = payload {
            p.validate()?;
            points[count] = PointMass {
                link: N_JOINTS - 1,
                mass: p.mass,
                p_joint: chain.x_w2_hand.transform_point(&p.com_in_hand),
            };
            count += 1;
        }
        Ok(Self { x_parent_joint: chain.x_parent_joint, points, count, gravity })
    }

    /// The positions of every point mass in the base frame at `q` \[rad\], and each joint's axis
    /// and origin there.
    fn kinematics(&self, q: &JointVector) -> ([Vec3; N_JOINTS], [Vec3; N_JOINTS], [Vec3; MAX_POINTS]) {
        let mut z = [Vec3::zeros(); N_JOINTS];
        let mut o = [Vec3::zeros(); N_JOINTS];
        let mut x_base_joint = [Se3::identity(); N_JOINTS];
        let mut x = Se3::identity();
        for k in 0..N_JOINTS {
            x = x * self.x_parent_joint[k] * Se3::rot_z(q[k]);
            x_base_joint[k] = x;
            z[k] = x.rotation.column(2).into();
            o[k] = x.translation;
        }
        let mut p = [Vec3::zeros(); MAX_POINTS];
        for b in 0..self.count {
            p[b] = x_base_joint[self.points[b].link].transform_point(&self.points[b].p_joint);
        }
        (z, o, p)
    }

    /// `M`, `C` (from the analytic `∂M/∂q` by Christoffel symbols) and `g` at `q` \[rad\],
    /// `v` \[rad/s\].
    pub fn terms(&self, q: &JointVector, v: &JointVector) -> PointMassTerms {
        let (z, o, p) = self.kinematics(q);
        let mut m = JointMatrix::zeros();
        // dm[l][(i, j)] = ∂M_ij/∂q_l.
        let mut dm = [JointMatrix::zeros(); N_JOINTS];
        let mut g = [0.0; N_JOINTS];
        let mut potential = 0.0;
        for b in 0..self.count {
            let pm = &self.points[b];
            let n = pm.link + 1;
            // First and second derivatives of p_b.
            let mut a = [Vec3::zeros(); N_JOINTS];
            for j in 0..n {
                a[j] = z[j].cross(&(p[b] - o[j]));
            }
            let mut aa = [[Vec3::zeros(); N_JOINTS]; N_JOINTS];
            for j in 0..n {
                for l in j..n {
                    let d = z[j].cross(&z[l].cross(&(p[b] - o[l])));
                    aa[j][l] = d;
                    aa[l][j] = d;
                }
            }
            for i in 0..n {
                g[i] -= pm.mass * self.gravity.dot(&a[i]);
                for j in 0..n {
                    m[(i, j)] += pm.mass * a[i].dot(&a[j]);
                    for l in 0..n {
                        dm[l][(i, j)] += pm.mass * (aa[i][l].dot(&a[j]) + a[i].dot(&aa[j][l]));
                    }
                }
            }
            potential -= pm.mass * self.gravity.dot(&p[b]);
        }
        let mut c = JointMatrix::zeros();
        for i in 0..N_JOINTS {
            for j in 0..N_JOINTS {
                let mut s = 0.0;
                for l in 0..N_JOINTS {
                    let gamma = 0.5 * (dm[l][(i, j)] + dm[j][(i, l)] - dm[i][(j, l)]);
                    s += gamma * v[l];
                }
                c[(i, j)] = s;
            }
        }
        PointMassTerms { mass_matrix: m, coriolis_matrix: c, gravity_torques: g, potential_energy: potential }
    }

    /// Inverse dynamics `τ = M q̈ + C q̇ + g` \[N·m\].
    pub fn inverse_dynamics(&self, q: &JointVector, v: &JointVector, a: &JointVector) -> JointVector {
        self.terms(q, v).inverse_dynamics(v, a)
    }

    /// Forward dynamics `q̈ = M⁻¹ (τ − C q̇ − g)` \[rad/s²\]; fails where `M` is singular.
    pub fn forward_dynamics(
        &self,
        q: &JointVector,
        v: &JointVector,
        tau: &JointVector,
    ) -> Result<JointVector, SingularMassMatrix> {
        self.terms(q, v).forward_dynamics(v, tau)
    }
}

impl PointMassTerms {
    /// `C q̇` \[N·m\] for the velocities `v` the terms were computed with.
    pub fn coriolis_torques(&self, v: &JointVector) -> JointVector {
        std::array::from_fn(|i| (0..N_JOINTS).map(|j| self.coriolis_matrix[(i, j)] * v[j]).sum())
    }

    /// Kinetic energy `½ q̇ᵀ M q̇` \[J\].
    pub fn kinetic_energy(&self, v: &JointVector) -> f64 {
        let mut t = 0.0;
        for i in 0..N_JOINTS {
            for j in 0..N_JOINTS {
                t += v[i] * self.mass_matrix[(i, j)] * v[j];
            }
        }
        0.5 * t
    }

    /// `τ = M q̈ + C q̇ + g` \[N·m\] (`v` as the terms were computed with).
    pub fn inverse_dynamics(&self, v: &JointVector, a: &JointVector) -> JointVector {
        let cv = self.coriolis_torques(v);
        std::array::from_fn(|i| {
            (0..N_JOINTS).map(|j| self.mass_matrix[(i, j)] * a[j]).sum::<f64>()
                + cv[i]
                + self.gravity_torques[i]
        })
    }

    /// `q̈ = M⁻¹ (τ − C q̇ − g)` \[rad/s²\]; fails where `M` is singular.
    pub fn forward_dynamics(
        &self,
        v: &JointVector,
        tau: &JointVector,
    ) -> Result<JointVector, SingularMassMatrix> {
        check_definite(&self.mass_matrix)?;
        let cv = self.coriolis_torques(v);
        let rhs =
            nalgebra::SVector::<f64, N_JOINTS>::from_fn(|i, _| tau[i] - cv[i] - self.gravity_torques[i]);
        let chol = Cholesky::new(self.mass_matrix).ok_or(SingularMassMatrix(N_JOINTS - 1))?;
        let x = chol.solve(&rhs);
        Ok(std::array::from_fn(|i| x[i]))
    }
}

/// Refuses a mass matrix whose LDLᵀ pivots fall below 1e-10 of its largest diagonal entry.
fn check_definite(m: &JointMatrix) -> Result<(), SingularMassMatrix> {
    let scale = (0..N_JOINTS).map(|i| m[(i, i)]).fold(0.0, f64::max);
    let mut l = *m;
    for k in 0..N_JOINTS {
        let pivot = l[(k, k)];
        if pivot.is_nan() || pivot <= 1e-10 * scale {
            return Err(SingularMassMatrix(k));
        }
        for i in (k + 1)..N_JOINTS {
            let f = l[(i, k)] / pivot;
            for j in (k + 1)..N_JOINTS {
                l[(i, j)] -= f * l[(k, j)];
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Robot;

    fn state() -> (JointVector, JointVector) {
        ([0.3, -0.6, 0.9, 1.2, -0.4, 0.8, 0.5], [0.5, -1.0, 0.7, 1.3, -0.9, 1.5, -0.6])
    }

    #[test]
    fn derivative_of_m_matches_central_differences_and_mdot_minus_2c_is_skew() {
        let robot = Robot::embedded();
        for placement in [MassPlacement::CenterOfMass, MassPlacement::LinkEnd] {
            let model =
                PointMassModel::new(&robot.left, placement, Vec3::new(0.0, 0.0, -9.81), None).unwrap();
            let (q, v) = state();
            let h = 1e-6;
            let qp: JointVector = std::array::from_fn(|i| q[i] + h * v[i]);
            let qm: JointVector = std::array::from_fn(|i| q[i] - h * v[i]);
            let m_dot = (model.terms(&qp, &v).mass_matrix - model.terms(&qm, &v).mass_matrix) / (2.0 * h);
            let c = model.terms(&q, &v).coriolis_matrix;
            assert!((m_dot - c - c.transpose()).abs().max() < 1e-8);
            let s = m_dot - c * 2.0;
            assert!((s + s.transpose()).abs().max() < 1e-8);
        }
    }

    #[test]
    fn gravity_is_the_gradient_of_the_potential() {
        let robot = Robot::embedded();
        let model =
            PointMassModel::new(&robot.right, MassPlacement::LinkEnd, Vec3::new(0.3, -1.0, -9.5), None)
                .unwrap();
        let (q, v) = state();
        let t = model.terms(&q, &v);
        for i in 0..N_JOINTS {
            let (mut qp, mut qm) = (q, q);
            qp[i] += 1e-6;
            qm[i] -= 1e-6;
            let d = (model.terms(&qp, &v).potential_energy - model.terms(&qm, &v).potential_energy) / 2e-6;
            assert!((d - t.gravity_torques[i]).abs() < 1e-7, "joint {i}");
        }
    }

    #[test]
    fn forward_inverts_inverse_and_link_end_w2_is_singular() {
        let robot = Robot::embedded();
        let (q, v) = state();
        let a = [1.0, -2.0, 0.5, 0.3, -1.0, 2.0, 0.7];
        let com =
            PointMassModel::new(&robot.left, MassPlacement::CenterOfMass, Vec3::new(0.0, 0.0, -9.81), None)
                .unwrap();
        let tau = com.inverse_dynamics(&q, &v, &a);
        let back = com.forward_dynamics(&q, &v, &tau).unwrap();
        for i in 0..N_JOINTS {
            assert!((back[i] - a[i]).abs() < 1e-6 * (1.0 + a[i].abs()), "joint {i}");
        }
        let end = PointMassModel::new(&robot.left, MassPlacement::LinkEnd, Vec3::new(0.0, 0.0, -9.81), None)
            .unwrap();
        assert!(end.forward_dynamics(&q, &v, &tau).is_err());
    }
}
