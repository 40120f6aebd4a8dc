//! `POST /collision` through HTTP: the reference configurations of Pinocchio + coal, obstacles,
//! attached objects, padding, allowed pairs, distances, batches, and bad input.

mod common;

use common::*;
use serde_json::{Value, json};

fn pairs(v: &Value) -> Vec<(String, String)> {
    let mut out: Vec<(String, String)> = v["colliding"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            let (a, b) = (c["a"].as_str().unwrap().to_string(), c["b"].as_str().unwrap().to_string());
            if a < b { (a, b) } else { (b, a) }
        })
        .collect();
    out.sort();
    out
}

#[tokio::test]
async fn the_tucked_pose_collides_with_the_head_spheres_and_allowed_pairs_free_it() {
    let app = spawn_app().await;
    let tucked = json!({"joints": {"left": [-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0], "right": [1.0, -2.07, -3.0, 2.55, 0.0, 0.01, 0.0]}});
    let (status, body) = app.post("/collision", &tucked).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["arm"], "both");
    assert_eq!(body["in_collision"], true);
    assert_eq!(
        pairs(&body),
        vec![
            ("collision_head_link_1".to_string(), "right_upper_elbow_visual".to_string()),
            ("collision_head_link_2".to_string(), "left_upper_elbow_visual".to_string())
        ]
    );
    for c in body["colliding"].as_array().unwrap() {
        assert!((c["depth"].as_f64().unwrap() - 0.026_572_378_594).abs() < 1e-6, "{c}");
    }
    let mut relaxed = tucked.clone();
    relaxed["allowed_pairs"] = json!([
        ["collision_head_link_1", "right_upper_elbow_visual"],
        ["left_upper_elbow_visual", "collision_head_link_2"]
    ]);
    let (_, body) = app.post("/collision", &relaxed).await;
    assert_eq!(body["in_collision"], false, "{body}");
    assert_eq!(body["colliding"], json!([]));
}

#[tokio::test]
async fn a_batch_of_reference_configurations_answers_as_coal_does() {
    let app = spawn_app().await;
    let r = vectors("collision.json");
    let samples = r["samples"].as_array().unwrap();
    let configurations: Vec<Value> =
        samples.iter().take(40).map(|s| json!({"left": s["left"], "right": s["right"]})).collect();
    let (status, body) = app.post("/collision", &json!({"configurations": configurations})).await;
    assert_eq!(status, 200, "{body}");
    let results = body["results"].as_array().unwrap();
    assert_eq!(results.len(), 40);
    assert!(body["checked_pairs"].as_u64().unwrap() == 385);
    for (i, (res, s)) in results.iter().zip(samples).enumerate() {
        // The first 40 samples have no link inside a mesh (tests/collision_reference.rs).
        assert_eq!(res["in_collision"], s["in_collision"], "sample {i}");
        let mut theirs: Vec<(String, String)> = s["colliding"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                let (a, b) = p.as_str().unwrap().split_once('|').unwrap();
                if a < b { (a.to_string(), b.to_string()) } else { (b.to_string(), a.to_string()) }
            })
            .collect();
        theirs.sort();
        assert_eq!(pairs(res), theirs, "sample {i}");
    }
}

#[tokio::test]
async fn distances_give_the_minimum_closest_pair_and_near_pairs() {
    let app = spawn_app().await;
    let r = vectors("collision.json");
    let s = &r["samples"][0]; // zero pose, free
    let (status, body) = app
        .post("/collision", &json!({"joints": {"left": s["left"], "right": s["right"]}, "distances": true, "distance_threshold": 0.3}))
        .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["in_collision"], false);
    let min = body["min_distance"].as_f64().unwrap();
    assert!((min - s["min_distance"].as_f64().unwrap()).abs() < 1e-3, "{min}");
    let c = &body["closest"];
    let gap: f64 = (0..3)
        .map(|k| (c["point_a"][k].as_f64().unwrap() - c["point_b"][k].as_f64().unwrap()).powi(2))
        .sum::<f64>()
        .sqrt();
    assert!((gap - min).abs() < 1e-6, "the witness points are min_distance apart: {gap} {min}");
    let near = body["pairs"].as_array().unwrap();
    assert!(!near.is_empty() && near.iter().all(|p| p["distance"].as_f64().unwrap() < 0.3));
    assert!(near.iter().any(|p| (p["distance"].as_f64().unwrap() - min).abs() < 1e-12));
}

