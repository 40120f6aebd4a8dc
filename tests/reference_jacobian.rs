//! The Jacobian and the velocity kernels against the reference vectors (Pinocchio 4.1.0), against
//! central differences of forward kinematics, and against the defining properties of the
//! inverse solutions.

mod common;

use baxter_kinematics::kinematics::analysis::{JacobianAnalysis, JacobianSvd, NEAR_SINGULAR_THRESHOLD};
use baxter_kinematics::kinematics::fk::hand_pose;
use baxter_kinematics::kinematics::jacobian::{Jacobian, ee_pose_and_jacobian, rotate_rows};
use baxter_kinematics::kinematics::velocity::{
    DampingSchedule, InverseMethod, InverseOptions, NullSpaceTask, Twist, forward, inverse,
};
use baxter_kinematics::math::{Se3, Vec3};
use baxter_kinematics::model::{Arm, JointVector, KinematicModel, N_JOINTS, Robot, Side};
use common::*;
use nalgebra::SVector;
use proptest::prelude::*;

type Qd = SVector<f64, N_JOINTS>;

/// The model, parsed once for all tests and proptest cases.
static ROBOT: std::sync::LazyLock<Robot> = std::sync::LazyLock::new(Robot::embedded);

fn assert_jacobian_close(j: &Jacobian, reference: &serde_json::Value, tol: f64, what: &str) {
    let m = matrix(reference);
    assert_eq!(m.len(), 6);
    for r in 0..6 {
        assert_eq!(m[r].len(), 7);
        for c in 0..7 {
            assert!((j[(r, c)] - m[r][c]).abs() < tol, "{what}: J[{r}][{c}] = {} vs {}", j[(r, c)], m[r][c]);
        }
    }
}

#[test]
fn jacobian_matches_j_hand_lwa_of_every_reference_sample() {
    let robot = &*ROBOT;
    for side in [Side::Left, Side::Right] {
        let arm = robot.arm(side);
        let reference = arm_reference(side.as_str());
        let samples = reference["samples"].as_array().unwrap();
        assert_eq!(samples.len(), 200);
        for s in samples {
            let q = joints7(&s["q"]);
            let (x, j) = ee_pose_and_jacobian(arm.chain(KinematicModel::Urdf), &q, None);
            assert_jacobian_close(
                &j,
                &s["J_hand_lwa"],
                1e-9,
                &format!("{} sample {}", side.as_str(), s["i"]),
            );
            assert_eq!(x, hand_pose(arm.chain(KinematicModel::Urdf), &q));
        }
    }
}

#[test]
fn jacobian_matches_the_special_configurations() {
    let robot = &*ROBOT;
    let special = vectors("baxter_special_configs.json");
    for side in [Side::Left, Side::Right] {
        let arm = robot.arm(side);
        for name in ["zeros", "point1", "point2", "point3"] {
            let q = joints7(&special["configs"][name]["q_s0_to_w2"]);
            let (_, j) = ee_pose_and_jacobian(arm.chain(KinematicModel::Urdf), &q, None);
            assert_jacobian_close(&j, &special["arms"][side.as_str()][name]["J_hand_lwa"], 1e-9, name);
        }
    }
}

#[test]
fn dh_jacobian_stays_within_the_dh_models_tenth_of_a_millimetre() {
    let robot = &*ROBOT;
    let arm = &robot.left;
    for s in arm_reference("left")["samples"].as_array().unwrap().iter().take(50) {
        let q = joints7(&s["q"]);
        let (_, j) = ee_pose_and_jacobian(arm.chain(KinematicModel::Dh), &q, None);
        // Angular rows are the joint axes, identical in both models; linear rows differ by the
        // paper's 0.07 mm shorter d3 times at most one radian's lever.
        assert_jacobian_close(&j, &s["J_hand_lwa"], 1e-4, "dh");
    }
}

/// Twist of the finite motion from `x_m` to `x_p` over `2h`: linear part from the positions,
/// angular part from the rotation `R_p R_mᵀ` (small-angle skew part).
fn finite_difference_column(x_p: &Se3, x_m: &Se3, h: f64) -> [f64; 6] {
    let dv = (x_p.translation - x_m.translation) / (2.0 * h);
    let dr = x_p.rotation * x_m.rotation.transpose();
    let dw = Vec3::new(dr[(2, 1)] - dr[(1, 2)], dr[(0, 2)] - dr[(2, 0)], dr[(1, 0)] - dr[(0, 1)]) / (4.0 * h);
    [dv.x, dv.y, dv.z, dw.x, dw.y, dw.z]
}

