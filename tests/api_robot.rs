//! `GET /robot`, `/healthz` and `/readyz` through HTTP, against the reference vectors.

mod common;

use common::*;
use serde_json::json;

#[tokio::test]
async fn robot_publishes_limits_frames_masses_and_both_dh_tables() {
    let app = spawn_app().await;
    let (status, body) = app.get("/robot").await;
    assert_eq!(status, 200);
    let reference = arm_reference("left");
    let joints = body["arms"]["left"]["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 7);
    for (j, b) in joints.iter().zip(reference["model"]["bodies"].as_array().unwrap()) {
        assert_eq!(j["full_name"], b["joint"]);
        assert_eq!(j["lower"], b["lower"]);
        assert_eq!(j["upper"], b["upper"]);
        assert_eq!(j["velocity"], b["velocity_limit"]);
        assert_eq!(j["effort"], b["effort_limit"]);
    }
    let total = body["arms"]["left"]["total_mass"].as_f64().unwrap();
    assert!((total - reference["model"]["total_moving_mass"].as_f64().unwrap()).abs() < 1e-9);
    let paper = body["dh"]["paper"].as_array().unwrap();
    let exact = body["dh"]["exact"].as_array().unwrap();
    assert_eq!(paper[2]["d"], 0.36435);
    assert!((exact[2]["d"].as_f64().unwrap() - 0.36442).abs() < 1e-15);
    assert_eq!(paper[1]["theta_offset"], std::f64::consts::FRAC_PI_2);
    let alphas: Vec<f64> = paper.iter().map(|r| r["alpha"].as_f64().unwrap().to_degrees().round()).collect();
    assert_eq!(alphas, [-90.0, 90.0, -90.0, 90.0, -90.0, 90.0, 0.0]);
    assert_eq!(body["arms"]["right"]["joints"][0]["full_name"], "right_s0");
}

#[tokio::test]
async fn health_and_readiness() {
    let app = spawn_app().await;
    assert_eq!(app.get("/healthz").await, (200, json!({"status": "ok"})));
    assert_eq!(app.get("/readyz").await, (200, json!({"status": "ok"})));
}