#[tokio::test]
async fn obstacles_attached_objects_and_padding() {
    let app = spawn_app().await;
    // A table 0.2 m under the base against the untucked pose: free; raised to 0.5 m above the
    // base it cuts through the arms.
    let table = |offset: f64| json!({"name": "table", "shape": "plane", "normal": {"x": 0, "y": 0, "z": 1}, "offset": offset});
    let (_, body) =
        app.post("/collision", &json!({"joints": {}, "obstacles": [table(-0.2)], "distances": true})).await;
    assert_eq!(body["in_collision"], false, "{body}");
    let (_, body) = app.post("/collision", &json!({"joints": {}, "obstacles": [table(0.5)]})).await;
    assert_eq!(body["in_collision"], true, "{body}");
    assert!(body["colliding"].as_array().unwrap().iter().all(|c| c["b"] == "table"), "{body}");
    // A ball far away is free; the same ball with a large padding is not.
    let ball = json!({"name": "ball", "shape": "sphere", "radius": 0.05, "pose": {"position": {"x": 1.5, "y": 0, "z": 0.3}}});
    let (_, body) = app
        .post(
            "/collision",
            &json!({"joints": {}, "obstacles": [ball.clone()], "distances": true, "distance_threshold": 2.0}),
        )
        .await;
    assert_eq!(body["in_collision"], false);
    let d = body["pairs"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p["b"] == "ball")
        .map(|p| p["distance"].as_f64().unwrap())
        .fold(f64::INFINITY, f64::min);
    assert!(d > 0.1 && d < 1.5, "{d}");
    let (_, body) = app
        .post(
            "/collision",
            &json!({"joints": {}, "obstacles": [ball], "padding": d + 0.01, "allowed_pairs": []}),
        )
        .await;
    assert_eq!(body["in_collision"], true);
    // A rod held in the left hand reaching back through the wrist.
    let rod = json!({"name": "rod", "arm": "left", "shape": "capsule", "radius": 0.01, "length": 0.3});
    let (status, body) = app.post("/collision", &json!({"joints": {}, "attached": [rod]})).await;
    assert_eq!(status, 200, "{body}");
    assert!(
        body["colliding"].as_array().unwrap().iter().any(|c| c["a"] == "rod" && c["b"] == "left_wrist"),
        "{body}"
    );
}

#[tokio::test]
async fn bad_input_is_a_422_naming_the_field() {
    let app = spawn_app().await;
    for (body, pointer) in [
        (
            json!({"joints": {}, "obstacles": [{"name": "x", "shape": "cone", "radius": 1}]}),
            "/obstacles/0/shape",
        ),
        (
            json!({"joints": {}, "obstacles": [{"name": "x", "shape": "sphere", "radius": 0}]}),
            "/obstacles/0/radius",
        ),
        (
            json!({"joints": {}, "obstacles": [{"name": "x", "shape": "box", "size": {"x": 0.1, "y": -1, "z": 0.1}}]}),
            "/obstacles/0/size/y",
        ),
        (
            json!({"joints": {}, "obstacles": [{"name": "x", "shape": "plane", "normal": {"x": 0, "y": 0, "z": 0}}]}),
            "/obstacles/0/normal",
        ),
        (
            json!({"joints": {}, "obstacles": [{"name": "torso", "shape": "sphere", "radius": 0.1}]}),
            "/obstacles/0/name",
        ),
        (
            json!({"joints": {}, "obstacles": (0..65).map(|i| json!({"name": format!("o{i}"), "shape": "sphere", "radius": 0.1})).collect::<Vec<_>>()}),
            "/obstacles",
        ),
        (json!({"joints": {}, "allowed_pairs": [["torso", "no_such_link"]]}), "/allowed_pairs/0/1"),
        (
            json!({"joints": {}, "attached": [{"name": "a", "shape": "plane", "arm": "left"}]}),
            "/attached/0/shape",
        ),
        (
            json!({"joints": {}, "attached": [{"name": "a", "shape": "sphere", "radius": 0.1}]}),
            "/attached/0/arm",
        ),
        (json!({"joints": {}, "padding": -0.1}), "/padding"),
        (json!({"joints": {}, "arm": "left"}), "/arm"),
        (json!({"joints": {"left": [0, 0, 0, 0, 0, 0, 9]}}), "/joints/left/6"),
        (
            json!({"joints": {}, "obstacles": [{"name": "x", "shape": "sphere", "radius": 0.1, "pose": {"position": {"x": 0, "y": 0, "z": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 2}}}]}),
            "/obstacles/0/pose/orientation",
        ),
    ] {
        let (status, problem) = app.post("/collision", &body).await;
        assert_eq!(status, 422, "{body}: {problem}");
        let pointers: Vec<&str> =
            problem["errors"].as_array().unwrap().iter().map(|e| e["pointer"].as_str().unwrap()).collect();
        assert!(pointers.contains(&pointer), "{body}: {pointers:?}");
    }
    // NaN cannot be written in JSON; a string for a number is a 422 by serde.
    let (status, _) = app.post("/collision", &json!({"joints": {}, "head_pan": "x"})).await;
    assert_eq!(status, 422);
}

