//! `check_collisions` on `POST /trajectory` and `POST /simulate`, `on_collision: reject`, the
//! Cartesian path's `stopped_by: collision` and `jerk_limit`, through HTTP.

mod common;

use baxter_kinematics::kinematics::fk::hand_pose;
use baxter_kinematics::model::Robot;
use common::*;
use serde_json::{Value, json};

const JOINTS: [&str; 7] = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];

fn vec7(v: &Value) -> [f64; 7] {
    std::array::from_fn(|k| v[JOINTS[k]].as_f64().unwrap_or_else(|| panic!("joint {} in {v}", JOINTS[k])))
}

/// Out to the side, then in front of the body, then with the forearm and hand in the torso
/// (`[-0.8, 0.6, 0, 2.2, 0, 0.5, 0]` has the torso against the lower forearm, wrist and hand).
fn into_the_torso() -> Value {
    json!([
        [0.5, -0.3, 0.0, 1.0, 0.0, 0.5, 0.0],
        [0.0, 0.0, 0.0, 1.2, 0.0, 0.5, 0.0],
        [-0.8, 0.6, 0.0, 2.2, 0.0, 0.5, 0.0]
    ])
}

fn free_path() -> Value {
    json!([
        [0.5, -0.3, 0.0, 1.0, 0.0, 0.5, 0.0],
        [0.0, 0.0, 0.0, 1.2, 0.0, 0.5, 0.0],
        [0.6, -0.2, 0.3, 1.4, 0.0, 0.6, 0.0]
    ])
}

