//! `POST /calibrate` over HTTP: synthetic measurements of perturbed arms (seeded here), the
//! calibrated model's accuracy on positions the fit did not see (through `/fk` with the answer's
//! `model_patch`), identifiability, outliers, refusals, and the patch on `/jacobian` and `/ik`.

mod common;

use baxter_kinematics::calibration::synthetic::{Source, measure, perturbed};
use baxter_kinematics::calibration::{Geometry, Measurement};
use baxter_kinematics::math::{Se3, Vec3};
use baxter_kinematics::model::{JointVector, KinematicModel, Robot, Side};
use common::*;
use serde_json::{Value, json};

struct Synthetic {
    truth: Geometry,
    point: Vec3,
    train: Vec<Measurement>,
    /// Unseen poses and their true (noise-free) positions.
    test: Vec<(JointVector, Vec3)>,
}

/// An arm perturbed by up to 2 mrad (and, with `lengths`, 1 mm), measured at `n` poses with
/// 0.1 mm of noise on each coordinate.
fn synthetic(seed: u64, lengths: bool, n: usize) -> Synthetic {
    let robot = Robot::embedded();
    let arm = robot.arm(Side::Left);
    let mut src = Source::new(seed);
    let nominal = Geometry::of_arm(arm, KinematicModel::Urdf);
    let truth = perturbed(&nominal, &mut src, 2e-3, 1e-3, lengths);
    let point = Vec3::new(0.012, -0.018, 0.065);
    let poses: Vec<JointVector> = (0..n + 100).map(|_| src.pose(&arm.limits, 0.8)).collect();
    let train = measure(&truth, &point, &Se3::identity(), &poses[..n], 1e-4, &mut src);
    let exact = measure(&truth, &point, &Se3::identity(), &poses[n..], 0.0, &mut src);
    Synthetic { truth, point, train, test: exact.iter().map(|m| (m.q, m.p_frame_point)).collect() }
}

fn measurements(data: &[Measurement]) -> Value {
    Value::Array(
        data.iter()
            .map(|m| {
                let p = m.p_frame_point;
                json!({"joints": m.q, "position": {"x": p.x, "y": p.y, "z": p.z}})
            })
            .collect(),
    )
}

fn tool(point: &Value) -> Value {
    json!({"position": point, "rpy": {"roll": 0, "pitch": 0, "yaw": 0}})
}

fn vec3(v: &Value) -> Vec3 {
    Vec3::new(v["x"].as_f64().unwrap(), v["y"].as_f64().unwrap(), v["z"].as_f64().unwrap())
}

/// Positions of the point through `/fk` (with the calibration when given) at `poses`.
async fn fk_points(
    app: &TestApp,
    poses: &[JointVector],
    point: &Value,
    calibration: Option<&Value>,
) -> Vec<Vec3> {
    let mut body = json!({"arm": "left", "configurations": poses, "tool": tool(point)});
    if let Some(c) = calibration {
        body["calibration"] = c.clone();
    }
    let (status, r) = app.post("/fk", &body).await;
    assert_eq!(status, 200, "{r}");
    r["results"].as_array().unwrap().iter().map(|x| vec3(&x["pose"]["position"])).collect()
}

fn rms(a: &[Vec3], b: &[Vec3]) -> f64 {
    (a.iter().zip(b).map(|(x, y)| (x - y).norm_squared()).sum::<f64>() / a.len() as f64).sqrt()
}

async fn held_out_rms(app: &TestApp, s: &Synthetic, answer: &Value, calibrated: bool) -> f64 {
    let poses: Vec<JointVector> = s.test.iter().map(|t| t.0).collect();
    let truth: Vec<Vec3> = s.test.iter().map(|t| t.1).collect();
    let point = if calibrated {
        answer["point"].clone()
    } else {
        json!({"x": s.point.x, "y": s.point.y, "z": s.point.z})
    };
    let patch = calibrated.then(|| &answer["model_patch"]);
    rms(&fk_points(app, &poses, &point, patch).await, &truth)
}