/// Both arms' joints come in every form of `"arm": "both"` (API.md): `{"left", "right"}`, 14
/// numbers and a JointState give the same answer; an arm left out is at its untucked pose; one
/// arm's seven numbers, an array of two vectors and a key other than an arm are each a 422 that
/// says what is expected, at the pointer of the value.
#[tokio::test]
async fn both_arms_joints_come_in_every_form() {
    let app = spawn_app().await;
    let left = [-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0];
    let right = [1.0, -2.07, -3.0, 2.55, 0.0, 0.01, 0.0];
    let names: Vec<String> = ["left", "right"]
        .iter()
        .flat_map(|a| ["s0", "s1", "e0", "e1", "w0", "w1", "w2"].map(|j| format!("{a}_{j}")))
        .collect();
    let fourteen: Vec<f64> = left.iter().chain(&right).copied().collect();
    let keyed = app.post("/collision", &json!({"joints": {"left": left, "right": right}})).await;
    assert_eq!(keyed.0, 200, "{}", keyed.1);
    assert_eq!(keyed.1["in_collision"], true, "the tucked pose touches the head spheres");
    for joints in [json!(fourteen), json!({"name": names, "position": fourteen})] {
        let (status, body) = app.post("/collision", &json!({ "joints": joints })).await;
        assert_eq!(status, 200, "{joints}: {body}");
        assert_eq!(pairs(&body), pairs(&keyed.1), "{joints}");
    }
    // The right arm left out is at its untucked pose: the same as giving that pose.
    let untucked_right = [0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.50];
    let (_, one) = app.post("/collision", &json!({"joints": {"left": left}})).await;
    let (_, given) =
        app.post("/collision", &json!({"joints": {"left": left, "right": untucked_right}})).await;
    assert_eq!(pairs(&one), pairs(&given));
    assert_eq!(one["checked_pairs"], given["checked_pairs"]);
    for (joints, pointer, says) in [
        (json!(left), "/joints", "both arms' joints are 14 numbers"),
        (json!([left, right]), "/joints", "both arms' joints are 14 numbers"),
        (json!({"left": left, "lefty": right}), "/joints/lefty", "keyed by arm"),
    ] {
        let (status, problem) = app.post("/collision", &json!({ "joints": joints })).await;
        assert_problem(status, &problem, 422, Some(pointer));
        let detail = problem["errors"][0]["detail"].as_str().unwrap();
        assert!(detail.contains(says), "{joints}: {detail}");
    }
}

