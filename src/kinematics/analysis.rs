//! Analysis of a 6×7 Jacobian through its singular value decomposition `J = U Σ Vᵀ`
//! (Golub & Van Loan 2013, §2.4 and §8.6; one-sided Jacobi after Hestenes 1958; Yoshikawa
//! 1985 for the manipulability measure).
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

use nalgebra::{Matrix6, SMatrix, Vector6};

use super::jacobian::Jacobian;
use crate::model::{JointVector, N_JOINTS};

/// Below this smallest singular value a configuration is reported as near-singular (the
/// default; a request may choose another). The unit is that of the linear rows, m/rad: at
/// 0.04, a 1 cm/s end-effector speed in the worst direction needs about 0.25 rad/s. Baxter's
/// outstretched zero configuration (E1 = W1 = 0) has σ₆ = 0.024.
pub const NEAR_SINGULAR_THRESHOLD: f64 = 0.04;

/// Sweep cap of the Jacobi SVD (it converges in 5 to 7 for the arm's Jacobians).
const JACOBI_MAX_SWEEPS: usize = 40;

/// The 15 pairs of six columns in 5 rounds of 3 disjoint pairs (a round-robin ordering;
/// Brent & Luk 1985).
const ROUND_ROBIN: [[(usize, usize); 3]; 5] = [
    [(0, 1), (2, 3), (4, 5)],
    [(0, 2), (1, 4), (3, 5)],
    [(0, 3), (1, 5), (2, 4)],
    [(0, 4), (1, 3), (2, 5)],
    [(0, 5), (1, 2), (3, 4)],
];

/// `(c, s)` of the plane rotation that makes two columns with squared norms `alpha`, `beta`
/// and dot product `gamma ≠ 0` orthogonal: `t = tan θ` is the smaller root of
/// `t² + 2ζt − 1 = 0`, `ζ = (β − α)/(2γ)` (Rutishauser's formulas).
#[inline(always)]
fn jacobi_rotation(alpha: f64, beta: f64, gamma: f64) -> (f64, f64) {
    let zeta = (beta - alpha) / (2.0 * gamma);
    let t = if zeta.abs() > 1e150 {
        0.5 / zeta
    } else {
        zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt())
    };
    let c = 1.0 / (1.0 + t * t).sqrt();
    (c, c * t)
}

/// `(‖a‖², ‖b‖², a·b)`.
#[inline(always)]
fn dots(a: &[f64; N_JOINTS], b: &[f64; N_JOINTS]) -> (f64, f64, f64) {
    let (mut aa, mut bb, mut ab) = (0.0, 0.0, 0.0);
    for k in 0..N_JOINTS {
        aa += a[k] * a[k];
        bb += b[k] * b[k];
        ab += a[k] * b[k];
    }
    (aa, bb, ab)
}

/// Columns `p`, `q` of `m` ← `(c·m_p − s·m_q, s·m_p + c·m_q)`.
#[inline(always)]
fn rotate<const N: usize>(m: &mut [[f64; N]; 6], p: usize, q: usize, c: f64, s: f64) {
    let (mp, mq) = (m[p], m[q]);
    for k in 0..N {
        m[p][k] = c * mp[k] - s * mq[k];
        m[q][k] = s * mp[k] + c * mq[k];
    }
}

