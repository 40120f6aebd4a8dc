//! Velocity kinematics of the end-effector (Siciliano et al. 2009, §3.5 and §3.9; Whitney 1969):
//! forward `V = J q̇`, and the inverse problem `q̇` for a wanted twist `V` solved through the
//! singular value decomposition `J = U Σ Vᵀ` of [`analysis`](super::analysis).
//!
//! - `PseudoInverse` is the Moore–Penrose solution `q̇ = J⁺ V = Σᵢ (1/σᵢ) vᵢ uᵢᵀ V` (singular
//!   values at or below the rank tolerance count as zero): among all joint velocities that
//!   achieve the least-squares best twist it has the smallest norm (Whitney 1969).
//! - `Damped` is damped least squares, `q̇ = Jᵀ (J Jᵀ + λ² I)⁻¹ V = Σᵢ σᵢ/(σᵢ² + λ²) vᵢ uᵢᵀ V`
//!   (Nakamura & Hanafusa 1986; Wampler 1986), with the damping raised smoothly only near a
//!   singularity by the schedule of Chiaverini, Siciliano & Egeland (1994) and Chiaverini (1997):
//!   `λ² = (1 − (σ₆/ε)²) · λ_max²` while the smallest singular value `σ₆ < ε`, and `λ = 0`
//!   (the exact pseudo-inverse) otherwise. Every gain `σ/(σ² + λ²)` then stays below
//!   `max(1/ε, 1/(2 λ_max √(1 − λ_max²/ε²)))`, so the answer is bounded at any configuration.
//! - A secondary task `z` is projected into the null space: `q̇ = q̇₀ + (I − J⁺J) z`, with
//!   `I − J⁺J = I − Σ_{σᵢ > tol} vᵢ vᵢᵀ`. It changes the joint velocities but, because `J` maps
//!   it to zero, not the achieved twist (Liégeois 1977). `z` is given directly, or is the
//!   gradient step of an objective: `JointLimits` descends Liégeois' distance from the middle of
//!   the ranges, `H(q) = (1/n) Σ ((qᵢ − q̄ᵢ)/(q_max,i − q_min,i))²`, `z = −k ∇H`;
//!   `Manipulability` ascends `w(q) = √det(J Jᵀ)`, `z = +k ∇w`, with the analytic gradient
//!   `∂w/∂qᵢ = w · tr(J⁺ ∂J/∂qᵢ)` (Yoshikawa 1985; Haviland & Corke 2020) written as
//!   `Σₖ (Π_{l≠k} σₗ) uₖᵀ (∂J/∂qᵢ) vₖ`, which needs no division and stays finite at singularities.
//!   `∂J/∂qᵢ` comes from the columns of `J` alone (Haviland & Corke 2020):
//!   `∂Jⱼ/∂qᵢ = [ωᵢ × J_vⱼ; ωᵢ × ωⱼ]` for `i ≤ j`, `[ωⱼ × J_vᵢ; 0]` for `i > j`.
//!
//! The results report the achieved twist `J q̇`, the residual `V − J q̇`, the damping used and
//! each joint's speed as a fraction of its URDF velocity limit; `scale_to_limits` scales the
//! whole vector down (direction kept) so that no joint exceeds its limit.
//!
//! Units are SI: twists are `[vx, vy, vz, wx, wy, wz]` in m/s and rad/s, in whatever axes `J`'s
//! rows are expressed in; joint velocities in rad/s. Nothing here allocates.

use nalgebra::{SVector, Vector3, Vector6};

use super::analysis::{JacobianSvd, NEAR_SINGULAR_THRESHOLD};
use super::jacobian::Jacobian;
use crate::model::{JointLimit, JointVector, N_JOINTS};

/// An end-effector twist `[vx, vy, vz, wx, wy, wz]`: linear velocity of the end-effector point
/// \[m/s\] and angular velocity \[rad/s\], in the axes of the Jacobian it goes with.
pub type Twist = Vector6<f64>;

