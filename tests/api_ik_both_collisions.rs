//! `POST /ik` with `"arm": "both"` and `avoid_collisions` through HTTP: every pair returned is
//! free of collision by `/collision`; hands asked into each other are `no_solution` with
//! `"reason": "collision"` and the colliding pairs; the collision options are refused where they
//! do not apply.

mod common;

use common::*;
use serde_json::{Value, json};

fn pose_json(p: [f64; 3], roll: f64) -> Value {
    json!({"position": {"x": p[0], "y": p[1], "z": p[2]}, "rpy": {"roll": roll, "pitch": 0.0, "yaw": 0.0}})
}

async fn in_collision(app: &TestApp, joints: &Value) -> bool {
    let (status, body) = app.post("/collision", &json!({"arm": "both", "joints": joints})).await;
    assert_eq!(status, 200, "{body}");
    body["in_collision"].as_bool().unwrap()
}

#[tokio::test]
async fn avoiding_collisions_returns_only_pairs_free_of_collision() {
    let app = spawn_app().await;
    // A box 0.45 m long (at 0.3 m the two grippers' fingers meet).
    let left = pose_json([0.75, 0.2, 0.05], std::f64::consts::FRAC_PI_2);
    let rel = pose_json([0.0, 0.0, 0.45], std::f64::consts::PI);
    let req = json!({"arm": "both", "target": {"left": left}, "relative_pose": rel, "solutions": 4,
                     "avoid_collisions": true, "timeout_ms": 500});
    let (status, body) = app.post("/ik", &req).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "solved", "{body}");
    let solutions = body["solutions"].as_array().unwrap();
    assert!(!solutions.is_empty());
    for s in solutions {
        assert!(!in_collision(&app, &s["joints"]).await, "a colliding pair returned: {s}");
        assert!(s["relative_error"]["position"].as_f64().unwrap() <= 1e-6);
    }
}

#[tokio::test]
async fn hands_asked_into_each_other_are_refused_with_the_colliding_pairs() {
    let app = spawn_app().await;
    // Both hands at the same point: every pair that reaches it has the grippers in each other.
    let p = pose_json([0.7, 0.0, 0.2], std::f64::consts::FRAC_PI_2);
    let q = pose_json([0.7, 0.0, 0.2], -std::f64::consts::FRAC_PI_2);
    let req = json!({"arm": "both", "target": {"left": p, "right": q}, "timeout_ms": 200});
    let (status, plain) = app.post("/ik", &req).await;
    assert_eq!(status, 200, "{plain}");
    assert_eq!(plain["status"], "solved", "without avoid_collisions the pair is found: {plain}");
    assert!(in_collision(&app, &plain["solutions"][0]["joints"]).await);
    let mut avoiding = req.clone();
    avoiding["avoid_collisions"] = json!(true);
    let (status, body) = app.post("/ik", &avoiding).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "no_solution", "{body}");
    assert_eq!(body["reason"], "collision", "{body}");
    let colliding = body["colliding"].as_array().unwrap();
    assert!(!colliding.is_empty(), "{body}");
    let names: Vec<String> = colliding
        .iter()
        .flat_map(|c| [c["a"].as_str().unwrap().to_string(), c["b"].as_str().unwrap().to_string()])
        .collect();
    assert!(
        names.iter().any(|n| n.starts_with("left_")) && names.iter().any(|n| n.starts_with("right_")),
        "{body}"
    );
    assert!(in_collision(&app, &body["closest"]["joints"]).await);
}

#[tokio::test]
async fn collision_options_are_refused_where_they_do_not_apply() {
    let app = spawn_app().await;
    let p = pose_json([0.7, 0.3, 0.2], 0.0);
    let cases = [
        // One arm takes avoid_collisions too (tests/api_collision_everywhere.rs), but not with
        // the geometric method.
        (
            json!({"arm": "left", "target": p, "avoid_collisions": true, "method": "geometric"}),
            "/avoid_collisions",
        ),
        (
            json!({"arm": "both", "target": {"left": p}, "avoid_collisions": true, "other_arm": [0, 0, 0, 0, 0, 0, 0]}),
            "/other_arm",
        ),
        (json!({"arm": "both", "target": {"left": p}, "clearance": 0.01}), "/clearance"),
        (
            json!({"arm": "both", "target": {"left": p}, "avoid_collisions": true, "clearance": -1.0}),
            "/clearance",
        ),
        (
            json!({"arm": "both", "target": {"left": p}, "avoid_collisions": true, "padding": -0.1}),
            "/padding",
        ),
        // The same bounds as one arm's: the head within ±10 rad, a clearance of at most 10 m.
        (
            json!({"arm": "both", "target": {"left": p}, "avoid_collisions": true, "head_pan": 20.0}),
            "/head_pan",
        ),
        (
            json!({"arm": "both", "target": {"left": p}, "avoid_collisions": true, "clearance": 11.0}),
            "/clearance",
        ),
    ];
    for (body, pointer) in cases {
        let (status, answer) = app.post("/ik", &body).await;
        assert_problem(status, &answer, 422, Some(pointer));
    }
    // A clearance of 2 m is taken (as for one arm), and no pair of the robot is that far apart.
    let body = json!({"arm": "both", "target": {"left": p}, "avoid_collisions": true, "clearance": 2.0, "timeout_ms": 20});
    let (status, answer) = app.post("/ik", &body).await;
    assert_eq!(status, 200, "{answer}");
    assert!(matches!(answer["status"].as_str(), Some("no_solution" | "timeout")), "{answer}");
}
