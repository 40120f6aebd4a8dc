//! `POST /simulate` through HTTP.

mod common;

use common::*;
use serde_json::{Value, json};

const JOINTS: [&str; 7] = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];

fn vec7(v: &Value) -> [f64; 7] {
    std::array::from_fn(|k| v[JOINTS[k]].as_f64().unwrap_or_else(|| panic!("joint {} in {v}", JOINTS[k])))
}

const Q0: [f64; 7] = [0.2, -0.6, 0.1, 1.1, 0.3, 0.8, -0.4];

#[tokio::test]
async fn gravity_compensation_from_rest_holds_still() {
    let app = spawn_app().await;
    let (status, body) = app
        .post(
            "/simulate",
            &json!({"joints": Q0, "control": "gravity_compensation", "duration": 0.5, "dt": 0.001, "sample_dt": 0.05}),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["integrator"], "rk4");
    assert_eq!(floats(&body["times"]).len(), 11);
    let last = vec7(body["positions"].as_array().unwrap().last().unwrap());
    assert!(max_abs_diff(&last, &Q0) < 1e-9, "moved: {last:?}");
    assert_eq!(body["saturated"], false);
    assert_eq!(body["hit_stop"], false);
    // Without it the arm falls.
    let (_, fall) = app.post("/simulate", &json!({"joints": Q0, "duration": 0.5, "sample_dt": 0.05})).await;
    let last = vec7(fall["positions"].as_array().unwrap().last().unwrap());
    assert!(max_abs_diff(&last, &Q0) > 0.05);
}

