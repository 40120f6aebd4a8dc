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
