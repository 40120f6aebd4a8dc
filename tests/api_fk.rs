//! `POST /fk` through HTTP, against the reference vectors.

mod common;

use common::*;
use serde_json::{Value, json};

fn pose_matrix(pose: &Value) -> ([[f64; 3]; 3], [f64; 3]) {
    let r = matrix(&pose["rotation"]);
    let p = &pose["position"];
    (
        std::array::from_fn(|i| std::array::from_fn(|j| r[i][j])),
        [p["x"].as_f64().unwrap(), p["y"].as_f64().unwrap(), p["z"].as_f64().unwrap()],
    )
}

fn assert_pose_matches(pose: &Value, t: &Value, tol: f64) {
    let (r, p) = pose_matrix(pose);
    let m = matrix(t);
    for i in 0..3 {
        assert!((p[i] - m[i][3]).abs() < tol, "position {i}: {} vs {}", p[i], m[i][3]);
        for j in 0..3 {
            assert!((r[i][j] - m[i][j]).abs() < tol, "rotation {i}{j}");
        }
    }
    // The quaternion and rpy describe the same rotation.
    let q = &pose["orientation"];
    let (x, y, z, w) = (
        q["x"].as_f64().unwrap(),
        q["y"].as_f64().unwrap(),
        q["z"].as_f64().unwrap(),
        q["w"].as_f64().unwrap(),
    );
    let rq = [
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w)],
        [2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w)],
        [2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y)],
    ];
    for i in 0..3 {
        for j in 0..3 {
            assert!((rq[i][j] - r[i][j]).abs() < 1e-9, "quaternion disagrees with rotation");
        }
    }
}

#[tokio::test]
async fn batch_fk_matches_every_reference_sample_in_base_and_mount_frames() {
    let app = spawn_app().await;
    for side in ["left", "right"] {
        let reference = arm_reference(side);
        let samples = reference["samples"].as_array().unwrap();
        let configs: Vec<Value> = samples.iter().map(|s| s["q"].clone()).collect();
        let (status, body) =
            app.post("/fk", &json!({"arm": side, "configurations": configs, "links": true})).await;
        assert_eq!(status, 200, "{body}");
        assert_eq!(body["arm"], side);
        assert_eq!(body["frame"], "base");
        assert_eq!(body["units"], json!({"length": "m", "angle": "rad"}));
        let results = body["results"].as_array().unwrap();
        assert_eq!(results.len(), samples.len());
        for (r, s) in results.iter().zip(samples) {
            assert_pose_matches(&r["pose"], &s["T_torso_hand"], 1e-9);
            let links = r["links"].as_array().unwrap();
            let names: Vec<&str> = links.iter().map(|l| l["name"].as_str().unwrap()).collect();
            assert_eq!(names, ["s0", "s1", "e0", "e1", "w0", "w1", "w2", "hand"]);
            for k in 0..7 {
                assert_pose_matches(&links[k]["pose"], &s["T_torso_joint"][k], 1e-9);
            }
            assert_pose_matches(&links[7]["pose"], &s["T_torso_hand"], 1e-9);
        }
        let (status, body) =
            app.post("/fk", &json!({"arm": side, "frame": "arm_mount", "configurations": configs})).await;
        assert_eq!(status, 200);
        for (r, s) in body["results"].as_array().unwrap().iter().zip(samples) {
            assert_pose_matches(&r["pose"], &s["T_mount_hand"], 1e-9);
        }
    }
}

#[tokio::test]
async fn paper_table_iv_configurations_in_every_frame() {
    let app = spawn_app().await;
    let special = vectors("baxter_special_configs.json");
    for side in ["left", "right"] {
        for (name, cfg) in special["configs"].as_object().unwrap() {
            let q = &cfg["q_s0_to_w2"];
            let expected = &special["arms"][side][name];
            for (frame, key) in [
                ("base", "hand_pos_mm_torso"),
                ("arm_mount", "hand_pos_mm_arm_mount"),
                ("shoulder", "hand_pos_mm_s0_fixed"),
            ] {
                let (status, body) =
                    app.post("/fk", &json!({"arm": side, "frame": frame, "joints": q})).await;
                assert_eq!(status, 200, "{body}");
                assert_eq!(body["frame"], frame);
                let p = &body["pose"]["position"];
                let mm = floats(&expected[key]);
                for (i, c) in ["x", "y", "z"].iter().enumerate() {
                    assert!(
                        (p[c].as_f64().unwrap() * 1000.0 - mm[i]).abs() < 1e-6,
                        "{side} {name} {frame} {c}"
                    );
                }
            }
        }
    }
}

