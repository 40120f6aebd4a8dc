//! `POST /trajectory` with `"arm": "both"` through HTTP: both arms timed as one 14-joint path
//! with every profile (they start and arrive together), a JointTrajectory per limb, CSV with both
//! arms' columns, the Cartesian carry with `relative_pose` (the relative pose checked again by FK
//! at every sample), both hands in step, and the bad inputs of both arms.

mod common;

use baxter_kinematics::kinematics::dual::ik::PoseError;
use baxter_kinematics::kinematics::dual::{ArmPair, arms, hand_poses, relative_pose};
use baxter_kinematics::math::{Mat3, Se3, Vec3};
use baxter_kinematics::model::{JointVector, KinematicModel, Robot};
use common::*;
use serde_json::{Value, json};

const QL: [f64; 7] = [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5];
const QR: [f64; 7] = [0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5];
const NAMES: [&str; 7] = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];

fn joints_of(v: &Value) -> JointVector {
    std::array::from_fn(|k| v[NAMES[k]].as_f64().unwrap_or_else(|| panic!("{v}")))
}

fn pair_of(v: &Value) -> ArmPair<JointVector> {
    ArmPair::new(joints_of(&v["left"]), joints_of(&v["right"]))
}

/// Three waypoints that move both arms, the left one farther.
fn waypoints() -> Vec<ArmPair<JointVector>> {
    let a = ArmPair::new(QL, QR);
    let mut b = a;
    b.left[0] += 0.6;
    b.right[3] -= 0.2;
    let mut c = b;
    c.right[0] -= 0.5;
    c.left[2] += 0.3;
    vec![a, b, c]
}

fn close(a: &JointVector, b: &JointVector, tol: f64) -> bool {
    (0..7).all(|k| (a[k] - b[k]).abs() <= tol)
}

/// The first and last sample at which any joint of `side`'s part moves.
fn moving_span(body: &Value, side: &str) -> (usize, usize) {
    let v = body["velocities"].as_array().unwrap();
    let moving: Vec<usize> =
        (0..v.len()).filter(|&i| joints_of(&v[i][side]).iter().any(|x| x.abs() > 1e-9)).collect();
    (*moving.first().unwrap(), *moving.last().unwrap())
}

