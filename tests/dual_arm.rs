//! Both arms at once, in the core: FK of the pair is the two single-arm answers to the last bit;
//! two-hand and relative-pose IK put the hands where asked (measured again from FK), inside the
//! limits, with fixed joints fixed and tools honoured; the over-determined problem is refused;
//! the pair filter (the collision hook) is obeyed; the both-arm carry holds the relative pose at
//! every sample.

use std::time::{Duration, Instant};

use baxter_kinematics::kinematics::dual::carry::{
    CarryProblem, InStepProblem, Sampling, StopReason, carry, in_step, interpolate,
};
use baxter_kinematics::kinematics::dual::ik::{AcceptAll, DualIkError, DualIkProblem, PoseError, solve};
use baxter_kinematics::kinematics::dual::{
    ArmKinematics, ArmPair, DUAL_JOINTS, arms, hand_poses, joint_frames, relative_pose, split,
};
use baxter_kinematics::kinematics::fk;
use baxter_kinematics::kinematics::ik::{DISTINCT_SOLUTION_GAP, IkMode, IkStatus, Tolerance, within_limits};
use baxter_kinematics::math::{Mat3, Se3, Vec3};
use baxter_kinematics::model::{JointVector, KinematicModel, N_JOINTS, Robot};
use baxter_kinematics::trajectory::Profile;
use baxter_kinematics::trajectory::both_arms::time_path;
use proptest::prelude::*;

fn robot() -> &'static Robot {
    static ROBOT: std::sync::OnceLock<Robot> = std::sync::OnceLock::new();
    ROBOT.get_or_init(Robot::embedded)
}

fn kin() -> ArmPair<ArmKinematics<'static>> {
    arms(robot(), KinematicModel::Urdf)
}

fn chains() -> ArmPair<&'static baxter_kinematics::model::Chain> {
    let a = kin();
    ArmPair::new(a.left.chain, a.right.chain)
}

/// A budget no search here comes near, even in a debug build on a loaded machine: these tests
/// are about the answers; the benchmark (`examples/dual_ik_bench.rs`) measures the speed.
fn far() -> Instant {
    Instant::now() + Duration::from_secs(60)
}

/// A pair of joint vectors from fractions of each range.
fn inside(f: [f64; DUAL_JOINTS]) -> ArmPair<JointVector> {
    let a = kin();
    let q = |l: &[baxter_kinematics::model::JointLimit; N_JOINTS], off: usize| -> JointVector {
        std::array::from_fn(|k| l[k].lower + f[off + k] * (l[k].upper - l[k].lower))
    };
    ArmPair::new(q(a.left.limits, 0), q(a.right.limits, N_JOINTS))
}

fn fractions() -> impl Strategy<Value = [f64; DUAL_JOINTS]> {
    proptest::collection::vec(0.0..=1.0f64, DUAL_JOINTS).prop_map(|v| std::array::from_fn(|k| v[k]))
}

fn in_limits(q: &ArmPair<JointVector>) -> bool {
    let a = kin();
    within_limits(a.left.limits, &q.left) && within_limits(a.right.limits, &q.right)
}

fn bits(x: &Se3) -> Vec<u64> {
    x.rotation.iter().chain(x.translation.iter()).map(|v| v.to_bits()).collect()
}

