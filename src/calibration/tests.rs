use super::synthetic::{Source, measure, perturbed};
use super::*;
use crate::model::{Robot, Side};

fn arm() -> Arm {
    Robot::embedded().arm(Side::Left).clone()
}

fn rms(r: &[Vec3]) -> f64 {
    (r.iter().map(|v| v.norm_squared()).sum::<f64>() / r.len() as f64).sqrt()
}

fn every_param() -> Vec<Param> {
    ParameterSet { kinematic: true, base: true, point: true, tracker: true }.candidates()
}

#[test]
fn identification_jacobian_matches_central_differences() {
    let arm = arm();
    let mut src = Source::new(3);
    let g = perturbed(&Geometry::of_arm(&arm, KinematicModel::Urdf), &mut src, 0.01, 0.01, true);
    let est = Estimate {
        geometry: g,
        p_hand_point: Vec3::new(0.02, -0.01, 0.07),
        x_frame_base: Se3::from_xyz_rpy([0.3, -1.2, 0.5], [0.4, -0.2, 2.0]),
    };
    let params = every_param();
    let mut row = vec![Vec3::zeros(); params.len()];
    let h = 1e-6;
    for _ in 0..5 {
        let q = src.pose(&arm.limits, 0.9);
        let p = jacobian_row(&est, &est.geometry.chain(), &q, &params, &mut row);
        assert!((p - est.predict(&q)).norm() < 1e-12);
        for (j, param) in params.iter().enumerate() {
            let (mut a, mut b) = (est, est);
            a.apply(*param, h);
            b.apply(*param, -h);
            let fd = (a.predict(&q) - b.predict(&q)) / (2.0 * h);
            assert!((fd - row[j]).norm() < 1e-8, "{}: {fd:?} vs {:?}", param.name(), row[j]);
        }
    }
}

#[test]
fn a_minimal_set_of_every_length_and_angle_has_31_parameters_with_the_base_known() {
    let arm = arm();
    let nominal = Geometry::of_arm(&arm, KinematicModel::Urdf);
    let set = ParameterSet { kinematic: true, point: true, ..Default::default() };
    let r = structure(&nominal, None, &set, &arm.limits);
    assert_eq!(r.kept.len(), 31, "{:?}", r.kept.iter().map(Param::name).collect::<Vec<_>>());
    // The point is kept whole; w2's offset turns into it.
    for a in 0..3 {
        assert!(r.kept.contains(&Param::Point(a)));
    }
    let w2 = r.dropped.iter().find(|d| d.param == Param::Offset(6)).expect("w2's offset is dropped");
    assert!(w2.with.iter().all(|(p, _)| matches!(p, Param::Point(_))), "{w2:?}");
    // Offsets with the point: 7 + 3 asked, 9 kept.
    let set = ParameterSet { point: true, ..Default::default() };
    assert_eq!(structure(&nominal, None, &set, &arm.limits).kept.len(), 9);
    // With the mount: 4 more (its rotation about and move along the S0 axis are s0's offset and
    // the next origin's).
    let set = ParameterSet { kinematic: true, point: true, base: true, ..Default::default() };
    assert_eq!(structure(&nominal, None, &set, &arm.limits).kept.len(), 31);
    // A given point on the W2 axis (the hand's origin) leaves W2's axis line unidentifiable.
    let set = ParameterSet { kinematic: true, ..Default::default() };
    assert!(structure(&nominal, Some(Vec3::zeros()), &set, &arm.limits).kept.len() < 31);
}

struct Case {
    truth: Geometry,
    point: Vec3,
    train: Vec<Measurement>,
    test: Vec<Measurement>,
}

fn case(seed: u64, lengths: bool, n: usize) -> Case {
    let arm = arm();
    let mut src = Source::new(seed);
    let nominal = Geometry::of_arm(&arm, KinematicModel::Urdf);
    let truth = perturbed(&nominal, &mut src, 2e-3, 1e-3, lengths);
    let point = Vec3::new(0.01, -0.02, 0.06);
    let poses: Vec<JointVector> = (0..n + 100).map(|_| src.pose(&arm.limits, 0.8)).collect();
    let train = measure(&truth, &point, &Se3::identity(), &poses[..n], 1e-4, &mut src);
    // Held-out positions are the true ones: the prediction error, not the noise.
    let test = measure(&truth, &point, &Se3::identity(), &poses[n..], 0.0, &mut src);
    let all = train;
    Case { truth, point, train: all, test }
}

