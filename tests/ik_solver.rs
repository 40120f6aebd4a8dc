//! Inverse kinematics kernels: FK(IK(x)) = x as a property, limits, fixed joints, unreachable
//! targets, determinism, multiple solutions and the geometric closed form.

use std::time::{Duration, Instant};

use baxter_kinematics::kinematics::fk::hand_pose;
use baxter_kinematics::kinematics::ik::geometric::{self, GeometricModel, SphericalWristArm};
use baxter_kinematics::kinematics::ik::{
    DISTINCT_SOLUTION_GAP, IkMode, IkProblem, IkStatus, max_norm_distance, numeric, pose_errors,
    within_limits,
};
use baxter_kinematics::math::{Se3, Vec3};
use baxter_kinematics::model::dh::EXACT_TABLE;
use baxter_kinematics::model::{Arm, JointVector, KinematicModel, N_JOINTS, Robot};
use proptest::prelude::*;

fn robot() -> &'static Robot {
    static ROBOT: std::sync::OnceLock<Robot> = std::sync::OnceLock::new();
    ROBOT.get_or_init(Robot::embedded)
}

/// A joint vector from fractions of each range.
fn inside(arm: &Arm, f: [f64; N_JOINTS]) -> JointVector {
    std::array::from_fn(|k| arm.limits[k].lower + f[k] * (arm.limits[k].upper - arm.limits[k].lower))
}

fn fractions() -> impl Strategy<Value = [f64; N_JOINTS]> {
    proptest::array::uniform7(0.0..=1.0f64)
}

fn problem(arm: &Arm, target: Se3) -> IkProblem {
    // A budget no search here comes near, even in a debug build on a loaded machine: these
    // tests are about the answers, which are then a pure function of the problem; the benchmark
    // measures the speed.
    IkProblem::new(&arm.limits, target, Instant::now() + Duration::from_secs(30))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn fk_of_ik_is_the_target(f in fractions(), right in any::<bool>(), rng_seed in any::<u64>()) {
        let arm = if right { &robot().right } else { &robot().left };
        let chain = arm.chain(KinematicModel::Urdf);
        let target = hand_pose(chain, &inside(arm, f));
        let mut p = problem(arm, target);
        p.rng_seed = rng_seed;
        let out = numeric::solve(chain, &arm.limits, &p);
        prop_assert_eq!(out.status, IkStatus::Solved);
        let s = out.solutions[0];
        prop_assert!(within_limits(&arm.limits, &s.joints));
        let (ep, eo) = pose_errors(&target, &hand_pose(chain, &s.joints));
        prop_assert!(ep <= 1e-6 && eo <= 1e-6, "errors {} {}", ep, eo);
        prop_assert!((ep - s.position_error).abs() < 1e-12 && (eo - s.orientation_error).abs() < 1e-12);
    }

    #[test]
    fn position_mode_matches_the_position(f in fractions()) {
        let arm = &robot().left;
        let chain = arm.chain(KinematicModel::Urdf);
        let target = hand_pose(chain, &inside(arm, f));
        let mut p = problem(arm, target);
        p.mode = IkMode::Position;
        let out = numeric::solve(chain, &arm.limits, &p);
        prop_assert_eq!(out.status, IkStatus::Solved);
        let q = out.solutions[0].joints;
        prop_assert!(within_limits(&arm.limits, &q));
        prop_assert!((hand_pose(chain, &q).translation - target.translation).norm() <= 1e-6);
    }

    #[test]
    fn fixed_joints_stay_exactly_fixed(f in fractions(), mask in 1u8..=0x7f) {
        let arm = &robot().left;
        let chain = arm.chain(KinematicModel::Urdf);
        let truth = inside(arm, f);
        let target = hand_pose(chain, &truth);
        // At most two joints fixed (at their true values) so the pose stays reachable.
        let fixed: Vec<usize> = (0..N_JOINTS).filter(|k| mask & (1 << k) != 0).take(2).collect();
        let mut p = problem(arm, target);
        for &k in &fixed {
            p.fixed[k] = Some(truth[k]);
        }
        let out = numeric::solve(chain, &arm.limits, &p);
        let answers: Vec<JointVector> =
            out.solutions.iter().chain(out.closest.iter()).map(|s| s.joints).collect();
        prop_assert!(!answers.is_empty());
        for q in answers {
            for &k in &fixed {
                prop_assert_eq!(q[k].to_bits(), truth[k].to_bits());
            }
        }
        prop_assert_eq!(out.status, IkStatus::Solved);
    }

    #[test]
    fn tracking_stays_near_the_seed(f in fractions(), noise in proptest::array::uniform7(-0.05..0.05f64)) {
        let arm = &robot().left;
        let chain = arm.chain(KinematicModel::Urdf);
        let truth = inside(arm, f);
        let target = hand_pose(chain, &truth);
        let mut p = problem(arm, target);
        p.seed = std::array::from_fn(|k| (truth[k] + noise[k]).clamp(arm.limits[k].lower, arm.limits[k].upper));
        let out = numeric::solve(chain, &arm.limits, &p);
        prop_assert_eq!(out.status, IkStatus::Solved);
        prop_assert!(max_norm_distance(&out.solutions[0].joints, &p.seed) < 0.5);
    }
}