fn config_in_limits(arm: &Arm, u: &[f64]) -> JointVector {
    std::array::from_fn(|k| arm.limits[k].lower + u[k] * (arm.limits[k].upper - arm.limits[k].lower))
}

fn unit_vectors() -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(0.0..1.0f64, N_JOINTS)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Every column of the Jacobian (hand or tool point, both arms, both models) is the central
    /// difference of forward kinematics.
    #[test]
    fn jacobian_is_the_derivative_of_forward_kinematics(
        u in unit_vectors(),
        right in any::<bool>(),
        dh in any::<bool>(),
        tool_xyz in proptest::array::uniform3(-0.2..0.2f64),
        with_tool in any::<bool>(),
    ) {
        let robot = &*ROBOT;
        let arm = robot.arm(if right { Side::Right } else { Side::Left });
        let chain = arm.chain(if dh { KinematicModel::Dh } else { KinematicModel::Urdf });
        let q = config_in_limits(arm, &u);
        let tool = Se3::from_xyz_rpy(tool_xyz, [0.2, -0.1, 0.4]);
        let tool = with_tool.then_some(&tool);
        let ee = |q: &JointVector| {
            let x = hand_pose(chain, q);
            tool.map_or(x, |t| x * *t)
        };
        let (x, j) = ee_pose_and_jacobian(chain, &q, tool);
        prop_assert_eq!(x, ee(&q));
        let h = 1e-6;
        for k in 0..N_JOINTS {
            let (mut qp, mut qm) = (q, q);
            qp[k] += h;
            qm[k] -= h;
            let fd = finite_difference_column(&ee(&qp), &ee(&qm), h);
            for r in 0..6 {
                prop_assert!((j[(r, k)] - fd[r]).abs() < 1e-8, "J[{}][{}] {} vs {}", r, k, j[(r, k)], fd[r]);
            }
        }
    }

    /// Away from singularities the damped inverse is the exact inverse: forward ∘ inverse = id,
    /// and the pseudo-inverse gives the same answer.
    #[test]
    fn forward_of_inverse_is_the_identity_away_from_singularities(
        u in unit_vectors(),
        tw in proptest::array::uniform6(-0.5..0.5f64),
    ) {
        let robot = &*ROBOT;
        let arm = &robot.left;
        let q = config_in_limits(arm, &u);
        let (_, j) = ee_pose_and_jacobian(arm.chain(KinematicModel::Urdf), &q, None);
        let svd = JacobianSvd::new(&j).unwrap();
        prop_assume!(svd.sigma_min() > NEAR_SINGULAR_THRESHOLD);
        let twist = Twist::from(tw);
        for method in [InverseMethod::PseudoInverse, InverseMethod::default()] {
            let opts = InverseOptions { method, ..Default::default() };
            let sol = inverse(&j, &svd, &twist, &q, &arm.limits, &opts);
            prop_assert_eq!(sol.damping, 0.0);
            let back = forward(&j, &sol.joint_velocities);
            prop_assert!((back - twist).norm() < 1e-11 * (1.0 + twist.norm()) / svd.sigma_min());
            prop_assert!(sol.residual.norm() < 1e-11 / svd.sigma_min());
            prop_assert!((sol.achieved_twist - back).norm() < 1e-15);
        }
    }

    /// The pseudo-inverse solution is the minimum-norm one: adding any null-space vector to it
    /// gives another exact solution with a larger norm.
    #[test]
    fn pseudo_inverse_solution_has_the_minimum_norm(
        u in unit_vectors(),
        tw in proptest::array::uniform6(-0.5..0.5f64),
        z in proptest::array::uniform7(-1.0..1.0f64),
    ) {
        let robot = &*ROBOT;
        let arm = &robot.right;
        let q = config_in_limits(arm, &u);
        let (_, j) = ee_pose_and_jacobian(arm.chain(KinematicModel::Urdf), &q, None);
        let svd = JacobianSvd::new(&j).unwrap();
        prop_assume!(svd.sigma_min() > 1e-3);
        let twist = Twist::from(tw);
        let base = InverseOptions { method: InverseMethod::PseudoInverse, ..Default::default() };
        let min = inverse(&j, &svd, &twist, &q, &arm.limits, &base);
        let other_opts = InverseOptions { null_space: NullSpaceTask::JointVelocities(z), ..base };
        let other = inverse(&j, &svd, &twist, &q, &arm.limits, &other_opts);
        let n = Qd::from(other.null_space_velocity);
        prop_assume!(n.norm() > 1e-6);
        // Both solve the same problem equally well ...
        prop_assert!((other.achieved_twist - min.achieved_twist).norm() < 1e-12);
        // ... and the minimum-norm one is shorter, by exactly the null-space part (Pythagoras).
        let a = Qd::from(min.joint_velocities).norm_squared();
        let b = Qd::from(other.joint_velocities).norm_squared();
        prop_assert!(b > a);
        prop_assert!((b - a - n.norm_squared()).abs() < 1e-9 * (1.0 + b));
        // The null-space vector is along the self-motion direction.
        let dir = Qd::from(svd.null_direction());
        prop_assert!((n.dot(&dir).abs() - n.norm()).abs() < 1e-9 * (1.0 + n.norm()));
    }

    /// A null-space task changes the joint velocities but not the achieved twist, for every
    /// kind of task and both methods.
    #[test]
    fn null_space_term_changes_the_joint_velocities_but_not_the_twist(
        u in unit_vectors(),
        tw in proptest::array::uniform6(-0.3..0.3f64),
        z in proptest::array::uniform7(-1.0..1.0f64),
        damped in any::<bool>(),
    ) {
        let robot = &*ROBOT;
        let arm = &robot.left;
        let q = config_in_limits(arm, &u);
        let (_, j) = ee_pose_and_jacobian(arm.chain(KinematicModel::Urdf), &q, None);
        let svd = JacobianSvd::new(&j).unwrap();
        let twist = Twist::from(tw);
        let method = if damped { InverseMethod::default() } else { InverseMethod::PseudoInverse };
        let plain = inverse(&j, &svd, &twist, &q, &arm.limits, &InverseOptions { method, ..Default::default() });
        for task in [
            NullSpaceTask::JointVelocities(z),
            NullSpaceTask::JointLimits { gain: 10.0 },
            NullSpaceTask::Manipulability { gain: 10.0 },
        ] {
            let opts = InverseOptions { method, null_space: task, ..Default::default() };
            let with = inverse(&j, &svd, &twist, &q, &arm.limits, &opts);
            let dq = Qd::from(with.joint_velocities) - Qd::from(plain.joint_velocities);
            // Rounding scales with the velocities subtracted (large near a singularity), not
            // with their difference.
            let scale = 1.0 + Qd::from(with.joint_velocities).norm() + Qd::from(plain.joint_velocities).norm();
            prop_assert!((dq - Qd::from(with.null_space_velocity)).norm() < 1e-14 * scale);
            prop_assert!((with.achieved_twist - plain.achieved_twist).norm() < 1e-12 * scale);
            prop_assert!((j * dq).norm() < 1e-12 * scale);
        }
    }
}