fn problem<'a>(
    data: &'a [Measurement],
    set: ParameterSet,
    point: Option<Vec3>,
    loss: LossChoice,
) -> Problem<'a> {
    let arm = arm();
    Problem {
        nominal: Geometry::of_arm(&arm, KinematicModel::Urdf),
        point,
        set,
        loss,
        data,
        limits: arm.limits,
        max_iterations: 50,
    }
}

#[test]
fn offsets_and_an_estimated_point_predict_unseen_positions_within_80_micrometres() {
    let c = case(11, false, 60);
    let out = calibrate(&problem(
        &c.train,
        ParameterSet { point: true, ..Default::default() },
        None,
        LossChoice::Squared,
    ))
    .unwrap();
    let before = rms(&residuals(&out.start, &c.test));
    let after = rms(&residuals(&out.fit.estimate, &c.test));
    assert!(before > 1e-3, "the nominal arm is off by millimetres: {before}");
    assert!(after < 0.08e-3, "held out {after}");
    assert!((out.fit.estimate.p_hand_point - c.point).norm() < 1e-3);
    assert!(out.reduced.dropped.iter().any(|d| d.param == Param::Offset(6)));
    // The five offsets other than s0 and w2 come back within a few standard errors.
    for (j, p) in out.fit.params.iter().enumerate() {
        if let Param::Offset(k) = *p {
            if k > 0 && k < 6 {
                let se = out.fit.standard_error[j].unwrap();
                let err = out.fit.estimate.geometry.joint_offsets[k] - c.truth.joint_offsets[k];
                assert!(err.abs() < 5.0 * se + 1e-5, "{}: {err} vs {se}", p.name());
            }
        }
    }
    assert!(out.fit.condition_number.unwrap() > 1.0);
}

#[test]
fn every_length_and_angle_predicts_unseen_positions_within_100_micrometres() {
    let c = case(12, true, 150);
    let set = ParameterSet { kinematic: true, point: true, ..Default::default() };
    let out = calibrate(&problem(&c.train, set, None, LossChoice::Squared)).unwrap();
    let before = rms(&residuals(&out.start, &c.test));
    let after = rms(&residuals(&out.fit.estimate, &c.test));
    assert!(before > 1e-3, "{before}");
    assert!(after < 0.1e-3, "held out {after}");
    assert!(out.fit.converged);
    assert_eq!(out.fit.params.len(), 31);
    assert!(out.fit.identified.iter().all(|&i| i));
}

#[test]
fn huber_flags_five_millimetre_outliers_and_keeps_the_fit() {
    let mut c = case(13, false, 100);
    let mut src = Source::new(99);
    let bad: Vec<usize> = (0..c.train.len()).filter(|i| i % 10 == 3).collect();
    for &i in &bad {
        let d = Vec3::new(src.normal(), src.normal(), src.normal()).normalize() * 5e-3;
        c.train[i].p_frame_point += d;
    }
    let set = ParameterSet { point: true, ..Default::default() };
    let out = calibrate(&problem(&c.train, set, None, LossChoice::Huber(None))).unwrap();
    assert_eq!(out.outliers, bad);
    let after = rms(&residuals(&out.fit.estimate, &c.test));
    assert!(after < 0.08e-3, "held out {after}");
    // Least squares is spoiled by the same outliers.
    let ls = calibrate(&problem(&c.train, set, None, LossChoice::Squared)).unwrap();
    assert!(rms(&residuals(&ls.fit.estimate, &c.test)) > after);
}

#[test]
fn a_tracker_frame_is_found_with_the_arm() {
    let arm = arm();
    let mut src = Source::new(14);
    let nominal = Geometry::of_arm(&arm, KinematicModel::Urdf);
    let truth = perturbed(&nominal, &mut src, 2e-3, 1e-3, false);
    let x_tracker_base = Se3::from_xyz_rpy([1.5, -0.3, 0.8], [0.2, 0.1, 2.5]);
    let point = Vec3::new(0.0, 0.0, 0.05);
    let poses: Vec<JointVector> = (0..160).map(|_| src.pose(&arm.limits, 0.8)).collect();
    let all = measure(&truth, &point, &x_tracker_base, &poses[..60], 1e-4, &mut src);
    let test = measure(&truth, &point, &x_tracker_base, &poses[60..], 0.0, &mut src);
    let set = ParameterSet { tracker: true, ..Default::default() };
    let out = calibrate(&problem(&all, set, Some(point), LossChoice::Squared)).unwrap();
    let after = rms(&residuals(&out.fit.estimate, &test));
    assert!(after < 0.08e-3, "{after}");
    let x = out.fit.estimate.x_frame_base;
    assert!((x.translation - x_tracker_base.translation).norm() < 2e-3);
}

