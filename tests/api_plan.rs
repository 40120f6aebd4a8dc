//! `POST /plan` through HTTP: one arm and both around obstacles, several goals, a pose goal, a
//! held object, determinism, the timed motion checked again by `/collision` at every sample, a
//! batch, CSV, timeouts and bad input.

mod common;

use common::*;
use serde_json::{Value, json};

const START: [f64; 7] = [-0.3, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];
const GOAL: [f64; 7] = [0.9, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];

/// A post right in the straight line's way: where `side`'s hand is halfway from START to GOAL
/// (the right arm's mirrored: s0 negated).
async fn post(app: &TestApp, side: &str) -> Value {
    let sign = if side == "left" { 1.0 } else { -1.0 };
    let mid: Vec<f64> =
        (0..7).map(|k| 0.5 * (START[k] + GOAL[k]) * if k == 0 { sign } else { 1.0 }).collect();
    let (_, fk) = app.post("/fk", &json!({"arm": side, "joints": mid})).await;
    let p = &fk["pose"]["position"];
    json!({"name": format!("post_{side}"), "shape": "box", "size": {"x": 0.12, "y": 0.12, "z": 0.7},
           "pose": {"position": {"x": p["x"], "y": p["y"], "z": p["z"]}}})
}

/// START and GOAL of the right arm: the left's mirrored.
fn mirrored(q: [f64; 7]) -> [f64; 7] {
    let mut m = q;
    m[0] = -q[0];
    m
}

fn positions(body: &Value) -> Vec<Value> {
    body["positions"].as_array().expect("positions").clone()
}

/// Every sample of the timed motion, checked by `/collision` (the whole robot, the same world).
async fn assert_motion_free(app: &TestApp, body: &Value, request: &Value, arm: &str) {
    let configurations: Vec<Value> = positions(body)
        .into_iter()
        .map(|p| match arm {
            "both" => p,
            side => {
                let other = if side == "left" { "right" } else { "left" };
                let mut m = serde_json::Map::new();
                m.insert(side.into(), p);
                if let Some(o) = request.get("other_arm") {
                    m.insert(other.into(), o.clone());
                }
                Value::Object(m)
            }
        })
        .collect();
    assert!(configurations.len() > 10, "{} samples", configurations.len());
    let mut check = json!({"configurations": configurations});
    for k in ["obstacles", "attached", "padding", "allowed_pairs", "head_pan"] {
        if let Some(v) = request.get(k) {
            check[k] = v.clone();
        }
    }
    let (status, out) = app.post("/collision", &check).await;
    assert_eq!(status, 200, "{out}");
    for (i, r) in out["results"].as_array().unwrap().iter().enumerate() {
        assert_eq!(r["in_collision"], false, "sample {i}: {}", r["colliding"]);
    }
}

fn seven(v: &Value) -> Vec<f64> {
    v.as_array().map(|a| a.iter().map(|x| x.as_f64().unwrap()).collect()).unwrap_or_else(|| {
        ["s0", "s1", "e0", "e1", "w0", "w1", "w2"].iter().map(|k| v[*k].as_f64().unwrap()).collect()
    })
}

#[tokio::test]
async fn one_arm_goes_around_a_post_the_straight_line_hits() {
    let app = spawn_app().await;
    // The straight line collides: /trajectory says so.
    let obstacle = post(&app, "left").await;
    let line =
        json!({"arm": "left", "waypoints": [START, GOAL], "check_collisions": true, "obstacles": [obstacle]});
    let (status, body) = app.post("/trajectory", &line).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["collision_free"], false, "the straight line must hit the post: {body}");

    let req = json!({"arm": "left", "start": START, "goal": GOAL, "obstacles": [obstacle], "seed": 3,
                     "timeout_ms": 10000});
    let (status, body) = app.post("/plan", &req).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "solved", "{body}");
    assert_eq!(body["arm"], "left");
    let waypoints = body["waypoints"].as_array().unwrap();
    assert!(waypoints.len() >= 3, "a detour has a corner: {waypoints:?}");
    assert!(max_abs_diff(&seven(&waypoints[0]), &START) < 1e-9);
    assert!(max_abs_diff(&seven(waypoints.last().unwrap()), &GOAL) < 1e-9);
    let last = positions(&body).last().unwrap().clone();
    assert!(max_abs_diff(&seven(&last), &GOAL) < 1e-9, "the motion ends at the goal: {last}");
    assert!(body["duration"].as_f64().unwrap() > 0.0);
    assert_eq!(body["times"].as_array().unwrap().len(), positions(&body).len());
    assert_eq!(body["within_limits"], true);
    let clearance = body["clearance"].as_f64().unwrap();
    assert!(clearance > 0.0 && clearance < 1.0, "{clearance}");
    let straight = max_abs_diff(&START, &GOAL);
    assert!(body["path_length"].as_f64().unwrap() > straight, "{}", body["path_length"]);
    for k in ["plan", "simplify", "timing", "total"] {
        assert!(body["planning_time_ms"][k].as_f64().unwrap() >= 0.0, "{k}");
    }
    assert_motion_free(&app, &body, &req, "left").await;

    // The same seed gives the same answer; another seed may not, but is as valid.
    let (_, again) = app.post("/plan", &req).await;
    assert_eq!(again["waypoints"], body["waypoints"]);
    assert_eq!(again["positions"], body["positions"]);
}