/// Configurations where Baxter's arm is close to singular: the outstretched arm (E1 = W1 = 0)
/// and its variants, and the worst of a dense sample of the joint ranges.
fn near_singular_configs(arm: &Arm) -> Vec<JointVector> {
    let mut out = vec![[0.0; 7], [0.4, -0.3, 0.2, 0.0, -0.5, 0.0, 1.0], [0.0, 0.0, 1.2, 0.0, -0.7, 0.0, 0.0]];
    let chain = arm.chain(KinematicModel::Urdf);
    let mut worst: Vec<(f64, JointVector)> = (0..4000)
        .map(|i| {
            let u: Vec<f64> =
                (0..7).map(|k| ((i * 7 + k) as f64 * 0.618_033_988_749_895 + 0.1).fract()).collect();
            let q = config_in_limits(arm, &u);
            let (_, j) = ee_pose_and_jacobian(chain, &q, None);
            (JacobianSvd::new(&j).unwrap().sigma_min(), q)
        })
        .collect();
    worst.sort_by(|a, b| a.0.total_cmp(&b.0));
    out.extend(worst.iter().take(5).map(|(_, q)| *q));
    out
}

#[test]
fn near_singular_poses_give_finite_bounded_answers() {
    let robot = &*ROBOT;
    let arm = &robot.left;
    let schedule = DampingSchedule::default();
    let bound = schedule.gain_bound();
    for q in near_singular_configs(arm) {
        let (_, j) = ee_pose_and_jacobian(arm.chain(KinematicModel::Urdf), &q, None);
        let analysis = JacobianAnalysis::new(&j, NEAR_SINGULAR_THRESHOLD).unwrap();
        assert!(analysis.near_singular, "{q:?}: σ₆ = {}", analysis.svd.sigma_min());
        assert!(analysis.condition_number.is_some_and(f64::is_finite));
        assert!(analysis.manipulability.is_finite() && analysis.manipulability > 0.0);
        // The worst twist: along the least-manipulable direction, 1 m/s or rad/s.
        let twist = analysis.svd.u.column(5).into_owned();
        let sol = inverse(&j, &analysis.svd, &twist, &q, &arm.limits, &InverseOptions::default());
        assert!(sol.damping > 0.0 && sol.damping <= schedule.max_damping);
        let n = Qd::from(sol.joint_velocities).norm();
        assert!(n.is_finite() && n <= bound * (1.0 + 1e-12), "{q:?}: |q̇| = {n}, bound {bound}");
        assert!(sol.residual.iter().all(|r| r.is_finite()));
        // The pseudo-inverse answer is finite too, only large.
        let opts = InverseOptions { method: InverseMethod::PseudoInverse, ..Default::default() };
        let pinv = inverse(&j, &analysis.svd, &twist, &q, &arm.limits, &opts);
        let np = Qd::from(pinv.joint_velocities).norm();
        assert!(np.is_finite() && np >= n);
        assert!(pinv.residual.norm() < 1e-9);
    }
}