fn rot_x(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn both_arm_fk_is_the_two_single_arm_answers_to_the_last_bit(f in fractions(), model in 0..2u8) {
        let model = if model == 0 { KinematicModel::Urdf } else { KinematicModel::Dh };
        let a = arms(robot(), model);
        let c = ArmPair::new(a.left.chain, a.right.chain);
        let q = inside(f);
        let both = hand_poses(c, &q);
        prop_assert_eq!(bits(&both.left), bits(&fk::hand_pose(robot().left.chain(model), &q.left)));
        prop_assert_eq!(bits(&both.right), bits(&fk::hand_pose(robot().right.chain(model), &q.right)));
        let frames = joint_frames(c, &q);
        let (l, r) = (fk::joint_frames(c.left, &q.left), fk::joint_frames(c.right, &q.right));
        for k in 0..N_JOINTS {
            prop_assert_eq!(bits(&frames.left.x_base_joint[k]), bits(&l.x_base_joint[k]));
            prop_assert_eq!(bits(&frames.right.x_base_joint[k]), bits(&r.x_base_joint[k]));
        }
        prop_assert_eq!(bits(&frames.left.x_base_hand), bits(&both.left));
        prop_assert_eq!(bits(&frames.right.x_base_hand), bits(&both.right));
    }

    #[test]
    fn two_hand_ik_reaches_both_targets(f in fractions(), rng_seed in any::<u64>()) {
        let truth = inside(f);
        let x = hand_poses(chains(), &truth);
        let mut p = DualIkProblem::new(&kin(), ArmPair::new(Some(x.left), Some(x.right)), None, far());
        p.rng_seed = rng_seed;
        let out = solve(&kin(), &p, &AcceptAll).unwrap();
        prop_assert_eq!(out.status, IkStatus::Solved);
        let s = out.solutions[0];
        prop_assert!(in_limits(&s.joints));
        let reached = hand_poses(chains(), &s.joints);
        for (t, r, e) in [(x.left, reached.left, s.target_error.left), (x.right, reached.right, s.target_error.right)] {
            let m = PoseError::between(&t, &r);
            prop_assert!(m.position <= 1e-6 && m.orientation <= 1e-6, "{:?}", m);
            prop_assert_eq!(e, Some(m));
        }
        prop_assert!(s.relative_error.is_none());
    }

    #[test]
    fn relative_pose_ik_holds_the_hands_together(f in fractions(), which in 0..3u8, rng_seed in any::<u64>()) {
        let truth = inside(f);
        let x = hand_poses(chains(), &truth);
        let rel = relative_pose(&x.left, &x.right);
        let target = match which {
            0 => ArmPair::new(Some(x.left), None),
            1 => ArmPair::new(None, Some(x.right)),
            _ => ArmPair::new(None, None),
        };
        let mut p = DualIkProblem::new(&kin(), target, Some(rel), far());
        p.rng_seed = rng_seed;
        let out = solve(&kin(), &p, &AcceptAll).unwrap();
        prop_assert_eq!(out.status, IkStatus::Solved);
        let s = out.solutions[0];
        prop_assert!(in_limits(&s.joints));
        let reached = hand_poses(chains(), &s.joints);
        // The relative pose, measured in the left hand's frame.
        let e = PoseError::between(&rel, &relative_pose(&reached.left, &reached.right));
        prop_assert!(e.position <= 1e-6 && e.orientation <= 1e-6, "relative {:?}", e);
        let er = s.relative_error.unwrap();
        prop_assert!((er.position - e.position).abs() < 1e-12 && (er.orientation - e.orientation).abs() < 1e-9);
        for (t, r) in [(target.left, reached.left), (target.right, reached.right)] {
            if let Some(t) = t {
                let m = PoseError::between(&t, &r);
                prop_assert!(m.position <= 1e-6 && m.orientation <= 1e-6, "hand {:?}", m);
            }
        }
        prop_assert_eq!(s.target_error.left.is_some(), target.left.is_some());
        prop_assert_eq!(s.target_error.right.is_some(), target.right.is_some());
    }

    #[test]
    fn fixed_joints_stay_exactly_fixed_in_the_coupled_problem(f in fractions(), kl in 0..N_JOINTS, kr in 0..N_JOINTS) {
        let truth = inside(f);
        let x = hand_poses(chains(), &truth);
        let rel = relative_pose(&x.left, &x.right);
        let mut p = DualIkProblem::new(&kin(), ArmPair::new(Some(x.left), None), Some(rel), far());
        p.arm.left.fixed[kl] = Some(truth.left[kl]);
        p.arm.right.fixed[kr] = Some(truth.right[kr]);
        let out = solve(&kin(), &p, &AcceptAll).unwrap();
        prop_assert_eq!(out.status, IkStatus::Solved);
        let q = out.solutions[0].joints;
        prop_assert_eq!(q.left[kl], truth.left[kl]);
        prop_assert_eq!(q.right[kr], truth.right[kr]);
    }
}

