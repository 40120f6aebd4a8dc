//! Analysis of a 6×7 Jacobian through its singular value decomposition `J = U Σ Vᵀ`
//! (Golub & Van Loan 2013, §2.4 and §8.6; Yoshikawa 1985 for the manipulability measure).
//!
//! - Singular values `σ₁ ≥ … ≥ σ₆ ≥ 0`. They are invariant under a rotation of the rows' axes,
//!   so every frame a Jacobian is expressed in gives the same values. Units are mixed (the linear
//!   rows are in m/rad, the angular rows dimensionless), as for every Jacobian of this shape.
//! - Manipulability `w = √det(J Jᵀ) = σ₁ ⋯ σ₆` (Yoshikawa 1985), computed as the product, which
//!   is never NaN and is exactly zero only when a singular value is.
//! - Numerical rank: the number of `σᵢ > tol` with the LAPACK / NumPy `matrix_rank` tolerance
//!   [`rank_tolerance`] `= σ₁ · max(6, 7) · ε` (ε = 2.2e-16, so about 3e-15 for Baxter, whose σ₁
//!   is about 2).
//! - Condition number `σ₁ / σ₆` while the rank is 6, `None` (infinite) when it is not.
//! - `near_singular` when `σ₆` is below a threshold (default [`NEAR_SINGULAR_THRESHOLD`], the
//!   same value at which the damped inverse of [`velocity`](super::velocity) starts damping).
//! - Singular directions: column `i` of `U` is the twist direction the arm moves in with gain
//!   `σᵢ` when the joints move along column `i` of `V`; [`JacobianSvd::null_direction`] is a unit
//!   joint velocity that does not move the end-effector at all (the arm's self-motion).
//!
//! Everything is on fixed-size types; nothing allocates.

use nalgebra::{Matrix6, SMatrix, SVD, Vector6};

use super::jacobian::Jacobian;
use crate::model::{JointVector, N_JOINTS};

/// Below this smallest singular value a configuration is reported as near-singular (the
/// default; a request may choose another). The unit is that of the linear rows, m/rad: at
/// 0.04, a 1 cm/s end-effector speed in the worst direction needs about 0.25 rad/s. Baxter's
/// outstretched zero configuration (E1 = W1 = 0) has σ₆ = 0.024.
pub const NEAR_SINGULAR_THRESHOLD: f64 = 0.04;

/// Iteration cap of the SVD (it converges in far fewer for any finite 6×7 matrix).
const SVD_MAX_ITERATIONS: usize = 1000;

/// The singular value decomposition `J = U Σ Vᵀ` of a Jacobian, singular values descending.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JacobianSvd {
    /// `σ₁ ≥ … ≥ σ₆ ≥ 0`.
    pub singular_values: [f64; 6],
    /// Left singular vectors as columns (unit twists, rows `[vx, vy, vz, wx, wy, wz]` in the
    /// Jacobian's axes).
    pub u: Matrix6<f64>,
    /// Right singular vectors as columns (unit joint-velocity directions). The sign of each
    /// pair `(uᵢ, vᵢ)` is chosen so that the largest component of `vᵢ` is positive.
    pub v: SMatrix<f64, N_JOINTS, 6>,
}

impl JacobianSvd {
    /// The decomposition of `j`, or `None` when `j` holds a non-finite number.
    pub fn new(j: &Jacobian) -> Option<JacobianSvd> {
        if !j.iter().all(|x| x.is_finite()) {
            return None;
        }
        let svd = SVD::try_new(*j, true, true, f64::EPSILON, SVD_MAX_ITERATIONS)?;
        let mut u = svd.u?;
        let mut v = svd.v_t?.transpose();
        let s = svd.singular_values;
        for i in 0..6 {
            let col = v.column(i);
            let big = col.iter().fold(0.0f64, |m, &x| if x.abs() > m.abs() { x } else { m });
            if big < 0.0 {
                v.column_mut(i).neg_mut();
                u.column_mut(i).neg_mut();
            }
        }
        Some(JacobianSvd { singular_values: [s[0], s[1], s[2], s[3], s[4], s[5]], u, v })
    }