#[tokio::test]
async fn both_arms_pass_a_box_between_them_and_every_sample_is_free() {
    let app = spawn_app().await;
    let start = json!({"left": START, "right": mirrored(START)});
    let goal = json!({"left": GOAL, "right": mirrored(GOAL)});
    let obstacles = json!([post(&app, "left").await, post(&app, "right").await]);
    let req = json!({"arm": "both", "start": start, "goal": goal, "obstacles": obstacles, "timeout_ms": 10000,
                     "include": ["joint_trajectory"]});
    let (status, body) = app.post("/plan", &req).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "solved", "{body}");
    assert_eq!(body["arm"], "both");
    let jt = &body["joint_trajectory"];
    assert_eq!(jt["left"]["joint_names"][0], "left_s0");
    assert_eq!(jt["right"]["joint_names"][0], "right_s0");
    let last = positions(&body).last().unwrap().clone();
    assert!(max_abs_diff(&seven(&last["left"]), &GOAL) < 1e-9, "{last}");
    assert_motion_free(&app, &body, &req, "both").await;
}

#[tokio::test]
async fn several_goals_the_colliding_ones_left_out_and_the_index_is_the_requests() {
    let app = spawn_app().await;
    // Goal 0 puts the hand inside the post; goal 1 is free.
    let inside: Vec<f64> = (0..7).map(|k| 0.5 * (START[k] + GOAL[k])).collect();
    let mut probe =
        json!({"arm": "left", "start": START, "goal": inside, "obstacles": [post(&app, "left").await]});
    let (status, body) = app.post("/plan", &probe).await;
    assert_eq!(status, 422, "{body}");
    assert_eq!(body["errors"][0]["pointer"], "/goal", "{body}");
    assert!(body["errors"][0]["detail"].as_str().unwrap().contains("post"), "{body}");

    probe.as_object_mut().unwrap().remove("goal");
    probe["goals"] = json!([inside.clone(), GOAL]);
    probe["timeout_ms"] = json!(10000);
    let (status, body) = app.post("/plan", &probe).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "solved");
    assert_eq!(body["goal_index"], 1);

    probe["goals"] = json!([inside, inside]);
    let (status, body) = app.post("/plan", &probe).await;
    assert_eq!(status, 422, "{body}");
    let pointers: Vec<&str> =
        body["errors"].as_array().unwrap().iter().map(|e| e["pointer"].as_str().unwrap()).collect();
    assert_eq!(pointers, vec!["/goals/0", "/goals/1"]);
}

#[tokio::test]
async fn a_pose_goal_is_reached_by_the_hand() {
    let app = spawn_app().await;
    let (_, fk) = app.post("/fk", &json!({"arm": "left", "joints": GOAL})).await;
    let target = fk["pose"].clone();
    let req = json!({"arm": "left", "start": START, "goal_pose": {"position": target["position"],
                     "orientation": target["orientation"]}, "obstacles": [post(&app, "left").await],
                     "timeout_ms": 10000});
    let (status, body) = app.post("/plan", &req).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "solved", "{body}");
    let last = positions(&body).last().unwrap().clone();
    let (_, reached) = app.post("/fk", &json!({"arm": "left", "joints": last})).await;
    for k in ["x", "y", "z"] {
        let d = reached["pose"]["position"][k].as_f64().unwrap() - target["position"][k].as_f64().unwrap();
        assert!(d.abs() < 1e-5, "{k}: {d}");
    }
    assert_motion_free(&app, &body, &req, "left").await;

    // Out of reach: no_solution, said so.
    let far =
        json!({"arm": "left", "start": START, "goal_pose": {"position": {"x": 3.0, "y": 0.0, "z": 0.0}}});
    let (status, body) = app.post("/plan", &far).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "no_solution");
    assert_eq!(body["reason"], "goal_unreachable");
    assert!(body.get("positions").is_none());
}

#[tokio::test]
async fn a_held_box_is_planned_with_its_hand() {
    let app = spawn_app().await;
    let held = json!({"name": "tray", "arm": "left", "shape": "box", "size": {"x": 0.3, "y": 0.3, "z": 0.02},
                      "pose": {"position": {"x": 0.0, "y": 0.0, "z": 0.12}}});
    let req = json!({"arm": "left", "start": START, "goal": GOAL, "obstacles": [post(&app, "left").await],
                     "attached": [held], "timeout_ms": 10000});
    let (status, body) = app.post("/plan", &req).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "solved", "{body}");
    assert_motion_free(&app, &body, &req, "left").await;
}