#[test]
fn relative_pose_with_targets_for_both_hands_is_refused() {
    let x = hand_poses(chains(), &inside([0.5; DUAL_JOINTS]));
    let rel = relative_pose(&x.left, &x.right);
    let p = DualIkProblem::new(&kin(), ArmPair::new(Some(x.left), Some(x.right)), Some(rel), far());
    assert_eq!(solve(&kin(), &p, &AcceptAll), Err(DualIkError::RelativePoseWithBothTargets));
    let p = DualIkProblem::new(&kin(), ArmPair::new(None, None), None, far());
    assert_eq!(solve(&kin(), &p, &AcceptAll), Err(DualIkError::NothingToSolve));
}

#[test]
fn a_free_hand_stays_at_its_seed() {
    let truth = inside([0.3; DUAL_JOINTS]);
    let x = hand_poses(chains(), &truth);
    let mut p = DualIkProblem::new(&kin(), ArmPair::new(None, Some(x.right)), None, far());
    let seed = [0.1, -0.2, 0.3, 0.9, -0.4, 0.5, 0.6];
    p.arm.left.seed = seed;
    let out = solve(&kin(), &p, &AcceptAll).unwrap();
    assert_eq!(out.status, IkStatus::Solved);
    let s = out.solutions[0];
    assert_eq!(s.joints.left, seed);
    assert_eq!(s.target_error.left, None);
    assert_eq!(s.pose.left, fk::hand_pose(chains().left, &seed));
}

#[test]
fn tools_of_both_arms_are_the_end_effectors_of_the_relative_pose() {
    let truth = inside([0.45; DUAL_JOINTS]);
    let tool_l = Se3::from_xyz_rpy([0.0, 0.02, 0.12], [0.0, 0.3, 0.0]);
    let tool_r = Se3::from_xyz_rpy([0.01, 0.0, 0.15], [0.2, 0.0, -0.1]);
    let h = hand_poses(chains(), &truth);
    let (xl, xr) = (h.left * tool_l, h.right * tool_r);
    let rel = relative_pose(&xl, &xr);
    let mut p = DualIkProblem::new(&kin(), ArmPair::new(Some(xl), None), Some(rel), far());
    p.arm.left.x_hand_tool = Some(tool_l);
    p.arm.right.x_hand_tool = Some(tool_r);
    let out = solve(&kin(), &p, &AcceptAll).unwrap();
    assert_eq!(out.status, IkStatus::Solved);
    let q = out.solutions[0].joints;
    let r = hand_poses(chains(), &q);
    let (yl, yr) = (r.left * tool_l, r.right * tool_r);
    let e = PoseError::between(&rel, &relative_pose(&yl, &yr));
    assert!(e.position <= 1e-6 && e.orientation <= 1e-6, "{e:?}");
    let e = PoseError::between(&xl, &yl);
    assert!(e.position <= 1e-6 && e.orientation <= 1e-6, "{e:?}");
    assert_eq!(out.solutions[0].pose.left, yl);
}