    /// The largest singular value.
    pub fn sigma_max(&self) -> f64 {
        self.singular_values[0]
    }

    /// The smallest singular value.
    pub fn sigma_min(&self) -> f64 {
        self.singular_values[5]
    }

    /// The rank tolerance of this decomposition, see [`rank_tolerance`].
    pub fn rank_tolerance(&self) -> f64 {
        rank_tolerance(self.sigma_max())
    }

    /// The number of singular values above [`rank_tolerance`].
    pub fn rank(&self) -> usize {
        let tol = self.rank_tolerance();
        self.singular_values.iter().filter(|&&s| s > tol).count()
    }

    /// A unit joint velocity orthogonal to every right singular vector, so `J · n = 0`: the
    /// self-motion direction of the redundant arm. Its sign makes its largest component positive.
    pub fn null_direction(&self) -> JointVector {
        // Project each unit joint vector onto the orthogonal complement of V and keep the
        // longest projection (at least 1/√7 of a unit long, so it is well conditioned).
        let mut best = [0.0; N_JOINTS];
        let mut best_norm = -1.0;
        for e in 0..N_JOINTS {
            let mut x = [0.0; N_JOINTS];
            x[e] = 1.0;
            for i in 0..6 {
                let vi = self.v.column(i);
                let d = vi[e];
                for k in 0..N_JOINTS {
                    x[k] -= d * vi[k];
                }
            }
            let n = x.iter().map(|a| a * a).sum::<f64>().sqrt();
            if n > best_norm {
                best_norm = n;
                best = x;
            }
        }
        // One more projection pass removes what rounding left of the row space.
        for i in 0..6 {
            let vi = self.v.column(i);
            let d: f64 = (0..N_JOINTS).map(|k| vi[k] * best[k]).sum();
            for k in 0..N_JOINTS {
                best[k] -= d * vi[k];
            }
        }
        let n = best.iter().map(|a| a * a).sum::<f64>().sqrt();
        let big = best.iter().fold(0.0f64, |m, &x| if x.abs() > m.abs() { x } else { m });
        let scale = if big < 0.0 { -1.0 / n } else { 1.0 / n };
        best.map(|x| x * scale)
    }
}

/// The rank tolerance `σ_max · max(6, 7) · ε` of LAPACK and NumPy's `matrix_rank`: singular
/// values at or below it are treated as zero.
pub fn rank_tolerance(sigma_max: f64) -> f64 {
    sigma_max * N_JOINTS as f64 * f64::EPSILON
}

/// What the singular values of a Jacobian say about the configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JacobianAnalysis {
    /// The decomposition itself (singular values and directions).
    pub svd: JacobianSvd,
    /// `√det(J Jᵀ) = σ₁ ⋯ σ₆` (Yoshikawa's measure; m³/rad³ for the three linear rows).
    pub manipulability: f64,
    /// `σ₁ / σ₆` while the rank is 6; `None` stands for infinity (rank deficient).
    pub condition_number: Option<f64>,
    /// The number of singular values above `rank_tolerance`.
    pub rank: usize,
    /// The tolerance used for `rank`, `σ₁ · 7 · ε`.
    pub rank_tolerance: f64,
    /// `σ₆ < near_singular_threshold`.
    pub near_singular: bool,
    /// The threshold `near_singular` was decided with (m/rad).
    pub near_singular_threshold: f64,
}

impl JacobianAnalysis {
    /// Analyses `j` with the near-singularity threshold `near_singular_threshold` (m/rad;
    /// usually [`NEAR_SINGULAR_THRESHOLD`]). `None` when `j` holds a non-finite number.
    pub fn new(j: &Jacobian, near_singular_threshold: f64) -> Option<JacobianAnalysis> {
        let svd = JacobianSvd::new(j)?;
        Some(Self::from_svd(svd, near_singular_threshold))
    }

