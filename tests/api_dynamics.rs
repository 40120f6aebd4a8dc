//! `POST /dynamics` through HTTP, against the reference vectors (Pinocchio 4.1.0).

mod common;

use common::*;
use serde_json::{Value, json};

const NAMES: [&str; 7] = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];

/// A response joint vector (object keyed by short name) in chain order.
fn joints_out(v: &Value) -> Vec<f64> {
    NAMES.iter().map(|n| v[n].as_f64().unwrap_or_else(|| panic!("{n} in {v}"))).collect()
}

fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| (x - y).abs() / y.abs().max(1.0)).fold(0.0, f64::max)
}

/// A single request, or batch item, of reference sample `s`: its `q` and `qd`, and its field `from` given as `field`
/// (`joint_accelerations` from `qdd`, `torques` from `tau_in`).
fn sample_item(s: &Value, field: &str, from: &str) -> Value {
    json!({"joints": s["q"], "joint_velocities": s["qd"], field: s[from]})
}

fn flat(v: &Value) -> Vec<f64> {
    matrix(v).into_iter().flatten().collect()
}

const ALL_TERMS: [&str; 6] = [
    "mass_matrix",
    "coriolis_matrix",
    "coriolis_torques",
    "gravity_torques",
    "kinetic_energy",
    "potential_energy",
];

#[tokio::test]
async fn batch_inverse_dynamics_and_every_term_match_the_reference_for_both_arms() {
    let app = spawn_app().await;
    for side in ["left", "right"] {
        let reference = arm_reference(side);
        let samples = reference["samples"].as_array().unwrap();
        let items: Vec<Value> =
            samples.iter().map(|s| sample_item(s, "joint_accelerations", "qdd")).collect();
        let (status, body) =
            app.post("/dynamics", &json!({"arm": side, "configurations": items, "include": ALL_TERMS})).await;
        assert_eq!(status, 200, "{body}");
        assert_eq!(body["arm"], side);
        assert_eq!(body["frame"], "base");
        assert_eq!(
            body["units"],
            json!({"length": "m", "angle": "rad", "torque": "N·m", "energy": "J", "mass": "kg"})
        );
        assert_eq!(body["dynamics_model"], "rigid_body");
        assert_eq!(body["gravity"], json!([0.0, 0.0, -9.81]));
        let results = body["results"].as_array().unwrap();
        assert_eq!(results.len(), samples.len());
        for (r, s) in results.iter().zip(samples) {
            assert!(rel_err(&joints_out(&r["torques"]), &floats(&s["tau_rnea"])) < 1e-9);
            assert!(rel_err(&joints_out(&r["gravity_torques"]), &floats(&s["g"])) < 1e-9);
            let nle = floats(&s["nle"]);
            let g = floats(&s["g"]);
            let cv: Vec<f64> = nle.iter().zip(&g).map(|(a, b)| a - b).collect();
            assert!(rel_err(&joints_out(&r["coriolis_torques"]), &cv) < 1e-9);
            assert!(rel_err(&flat(&r["mass_matrix"]), &flat(&s["M"])) < 1e-9);
            assert!(rel_err(&flat(&r["coriolis_matrix"]), &flat(&s["C"])) < 1e-9);
            let t = r["kinetic_energy"].as_f64().unwrap();
            assert!((t - s["kinetic_energy"].as_f64().unwrap()).abs() < 1e-9);
            let u = r["potential_energy"].as_f64().unwrap();
            assert!((u - s["potential_energy"].as_f64().unwrap()).abs() < 1e-9);
            assert!(r["effort_limit_exceeded"].is_array());
            assert!(r.get("joint_accelerations").is_none());
        }
    }
}

#[tokio::test]
async fn forward_dynamics_matches_aba_of_the_reference() {
    let app = spawn_app().await;
    for side in ["left", "right"] {
        let reference = arm_reference(side);
        let samples = reference["samples"].as_array().unwrap();
        let items: Vec<Value> = samples.iter().map(|s| sample_item(s, "torques", "tau_in")).collect();
        let (status, body) = app.post("/dynamics", &json!({"arm": side, "configurations": items})).await;
        assert_eq!(status, 200, "{body}");
        for (r, s) in body["results"].as_array().unwrap().iter().zip(samples) {
            assert!(rel_err(&joints_out(&r["joint_accelerations"]), &floats(&s["qdd_aba"])) < 1e-9);
            assert!(r.get("torques").is_none());
        }
    }
    // A single problem answers at the top level.
    let s = &arm_reference("left")["samples"][0];
    let (status, body) = app.post("/dynamics", &sample_item(s, "torques", "tau_in")).await;
    assert_eq!(status, 200, "{body}");
    assert!(rel_err(&joints_out(&body["joint_accelerations"]), &floats(&s["qdd_aba"])) < 1e-9);
    assert!(body.get("results").is_none());
}

