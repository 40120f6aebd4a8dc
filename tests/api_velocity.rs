//! `POST /velocity` through HTTP: forward against the served Jacobian, inverse against its
//! defining properties, and the request rules.

mod common;

use common::*;
use serde_json::{Value, json};

const Q: [f64; 7] = [0.3, -0.5, 0.2, 1.1, -0.4, 0.9, 0.1];
const ZEROS: [f64; 7] = [0.0; 7];
const HUGE: [f64; 7] = [1e300; 7];
const NAMES: [&str; 7] = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];

fn joints(v: &Value) -> Vec<f64> {
    NAMES.iter().map(|k| v[k].as_f64().unwrap_or_else(|| panic!("{k} in {v}"))).collect()
}

fn twist(v: &Value) -> Vec<f64> {
    ["linear", "angular"].iter().flat_map(|p| ["x", "y", "z"].map(|c| v[p][c].as_f64().unwrap())).collect()
}

fn twist_json(t: [f64; 6]) -> Value {
    json!({"linear": {"x": t[0], "y": t[1], "z": t[2]}, "angular": {"x": t[3], "y": t[4], "z": t[5]}})
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn mat_vec(j: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    j.iter().map(|row| row.iter().zip(v).map(|(a, b)| a * b).sum()).collect()
}

const TWIST: [f64; 6] = [0.05, -0.02, 0.03, 0.1, -0.2, 0.05];

#[tokio::test]
async fn forward_is_the_served_jacobian_times_the_joint_velocities() {
    let app = spawn_app().await;
    let qd = [0.1, -0.2, 0.3, 0.05, -0.4, 0.25, 0.6];
    for (side, model, frame, expressed_in) in [
        ("left", "urdf", "base", "frame"),
        ("right", "dh", "shoulder", "end_effector"),
        ("right", "urdf", "arm_mount", "frame"),
    ] {
        let opts =
            json!({"arm": side, "model": model, "frame": frame, "expressed_in": expressed_in, "joints": Q});
        let (_, jb) = app.post("/jacobian", &opts).await;
        let j = matrix(&jb["jacobian"]);
        let mut req = opts.clone();
        req["joint_velocities"] = json!(qd);
        let (status, body) = app.post("/velocity", &req).await;
        assert_eq!(status, 200, "{body}");
        assert_eq!(body["direction"], "forward");
        assert_eq!((body["arm"].as_str(), body["frame"].as_str()), (Some(side), Some(frame)));
        assert_eq!(body["expressed_in"], expressed_in);
        assert_eq!(body["units"], json!({"length": "m", "angle": "rad"}));
        let want = mat_vec(&j, &qd);
        assert!(max_abs_diff(&twist(&body["twist"]), &want) < 1e-15);
        assert_eq!(body["exceeds_velocity_limits"], false);
        assert!((body["velocity_limit_ratio"]["w2"].as_f64().unwrap() - 0.6 / 4.0).abs() < 1e-15);
    }
}

#[tokio::test]
async fn inverse_then_forward_is_the_identity_away_from_singularities() {
    let app = spawn_app().await;
    for method in ["damped", "pseudoinverse"] {
        let (status, inv) =
            app.post("/velocity", &json!({"joints": Q, "twist": twist_json(TWIST), "method": method})).await;
        assert_eq!(status, 200, "{inv}");
        assert_eq!(inv["direction"], "inverse");
        assert_eq!(inv["method"], method);
        assert_eq!(inv["damping"], 0.0);
        assert_eq!(inv["near_singular"], false);
        assert_eq!(inv["rank"], 6);
        assert_eq!(inv["scale"], 1.0);
        assert!(inv.get("null_space_velocities").is_none());
        assert!(max_abs_diff(&twist(&inv["achieved_twist"]), &TWIST) < 1e-12);
        assert!(norm(&twist(&inv["residual"])) < 1e-12);
        assert!(inv["residual_norm"]["linear"].as_f64().unwrap() < 1e-12);
        let qd = joints(&inv["joint_velocities"]);
        let (_, fwd) = app.post("/velocity", &json!({"joints": Q, "joint_velocities": qd})).await;
        assert!(max_abs_diff(&twist(&fwd["twist"]), &TWIST) < 1e-12);
    }
}

#[tokio::test]
async fn pseudo_inverse_is_minimum_norm_and_null_space_tasks_keep_the_twist() {
    let app = spawn_app().await;
    let base = json!({"joints": Q, "twist": twist_json(TWIST), "method": "pseudoinverse"});
    let (_, min) = app.post("/velocity", &base).await;
    let qmin = joints(&min["joint_velocities"]);
    let tasks = [
        json!({"joint_velocities": [0.5, -0.3, 0.2, 0.1, 0.4, -0.6, 0.3]}),
        json!({"objective": "joint_limits", "gain": 20.0}),
        json!({"objective": "manipulability", "gain": 5.0}),
    ];
    for task in tasks {
        let mut req = base.clone();
        req["null_space"] = task.clone();
        let (status, body) = app.post("/velocity", &req).await;
        assert_eq!(status, 200, "{body}");
        let q = joints(&body["joint_velocities"]);
        let n = joints(&body["null_space_velocities"]);
        assert!(norm(&n) > 1e-4, "{task}: the task does something");
        let dq: Vec<f64> = q.iter().zip(&qmin).map(|(a, b)| a - b).collect();
        assert!(max_abs_diff(&dq, &n) < 1e-12);
        assert!(max_abs_diff(&twist(&body["achieved_twist"]), &twist(&min["achieved_twist"])) < 1e-12);
        assert!(norm(&q) > norm(&qmin), "{task}: the pseudo-inverse answer is the shortest");
    }
    // The damped method with a task keeps its own twist too.
    let mut req = base.clone();
    req["method"] = json!("damped");
    req["null_space"] = json!({"objective": "joint_limits"});
    let (_, damped) = app.post("/velocity", &req).await;
    assert!(max_abs_diff(&twist(&damped["achieved_twist"]), &TWIST) < 1e-12);
}

#[tokio::test]
async fn near_singular_outstretched_arm_gives_bounded_damped_answers() {
    let app = spawn_app().await;
    // The hardest twist there: along the least manipulable direction.
    let (_, jb) = app.post("/jacobian", &json!({"joints": ZEROS, "singular_directions": true})).await;
    let u6 = matrix(&jb["singular_directions"]["twists"])[5].clone();
    let t: [f64; 6] = std::array::from_fn(|i| u6[i]);
    let (status, damped) = app.post("/velocity", &json!({"joints": ZEROS, "twist": twist_json(t)})).await;
    assert_eq!(status, 200, "{damped}");
    assert_eq!(damped["near_singular"], true);
    let lambda = damped["damping"].as_f64().unwrap();
    assert!(lambda > 0.0 && lambda <= 0.04);
    let qd = joints(&damped["joint_velocities"]);
    // With ε = λ_max = 0.04 no direction's gain exceeds 1/ε = 25.
    assert!(norm(&qd) <= 25.0 + 1e-9, "{}", norm(&qd));
    assert!(norm(&twist(&damped["residual"])) > 1e-3, "damping trades accuracy for boundedness");
    let (_, pinv) = app
        .post("/velocity", &json!({"joints": ZEROS, "twist": twist_json(t), "method": "pseudoinverse"}))
        .await;
    let qp = joints(&pinv["joint_velocities"]);
    assert!(qp.iter().all(|v| v.is_finite()) && norm(&qp) > norm(&qd));
    assert!(norm(&twist(&pinv["residual"])) < 1e-9);
}

#[tokio::test]
async fn velocity_limits_are_reported_and_scale_to_limits_fits_them() {
    let app = spawn_app().await;
    let fast = twist_json([1.5, -1.0, 1.2, 0.0, 2.0, 0.0]);
    let (_, raw) = app.post("/velocity", &json!({"joints": Q, "twist": fast})).await;
    assert_eq!(raw["exceeds_velocity_limits"], true, "{raw}");
    assert!(!raw["joints_over_velocity_limit"].as_array().unwrap().is_empty());
    let (status, scaled) =
        app.post("/velocity", &json!({"joints": Q, "twist": fast, "scale_to_limits": true})).await;
    assert_eq!(status, 200, "{scaled}");
    assert_eq!(scaled["exceeds_velocity_limits"], false);
    assert_eq!(scaled["joints_over_velocity_limit"], json!([]));
    let s = scaled["scale"].as_f64().unwrap();
    assert!(s > 0.0 && s < 1.0);
    let ratios = joints(&scaled["velocity_limit_ratio"]);
    assert!((ratios.iter().cloned().fold(0.0, f64::max) - 1.0).abs() < 1e-12);
    let (a, b) = (joints(&raw["joint_velocities"]), joints(&scaled["joint_velocities"]));
    for k in 0..7 {
        assert!((b[k] - s * a[k]).abs() < 1e-12);
    }
    // Forward problems report the given velocities against the limits too.
    let (_, fwd) =
        app.post("/velocity", &json!({"joints": Q, "joint_velocities": [2.0, 0, 0, 0, 0, 0, 0]})).await;
    assert_eq!(fwd["exceeds_velocity_limits"], true);
    assert_eq!(fwd["joints_over_velocity_limit"], json!(["s0"]));
}

#[tokio::test]
async fn degrees_apply_to_joint_velocities_and_angular_twists() {
    let app = spawn_app().await;
    let (_, rad) = app.post("/velocity", &json!({"joints": Q, "twist": twist_json(TWIST)})).await;
    let qdeg: Vec<f64> = Q.iter().map(|v| v.to_degrees()).collect();
    let mut tdeg = TWIST;
    for v in &mut tdeg[3..] {
        *v = v.to_degrees();
    }
    let (status, deg) =
        app.post("/velocity", &json!({"joints": qdeg, "twist": twist_json(tdeg), "angle_unit": "deg"})).await;
    assert_eq!(status, 200, "{deg}");
    assert_eq!(deg["units"]["angle"], "deg");
    let (a, b) = (joints(&rad["joint_velocities"]), joints(&deg["joint_velocities"]));
    for k in 0..7 {
        assert!((b[k] - a[k].to_degrees()).abs() < 1e-9);
    }
    assert!(max_abs_diff(&twist(&deg["achieved_twist"]), &tdeg) < 1e-9);
    // Forward in degrees.
    let (_, f) =
        app.post("/velocity", &json!({"joints": qdeg, "joint_velocities": b, "angle_unit": "deg"})).await;
    assert!(max_abs_diff(&twist(&f["twist"]), &tdeg) < 1e-9);
}

#[tokio::test]
async fn batches_mix_forward_and_inverse_items_in_order() {
    let app = spawn_app().await;
    let req = json!({
        "arm": "right",
        "null_space": {"objective": "joint_limits"},
        "configurations": [
            {"joints": Q, "joint_velocities": [0.1, 0, 0, 0, 0, 0, 0]},
            {"joints": Q, "twist": twist_json(TWIST)},
            {"joints": ZEROS, "twist": twist_json(TWIST), "null_space": {"joint_velocities": [0, 0, 0, 0, 0.3, 0, 0]}},
        ]
    });
    let (status, body) = app.post("/velocity", &req).await;
    assert_eq!(status, 200, "{body}");
    let r = body["results"].as_array().unwrap();
    assert_eq!(r.len(), 3);
    assert_eq!(r[0]["direction"], "forward");
    assert!(r[0].get("null_space_velocities").is_none());
    assert_eq!(r[1]["direction"], "inverse");
    assert!(r[1]["null_space_velocities"].is_object());
    assert_eq!(r[2]["direction"], "inverse");
    assert!(body.get("twist").is_none() && body.get("direction").is_none());
    // Item 1 equals the single request with the same options.
    let (_, single) = app
        .post(
            "/velocity",
            &json!({"arm": "right", "joints": Q, "twist": twist_json(TWIST), "null_space": {"objective": "joint_limits"}}),
        )
        .await;
    assert_eq!(r[1]["joint_velocities"], single["joint_velocities"]);
}

#[tokio::test]
async fn neither_or_both_of_joint_velocities_and_twist_is_a_422() {
    let app = spawn_app().await;
    let (s, b) = app.post("/velocity", &json!({"joints": Q})).await;
    assert_problem(s, &b, 422, Some(""));
    let (s, b) =
        app.post("/velocity", &json!({"joints": Q, "joint_velocities": Q, "twist": twist_json(TWIST)})).await;
    assert_problem(s, &b, 422, Some(""));
    let (s, b) = app
        .post(
            "/velocity",
            &json!({"configurations": [{"joints": Q, "twist": twist_json(TWIST)}, {"joints": Q}]}),
        )
        .await;
    assert_problem(s, &b, 422, Some("/configurations/1"));
    let (s, b) = app
        .post(
            "/velocity",
            &json!({"configurations": [{"joints": Q, "joint_velocities": Q, "twist": twist_json(TWIST)}]}),
        )
        .await;
    assert_problem(s, &b, 422, Some("/configurations/0"));
}

#[tokio::test]
async fn other_invalid_requests_are_problems_with_pointers() {
    let app = spawn_app().await;
    let t = twist_json(TWIST);
    let cases = [
        (json!({"twist": t}), Some("/joints")),
        (json!({"joints": Q, "configurations": [{"joints": Q, "twist": t}]}), None),
        (json!({"configurations": []}), Some("/configurations")),
        (json!({"configurations": [{"twist": t}]}), Some("/configurations/0")),
        (json!({"joints": Q, "twist": t, "method": "jacobian_transpose"}), Some("/method")),
        (json!({"joints": Q, "twist": t, "damping": {"threshold": 0.0}}), Some("/damping/threshold")),
        (json!({"joints": Q, "twist": t, "damping": {"max": -1.0}}), Some("/damping/max")),
        (json!({"joints": Q, "twist": t, "null_space": {}}), Some("/null_space")),
        (
            json!({"joints": Q, "twist": t, "null_space": {"objective": "joint_limits", "joint_velocities": Q}}),
            Some("/null_space"),
        ),
        (
            json!({"joints": Q, "twist": t, "null_space": {"joint_velocities": Q, "gain": 2.0}}),
            Some("/null_space/gain"),
        ),
        (
            json!({"joints": Q, "twist": t, "null_space": {"joint_velocities": [1, 2]}}),
            Some("/null_space/joint_velocities"),
        ),
        (
            json!({"joints": Q, "joint_velocities": Q, "null_space": {"objective": "manipulability"}}),
            Some("/null_space"),
        ),
        (json!({"joints": Q, "twist": {"linear": {"x": 0, "y": 0, "z": 0}}}), Some("/twist")),
        (json!({"joints": Q, "joint_velocities": {"s0": 1.0}}), Some("/joint_velocities/e1")),
        (json!({"joints": [0, 0, 0, 9, 0, 0, 0], "joint_velocities": Q}), Some("/joints/3")),
        (json!({"joints": Q, "joint_velocities": [0, 0, 2e6, 0, 0, 0, 0]}), Some("/joint_velocities/2")),
        (json!({"joints": Q, "twist": twist_json([0.0, 0.0, 0.0, 0.0, 0.0, 1e7])}), Some("/twist")),
        (
            json!({"joints": Q, "twist": t, "null_space": {"objective": "joint_limits", "gain": 1e7}}),
            Some("/null_space/gain"),
        ),
        (json!({"joints": Q, "twist": t, "damping": {"max": 1e-12}}), Some("/damping/max")),
        (
            json!({"joints": Q, "twist": t, "tool": {"position": {"x": 1e4, "y": 0, "z": 0}, "rpy": {"roll": 0, "pitch": 0, "yaw": 0}}}),
            Some("/tool/position"),
        ),
    ];
    for (req, pointer) in cases {
        let (s, b) = app.post("/velocity", &req).await;
        assert_problem(s, &b, 422, pointer);
    }
}

#[tokio::test]
async fn extreme_but_accepted_inputs_give_finite_answers() {
    let app = spawn_app().await;
    let big = twist_json([1e6, -1e6, 1e6, 1e6, -1e6, 1e6]);
    let tool = json!({"position": {"x": 999.0, "y": 0, "z": 0}, "rpy": {"roll": 0, "pitch": 0, "yaw": 0}});
    for (method, damping) in [
        ("pseudoinverse", json!({})),
        ("damped", json!({"threshold": 1e3, "max": 1e-9})),
        ("damped", json!({"threshold": 1e-9, "max": 1e3})),
    ] {
        for q in [ZEROS, [1e300, -1e300, 0.0, 1e10, -3.0, 1e-300, 7.0]] {
            let req = json!({
                "joints": q, "check_limits": false, "twist": big, "method": method, "damping": damping,
                "tool": tool, "null_space": {"objective": "manipulability", "gain": 1e6}, "scale_to_limits": true
            });
            let (status, body) = app.post("/velocity", &req).await;
            assert_eq!(status, 200, "{body}");
            let all = joints(&body["joint_velocities"])
                .into_iter()
                .chain(twist(&body["achieved_twist"]))
                .chain(twist(&body["residual"]))
                .chain([body["damping"].as_f64().unwrap(), body["scale"].as_f64().unwrap()]);
            for v in all {
                assert!(v.is_finite(), "{method} {q:?}: {body}");
            }
        }
    }
    let (status, body) =
        app.post("/jacobian", &json!({"joints": HUGE, "check_limits": false, "tool": tool})).await;
    assert_eq!(status, 200, "{body}");
    assert!(body["manipulability"].as_f64().unwrap().is_finite());
    assert!(body["condition_number"].as_f64().is_some_and(f64::is_finite));
}