#[tokio::test]
async fn offsets_and_an_estimated_point_predict_unseen_positions_within_80_micrometres() {
    let app = spawn_app().await;
    let s = synthetic(21, false, 60);
    let (status, a) =
        app.post("/calibrate", &json!({"arm": "left", "measurements": measurements(&s.train)})).await;
    assert_eq!(status, 200, "{a}");
    let before = held_out_rms(&app, &s, &a, false).await;
    let after = held_out_rms(&app, &s, &a, true).await;
    eprintln!("offsets + point: held out {:.4} mm before, {:.4} mm after", before * 1e3, after * 1e3);
    assert!(before > 1e-3, "the nominal arm is off by millimetres: {before}");
    assert!(after < 0.08e-3, "{after}");
    // w2's offset is unidentifiable with an estimated point, and says why.
    let w2 = a["parameters"].as_array().unwrap().iter().find(|p| p["name"] == "w2_offset").unwrap();
    assert_eq!(w2["identified"], false);
    assert!(w2["standard_error"].is_null());
    let why =
        a["unidentifiable"].as_array().unwrap().iter().find(|u| u["parameters"][0] == "w2_offset").unwrap();
    assert!(
        why["reason"].as_str().unwrap().contains("w2's offset and the estimated point turn into one another"),
        "{why}"
    );
    // The other offsets are identified with standard errors, and near the truth.
    for (k, name) in ["s1", "e0", "e1", "w0", "w1"].iter().enumerate() {
        let p = a["parameters"]
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["name"] == format!("{name}_offset"))
            .unwrap();
        assert_eq!(p["identified"], true);
        let se = p["standard_error"].as_f64().unwrap();
        assert!(se > 0.0 && se < 1e-3);
        let err = p["value"].as_f64().unwrap() - s.truth.joint_offsets[k + 1];
        assert!(err.abs() < 6.0 * se, "{name}: {err} vs {se}");
    }
    assert!(a["residual_rms"]["after"].as_f64().unwrap() < a["residual_rms"]["before"].as_f64().unwrap());
    assert!(a["condition_number"].as_f64().unwrap() >= 1.0);
    assert_eq!(a["residuals"].as_array().unwrap().len(), 60);
    // FK with the patch and the estimated point reproduces the fit's predictions.
    let poses: Vec<JointVector> = s.train.iter().map(|m| m.q).collect();
    let fk = fk_points(&app, &poses, &a["point"], Some(&a["model_patch"])).await;
    for (i, m) in s.train.iter().enumerate() {
        let r = &a["residuals"][i]["after"];
        let predicted = m.p_frame_point
            - Vec3::new(r[0].as_f64().unwrap(), r[1].as_f64().unwrap(), r[2].as_f64().unwrap());
        assert!((fk[i] - predicted).norm() < 1e-9, "{i}");
    }
}