/// An obstacle's pose is a pose input (API.md): a quaternion, a rotation matrix or rpy (in the
/// request's angle unit) give the same answer for the same rotation, another rotation another
/// one; a quaternion as an array is refused (its order is ambiguous), at its pointer.
#[tokio::test]
async fn an_obstacle_pose_takes_every_orientation_form() {
    let app = spawn_app().await;
    let h = std::f64::consts::FRAC_1_SQRT_2;
    // A 2 m bar 0.9 m in front of the base, turned about x (lying along y) or not (standing).
    let bar = |orientation: (&str, Value)| {
        let mut pose = json!({"position": {"x": 0.9, "y": 0.0, "z": 0.3}});
        pose[orientation.0] = orientation.1;
        json!({"name": "bar", "shape": "box", "size": {"x": 0.02, "y": 0.02, "z": 2.0}, "pose": pose})
    };
    // The bar's nearest distance to the robot.
    let distance = |body: &Value| {
        let pairs = body["pairs"].as_array().unwrap_or_else(|| panic!("{body}"));
        let bar = pairs.iter().filter(|p| p["a"] == "bar" || p["b"] == "bar");
        bar.map(|p| p["distance"].as_f64().unwrap()).fold(f64::INFINITY, f64::min)
    };
    let ask = |obstacle: Value, unit: &str| json!({"joints": {}, "obstacles": [obstacle], "distances": true, "distance_threshold": 3.0, "angle_unit": unit});
    let (status, quat) = app
        .post("/collision", &ask(bar(("orientation", json!({"x": h, "y": 0, "z": 0, "w": h}))), "rad"))
        .await;
    assert_eq!(status, 200, "{quat}");
    for (obstacle, unit) in [
        (bar(("rotation", json!([[1, 0, 0], [0, 0, -1], [0, 1, 0]]))), "rad"),
        (bar(("rpy", json!({"roll": std::f64::consts::FRAC_PI_2, "pitch": 0, "yaw": 0}))), "rad"),
        (bar(("rpy", json!({"roll": 90, "pitch": 0, "yaw": 0}))), "deg"),
    ] {
        let (status, body) = app.post("/collision", &ask(obstacle.clone(), unit)).await;
        assert_eq!(status, 200, "{obstacle}: {body}");
        assert!((distance(&body) - distance(&quat)).abs() < 1e-9, "{obstacle}: {body} vs {quat}");
    }
    let (_, standing) =
        app.post("/collision", &ask(bar(("rpy", json!({"roll": 0, "pitch": 0, "yaw": 0}))), "rad")).await;
    assert!((distance(&standing) - distance(&quat)).abs() > 1e-3, "{standing} vs {quat}");
    let (status, problem) =
        app.post("/collision", &ask(bar(("orientation", json!([h, 0, 0, h]))), "rad")).await;
    assert_problem(status, &problem, 422, Some("/obstacles/0/pose/orientation"));
    assert!(problem["errors"][0]["detail"].as_str().unwrap().contains("ambiguous"), "{problem}");
}

/// The common options of the whole robot: `arm` is `both` (the default) and there is no frame,
/// model or tool; each refusal says so at its field.
#[tokio::test]
async fn the_whole_robot_takes_arm_both_only_and_no_frame_model_or_tool() {
    let app = spawn_app().await;
    for arm in [None, Some("both")] {
        let mut body = json!({"joints": {}, "angle_unit": "deg", "head_pan": 10});
        if let Some(a) = arm {
            body["arm"] = json!(a);
        }
        let (status, answer) = app.post("/collision", &body).await;
        assert_eq!(status, 200, "{answer}");
        assert_eq!((answer["arm"].as_str(), answer["units"]["angle"].as_str()), (Some("both"), Some("deg")));
    }
    let body = json!({"arm": "right", "joints": {}, "frame": "base", "model": "dh",
                      "tool": {"position": {"x": 0, "y": 0, "z": 0.1}}});
    let (status, answer) = app.post("/collision", &body).await;
    assert_problem(status, &answer, 422, Some("/arm"));
    assert_eq!(
        answer["errors"],
        json!([
            {"pointer": "/arm", "detail": "this endpoint checks the whole robot: \"arm\" is \"both\" (the default), not \"right\""},
            {"pointer": "/frame", "detail": "this endpoint has no frame option: obstacles are in the base frame, attached objects in their hand's"},
            {"pointer": "/model", "detail": "this endpoint has no kinematic model option (it uses the URDF)"},
            {"pointer": "/tool", "detail": "this endpoint takes no tool"},
        ]),
        "{answer}"
    );
}