/// The default `λ_max` of [`DampingSchedule`] (m/rad, the unit of the singular values).
pub const DEFAULT_MAX_DAMPING: f64 = 0.04;

/// When speeds count as over the limit: `|q̇ᵢ| > (1 + this) · v_max,i` (absorbs the rounding of
/// a vector scaled exactly onto its limit).
const LIMIT_SLACK: f64 = 1e-12;

/// The forward problem: the end-effector twist of joint velocities `qd` \[rad/s\].
#[inline]
pub fn forward(j: &Jacobian, qd: &JointVector) -> Twist {
    j * SVector::<f64, N_JOINTS>::from(*qd)
}

/// The damping schedule of damped least squares (Chiaverini et al. 1994; Chiaverini 1997).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DampingSchedule {
    /// `ε`: damping starts when the smallest singular value falls below it (m/rad).
    pub threshold: f64,
    /// `λ_max`: the damping at an exact singularity (m/rad).
    pub max_damping: f64,
}

impl Default for DampingSchedule {
    fn default() -> Self {
        Self { threshold: NEAR_SINGULAR_THRESHOLD, max_damping: DEFAULT_MAX_DAMPING }
    }
}

impl DampingSchedule {
    /// `λ` for the smallest singular value `sigma_min`: `λ_max · √(1 − (σ/ε)²)` below `ε`,
    /// zero above.
    pub fn damping(&self, sigma_min: f64) -> f64 {
        if sigma_min < self.threshold && self.threshold > 0.0 {
            let r = sigma_min / self.threshold;
            self.max_damping * (1.0 - r * r).max(0.0).sqrt()
        } else {
            0.0
        }
    }

    /// The largest gain `σ/(σ² + λ(σ₆)²)` any singular direction can have under this schedule,
    /// so `‖q̇‖ ≤ gain_bound · ‖V‖` for the primary solution.
    pub fn gain_bound(&self) -> f64 {
        let eps = self.threshold;
        let lm = self.max_damping;
        let a = 1.0 - (lm / eps).powi(2);
        // On σ < ε the gain is σ / (a σ² + λ_max²); its peak is at σ* = λ_max/√a.
        let inner = if a > 0.0 && lm / a.sqrt() < eps { 1.0 / (2.0 * lm * a.sqrt()) } else { 1.0 / eps };
        inner.max(1.0 / eps)
    }
}

/// How the inverse problem is solved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InverseMethod {
    /// The Moore–Penrose pseudo-inverse (minimum norm, unbounded near a singularity).
    PseudoInverse,
    /// Damped least squares with damping only near singularities.
    Damped(DampingSchedule),
}

impl Default for InverseMethod {
    fn default() -> Self {
        InverseMethod::Damped(DampingSchedule::default())
    }
}

/// A secondary task projected into the null space of the Jacobian.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum NullSpaceTask {
    /// No secondary task.
    #[default]
    None,
    /// Wanted joint velocities `z` \[rad/s\].
    JointVelocities(JointVector),
    /// `z = −gain · ∇H` with Liégeois' joint-range measure `H` (dimensionless, so `gain` is in
    /// rad²/s).
    JointLimits {
        /// The step size \[rad²/s\].
        gain: f64,
    },
    /// `z = gain · ∇w` with the manipulability `w = √det(J Jᵀ)` (`gain` in rad²/s per unit
    /// of `w`).
    Manipulability {
        /// The step size.
        gain: f64,
    },
}

/// Options of the inverse problem.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct InverseOptions {
    /// Pseudo-inverse or damped least squares (the default).
    pub method: InverseMethod,
    /// Optional secondary task.
    pub null_space: NullSpaceTask,
    /// Scale the whole joint-velocity vector down so that no joint exceeds its velocity limit.
    pub scale_to_limits: bool,
}