#[tokio::test]
async fn a_batch_answers_in_order_and_points_into_the_failing_problem() {
    let app = spawn_app().await;
    let req = json!({"arm": "left", "obstacles": [post(&app, "left").await], "timeout_ms": 10000, "problems": [
        {"start": START, "goal": GOAL},
        {"start": GOAL, "goal": START, "seed": 5}
    ]});
    let (status, body) = app.post("/plan", &req).await;
    assert_eq!(status, 200, "{body}");
    let r = body["results"].as_array().unwrap();
    assert_eq!(r.len(), 2);
    assert!(max_abs_diff(&seven(&r[1]["waypoints"][0]), &GOAL) < 1e-9);
    assert_eq!(r[0]["status"], "solved");
    assert_eq!(r[1]["status"], "solved");

    let bad = json!({"arm": "left", "problems": [{"start": START, "goal": GOAL}, {"start": [0, 0, 0], "goal": GOAL}]});
    let (status, body) = app.post("/plan", &bad).await;
    assert_eq!(status, 422, "{body}");
    assert!(body["errors"][0]["pointer"].as_str().unwrap().starts_with("/problems/1/start"), "{body}");
}

#[tokio::test]
async fn csv_is_the_timed_motion() {
    let app = spawn_app().await;
    let req = json!({"arm": "left", "start": START, "goal": GOAL, "format": "csv"});
    let res = reqwest::Client::new().post(app.url("/plan")).json(&req).send().await.unwrap();
    assert_eq!(res.status(), 200);
    assert_eq!(res.headers()["content-type"], "text/csv");
    let text = res.text().await.unwrap();
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with("time,"));
    assert!(lines.count() > 10);
}

#[tokio::test]
async fn a_search_out_of_time_says_timeout_and_the_server_goes_on() {
    let app = spawn_app().await;
    let req = json!({"arm": "left", "start": START, "goal": GOAL, "obstacles": [post(&app, "left").await],
                     "timeout_ms": 1});
    let t0 = std::time::Instant::now();
    let (status, body) = app.post("/plan", &req).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "timeout", "{body}");
    assert!(body.get("positions").is_none());
    assert!(t0.elapsed().as_secs_f64() < 2.0);
    let (status, _) = app.get("/healthz").await;
    assert_eq!(status, 200);
}

#[tokio::test]
async fn bad_input_is_a_422_at_its_pointer() {
    let app = spawn_app().await;
    let ok = json!({"arm": "left", "start": START, "goal": GOAL});
    let cases: Vec<(Value, &str, &str)> = vec![
        (json!({"arm": "left", "goal": GOAL}), "/start", "start"),
        (json!({"arm": "left", "start": START}), "/goal", "needs a goal"),
        (
            json!({"arm": "left", "start": START, "goal": GOAL, "goals": [GOAL]}),
            "/goals",
            "goal is given too",
        ),
        (json!({"arm": "left", "start": vec![0.0; 15], "goal": GOAL}), "/start", ""),
        (json!({"arm": "left", "start": START, "goal": {"right_s0": 0.0}}), "/goal", ""),
        (json!({"arm": "left", "start": START, "goal": GOAL, "timeout_ms": 1e9}), "/timeout_ms", "cap"),
        (json!({"arm": "left", "start": START, "goal": GOAL, "max_deviation": -1}), "/max_deviation", ""),
        (
            json!({"arm": "left", "start": START, "goal": GOAL, "obstacles": [{"name": "b", "shape": "box"}]}),
            "/obstacles/0/size",
            "",
        ),
        (json!({"arm": "left", "start": START, "goal": GOAL, "velocity_scale": 2}), "/velocity_scale", ""),
        (
            json!({"arm": "left", "start": START, "goal": GOAL, "goal_tolerance": 1}),
            "/goal_tolerance",
            "unknown",
        ),
        (json!({"arm": "both", "start": START, "goal": GOAL, "other_arm": START}), "/other_arm", ""),
        (json!({"arm": "left", "start": START, "goal": GOAL, "problems": []}), "/problems", ""),
    ];
    for (body, pointer, words) in cases {
        let (status, out) = app.post("/plan", &body).await;
        assert_eq!(status, 422, "{body}: {out}");
        let errors = out["errors"].as_array().unwrap();
        let hit = errors.iter().find(|e| e["pointer"].as_str().unwrap().starts_with(pointer));
        let hit = hit.unwrap_or_else(|| panic!("{body}: no error at {pointer}: {out}"));
        assert!(hit["detail"].as_str().unwrap().contains(words), "{body}: {hit}");
    }
    // A start in collision names the pairs.
    let tucked = json!({"arm": "left", "start": [-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0], "goal": GOAL});
    let (status, out) = app.post("/plan", &tucked).await;
    assert_eq!(status, 422, "{out}");
    assert_eq!(out["errors"][0]["pointer"], "/start");
    assert!(out["errors"][0]["detail"].as_str().unwrap().contains("collision_head_link"), "{out}");
    let (status, _) = app.post("/plan", &ok).await;
    assert_eq!(status, 200);
}