#[tokio::test]
async fn every_profile_moves_both_arms_as_one_path() {
    let app = spawn_app().await;
    let w = waypoints();
    let wire: Vec<Value> = w.iter().map(|p| json!({"left": p.left, "right": p.right})).collect();
    for profile in ["quintic", "cubic", "trapezoidal", "time_optimal"] {
        let req = json!({"arm": "both", "waypoints": wire, "profile": profile, "dt": 0.01,
                         "include": ["joint_trajectory"]});
        let (status, body) = app.post("/trajectory", &req).await;
        assert_eq!(status, 200, "{profile}: {body}");
        assert_eq!(body["arm"], "both");
        let times = body["times"].as_array().unwrap();
        let n = times.len() - 1;
        let duration = body["duration"].as_f64().unwrap();
        assert!(duration > 0.5, "{profile}: {duration}");
        assert_eq!(times[n].as_f64().unwrap(), duration);
        // Both arms start at the first waypoint and arrive at the last one, together.
        let positions = body["positions"].as_array().unwrap();
        let first = pair_of(&positions[0]);
        let last = pair_of(&positions[n]);
        assert!(close(&first.left, &w[0].left, 1e-9) && close(&first.right, &w[0].right, 1e-9), "{profile}");
        assert!(close(&last.left, &w[2].left, 1e-9) && close(&last.right, &w[2].right, 1e-9), "{profile}");
        let (l0, l1) = moving_span(&body, "left");
        let (r0, r1) = moving_span(&body, "right");
        assert!(l0 == r0 && l0 <= 1, "{profile}: the arms start together ({l0}, {r0})");
        assert!(l1 == r1 && l1 >= n - 1, "{profile}: the arms arrive together ({l1}, {r1} of {n})");
        assert_eq!(body["within_limits"], true, "{profile}");
        let wt = body["waypoint_times"].as_array().unwrap();
        assert_eq!(wt.len(), 3);
        // One JointTrajectory per limb, on the same clock, each with its own joints.
        let jt = &body["joint_trajectory"];
        for (side, q_end) in [("left", w[2].left), ("right", w[2].right)] {
            let names: Vec<&str> =
                jt[side]["joint_names"].as_array().unwrap().iter().map(|v| v.as_str().unwrap()).collect();
            let expected: Vec<String> = NAMES.iter().map(|j| format!("{side}_{j}")).collect();
            assert_eq!(names, expected);
            let points = jt[side]["points"].as_array().unwrap();
            assert_eq!(points.len(), n + 1);
            let end: Vec<f64> =
                points[n]["positions"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
            assert!(close(&std::array::from_fn(|k| end[k]), &q_end, 1e-9), "{profile} {side}");
        }
        assert_eq!(jt["left"]["points"][n]["time_from_start"], jt["right"]["points"][n]["time_from_start"]);
    }
}

#[tokio::test]
async fn csv_has_both_arms_columns_and_one_row_per_sample() {
    let app = spawn_app().await;
    let wire: Vec<Value> = waypoints().iter().map(|p| json!({"left": p.left, "right": p.right})).collect();
    let req = json!({"arm": "both", "waypoints": wire, "dt": 0.05});
    let (_, body) = app.post("/trajectory", &req).await;
    let mut csv_req = req.clone();
    csv_req["format"] = json!("csv");
    let resp = app.client.post(app.url("/trajectory")).json(&csv_req).send().await.unwrap();
    assert_eq!(resp.status().as_u16(), 200);
    assert!(resp.headers()["content-type"].to_str().unwrap().starts_with("text/csv"));
    let text = resp.text().await.unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(header.len(), 1 + 3 * 14);
    assert_eq!(header[1], "left_s0_position");
    assert_eq!(header[3 * 7 + 1], "right_s0_position");
    assert_eq!(lines.len() - 1, body["times"].as_array().unwrap().len());
    // The last row's positions are the JSON answer's.
    let row: Vec<f64> = lines.last().unwrap().split(',').map(|x| x.parse().unwrap()).collect();
    let last = pair_of(body["positions"].as_array().unwrap().last().unwrap());
    for k in 0..7 {
        assert_eq!(row[1 + 3 * k], last.left[k]);
        assert_eq!(row[1 + 3 * (7 + k)], last.right[k]);
    }
}

fn rot_x(a: f64) -> Mat3 {
    Mat3::new(1.0, 0.0, 0.0, 0.0, a.cos(), -a.sin(), 0.0, a.sin(), a.cos())
}

fn pose_json(p: [f64; 3], roll: f64) -> Value {
    json!({"position": {"x": p[0], "y": p[1], "z": p[2]}, "rpy": {"roll": roll, "pitch": 0.0, "yaw": 0.0}})
}

/// Both hands on a box 0.3 m long, the left hand placed, the right one held across it; the
/// start found by the both-arm IK.
async fn box_start(app: &TestApp) -> (Value, Value, Value) {
    let left = pose_json([0.75, 0.15, 0.05], std::f64::consts::FRAC_PI_2);
    let rel = pose_json([0.0, 0.0, 0.3], std::f64::consts::PI);
    let (status, body) = app
        .post(
            "/ik",
            &json!({"arm": "both", "target": {"left": left}, "relative_pose": rel, "random_seed": 1}),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["status"], "solved", "{body}");
    (body["solutions"][0]["joints"].clone(), left, rel)
}

#[tokio::test]
async fn a_carry_of_0_3_m_holds_the_relative_pose_at_every_sample() {
    let app = spawn_app().await;
    let (start, left, rel) = box_start(&app).await;
    let robot = Robot::embedded();
    let kin = arms(&robot, KinematicModel::Urdf);
    let chains = ArmPair::new(kin.left.chain, kin.right.chain);
    let x_left_right = Se3::new(rot_x(std::f64::consts::PI), Vec3::new(0.0, 0.0, 0.3));
    for d in [[0.0, 0.0, 0.3], [-0.3, 0.0, 0.0]] {
        let end = [0.75 + d[0], 0.15 + d[1], 0.05 + d[2]];
        let req = json!({"arm": "both", "path": "cartesian", "start": start, "relative_pose": rel,
                         "waypoints": [pose_json(end, std::f64::consts::FRAC_PI_2)], "dt": 0.01,
                         "max_linear_speed": 0.2});
        let (status, body) = app.post("/trajectory", &req).await;
        assert_eq!(status, 200, "{body}");
        assert_eq!(body["path"], "cartesian");
        assert_eq!(body["fraction"], 1.0, "{body:?}");
        assert!(body.get("stopped_by").is_none());
        let positions = body["positions"].as_array().unwrap();
        assert!(positions.len() > 100);
        let mut worst = (0.0f64, 0.0f64);
        for (i, p) in positions.iter().enumerate() {
            let x = hand_poses(chains, &pair_of(p));
            let e = PoseError::between(&x_left_right, &relative_pose(&x.left, &x.right));
            worst = (worst.0.max(e.position), worst.1.max(e.orientation));
            assert!(e.position <= 1e-4 && e.orientation <= 0.1f64.to_radians(), "{d:?} sample {i}: {e:?}");
        }
        // The carried frame arrives where asked, both arms at rest.
        let x_end = hand_poses(chains, &pair_of(positions.last().unwrap())).left;
        assert!((x_end.translation - Vec3::new(end[0], end[1], end[2])).norm() < 1e-5, "{d:?}");
        let v_end = body["velocities"].as_array().unwrap().last().unwrap().clone();
        let v = pair_of(&v_end);
        assert!(v.left.iter().chain(v.right.iter()).all(|x| x.abs() < 1e-9));
        // The hand's speed stays within the cap (0.2 m/s), measured between samples.
        let times = body["times"].as_array().unwrap();
        for i in 1..positions.len() {
            let a = hand_poses(chains, &pair_of(&positions[i - 1])).left.translation;
            let b = hand_poses(chains, &pair_of(&positions[i])).left.translation;
            let dt = times[i].as_f64().unwrap() - times[i - 1].as_f64().unwrap();
            assert!((b - a).norm() / dt <= 0.2 * 1.02, "{d:?} sample {i}");
        }
        let reported = body["max_relative_error"]["position"].as_f64().unwrap();
        assert!(reported <= 1e-6, "the IK samples hold it to the IK tolerance: {reported}");
        let _ = (&left, worst);
    }
}

#[tokio::test]
async fn without_relative_pose_each_hand_follows_its_own_line_in_step() {
    let app = spawn_app().await;
    let robot = Robot::embedded();
    let kin = arms(&robot, KinematicModel::Urdf);
    let chains = ArmPair::new(kin.left.chain, kin.right.chain);
    let x0 = hand_poses(chains, &ArmPair::new(QL, QR));
    let target = |x: &Se3, dz: f64| {
        let q = nalgebra::UnitQuaternion::from_matrix(&x.rotation);
        json!({"position": {"x": x.translation.x, "y": x.translation.y, "z": x.translation.z + dz},
               "orientation": {"w": q.w, "x": q.i, "y": q.j, "z": q.k}})
    };
    let req = json!({"arm": "both", "path": "cartesian", "start": {"left": QL, "right": QR},
                     "waypoints": [{"left": target(&x0.left, 0.1), "right": target(&x0.right, -0.05)}],
                     "dt": 0.01});
    let (status, body) = app.post("/trajectory", &req).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["fraction"], 1.0, "{body}");
    let positions = body["positions"].as_array().unwrap();
    let n = positions.len() - 1;
    let end = hand_poses(chains, &pair_of(&positions[n]));
    assert!((end.left.translation.z - (x0.left.translation.z + 0.1)).abs() < 1e-5);
    assert!((end.right.translation.z - (x0.right.translation.z - 0.05)).abs() < 1e-5);
    // In step: halfway in time, each hand is halfway along its own line (the same scaling).
    let mid = hand_poses(chains, &pair_of(&positions[n / 2]));
    let fl = (mid.left.translation.z - x0.left.translation.z) / 0.1;
    let fr = (mid.right.translation.z - x0.right.translation.z) / -0.05;
    assert!((fl - fr).abs() < 0.02, "left {fl}, right {fr}");
    assert!(fl > 0.2 && fl < 0.8);
}