#[test]
fn the_pair_filter_is_obeyed() {
    let truth = inside([0.6; DUAL_JOINTS]);
    let x = hand_poses(chains(), &truth);
    let rel = relative_pose(&x.left, &x.right);
    for target in [ArmPair::new(Some(x.left), Some(x.right)), ArmPair::new(Some(x.left), None)] {
        let relp = if target.right.is_none() { Some(rel) } else { None };
        let p = DualIkProblem::new(&kin(), target, relp, far());
        // The unfiltered answer, then a filter that refuses it (and everything near it).
        let first = solve(&kin(), &p, &AcceptAll).unwrap().solutions[0].joints;
        let away = |ql: &JointVector, qr: &JointVector| {
            let d = (0..N_JOINTS).map(|k| (ql[k] - first.left[k]).abs().max((qr[k] - first.right[k]).abs()));
            d.fold(0.0, f64::max) > 0.3
        };
        let out = solve(&kin(), &p, &away).unwrap();
        assert_eq!(out.status, IkStatus::Solved, "{target:?}");
        assert!(out.rejected >= 1);
        let s = out.solutions[0];
        assert!(away(&s.joints.left, &s.joints.right));
        // Refusing everything: no solution, with the refused count and a closest pair.
        let out = solve(&kin(), &p, &|_: &JointVector, _: &JointVector| false).unwrap();
        assert_eq!(out.status, IkStatus::NoSolution);
        assert!(out.rejected >= 1 && out.solutions.is_empty());
        let c = out.closest.unwrap();
        assert!(c.target_error.left.unwrap().position <= 1e-6);
    }
}

#[test]
fn answers_are_deterministic_and_several_are_distinct() {
    let truth = inside([0.35; DUAL_JOINTS]);
    let x = hand_poses(chains(), &truth);
    let rel = relative_pose(&x.left, &x.right);
    for relp in [None, Some(rel)] {
        let target = ArmPair::new(Some(x.left), if relp.is_some() { None } else { Some(x.right) });
        let mut p = DualIkProblem::new(&kin(), target, relp, far());
        p.max_solutions = 4;
        p.rng_seed = 11;
        let a = solve(&kin(), &p, &AcceptAll).unwrap();
        let b = solve(&kin(), &p, &AcceptAll).unwrap();
        assert_eq!(a.solutions.len(), 4);
        assert_eq!(
            a.solutions.iter().map(|s| s.joints).collect::<Vec<_>>(),
            b.solutions.iter().map(|s| s.joints).collect::<Vec<_>>()
        );
        for (i, s) in a.solutions.iter().enumerate() {
            for t in &a.solutions[..i] {
                let gap = (0..DUAL_JOINTS)
                    .map(|k| (s.joints.joined()[k] - t.joints.joined()[k]).abs())
                    .fold(0.0, f64::max);
                assert!(gap >= DISTINCT_SOLUTION_GAP);
            }
            if i > 0 {
                assert!(s.distance_from_seed >= a.solutions[i - 1].distance_from_seed);
            }
        }
    }
}

#[test]
fn a_tracking_seed_gives_the_nearby_solution() {
    // The seed is the truth moved by up to 0.08 rad per joint: the answer stays near the seed.
    for i in 0..20 {
        let f: [f64; DUAL_JOINTS] =
            std::array::from_fn(|k| 0.15 + 0.7 * ((i * 14 + k) as f64 * 0.618_033_988_7).fract());
        let truth = inside(f);
        let x = hand_poses(chains(), &truth);
        let rel = relative_pose(&x.left, &x.right);
        let mut p = DualIkProblem::new(&kin(), ArmPair::new(Some(x.left), None), Some(rel), far());
        p.arm.left.seed = std::array::from_fn(|k| truth.left[k] + 0.08 * ((k as f64 + 0.5 * i as f64).sin()));
        p.arm.right.seed =
            std::array::from_fn(|k| truth.right[k] - 0.08 * ((k as f64 * 1.3 + i as f64).cos()));
        let out = solve(&kin(), &p, &AcceptAll).unwrap();
        assert_eq!(out.status, IkStatus::Solved);
        let q = out.solutions[0].joints.joined();
        let seed = ArmPair::new(p.arm.left.seed, p.arm.right.seed).joined();
        let jump = (0..DUAL_JOINTS).map(|k| (q[k] - seed[k]).abs()).fold(0.0, f64::max);
        assert!(jump <= 0.5, "target {i}: {jump} rad from the seed");
    }
}