#[tokio::test]
async fn energy_is_conserved_without_gravity_and_torques() {
    let app = spawn_app().await;
    let (status, body) = app
        .post(
            "/simulate",
            &json!({
                "joints": Q0, "joint_velocities": [0.8, -0.6, 1.0, 0.9, -1.5, 1.2, 2.0],
                "gravity": [0, 0, 0], "duration": 1.0, "dt": 0.001, "sample_dt": 0.01, "stops": false
            }),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    let e = floats(&body["energy"]);
    assert_eq!(e.len(), 101);
    let drift = e.iter().map(|x| (x - e[0]).abs()).fold(0.0, f64::max) / e[0];
    assert!(e[0] > 0.1 && drift < 1e-6, "relative drift {drift} of {} J", e[0]);
    let ke = floats(&body["kinetic_energy"]);
    assert!(max_abs_diff(&ke, &e) < 1e-12, "no potential energy without gravity");
}

#[tokio::test]
async fn pd_tracks_a_trajectory() {
    let app = spawn_app().await;
    let inertia = [3.0, 3.0, 1.0, 0.8, 0.03, 0.05, 0.001];
    let w: f64 = 15.0;
    let kp: Vec<f64> = inertia.iter().map(|m| m * w * w).collect();
    let kd: Vec<f64> = inertia.iter().map(|m| 2.0 * m * w).collect();
    let (status, body) = app
        .post(
            "/simulate",
            &json!({
                "control": "pd", "gains": {"kp": kp, "kd": kd}, "dt": 0.002, "sample_dt": 0.02,
                "trajectory": {"waypoints": [[0.0, 0.3, 0.0, 1.5, 0.0, 0.5, 0.0], [0.5, 0.6, 0.4, 1.2, -0.6, 0.9, 1.0]],
                               "velocity_scale": 0.5, "max_acceleration": 2.0}
            }),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    let max = vec7(&body["tracking_error"]["max"]);
    assert!(max.iter().all(|e| *e < 0.02), "PD + gravity compensation error {max:?} rad");
    assert_eq!(body["saturated"], false);
    // Computed torque with the exact model tracks to integration accuracy.
    let (status, body) = app
        .post(
            "/simulate",
            &json!({
                "control": "computed_torque", "gains": {"kp": 225.0, "kd": 30.0}, "dt": 0.002, "sample_dt": 0.02,
                "trajectory": {"waypoints": [[0.0, 0.3, 0.0, 1.5, 0.0, 0.5, 0.0], [0.5, 0.6, 0.4, 1.2, -0.6, 0.9, 1.0]],
                               "velocity_scale": 0.5, "max_acceleration": 2.0}
            }),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    let max = vec7(&body["tracking_error"]["max"]);
    assert!(max.iter().all(|e| *e < 1e-6), "computed torque error {max:?} rad");
}

#[tokio::test]
async fn constant_torques_and_stops() {
    let app = spawn_app().await;
    // A constant push on W1 drives it into its upper stop, where it stays.
    let (status, body) = app
        .post(
            "/simulate",
            &json!({"joints": Q0, "control": "torques", "torques": {"w1": 10.0}, "gravity": [0, 0, 0], "duration": 0.5, "sample_dt": 0.01}),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["hit_stop"], true);
    let last = vec7(body["positions"].as_array().unwrap().last().unwrap());
    assert!((last[5] - 2.094).abs() < 1e-12, "W1 at {}", last[5]);
    assert_eq!(vec7(&body["torques"][0])[5], 10.0);
}

#[tokio::test]
async fn plots_in_svg_and_png() {
    let app = spawn_app().await;
    for (format, ct) in [("svg", "image/svg+xml"), ("png", "image/png")] {
        let res = app
            .client
            .post(app.url("/simulate"))
            .json(&json!({"joints": Q0, "duration": 1.0, "dt": 0.002, "sample_dt": 0.01, "format": format}))
            .send()
            .await
            .unwrap();
        assert_eq!(res.status().as_u16(), 200);
        assert_eq!(res.headers()["content-type"], ct);
        let bytes = res.bytes().await.unwrap();
        if format == "png" {
            assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
            if let Ok(dir) = std::env::var("BAXTER_PLOT_DIR") {
                std::fs::write(format!("{dir}/simulate.png"), &bytes).unwrap();
            }
        } else {
            assert!(String::from_utf8_lossy(&bytes).contains("w2 torque"));
        }
    }
}

#[tokio::test]
async fn costs_are_bounded_and_fields_checked() {
    let app = spawn_app().await;
    let cases = [
        (json!({"joints": Q0, "duration": 61.0}), "/duration"),
        (json!({"joints": Q0, "duration": 10.0, "dt": 1e-5}), "/dt"),
        (json!({"joints": Q0, "duration": 1.0, "dt": 0.5}), "/dt"),
        (json!({"joints": Q0, "duration": 30.0, "dt": 1e-3}), "/dt"),
        (json!({"joints": Q0, "duration": 30.0, "dt": 1e-3, "sample_dt": 1e-3}), "/sample_dt"),
        (json!({"joints": Q0}), "/duration"),
        (json!({"duration": 1.0}), "/joints"),
        (json!({"joints": Q0, "duration": 1.0, "control": "torques"}), "/torques"),
        (json!({"joints": Q0, "duration": 1.0, "control": "pd"}), "/gains"),
        (json!({"joints": Q0, "duration": 1.0, "control": "pd", "gains": {"kp": 1, "kd": 1}}), "/trajectory"),
        (json!({"joints": Q0, "duration": 1.0, "control": "warp"}), "/control"),
        (json!({"joints": [0, 0, 0, 9, 0, 0, 0], "duration": 1.0}), "/joints/3"),
    ];
    for (body, pointer) in cases {
        let (status, problem) = app.post("/simulate", &body).await;
        assert_problem(status, &problem, 422, Some(pointer));
    }
    // Gains far too stiff for the step diverge: a 422, not a 500 or NaNs.
    let (status, problem) = app
        .post(
            "/simulate",
            &json!({
                "control": "pd", "gains": {"kp": 1e6, "kd": 1e4}, "dt": 0.01, "torque_limits": false,
                "trajectory": {"waypoints": [[0.0, 0.3, 0.0, 1.5, 0.0, 0.5, 0.0], [0.5, 0.6, 0.4, 1.2, -0.6, 0.9, 1.0]]}
            }),
        )
        .await;
    assert_problem(status, &problem, 422, Some("/dt"));
}

#[tokio::test]
async fn degrees_in_and_out() {
    let app = spawn_app().await;
    let q_deg: Vec<f64> = Q0.iter().map(|q| q.to_degrees()).collect();
    let (status, body) = app
        .post(
            "/simulate",
            &json!({"joints": q_deg, "joint_velocities": {"w2": 90.0}, "angle_unit": "deg",
                    "control": "gravity_compensation", "gravity": [0, 0, 0], "duration": 0.1, "sample_dt": 0.1}),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["units"]["angle"], "deg");
    assert!(max_abs_diff(&vec7(&body["positions"][0]), &q_deg) < 1e-9);
    assert!((vec7(&body["velocities"][0])[6] - 90.0).abs() < 1e-9);
    // The wrist roll keeps turning at about 90 deg/s (weakly coupled to the rest).
    let w2 = vec7(&body["positions"][1])[6] - q_deg[6];
    assert!((w2 - 9.0).abs() < 0.5, "w2 turned {w2} deg in 0.1 s");
}