#[tokio::test]
async fn bad_both_arm_trajectories_are_422_at_the_field() {
    let app = spawn_app().await;
    let (start, left, rel) = box_start(&app).await;
    let thirteen: Vec<f64> = QL.iter().chain(QR[..6].iter()).copied().collect();
    let fourteen: Vec<f64> = QL.iter().chain(QR.iter()).copied().collect();
    let cases = [
        (json!({"arm": "both", "waypoints": [thirteen, fourteen]}), "/waypoints/0"),
        (json!({"arm": "both", "waypoints": [{"left": QL, "middle": QR}, fourteen]}), "/waypoints/0/middle"),
        (json!({"arm": "both", "waypoints": [{"left": QL}, fourteen]}), "/waypoints/0"),
        (
            json!({"arm": "both", "path": "cartesian", "start": start, "relative_pose": rel,
                   "waypoints": [{"left": left, "right": left}]}),
            "/waypoints/0",
        ),
        (json!({"arm": "left", "waypoints": [QL, QR], "relative_pose": rel}), "/relative_pose"),
        (
            json!({"arm": "both", "path": "cartesian", "start": start, "relative_pose": rel,
                   "waypoints": [left], "max_deviation": 0.1}),
            "/max_deviation",
        ),
        (json!({"arm": "both", "waypoints": [fourteen, fourteen], "relative_pose": rel}), "/relative_pose"),
        (json!({"arm": "both", "waypoints": [fourteen, fourteen], "format": "svg"}), "/format"),
    ];
    for (body, pointer) in cases {
        let (status, answer) = app.post("/trajectory", &body).await;
        assert_problem(status, &answer, 422, Some(pointer));
    }
}