#[test]
fn unreachable_relative_pose_is_no_solution() {
    let x = hand_poses(chains(), &inside([0.5; DUAL_JOINTS]));
    let rel = Se3::from_translation(Vec3::new(0.0, 0.0, 4.0));
    let p = DualIkProblem::new(&kin(), ArmPair::new(Some(x.left), None), Some(rel), far());
    let out = solve(&kin(), &p, &AcceptAll).unwrap();
    assert_eq!(out.status, IkStatus::NoSolution);
    assert!(out.closest.is_some() && out.restarts <= 8);
}

/// Both hands holding a 0.3 m box in front of the robot: the left gripper's z axis points at the
/// right hand, the right gripper faces it.
fn box_start() -> (ArmPair<JointVector>, Se3) {
    let x_base_left = Se3::new(rot_x(std::f64::consts::FRAC_PI_2), Vec3::new(0.75, 0.15, 0.05));
    let x_left_right = Se3::new(rot_x(std::f64::consts::PI), Vec3::new(0.0, 0.0, 0.3));
    let mut p = DualIkProblem::new(&kin(), ArmPair::new(Some(x_base_left), None), Some(x_left_right), far());
    p.rng_seed = 1;
    let out = solve(&kin(), &p, &AcceptAll).unwrap();
    assert_eq!(out.status, IkStatus::Solved);
    (out.solutions[0].joints, x_left_right)
}

fn carry_problem<'a>(
    start: ArmPair<JointVector>,
    waypoints: &'a [Se3],
    rel: Option<Se3>,
) -> CarryProblem<'a> {
    CarryProblem {
        start,
        waypoints,
        x_left_right: rel,
        arm: DualIkProblem::new(&kin(), ArmPair::new(None, None), None, far()).arm,
        sampling: Sampling::default(),
        tolerance: Tolerance::default(),
        deadline: far(),
    }
}

#[test]
fn a_carry_of_0_3_m_holds_the_relative_pose_at_every_sample() {
    let (start, rel) = box_start();
    let x0 = hand_poses(chains(), &start).left;
    for d in [Vec3::new(0.0, 0.0, 0.3), Vec3::new(-0.3, 0.0, 0.0), Vec3::new(0.0, 0.18, 0.24)] {
        let end = Se3::new(x0.rotation, x0.translation + d);
        let waypoints = [end];
        let path = carry(&kin(), &carry_problem(start, &waypoints, Some(rel)), &AcceptAll).unwrap();
        assert_eq!(path.stopped_by, None, "{d:?}");
        assert_eq!(path.fraction, 1.0);
        assert_eq!(path.samples.len(), 301, "1 mm steps over 0.3 m and the start");
        let mut prev = path.samples[0].joints;
        for (i, s) in path.samples.iter().enumerate() {
            let q = split(&s.joints);
            assert!(in_limits(&q));
            let r = hand_poses(chains(), &q);
            let e = PoseError::between(&rel, &relative_pose(&r.left, &r.right));
            assert!(e.position <= 1e-4 && e.orientation <= 0.1f64.to_radians(), "sample {i}: {e:?}");
            // The left hand is on the line, where the sample says.
            let on_line = interpolate(&x0, &end, i as f64 / 300.0);
            let el = PoseError::between(&on_line, &r.left);
            assert!(el.position <= 1e-6 && el.orientation <= 1e-6, "sample {i}: {el:?}");
            assert!((s.distance - 0.3 * i as f64 / 300.0).abs() < 1e-12);
            let step = (0..DUAL_JOINTS).map(|k| (s.joints[k] - prev[k]).abs()).fold(0.0, f64::max);
            assert!(step <= 0.1, "sample {i}: joint step {step}");
            prev = s.joints;
        }
        let m = path.max_relative_error.unwrap();
        assert!(m.position <= 1e-6 && m.orientation <= 1e-6);
        assert_eq!(path.joint_path().len(), 301);
    }
}

