//! `POST /jacobian` through HTTP, against the reference vectors and the service's own `/fk`.

mod common;

use common::*;
use serde_json::{Value, json};

const Q: [f64; 7] = [0.3, -0.5, 0.2, 1.1, -0.4, 0.9, 0.1];
const ZEROS: [f64; 7] = [0.0; 7];

fn jac(v: &Value) -> Vec<Vec<f64>> {
    let m = matrix(&v["jacobian"]);
    assert_eq!(m.len(), 6);
    assert!(m.iter().all(|r| r.len() == 7));
    m
}

fn rotation(pose: &Value) -> Vec<Vec<f64>> {
    matrix(&pose["rotation"])
}

fn position(pose: &Value) -> [f64; 3] {
    let p = &pose["position"];
    [p["x"].as_f64().unwrap(), p["y"].as_f64().unwrap(), p["z"].as_f64().unwrap()]
}

/// `Rᵀ · v` for the 3-row block starting at `row0` of column `c`.
fn rotate_back(r: &[Vec<f64>], j: &[Vec<f64>], row0: usize, c: usize) -> [f64; 3] {
    std::array::from_fn(|i| (0..3).map(|k| r[k][i] * j[row0 + k][c]).sum())
}

#[tokio::test]
async fn batch_matches_j_hand_lwa_of_every_reference_sample_on_both_arms() {
    let app = spawn_app().await;
    for side in ["left", "right"] {
        let reference = arm_reference(side);
        let samples = reference["samples"].as_array().unwrap();
        let configs: Vec<Value> = samples.iter().map(|s| s["q"].clone()).collect();
        let (status, body) = app.post("/jacobian", &json!({"arm": side, "configurations": configs})).await;
        assert_eq!(status, 200, "{body}");
        assert_eq!(body["arm"], side);
        assert_eq!(body["frame"], "base");
        assert_eq!(body["expressed_in"], "frame");
        assert_eq!(body["units"], json!({"length": "m", "angle": "rad"}));
        let results = body["results"].as_array().unwrap();
        assert_eq!(results.len(), 200);
        for (r, s) in results.iter().zip(samples) {
            let j = jac(r);
            let want = matrix(&s["J_hand_lwa"]);
            for row in 0..6 {
                assert!(max_abs_diff(&j[row], &want[row]) < 1e-9, "{side} sample {}", s["i"]);
            }
            let sv = floats(&r["singular_values"]);
            assert!(sv.windows(2).all(|w| w[0] >= w[1]));
            assert_eq!(r["rank"], 6);
            let product: f64 = sv.iter().product();
            assert!((r["manipulability"].as_f64().unwrap() - product).abs() < 1e-15);
            let cond = r["condition_number"].as_f64().unwrap();
            assert!((cond - sv[0] / sv[5]).abs() < 1e-9 * cond);
            assert!(r["rank_tolerance"].as_f64().unwrap() < 1e-14);
            assert!(r.get("singular_directions").is_none());
        }
    }
}

#[tokio::test]
async fn frames_and_end_effector_axes_rotate_both_blocks() {
    let app = spawn_app().await;
    let (_, base) = app.post("/jacobian", &json!({"arm": "right", "joints": Q})).await;
    let jb = jac(&base);
    for frame in ["arm_mount", "shoulder"] {
        let (status, body) =
            app.post("/jacobian", &json!({"arm": "right", "joints": Q, "frame": frame})).await;
        assert_eq!(status, 200, "{body}");
        assert_eq!(body["frame"], frame);
        // The frame's orientation in the base frame, from /fk of the frame's own identity:
        // the hand's rotation in base = R_base_frame · (hand's rotation in frame).
        let (_, fk_base) = app.post("/fk", &json!({"arm": "right", "joints": Q})).await;
        let (_, fk_frame) = app.post("/fk", &json!({"arm": "right", "joints": Q, "frame": frame})).await;
        let rb = rotation(&fk_base["pose"]);
        let rf = rotation(&fk_frame["pose"]);
        // R_base_frame = R_base_hand · R_frame_handᵀ.
        let r: Vec<Vec<f64>> =
            (0..3).map(|i| (0..3).map(|k| (0..3).map(|m| rb[i][m] * rf[k][m]).sum()).collect()).collect();
        let jf = jac(&body);
        for c in 0..7 {
            for row0 in [0, 3] {
                let v = rotate_back(&r, &jb, row0, c);
                for i in 0..3 {
                    assert!((jf[row0 + i][c] - v[i]).abs() < 1e-12, "{frame} col {c}");
                }
            }
        }
        let (a, b) = (floats(&body["singular_values"]), floats(&base["singular_values"]));
        assert!(max_abs_diff(&a, &b) < 1e-13);
    }
    let (status, ee) =
        app.post("/jacobian", &json!({"arm": "right", "joints": Q, "expressed_in": "end_effector"})).await;
    assert_eq!(status, 200, "{ee}");
    assert_eq!(ee["expressed_in"], "end_effector");
    let (_, fk) = app.post("/fk", &json!({"arm": "right", "joints": Q})).await;
    let r = rotation(&fk["pose"]);
    let je = jac(&ee);
    for c in 0..7 {
        for row0 in [0, 3] {
            let v = rotate_back(&r, &jb, row0, c);
            for i in 0..3 {
                assert!((je[row0 + i][c] - v[i]).abs() < 1e-12);
            }
        }
    }
    // In its own axes the last column is the W2 axis, the hand's z.
    assert!((je[5][6] - 1.0).abs() < 1e-12 && je[3][6].abs() < 1e-12 && je[4][6].abs() < 1e-12);
}