#[tokio::test]
async fn both_arms_bad_acceleration_caps_are_each_reported() {
    let app = spawn_app().await;
    let fourteen: Vec<f64> = QL.iter().chain(QR.iter()).copied().collect();
    let body = json!({"arm": "both", "waypoints": [fourteen, fourteen],
                      "max_acceleration": {"left": 0.0, "right": -1.0}});
    let (status, answer) = app.post("/trajectory", &body).await;
    assert_problem(status, &answer, 422, Some("/max_acceleration/left"));
    let pointers: Vec<&str> =
        answer["errors"].as_array().unwrap().iter().filter_map(|e| e["pointer"].as_str()).collect();
    assert!(pointers.contains(&"/max_acceleration/right"), "the right arm's cap is reported too: {answer}");
}

/// Every bad duration is reported, with the same pointers and words for one arm and for both.
#[tokio::test]
async fn bad_durations_are_each_reported_alike_for_one_arm_and_both() {
    let app = spawn_app().await;
    let fourteen: Vec<f64> = QL.iter().chain(QR.iter()).copied().collect();
    let errors_of = |answer: &Value| -> Vec<(String, String)> {
        let mut e: Vec<(String, String)> = answer["errors"]
            .as_array()
            .unwrap_or_else(|| panic!("{answer}"))
            .iter()
            .map(|e| (e["pointer"].as_str().unwrap().to_string(), e["detail"].as_str().unwrap().to_string()))
            .collect();
        e.sort();
        e
    };
    let durations = json!([-1.0, 0.0, 1.0]);
    let one = json!({"arm": "left", "waypoints": [QL, QL, QL], "durations": durations, "profile": "cubic"});
    let both = json!({"arm": "both", "waypoints": [fourteen, fourteen, fourteen], "durations": durations,
                      "profile": "cubic"});
    let (status, one_answer) = app.post("/trajectory", &one).await;
    assert_problem(status, &one_answer, 422, Some("/durations"));
    let (status, both_answer) = app.post("/trajectory", &both).await;
    assert_problem(status, &both_answer, 422, Some("/durations"));
    let expected: Vec<(String, String)> = vec![
        ("/durations".into(), "2 durations are needed (one per pair of waypoints), found 3".into()),
        ("/durations/0".into(), "a duration must be a positive number of seconds".into()),
        ("/durations/1".into(), "a duration must be a positive number of seconds".into()),
    ];
    assert_eq!(errors_of(&one_answer), expected, "{one_answer}");
    assert_eq!(errors_of(&both_answer), expected, "{both_answer}");
    for (arm, waypoints) in [("left", json!([QL, QL])), ("both", json!([fourteen, fourteen]))] {
        let body = json!({"arm": arm, "waypoints": waypoints, "durations": [1.0], "profile": "time_optimal"});
        let (status, answer) = app.post("/trajectory", &body).await;
        assert_problem(status, &answer, 422, Some("/durations"));
        assert_eq!(
            errors_of(&answer),
            vec![(
                "/durations".to_string(),
                "a time-optimal trajectory takes no durations (it is as fast as the limits allow)"
                    .to_string()
            )],
            "{arm}: {answer}"
        );
    }
}

/// Five waypoints of both arms for the effort tests: the left arm's S1 low enough for its static
/// torque to stay under 50 N·m, the right arm its mirror image (s0, e0, w0, w2 negated).
fn effort_waypoints() -> Vec<Value> {
    let left = [
        [0.0, 0.05, 0.0, 0.75, 0.0, 1.26, 0.0],
        [0.4, 0.3, 0.3, 1.0, -0.5, 1.0, 0.8],
        [0.8, 0.0, 0.5, 1.6, -0.2, 0.4, 1.5],
        [0.5, -0.3, 0.0, 2.0, 0.6, 0.2, 0.5],
        [0.0, 0.2, -0.5, 1.4, 1.0, 0.9, -0.4],
    ];
    let mirror = |q: &[f64; 7]| [-q[0], q[1], -q[2], q[3], -q[4], q[5], -q[6]];
    left.iter().map(|q| json!({"left": q, "right": mirror(q)})).collect()
}