#[test]
fn a_carry_out_of_reach_stops_short_and_says_why() {
    let (start, rel) = box_start();
    let x0 = hand_poses(chains(), &start).left;
    let far_away = [Se3::new(x0.rotation, x0.translation + Vec3::new(1.5, 0.0, 0.0))];
    let path = carry(&kin(), &carry_problem(start, &far_away, Some(rel)), &AcceptAll).unwrap();
    let stop = path.stopped_by.expect("the path leaves the workspace");
    assert!(
        matches!(stop.reason, StopReason::JointLimit | StopReason::Singularity | StopReason::Jump),
        "{stop:?}"
    );
    assert!(path.fraction > 0.0 && path.fraction < 1.0);
    assert_eq!(path.samples.len() - 1, (path.fraction * 1500.0).round() as usize);
    for s in &path.samples {
        let r = hand_poses(chains(), &split(&s.joints));
        let e = PoseError::between(&rel, &relative_pose(&r.left, &r.right));
        assert!(e.position <= 1e-6 && e.orientation <= 1e-6);
    }
}

#[test]
fn a_carry_stops_where_the_filter_refuses() {
    let (start, rel) = box_start();
    let x0 = hand_poses(chains(), &start).left;
    let end = [Se3::new(x0.rotation, x0.translation + Vec3::new(0.0, 0.0, 0.3))];
    // A "collision" once the left hand is 0.1 m higher than at the start.
    let z0 = x0.translation.z;
    let below =
        move |ql: &JointVector, _: &JointVector| fk::hand_pose(chains().left, ql).translation.z < z0 + 0.1;
    let path = carry(&kin(), &carry_problem(start, &end, Some(rel)), &below).unwrap();
    let stop = path.stopped_by.unwrap();
    assert_eq!(stop.reason, StopReason::Collision);
    assert!((path.fraction - 1.0 / 3.0).abs() < 0.01, "{}", path.fraction);
}

#[test]
fn a_start_off_the_relative_pose_is_brought_onto_it() {
    let (start, rel) = box_start();
    let mut nudged = start;
    nudged.right[3] += 0.01;
    let x0 = hand_poses(chains(), &start).left;
    let end = [Se3::new(x0.rotation, x0.translation + Vec3::new(0.0, 0.0, 0.05))];
    let path = carry(&kin(), &carry_problem(nudged, &end, Some(rel)), &AcceptAll).unwrap();
    assert_eq!(path.stopped_by, None);
    let r = hand_poses(chains(), &split(&path.samples[0].joints));
    let e = PoseError::between(&rel, &relative_pose(&r.left, &r.right));
    assert!(e.position <= 1e-6 && e.orientation <= 1e-6);
    // Without a relative pose the start's own is held.
    let path = carry(&kin(), &carry_problem(nudged, &end, None), &AcceptAll).unwrap();
    assert_eq!(path.samples[0].joints, nudged.joined());
    let h = hand_poses(chains(), &nudged);
    assert_eq!(path.x_left_right, Some(relative_pose(&h.left, &h.right)));
}

