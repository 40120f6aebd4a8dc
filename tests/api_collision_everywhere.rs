//! Collision answers wired into more of the API, through HTTP: the yes/no batch of
//! `POST /collision` (`first_contact_only`), checked against the full answer of every pair.

mod common;

use common::*;
use serde_json::{Value, json};

/// Configurations of both arms spread over the joint limits (a fixed low-discrepancy sequence).
fn configurations(robot: &Value, n: usize) -> Vec<Value> {
    let limits = |side: &str| -> Vec<(f64, f64)> {
        robot["arms"][side]["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|j| (j["lower"].as_f64().unwrap(), j["upper"].as_f64().unwrap()))
            .collect()
    };
    let (left, right) = (limits("left"), limits("right"));
    (0..n)
        .map(|i| {
            let q = |l: &[(f64, f64)], o: usize| -> Vec<f64> {
                l.iter()
                    .enumerate()
                    .map(|(k, (lo, hi))| lo + (hi - lo) * (((i * 7 + k + o) as f64 * 0.754_877_666_2).fract()))
                    .collect()
            };
            json!({"left": q(&left, 0), "right": q(&right, 3)})
        })
        .collect()
}

#[tokio::test]
async fn first_contact_only_answers_yes_or_no_as_the_full_check_does() {
    let app = spawn_app().await;
    let (_, robot) = app.get("/robot").await;
    let configs = configurations(&robot, 300);
    let (status, full) = app.post("/collision", &json!({"configurations": configs})).await;
    assert_eq!(status, 200, "{full}");
    let (status, fast) =
        app.post("/collision", &json!({"configurations": configs, "first_contact_only": true})).await;
    assert_eq!(status, 200, "{fast}");
    let (full, fast) = (full["results"].as_array().unwrap(), fast["results"].as_array().unwrap());
    assert_eq!(fast.len(), configs.len());
    let mut hits = 0;
    for (i, (a, b)) in full.iter().zip(fast).enumerate() {
        assert_eq!(b["in_collision"], a["in_collision"], "configuration {i}");
        assert_eq!(
            a["in_collision"].as_bool().unwrap(),
            !a["colliding"].as_array().unwrap().is_empty(),
            "configuration {i}"
        );
        assert_eq!(b["colliding"], json!([]), "configuration {i}: no pairs listed");
        assert!(b.get("min_distance").is_none());
        hits += a["in_collision"].as_bool().unwrap() as usize;
    }
    assert!(hits > 30 && hits < configs.len() - 30, "{hits} of {} collide", configs.len());
    // One configuration: the tucked pose collides, the untucked one (an empty object) does not.
    let tucked = json!({"left": [-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0], "right": [1.0, -2.07, -3.0, 2.55, 0.0, 0.01, 0.0]});
    let (status, one) = app.post("/collision", &json!({"joints": tucked, "first_contact_only": true})).await;
    assert_eq!(status, 200, "{one}");
    assert_eq!(one["in_collision"], true);
    let (_, one) = app.post("/collision", &json!({"joints": {}, "first_contact_only": true})).await;
    assert_eq!(one["in_collision"], false);
    // An obstacle at the hand counts too.
    let (_, one) = app
        .post(
            "/collision",
            &json!({"joints": {}, "first_contact_only": true, "padding": 0.0,
                    "obstacles": [{"name": "wall", "shape": "plane", "normal": {"x": 0, "y": 0, "z": 1}, "offset": 0.5}]}),
        )
        .await;
    assert_eq!(one["in_collision"], true, "a half-space z <= 0.5 m holds the whole arm: {one}");
}

#[tokio::test]
async fn first_contact_only_with_distances_is_refused_at_its_pointer() {
    let app = spawn_app().await;
    let (status, body) =
        app.post("/collision", &json!({"joints": {}, "first_contact_only": true, "distances": true})).await;
    assert_problem(status, &body, 422, Some("/first_contact_only"));
    let (status, body) = app.post("/collision", &json!({"joints": {}, "first_contact_only": "yes"})).await;
    assert_eq!(status, 422, "{body}");
    assert!(body.to_string().contains("first_contact_only"), "{body}");
}
