//! `POST /ExternalTools/{limb}/PositionKinematicsNode/IKService` through reqwest: the Baxter SDK's
//! request examples are solved at the SDK's endpoint, seeds and seed modes behave as documented,
//! several poses are answered in order, and bad requests are 422s naming the field.

mod common;

use common::*;
use serde_json::{Value, json};

fn path(limb: &str) -> String {
    format!("/ExternalTools/{limb}/PositionKinematicsNode/IKService")
}

/// The poses of the SDK's `ik_service_client.py`, one per limb.
fn sdk_pose(limb: &str) -> Value {
    match limb {
        "left" => json!({
            "position": {"x": 0.657579481614, "y": 0.851981417433, "z": 0.0388352386502},
            "orientation": {"x": -0.366894936773, "y": 0.885980397775, "z": 0.108155782462, "w": 0.262162481772}
        }),
        _ => json!({
            "position": {"x": 0.656982770038, "y": -0.852598021641, "z": 0.0388609422173},
            "orientation": {"x": 0.367048116303, "y": 0.885911751787, "z": -0.108908281936, "w": 0.261868353356}
        }),
    }
}

fn stamped(pose: Value) -> Value {
    json!({"header": {"seq": 0, "stamp": {"secs": 1700000000, "nsecs": 5}, "frame_id": "base"}, "pose": pose})
}

