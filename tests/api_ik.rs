//! `POST /ik` through HTTP: round trips through `/fk`, batches, frames, units, tools, fixed
//! joints, several solutions, the geometric method, unreachable targets and invalid requests.

mod common;

use std::time::{Duration, Instant};

use common::*;
use serde_json::{Value, json};

const NAMES: [&str; 7] = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];

fn joints(v: &Value) -> [f64; 7] {
    std::array::from_fn(|k| v[NAMES[k]].as_f64().unwrap_or_else(|| panic!("{v}")))
}

/// The pose `/fk` gives for `q` in `frame`, as an IK target (position + quaternion).
async fn fk_target(app: &TestApp, arm: &str, frame: &str, q: [f64; 7], extra: Value) -> Value {
    let mut body = json!({"arm": arm, "frame": frame, "joints": q});
    for (k, v) in extra.as_object().unwrap() {
        body[k] = v.clone();
    }
    let (status, r) = app.post("/fk", &body).await;
    assert_eq!(status, 200, "{r}");
    json!({"position": r["pose"]["position"], "orientation": r["pose"]["orientation"]})
}

fn position_distance(a: &Value, b: &Value) -> f64 {
    ["x", "y", "z"]
        .iter()
        .map(|c| (a[c].as_f64().unwrap() - b[c].as_f64().unwrap()).powi(2))
        .sum::<f64>()
        .sqrt()
}

fn quaternion_angle(a: &Value, b: &Value) -> f64 {
    let dot: f64 = ["x", "y", "z", "w"].iter().map(|c| a[c].as_f64().unwrap() * b[c].as_f64().unwrap()).sum();
    2.0 * dot.abs().min(1.0).acos()
}

#[tokio::test]
async fn solutions_reproduce_the_target_through_fk_in_every_frame() {
    let app = spawn_app().await;
    let q = [0.3, -0.6, 0.4, 1.3, -0.5, 0.9, 0.2];
    for (arm, frame) in [("left", "base"), ("right", "arm_mount"), ("left", "shoulder")] {
        let target = fk_target(&app, arm, frame, q, json!({})).await;
        let (status, body) = app.post("/ik", &json!({"arm": arm, "frame": frame, "target": target})).await;
        assert_eq!(status, 200, "{body}");
        assert_eq!(body["status"], "solved", "{body}");
        assert_eq!(body["arm"], arm);
        assert_eq!(body["frame"], frame);
        assert_eq!(body["units"], json!({"length": "m", "angle": "rad"}));
        let s = &body["solutions"][0];
        assert!(s["position_error"].as_f64().unwrap() <= 1e-6);
        assert!(s["orientation_error"].as_f64().unwrap() <= 1e-6);
        let back = fk_target(&app, arm, frame, joints(&s["joints"]), json!({})).await;
        assert!(position_distance(&back["position"], &target["position"]) <= 1e-6);
        assert!(quaternion_angle(&back["orientation"], &target["orientation"]) <= 2e-6);
        // The reported pose is the one FK gives.
        assert!(position_distance(&s["pose"]["position"], &back["position"]) < 1e-12);
    }
}

#[tokio::test]
async fn batch_results_are_in_order_and_the_same_request_gives_the_same_answer() {
    let app = spawn_app().await;
    let mut targets = Vec::new();
    for i in 0..12 {
        let t = i as f64 / 12.0;
        let q = [
            -1.0 + 2.0 * t,
            -1.5 + 2.0 * t,
            -2.0 + 4.0 * t,
            0.2 + 2.0 * t,
            2.5 - 5.0 * t,
            -1.0 + 2.5 * t,
            1.0,
        ];
        targets.push(fk_target(&app, "left", "base", q, json!({})).await);
    }
    let mut far = targets[0].clone();
    far["position"]["x"] = json!(3.0);
    targets.push(far);
    // A budget no search here comes near (debug build, loaded machine): the answer is then a pure
    // function of the request.
    let req = json!({"targets": targets, "timeout_ms": 1000, "random_seed": 7});
    let (status, a) = app.post("/ik", &req).await;
    assert_eq!(status, 200, "{a}");
    let results = a["results"].as_array().unwrap();
    assert_eq!(results.len(), 13);
    assert!(a.get("status").is_none());
    for (r, t) in results.iter().zip(&targets).take(12) {
        assert_eq!(r["status"], "solved", "{r}");
        assert!(position_distance(&r["solutions"][0]["pose"]["position"], &t["position"]) <= 1e-6);
    }
    assert_eq!(results[12]["status"], "no_solution");
    let (_, b) = app.post("/ik", &req).await;
    assert_eq!(a, b, "the same request gave different answers");
}