fn per_arm_series(body: &Value, field: &str) -> Vec<ArmPair<JointVector>> {
    body[field].as_array().unwrap_or_else(|| panic!("{field} in {body}")).iter().map(pair_of).collect()
}

#[tokio::test]
async fn both_arm_torques_come_from_each_arms_model_and_effort_limits_hold_them() {
    use baxter_kinematics::dynamics::{DynamicsModel, Payload, rnea};
    let app = spawn_app().await;
    let req = json!({
        "arm": "both", "waypoints": effort_waypoints(), "profile": "time_optimal", "effort_limits": true,
        "max_acceleration": 20, "dt": 0.002, "include": ["torques"],
        "payload": {"right": {"mass": 0.5, "center_of_mass": {"x": 0, "y": 0, "z": 0.05}}}
    });
    let (status, body) = app.post("/trajectory", &req).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["within_limits"], true, "{}", body["effort"]);
    let notes = body["notes"].as_array().unwrap();
    assert!(notes.iter().any(|n| n.as_str().unwrap().contains("S1")), "{notes:?}");
    let limited = &body["limited_by"];
    let stretches = limited["left"].as_array().unwrap().len() + limited["right"].as_array().unwrap().len();
    assert!(stretches > 0, "no effort limit bounds the timing: {limited}");

    // The answer's torques are each arm's RNEA at the answer's samples, the right one with the
    // payload, and every one is within 1 % of its effort limit.
    let robot = Robot::embedded();
    let payload = Payload { mass: 0.5, com_in_hand: Vec3::new(0.0, 0.0, 0.05), inertia_about_com: None };
    let models = ArmPair::new(
        DynamicsModel::new(&robot.left),
        DynamicsModel::new(&robot.right).with_payload(&payload).unwrap(),
    );
    let (q, v, a) = (
        per_arm_series(&body, "positions"),
        per_arm_series(&body, "velocities"),
        per_arm_series(&body, "accelerations"),
    );
    let tau = per_arm_series(&body, "torques");
    assert_eq!(tau.len(), q.len());
    let mut worst = ArmPair::new(0.0f64, 0.0f64);
    for i in 0..q.len() {
        let want = ArmPair::new(
            rnea(&models.left, &q[i].left, &v[i].left, &a[i].left),
            rnea(&models.right, &q[i].right, &v[i].right, &a[i].right),
        );
        assert!(
            close(&tau[i].left, &want.left, 1e-6) && close(&tau[i].right, &want.right, 1e-6),
            "sample {i}"
        );
        for k in 0..7 {
            worst.left = worst.left.max(want.left[k].abs() / robot.left.limits[k].effort);
            worst.right = worst.right.max(want.right[k].abs() / robot.right.limits[k].effort);
        }
    }
    assert!(worst.left.max(worst.right) <= 1.01 && worst.left.max(worst.right) > 0.9, "{worst:?}");
    // Any stretch the report lists above a limit is a rounding of the timing's grid (within 1 %).
    for arm in ["left", "right"] {
        for v in body["effort"][arm]["violations"].as_array().unwrap() {
            assert!(v["peak"].as_f64().unwrap() <= 1.01 * v["limit"].as_f64().unwrap(), "{v}");
        }
    }
    let (pl, pr) = (joints_of(&body["effort"]["left"]["peak"]), joints_of(&body["effort"]["right"]["peak"]));
    assert!(!close(&pl, &pr, 1e-3), "the right hand's payload changes its torques: {pl:?} {pr:?}");
    let limit = joints_of(&body["effort"]["left"]["limit"]);
    assert!(close(&limit, &robot.left.limits.map(|l| l.effort), 0.0), "{limit:?}");

    let (_, free) = app
        .post(
            "/trajectory",
            &json!({"arm": "both", "waypoints": effort_waypoints(), "profile": "time_optimal", "max_acceleration": 20}),
        )
        .await;
    assert!(
        body["duration"].as_f64().unwrap() > free["duration"].as_f64().unwrap(),
        "{} vs {}",
        body["duration"],
        free["duration"]
    );
    assert!(free.get("torques").is_none() && free.get("notes").is_none(), "{free}");
}