#[tokio::test]
async fn tool_point_adds_the_lever_arm_and_dh_model_is_close() {
    let app = spawn_app().await;
    let tool =
        json!({"position": {"x": 0.0, "y": 0.0, "z": 0.13}, "rpy": {"roll": 0.0, "pitch": 0.0, "yaw": 0.0}});
    let (_, hand) = app.post("/jacobian", &json!({"joints": Q})).await;
    let (status, tooled) = app.post("/jacobian", &json!({"joints": Q, "tool": tool})).await;
    assert_eq!(status, 200, "{tooled}");
    let (_, fk_hand) = app.post("/fk", &json!({"joints": Q})).await;
    let (_, fk_tool) = app.post("/fk", &json!({"joints": Q, "tool": tool})).await;
    let (ph, pt) = (position(&fk_hand["pose"]), position(&fk_tool["pose"]));
    let lever = [pt[0] - ph[0], pt[1] - ph[1], pt[2] - ph[2]];
    let (jh, jt) = (jac(&hand), jac(&tooled));
    for c in 0..7 {
        let w = [jh[3][c], jh[4][c], jh[5][c]];
        let cross = [
            w[1] * lever[2] - w[2] * lever[1],
            w[2] * lever[0] - w[0] * lever[2],
            w[0] * lever[1] - w[1] * lever[0],
        ];
        for i in 0..3 {
            assert!((jt[i][c] - jh[i][c] - cross[i]).abs() < 1e-12);
            assert_eq!(jt[i + 3][c], jh[i + 3][c]);
        }
    }
    let (status, dh) = app.post("/jacobian", &json!({"joints": Q, "model": "dh"})).await;
    assert_eq!(status, 200);
    assert_eq!(dh["model"], "dh");
    let jd = jac(&dh);
    for row in 0..6 {
        let d = max_abs_diff(&jd[row], &jh[row]);
        assert!(d < 1e-4, "row {row}: {d}");
    }
    assert!(max_abs_diff(&jd[0], &jh[0]) > 1e-7, "the paper's d3 changes the linear rows");
}

#[tokio::test]
async fn degrees_scale_the_linear_rows_and_keep_the_analysis() {
    let app = spawn_app().await;
    let deg: Vec<f64> = Q.iter().map(|v| v.to_degrees()).collect();
    let (_, rad) = app.post("/jacobian", &json!({"joints": Q})).await;
    let (status, body) = app.post("/jacobian", &json!({"joints": deg, "angle_unit": "deg"})).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["units"]["angle"], "deg");
    let (jr, jd) = (jac(&rad), jac(&body));
    for c in 0..7 {
        for i in 0..3 {
            assert!((jd[i][c] - jr[i][c] * std::f64::consts::PI / 180.0).abs() < 1e-15);
            assert!((jd[i + 3][c] - jr[i + 3][c]).abs() < 1e-15);
        }
    }
    assert!(max_abs_diff(&floats(&body["singular_values"]), &floats(&rad["singular_values"])) < 1e-13);
}