/// The endpoint (`<limb>_gripper`) as a tool of `/fk`.
fn endpoint_tool() -> Value {
    json!({"position": {"x": 0.0, "y": 0.0, "z": 0.1577}, "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}})
}

/// The endpoint pose `/fk` gives for the answer's joints (by name).
async fn endpoint_of(app: &TestApp, limb: &str, joints: &Value) -> Value {
    let names = joints["name"].as_array().unwrap();
    let positions = joints["position"].as_array().unwrap();
    let q: serde_json::Map<String, Value> =
        names.iter().zip(positions).map(|(n, p)| (n.as_str().unwrap().to_string(), p.clone())).collect();
    let (status, fk) = app.post("/fk", &json!({"arm": limb, "joints": q, "tool": endpoint_tool()})).await;
    assert_eq!(status, 200, "{fk}");
    fk["pose"].clone()
}

fn assert_pose_close(got: &Value, want: &Value, tol: f64) {
    for axis in ["x", "y", "z"] {
        let d = (got["position"][axis].as_f64().unwrap() - want["position"][axis].as_f64().unwrap()).abs();
        assert!(d < tol, "position {axis}: {got} vs {want}");
    }
    // q and -q are the same rotation.
    let dot: f64 = ["x", "y", "z", "w"]
        .iter()
        .map(|k| got["orientation"][k].as_f64().unwrap() * want["orientation"][k].as_f64().unwrap())
        .sum();
    assert!(dot.abs() > 1.0 - tol, "orientation: {got} vs {want}");
}

#[tokio::test]
async fn the_sdk_examples_are_solved_at_the_sdk_endpoint() {
    let app = spawn_app().await;
    for limb in ["left", "right"] {
        let req = json!({"pose_stamp": [stamped(sdk_pose(limb))], "seed_angles": [], "seed_mode": 0});
        let (status, resp) = app.post(&path(limb), &req).await;
        assert_eq!(status, 200, "{resp}");
        assert_eq!(resp["isValid"], json!([true]), "{resp}");
        assert_eq!(resp["result_type"], json!([3]), "found from the service's own seed (SEED_NS_MAP)");
        let joints = &resp["joints"][0];
        let names: Vec<String> =
            ["s0", "s1", "e0", "e1", "w0", "w1", "w2"].iter().map(|j| format!("{limb}_{j}")).collect();
        assert_eq!(joints["name"], json!(names));
        assert_eq!(joints["position"].as_array().unwrap().len(), 7);
        let reached = endpoint_of(&app, limb, joints).await;
        assert_pose_close(&reached, &sdk_pose(limb), 1e-6);
    }
}

#[tokio::test]
async fn a_user_seed_is_used_and_reported() {
    let app = spawn_app().await;
    let q = json!([0.3, -0.4, 0.2, 1.2, -0.3, 0.8, 0.1]);
    let (_, fk) = app.post("/fk", &json!({"arm": "right", "joints": q, "tool": endpoint_tool()})).await;
    let pose = json!({"position": fk["pose"]["position"], "orientation": fk["pose"]["orientation"]});
    let names =
        ["right_w2", "right_w1", "right_w0", "right_e1", "right_e0", "right_s1", "right_s0", "head_pan"];
    let positions = [0.11, 0.81, -0.29, 1.21, 0.21, -0.39, 0.31, 0.0];
    for mode in [1, 0] {
        let req = json!({
            "pose_stamp": [stamped(pose.clone())],
            "seed_angles": [{"name": names, "position": positions}],
            "seed_mode": mode
        });
        let (status, resp) = app.post(&path("right"), &req).await;
        assert_eq!(status, 200, "{resp}");
        assert_eq!(resp["result_type"], json!([1]), "mode {mode}: SEED_USER");
        let got = resp["joints"][0]["position"].as_array().unwrap();
        for (k, v) in got.iter().enumerate() {
            assert!(
                (v.as_f64().unwrap() - q[k].as_f64().unwrap()).abs() < 0.05,
                "mode {mode}: near the seed: {resp}"
            );
        }
    }
}

#[tokio::test]
async fn seed_modes_current_and_nullspace_act_as_auto() {
    let app = spawn_app().await;
    for mode in [2, 3] {
        let req = json!({"pose_stamp": [stamped(sdk_pose("left"))], "seed_mode": mode});
        let (status, resp) = app.post(&path("left"), &req).await;
        assert_eq!(status, 200, "{resp}");
        assert_eq!(
            (resp["isValid"].clone(), resp["result_type"].clone()),
            (json!([true]), json!([3])),
            "mode {mode}"
        );
    }
}

#[tokio::test]
async fn several_poses_are_answered_in_order_and_an_unreachable_one_is_invalid() {
    let app = spawn_app().await;
    let far =
        json!({"position": {"x": 3.0, "y": 3.0, "z": 3.0}, "orientation": {"x": 0, "y": 1, "z": 0, "w": 0}});
    // A header may be left out (frame `base`), as may seeds and the mode; ROS 2 stamps are read too.
    let req = json!({"pose_stamp": [
        stamped(sdk_pose("left")),
        {"pose": far},
        {"header": {"stamp": {"sec": 1, "nanosec": 2}, "frame_id": "/base"}, "pose": sdk_pose("left")}
    ]});
    let (status, resp) = app.post(&path("left"), &req).await;
    assert_eq!(status, 200, "{resp}");
    assert_eq!(resp["isValid"], json!([true, false, true]));
    assert_eq!(resp["result_type"], json!([3, 0, 3]));
    assert_eq!(resp["joints"][1]["position"], json!([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]));
    assert_eq!(resp["joints"][1]["name"].as_array().unwrap().len(), 7);
    assert_eq!(resp["joints"][0], resp["joints"][2], "the same pose, the same answer");
}

#[tokio::test]
async fn bad_requests_are_422_naming_the_field() {
    let app = spawn_app().await;
    let ok = stamped(sdk_pose("left"));
    let mut world = ok.clone();
    world["header"]["frame_id"] = json!("world");
    let mut zero_q = ok.clone();
    zero_q["pose"]["orientation"] = json!({"x": 0, "y": 0, "z": 0, "w": 0});
    let cases = [
        (json!({"pose_stamp": []}), "/pose_stamp"),
        (json!({"pose_stamp": [world]}), "/pose_stamp/0/header/frame_id"),
        (json!({"pose_stamp": [zero_q]}), "/pose_stamp/0/pose/orientation"),
        (json!({"pose_stamp": [ok], "seed_mode": 7}), "/seed_mode"),
        (json!({"pose_stamp": [ok], "seed_mode": 300}), "/seed_mode"),
        (json!({"pose_stamp": [ok], "seed_mode": 1}), "/seed_angles"),
        (
            json!({"pose_stamp": [ok], "seed_angles": [{"name": ["left_s0"], "position": [0.0]}]}),
            "/seed_angles/0/name",
        ),
        (
            json!({"pose_stamp": [ok], "seed_angles": [{"name": ["left_s0"], "position": []}]}),
            "/seed_angles/0/position",
        ),
        (json!({"pose_stamp": [ok, ok], "seed_angles": [{"name": [], "position": []}]}), "/seed_angles"),
        (
            json!({"pose_stamp": [{"pose": {"position": {"x": 0, "y": 0}, "orientation": sdk_pose("left")["orientation"]}}]}),
            "/pose_stamp/0/pose/position",
        ),
        (json!({"pose_stamp": [ok], "extra": 1}), "/extra"),
    ];
    for (req, pointer) in cases {
        let (status, body) = app.post(&path("left"), &req).await;
        assert_problem(status, &body, 422, Some(pointer));
    }
    let (status, body) = app.post(&path("middle"), &json!({"pose_stamp": [ok]})).await;
    assert_problem(status, &body, 404, None);
    let detail = body["detail"].as_str().unwrap();
    assert!(detail.contains("there is no limb \"middle\"; the limb is \"left\" or \"right\""), "{detail}");
    // A capitalised limb is told to write it in lower case.
    let (status, body) = app.post(&path("Left"), &json!({"pose_stamp": [ok]})).await;
    assert_problem(status, &body, 404, None);
    let detail = body["detail"].as_str().unwrap();
    assert!(detail.contains("the limb is written in lower case: \"left\""), "{detail}");
}