/// Tracking seeds (truth + N(0, 0.1 rad)) near a straight elbow from the benchmark, where the
/// attempt from the seed stalls and a random restart lands on another branch (target 9419 of
/// `ik_bench` jumped 0.76 rad before the jump check): the answer stays near the seed.
#[test]
fn tracking_near_a_straight_elbow_does_not_jump() {
    let arm = &robot().left;
    let chain = arm.chain(KinematicModel::Urdf);
    let cases: [(JointVector, JointVector, u64); 2] = [
        (
            [
                -0.01586969522635684,
                0.7804515698608316,
                1.3066433874508387,
                0.13239976226948724,
                0.6806075640171549,
                2.0231478129701945,
                -2.8152132696917143,
            ],
            [
                0.08867114773623673,
                0.9160164882036035,
                1.2995609585758334,
                0.051701142093979274,
                0.5374194358412193,
                1.9903232684517018,
                -2.7640605461208874,
            ],
            9419,
        ),
        (
            [
                -0.6696097253583204,
                -0.6738939267004469,
                -2.598002695921564,
                0.22560434851848832,
                2.7627962758101434,
                -0.25089421804477996,
                -1.2123047084040148,
            ],
            [
                -0.7428522855383626,
                -0.8148087250448663,
                -2.5817204628824064,
                0.3319544217137602,
                2.4261841190552675,
                -0.2467252935538149,
                -1.1287395291360374,
            ],
            2171,
        ),
    ];
    for (truth, seed, rng_seed) in cases {
        let mut p = problem(arm, hand_pose(chain, &truth));
        p.seed = seed;
        p.rng_seed = rng_seed;
        // The attempt from the seed alone does not converge here.
        let one = numeric::NumericSettings { max_attempts: 1, ..Default::default() };
        assert_ne!(numeric::solve_with(chain, &arm.limits, &p, &one).status, IkStatus::Solved);
        let out = numeric::solve(chain, &arm.limits, &p);
        assert_eq!(out.status, IkStatus::Solved);
        let d = max_norm_distance(&out.solutions[0].joints, &seed);
        assert!(d <= 0.5, "target {rng_seed}: {d} rad from the seed");
        let (ep, eo) = pose_errors(&p.x_base_target, &out.solutions[0].pose);
        assert!(ep <= 1e-6 && eo <= 1e-6);
    }
}

#[test]
fn limits_are_never_violated_even_for_targets_out_of_reach() {
    let arm = &robot().left;
    let chain = arm.chain(KinematicModel::Urdf);
    for i in 0..20 {
        let f = std::array::from_fn(|k| ((i * 7 + k) as f64 * 0.618_033_988_7).fract());
        let mut target = hand_pose(chain, &inside(arm, f));
        if i % 2 == 1 {
            target.translation += Vec3::new(0.3, -0.2, 0.4); // often out of reach
        }
        let mut p = problem(arm, target);
        p.deadline = Instant::now() + Duration::from_millis(30);
        p.max_solutions = 3;
        let out = numeric::solve(chain, &arm.limits, &p);
        for s in out.solutions.iter().chain(out.closest.iter()) {
            assert!(within_limits(&arm.limits, &s.joints), "{:?}", s.joints);
        }
    }
}

#[test]
fn unreachable_target_is_answered_within_the_budget_with_a_closest_pose() {
    let arm = &robot().left;
    let chain = arm.chain(KinematicModel::Urdf);
    let mut target = hand_pose(chain, &arm.mid_range());
    target.translation += Vec3::new(2.0, 0.0, 0.0);
    let budget = Duration::from_millis(50);
    let t0 = Instant::now();
    let mut p = IkProblem::new(&arm.limits, target, t0 + budget);
    p.rng_seed = 3;
    let out = numeric::solve(chain, &arm.limits, &p);
    assert!(t0.elapsed() < budget + Duration::from_millis(200), "{:?}", t0.elapsed());
    assert_eq!(out.status, IkStatus::NoSolution);
    assert!(out.solutions.is_empty());
    let c = out.closest.expect("closest pose");
    assert!(c.position_error > 0.5 && c.position_error < 2.0, "{}", c.position_error);
    assert_eq!(c.pose, hand_pose(chain, &c.joints));
}

#[test]
fn reachable_position_with_impossible_orientation_times_out_with_a_closest_pose() {
    // Within the reach sphere but near its edge, with the hand pointing back at the shoulder.
    let arm = &robot().left;
    let chain = arm.chain(KinematicModel::Urdf);
    let p_s0 = chain.x_parent_joint[0].translation;
    let mut target = hand_pose(chain, &arm.mid_range());
    let dir = (target.translation - p_s0).normalize();
    target.translation = p_s0 + dir * 1.2;
    let budget = Duration::from_millis(40);
    let t0 = Instant::now();
    let out = numeric::solve(chain, &arm.limits, &IkProblem::new(&arm.limits, target, t0 + budget));
    assert!(t0.elapsed() < budget + Duration::from_millis(200), "{:?}", t0.elapsed());
    assert_eq!(out.status, IkStatus::Timeout);
    assert!(out.closest.is_some());
}