#[tokio::test]
async fn bad_both_arm_torque_options_are_422_at_the_field() {
    let app = spawn_app().await;
    let w = effort_waypoints();
    let point = json!({"mass": 0.5, "center_of_mass": {"x": 0, "y": 0, "z": 0.05}});
    let cases = [
        (json!({"arm": "left", "waypoints": [QL, QL], "payload": {"right": point}}), "/payload"),
        (
            json!({"arm": "both", "waypoints": w, "include": ["torques"],
                   "payload": {"right": {"mass": -1, "center_of_mass": {"x": 0, "y": 0, "z": 0}}}}),
            "/payload/right/mass",
        ),
        (
            json!({"arm": "both", "waypoints": w, "include": ["torques"], "payload": {"left": {"mass": 1}}}),
            "/payload/left",
        ),
        (
            json!({"arm": "both", "waypoints": w, "effort_limits": true, "profile": "quintic"}),
            "/effort_limits",
        ),
        (json!({"arm": "both", "waypoints": w, "include": ["torques"], "gravity": [0, 0, 1e9]}), "/gravity"),
    ];
    for (body, pointer) in cases {
        let (status, answer) = app.post("/trajectory", &body).await;
        assert_problem(status, &answer, 422, Some(pointer));
    }
    // A load no arm can hold still: 422 at the first segment, naming a right-arm joint by its
    // full name.
    let heavy = json!({"arm": "both", "waypoints": w, "profile": "time_optimal", "effort_limits": true,
                       "payload": {"right": {"mass": 25, "center_of_mass": {"x": 0, "y": 0, "z": 0.05}}}});
    let (status, answer) = app.post("/trajectory", &heavy).await;
    assert_problem(status, &answer, 422, Some("/waypoints/0"));
    let detail = answer["errors"][0]["detail"].as_str().unwrap();
    assert!(detail.contains("right_") && detail.contains("waypoint 0 to 1"), "{detail}");
}

const TUCKED_L: [f64; 7] = [-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0];
const TUCKED_R: [f64; 7] = [1.0, -2.07, -3.0, 2.55, 0.0, 0.01, 0.0];

/// The pairs POST /collision finds in contact at `joints` (`{"left", "right"}`), sorted.
async fn colliding_pairs(app: &TestApp, joints: &Value) -> Vec<(String, String)> {
    let (status, body) = app.post("/collision", &json!({"joints": joints})).await;
    assert_eq!(status, 200, "{body}");
    let mut out: Vec<(String, String)> = body["colliding"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            let (a, b) = (c["a"].as_str().unwrap().to_string(), c["b"].as_str().unwrap().to_string());
            if a <= b { (a, b) } else { (b, a) }
        })
        .collect();
    out.sort();
    out
}