#[tokio::test]
async fn singular_directions_are_unit_and_the_null_space_does_not_move_the_hand() {
    let app = spawn_app().await;
    let (status, body) = app.post("/jacobian", &json!({"joints": Q, "singular_directions": true})).await;
    assert_eq!(status, 200, "{body}");
    let j = jac(&body);
    let sd = &body["singular_directions"];
    let twists = matrix(&sd["twists"]);
    let joint_dirs: Vec<Vec<f64>> = sd["joint_velocities"]
        .as_array()
        .unwrap()
        .iter()
        .map(|o| ["s0", "s1", "e0", "e1", "w0", "w1", "w2"].iter().map(|k| o[k].as_f64().unwrap()).collect())
        .collect();
    let sv = floats(&body["singular_values"]);
    assert_eq!((twists.len(), joint_dirs.len()), (6, 6));
    for i in 0..6 {
        let nu: f64 = twists[i].iter().map(|x| x * x).sum();
        let nv: f64 = joint_dirs[i].iter().map(|x| x * x).sum();
        assert!((nu - 1.0).abs() < 1e-12 && (nv - 1.0).abs() < 1e-12);
        // J vᵢ = σᵢ uᵢ.
        for r in 0..6 {
            let jv: f64 = (0..7).map(|c| j[r][c] * joint_dirs[i][c]).sum();
            assert!((jv - sv[i] * twists[i][r]).abs() < 1e-12);
        }
    }
    let n: Vec<f64> = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"]
        .iter()
        .map(|k| sd["null_space"][k].as_f64().unwrap())
        .collect();
    for r in 0..6 {
        let jn: f64 = (0..7).map(|c| j[r][c] * n[c]).sum();
        assert!(jn.abs() < 1e-12);
    }
}

#[tokio::test]
async fn outstretched_arm_is_flagged_near_singular_with_finite_numbers() {
    let app = spawn_app().await;
    let (status, body) = app.post("/jacobian", &json!({"joints": ZEROS, "singular_directions": true})).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["near_singular"], true);
    assert_eq!(body["near_singular_threshold"], 0.04);
    assert_eq!(body["rank"], 6);
    let cond = body["condition_number"].as_f64().unwrap();
    assert!(cond.is_finite() && cond > 50.0);
    assert!(body["manipulability"].as_f64().unwrap() > 0.0);
    let (_, relaxed) =
        app.post("/jacobian", &json!({"joints": ZEROS, "near_singular_threshold": 0.01})).await;
    assert_eq!(relaxed["near_singular"], false);
    assert_eq!(relaxed["near_singular_threshold"], 0.01);
    let (_, normal) = app.post("/jacobian", &json!({"joints": Q})).await;
    assert_eq!(normal["near_singular"], false);
}

#[tokio::test]
async fn invalid_requests_are_problems_with_pointers() {
    let app = spawn_app().await;
    let (s, b) = app.post("/jacobian", &json!({"arm": "left"})).await;
    assert_problem(s, &b, 422, None);
    let (s, b) = app.post("/jacobian", &json!({"joints": Q, "configurations": [Q]})).await;
    assert_problem(s, &b, 422, None);
    let (s, b) = app.post("/jacobian", &json!({"configurations": [Q, [0, 0, 0, 9, 0, 0, 0]]})).await;
    assert_problem(s, &b, 422, Some("/configurations/1/3"));
    let (s, b) = app.post("/jacobian", &json!({"joints": Q, "expressed_in": "world"})).await;
    assert_problem(s, &b, 422, Some("/expressed_in"));
    let (s, b) = app.post("/jacobian", &json!({"joints": Q, "near_singular_threshold": -1.0})).await;
    assert_problem(s, &b, 422, Some("/near_singular_threshold"));
    let (s, b) =
        app.post("/jacobian", &json!({"joints": Q, "tool": {"position": {"x": 0, "y": 0, "z": 0}}})).await;
    assert_problem(s, &b, 422, Some("/tool"));
    let (s, b) = app.post("/jacobian", &json!({"joints": {"s0": 0.0}})).await;
    assert_problem(s, &b, 422, Some("/joints/e1"));
    // Outside the limits on purpose: allowed with check_limits false, still finite.
    let (s, b) =
        app.post("/jacobian", &json!({"joints": [0, 0, 0, 9, 0, 0, 0], "check_limits": false})).await;
    assert_eq!(s, 200, "{b}");
    assert!(b["singular_values"].as_array().unwrap().iter().all(|v| v.as_f64().unwrap().is_finite()));
}