#[tokio::test]
async fn degrees_named_joints_and_radians_agree() {
    let app = spawn_app().await;
    let q = [0.3, -0.5, 0.2, 1.1, -0.4, 0.9, 0.1];
    let (_, rad) = app.post("/fk", &json!({"joints": q})).await;
    let deg: Vec<f64> = q.iter().map(|v: &f64| v.to_degrees()).collect();
    let named = json!({"left_s0": deg[0], "s1": deg[1], "e0": deg[2], "left_e1": deg[3], "w0": deg[4], "w1": deg[5], "w2": deg[6]});
    let (status, body) = app.post("/fk", &json!({"joints": named, "angle_unit": "deg"})).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["units"]["angle"], "deg");
    for c in ["x", "y", "z"] {
        assert!(
            (rad["pose"]["position"][c].as_f64().unwrap() - body["pose"]["position"][c].as_f64().unwrap())
                .abs()
                < 1e-12
        );
    }
    for c in ["roll", "pitch", "yaw"] {
        let r = rad["pose"]["rpy"][c].as_f64().unwrap();
        let d = body["pose"]["rpy"][c].as_f64().unwrap();
        assert!((r.to_degrees() - d).abs() < 1e-9, "rpy {c} in degrees");
    }
}

#[tokio::test]
async fn dh_model_is_within_a_tenth_of_a_millimetre_of_the_urdf_model() {
    let app = spawn_app().await;
    let reference = arm_reference("left");
    let configs: Vec<Value> =
        reference["samples"].as_array().unwrap().iter().take(50).map(|s| s["q"].clone()).collect();
    let (_, urdf) = app.post("/fk", &json!({"configurations": configs, "links": true})).await;
    let (status, dh) =
        app.post("/fk", &json!({"configurations": configs, "model": "dh", "links": true})).await;
    assert_eq!(status, 200);
    assert_eq!(dh["model"], "dh");
    let mut worst: f64 = 0.0;
    for (a, b) in urdf["results"].as_array().unwrap().iter().zip(dh["results"].as_array().unwrap()) {
        for (la, lb) in a["links"].as_array().unwrap().iter().zip(b["links"].as_array().unwrap()) {
            assert_eq!(la["name"], lb["name"]);
            let (_, pa) = pose_matrix(&la["pose"]);
            let (_, pb) = pose_matrix(&lb["pose"]);
            let d = ((pa[0] - pb[0]).powi(2) + (pa[1] - pb[1]).powi(2) + (pa[2] - pb[2]).powi(2)).sqrt();
            worst = worst.max(d);
        }
    }
    assert!(worst < 1e-4 && worst > 1e-6, "worst {worst}");
}

#[tokio::test]
async fn tool_offset_moves_the_end_effector_along_the_hand_axes() {
    let app = spawn_app().await;
    let q = [0.3, -0.5, 0.2, 1.1, -0.4, 0.9, 0.1];
    let tool =
        json!({"position": {"x": 0.0, "y": 0.0, "z": 0.1}, "rpy": {"roll": 0.0, "pitch": 0.0, "yaw": 0.0}});
    let (_, plain) = app.post("/fk", &json!({"joints": q})).await;
    let (status, with_tool) = app.post("/fk", &json!({"joints": q, "tool": tool, "links": true})).await;
    assert_eq!(status, 200, "{with_tool}");
    let (r, p) = pose_matrix(&plain["pose"]);
    let (_, pt) = pose_matrix(&with_tool["pose"]);
    for i in 0..3 {
        assert!((pt[i] - (p[i] + 0.1 * r[i][2])).abs() < 1e-12);
    }
    let names: Vec<&str> =
        with_tool["links"].as_array().unwrap().iter().map(|l| l["name"].as_str().unwrap()).collect();
    assert_eq!(names.last(), Some(&"tool"));
}

#[tokio::test]
async fn batch_preserves_order_and_single_has_no_results() {
    let app = spawn_app().await;
    let a = [0.0; 7];
    let b = [0.5, -0.5, 0.5, 1.0, 0.5, 0.5, 0.5];
    let (_, batch) = app.post("/fk", &json!({"configurations": [b, a, b]})).await;
    let (_, sa) = app.post("/fk", &json!({"joints": a})).await;
    let (_, sb) = app.post("/fk", &json!({"joints": b})).await;
    assert!(sa.get("results").is_none());
    let r = batch["results"].as_array().unwrap();
    assert_eq!(r[0]["pose"], sb["pose"]);
    assert_eq!(r[1]["pose"], sa["pose"]);
    assert_eq!(r[2]["pose"], sb["pose"]);
}

#[tokio::test]
async fn limits_are_enforced_unless_disabled() {
    let app = spawn_app().await;
    let q = json!({"s0": 0, "s1": 0, "e0": 0, "e1": 3.0, "w0": 0, "w1": 0, "w2": 0});
    let (status, body) = app.post("/fk", &json!({"joints": q})).await;
    assert_problem(status, &body, 422, Some("/joints/e1"));
    assert!(body["errors"][0]["detail"].as_str().unwrap().contains("2.618"));
    let (status, body) = app.post("/fk", &json!({"joints": q, "check_limits": false})).await;
    assert_eq!(status, 200, "{body}");
    // Exactly at a limit plus the 1e-9 rad slack is accepted.
    let (status, _) = app.post("/fk", &json!({"joints": [0, 0, 0, 2.618 + 0.5e-9, 0, 0, 0]})).await;
    assert_eq!(status, 200);
    let (status, body) =
        app.post("/fk", &json!({"configurations": [[0, 0, 0, 0, 0, 0, 0], [0, 0, 0, -0.2, 0, 0, 0]]})).await;
    assert_problem(status, &body, 422, Some("/configurations/1/3"));
}
