//! What tripped a new user in the first hour, through HTTP, so that it stays fixed: saturation
//! and the S1 springs in /simulate, quaternion arrays, degrees without `angle_unit`, the
//! geometric IK's branch counts, units and decimals, unknown routes, and the pictures' defaults.

mod common;

use common::*;
use serde_json::{Value, json};

fn detail_at<'a>(body: &'a Value, pointer: &str) -> &'a str {
    body["errors"]
        .as_array()
        .and_then(|e| e.iter().find(|e| e["pointer"] == pointer))
        .and_then(|e| e["detail"].as_str())
        .unwrap_or_else(|| panic!("no error at {pointer} in {body}"))
}

#[tokio::test]
async fn simulate_names_the_saturated_joint_and_warns_that_the_arm_cannot_hold_itself() {
    let app = spawn_app().await;
    let body = json!({"joints": [0, -0.5, 0, 1, 0, 0.5, 0], "duration": 1.0, "dt": 0.001,
                      "sample_dt": 0.1, "control": "gravity_compensation"});
    let (status, v) = app.post("/simulate", &body).await;
    assert_eq!(status, 200, "{v}");
    assert_eq!(v["saturated"], true);
    let sat = v["saturation"].as_array().unwrap();
    assert_eq!(sat.len(), 1, "{sat:?}");
    assert_eq!(sat[0]["joint"], "s1");
    assert_eq!(sat[0]["from"], 0.0);
    assert!((sat[0]["to"].as_f64().unwrap() - 1.0).abs() < 1e-9);
    assert_eq!(sat[0]["limit"], 50.0);
    assert!(sat[0]["peak_demand"].as_f64().unwrap() > 50.06);
    assert_eq!(v["hold"]["holds"], false);
    assert_eq!(v["hold"]["short"], json!(["s1"]));
    let notes: Vec<&str> = v["notes"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
    assert!(
        notes.iter().any(|n| n.contains("cannot hold itself") && n.contains("s1 needs 50.06 N·m")),
        "{notes:?}"
    );
    assert!(notes.iter().any(|n| n.contains("no S1 springs")), "{notes:?}");

    // The README's pose is held: nothing clamped, the arm still, the springs note kept.
    let body = json!({"joints": [0, -0.5, 0, 1.5, 0, 0.5, 0], "duration": 1.0, "dt": 0.001,
                      "sample_dt": 0.1, "control": "gravity_compensation"});
    let (status, v) = app.post("/simulate", &body).await;
    assert_eq!(status, 200, "{v}");
    assert_eq!(v["saturated"], false);
    assert_eq!(v["saturation"], json!([]));
    assert_eq!(v["hold"]["holds"], true);
    let last = v["positions"].as_array().unwrap().last().unwrap();
    assert!((last["e1"].as_f64().unwrap() - 1.5).abs() < 1e-9, "{last}");
    assert_eq!(v["notes"].as_array().unwrap().len(), 1);
}

#[tokio::test]
async fn a_quaternion_array_is_refused_at_its_pointer_with_the_object_form() {
    let app = spawn_app().await;
    let (status, v) =
        app.post("/ik", &json!({"target": {"position": [0.7, 0.4, 0.2], "orientation": [1, 0, 0, 0]}})).await;
    assert_problem(status, &v, 422, Some("/target/orientation"));
    let d = detail_at(&v, "/target/orientation");
    assert!(d.contains(r#"{"x": …, "y": …, "z": …, "w": …}"#) && d.contains("ambiguous"), "{d}");
    // The object form and the array forms kept (position, rpy) are read.
    let (status, v) = app
        .post("/ik", &json!({"target": {"position": [0.7, 0.4, 0.2], "orientation": {"x": 1, "y": 0, "z": 0, "w": 0}}}))
        .await;
    assert_eq!(status, 200, "{v}");
    let (status, v) =
        app.post("/ik", &json!({"target": {"position": [0.7, 0.4, 0.2], "rpy": [3.0, 0, 0]}})).await;
    assert_eq!(status, 200, "{v}");
}

#[tokio::test]
async fn degree_values_without_angle_unit_are_told_so() {
    let app = spawn_app().await;
    let (status, v) = app.post("/fk", &json!({"joints": [0, -30, 0, 60, 0, 45, 0]})).await;
    assert_problem(status, &v, 422, Some("/joints/1"));
    let d = detail_at(&v, "/joints/1");
    assert!(d.contains("look like degrees") && d.contains(r#""angle_unit": "deg""#), "{d}");
    assert!(!d.contains("check_limits"), "{d}");
    // A real radian value out of the limits keeps the check_limits advice.
    let (status, v) = app.post("/fk", &json!({"joints": [0, 0, 0, 3, 0, 0, 0]})).await;
    assert_problem(status, &v, 422, Some("/joints/3"));
    assert!(detail_at(&v, "/joints/3").contains("check_limits"));
    // IK rpy roll 180 in radians.
    let (status, v) = app
        .post("/ik", &json!({"target": {"position": {"x": 0.7, "y": 0.4, "z": 0.2}, "rpy": {"roll": 180, "pitch": 0, "yaw": 0}}}))
        .await;
    assert_problem(status, &v, 422, Some("/target/rpy/roll"));
    assert!(detail_at(&v, "/target/rpy/roll").contains(r#""angle_unit": "deg""#));
    let (status, v) = app
        .post("/ik", &json!({"angle_unit": "deg", "target": {"position": {"x": 0.7, "y": 0.4, "z": 0.2}, "rpy": {"roll": 180, "pitch": 0, "yaw": 0}}}))
        .await;
    assert_eq!(status, 200, "{v}");
}

#[tokio::test]
async fn geometric_ik_says_how_many_branches_it_found_and_the_limits_dropped() {
    let app = spawn_app().await;
    let body = json!({"method": "geometric", "fixed": {"e0": 0.0},
        "target": {"position": {"x": 0.7, "y": 0.4, "z": 0.2}, "rpy": {"roll": std::f64::consts::PI, "pitch": 0, "yaw": 0}}});
    let (status, v) = app.post("/ik", &body).await;
    assert_eq!(status, 200, "{v}");
    let b = &v["branches"];
    let (found, inside, dropped) = (
        b["found"].as_u64().unwrap(),
        b["within_limits"].as_u64().unwrap(),
        b["dropped_by_limits"].as_u64().unwrap(),
    );
    assert!(found > 1 && found <= 8, "{b}");
    assert_eq!(found, inside + dropped);
    assert_eq!(v["solutions"].as_array().unwrap().len() as u64, inside, "{v}");
    // The numeric method has no branches.
    let (_, v) = app.post("/ik", &json!({"target": body["target"]})).await;
    assert!(v.get("branches").is_none(), "{v}");
}

#[tokio::test]
async fn answers_say_their_units_and_rows() {
    let app = spawn_app().await;
    let (status, v) = app.post("/jacobian", &json!({"joints": [0.3, -0.5, 0.2, 1.1, -0.4, 0.9, 0.1]})).await;
    assert_eq!(status, 200, "{v}");
    assert_eq!(v["rows"], json!(["vx", "vy", "vz", "wx", "wy", "wz"]));
    let (status, v) = app
        .post("/dynamics", &json!({"joints": [0, -0.5, 0, 1, 0, 0.5, 0], "include": ["kinetic_energy"]}))
        .await;
    assert_eq!(status, 200, "{v}");
    assert_eq!(v["units"]["torque"], "N·m");
    assert_eq!(v["units"]["energy"], "J");
    let (status, v) = app.get("/robot").await;
    assert_eq!(status, 200);
    assert_eq!(v["units"]["effort"], "N·m");
    assert_eq!(v["units"]["inertia"], "kg·m²");
    // Values read from the URDF come back with its decimals. The collision shapes' poses are
    // composed transforms (the URDF's rpy of 1.5708 is not π/2), given to 12 significant digits:
    // only their sizes are URDF values.
    let mut model = v.clone();
    let collision = model.as_object_mut().unwrap().remove("collision").expect("the collision model");
    let text = model.to_string();
    assert!(!text.contains("99999999") && !text.contains("00000001"), "float noise in /robot");
    for link in collision["links"].as_array().unwrap() {
        for shape in link["shapes"].as_array().unwrap() {
            let mut size = shape.clone();
            size.as_object_mut().unwrap().remove("pose");
            let t = size.to_string();
            assert!(!t.contains("99999999") && !t.contains("00000001"), "float noise in {t}");
        }
    }
    let links = v["arms"]["left"]["links"].as_array().unwrap();
    assert!(links.iter().any(|l| l["center_of_mass"]["y"] == 0.00086), "the URDF's 0.00086 is not echoed");
}

#[tokio::test]
async fn an_unknown_route_lists_the_endpoints() {
    let app = spawn_app().await;
    for path in ["/kinematics", "/fk/"] {
        let (status, v) = app.get(path).await;
        assert_eq!(status, 404, "{v}");
        let d = v["detail"].as_str().unwrap();
        for e in ["GET / (the viewer)", "POST /fk", "POST /ik", "POST /simulate", "GET /robot", "/docs"] {
            assert!(d.contains(e), "{path}: {e} missing from {d}");
        }
    }
}

#[tokio::test]
async fn pictures_default_to_print_resolution_and_draw_the_acceleration_cap_as_a_cap() {
    let app = spawn_app().await;
    let res = app
        .client
        .post(app.url("/workspace"))
        .header("accept", "image/png")
        .json(&json!({"samples": 2000}))
        .send()
        .await
        .unwrap();
    assert_eq!(res.status(), 200);
    let png = res.bytes().await.unwrap();
    let info = png::Decoder::new(std::io::Cursor::new(png)).read_info().unwrap().info().clone();
    assert_eq!((info.width, info.height), (3000, 1200));
    let body = json!({"format": "svg",
        "waypoints": [[0, -0.5, 0, 1, 0, 0.5, 0], [0.5, -0.3, 0.2, 1.2, 0.1, 0.4, 0], [0, -0.5, 0, 1, 0, 0.5, 0]]});
    let res = app.client.post(app.url("/trajectory")).json(&body).send().await.unwrap();
    assert_eq!(res.status(), 200);
    let svg = res.text().await.unwrap();
    assert!(svg.contains("s0 acceleration (cap ±4 rad/s²)"), "the default cap is not named as one");
    assert!(svg.contains("caps ±4 off scale"), "far caps are not named as caps");
}

#[tokio::test]
async fn an_unknown_field_is_told_the_nearest_name_and_the_fields_there() {
    let app = spawn_app().await;
    let (status, v) = app.post("/fk", &json!({"joint": [0, 0, 0, 0, 0, 0, 0]})).await;
    assert_problem(status, &v, 422, Some("/joint"));
    let d = detail_at(&v, "/joint");
    assert!(d.starts_with("unknown field `joint`: did you mean `joints`? The fields here are "), "{d}");
    for field in ["`arm`", "`frame`", "`angle_unit`", "`joints`", "`configurations`", "`links`"] {
        assert!(d.contains(field), "{field} missing from {d}");
    }
    // Inside a nested object, with serde's own list replaced by the same words.
    let target = json!({"positon": {"x": 0.7, "y": 0.4, "z": 0.2}, "rpy": {"roll": std::f64::consts::PI, "pitch": 0, "yaw": 0}});
    let (status, v) = app.post("/ik", &json!({"target": target})).await;
    assert_problem(status, &v, 422, Some("/target/positon"));
    let d = detail_at(&v, "/target/positon");
    assert!(d.starts_with("unknown field `positon`: did you mean `position`?"), "{d}");
    // In a batch item, and over the WebSocket stream's operations alike (the same reader).
    let (status, v) = app
        .post("/velocity", &json!({"configurations": [{"joints": [0, 0, 0, 0, 0, 0, 0], "jointVelocities": [0, 0, 0, 0, 0, 0, 0]}]}))
        .await;
    assert_problem(status, &v, 422, Some("/configurations/0/jointVelocities"));
    assert!(
        detail_at(&v, "/configurations/0/jointVelocities").contains("did you mean `joint_velocities`?"),
        "{v}"
    );
    // A name near nothing gets the list alone.
    let (status, v) = app.post("/jacobian", &json!({"joints": [0, 0, 0, 0, 0, 0, 0], "zzz": 1})).await;
    assert_problem(status, &v, 422, Some("/zzz"));
    let d = detail_at(&v, "/zzz");
    assert!(d.starts_with("unknown field `zzz`; the fields here are ") && !d.contains("did you mean"), "{d}");
}

#[tokio::test]
async fn the_other_arm_s_joint_names_are_one_error_and_no_joint_is_said_missing_twice() {
    let app = spawn_app().await;
    let right: serde_json::Map<String, Value> = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"]
        .iter()
        .map(|j| (format!("right_{j}"), json!(0.1)))
        .collect();
    let (status, v) = app.post("/fk", &json!({"arm": "left", "joints": right})).await;
    assert_problem(status, &v, 422, Some("/joints"));
    assert_eq!(v["errors"].as_array().unwrap().len(), 1, "{v}");
    let d = detail_at(&v, "/joints");
    assert!(d.contains("these are the right arm's joints") && d.contains("set \"arm\": \"right\""), "{d}");
    // One joint of the other arm among this arm's: that joint's error alone, not also "missing".
    let mixed = json!({"s0": 0, "s1": 0, "e0": 0, "e1": 0.5, "w0": 0, "w1": 0, "right_w2": 0});
    let (status, v) = app.post("/fk", &json!({"arm": "left", "joints": mixed})).await;
    assert_problem(status, &v, 422, Some("/joints/right_w2"));
    let errors = v["errors"].as_array().unwrap();
    assert_eq!(errors.len(), 1, "{v}");
    assert!(errors[0]["detail"].as_str().unwrap().contains("belongs to the right arm"), "{v}");
}

#[tokio::test]
async fn a_target_out_of_reach_says_so_and_by_how_much() {
    let app = spawn_app().await;
    let rpy = json!({"roll": 0, "pitch": 0, "yaw": 0});
    let (status, v) =
        app.post("/ik", &json!({"target": {"position": {"x": 2.0, "y": 0, "z": 0}, "rpy": rpy}})).await;
    assert_eq!(status, 200, "{v}");
    assert_eq!(v["status"], "no_solution", "{v}");
    assert_eq!(v["reason"], "out_of_reach", "{v}");
    let d = v["detail"].as_str().unwrap();
    assert!(d.contains("from the shoulder") && d.contains("farther than the hand can ever reach"), "{d}");
    assert!(v["closest"].is_object(), "{v}");
    // The numbers in the words: distance, reach and their difference agree.
    let nums: Vec<f64> =
        d.split(|c: char| !(c.is_ascii_digit() || c == '.')).filter_map(|s| s.parse().ok()).collect();
    let (distance, reach, by) = (nums[0], nums[nums.len() - 2], nums[nums.len() - 1]);
    assert!(distance > 1.5 && reach > 1.0 && reach < distance, "{d}");
    assert!((distance - reach - by).abs() < 2e-3, "{d}");
    // A reachable target has no such reason; a tool is said to be the one that cannot reach.
    let (_, v) = app.post("/ik", &json!({"target": {"position": {"x": 0.7, "y": 0.4, "z": 0.2}, "rpy": {"roll": std::f64::consts::PI, "pitch": 0, "yaw": 0}}})).await;
    assert_eq!(v["status"], "solved", "{v}");
    assert!(v.get("reason").is_none() && v.get("detail").is_none(), "{v}");
    let tool = json!({"position": {"x": 0, "y": 0, "z": 0.1}, "rpy": rpy});
    let (_, v) = app
        .post("/ik", &json!({"tool": tool, "target": {"position": {"x": 0, "y": 0, "z": 3.0}, "rpy": rpy}}))
        .await;
    assert_eq!(v["reason"], "out_of_reach", "{v}");
    assert!(v["detail"].as_str().unwrap().contains("the tool can ever reach"), "{v}");
}

#[tokio::test]
async fn answers_print_no_negative_zero() {
    let app = spawn_app().await;
    let zero = [0.0; 7];
    let client = reqwest::Client::new();
    let bodies = [
        ("/velocity", json!({"joints": zero, "joint_velocities": zero})),
        ("/velocity", json!({"configurations": [{"joints": zero, "joint_velocities": zero}]})),
        ("/fk", json!({"joints": zero, "links": true})),
        ("/fk", json!({"configurations": [zero, [0.3, -0.5, 0.2, 1.1, -0.4, 0.9, 0.1]]})),
        (
            "/dynamics",
            json!({"joints": zero, "joint_velocities": zero, "joint_accelerations": zero, "include": ["coriolis_matrix", "coriolis_torques"]}),
        ),
    ];
    for (path, body) in bodies {
        let text = client.post(app.url(path)).json(&body).send().await.unwrap().text().await.unwrap();
        assert!(text.starts_with('{') && !text.contains("\"errors\""), "{path}: {text}");
        assert!(
            !text.contains("-0.0,") && !text.contains("-0.0}") && !text.contains("-0.0]"),
            "{path}: {text}"
        );
    }
    // The CSV of a trajectory that holds a joint at 0 the whole time.
    let traj = json!({"format": "csv", "waypoints": [zero, [0.0, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0]]});
    let csv = client.post(app.url("/trajectory")).json(&traj).send().await.unwrap().text().await.unwrap();
    assert!(csv.starts_with("time,"), "{csv}");
    assert!(!csv.split([',', '\n']).any(|f| f == "-0"), "a -0 in the CSV");
}
