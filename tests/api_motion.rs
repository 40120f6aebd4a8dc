//! `POST /trajectory` with `"profile": "time_optimal"`, `"path": "cartesian"`, the
//! JointTrajectory output and CSV, through HTTP.

mod common;

use baxter_kinematics::dynamics::{DynamicsModel, rnea};
use baxter_kinematics::kinematics::fk::hand_pose;
use baxter_kinematics::model::Robot;
use common::*;
use serde_json::{Value, json};

const JOINTS: [&str; 7] = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];

fn vec7(v: &Value) -> [f64; 7] {
    std::array::from_fn(|k| v[JOINTS[k]].as_f64().unwrap_or_else(|| panic!("joint {} in {v}", JOINTS[k])))
}

fn series(body: &Value, field: &str) -> Vec<[f64; 7]> {
    body[field].as_array().unwrap_or_else(|| panic!("{field} in {body}")).iter().map(vec7).collect()
}

/// Five waypoints with S1 low enough for the URDF's static S1 torque to stay under 50 N·m.
fn waypoints() -> Value {
    json!([
        [0.0, 0.05, 0.0, 0.75, 0.0, 1.26, 0.0],
        [0.4, 0.3, 0.3, 1.0, -0.5, 1.0, 0.8],
        [0.8, 0.0, 0.5, 1.6, -0.2, 0.4, 1.5],
        [0.5, -0.3, 0.0, 2.0, 0.6, 0.2, 0.5],
        [0.0, 0.2, -0.5, 1.4, 1.0, 0.9, -0.4]
    ])
}

#[tokio::test]
async fn time_optimal_is_faster_than_stopping_and_within_limits() {
    let app = spawn_app().await;
    let (s, quintic) =
        app.post("/trajectory", &json!({"waypoints": waypoints(), "profile": "trapezoidal"})).await;
    assert_eq!(s, 200, "{quintic}");
    let (s, body) = app
        .post("/trajectory", &json!({"waypoints": waypoints(), "profile": "time_optimal", "dt": 0.001}))
        .await;
    assert_eq!(s, 200, "{body}");
    assert_eq!(body["profile"], "time_optimal");
    assert_eq!(body["method"], "phase_plane");
    assert_eq!(body["max_deviation"], 0.1);
    assert_eq!(body["within_limits"], true);
    let duration = body["duration"].as_f64().unwrap();
    // Trapezoids stopping at every waypoint are the time-optimal motion with no blends.
    assert!(duration < quintic["duration"].as_f64().unwrap(), "{duration}");
    let q = series(&body, "positions");
    let v = series(&body, "velocities");
    let a = series(&body, "accelerations");
    let vmax = vec7(&body["velocity_limits"]);
    let amax = vec7(&body["acceleration_limits"]);
    let mut top_v = 0.0f64;
    for i in 0..q.len() {
        for k in 0..7 {
            assert!(v[i][k].abs() <= vmax[k] * (1.0 + 1e-3), "sample {i} joint {k}");
            assert!(a[i][k].abs() <= amax[k] * 1.01, "sample {i} joint {k}");
            top_v = top_v.max(v[i][k].abs() / vmax[k]).max(a[i][k].abs() / amax[k]);
        }
    }
    assert!(top_v > 0.99, "time-optimal: some velocity or acceleration limit is reached ({top_v})");
    // Exact ends; waypoint times at closest approach, within max_deviation.
    let w: Vec<[f64; 7]> = waypoints().as_array().unwrap().iter().map(joints7).collect();
    assert_eq!(q[0], w[0]);
    assert_eq!(*q.last().unwrap(), w[4]);
    let times = floats(&body["times"]);
    let wt = floats(&body["waypoint_times"]);
    assert_eq!(wt.len(), 5);
    for (i, t) in wt.iter().enumerate() {
        let j = times.iter().position(|x| x >= t).unwrap_or(times.len() - 1);
        let d: f64 = (0..7).map(|k| (q[j][k] - w[i][k]).powi(2)).sum::<f64>().sqrt();
        assert!(d <= 0.1 + 1e-2, "waypoint {i}: {d}");
    }
    let segs = floats(&body["segment_durations"]);
    assert!((segs.iter().sum::<f64>() - duration).abs() < 1e-9);
    // The peaks are the sampled ones.
    let pv = vec7(&body["peak_velocity"]);
    for k in 0..7 {
        let m = v.iter().map(|x| x[k].abs()).fold(0.0, f64::max);
        assert_eq!(pv[k], m);
    }
}