#[tokio::test]
async fn both_arm_motions_are_checked_for_collisions_of_the_whole_robot() {
    let app = spawn_app().await;
    // A small motion near the untucked pose is free, with every profile.
    let w = waypoints();
    let wire: Vec<Value> = w.iter().map(|p| json!({"left": p.left, "right": p.right})).collect();
    for profile in ["quintic", "time_optimal"] {
        let (status, body) = app
            .post(
                "/trajectory",
                &json!({"arm": "both", "waypoints": wire, "profile": profile, "check_collisions": true}),
            )
            .await;
        assert_eq!(status, 200, "{profile}: {body}");
        assert_eq!(body["collision_free"], true, "{profile}: {body}");
        assert_eq!(body["collisions"], json!([]), "{profile}");
    }
    // Untucked to the SDK's tucked pose: the elbows end inside the head spheres. Every pair in
    // contact at the end has its first contact listed, no later than the end, on segment 0.
    let tuck = json!([{"left": QL, "right": QR}, {"left": TUCKED_L, "right": TUCKED_R}]);
    let (status, body) = app
        .post(
            "/trajectory",
            &json!({"arm": "both", "waypoints": tuck, "profile": "quintic", "check_collisions": true}),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["collision_free"], false, "{body}");
    let duration = body["duration"].as_f64().unwrap();
    let listed: Vec<(String, String, f64)> = body["collisions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            assert_eq!(c["segment"], 0, "{c}");
            let (a, b) = (c["a"].as_str().unwrap().to_string(), c["b"].as_str().unwrap().to_string());
            let (a, b) = if a <= b { (a, b) } else { (b, a) };
            (a, b, c["time"].as_f64().unwrap())
        })
        .collect();
    let at_end = colliding_pairs(&app, &json!({"left": TUCKED_L, "right": TUCKED_R})).await;
    assert!(at_end.len() >= 2, "{at_end:?}");
    for (a, b) in &at_end {
        let hit = listed.iter().find(|(x, y, _)| x == a && y == b);
        assert!(hit.is_some_and(|h| h.2 <= duration + 1e-9), "{a}–{b} not listed: {listed:?}");
    }
    let times: Vec<f64> = listed.iter().map(|l| l.2).collect();
    assert!(times.windows(2).all(|p| p[0] <= p[1]), "by time: {times:?}");
    // Those first contacts are contacts: the pose sampled (every 1 ms) just after each one's
    // time has the pair in contact by POST /collision, and 20 ms before it does not.
    let (status, fine) = app
        .post("/trajectory", &json!({"arm": "both", "waypoints": tuck, "profile": "quintic", "dt": 0.001}))
        .await;
    assert_eq!(status, 200, "{fine}");
    let positions = fine["positions"].as_array().unwrap();
    for (a, b) in &at_end {
        let t = listed.iter().find(|(x, y, _)| x == a && y == b).unwrap().2;
        let after = ((t / 0.001).ceil() as usize).min(positions.len() - 1);
        let now = colliding_pairs(&app, &positions[after]).await;
        assert!(now.contains(&(a.clone(), b.clone())), "{a}–{b} at {t} s: {now:?}");
        let before = colliding_pairs(&app, &positions[after.saturating_sub(20)]).await;
        assert!(!before.contains(&(a.clone(), b.clone())), "{a}–{b} 20 ms before {t} s: {before:?}");
    }
    // with on_collision reject: a 422 at the segment of the first contact
    let (status, answer) = app
        .post(
            "/trajectory",
            &json!({"arm": "both", "waypoints": tuck, "check_collisions": true, "on_collision": "reject"}),
        )
        .await;
    assert_problem(status, &answer, 422, Some("/waypoints/0"));
    // A carry with the hands 0.4 m apart (at box_start's 0.3 m the fingers touch, and the
    // check says so): free as it is, and a ball where the left hand ends its line meets it.
    let (_, _, tight) = box_start(&app).await;
    let touching = json!({"arm": "both", "path": "cartesian", "start": box_start(&app).await.0,
                          "relative_pose": tight, "check_collisions": true,
                          "waypoints": [pose_json([0.75, 0.15, 0.1], std::f64::consts::FRAC_PI_2)]});
    let (status, body) = app.post("/trajectory", &touching).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["collision_free"], false, "{body}");
    assert!(body["collisions"][0]["a"].as_str().unwrap().contains("finger"), "{}", body["collisions"]);
    let left = pose_json([0.75, 0.15, 0.05], std::f64::consts::FRAC_PI_2);
    let rel = pose_json([0.0, 0.0, 0.4], std::f64::consts::PI);
    let (status, ik) = app
        .post(
            "/ik",
            &json!({"arm": "both", "target": {"left": left}, "relative_pose": rel, "random_seed": 1,
                    "avoid_collisions": true, "timeout_ms": 1000}),
        )
        .await;
    assert_eq!(status, 200, "{ik}");
    assert_eq!(ik["status"], "solved", "{ik}");
    let start = ik["solutions"][0]["joints"].clone();
    let end = [0.75, 0.15, 0.35];
    let carry = json!({"arm": "both", "path": "cartesian", "start": start, "relative_pose": rel,
                       "waypoints": [pose_json(end, std::f64::consts::FRAC_PI_2)], "check_collisions": true});
    let (status, free) = app.post("/trajectory", &carry).await;
    assert_eq!(status, 200, "{free}");
    assert_eq!(free["collision_free"], true, "{}", free["collisions"]);
    let mut blocked = carry.clone();
    blocked["obstacles"] = json!([{"name": "ball", "shape": "sphere", "radius": 0.04,
                                   "pose": {"position": {"x": end[0], "y": end[1], "z": end[2]}}}]);
    let (status, hit) = app.post("/trajectory", &blocked).await;
    assert_eq!(status, 200, "{hit}");
    assert_eq!(hit["collision_free"], false, "{hit}");
    let first = &hit["collisions"][0];
    assert!(first["a"] == "ball" || first["b"] == "ball", "{first}");
    // other_arm has no meaning when both arms move
    let (status, answer) = app
        .post(
            "/trajectory",
            &json!({"arm": "both", "waypoints": wire, "check_collisions": true, "other_arm": QR}),
        )
        .await;
    assert_problem(status, &answer, 422, Some("/other_arm"));
}