#[tokio::test]
async fn every_length_and_angle_predicts_unseen_positions_within_100_micrometres_and_the_urdf_loads() {
    let app = spawn_app().await;
    let s = synthetic(22, true, 150);
    let body = json!({"arm": "left", "parameters": ["kinematic"], "measurements": measurements(&s.train)});
    let t = std::time::Instant::now();
    let (status, a) = app.post("/calibrate", &body).await;
    let ms = t.elapsed().as_secs_f64() * 1e3;
    assert_eq!(status, 200, "{a}");
    let before = held_out_rms(&app, &s, &a, false).await;
    let after = held_out_rms(&app, &s, &a, true).await;
    eprintln!(
        "kinematic: held out {:.4} mm before, {:.4} mm after ({ms:.1} ms, debug build)",
        before * 1e3,
        after * 1e3
    );
    assert!(before > 1e-3, "{before}");
    assert!(after < 0.1e-3, "{after}");
    let estimated = a["parameters"].as_array().unwrap().iter().filter(|p| p["estimated"] == true).count();
    assert_eq!(estimated, 31);
    assert_eq!(a["converged"], true);
    // The URDF text loads through the project's loader and places the hand as the patch does.
    let loaded =
        baxter_kinematics::model::urdf::robot_from_urdf_str(a["urdf"].as_str().unwrap(), "calibrated")
            .unwrap();
    let poses: Vec<JointVector> = s.test.iter().take(10).map(|t| t.0).collect();
    let zero = json!({"x": 0, "y": 0, "z": 0});
    let fk = fk_points(&app, &poses, &zero, Some(&a["model_patch"])).await;
    for (q, p) in poses.iter().zip(&fk) {
        let x = baxter_kinematics::kinematics::fk::hand_pose(loaded.left.chain(KinematicModel::Urdf), q);
        assert!((x.translation - p).norm() < 1e-9);
    }
    // And the DH table too.
    let dh = &a["dh"];
    let origin = |o: &Value| {
        let f = |k: &str| -> [f64; 3] { std::array::from_fn(|i| o[k][i].as_f64().unwrap()) };
        Se3::from_xyz_rpy(f("xyz"), f("rpy"))
    };
    for (q, p) in poses.iter().zip(&fk) {
        let mut x = origin(&dh["shoulder"]);
        for (k, r) in dh["rows"].as_array().unwrap().iter().enumerate() {
            let row = baxter_kinematics::model::dh::DhRow {
                theta_offset: r["theta_offset"].as_f64().unwrap() + q[k],
                d: r["d"].as_f64().unwrap(),
                a: r["a"].as_f64().unwrap(),
                alpha: r["alpha"].as_f64().unwrap(),
            };
            x = x * baxter_kinematics::model::dh::dh_transform_at_zero(&row);
        }
        x = x * origin(&dh["hand"]);
        assert!((x.translation - p).norm() < 1e-9);
    }
}

#[tokio::test]
async fn huber_flags_ten_percent_of_outliers_five_millimetres_off_and_keeps_the_fit() {
    let app = spawn_app().await;
    let mut s = synthetic(23, false, 100);
    let mut src = Source::new(7);
    let bad: Vec<usize> = (0..100).filter(|i| i % 10 == 6).collect();
    for &i in &bad {
        s.train[i].p_frame_point += Vec3::new(src.normal(), src.normal(), src.normal()).normalize() * 5e-3;
    }
    let body = json!({"measurements": measurements(&s.train), "loss": "huber", "holdout": 0.2});
    let (status, a) = app.post("/calibrate", &body).await;
    assert_eq!(status, 200, "{a}");
    let flagged: Vec<usize> =
        a["outliers"].as_array().unwrap().iter().map(|v| v.as_u64().unwrap() as usize).collect();
    let held: Vec<bool> = a["residuals"].as_array().unwrap().iter().map(|r| r["held_out"] == true).collect();
    let expected: Vec<usize> = bad.iter().copied().filter(|&i| !held[i]).collect();
    assert_eq!(flagged, expected);
    assert_eq!(a["holdout"]["count"], 20);
    let after = held_out_rms(&app, &s, &a, true).await;
    eprintln!("huber: held out {:.4} mm", after * 1e3);
    assert!(after < 0.08e-3, "{after}");
    assert!(a["loss_scale"].as_f64().unwrap() > 0.0);
    // The same data by least squares fit worse.
    let (_, ls) =
        app.post("/calibrate", &json!({"measurements": measurements(&s.train), "holdout": 0.2})).await;
    assert!(held_out_rms(&app, &s, &ls, true).await > after);
}

