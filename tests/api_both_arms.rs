//! `"arm": "both"` through HTTP: `/fk` answers keyed by arm, bit for bit the single-arm answers,
//! with every joint input form (14 numbers, `{"left", "right"}`, a JointState in any order with
//! extra joints); `/ik` with a target per hand, with a relative pose (checked again with `/fk`),
//! per-arm tools, seeds and fixed joints; and the bad inputs of both arms.

mod common;

use common::*;
use serde_json::{Value, json};

const QL: [f64; 7] = [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5];
const QR: [f64; 7] = [0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5];
const NAMES: [&str; 7] = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];

fn fourteen() -> Vec<f64> {
    QL.iter().chain(QR.iter()).copied().collect()
}

fn position(p: &Value) -> [f64; 3] {
    [
        p["position"]["x"].as_f64().unwrap(),
        p["position"]["y"].as_f64().unwrap(),
        p["position"]["z"].as_f64().unwrap(),
    ]
}

/// An answer's pose as a pose input (position and quaternion).
fn pose_in(p: &Value) -> Value {
    json!({"position": p["position"], "orientation": p["orientation"]})
}

fn joints_of(v: &Value) -> Vec<f64> {
    NAMES.iter().map(|n| v[n].as_f64().unwrap()).collect()
}

#[tokio::test]
async fn fk_of_both_arms_is_the_two_single_arm_answers_in_every_input_form() {
    let app = spawn_app().await;
    let tool =
        json!({"position": {"x": 0.0, "y": 0.0, "z": 0.1}, "rpy": {"roll": 0.0, "pitch": 0.0, "yaw": 0.3}});
    let (_, left) = app.post("/fk", &json!({"arm": "left", "joints": QL, "links": true})).await;
    let (_, right) =
        app.post("/fk", &json!({"arm": "right", "joints": QR, "links": true, "tool": tool})).await;
    // A JointState: both arms' names in a shuffled order, with head_pan and a gripper joint.
    let mut names = vec!["head_pan".to_string(), "l_gripper_l_finger_joint".to_string()];
    let mut positions = vec![0.3, 0.01];
    for k in (0..7).rev() {
        names.push(format!("right_{}", NAMES[k]));
        positions.push(QR[k]);
        names.push(format!("left_{}", NAMES[k]));
        positions.push(QL[k]);
    }
    let forms = [
        json!(fourteen()),
        json!({"left": QL, "right": QR}),
        json!({"left": {"s0": QL[0], "s1": QL[1], "e0": QL[2], "e1": QL[3], "w0": QL[4], "w1": QL[5], "w2": QL[6]}, "right": QR}),
        json!({"name": names, "position": positions}),
    ];
    for joints in forms {
        let (status, body) = app
            .post("/fk", &json!({"arm": "both", "joints": joints, "links": true, "tool": {"right": tool}}))
            .await;
        assert_eq!(status, 200, "{body}");
        assert_eq!(body["arm"], "both");
        assert_eq!(body["left"]["pose"], left["pose"], "{joints}");
        assert_eq!(body["left"]["links"], left["links"]);
        assert_eq!(body["right"]["pose"], right["pose"]);
        assert_eq!(body["right"]["links"], right["links"]);
    }
    // A batch, and one arm only.
    let (status, body) =
        app.post("/fk", &json!({"arm": "both", "configurations": [fourteen(), {"right": QR}]})).await;
    assert_eq!(status, 200, "{body}");
    let r = body["results"].as_array().unwrap();
    assert_eq!(r.len(), 2);
    assert_eq!(r[0]["left"]["pose"], left["pose"]);
    assert!(r[1].get("left").is_none());
    let (_, right_hand) = app.post("/fk", &json!({"arm": "right", "joints": QR})).await;
    assert_eq!(r[1]["right"]["pose"], right_hand["pose"]);
}