#[tokio::test]
async fn zero_deviation_stops_at_every_waypoint() {
    let app = spawn_app().await;
    let (s, body) = app
        .post(
            "/trajectory",
            &json!({"waypoints": waypoints(), "profile": "time_optimal", "max_deviation": 0, "dt": 0.002}),
        )
        .await;
    assert_eq!(s, 200, "{body}");
    let (_, trap) =
        app.post("/trajectory", &json!({"waypoints": waypoints(), "profile": "trapezoidal"})).await;
    let (d, e) = (body["duration"].as_f64().unwrap(), trap["duration"].as_f64().unwrap());
    assert!((d / e - 1.0).abs() < 1e-3, "{d} vs the trapezoids' {e}");
}

#[tokio::test]
async fn effort_limits_hold_and_say_where_s1_binds() {
    let app = spawn_app().await;
    let req = json!({
        "waypoints": waypoints(), "profile": "time_optimal", "effort_limits": true, "max_acceleration": 20,
        "payload": {"mass": 0.5, "center_of_mass": {"x": 0, "y": 0, "z": 0.05}}, "dt": 0.001,
        "include": ["torques"]
    });
    let (s, body) = app.post("/trajectory", &req).await;
    assert_eq!(s, 200, "{body}");
    assert_eq!(body["method"], "reachability");
    assert_eq!(body["within_limits"], true, "{}", body["effort"]);
    let notes = body["notes"].as_array().unwrap();
    assert!(notes.iter().any(|n| n.as_str().unwrap().contains("S1")), "{notes:?}");
    assert!(!body["limited_by"].as_array().unwrap().is_empty());
    // Torques recomputed here from the answer's samples (our RNEA with the payload) are within 1 %.
    let robot = Robot::embedded();
    let payload = baxter_kinematics::dynamics::Payload {
        mass: 0.5,
        com_in_hand: baxter_kinematics::math::Vec3::new(0.0, 0.0, 0.05),
        inertia_about_com: None,
    };
    let model = DynamicsModel::new(&robot.left).with_payload(&payload).unwrap();
    let (q, v, a) = (series(&body, "positions"), series(&body, "velocities"), series(&body, "accelerations"));
    let mut worst = 0.0f64;
    for i in 0..q.len() {
        let tau = rnea(&model, &q[i], &v[i], &a[i]);
        for k in 0..7 {
            worst = worst.max(tau[k].abs() / robot.left.limits[k].effort);
        }
    }
    assert!(worst <= 1.01 && worst > 0.9, "largest torque at {worst} of its limit");
    let (_, free) = app
        .post(
            "/trajectory",
            &json!({"waypoints": waypoints(), "profile": "time_optimal", "max_acceleration": 20}),
        )
        .await;
    assert!(body["duration"].as_f64().unwrap() > free["duration"].as_f64().unwrap());
}

#[tokio::test]
async fn static_gravity_over_a_limit_is_a_422_naming_the_segment() {
    let app = spawn_app().await;
    // The arm held out horizontally on the second segment: the URDF's S1 torque exceeds 50 N·m.
    let req = json!({
        "waypoints": [[0, 0.6, 0, 1.5, 0, 0, 0], [0, 0.5, 0, 1.2, 0, 0, 0], [0, -0.2, 0, 0, 0, 0, 0]],
        "profile": "time_optimal", "effort_limits": true, "max_deviation": 0
    });
    let (s, body) = app.post("/trajectory", &req).await;
    assert_problem(s, &body, 422, Some("/waypoints/1"));
    let detail = body["errors"][0]["detail"].as_str().unwrap();
    assert!(detail.contains("s1") && detail.contains("waypoint 1 to 2") && detail.contains("S1"), "{detail}");
}

#[tokio::test]
async fn bad_time_optimal_input_is_refused() {
    let app = spawn_app().await;
    for (patch, pointer) in [
        (json!({"max_deviation": -0.1}), "/max_deviation"),
        (json!({"max_acceleration": 0}), "/max_acceleration"),
        (json!({"velocity_scale": 0}), "/velocity_scale"),
        (json!({"waypoints": [[0, 0, 0, 1, 0, 0, 0]]}), "/waypoints"),
        (json!({"durations": [1, 1, 1, 1]}), "/durations"),
    ] {
        let mut req = json!({"waypoints": waypoints(), "profile": "time_optimal"});
        for (k, v) in patch.as_object().unwrap() {
            req[k] = v.clone();
        }
        let (s, body) = app.post("/trajectory", &req).await;
        assert_problem(s, &body, 422, Some(pointer));
    }
}

fn start() -> Value {
    json!([0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0])
}