#[tokio::test]
async fn too_few_measurements_and_bad_numbers_are_refused_at_their_pointers() {
    let app = spawn_app().await;
    let s = synthetic(24, false, 5);
    // Three measurements for ten unknowns (seven offsets and the point; nine identifiable).
    let (status, a) = app.post("/calibrate", &json!({"measurements": measurements(&s.train[..3])})).await;
    assert_problem(status, &a, 422, Some("/measurements"));
    let detail = a["errors"][0]["detail"].as_str().unwrap();
    assert!(detail.contains("at least 4") && detail.contains("1 more"), "{detail}");
    let mut m = measurements(&s.train);
    m[1]["joints"][3] = json!(3.5);
    m[2]["position"]["x"] = json!(4000.0);
    m[4]["joints"] = json!([0, 0, 0]);
    let (status, a) = app.post("/calibrate", &json!({"measurements": m})).await;
    assert_problem(status, &a, 422, Some("/measurements/1/joints/3"));
    assert_problem(status, &a, 422, Some("/measurements/2/position"));
    assert_problem(status, &a, 422, Some("/measurements/4/joints"));
    let good = measurements(&s.train);
    for (field, value) in [
        ("/point", json!({"x": 1e6, "y": 0, "z": 0})),
        ("/holdout", json!(0.9)),
        ("/suggest", json!(1000)),
        ("/max_iterations", json!(0)),
        ("/loss_scale", json!(0.001)),
        ("/frame", json!("world")),
        ("/arm", json!("both")),
        ("/parameters/0", json!(["everything"])),
    ] {
        let mut body = json!({"measurements": good});
        body[field[1..].split('/').next().unwrap()] = value;
        let (status, a) = app.post("/calibrate", &body).await;
        assert_problem(status, &a, 422, Some(field));
    }
    // A set of one pose again and again identifies nothing.
    let same: Vec<Measurement> = (0..12).map(|_| s.train[0]).collect();
    let (status, a) = app.post("/calibrate", &json!({"measurements": measurements(&same)})).await;
    assert_problem(status, &a, 422, Some("/measurements"));
    assert!(a["errors"][0]["detail"].as_str().unwrap().contains("identify none"), "{a}");
    // The measurement cap.
    let many = Value::Array(vec![good[0].clone(); 5001]);
    let (status, a) = app.post("/calibrate", &json!({"measurements": many})).await;
    assert_problem(status, &a, 422, Some("/measurements"));
}

#[tokio::test]
async fn a_tracker_frame_is_estimated_with_the_arm() {
    let app = spawn_app().await;
    let robot = Robot::embedded();
    let arm = robot.arm(Side::Right);
    let mut src = Source::new(25);
    let truth = perturbed(&Geometry::of_arm(arm, KinematicModel::Urdf), &mut src, 2e-3, 1e-3, false);
    let x_tracker_base = Se3::from_xyz_rpy([2.0, 0.5, -0.4], [0.1, -0.3, 2.8]);
    let point = Vec3::new(0.0, 0.01, 0.04);
    let poses: Vec<JointVector> = (0..60).map(|_| src.pose(&arm.limits, 0.8)).collect();
    let data = measure(&truth, &point, &x_tracker_base, &poses, 1e-4, &mut src);
    let body = json!({"arm": "right", "frame": "tracker", "point": {"x": 0.0, "y": 0.01, "z": 0.04},
                      "measurements": measurements(&data)});
    let (status, a) = app.post("/calibrate", &body).await;
    assert_eq!(status, 200, "{a}");
    assert!(a["residual_rms"]["after"].as_f64().unwrap() < 0.25e-3, "{}", a["residual_rms"]);
    let p: Vec<f64> = (0..3).map(|i| a["tracker"]["xyz"][i].as_f64().unwrap()).collect();
    let want = x_tracker_base.inverse().translation;
    assert!((Vec3::new(p[0], p[1], p[2]) - want).norm() < 3e-3, "{p:?} vs {want:?}");
}