#[tokio::test]
async fn degrees_convert_positions_rates_accelerations_and_the_matrices() {
    let app = spawn_app().await;
    let s = &arm_reference("left")["samples"][3];
    let deg = |v: &Value| -> Vec<f64> { floats(v).iter().map(|x| x.to_degrees()).collect() };
    let (q, v, a) = (deg(&s["q"]), deg(&s["qd"]), deg(&s["qdd"]));
    let named: Value = NAMES.iter().zip(&q).map(|(n, x)| (format!("left_{n}"), json!(x))).collect();
    let (status, body) = app
        .post(
            "/dynamics",
            &json!({"angle_unit": "deg", "joints": named, "joint_velocities": v, "joint_accelerations": a,
                    "include": ALL_TERMS}),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["units"]["angle"], "deg");
    let tau = joints_out(&body["torques"]);
    assert!(rel_err(&tau, &floats(&s["tau_rnea"])) < 1e-9, "torques stay in N·m");
    // τ = M q̈ + C q̇ + g in the request's units.
    let m = matrix(&body["mass_matrix"]);
    let c = matrix(&body["coriolis_matrix"]);
    let g = joints_out(&body["gravity_torques"]);
    for i in 0..7 {
        let sum: f64 = (0..7).map(|j| m[i][j] * a[j] + c[i][j] * v[j]).sum::<f64>() + g[i];
        assert!((sum - tau[i]).abs() < 1e-9 * (1.0 + tau[i].abs()), "row {i}");
    }
    // Forward dynamics answers in deg/s².
    let (status, body) = app
        .post(
            "/dynamics",
            &json!({"angle_unit": "deg", "joints": q, "joint_velocities": v, "torques": s["tau_in"]}),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    assert!(rel_err(&joints_out(&body["joint_accelerations"]), &deg(&s["qdd_aba"])) < 1e-9);
}

/// The fingers of the electric gripper as a payload in the hand frame: the reference
/// `fingers_locked` W2 body minus the primary one.
fn fingers_payload(primary: &Value, locked: &Value) -> Value {
    let body = |m: &Value| m["bodies"][6].clone();
    let (a, b) = (body(primary), body(locked));
    let (ma, mb) = (a["mass"].as_f64().unwrap(), b["mass"].as_f64().unwrap());
    let (ca, cb) = (floats(&a["com_in_joint_frame"]), floats(&b["com_in_joint_frame"]));
    let m = mb - ma;
    let c: Vec<f64> = (0..3).map(|i| (mb * cb[i] - ma * ca[i]) / m).collect();
    let about = |mass: f64, com: &[f64], i_c: &Value| -> [[f64; 3]; 3] {
        let i_c = matrix(i_c);
        let d: Vec<f64> = (0..3).map(|k| com[k] - c[k]).collect();
        let dd: f64 = d.iter().map(|x| x * x).sum();
        std::array::from_fn(|r| {
            std::array::from_fn(|s| i_c[r][s] + mass * (if r == s { dd } else { 0.0 } - d[r] * d[s]))
        })
    };
    let ib = about(mb, &cb, &b["inertia_about_com_in_joint_frame"]);
    let ia = about(ma, &ca, &a["inertia_about_com_in_joint_frame"]);
    let i: [[f64; 3]; 3] = std::array::from_fn(|r| std::array::from_fn(|s| ib[r][s] - ia[r][s]));
    let i: [[f64; 3]; 3] = std::array::from_fn(|r| std::array::from_fn(|s| 0.5 * (i[r][s] + i[s][r])));
    // The hand frame is the W2 frame moved along z (T_w2_hand has no rotation).
    let hand_z = primary["T_w2_hand"][2][3].as_f64().unwrap();
    assert_eq!(flat(&primary["T_w2_hand"])[0], 1.0);
    json!({"mass": m, "center_of_mass": {"x": c[0], "y": c[1], "z": c[2] - hand_z}, "inertia": i})
}

#[tokio::test]
async fn a_payload_reaches_the_fingers_locked_variant() {
    let app = spawn_app().await;
    let variants = vectors("baxter_dynamics_variants.json");
    for side in ["left", "right"] {
        let main = arm_reference(side);
        let locked = &variants["arms"][side]["fingers_locked"];
        let payload = fingers_payload(&main["model"], &locked["model"]);
        let samples = main["samples"].as_array().unwrap();
        let items: Vec<Value> = locked["samples"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| {
                let s = &samples[v["i"].as_u64().unwrap() as usize];
                sample_item(s, "joint_accelerations", "qdd")
            })
            .collect();
        let (status, body) = app
            .post(
                "/dynamics",
                &json!({"arm": side, "payload": payload, "configurations": items,
                        "include": ["mass_matrix", "gravity_torques", "kinetic_energy"]}),
            )
            .await;
        assert_eq!(status, 200, "{body}");
        for (r, v) in body["results"].as_array().unwrap().iter().zip(locked["samples"].as_array().unwrap()) {
            assert!(rel_err(&joints_out(&r["torques"]), &floats(&v["tau_rnea"])) < 1e-9);
            assert!(rel_err(&joints_out(&r["gravity_torques"]), &floats(&v["g"])) < 1e-9);
            assert!(rel_err(&flat(&r["mass_matrix"]), &flat(&v["M"])) < 1e-9);
            let t = r["kinetic_energy"].as_f64().unwrap();
            assert!((t - v["kinetic_energy"].as_f64().unwrap()).abs() < 1e-9);
        }
    }
}

#[tokio::test]
async fn non_physical_payloads_are_422_at_the_field() {
    let app = spawn_app().await;
    let q = [0.0, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0];
    let base = |payload: Value| json!({"joints": q, "include": ["gravity_torques"], "payload": payload});
    let com = json!({"x": 0.0, "y": 0.0, "z": 0.05});
    let cases = [
        (json!({"mass": -1.0, "center_of_mass": com}), "/payload/mass"),
        (
            json!({"mass": 1.0, "center_of_mass": com, "inertia": [[1e-3, 1e-4, 0], [0, 1e-3, 0], [0, 0, 1e-3]]}),
            "/payload/inertia",
        ),
        (
            json!({"mass": 1.0, "center_of_mass": com, "inertia": [[1e-3, 0, 0], [0, -1e-3, 0], [0, 0, 1e-3]]}),
            "/payload/inertia",
        ),
        (
            json!({"mass": 1.0, "center_of_mass": com, "inertia": [[1e-3, 0, 0], [0, 1e-3, 0], [0, 0, 3e-3]]}),
            "/payload/inertia",
        ),
        (json!({"mass": 1.0, "center_of_mass": {"x": 0.0, "y": 0.0}}), "/payload/center_of_mass"),
    ];
    for (payload, pointer) in cases {
        let (status, body) = app.post("/dynamics", &base(payload)).await;
        assert_problem(status, &body, 422, Some(pointer));
    }
    // A physical payload makes the arm heavier.
    let (_, plain) = app.post("/dynamics", &base(json!({"mass": 0.0, "center_of_mass": com}))).await;
    let (status, heavy) = app.post("/dynamics", &base(json!({"mass": 2.0, "center_of_mass": com}))).await;
    assert_eq!(status, 200, "{heavy}");
    let (a, b) = (joints_out(&plain["gravity_torques"]), joints_out(&heavy["gravity_torques"]));
    assert!((a[3] - b[3]).abs() > 0.5, "{a:?} {b:?}");
}

#[tokio::test]
async fn gravity_is_configurable_and_given_in_the_request_frame() {
    let app = spawn_app().await;
    let s = &arm_reference("right")["samples"][7];
    let problem = |extra: Value| {
        let mut body = json!({"arm": "right", "joints": s["q"], "joint_velocities": s["qd"],
                              "joint_accelerations": s["qdd"], "include": ["gravity_torques"]});
        body.as_object_mut().unwrap().extend(extra.as_object().unwrap().clone());
        body
    };
    let (_, with_g) = app.post("/dynamics", &problem(json!({}))).await;
    let (status, zero_g) = app.post("/dynamics", &problem(json!({"gravity": [0.0, 0.0, 0.0]}))).await;
    assert_eq!(status, 200, "{zero_g}");
    let g = joints_out(&with_g["gravity_torques"]);
    let diff: Vec<f64> = joints_out(&with_g["torques"])
        .iter()
        .zip(joints_out(&zero_g["torques"]))
        .map(|(a, b)| a - b)
        .collect();
    assert!(rel_err(&diff, &g) < 1e-12);
    assert!(joints_out(&zero_g["gravity_torques"]).iter().all(|x| x.abs() < 1e-15));
    // The arm mount's z axis is the base's, so gravity straight down reads the same there; a
    // sideways gravity differs by the mount's yaw.
    let (_, mount) = app.post("/dynamics", &problem(json!({"frame": "arm_mount"}))).await;
    assert_eq!(mount["frame"], "arm_mount");
    assert!(rel_err(&joints_out(&mount["torques"]), &joints_out(&with_g["torques"])) < 1e-12);
    let r = matrix(&arm_reference("right")["model"]["T_torso_arm_mount"]);
    let g_mount = [9.81 * r[0][0], 9.81 * r[0][1], 9.81 * r[0][2]]; // Rᵀ · (9.81, 0, 0)
    let (_, a) = app.post("/dynamics", &problem(json!({"frame": "arm_mount", "gravity": g_mount}))).await;
    let (_, b) = app.post("/dynamics", &problem(json!({"gravity": [9.81, 0.0, 0.0]}))).await;
    assert!(rel_err(&joints_out(&a["torques"]), &joints_out(&b["torques"])) < 1e-9, "{a} {b}");
    let (status, body) = app.post("/dynamics", &problem(json!({"gravity": [0.0, 0.0]}))).await;
    assert_problem(status, &body, 422, Some("/gravity"));
}

#[tokio::test]
async fn torques_beyond_the_effort_limits_are_flagged() {
    let app = spawn_app().await;
    let q = [0.0, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0];
    // Holding this pose against gravity takes more than S1's 50 N·m (the real arm has a spring).
    let (_, still) =
        app.post("/dynamics", &json!({"joints": q, "joint_accelerations": [0, 0, 0, 0, 0, 0, 0]})).await;
    assert_eq!(still["effort_limit_exceeded"], json!(["s1"]), "{still}");
    assert!(joints_out(&still["torques"])[1].abs() > 50.0);
    let (_, weightless) = app
        .post(
            "/dynamics",
            &json!({"joints": q, "joint_accelerations": [0, 0, 0, 0, 0, 0, 0], "gravity": [0, 0, 0]}),
        )
        .await;
    assert_eq!(weightless["effort_limit_exceeded"], json!([]));
    let (_, fast) = app
        .post(
            "/dynamics",
            &json!({"joints": q, "joint_accelerations": [0, 0, 0, 0, 0, 0, 40000], "gravity": [0, 0, 0]}),
        )
        .await;
    let flagged = fast["effort_limit_exceeded"].as_array().unwrap();
    assert!(flagged.contains(&json!("w2")), "{fast}");
    assert!(joints_out(&fast["torques"])[6].abs() > 15.0);
    // Forward dynamics flags the torques it was given.
    let (_, fwd) = app.post("/dynamics", &json!({"joints": q, "torques": [60, 10, 0, 0, 0, 0, -16]})).await;
    assert_eq!(fwd["effort_limit_exceeded"], json!(["s0", "w2"]));
}

#[tokio::test]
async fn point_mass_model_through_http() {
    let app = spawn_app().await;
    let reference = arm_reference("left");
    let samples = &reference["samples"].as_array().unwrap()[..20];
    let items: Vec<Value> = samples.iter().map(|s| sample_item(s, "joint_accelerations", "qdd")).collect();
    let (status, body) = app
        .post(
            "/dynamics",
            &json!({"dynamics_model": "point_mass", "configurations": items,
                    "include": ["gravity_torques", "mass_matrix", "coriolis_torques"]}),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["dynamics_model"], "point_mass");
    assert_eq!(body["mass_placement"], "com");
    for (r, s) in body["results"].as_array().unwrap().iter().zip(samples) {
        // Gravity depends on masses and centres of mass only: the same as the rigid body's.
        assert!(rel_err(&joints_out(&r["gravity_torques"]), &floats(&s["g"])) < 1e-12);
        // Forward dynamics of the point-mass model inverts its inverse dynamics.
        let (status, fwd) = app
            .post(
                "/dynamics",
                &json!({"dynamics_model": "point_mass", "joints": s["q"], "joint_velocities": s["qd"],
                        "torques": r["torques"]}),
            )
            .await;
        assert_eq!(status, 200, "{fwd}");
        let a = joints_out(&fwd["joint_accelerations"]);
        let expected = floats(&s["qdd"]);
        assert!(a.iter().zip(&expected).all(|(x, y)| (x - y).abs() < 1e-5 * (1.0 + y.abs())), "{a:?}");
    }
    // With the masses at the link ends nothing moves with W2: forward dynamics is undefined.
    let s = &samples[0];
    let (status, body) = app
        .post(
            "/dynamics",
            &json!({"dynamics_model": "point_mass", "mass_placement": "link_end", "joints": s["q"],
                    "torques": [0, 0, 0, 0, 0, 0, 0]}),
        )
        .await;
    assert_problem(status, &body, 422, Some("/joints"));
    let (status, body) = app
        .post(
            "/dynamics",
            &json!({"dynamics_model": "point_mass", "mass_placement": "link_end", "joints": s["q"],
                    "include": ["mass_matrix"]}),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["mass_placement"], "link_end");
    assert!(matrix(&body["mass_matrix"])[6].iter().all(|x| x.abs() < 1e-15));
}

#[tokio::test]
async fn invalid_requests_point_at_the_field() {
    let app = spawn_app().await;
    let q = json!([0.0, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0]);
    let z = json!([0, 0, 0, 0, 0, 0, 0]);
    let cases: Vec<(Value, Option<&str>)> = vec![
        (json!({"joints": q, "joint_accelerations": z, "torques": z}), Some("")),
        (json!({"joints": q}), Some("")),
        (json!({"joints": q, "joint_accelerations": [0, 0, 0]}), Some("/joint_accelerations")),
        (json!({"joints": q, "joint_velocities": {"s0": 1.0}, "torques": z}), Some("/joint_velocities/s1")),
        (json!({"joints": q, "torques": z, "mass_placement": "link_end"}), Some("/mass_placement")),
        (json!({"joints": q, "include": ["jerk"]}), Some("/include/0")),
        (json!({"joints": q, "torques": z, "dynamics_model": "soft"}), Some("/dynamics_model")),
        (json!({"joints": q, "torques": z, "model": "dh"}), None),
        (
            json!({"configurations": [{"joints": q, "torques": z}], "joint_velocities": z}),
            Some("/joint_velocities"),
        ),
        (
            json!({"configurations": [{"joints": q, "torques": z}, {"joints": [0, 0, 0, 3.0, 0, 0, 0], "torques": z}]}),
            Some("/configurations/1/joints/3"),
        ),
        (json!({"configurations": [{"joints": q, "speed": z}]}), Some("/configurations/0/speed")),
        (json!({"configurations": []}), Some("/configurations")),
        (
            json!({"joints": q, "torques": [1e300, 0, 0, 0, 0, 0, 0], "joint_velocities": [1e200, 0, 0, 0, 0, 0, 0]}),
            None,
        ),
    ];
    for (body, pointer) in cases {
        let (status, answer) = app.post("/dynamics", &body).await;
        assert_problem(status, &answer, 422, pointer);
    }
    // Limits can be switched off.
    let (status, body) = app
        .post("/dynamics", &json!({"joints": [0, 0, 0, 3.0, 0, 0, 0], "torques": z, "check_limits": false}))
        .await;
    assert_eq!(status, 200, "{body}");
}

#[tokio::test]
async fn include_alone_returns_only_the_terms() {
    let app = spawn_app().await;
    let s = &arm_reference("left")["samples"][11];
    let (status, body) = app
        .post("/dynamics", &json!({"joints": s["q"], "include": ["gravity_torques", "potential_energy"]}))
        .await;
    assert_eq!(status, 200, "{body}");
    assert!(rel_err(&joints_out(&body["gravity_torques"]), &floats(&s["g"])) < 1e-9);
    assert!(body.get("torques").is_none() && body.get("joint_accelerations").is_none());
    assert!(body.get("effort_limit_exceeded").is_none());
    assert!(body.get("mass_matrix").is_none());
}