#[test]
fn the_same_pose_again_and_again_identifies_no_parameter() {
    let c = case(15, false, 20);
    let same: Vec<Measurement> = c.train.iter().map(|m| Measurement { q: c.train[0].q, ..*m }).collect();
    let out =
        calibrate(&problem(&same, ParameterSet::default(), Some(c.point), LossChoice::Squared)).unwrap();
    assert!(out.fit.identified.iter().all(|&i| !i), "{:?}", out.fit.identified);
    assert!(!out.fit.unidentified.is_empty());
    assert!(out.fit.condition_number.is_none());
}

#[test]
fn the_dh_table_and_the_urdf_reproduce_the_calibrated_arm() {
    let robot = Robot::embedded();
    let arm = robot.arm(Side::Left);
    let mut src = Source::new(16);
    let nominal = Geometry::of_arm(arm, KinematicModel::Urdf);
    let exact = export::dh_table(&nominal);
    for (r, e) in exact.rows.iter().zip(crate::model::dh::EXACT_TABLE.iter()) {
        for (a, b) in [(r.theta_offset, e.theta_offset), (r.d, e.d), (r.a, e.a), (r.alpha, e.alpha)] {
            assert!((a - b).abs() < 1e-9, "{r:?} vs {e:?}");
        }
    }
    let mut g = perturbed(&nominal, &mut src, 2e-3, 1e-3, true);
    g.x_base_mount = g.x_base_mount * Se3::from_xyz_rpy([1e-3, -2e-3, 5e-4], [1e-3, 2e-3, -3e-3]);
    let table = export::dh_table(&g);
    let urdf = export::patched_urdf(&robot.urdf_text, arm, &g).unwrap();
    let loaded = crate::model::urdf::robot_from_urdf_str(&urdf, "patched").unwrap();
    let chain = g.chain();
    for _ in 0..20 {
        let q = src.pose(&arm.limits, 1.0);
        let x = crate::kinematics::fk::hand_pose(&chain, &q);
        let d = table.hand_pose(&q);
        assert!((x.translation - d.translation).norm() < 1e-9);
        assert!((x.rotation - d.rotation).abs().max() < 1e-9);
        let u = crate::kinematics::fk::hand_pose(loaded.arm(Side::Left).chain(KinematicModel::Urdf), &q);
        assert!((x.translation - u.translation).norm() < 1e-9);
        assert!((x.rotation - u.rotation).abs().max() < 1e-9);
        // The other arm is untouched.
        let r = crate::kinematics::fk::hand_pose(&robot.right.urdf_chain, &q);
        let rl = crate::kinematics::fk::hand_pose(&loaded.right.urdf_chain, &q);
        assert!((r.translation - rl.translation).norm() < 1e-12);
    }
    // The DH table's hand frame differs from the hand by a turn about z at most.
    let z = table.x_dh7_hand;
    assert!(z.translation.norm() < 1e-9 && (z.rotation[(2, 2)] - 1.0).abs() < 1e-9);
}

#[test]
fn suggested_poses_raise_the_information_most() {
    let c = case(17, false, 12);
    let set = ParameterSet { point: true, ..Default::default() };
    let out = calibrate(&problem(&c.train, set, None, LossChoice::Squared)).unwrap();
    let arm = arm();
    let mut src = Source::new(5);
    let candidates: Vec<JointVector> = (0..200).map(|_| src.pose(&arm.limits, 1.0)).collect();
    let s = design::suggest(&out.fit.estimate, &out.fit.params, &c.train, &out.fit.weights, &candidates, 5);
    assert_eq!(s.len(), 5);
    // Greedy gains do not grow, and the first beats a random candidate's.
    for w in s.windows(2) {
        assert!(w[0].gain >= w[1].gain - 1e-12);
    }
    let one =
        design::suggest(&out.fit.estimate, &out.fit.params, &c.train, &out.fit.weights, &candidates[7..8], 1);
    assert!(s[0].gain >= one[0].gain);
}