#[tokio::test]
async fn the_patch_drives_jacobian_and_ik_and_other_endpoints_refuse_it_where_not_taken() {
    let app = spawn_app().await;
    let s = synthetic(26, true, 80);
    let body = json!({"parameters": ["kinematic", "base"], "point": {"x": s.point.x, "y": s.point.y, "z": s.point.z},
                      "measurements": measurements(&s.train), "suggest": 4});
    let (status, a) = app.post("/calibrate", &body).await;
    assert_eq!(status, 200, "{a}");
    let patch = &a["model_patch"];
    // The Jacobian of the calibrated chain.
    let q = s.test[0].0;
    let (status, j) = app.post("/jacobian", &json!({"joints": q, "calibration": patch})).await;
    assert_eq!(status, 200, "{j}");
    let g: baxter_kinematics::api::calibrate::ModelPatch = serde_json::from_value(patch.clone()).unwrap();
    let geometry = g.geometry("", baxter_kinematics::api::wire::ArmName::Left).unwrap();
    let (_, want) =
        baxter_kinematics::kinematics::jacobian::ee_pose_and_jacobian(&geometry.chain(), &q, None);
    for r in 0..6 {
        for c in 0..7 {
            assert!((j["jacobian"][r][c].as_f64().unwrap() - want[(r, c)]).abs() < 1e-12);
        }
    }
    // IK on the calibrated arm reaches a pose FK of the calibrated arm gave.
    let (_, fk) = app.post("/fk", &json!({"joints": q, "calibration": patch})).await;
    let target = json!({"position": fk["pose"]["position"], "orientation": fk["pose"]["orientation"]});
    let (status, ik) = app.post("/ik", &json!({"target": target, "calibration": patch})).await;
    assert_eq!(status, 200, "{ik}");
    let sol = &ik["solutions"][0]["joints"];
    let qs: Vec<f64> =
        ["s0", "s1", "e0", "e1", "w0", "w1", "w2"].iter().map(|k| sol[k].as_f64().unwrap()).collect();
    let (_, back) = app.post("/fk", &json!({"joints": qs, "calibration": patch})).await;
    assert!((vec3(&back["pose"]["position"]) - vec3(&fk["pose"]["position"])).norm() < 1e-6);
    // Without the patch the same joints put the hand elsewhere.
    let (_, plain) = app.post("/fk", &json!({"joints": q})).await;
    assert!((vec3(&plain["pose"]["position"]) - vec3(&fk["pose"]["position"])).norm() > 1e-4);
    // /velocity and /dynamics take it too; /collision does not; the other arm's request is refused.
    let (status, v) = app
        .post(
            "/velocity",
            &json!({"joints": q, "joint_velocities": [0.1, 0, 0, 0, 0, 0, 0], "calibration": patch}),
        )
        .await;
    assert_eq!(status, 200, "{v}");
    let (status, d) = app.post("/dynamics", &json!({"joints": q, "joint_velocities": [0, 0, 0, 0, 0, 0, 0], "joint_accelerations": [0, 0, 0, 0, 0, 0, 0], "calibration": patch})).await;
    assert_eq!(status, 200, "{d}");
    let (status, e) = app.post("/collision", &json!({"joints": {"left": q}, "calibration": patch})).await;
    assert_problem(status, &e, 422, Some("/calibration"));
    let (status, e) = app.post("/fk", &json!({"arm": "right", "joints": q, "calibration": patch})).await;
    assert_problem(status, &e, 422, Some("/calibration/arm"));
    let (status, e) = app.post("/fk", &json!({"joints": q, "calibration": patch, "model": "dh"})).await;
    assert_problem(status, &e, 422, Some("/model"));
    // Suggested poses: as many as asked, within limits.
    let robot = Robot::embedded();
    let sug = a["suggestions"].as_array().unwrap();
    assert_eq!(sug.len(), 4);
    for p in sug {
        for (k, name) in ["s0", "s1", "e0", "e1", "w0", "w1", "w2"].iter().enumerate() {
            let v = p["joints"][name].as_f64().unwrap();
            let l = robot.left.limits[k];
            assert!(v >= l.lower && v <= l.upper);
        }
        assert!(p["gain"].as_f64().unwrap() > 0.0);
    }
}