#[tokio::test]
async fn unreachable_target_gets_the_closest_pose_within_the_budget() {
    let app = spawn_app().await;
    let t0 = Instant::now();
    let (status, body) = app
        .post(
            "/ik",
            &json!({"target": {"position": {"x": 2.6, "y": 0.3, "z": 0.2}, "rpy": {"roll": 0, "pitch": 0, "yaw": 0}}, "timeout_ms": 200}),
        )
        .await;
    assert!(t0.elapsed() < Duration::from_millis(1500));
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "no_solution");
    assert_eq!(body["solutions"], json!([]));
    let c = &body["closest"];
    let e = c["position_error"].as_f64().unwrap();
    assert!(e > 1.0 && e < 2.6, "{e}");
    let target = json!({"x": 2.6, "y": 0.3, "z": 0.2});
    assert!((position_distance(&c["pose"]["position"], &target) - e).abs() < 1e-9);
    let q = joints(&c["joints"]);
    let (status, _) = app.post("/fk", &json!({"joints": q})).await;
    assert_eq!(status, 200, "the closest joints are inside the limits");
}

#[tokio::test]
async fn fixed_joints_position_mode_degrees_and_tool() {
    let app = spawn_app().await;
    let q = [0.2, -0.4, 0.0, 1.1, 0.3, 0.7, -0.5];
    let tool =
        json!({"position": {"x": 0.0, "y": 0.0, "z": 0.1}, "rpy": {"roll": 0.0, "pitch": 0.0, "yaw": 0.0}});
    let target = fk_target(&app, "right", "base", q, json!({"tool": tool})).await;
    // E0 fixed (full ROS name), the paper's assumption.
    let (status, body) = app
        .post("/ik", &json!({"arm": "right", "target": target, "tool": tool, "fixed": {"right_e0": 0.0}}))
        .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "solved", "{body}");
    assert_eq!(body["solutions"][0]["joints"]["e0"].as_f64(), Some(0.0));
    assert!(position_distance(&body["solutions"][0]["pose"]["position"], &target["position"]) <= 1e-6);
    // Position only, in degrees: the seed and fixed values are degrees too.
    let (status, body) = app
        .post(
            "/ik",
            &json!({"arm": "right", "target": target, "mode": "position", "angle_unit": "deg",
                    "fixed": {"w2": 10.0}, "seed": [10, -20, 0, 60, 20, 40, 10]}),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "solved", "{body}");
    assert_eq!(body["units"]["angle"], "deg");
    let s = &body["solutions"][0];
    assert_eq!(s["joints"]["w2"].as_f64(), Some(10.0));
    assert!(s["joints"]["e1"].as_f64().unwrap() > 1.0, "joints are in degrees: {s}");
    // The hand (no tool given) reaches the tool target's position.
    assert!(position_distance(&s["pose"]["position"], &target["position"]) <= 1e-6);
}

#[tokio::test]
async fn several_distinct_solutions_sorted_nearest_to_the_seed() {
    let app = spawn_app().await;
    let target = fk_target(&app, "left", "base", [0.1, -0.5, 0.3, 1.2, 0.2, 0.8, 0.0], json!({})).await;
    let (status, body) = app.post("/ik", &json!({"target": target, "solutions": 6, "timeout_ms": 500})).await;
    assert_eq!(status, 200, "{body}");
    let sols = body["solutions"].as_array().unwrap();
    assert_eq!(sols.len(), 6, "{body}");
    for (i, a) in sols.iter().enumerate() {
        for b in &sols[i + 1..] {
            let (qa, qb) = (joints(&a["joints"]), joints(&b["joints"]));
            let gap = (0..7).map(|k| (qa[k] - qb[k]).abs()).fold(0.0, f64::max);
            assert!(gap >= 0.1, "{gap}");
            assert!(a["distance_from_seed"].as_f64() <= b["distance_from_seed"].as_f64());
        }
    }
}

