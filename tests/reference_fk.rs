//! Forward kinematics of the core library against the reference vectors (Pinocchio 4.1.0).

mod common;

use baxter_kinematics::kinematics::fk::joint_frames;
use baxter_kinematics::math::Se3;
use baxter_kinematics::model::{KinematicModel, Robot, Side};
use common::*;

fn assert_pose_close(x: &Se3, t: &serde_json::Value, tol: f64, what: &str) {
    let m = matrix(t);
    for r in 0..3 {
        assert!((x.translation[r] - m[r][3]).abs() < tol, "{what}: translation row {r}");
        for c in 0..3 {
            assert!((x.rotation[(r, c)] - m[r][c]).abs() < tol, "{what}: rotation ({r},{c})");
        }
    }
}

#[test]
fn hand_and_joint_frames_match_every_reference_sample() {
    let robot = Robot::embedded();
    for (side, name) in [(Side::Left, "left"), (Side::Right, "right")] {
        let arm = robot.arm(side);
        let reference = arm_reference(name);
        let samples = reference["samples"].as_array().unwrap();
        assert_eq!(samples.len(), 200);
        for s in samples {
            let q = joints7(&s["q"]);
            let frames = joint_frames(arm.chain(KinematicModel::Urdf), &q);
            assert_pose_close(&frames.x_base_hand, &s["T_torso_hand"], 1e-9, "T_torso_hand");
            let x_mount_hand = arm.x_base_mount.inverse() * frames.x_base_hand;
            assert_pose_close(&x_mount_hand, &s["T_mount_hand"], 1e-9, "T_mount_hand");
            for k in 0..7 {
                assert_pose_close(&frames.x_base_joint[k], &s["T_torso_joint"][k], 1e-9, "T_torso_joint");
            }
        }
    }
}

#[test]
fn model_parameters_match_the_reference_model() {
    let robot = Robot::embedded();
    for (side, name) in [(Side::Left, "left"), (Side::Right, "right")] {
        let arm = robot.arm(side);
        let reference = arm_reference(name);
        let model = &reference["model"];
        assert_pose_close(&arm.x_base_mount, &model["T_torso_arm_mount"], 1e-12, "mount");
        assert_pose_close(&arm.x_base_shoulder(), &model["T_torso_s0_fixed"], 1e-12, "shoulder");
        assert_pose_close(&arm.urdf_chain.x_w2_hand, &model["T_w2_hand"], 1e-12, "hand");
        assert!((arm.total_mass() - model["total_moving_mass"].as_f64().unwrap()).abs() < 1e-9);
        for (k, body) in model["bodies"].as_array().unwrap().iter().enumerate() {
            assert_eq!(body["joint"].as_str().unwrap(), arm.joint_names[k]);
            let b = &arm.bodies[k];
            assert!((b.mass - body["mass"].as_f64().unwrap()).abs() < 1e-12, "mass {k}");
            let com = floats(&body["com_in_joint_frame"]);
            assert!(max_abs_diff(b.com_in_joint.as_slice(), &com) < 1e-12, "com {k}");
            let inertia = matrix(&body["inertia_about_com_in_joint_frame"]);
            for r in 0..3 {
                for c in 0..3 {
                    assert!((b.inertia_about_com[(r, c)] - inertia[r][c]).abs() < 1e-12, "inertia {k}");
                }
            }
            let l = &arm.limits[k];
            assert_eq!(l.lower, body["lower"].as_f64().unwrap());
            assert_eq!(l.upper, body["upper"].as_f64().unwrap());
            assert_eq!(l.velocity, body["velocity_limit"].as_f64().unwrap());
            assert_eq!(l.effort, body["effort_limit"].as_f64().unwrap());
            if k > 0 {
                assert_pose_close(
                    &arm.urdf_chain.x_parent_joint[k],
                    &body["T_parent_joint_at_q0"],
                    1e-12,
                    "placement",
                );
            }
        }
    }
}

#[test]
fn dh_model_agrees_with_the_urdf_model_within_a_tenth_of_a_millimetre() {
    let robot = Robot::embedded();
    for side in [Side::Left, Side::Right] {
        let arm = robot.arm(side);
        let mut worst: f64 = 0.0;
        for s in arm_reference(side.as_str())["samples"].as_array().unwrap() {
            let q = joints7(&s["q"]);
            let a = joint_frames(arm.chain(KinematicModel::Urdf), &q);
            let b = joint_frames(arm.chain(KinematicModel::Dh), &q);
            worst = worst.max((a.x_base_hand.translation - b.x_base_hand.translation).norm());
            assert!((a.x_base_hand.rotation - b.x_base_hand.rotation).abs().max() < 1e-9);
        }
        assert!(worst < 1e-4, "DH hand differs by {worst} m");
        assert!(worst > 1e-6, "the paper's d3 should make a measurable difference");
    }
}
