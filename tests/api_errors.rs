//! Every error class answers problem+json with the right status and a pointer to the field.

mod common;

use common::*;
use serde_json::{Value, json};

async fn raw(
    app: &TestApp,
    method: reqwest::Method,
    path: &str,
    content_type: Option<&str>,
    body: Vec<u8>,
) -> (u16, String, Value) {
    let mut req = app.client.request(method, app.url(path)).body(body);
    if let Some(ct) = content_type {
        req = req.header("content-type", ct);
    }
    let res = req.send().await.expect("request");
    let status = res.status().as_u16();
    let ct = res.headers().get("content-type").map(|v| v.to_str().unwrap().to_string()).unwrap_or_default();
    let text = res.text().await.unwrap();
    (status, ct, serde_json::from_str(&text).unwrap_or(Value::Null))
}

#[tokio::test]
async fn framework_rejections_are_problem_json() {
    let app = spawn_app().await;
    let json_ct = Some("application/json");
    type Case<'a> = (reqwest::Method, &'a str, Option<&'a str>, Vec<u8>, u16);
    let cases: Vec<Case> = vec![
        (reqwest::Method::POST, "/fk", json_ct, b"{\"joints\": [0,0,".to_vec(), 400),
        (reqwest::Method::POST, "/fk", json_ct, b"{\"joints\": [NaN,0,0,0,0,0,0]}".to_vec(), 400),
        (reqwest::Method::POST, "/fk", json_ct, b"{\"joints\": [1e400,0,0,0,0,0,0]}".to_vec(), 400),
        (reqwest::Method::POST, "/fk", json_ct, b"{\"joints\": [0,0,0,0,0,0,0]} trailing".to_vec(), 400),
        (reqwest::Method::POST, "/fk", json_ct, vec![b'{', 0xff, 0xfe, b'}'], 400),
        (reqwest::Method::POST, "/fk", None, b"{\"joints\": [0,0,0,0,0,0,0]}".to_vec(), 415),
        (reqwest::Method::POST, "/fk", Some("text/plain"), b"{\"joints\": [0,0,0,0,0,0,0]}".to_vec(), 415),
        (reqwest::Method::GET, "/fk", None, vec![], 405),
        (reqwest::Method::DELETE, "/robot", None, vec![], 405),
        (reqwest::Method::GET, "/no-such-route", None, vec![], 404),
        (reqwest::Method::POST, "/fk", json_ct, vec![b' '; 9 * 1024 * 1024], 413),
    ];
    for (method, path, ct, body, expected) in cases {
        let (status, content_type, problem) = raw(&app, method.clone(), path, ct, body).await;
        assert_eq!(status, expected, "{method} {path}: {problem}");
        assert_eq!(content_type, "application/problem+json", "{method} {path}");
        assert_problem(status, &problem, expected, None);
    }
    // Deep nesting is refused, not a stack overflow.
    let deep = format!("{{\"joints\": {}{}}}", "[".repeat(5000), "]".repeat(5000));
    let (status, _, problem) = raw(&app, reqwest::Method::POST, "/fk", json_ct, deep.into_bytes()).await;
    assert_problem(status, &problem, 400, None);
    // And the server still answers.
    assert_eq!(app.post("/fk", &json!({"joints": [0, 0, 0, 0, 0, 0, 0]})).await.0, 200);
}