#[tokio::test]
async fn a_path_through_the_torso_reports_the_pair_and_a_time() {
    let app = spawn_app().await;
    // (The rest-to-rest profiles are checked the same way: see the reject test.)
    for profile in ["time_optimal"] {
        let (s, body) = app
            .post(
                "/trajectory",
                &json!({"waypoints": into_the_torso(), "profile": profile, "check_collisions": true, "dt": 0.01}),
            )
            .await;
        assert_eq!(s, 200, "{body}");
        assert_eq!(body["collision_free"], false, "{profile}: {body}");
        let collisions = body["collisions"].as_array().unwrap_or_else(|| panic!("{body}"));
        let torso: Vec<&Value> =
            collisions.iter().filter(|c| c["a"] == "torso" || c["b"] == "torso").collect();
        assert!(!torso.is_empty(), "{profile}: {collisions:?}");
        // Each pair once, by time; the first contact on the second segment (into the torso),
        // after the arm has left the second waypoint.
        let times: Vec<f64> = collisions.iter().map(|c| c["time"].as_f64().unwrap()).collect();
        assert!(times.windows(2).all(|w| w[0] <= w[1]), "{times:?}");
        let mut pairs: Vec<(String, String)> =
            collisions.iter().map(|c| (c["a"].to_string(), c["b"].to_string())).collect();
        pairs.sort();
        let n = pairs.len();
        pairs.dedup();
        assert_eq!(pairs.len(), n, "{collisions:?}");
        let first = &torso[0];
        assert_eq!(first["segment"], 1, "{profile}: {first}");
        let t = first["time"].as_f64().unwrap();
        let wt: Vec<f64> =
            body["waypoint_times"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
        assert!(t > wt[1] && t <= wt[2], "{profile}: contact at {t}, waypoints at {wt:?}");
        // The configuration at that time is in contact with the torso by /collision, and a
        // little before it is not.
        let at = |time: f64| {
            let times = body["times"].as_array().unwrap();
            let i = times.iter().position(|x| x.as_f64().unwrap() >= time - 1e-12).unwrap();
            vec7(&body["positions"][i])
        };
        let check = |q: [f64; 7]| json!({"joints": {"left": q}});
        let (s, c) = app.post("/collision", &check(at(t))).await;
        assert_eq!(s, 200, "{c}");
        let touches = |c: &Value| {
            c["colliding"].as_array().unwrap().iter().any(|p| p["a"] == "torso" || p["b"] == "torso")
        };
        // The sample at or after the contact time (0.01 s later at most) is in the torso.
        assert!(touches(&c), "{profile}: {c}");
        let (_, before) = app.post("/collision", &check(at(t - 0.1))).await;
        assert!(!touches(&before), "{profile}: {before}");
    }
}

#[tokio::test]
async fn reject_answers_422_at_the_segment_where_the_first_contact_begins() {
    let app = spawn_app().await;
    for profile in ["quintic", "time_optimal"] {
        let (s, body) = app
            .post(
                "/trajectory",
                &json!({"waypoints": into_the_torso(), "profile": profile,
                        "check_collisions": true, "on_collision": "reject"}),
            )
            .await;
        assert_problem(s, &body, 422, Some("/waypoints/1"));
        let detail = body["errors"][0]["detail"].as_str().unwrap();
        assert!(detail.contains("torso") && detail.contains("waypoint 1 to 2"), "{detail}");
        // The same path's first segment alone is free: a 200.
        let (s, ok) = app
            .post(
                "/trajectory",
                &json!({"waypoints": into_the_torso().as_array().unwrap()[..2], "profile": profile,
                        "check_collisions": true, "on_collision": "reject"}),
            )
            .await;
        assert_eq!(s, 200, "{ok}");
        assert_eq!(ok["collision_free"], true);
    }
}

#[tokio::test]
async fn a_free_path_says_collision_free() {
    let app = spawn_app().await;
    for profile in ["quintic", "trapezoidal", "time_optimal"] {
        let (s, body) = app
            .post(
                "/trajectory",
                &json!({"waypoints": free_path(), "profile": profile, "check_collisions": true}),
            )
            .await;
        assert_eq!(s, 200, "{body}");
        assert_eq!(body["collision_free"], true, "{profile}: {body}");
        assert_eq!(body["collisions"], json!([]), "{profile}");
    }
    // Without the option the answer has neither field.
    let (_, body) = app.post("/trajectory", &json!({"waypoints": free_path()})).await;
    assert!(body.get("collision_free").is_none() && body.get("collisions").is_none(), "{body}");
    // An obstacle on the free path's last segment turns it into a collision with that obstacle.
    let robot = Robot::embedded();
    let mid = [0.3, -0.1, 0.15, 1.3, 0.0, 0.55, 0.0];
    let p = hand_pose(&robot.left.urdf_chain, &mid).translation;
    let ball = json!({"name": "ball", "shape": "sphere", "radius": 0.05,
                      "pose": {"position": {"x": p.x, "y": p.y, "z": p.z}}});
    let (s, body) = app
        .post(
            "/trajectory",
            &json!({"waypoints": free_path(), "profile": "quintic", "check_collisions": true, "obstacles": [ball]}),
        )
        .await;
    assert_eq!(s, 200, "{body}");
    assert_eq!(body["collision_free"], false);
    let hit = body["collisions"].as_array().unwrap().iter().find(|c| c["b"] == "ball" || c["a"] == "ball");
    let hit = hit.unwrap_or_else(|| panic!("{body}"));
    assert_eq!(hit["segment"], 1, "{hit}");
}

#[tokio::test]
async fn a_cartesian_line_stops_at_a_table_with_the_pair() {
    let app = spawn_app().await;
    let robot = Robot::embedded();
    let start = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];
    let x = hand_pose(&robot.left.urdf_chain, &start);
    let rot = nalgebra::UnitQuaternion::from_matrix(&x.rotation);
    let target = json!({"position": {"x": x.translation.x, "y": x.translation.y, "z": x.translation.z - 0.24},
                        "orientation": {"x": rot.i, "y": rot.j, "z": rot.k, "w": rot.w}});
    let table = json!({"name": "table", "shape": "plane", "normal": {"x": 0, "y": 0, "z": 1},
                       "offset": x.translation.z - 0.2});
    let req = |extra: Value| {
        let mut r = json!({"path": "cartesian", "start": start, "waypoints": [target.clone()], "check_collisions": true});
        for (k, v) in extra.as_object().unwrap() {
            r[k] = v.clone();
        }
        r
    };
    let (s, free) = app.post("/trajectory", &req(json!({}))).await;
    assert_eq!(s, 200, "{free}");
    assert_eq!(free["fraction"], 1.0, "{free}");
    assert_eq!(free["collision_free"], true);
    let (s, body) = app.post("/trajectory", &req(json!({"obstacles": [table.clone()]}))).await;
    assert_eq!(s, 200, "{body}");
    let stop = &body["stopped_by"];
    assert_eq!(stop["reason"], "collision", "{body}");
    assert_eq!(stop["pointer"], "/waypoints/0");
    assert!(stop["pair"].as_array().unwrap().iter().any(|p| p == "table"), "{stop}");
    let fraction = body["fraction"].as_f64().unwrap();
    assert!(fraction > 0.05 && fraction < 0.9, "{fraction}");
    // What is answered stops short of the table: free.
    assert_eq!(body["collision_free"], true, "{body}");
    let last = vec7(body["positions"].as_array().unwrap().last().unwrap());
    let (_, c) =
        app.post("/collision", &json!({"joints": {"left": last}, "obstacles": [table.clone()]})).await;
    assert_eq!(c["in_collision"], false, "{c}");
    // Reject: a 422 at the line's waypoint.
    let (s, rejected) =
        app.post("/trajectory", &req(json!({"obstacles": [table], "on_collision": "reject"}))).await;
    assert_problem(s, &rejected, 422, Some("/waypoints/0"));
}