/// The answer of the inverse problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InverseSolution {
    /// Joint velocities \[rad/s\] (after the null-space term and any scaling).
    pub joint_velocities: JointVector,
    /// The twist they achieve, `J q̇`.
    pub achieved_twist: Twist,
    /// Wanted minus achieved twist.
    pub residual: Twist,
    /// `λ` used (zero for the pseudo-inverse and away from singularities), m/rad.
    pub damping: f64,
    /// The null-space term `(I − J⁺J) z` that was added (before scaling) \[rad/s\].
    pub null_space_velocity: JointVector,
    /// The factor the vector was multiplied by to fit the limits (1 when not scaled).
    pub scale: f64,
    /// `|q̇ᵢ| / v_max,i` for each joint.
    pub velocity_limit_ratio: [f64; N_JOINTS],
    /// Whether joint `i` is over its URDF velocity limit.
    pub exceeds_velocity_limit: [bool; N_JOINTS],
    /// Numerical rank of `J` (see [`JacobianSvd::rank`]).
    pub rank: usize,
    /// The smallest singular value of `J`.
    pub sigma_min: f64,
}

/// The gradient of Liégeois' measure `H(q) = (1/n) Σ ((qᵢ − q̄ᵢ)/(q_max,i − q_min,i))²` \[1/rad\].
pub fn joint_limits_gradient(q: &JointVector, limits: &[JointLimit; N_JOINTS]) -> JointVector {
    std::array::from_fn(|i| {
        let range = limits[i].upper - limits[i].lower;
        2.0 * (q[i] - limits[i].mid()) / (N_JOINTS as f64 * range * range)
    })
}

/// `∂J/∂qᵢ` from the columns of `J` (Haviland & Corke 2020), for a Jacobian of any point fixed
/// to the last body, in any fixed axes.
pub fn jacobian_derivative(j: &Jacobian, i: usize) -> Jacobian {
    let lin = |k: usize| Vector3::new(j[(0, k)], j[(1, k)], j[(2, k)]);
    let ang = |k: usize| Vector3::new(j[(3, k)], j[(4, k)], j[(5, k)]);
    let mut d = Jacobian::zeros();
    let wi = ang(i);
    for k in 0..N_JOINTS {
        let (v, w) = if i <= k {
            (wi.cross(&lin(k)), wi.cross(&ang(k)))
        } else {
            (ang(k).cross(&lin(i)), Vector3::zeros())
        };
        d.column_mut(k).copy_from_slice(&[v.x, v.y, v.z, w.x, w.y, w.z]);
    }
    d
}

/// The gradient of the manipulability `w = √det(J Jᵀ)` with respect to the joint angles
/// (units of `w` per rad), from `J` and its decomposition.
pub fn manipulability_gradient(j: &Jacobian, svd: &JacobianSvd) -> JointVector {
    let s = &svd.singular_values;
    // c_k = Π_{l≠k} σ_l, so that w·(1/σ_k) = c_k without dividing.
    let c: [f64; 6] = std::array::from_fn(|k| (0..6).filter(|&l| l != k).map(|l| s[l]).product());
    std::array::from_fn(|i| {
        let d = jacobian_derivative(j, i);
        (0..6).map(|k| c[k] * (svd.u.column(k).transpose() * d * svd.v.column(k))[0]).sum()
    })
}