#[tokio::test]
async fn geometric_method_reports_every_branch_with_its_true_error_and_refines_to_exact() {
    let app = spawn_app().await;
    let target = fk_target(&app, "left", "base", [0.4, -0.3, 0.0, 1.4, -0.6, 1.0, 0.5], json!({})).await;
    let (status, body) = app.post("/ik", &json!({"target": target, "method": "geometric"})).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["method"], "geometric");
    assert_eq!(body["status"], "solved", "{body}");
    let sols = body["solutions"].as_array().unwrap();
    assert!(!sols.is_empty() && sols.len() <= 8);
    for s in sols {
        assert_eq!(s["joints"]["e0"].as_f64(), Some(0.0));
        // The paper drops the 10 mm W0–W1 offset: the hand lands exactly that far off.
        assert!((s["position_error"].as_f64().unwrap() - 0.010).abs() < 1e-9, "{s}");
        assert!(s["orientation_error"].as_f64().unwrap() < 1e-9);
        let (status, _) = app.post("/fk", &json!({"joints": joints(&s["joints"])})).await;
        assert_eq!(status, 200, "inside the limits");
    }
    let (status, body) =
        app.post("/ik", &json!({"target": target, "method": "geometric", "refine": true})).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "solved", "{body}");
    for s in body["solutions"].as_array().unwrap() {
        assert!(s["position_error"].as_f64().unwrap() <= 1e-6);
        assert!(s["orientation_error"].as_f64().unwrap() <= 1e-6);
        assert_eq!(s["joints"]["e0"].as_f64(), Some(0.0));
    }
}

#[tokio::test]
async fn degenerate_and_invalid_requests_are_rejected() {
    let app = spawn_app().await;
    let good =
        json!({"position": {"x": 0.6, "y": 0.4, "z": 0.2}, "orientation": {"x": 0, "y": 1, "z": 0, "w": 0}});
    let zero_q =
        json!({"position": {"x": 0.6, "y": 0.4, "z": 0.2}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 0}});
    let cases: Vec<(Value, u16, Option<&str>)> = vec![
        (json!({"target": zero_q}), 422, Some("/target/orientation")),
        (json!({"targets": [good, zero_q]}), 422, Some("/targets/1/orientation")),
        (json!({"target": {"position": {"x": 0.6, "y": 0.4, "z": 0.2}}}), 422, Some("/target")),
        (
            json!({"target": {"position": {"x": "NaN", "y": 0.4, "z": 0.2}, "rpy": {"roll": 0, "pitch": 0, "yaw": 0}}}),
            422,
            Some("/target/position/x"),
        ),
        (json!({"target": good, "timeout_ms": 5000}), 422, Some("/timeout_ms")),
        (json!({"target": good, "timeout_ms": 0}), 422, Some("/timeout_ms")),
        (json!({"target": good, "solutions": 0}), 422, Some("/solutions")),
        (json!({"target": good, "solutions": 1000}), 422, Some("/solutions")),
        (json!({"target": good, "tolerance": {"position": -1.0}}), 422, Some("/tolerance/position")),
        (json!({"target": good, "fixed": {"e1": 5.0}}), 422, Some("/fixed/e1")),
        (json!({"target": good, "fixed": {"elbow": 0.0}}), 422, Some("/fixed/elbow")),
        (json!({"target": good, "seed": [0, 0, 0]}), 422, Some("/seed")),
        (json!({"target": good, "method": "geometric", "mode": "position"}), 422, Some("/mode")),
        (json!({"target": good, "method": "geometric", "fixed": {"w0": 0.0}}), 422, Some("/fixed/w0")),
        (json!({"target": good, "targets": [good]}), 422, Some("")),
        (json!({"target": good, "method": "magic"}), 422, Some("/method")),
        (json!({}), 422, Some("")),
    ];
    for (body, expected, pointer) in cases {
        let (status, answer) = app.post("/ik", &body).await;
        assert_problem(status, &answer, expected, pointer);
    }
    // A NaN literal is not JSON.
    let res = app
        .client
        .post(app.url("/ik"))
        .header("content-type", "application/json")
        .body(r#"{"target": {"position": {"x": NaN, "y": 0, "z": 0}, "rpy": {"roll": 0, "pitch": 0, "yaw": 0}}}"#)
        .send()
        .await
        .unwrap();
    assert_eq!(res.status().as_u16(), 400);
}

#[tokio::test]
async fn a_target_at_the_edge_of_f64_gets_a_finite_error_not_null() {
    // Found by schemathesis: the squares of a 1.8e308 m offset overflowed, and the closest
    // pose's position_error was written as null.
    let app = spawn_app().await;
    let far = json!({"position": {"x": -1.7976931348623157e308, "y": 0.0, "z": 1.0e15}, "rpy": [0, 0, 0]});
    for body in [json!({"target": far, "refine": true}), json!({"arm": "both", "target": {"left": far}})] {
        let (status, answer) = app.post("/ik", &body).await;
        assert_eq!(status, 200, "{answer}");
        assert_eq!(answer["status"], "no_solution", "{answer}");
        let closest = &answer["closest"];
        let e = closest["position_error"]
            .as_f64()
            .or_else(|| closest["target_error"]["left"]["position"].as_f64())
            .unwrap_or_else(|| panic!("no finite position error: {closest}"));
        assert!(e.is_finite() && e >= 1.7976931348623157e308 * 0.999_999, "{e}");
    }
}