#[tokio::test]
async fn cartesian_line_is_straight_and_within_the_speed_cap() {
    let app = spawn_app().await;
    let robot = Robot::embedded();
    let q0 = joints7(&start());
    let x0 = hand_pose(&robot.left.urdf_chain, &q0);
    let p = x0.translation;
    let quat = x0.quaternion_xyzw();
    let target = json!({"position": {"x": p.x - 0.1, "y": p.y + 0.1, "z": p.z - 0.15},
                        "orientation": {"x": quat[0], "y": quat[1], "z": quat[2], "w": quat[3]}});
    let req = json!({"path": "cartesian", "start": start(), "waypoints": [target], "max_linear_speed": 0.2,
                     "dt": 0.001, "include": ["cartesian"]});
    let (s, body) = app.post("/trajectory", &req).await;
    assert_eq!(s, 200, "{body}");
    assert_eq!(body["path"], "cartesian");
    assert_eq!(body["fraction"], 1.0);
    assert!(body.get("stopped_by").is_none());
    let line = baxter_kinematics::math::Vec3::new(-0.1, 0.1, -0.15);
    let mut top = 0.0f64;
    let mut prev: Option<baxter_kinematics::math::Vec3> = None;
    for (i, q) in series(&body, "positions").iter().enumerate() {
        let x = hand_pose(&robot.left.urdf_chain, q).translation;
        let d = x - p;
        let along = d.dot(&line) / line.norm_squared();
        let off = (d - line * along.clamp(0.0, 1.0)).norm();
        assert!(off < 1e-4, "sample {i} is {off} m off the line");
        if let Some(pr) = prev {
            top = top.max((x - pr).norm() / 0.001);
        }
        prev = Some(x);
    }
    assert!(top <= 0.2 * 1.001 && top > 0.19, "speed {top}");
    // The reported hand path is the same FK.
    assert_eq!(body["hand_path"].as_array().unwrap().len(), body["times"].as_array().unwrap().len());
}

#[tokio::test]
async fn an_unreachable_cartesian_waypoint_is_a_200_with_the_reason() {
    let app = spawn_app().await;
    let target =
        json!({"position": {"x": 2.0, "y": 0.8, "z": 0.1}, "rpy": {"roll": 3.1, "pitch": 0, "yaw": 0}});
    let (s, body) =
        app.post("/trajectory", &json!({"path": "cartesian", "start": start(), "waypoints": [target]})).await;
    assert_eq!(s, 200, "{body}");
    let fraction = body["fraction"].as_f64().unwrap();
    assert!(fraction > 0.0 && fraction < 1.0, "{fraction}");
    let stop = &body["stopped_by"];
    assert_eq!(stop["pointer"], "/waypoints/0");
    let reason = stop["reason"].as_str().unwrap();
    assert!(["joint_limit", "singularity", "unreachable", "jump"].contains(&reason), "{reason}");
    assert!(stop["pose"]["position"]["x"].as_f64().is_some());
    let v = series(&body, "velocities");
    assert!(v.last().unwrap().iter().all(|x| *x == 0.0));
}

#[tokio::test]
async fn joint_trajectory_and_csv_for_every_profile() {
    let app = spawn_app().await;
    let robot = Robot::embedded();
    for profile in ["quintic", "time_optimal"] {
        let req = json!({"waypoints": waypoints(), "profile": profile, "dt": 0.05, "include": ["joint_trajectory"]});
        let (s, body) = app.post("/trajectory", &req).await;
        assert_eq!(s, 200, "{body}");
        let jt = &body["joint_trajectory"];
        let names: Vec<&str> =
            jt["joint_names"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
        assert_eq!(names, robot.left.joint_names.iter().map(String::as_str).collect::<Vec<_>>());
        let points = jt["points"].as_array().unwrap();
        let times = floats(&body["times"]);
        assert_eq!(points.len(), times.len());
        let q = series(&body, "positions");
        for (i, p) in points.iter().enumerate() {
            let t = p["time_from_start"]["secs"].as_f64().unwrap()
                + p["time_from_start"]["nsecs"].as_f64().unwrap() * 1e-9;
            assert!((t - times[i]).abs() < 1e-9);
            assert_eq!(floats(&p["positions"]), q[i].to_vec());
        }
        // CSV by the field, and by Accept.
        let csv_req = json!({"waypoints": waypoints(), "profile": profile, "dt": 0.05, "format": "csv"});
        let res = app.client.post(app.url("/trajectory")).json(&csv_req).send().await.unwrap();
        assert_eq!(res.status().as_u16(), 200);
        assert!(res.headers()["content-type"].to_str().unwrap().starts_with("text/csv"));
        let text = res.text().await.unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert!(lines[0].starts_with("time,s0_position,s0_velocity,s0_acceleration,s1_position"));
        assert_eq!(lines.len(), times.len() + 1);
        let row: Vec<f64> = lines[1].split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(row.len(), 22);
        assert_eq!(row[1], q[0][0]);
        let mut no_format = csv_req.clone();
        no_format.as_object_mut().unwrap().remove("format");
        let res = app
            .client
            .post(app.url("/trajectory"))
            .header("accept", "text/csv")
            .json(&no_format)
            .send()
            .await
            .unwrap();
        assert_eq!(res.status().as_u16(), 200);
        assert_eq!(res.text().await.unwrap(), text);
    }
}