/// Solves the inverse problem for the wanted `twist` at a configuration `q` \[rad\] with
/// Jacobian `j` (and its decomposition `svd`, rows in the axes of `twist`).
pub fn inverse(
    j: &Jacobian,
    svd: &JacobianSvd,
    twist: &Twist,
    q: &JointVector,
    limits: &[JointLimit; N_JOINTS],
    options: &InverseOptions,
) -> InverseSolution {
    let s = &svd.singular_values;
    let tol = svd.rank_tolerance();
    let sigma_min = svd.sigma_min();
    let damping = match options.method {
        InverseMethod::PseudoInverse => 0.0,
        InverseMethod::Damped(schedule) => schedule.damping(sigma_min),
    };
    let lambda2 = damping * damping;
    let ut_twist = svd.u.transpose() * twist;
    let mut qd = SVector::<f64, N_JOINTS>::zeros();
    for i in 0..6 {
        let gain = if lambda2 > 0.0 {
            s[i] / (s[i] * s[i] + lambda2)
        } else if s[i] > tol {
            1.0 / s[i]
        } else {
            0.0
        };
        qd += svd.v.column(i) * (gain * ut_twist[i]);
    }

    let z: Option<JointVector> = match options.null_space {
        NullSpaceTask::None => None,
        NullSpaceTask::JointVelocities(z) => Some(z),
        NullSpaceTask::JointLimits { gain } => Some(joint_limits_gradient(q, limits).map(|g| -gain * g)),
        NullSpaceTask::Manipulability { gain } => Some(manipulability_gradient(j, svd).map(|g| gain * g)),
    };
    let mut null_space_velocity = [0.0; N_JOINTS];
    if let Some(z) = z {
        let z = SVector::<f64, N_JOINTS>::from(z);
        let mut n = z;
        for i in 0..6 {
            if s[i] > tol {
                let vi = svd.v.column(i);
                n -= vi * vi.dot(&z);
            }
        }
        qd += n;
        null_space_velocity = n.into();
    }

    let ratio = |qd: &SVector<f64, N_JOINTS>| -> [f64; N_JOINTS] {
        std::array::from_fn(|i| qd[i].abs() / limits[i].velocity)
    };
    let mut velocity_limit_ratio = ratio(&qd);
    let worst = velocity_limit_ratio.iter().fold(0.0f64, |m, &r| m.max(r));
    let mut scale = 1.0;
    if options.scale_to_limits && worst > 1.0 {
        scale = 1.0 / worst;
        qd *= scale;
        velocity_limit_ratio = ratio(&qd);
    }
    let achieved_twist = j * qd;
    InverseSolution {
        joint_velocities: qd.into(),
        achieved_twist,
        residual: twist - achieved_twist,
        damping,
        null_space_velocity,
        scale,
        exceeds_velocity_limit: velocity_limit_ratio.map(|r| r > 1.0 + LIMIT_SLACK),
        velocity_limit_ratio,
        rank: svd.rank(),
        sigma_min,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::jacobian::ee_pose_and_jacobian;
    use crate::model::{KinematicModel, Robot};

    const Q: JointVector = [0.3, -0.7, 1.1, 1.4, -0.6, 0.9, -1.3];

    fn setup(q: &JointVector) -> (Robot, Jacobian, JacobianSvd) {
        let robot = Robot::embedded();
        let (_, j) = ee_pose_and_jacobian(robot.left.chain(KinematicModel::Urdf), q, None);
        let svd = JacobianSvd::new(&j).unwrap();
        (robot, j, svd)
    }

    #[test]
    fn damping_is_zero_away_from_singularities_and_rises_smoothly() {
        let d = DampingSchedule::default();
        assert_eq!(d.damping(0.05), 0.0);
        assert_eq!(d.damping(d.threshold), 0.0);
        assert!((d.damping(0.0) - d.max_damping).abs() < 1e-18);
        let mut last = 0.0;
        for i in (0..=400).rev() {
            let l = d.damping(d.threshold * i as f64 / 400.0);
            assert!(l >= last);
            last = l;
        }
    }

    #[test]
    fn gain_bound_is_the_supremum_of_the_damped_gain() {
        for (eps, lm) in [(0.04, 0.04), (0.1, 0.02), (0.05, 0.2)] {
            let d = DampingSchedule { threshold: eps, max_damping: lm };
            let sup = (1..100_000)
                .map(|i| {
                    let s = 2.0 * eps * i as f64 / 100_000.0;
                    let l = d.damping(s);
                    s / (s * s + l * l)
                })
                .fold(0.0, f64::max);
            assert!(
                sup <= d.gain_bound() * (1.0 + 1e-12) && sup > 0.999 * d.gain_bound(),
                "{sup} {}",
                d.gain_bound()
            );
        }
    }

    #[test]
    fn manipulability_gradient_matches_central_differences() {
        let robot = Robot::embedded();
        let chain = robot.right.chain(KinematicModel::Urdf);
        let w = |q: &JointVector| -> f64 {
            let (_, j) = ee_pose_and_jacobian(chain, q, None);
            JacobianSvd::new(&j).unwrap().singular_values.iter().product()
        };
        let (_, j) = ee_pose_and_jacobian(chain, &Q, None);
        let g = manipulability_gradient(&j, &JacobianSvd::new(&j).unwrap());
        let h = 1e-6;
        for i in 0..N_JOINTS {
            let (mut qp, mut qm) = (Q, Q);
            qp[i] += h;
            qm[i] -= h;
            let fd = (w(&qp) - w(&qm)) / (2.0 * h);
            assert!((g[i] - fd).abs() < 1e-8 * (1.0 + fd.abs()), "joint {i}: {} vs {fd}", g[i]);
        }
    }

    #[test]
    fn jacobian_derivative_matches_central_differences() {
        let robot = Robot::embedded();
        let chain = robot.left.chain(KinematicModel::Urdf);
        let tool = crate::math::Se3::from_xyz_rpy([0.01, 0.02, 0.1], [0.0, 0.3, 0.0]);
        let (_, j) = ee_pose_and_jacobian(chain, &Q, Some(&tool));
        let h = 1e-6;
        for i in 0..N_JOINTS {
            let (mut qp, mut qm) = (Q, Q);
            qp[i] += h;
            qm[i] -= h;
            let fd = (ee_pose_and_jacobian(chain, &qp, Some(&tool)).1
                - ee_pose_and_jacobian(chain, &qm, Some(&tool)).1)
                / (2.0 * h);
            assert!((jacobian_derivative(&j, i) - fd).abs().max() < 1e-8, "joint {i}");
        }
    }

    #[test]
    fn joint_limits_task_moves_toward_the_middle_without_changing_the_twist() {
        let (robot, j, svd) = setup(&Q);
        let limits = &robot.left.limits;
        let twist = Twist::new(0.05, -0.02, 0.01, 0.1, 0.0, -0.2);
        let plain = inverse(&j, &svd, &twist, &Q, limits, &InverseOptions::default());
        let opts =
            InverseOptions { null_space: NullSpaceTask::JointLimits { gain: 5.0 }, ..Default::default() };
        let with = inverse(&j, &svd, &twist, &Q, limits, &opts);
        let dq =
            SVector::<f64, 7>::from(with.joint_velocities) - SVector::<f64, 7>::from(plain.joint_velocities);
        assert!(dq.norm() > 1e-3);
        assert!((with.achieved_twist - plain.achieved_twist).norm() < 1e-13);
        // The step lowers H to first order: ∇H · dq < 0.
        let g = SVector::<f64, 7>::from(joint_limits_gradient(&Q, limits));
        assert!(g.dot(&dq) < 0.0);
    }

    #[test]
    fn scale_to_limits_keeps_the_direction_and_fits_the_limits() {
        let (robot, j, svd) = setup(&Q);
        let limits = &robot.left.limits;
        let twist = Twist::new(2.0, -1.0, 1.5, 0.0, 3.0, 0.0);
        let raw = inverse(&j, &svd, &twist, &Q, limits, &InverseOptions::default());
        assert!(raw.exceeds_velocity_limit.iter().any(|&e| e));
        let opts = InverseOptions { scale_to_limits: true, ..Default::default() };
        let scaled = inverse(&j, &svd, &twist, &Q, limits, &opts);
        assert!(scaled.scale < 1.0);
        assert!(scaled.exceeds_velocity_limit.iter().all(|&e| !e));
        let worst = scaled.velocity_limit_ratio.iter().fold(0.0f64, |m, &r| m.max(r));
        assert!((worst - 1.0).abs() < 1e-12);
        for k in 0..N_JOINTS {
            assert!((scaled.joint_velocities[k] - raw.joint_velocities[k] * scaled.scale).abs() < 1e-12);
        }
    }
}