    /// The analysis of an existing decomposition.
    pub fn from_svd(svd: JacobianSvd, near_singular_threshold: f64) -> JacobianAnalysis {
        let s = &svd.singular_values;
        let manipulability = s.iter().product();
        let rank = svd.rank();
        let condition_number = if rank == 6 { Some(s[0] / s[5]) } else { None };
        JacobianAnalysis {
            svd,
            manipulability,
            condition_number,
            rank,
            rank_tolerance: svd.rank_tolerance(),
            near_singular: s[5] < near_singular_threshold,
            near_singular_threshold,
        }
    }

    /// The singular values, largest first.
    pub fn singular_values(&self) -> Vector6<f64> {
        Vector6::from(self.svd.singular_values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::jacobian::ee_pose_and_jacobian;
    use crate::model::{KinematicModel, Robot};

    fn sample_jacobian() -> Jacobian {
        let robot = Robot::embedded();
        ee_pose_and_jacobian(
            robot.left.chain(KinematicModel::Urdf),
            &[0.3, -0.7, 1.1, 1.4, -0.6, 0.9, -1.3],
            None,
        )
        .1
    }

    #[test]
    fn decomposition_reproduces_the_jacobian() {
        let j = sample_jacobian();
        let svd = JacobianSvd::new(&j).unwrap();
        let sigma = Matrix6::from_diagonal(&Vector6::from(svd.singular_values));
        let back = svd.u * sigma * svd.v.transpose();
        assert!((back - j).abs().max() < 1e-14);
        assert!((svd.u.transpose() * svd.u - Matrix6::identity()).abs().max() < 1e-14);
        assert!((svd.v.transpose() * svd.v - Matrix6::identity()).abs().max() < 1e-14);
        assert!(svd.singular_values.windows(2).all(|w| w[0] >= w[1]));
    }

    #[test]
    fn manipulability_is_the_root_of_det_j_jt() {
        let j = sample_jacobian();
        let a = JacobianAnalysis::new(&j, NEAR_SINGULAR_THRESHOLD).unwrap();
        let det = (j * j.transpose()).determinant();
        assert!((a.manipulability - det.sqrt()).abs() < 1e-12 * det.sqrt().max(1e-3));
        assert_eq!(a.rank, 6);
        let s = a.svd.singular_values;
        assert_eq!(a.condition_number, Some(s[0] / s[5]));
    }

    #[test]
    fn null_direction_is_a_unit_self_motion() {
        let j = sample_jacobian();
        let n = JacobianSvd::new(&j).unwrap().null_direction();
        let nv = nalgebra::SVector::<f64, 7>::from(n);
        assert!((nv.norm() - 1.0).abs() < 1e-14);
        assert!((j * nv).norm() < 1e-14);
    }

    #[test]
    fn rank_deficient_matrix_is_reported_with_infinite_condition_number() {
        let mut j = sample_jacobian();
        // Make column 6 equal column 5 and column 4 equal column 3, and zero the wz row:
        // what remains spans at most 5 twist directions.
        for r in 0..6 {
            j[(r, 6)] = j[(r, 5)];
            j[(r, 4)] = j[(r, 3)];
        }
        for c in 0..7 {
            j[(5, c)] = 0.0;
        }
        let a = JacobianAnalysis::new(&j, NEAR_SINGULAR_THRESHOLD).unwrap();
        assert_eq!(a.rank, 5);
        assert_eq!(a.condition_number, None);
        assert!(a.near_singular);
        assert!(a.manipulability.is_finite() && a.manipulability < 1e-13);
        assert!(a.svd.singular_values.iter().all(|s| s.is_finite() && *s >= 0.0));
    }

    #[test]
    fn non_finite_jacobian_is_refused() {
        let mut j = sample_jacobian();
        j[(2, 3)] = f64::NAN;
        assert!(JacobianSvd::new(&j).is_none());
    }
}