#[tokio::test]
async fn ik_of_two_hands_reaches_both_targets() {
    let app = spawn_app().await;
    let (_, fk) = app.post("/fk", &json!({"arm": "both", "joints": {"left": QL, "right": QR}})).await;
    let target = json!({"left": pose_in(&fk["left"]["pose"]), "right": pose_in(&fk["right"]["pose"])});
    let (status, body) = app.post("/ik", &json!({"arm": "both", "target": target, "solutions": 2})).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["arm"], "both");
    assert_eq!(body["status"], "solved");
    let sols = body["solutions"].as_array().unwrap();
    assert_eq!(sols.len(), 2);
    for s in sols {
        let q = json!({"left": joints_of(&s["joints"]["left"]), "right": joints_of(&s["joints"]["right"])});
        let (_, reached) = app.post("/fk", &json!({"arm": "both", "joints": q})).await;
        for side in ["left", "right"] {
            let (a, b) = (position(&reached[side]["pose"]), position(&fk[side]["pose"]));
            let d = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
            assert!(d <= 1e-6, "{side}: {d}");
            assert!(s["target_error"][side]["position"].as_f64().unwrap() <= 1e-6);
            assert!(s["target_error"][side]["orientation"].as_f64().unwrap() <= 1e-6);
        }
        assert!(s.get("relative_error").is_none());
    }
}

#[tokio::test]
async fn ik_with_a_relative_pose_holds_the_right_hand_in_the_left_hands_frame() {
    let app = spawn_app().await;
    let (_, fk) = app.post("/fk", &json!({"arm": "both", "joints": fourteen()})).await;
    // The right hand 0.3 m along the left hand's z axis, facing it.
    let relative = json!({"position": {"x": 0.0, "y": 0.0, "z": 0.3}, "rpy": {"roll": std::f64::consts::PI, "pitch": 0.0, "yaw": 0.0}});
    let left_target = json!({"position": {"x": 0.75, "y": 0.15, "z": 0.05}, "rpy": {"roll": std::f64::consts::FRAC_PI_2, "pitch": 0.0, "yaw": 0.0}});
    let _ = fk;
    for (target, free_left) in [(json!({"left": left_target}), false), (Value::Null, true)] {
        let mut req = json!({"arm": "both", "relative_pose": relative, "random_seed": 3});
        if !target.is_null() {
            req["target"] = target;
        }
        let (status, body) = app.post("/ik", &req).await;
        assert_eq!(status, 200, "{body}");
        assert_eq!(body["status"], "solved", "{body}");
        let s = &body["solutions"][0];
        assert!(s["relative_error"]["position"].as_f64().unwrap() <= 1e-6);
        assert!(s["relative_error"]["orientation"].as_f64().unwrap() <= 1e-6);
        assert_eq!(s["target_error"].get("left").is_none(), free_left);
        // Checked again with /fk: the right hand 0.3 m from the left one, along the left z.
        let q = json!({"left": joints_of(&s["joints"]["left"]), "right": joints_of(&s["joints"]["right"])});
        let (_, reached) = app.post("/fk", &json!({"arm": "both", "joints": q})).await;
        let (l, r) = (position(&reached["left"]["pose"]), position(&reached["right"]["pose"]));
        let rot = &reached["left"]["pose"]["rotation"];
        let z = [rot[0][2].as_f64().unwrap(), rot[1][2].as_f64().unwrap(), rot[2][2].as_f64().unwrap()];
        for i in 0..3 {
            assert!((r[i] - (l[i] + 0.3 * z[i])).abs() <= 1e-6, "axis {i}: {l:?} {r:?} {z:?}");
        }
        if !free_left {
            assert!(
                (l[0] - 0.75).abs() <= 1e-6 && (l[1] - 0.15).abs() <= 1e-6 && (l[2] - 0.05).abs() <= 1e-6
            );
        }
    }
}

#[tokio::test]
async fn per_arm_seed_fixed_and_tool_are_keyed_by_arm() {
    let app = spawn_app().await;
    let tool =
        json!({"position": {"x": 0.0, "y": 0.0, "z": 0.12}, "rpy": {"roll": 0.0, "pitch": 0.0, "yaw": 0.0}});
    let (_, fk) = app
        .post("/fk", &json!({"arm": "both", "joints": {"left": QL, "right": QR}, "tool": {"left": tool}}))
        .await;
    let (status, body) = app
        .post(
            "/ik",
            &json!({
                "arm": "both",
                "target": {"left": pose_in(&fk["left"]["pose"])},
                "tool": {"left": tool},
                "fixed": {"left": {"e0": QL[2]}},
                "seed": {"left": QL, "right": QR},
            }),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "solved");
    let s = &body["solutions"][0];
    assert_eq!(s["joints"]["left"]["e0"].as_f64(), Some(QL[2]));
    // The free right arm stays at its seed; the left tool is at its target.
    assert_eq!(joints_of(&s["joints"]["right"]), QR.to_vec());
    let (a, b) = (position(&s["pose"]["left"]), position(&fk["left"]["pose"]));
    assert!((0..3).all(|i| (a[i] - b[i]).abs() <= 1e-6), "{a:?} {b:?}");
    assert!(s["target_error"].get("right").is_none());
}