/// A batch of both arms' configurations in every form: the plain `{"left", "right"}` arrays
/// (read without building JSON) answer as the same configurations given one at a time, in any
/// key order; a bad item is refused at its own pointer with the words of a single request, and
/// a key given twice inside a configuration is refused.
#[tokio::test]
async fn a_batch_of_both_arms_reads_every_form_as_one_configuration_does() {
    let app = spawn_app().await;
    let left = [0.3, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];
    let right = [-0.3, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];
    let tucked_right = [1.0, -2.07, -3.0, 2.55, 0.0, 0.01, 0.0];
    let configurations = [
        json!({"left": left, "right": right}),
        json!({"right": tucked_right}),
        json!({"left": left}),
        json!({"left": {"s0": 0.3, "s1": -0.55, "e0": 0, "e1": 0.75, "w0": 0, "w1": 1.26, "w2": 0}, "right": right}),
        json!({}),
    ];
    for first_contact_only in [false, true] {
        let (status, batch) = app
            .post(
                "/collision",
                &json!({"configurations": configurations, "first_contact_only": first_contact_only}),
            )
            .await;
        assert_eq!(status, 200, "{batch}");
        let results = batch["results"].as_array().unwrap();
        assert_eq!(results.len(), configurations.len());
        for (c, result) in configurations.iter().zip(results) {
            let (status, one) = app.post("/collision", &json!({"joints": c})).await;
            assert_eq!(status, 200, "{one}");
            assert_eq!(result["in_collision"], one["in_collision"], "{c}");
        }
        assert_eq!(results[0]["in_collision"], results[3]["in_collision"]);
    }
    // The right arm given before the left: the same answer.
    let text = format!(r#"{{"configurations": [{{"right": {right:?}, "left": {left:?}}}]}}"#);
    let reordered = post_text(&app, "/collision", text).await;
    assert_eq!(reordered.status, 200, "{}", reordered.body);
    let (_, one) = app.post("/collision", &json!({"joints": {"left": left, "right": right}})).await;
    assert_eq!(reordered.body["results"][0]["in_collision"], one["in_collision"]);
    // Bad items: each at its own pointer, as a single request says it.
    let mut outside = right;
    outside[3] = 9.0;
    let bad = [
        json!({"left": left, "right": right}),
        json!({"left": left, "right": outside}),
        json!({"left": left, "s0": 1}),
        json!({"left": [0, 1], "right": right}),
    ];
    let (status, problem) = app.post("/collision", &json!({"configurations": bad})).await;
    assert_problem(status, &problem, 422, Some("/configurations/1/right/3"));
    let errors: Vec<(&str, &str)> = problem["errors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| (e["pointer"].as_str().unwrap(), e["detail"].as_str().unwrap()))
        .collect();
    let pointers: Vec<&str> = errors.iter().map(|e| e.0).collect();
    assert_eq!(
        pointers,
        ["/configurations/1/right/3", "/configurations/2/s0", "/configurations/3/left"],
        "{errors:?}"
    );
    assert!(errors[0].1.contains("outside the joint limits"), "{errors:?}");
    assert!(errors[1].1.contains("keyed by arm"), "{errors:?}");
    assert!(errors[2].1.contains("a joint vector has 7 values"), "{errors:?}");
    for (i, (pointer, detail)) in errors.iter().enumerate() {
        let c = &bad[i + 1];
        let (status, single) = app.post("/collision", &json!({"joints": c})).await;
        let at = pointer.replacen(&format!("/configurations/{}", i + 1), "/joints", 1);
        assert_problem(status, &single, 422, Some(&at));
        assert_eq!(single["errors"][0]["detail"].as_str().unwrap(), *detail, "{c}");
    }
    // A key given twice inside a configuration.
    for twice in [
        format!(r#"{{"configurations": [{{"left": {left:?}, "left": {left:?}}}]}}"#),
        format!(r#"{{"configurations": [{{"left": {left:?}, "right": {right:?}, "right": {right:?}}}]}}"#),
    ] {
        let answer = post_text(&app, "/collision", twice.clone()).await;
        assert_eq!(answer.status, 422, "{twice}: {}", answer.body);
        let error = &answer.body["errors"][0];
        assert!(error["pointer"].as_str().unwrap().starts_with("/configurations/0"), "{}", answer.body);
        assert!(error["detail"].as_str().unwrap().contains("given twice"), "{}", answer.body);
    }
}