#[tokio::test]
async fn a_simulated_fall_onto_a_table_is_reported() {
    let app = spawn_app().await;
    let robot = Robot::embedded();
    let start = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];
    let x = hand_pose(&robot.left.urdf_chain, &start);
    let table = json!({"name": "table", "shape": "plane", "normal": {"x": 0, "y": 0, "z": 1},
                       "offset": x.translation.z - 0.25});
    let (s, body) = app
        .post(
            "/simulate",
            &json!({"joints": start, "control": "none", "duration": 0.5, "dt": 0.001, "sample_dt": 0.01,
                    "check_collisions": true, "obstacles": [table]}),
        )
        .await;
    assert_eq!(s, 200, "{body}");
    assert_eq!(body["collision_free"], false, "{body}");
    let hit = body["collisions"].as_array().unwrap().iter().find(|c| c["b"] == "table" || c["a"] == "table");
    let hit = hit.unwrap_or_else(|| panic!("{}", body["collisions"]));
    let t = hit["time"].as_f64().unwrap();
    assert!(t > 0.05 && t < 0.5, "{t}");
    assert!(hit.get("segment").is_none(), "{hit}");
    // Held by gravity compensation in the same place, nothing falls onto it.
    let (s, held) = app
        .post(
            "/simulate",
            &json!({"joints": [0.0, 0.05, 0.0, 0.75, 0.0, 1.26, 0.0], "control": "gravity_compensation",
                    "duration": 0.5, "check_collisions": true,
                    "obstacles": [{"name": "table", "shape": "plane", "normal": {"x": 0, "y": 0, "z": 1}, "offset": -0.6}]}),
        )
        .await;
    assert_eq!(s, 200, "{held}");
    assert_eq!(held["collision_free"], true, "{}", held["collisions"]);
}