#[tokio::test]
async fn bad_both_arm_inputs_are_422_at_the_field() {
    let app = spawn_app().await;
    let pose =
        json!({"position": {"x": 0.7, "y": 0.2, "z": 0.1}, "rpy": {"roll": 3.0, "pitch": 0.0, "yaw": 0.0}});
    let mut thirteen = fourteen();
    thirteen.pop();
    let cases = [
        ("/fk", json!({"arm": "both", "joints": thirteen}), "/joints"),
        ("/fk", json!({"arm": "both", "joints": {"left": QL, "middle": QR}}), "/joints"),
        ("/fk", json!({"arm": "both", "joints": {"left": QL, "right": [0, 0, 0]}}), "/joints/right"),
        ("/fk", json!({"arm": "left", "joints": fourteen()}), "/joints"),
        ("/fk", json!({"arm": "left", "joints": QL, "tool": {"left": pose}}), "/tool"),
        (
            "/ik",
            json!({"arm": "both", "target": {"left": pose, "right": pose}, "relative_pose": pose}),
            "/relative_pose",
        ),
        ("/ik", json!({"arm": "both", "target": {"left": pose, "centre": pose}}), "/target"),
        ("/ik", json!({"arm": "both", "target": pose}), "/target"),
        ("/ik", json!({"arm": "both", "target": {}}), "/target"),
        ("/ik", json!({"arm": "left", "target": pose, "relative_pose": pose}), "/relative_pose"),
        ("/ik", json!({"arm": "both", "target": {"left": pose}, "seed": thirteen}), "/seed"),
        ("/ik", json!({"arm": "both", "target": {"left": pose}, "fixed": {"e0": 0.0}}), "/fixed/e0"),
        ("/ik", json!({"arm": "both", "target": {"left": pose}, "method": "geometric"}), "/method"),
        ("/jacobian", json!({"arm": "both", "joints": fourteen()}), "/arm"),
        ("/velocity", json!({"arm": "both", "joints": fourteen(), "joint_velocities": fourteen()}), "/arm"),
        ("/dynamics", json!({"arm": "both", "joints": fourteen()}), "/arm"),
    ];
    for (path, body, pointer) in cases {
        let (status, answer) = app.post(path, &body).await;
        // An unknown key of an untagged field is refused by serde at the field (400 or 422).
        if pointer == "/target" && body["target"].get("centre").is_some() {
            assert!(status == 422 || status == 400, "{path} {body}: {status} {answer}");
            continue;
        }
        assert_problem(status, &answer, 422, None);
        let errors = answer["errors"].as_array().unwrap_or_else(|| panic!("{path} {body}: {answer}"));
        assert!(
            errors.iter().any(|e| e["pointer"].as_str().is_some_and(|p| p.starts_with(pointer))),
            "{path} {body}: no error at {pointer} in {answer}"
        );
    }
}

#[tokio::test]
async fn a_null_per_arm_value_is_that_arm_left_out() {
    let app = spawn_app().await;
    let tool = json!({"position": {"x": 0, "y": 0, "z": 0.1}, "rpy": [0, 0, 0]});
    let joints = json!({"left": QL, "right": QR});
    let (s1, with_null) = app
        .post("/fk", &json!({"arm": "both", "joints": joints, "tool": {"left": tool, "right": null}}))
        .await;
    let (s2, left_out) =
        app.post("/fk", &json!({"arm": "both", "joints": joints, "tool": {"left": tool}})).await;
    let (s3, no_tool) = app.post("/fk", &json!({"arm": "both", "joints": joints})).await;
    assert_eq!((s1, s2, s3), (200, 200, 200), "{with_null} {left_out} {no_tool}");
    assert_eq!(with_null, left_out);
    assert_eq!(with_null["right"], no_tool["right"]);
    assert_ne!(with_null["left"], no_tool["left"], "the left tool moves the left pose");
}