#[test]
fn each_hand_follows_its_own_line_in_step() {
    let (start, _) = box_start();
    let x0 = hand_poses(chains(), &start);
    let end = ArmPair::new(
        Se3::new(x0.left.rotation, x0.left.translation + Vec3::new(0.0, 0.05, 0.1)),
        Se3::new(x0.right.rotation, x0.right.translation + Vec3::new(-0.15, -0.05, 0.0)),
    );
    let waypoints = [end];
    let problem = InStepProblem {
        start,
        waypoints: &waypoints,
        arm: DualIkProblem::new(&kin(), ArmPair::new(None, None), None, far()).arm,
        sampling: Sampling::default(),
        tolerance: Tolerance::default(),
        deadline: far(),
    };
    let path = in_step(&kin(), &problem, &AcceptAll).unwrap();
    assert_eq!(path.stopped_by, None);
    let n = path.samples.len() - 1;
    // The longer line (the right hand's, √(0.15² + 0.05²) m) sets the step count: 1 mm steps.
    assert_eq!(n, (0.025f64.sqrt() / 1e-3).ceil() as usize);
    for (i, s) in path.samples.iter().enumerate() {
        let r = hand_poses(chains(), &split(&s.joints));
        let f = i as f64 / n as f64;
        for (a, b, reached) in [(x0.left, end.left, r.left), (x0.right, end.right, r.right)] {
            let e = PoseError::between(&interpolate(&a, &b, f), &reached);
            assert!(e.position <= 1e-6 && e.orientation <= 1e-6, "sample {i}: {e:?}");
        }
    }
}

#[test]
fn position_mode_hand_with_a_relative_pose() {
    let truth = inside([0.55; DUAL_JOINTS]);
    let x = hand_poses(chains(), &truth);
    let rel = relative_pose(&x.left, &x.right);
    let mut p = DualIkProblem::new(&kin(), ArmPair::new(Some(x.left), None), Some(rel), far());
    p.mode = IkMode::Position;
    let out = solve(&kin(), &p, &AcceptAll).unwrap();
    assert_eq!(out.status, IkStatus::Solved);
    let r = hand_poses(chains(), &out.solutions[0].joints);
    assert!((r.left.translation - x.left.translation).norm() <= 1e-6);
    let e = PoseError::between(&rel, &relative_pose(&r.left, &r.right));
    assert!(e.position <= 1e-6 && e.orientation <= 1e-6);
}

#[test]
fn a_carry_is_timed_as_one_14_joint_path_within_the_limits() {
    let (start, rel) = box_start();
    let x0 = hand_poses(chains(), &start).left;
    let end = [Se3::new(x0.rotation, x0.translation + Vec3::new(0.0, 0.0, 0.3))];
    let path = carry(&kin(), &carry_problem(start, &end, Some(rel)), &AcceptAll).unwrap();
    let a = kin();
    let velocity: [f64; DUAL_JOINTS] = std::array::from_fn(|k| {
        if k < N_JOINTS { a.left.limits[k].velocity } else { a.right.limits[k - N_JOINTS].velocity }
    });
    let acceleration = [4.0; DUAL_JOINTS];
    for profile in [Profile::Quintic, Profile::Cubic, Profile::Trapezoidal] {
        let joints = path.joint_path();
        let timed = time_path(&joints, profile, &velocity, &acceleration);
        assert_eq!(timed.times.len(), joints.len());
        assert_eq!(timed.times[0], 0.0);
        assert_eq!(*timed.times.last().unwrap(), timed.scaling.duration);
        assert!(timed.scaling.duration > 0.0);
        assert!(timed.times.windows(2).all(|w| w[1] > w[0]), "{profile:?}");
        // The bound holds, and one joint is at one of its caps (the shortest scaling).
        let mut at_cap = false;
        for k in 0..DUAL_JOINTS {
            assert!(timed.peak_velocity[k] <= velocity[k] * (1.0 + 1e-9));
            assert!(timed.peak_acceleration[k] <= acceleration[k] * (1.0 + 1e-9));
            at_cap |= timed.peak_velocity[k] >= velocity[k] * (1.0 - 1e-9)
                || timed.peak_acceleration[k] >= 0.5 * acceleration[k] * (1.0 - 1e-9);
        }
        assert!(at_cap, "{profile:?}");
        // Measured speeds between samples stay within the URDF limits.
        for (w, t) in joints.windows(2).zip(timed.times.windows(2)) {
            for k in 0..DUAL_JOINTS {
                assert!((w[1][k] - w[0][k]).abs() / (t[1] - t[0]) <= velocity[k] * 1.01);
            }
        }
    }
}