#[tokio::test]
async fn jerk_limited_smoothing_over_http() {
    let app = spawn_app().await;
    let waypoints = free_path();
    let (s, optimal) = app
        .post("/trajectory", &json!({"waypoints": waypoints, "profile": "time_optimal", "dt": 0.001}))
        .await;
    assert_eq!(s, 200, "{optimal}");
    let (s, body) = app
        .post(
            "/trajectory",
            &json!({"waypoints": waypoints, "profile": "time_optimal", "dt": 0.001, "jerk_limit": 100}),
        )
        .await;
    assert_eq!(s, 200, "{body}");
    let sm = &body["smoothing"];
    assert!((sm["window"].as_f64().unwrap() - 0.08).abs() < 1e-12, "{sm}");
    let added = sm["added_duration"].as_f64().unwrap();
    let d0 = optimal["duration"].as_f64().unwrap();
    let d1 = body["duration"].as_f64().unwrap();
    assert!((d1 - d0 - added).abs() < 1e-9, "{d0} + {added} vs {d1}");
    assert_eq!(body["within_limits"], true);
    // Jerk by differences of the 1 ms accelerations: within the limit.
    let acc: Vec<[f64; 7]> = body["accelerations"].as_array().unwrap().iter().map(vec7).collect();
    let times: Vec<f64> = body["times"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    let mut worst = 0.0f64;
    for i in 1..acc.len() {
        let dt = times[i] - times[i - 1];
        if dt > 1e-6 {
            for k in 0..7 {
                worst = worst.max((acc[i][k] - acc[i - 1][k]).abs() / dt);
            }
        }
    }
    assert!(worst <= 100.0 * 1.01, "jerk {worst}");
    assert!(worst > 20.0, "jerk {worst}: the limit should matter");
    // The time-optimal answer itself jumps in acceleration (a jerk far over the limit).
    let acc0: Vec<[f64; 7]> = optimal["accelerations"].as_array().unwrap().iter().map(vec7).collect();
    let jump = acc0
        .windows(2)
        .map(|w| (0..7).map(|k| (w[1][k] - w[0][k]).abs()).fold(0.0, f64::max))
        .fold(0.0, f64::max);
    assert!(jump / 1e-3 > 1000.0, "{jump}");
}

#[tokio::test]
async fn bad_collision_and_smoothing_options_are_422_with_pointers() {
    let app = spawn_app().await;
    let w = free_path();
    let w14 = json!([vec![0.0f64; 14], vec![0.1f64; 14]]);
    let cases = [
        (json!({"waypoints": w, "on_collision": "reject"}), "/on_collision"),
        (
            json!({"waypoints": w, "obstacles": [{"name": "b", "shape": "sphere", "radius": 0.1}]}),
            "/obstacles",
        ),
        (json!({"waypoints": w, "check_collisions": true, "on_collision": "stop"}), "/on_collision"),
        (
            json!({"waypoints": w, "check_collisions": true, "obstacles": [{"name": "b", "shape": "cone"}]}),
            "/obstacles/0/shape",
        ),
        (json!({"waypoints": w, "check_collisions": true, "other_arm": [0, 1, 2]}), "/other_arm"),
        (json!({"waypoints": w, "check_collisions": true, "padding": -1}), "/padding"),
        (json!({"waypoints": w, "check_collisions": true, "head_pan": 1e9}), "/head_pan"),
        (
            json!({"waypoints": w, "check_collisions": true, "allowed_pairs": [["torso", "nothing"]]}),
            "/allowed_pairs/0/1",
        ),
        (json!({"waypoints": w, "jerk_limit": 100}), "/jerk_limit"),
        (json!({"waypoints": w, "profile": "time_optimal", "jerk_limit": 0}), "/jerk_limit"),
        (json!({"waypoints": w, "profile": "time_optimal", "jerk_limit": 1}), "/jerk_limit"),
        (json!({"waypoints": w, "profile": "time_optimal", "jerk_limit": [1, 2]}), "/jerk_limit"),
        (
            json!({"arm": "both", "waypoints": w14, "check_collisions": true, "other_arm": [0, 0, 0, 0, 0, 0, 0]}),
            "/other_arm",
        ),
        (
            json!({"arm": "both", "waypoints": w14, "profile": "time_optimal", "jerk_limit": 100}),
            "/jerk_limit",
        ),
    ];
    for (req, pointer) in cases {
        let (s, body) = app.post("/trajectory", &req).await;
        assert_problem(s, &body, 422, Some(pointer));
    }
    let (s, body) = app
        .post(
            "/simulate",
            &json!({"joints": [0, -0.55, 0, 0.75, 0, 1.26, 0], "control": "none", "duration": 0.1,
                    "check_collisions": true, "on_collision": "reject"}),
        )
        .await;
    assert_problem(s, &body, 422, Some("/on_collision"));
}