#[test]
fn the_same_problem_gives_the_same_answer() {
    let arm = &robot().right;
    let chain = arm.chain(KinematicModel::Urdf);
    let target = hand_pose(chain, &inside(arm, [0.9, 0.1, 0.5, 0.05, 0.7, 0.95, 0.2]));
    let mut p = problem(arm, target);
    p.rng_seed = 99;
    p.max_solutions = 4;
    let a = numeric::solve(chain, &arm.limits, &p);
    let b = numeric::solve(chain, &arm.limits, &p);
    assert_eq!(a.status, IkStatus::Solved);
    assert_eq!(a.solutions, b.solutions);
    assert_eq!(a.iterations, b.iterations);
}

#[test]
fn several_solutions_are_distinct_and_sorted_by_distance_from_the_seed() {
    let arm = &robot().left;
    let chain = arm.chain(KinematicModel::Urdf);
    let target = hand_pose(chain, &[0.3, -0.6, 0.2, 1.4, -0.3, 0.9, 0.1]);
    let mut p = problem(arm, target);
    p.max_solutions = 8;
    let out = numeric::solve(chain, &arm.limits, &p);
    assert_eq!(out.status, IkStatus::Solved);
    assert_eq!(out.solutions.len(), 8);
    for (i, a) in out.solutions.iter().enumerate() {
        assert!(a.position_error <= 1e-6 && a.orientation_error <= 1e-6);
        assert!(within_limits(&arm.limits, &a.joints));
        for b in &out.solutions[i + 1..] {
            assert!(max_norm_distance(&a.joints, &b.joints) >= DISTINCT_SOLUTION_GAP);
            assert!(a.distance_from_seed <= b.distance_from_seed);
        }
    }
}

#[test]
fn tool_offset_moves_the_end_effector() {
    let arm = &robot().left;
    let chain = arm.chain(KinematicModel::Urdf);
    let tool = Se3::from_xyz_rpy([0.0, 0.02, 0.15], [0.0, 0.3, 0.0]);
    let target = hand_pose(chain, &[-0.2, -0.4, 0.5, 1.1, 0.3, 0.6, -0.4]) * tool;
    let mut p = problem(arm, target);
    p.x_hand_tool = Some(tool);
    let out = numeric::solve(chain, &arm.limits, &p);
    assert_eq!(out.status, IkStatus::Solved);
    let x = hand_pose(chain, &out.solutions[0].joints) * tool;
    let (ep, eo) = pose_errors(&target, &x);
    assert!(ep <= 1e-6 && eo <= 1e-6);
}

#[test]
fn fixed_joint_outside_its_limits_has_no_solution() {
    let arm = &robot().left;
    let chain = arm.chain(KinematicModel::Urdf);
    let mut p = problem(arm, hand_pose(chain, &arm.mid_range()));
    p.fixed[3] = Some(-1.0); // E1 ≥ −0.05
    assert_eq!(numeric::solve(chain, &arm.limits, &p).status, IkStatus::NoSolution);
}

fn geometric_model(arm: &Arm) -> GeometricModel<'_> {
    GeometricModel {
        approx: SphericalWristArm::from_table(&EXACT_TABLE, &arm.x_base_shoulder()),
        exact: arm.chain(KinematicModel::Urdf),
        limits: &arm.limits,
    }
}

#[test]
fn geometric_branches_are_inside_the_limits_with_their_true_error() {
    for arm in [&robot().left, &robot().right] {
        let chain = arm.chain(KinematicModel::Urdf);
        let model = geometric_model(arm);
        let mut solved = 0;
        for i in 0..40 {
            let f = std::array::from_fn(|k| ((i * 7 + k) as f64 * 0.618_033_988_7).fract());
            let mut truth = inside(arm, f);
            truth[2] = 0.0;
            let target = hand_pose(chain, &truth);
            let mut p = problem(arm, target);
            p.fixed[2] = Some(0.0);
            let out = geometric::solve(&model, &p, false);
            for s in &out.solutions {
                assert!(within_limits(&arm.limits, &s.joints));
                assert_eq!(s.joints[2], 0.0);
                let (ep, eo) = pose_errors(&target, &hand_pose(chain, &s.joints));
                assert!((ep - s.position_error).abs() < 1e-12 && (eo - s.orientation_error).abs() < 1e-12);
                // Dropping the 10 mm W0–W1 offset misplaces the hand by that offset exactly.
                assert!((ep - 0.010).abs() < 1e-9, "{ep}");
                assert!(eo < 1e-9, "{eo}");
            }
            if out.status == IkStatus::Solved {
                solved += 1;
                let refined = geometric::solve(&model, &p, true);
                assert_eq!(refined.status, IkStatus::Solved);
                for s in &refined.solutions {
                    assert!(s.position_error <= 1e-6 && s.orientation_error <= 1e-6);
                    assert_eq!(s.joints[2], 0.0);
                    assert!(within_limits(&arm.limits, &s.joints));
                }
            }
        }
        assert!(solved >= 30, "{solved}");
    }
}