#[tokio::test]
async fn shape_errors_point_at_the_field() {
    let app = spawn_app().await;
    let cases = [
        (json!({"joints": [0, 0, 0, 0, 0, 0]}), "/joints"),
        (json!({"joints": [0, 0, 0, 0, 0, 0, 0, 0]}), "/joints"),
        (json!({"joints": [0, 0, "x", 0, 0, 0, 0]}), "/joints/2"),
        (json!({"joints": [0, 0, null, 0, 0, 0, 0]}), "/joints/2"),
        (json!({"joints": [0, 0, [1], 0, 0, 0, 0]}), "/joints/2"),
        (
            json!({"joints": {"s0": 0, "s1": 0, "e0": 0, "e1": 0, "w0": 0, "w1": 0, "wrist": 0}}),
            "/joints/wrist",
        ),
        (json!({"joints": {"s0": 0, "s1": 0, "e0": 0, "e1": 0, "w0": 0, "w1": 0}}), "/joints/w2"),
        (
            json!({"arm": "left", "joints": {"right_s0": 0, "s1": 0, "e0": 0, "e1": 0, "w0": 0, "w1": 0, "w2": 0}}),
            "/joints/right_s0",
        ),
        (
            json!({"joints": {"s0": 0, "left_s0": 0, "s1": 0, "e0": 0, "e1": 0, "w0": 0, "w1": 0, "w2": 0}}),
            "/joints/s0",
        ),
        (json!({"joints": "zeros"}), "/joints"),
        (json!({"joints": [0, 0, 0, 0, 0, 0, 0], "arm": "middle"}), "/arm"),
        (json!({"joints": [0, 0, 0, 0, 0, 0, 0], "frame": "world"}), "/frame"),
        (json!({"joints": [0, 0, 0, 0, 0, 0, 0], "model": "mdh"}), "/model"),
        (json!({"joints": [0, 0, 0, 0, 0, 0, 0], "angle_unit": "grad"}), "/angle_unit"),
        (json!({"joints": [0, 0, 0, 0, 0, 0, 0], "links": "yes"}), "/links"),
        (json!({"configurations": []}), "/configurations"),
        (json!({"joints": [0, 0, 0, 0, 0, 0, 0], "configurations": [[0, 0, 0, 0, 0, 0, 0]]}), ""),
        (json!({}), ""),
        (json!({"joints": [0, 0, 0, 0, 0, 0, 0], "tool": {"position": {"x": 0, "y": 0, "z": 0}}}), "/tool"),
        (
            json!({"joints": [0, 0, 0, 0, 0, 0, 0], "tool": {"position": {"x": 0, "y": 0, "z": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 0}}}),
            "/tool/orientation",
        ),
        (
            json!({"joints": [0, 0, 0, 0, 0, 0, 0], "tool": {"position": {"x": 0, "y": 0, "z": 0}, "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}}),
            "/tool/rotation",
        ),
    ];
    for (body, pointer) in cases {
        let (status, problem) = app.post("/fk", &body).await;
        assert_problem(status, &problem, 422, Some(pointer));
    }
    // Unknown fields are refused and named.
    let (status, problem) = app.post("/fk", &json!({"joints": [0, 0, 0, 0, 0, 0, 0], "jionts": 1})).await;
    assert_problem(status, &problem, 422, None);
    assert!(problem["detail"].as_str().unwrap().contains("jionts"), "{problem}");
}

#[tokio::test]
async fn batch_cap_is_a_422_naming_it() {
    let app =
        spawn_app_with(baxter_kinematics::api::ServiceLimits { max_batch: 5, ..Default::default() }).await;
    let configs = vec![[0.0; 7]; 6];
    let (status, problem) = app.post("/fk", &json!({"configurations": configs})).await;
    assert_problem(status, &problem, 422, Some("/configurations"));
    assert_eq!(
        problem["errors"][0]["detail"], "a batch holds at most 5 items (the server's cap), found 6",
        "{problem}"
    );
    let (status, body) = app.post("/fk", &json!({"configurations": vec![[0.0; 7]; 5]})).await;
    assert_eq!(status, 200, "{body}");
}

/// A value of the wrong type is said in JSON's words, at its pointer: a name (an enum) given as a
/// number lists the names, a pose given as a string expects an object, a number given as an
/// array expects a number. No Rust type name reaches the client.
#[tokio::test]
async fn wrong_types_are_said_in_json_words() {
    let app = spawn_app().await;
    let q = json!([0, -0.5, 0, 1, 0, 0.5, 0]);
    let waypoints = json!([q, [0.2, -0.5, 0, 1, 0, 0.5, 0]]);
    for (path, body, pointer, detail) in [
        (
            "/trajectory",
            json!({"waypoints": waypoints, "profile": 1}),
            "/profile",
            "invalid type: a number, expected one of `quintic`, `cubic`, `trapezoidal`, `time_optimal`",
        ),
        (
            "/jacobian",
            json!({"joints": q, "expressed_in": null}),
            "/expressed_in",
            "invalid type: null, expected `frame` or `end_effector`",
        ),
        ("/fk", json!({"joints": q, "tool": "x"}), "/tool", "invalid type: string \"x\", expected an object"),
        (
            "/trajectory",
            json!({"waypoints": waypoints, "dt": [0.01]}),
            "/dt",
            "invalid type: an array, expected a number",
        ),
    ] {
        let (status, problem) = app.post(path, &body).await;
        assert_problem(status, &problem, 422, Some(pointer));
        let got = problem["errors"][0]["detail"].as_str().unwrap();
        assert!(got.contains(detail), "{path} {body}: {got}");
        for rust in ["f64", "usize", "u64", "struct ", "PoseIn"] {
            assert!(!got.contains(rust), "{path} {body}: {got}");
        }
    }
}

/// An object of the contract given as an array of its fields in order is refused at its pointer,
/// on every endpoint that reads one (serde's derive would take it: `"tolerance": [1e-3, 1e-2]` as
/// position and orientation). Positions and rpy stay readable as arrays: their order is `x, y, z`
/// and `roll, pitch, yaw`.
#[tokio::test]
async fn objects_given_as_arrays_of_their_fields_are_refused() {
    let app = spawn_app().await;
    let q = json!([0, -0.5, 0, 1, 0, 0.5, 0]);
    let pose = json!({"position": [0.6, 0.2, 0.3], "rpy": [3.0, 0, 0]});
    let quaternion = json!({"x": 0, "y": 1, "z": 0, "w": 0});
    let ros_pose = json!({"position": {"x": 0.6, "y": 0.2, "z": 0.3}, "orientation": quaternion});
    let sdk = "/ExternalTools/left/PositionKinematicsNode/IKService";
    for (path, body, pointer) in [
        ("/ik", json!({"target": pose, "tolerance": [1e-3, 1e-2]}), "/tolerance"),
        ("/ik", json!({"target": [[0.6, 0.2, 0.3], quaternion, null, null]}), "/target"),
        ("/fk", json!({"joints": q, "tool": [[0, 0, 0.1], null, null, [0, 0, 0]]}), "/tool"),
        ("/velocity", json!({"joints": q, "twist": [[0.1, 0, 0], [0, 0, 0]]}), "/twist"),
        (
            "/velocity",
            json!({"joints": q, "twist": {"linear": [0.1, 0, 0], "angular": [0, 0, 0]}, "damping": [0.04, 0.1]}),
            "/damping",
        ),
        (
            "/velocity",
            json!({"configurations": [[q, {"linear": [0.1, 0, 0], "angular": [0, 0, 0]}]]}),
            "/configurations/0",
        ),
        ("/dynamics", json!({"joints": q, "payload": [1.0, [0, 0, 0.1]]}), "/payload"),
        (
            "/collision",
            json!({"obstacles": [["bar", "box", [0.1, 0.1, 0.1], {"position": [0.5, 0, 0]}]]}),
            "/obstacles/0",
        ),
        ("/workspace", json!({"samples": 1000, "slices": [["z", 0.2]]}), "/slices/0"),
        ("/simulate", json!({"joints": q, "control": "pd", "gains": [100.0, 20.0]}), "/gains"),
        ("/simulate", json!({"joints": q, "control": "pd", "trajectory": [[q, q]]}), "/trajectory"),
        (
            sdk,
            json!({"pose_stamp": [[{"seq": 0, "stamp": {"secs": 0, "nsecs": 0}, "frame_id": "base"}, ros_pose]]}),
            "/pose_stamp/0",
        ),
        (
            sdk,
            json!({"pose_stamp": [{"header": {}, "pose": [{"x": 0.6, "y": 0.2, "z": 0.3}, quaternion]}]}),
            "/pose_stamp/0/pose",
        ),
    ] {
        let (status, problem) = app.post(path, &body).await;
        assert_problem(status, &problem, 422, Some(pointer));
        let at = problem["errors"].as_array().unwrap().iter().find(|e| e["pointer"] == pointer).unwrap();
        assert!(
            at["detail"].as_str().unwrap().contains("an array, expected an object"),
            "{path} {body}: {problem}"
        );
    }
    // Positions and rpy as arrays are read as before: the same pose as objects, the same joints.
    let objects =
        json!({"position": {"x": 0.6, "y": 0.2, "z": 0.3}, "rpy": {"roll": 3.0, "pitch": 0, "yaw": 0}});
    let (status, arrays) = app.post("/ik", &json!({"target": pose, "seed": q})).await;
    assert_eq!(status, 200, "{arrays}");
    let (_, objects) = app.post("/ik", &json!({"target": objects, "seed": q})).await;
    assert_eq!(arrays["solutions"][0]["joints"], objects["solutions"][0]["joints"]);
}

/// A request refused for its envelope (neither one problem nor a batch) still hears of the option
/// errors found before: every error at once, not one round trip each.
#[tokio::test]
async fn the_envelope_s_refusal_keeps_the_option_errors_found_before_it() {
    let app = spawn_app().await;
    let bad_tool =
        json!({"position": {"x": 0, "y": 0, "z": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 2}});
    for path in ["/fk", "/jacobian", "/ik"] {
        let (status, v) = app.post(path, &json!({"tool": bad_tool})).await;
        assert_eq!(status, 422, "{path}: {v}");
        let pointers: Vec<&str> =
            v["errors"].as_array().unwrap().iter().map(|e| e["pointer"].as_str().unwrap()).collect();
        assert!(pointers.iter().any(|p| p.starts_with("/tool")), "{path}: {v}");
        assert!(pointers.contains(&""), "{path}: the envelope's refusal is missing: {v}");
    }
}