/// A unit vector orthogonal to the given orthonormal vectors: the longest projection of a
/// coordinate axis onto their complement (at least 1/√7 long when fewer than 7 are given).
fn complement(vs: &[[f64; N_JOINTS]]) -> [f64; N_JOINTS] {
    let mut best = [0.0; N_JOINTS];
    let mut best_norm = -1.0;
    for e in 0..N_JOINTS {
        let mut x = [0.0; N_JOINTS];
        x[e] = 1.0;
        for _pass in 0..2 {
            for v in vs {
                let d: f64 = (0..N_JOINTS).map(|k| v[k] * x[k]).sum();
                for k in 0..N_JOINTS {
                    x[k] -= d * v[k];
                }
            }
        }
        let n = x.iter().map(|a| a * a).sum::<f64>().sqrt();
        if n > best_norm {
            best_norm = n;
            best = x;
        }
    }
    best.map(|a| a / best_norm)
}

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
    ///
    /// One-sided Jacobi (Hestenes 1958; Demmel & Veselić 1992) on the seven-long columns of
    /// `Jᵀ`: plane rotations `Jᵀ G₁ G₂ ⋯` make the six columns mutually orthogonal, so that
    /// `Jᵀ U = W` with `U = G₁ G₂ ⋯`; then `σᵢ = ‖wᵢ‖`, `vᵢ = wᵢ/σᵢ`, and `J = U Σ Vᵀ`. A pair is
    /// rotated while `|wₚ·w_q| > ε·‖wₚ‖‖w_q‖`, in a round-robin order, and sweeps stop when
    /// none is (quadratic convergence: 5 or 6 sweeps here; capped at 40). The small singular
    /// values come out with high relative accuracy, which matters near singularities.
    pub fn new(j: &Jacobian) -> Option<JacobianSvd> {
        if !j.iter().all(|x| x.is_finite()) {
            return None;
        }
        // w[i] = row i of J = column i of Jᵀ; u starts as the identity (columns).
        let mut w: [[f64; N_JOINTS]; 6] = std::array::from_fn(|i| std::array::from_fn(|k| j[(i, k)]));
        let mut u: [[f64; 6]; 6] =
            std::array::from_fn(|i| std::array::from_fn(|r| if r == i { 1.0 } else { 0.0 }));
        for _sweep in 0..JACOBI_MAX_SWEEPS {
            let mut rotated = false;
            // A round's three pairs are disjoint: their rotations are computed side by side
            // (independent dependency chains) and then applied.
            for round in &ROUND_ROBIN {
                let mut cs = [(1.0, 0.0); 3];
                for (m, &(p, q)) in round.iter().enumerate() {
                    let (alpha, beta, gamma) = dots(&w[p], &w[q]);
                    // Rotate while |γ| > ε·√(αβ) (squared to spare a square root).
                    if gamma * gamma > f64::EPSILON * f64::EPSILON * alpha * beta && gamma != 0.0 {
                        rotated = true;
                        cs[m] = jacobi_rotation(alpha, beta, gamma);
                    }
                }
                for (m, &(p, q)) in round.iter().enumerate() {
                    let (c, s) = cs[m];
                    if s != 0.0 {
                        rotate(&mut w, p, q, c, s);
                        rotate(&mut u, p, q, c, s);
                    }
                }
            }
            if !rotated {
                break;
            }
        }
        let norm = |x: &[f64; N_JOINTS]| x.iter().map(|a| a * a).sum::<f64>().sqrt();
        let mut sigma: [f64; 6] = std::array::from_fn(|i| norm(&w[i]));
        // Sort descending (insertion sort carrying the columns along).
        for i in 1..6 {
            let mut k = i;
            while k > 0 && sigma[k - 1] < sigma[k] {
                sigma.swap(k - 1, k);
                w.swap(k - 1, k);
                u.swap(k - 1, k);
                k -= 1;
            }
        }
        // Right singular vectors; those of (numerically) zero singular values are completed
        // to an orthonormal set by Gram–Schmidt.
        let tol = rank_tolerance(sigma[0]);
        let mut v = [[0.0; N_JOINTS]; 6];
        for i in 0..6 {
            let mut x = if sigma[i] > tol { w[i].map(|a| a / sigma[i]) } else { complement(&v[..i]) };
            for _pass in 0..2 {
                for prev in &v[..i] {
                    let d: f64 = (0..N_JOINTS).map(|k| prev[k] * x[k]).sum();
                    for k in 0..N_JOINTS {
                        x[k] -= d * prev[k];
                    }
                }
            }
            let n = norm(&x);
            v[i] = if n > 0.0 { x.map(|a| a / n) } else { complement(&v[..i]) };
        }
        let mut um = Matrix6::from_fn(|r, c| u[c][r]);
        let mut vm = SMatrix::<f64, N_JOINTS, 6>::from_fn(|r, c| v[c][r]);
        for i in 0..6 {
            let col = vm.column(i);
            let big = col.iter().fold(0.0f64, |m, &x| if x.abs() > m.abs() { x } else { m });
            if big < 0.0 {
                vm.column_mut(i).neg_mut();
                um.column_mut(i).neg_mut();
            }
        }
        Some(JacobianSvd { singular_values: sigma, u: um, v: vm })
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
        let vs: [[f64; N_JOINTS]; 6] = std::array::from_fn(|i| std::array::from_fn(|k| self.v[(k, i)]));
        let n = complement(&vs);
        let big = n.iter().fold(0.0f64, |m, &x| if x.abs() > m.abs() { x } else { m });
        if big < 0.0 { n.map(|x| -x) } else { n }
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

    #[test]
    fn jacobi_agrees_with_nalgebras_golub_kahan_svd() {
        let robot = Robot::embedded();
        for (n, arm) in [&robot.left, &robot.right].into_iter().enumerate() {
            for model in [KinematicModel::Urdf, KinematicModel::Dh] {
                for i in 0..100 {
                    let q: JointVector = std::array::from_fn(|k| {
                        let l = arm.limits[k];
                        l.lower + (l.upper - l.lower) * (((i * 7 + k + n) as f64 * 0.618_033_988_7).fract())
                    });
                    let (_, j) = ee_pose_and_jacobian(arm.chain(model), &q, None);
                    let ours = JacobianSvd::new(&j).unwrap();
                    let mut theirs: Vec<f64> = j.svd(false, false).singular_values.iter().copied().collect();
                    theirs.sort_by(|a, b| b.total_cmp(a));
                    for k in 0..6 {
                        assert!((ours.singular_values[k] - theirs[k]).abs() < 1e-13, "{i} {k}");
                    }
                    let sigma = Matrix6::from_diagonal(&Vector6::from(ours.singular_values));
                    assert!((ours.u * sigma * ours.v.transpose() - j).abs().max() < 1e-14);
                    assert!((ours.v.transpose() * ours.v - Matrix6::identity()).abs().max() < 1e-14);
                }
            }
        }
    }

    #[test]
    fn rank_deficient_decomposition_is_still_orthonormal() {
        let mut j = sample_jacobian();
        for r in 0..6 {
            j[(r, 1)] = 0.0;
            j[(r, 2)] = 0.0;
            j[(r, 3)] = 0.0;
        }
        // Four independent columns left: rank 4, two zero singular values.
        let svd = JacobianSvd::new(&j).unwrap();
        assert_eq!(svd.rank(), 4);
        let sigma = Matrix6::from_diagonal(&Vector6::from(svd.singular_values));
        assert!((svd.u * sigma * svd.v.transpose() - j).abs().max() < 1e-14);
        assert!((svd.v.transpose() * svd.v - Matrix6::identity()).abs().max() < 1e-14);
        assert!((svd.u.transpose() * svd.u - Matrix6::identity()).abs().max() < 1e-14);
        let n = nalgebra::SVector::<f64, 7>::from(svd.null_direction());
        assert!((j * n).norm() < 1e-14 && (n.norm() - 1.0).abs() < 1e-14);
    }
}