#[test]
fn exactly_singular_jacobian_gives_finite_answers_and_rank_five() {
    // A rank-5 matrix built from the arm's own Jacobian: the smallest singular value removed.
    let robot = &*ROBOT;
    let arm = &robot.left;
    let q = [0.3, -0.7, 1.1, 1.4, -0.6, 0.9, -1.3];
    let (_, j) = ee_pose_and_jacobian(arm.chain(KinematicModel::Urdf), &q, None);
    let svd = JacobianSvd::new(&j).unwrap();
    let mut sigma = nalgebra::Matrix6::from_diagonal(&nalgebra::Vector6::from(svd.singular_values));
    sigma[(5, 5)] = 0.0;
    let js: Jacobian = svd.u * sigma * svd.v.transpose();
    let a = JacobianAnalysis::new(&js, NEAR_SINGULAR_THRESHOLD).unwrap();
    assert_eq!(a.rank, 5);
    assert_eq!(a.condition_number, None);
    assert!(a.manipulability.abs() < 1e-14);
    let twist = Twist::new(0.1, 0.2, -0.1, 0.3, 0.0, 0.1);
    for method in [InverseMethod::PseudoInverse, InverseMethod::default()] {
        let opts = InverseOptions {
            method,
            null_space: NullSpaceTask::Manipulability { gain: 1.0 },
            ..Default::default()
        };
        let sol = inverse(&js, &a.svd, &twist, &q, &arm.limits, &opts);
        assert!(sol.joint_velocities.iter().all(|v| v.is_finite()), "{method:?}");
        assert!(Qd::from(sol.joint_velocities).norm() < 1e3);
        assert!(sol.residual.iter().all(|v| v.is_finite()));
        assert_eq!(sol.rank, 5);
    }
}

#[test]
fn analysis_does_not_depend_on_the_axes() {
    let robot = &*ROBOT;
    let arm = &robot.right;
    let q = [-0.2, 0.4, 0.9, 1.1, -1.0, 0.5, 2.0];
    let (x, j) = ee_pose_and_jacobian(arm.chain(KinematicModel::Urdf), &q, None);
    let a = JacobianAnalysis::new(&j, NEAR_SINGULAR_THRESHOLD).unwrap();
    for r in [x.rotation, arm.x_base_mount.rotation, arm.x_base_shoulder().rotation] {
        let b = JacobianAnalysis::new(&rotate_rows(&j, &r), NEAR_SINGULAR_THRESHOLD).unwrap();
        for i in 0..6 {
            assert!((a.svd.singular_values[i] - b.svd.singular_values[i]).abs() < 1e-14);
        }
        assert!((a.manipulability - b.manipulability).abs() < 1e-14);
        assert_eq!(a.rank, b.rank);
    }
}

#[test]
fn velocity_in_end_effector_axes_is_the_rotated_base_twist() {
    let robot = &*ROBOT;
    let arm = &robot.left;
    let q = [0.1, -0.2, 0.3, 0.9, 0.5, 1.0, -0.4];
    let qd = [0.1, 0.2, -0.3, 0.05, 0.4, -0.1, 0.7];
    let (x, j) = ee_pose_and_jacobian(arm.chain(KinematicModel::Urdf), &q, None);
    let v_base = forward(&j, &qd);
    let v_ee = forward(&rotate_rows(&j, &x.rotation), &qd);
    let rt = x.rotation.transpose();
    let lin = rt * v_base.fixed_rows::<3>(0);
    let ang = rt * v_base.fixed_rows::<3>(3);
    for r in 0..3 {
        assert!((v_ee[r] - lin[r]).abs() < 1e-15);
        assert!((v_ee[r + 3] - ang[r]).abs() < 1e-15);
    }
}