/// The carry is timed by its hands: a 0.45 m box held by both hands carried 0.3 m up takes at
/// most 1.25 × the slower hand's own line (each hand alone from the same joints along the same
/// 0.3 m, through `/trajectory`), keeps to every joint limit at every sample, and is faster with
/// a higher hand speed cap; `"profile": "time_optimal"` is the default's timing.
#[tokio::test]
async fn a_carry_takes_about_as_long_as_its_slower_hand_alone() {
    let app = spawn_app().await;
    let rel = pose_json([0.0, 0.0, 0.45], std::f64::consts::PI);
    let left = pose_json([0.75, 0.2, 0.05], std::f64::consts::FRAC_PI_2);
    let (status, ik) = app
        .post(
            "/ik",
            &json!({"arm": "both", "avoid_collisions": true, "target": {"left": left}, "relative_pose": rel}),
        )
        .await;
    assert_eq!(status, 200, "{ik}");
    let start = ik["solutions"][0]["joints"].clone();
    let up = pose_json([0.75, 0.2, 0.35], std::f64::consts::FRAC_PI_2);
    let carry = json!({"arm": "both", "path": "cartesian", "start": start, "dt": 0.1, "relative_pose": rel,
                       "waypoints": [up]});
    let (status, body) = app.post("/trajectory", &carry).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["fraction"], 1.0, "{body}");
    assert_eq!(body["profile"], "time_optimal");
    assert_eq!(body["within_limits"], true);
    let duration = body["duration"].as_f64().unwrap();
    // Each hand alone, from the same joints, along its own 0.3 m up.
    let mut alone = Vec::new();
    for side in ["left", "right"] {
        let (_, fk) = app.post("/fk", &json!({"arm": side, "joints": start[side]})).await;
        let pose = &fk["pose"];
        let target = json!({"position": {"x": pose["position"]["x"], "y": pose["position"]["y"],
                                         "z": pose["position"]["z"].as_f64().unwrap() + 0.3},
                            "orientation": pose["orientation"]});
        let req =
            json!({"arm": side, "path": "cartesian", "start": start[side], "dt": 0.1, "waypoints": [target]});
        let (status, line) = app.post("/trajectory", &req).await;
        assert_eq!(status, 200, "{side}: {line}");
        assert_eq!(line["fraction"], 1.0, "{side}: {line}");
        alone.push(line["duration"].as_f64().unwrap());
    }
    let slower = alone[0].max(alone[1]);
    assert!(
        duration <= 1.25 * slower || body["limited_by"].is_object(),
        "the carry takes {duration} s, the hands alone {alone:?}: {:?}",
        body["limited_by"]
    );
    assert!(duration <= 1.25 * slower, "the carry takes {duration} s, the hands alone {alone:?}");
    // The same timing when asked for by name; a faster hand speed cap makes it faster.
    let mut named = carry.clone();
    named["profile"] = json!("time_optimal");
    let (_, same) = app.post("/trajectory", &named).await;
    assert_eq!(same["duration"], body["duration"]);
    let mut fast = carry.clone();
    fast["max_linear_speed"] = json!(1.0);
    let (status, faster) = app.post("/trajectory", &fast).await;
    assert_eq!(status, 200, "{faster}");
    assert!(faster["duration"].as_f64().unwrap() < 0.9 * duration, "{} vs {duration}", faster["duration"]);
    assert_eq!(faster["within_limits"], true);
    // A rest-to-rest profile still times the whole carry by one scaling, and says so.
    let mut quintic = carry.clone();
    quintic["profile"] = json!("quintic");
    let (status, q) = app.post("/trajectory", &quintic).await;
    assert_eq!(status, 200, "{q}");
    assert_eq!(q["profile"], "quintic");
    assert!(q["duration"].as_f64().unwrap() > duration);
    let notes: Vec<&str> = q["notes"].as_array().unwrap().iter().filter_map(|n| n.as_str()).collect();
    assert!(
        notes
            .iter()
            .any(|n| n.contains("one rest-to-rest scaling, paced everywhere by") && n.contains("sample")),
        "{notes:?}"
    );
    // The time-optimal answer has no such note.
    assert!(body["notes"].as_array().is_none_or(|n| n.is_empty()), "{}", body["notes"]);
}
