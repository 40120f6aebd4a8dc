//! `POST /workspace` through a spawned server: determinism, agreement with FK, ranges and fixed
//! joints, frames, tools, points, slices, queries, figures (SVG and PNG, by field and by
//! `Accept`), caps and validation errors.

mod common;

use baxter_kinematics::kinematics::fk::hand_pose;
use baxter_kinematics::model::{Frame, KinematicModel, Robot};
use common::{assert_problem, spawn_app};
use serde_json::{Value, json};

async fn post_raw(app: &common::TestApp, body: &Value, accept: Option<&str>) -> (u16, String, Vec<u8>) {
    let mut req = app.client.post(app.url("/workspace")).json(body);
    if let Some(a) = accept {
        req = req.header("accept", a);
    }
    let res = req.send().await.expect("request");
    let status = res.status().as_u16();
    let ct = res.headers().get("content-type").map(|v| v.to_str().unwrap().to_string()).unwrap_or_default();
    (status, ct, res.bytes().await.expect("body").to_vec())
}

fn xyz(v: &Value) -> [f64; 3] {
    [v["x"].as_f64().unwrap(), v["y"].as_f64().unwrap(), v["z"].as_f64().unwrap()]
}

#[tokio::test]
async fn same_request_gives_the_same_body_and_another_seed_does_not() {
    let app = spawn_app().await;
    let body = json!({"samples": 70000, "seed": 42, "max_points": 50, "slices": [{"axis": "z", "value": 0.3}],
                      "query": [{"x": 0.6, "y": 0.4, "z": 0.3}]});
    let (s1, ct, a) = post_raw(&app, &body, None).await;
    assert_eq!(s1, 200);
    assert_eq!(ct, "application/json");
    let (_, _, b) = post_raw(&app, &body, None).await;
    assert_eq!(a, b, "the same request must give the same bytes");
    let mut other = body.clone();
    other["seed"] = json!(43);
    let (_, _, c) = post_raw(&app, &other, None).await;
    assert_ne!(a, c);
    let v: Value = serde_json::from_slice(&a).unwrap();
    assert_eq!(v["status"], "complete");
    assert_eq!(v["samples"], 70000);
    assert_eq!(v["seed"], 42);
    assert_eq!(v["arm"], "left");
    assert_eq!(v["frame"], "base");
    assert_eq!(v["units"]["length"], "m");
}

#[tokio::test]
async fn summary_is_consistent_with_forward_kinematics() {
    let app = spawn_app().await;
    let (status, v) = app.post("/workspace", &json!({"samples": 50000, "seed": 5, "max_points": 400})).await;
    assert_eq!(status, 200, "{v}");
    let robot = Robot::embedded();
    let arm = &robot.left;
    // The shoulder is the S0 joint origin, and the reach bound holds.
    let shoulder = xyz(&v["reach"]["shoulder"]);
    let p_sh = arm.x_base_shoulder().translation;
    for a in 0..3 {
        assert!((shoulder[a] - p_sh[a]).abs() < 1e-12);
    }
    let (rmin, rmax) = (v["reach"]["min"].as_f64().unwrap(), v["reach"]["max"].as_f64().unwrap());
    assert!(0.0 <= rmin && rmin < rmax && rmax < 1.3, "{rmin} {rmax}");
    // The hand at the middle of the joint ranges lies inside the box.
    let lo = xyz(&v["bounding_box"]["min"]);
    let hi = xyz(&v["bounding_box"]["max"]);
    let mid = hand_pose(arm.chain(KinematicModel::Urdf), &arm.mid_range()).translation;
    for a in 0..3 {
        assert!(lo[a] < mid[a] && mid[a] < hi[a]);
        assert!(hi[a] - lo[a] > 1.0, "the box spans more than a metre on every axis");
    }
    // Volume = occupied × h³, and points are voxel centres inside the box.
    let h = v["voxels"]["resolution"].as_f64().unwrap();
    assert_eq!(h, 0.05);
    let occupied = v["voxels"]["occupied"].as_u64().unwrap();
    assert!((v["volume"].as_f64().unwrap() - occupied as f64 * h * h * h).abs() < 1e-12);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 400);
    for p in points {
        let p = xyz(p);
        for a in 0..3 {
            assert!(p[a] > lo[a] - h && p[a] < hi[a] + h);
        }
    }
    // The Baxter arm's workspace is a few cubic metres.
    let volume = v["volume"].as_f64().unwrap();
    assert!(volume > 2.5 && volume < 6.0, "{volume}");
}

#[tokio::test]
async fn queries_and_slices_read_the_same_grid() {
    let app = spawn_app().await;
    let robot = Robot::embedded();
    let arm = &robot.left;
    let reachable = hand_pose(arm.chain(KinematicModel::Urdf), &arm.mid_range()).translation;
    let body = json!({"samples": 200000, "seed": 1,
        "query": [{"x": reachable.x, "y": reachable.y, "z": reachable.z}, {"x": 5.0, "y": 0.0, "z": 0.0},
                  {"x": -1.0, "y": -2.0, "z": 0.3}],
        "slices": [{"axis": "z", "value": reachable.z}, {"axis": "x", "value": 0.4}, {"axis": "y", "value": 9.0}]});
    let (status, v) = app.post("/workspace", &body).await;
    assert_eq!(status, 200, "{v}");
    let q = v["query"].as_array().unwrap();
    assert_eq!(q[0]["reachable"], true);
    assert_eq!(q[1]["reachable"], false);
    assert_eq!(q[2]["reachable"], false);
    let s = &v["slices"][0];
    assert_eq!((s["u_axis"].as_str(), s["v_axis"].as_str()), (Some("x"), Some("y")));
    let h = s["resolution"].as_f64().unwrap();
    let layer = [s["layer"][0].as_f64().unwrap(), s["layer"][1].as_f64().unwrap()];
    assert!(layer[0] <= reachable.z && reachable.z < layer[1]);
    let col = ((reachable.x - s["u_min"].as_f64().unwrap()) / h).floor() as usize;
    let row = ((reachable.y - s["v_min"].as_f64().unwrap()) / h).floor() as usize;
    assert_eq!(s["occupancy"][row][col], 1, "the slice agrees with the query");
    let ones: u64 = s["occupancy"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|r| r.as_array().unwrap())
        .map(|c| c.as_u64().unwrap())
        .sum();
    assert_eq!(ones, s["occupied"].as_u64().unwrap());
    assert!(ones > 100);
    assert_eq!(v["slices"][1]["u_axis"], "y");
    assert_eq!(v["slices"][1]["v_axis"], "z");
    assert_eq!(v["slices"][2]["occupancy"], json!([]), "a plane outside the grid gives an empty slice");
}

#[tokio::test]
async fn fixed_joints_and_ranges_shrink_the_workspace() {
    let app = spawn_app().await;
    let (_, full) = app.post("/workspace", &json!({"samples": 60000, "seed": 2})).await;
    let (status, part) = app
        .post(
            "/workspace",
            &json!({"samples": 60000, "seed": 2, "angle_unit": "deg", "fixed": {"e0": 0, "left_w2": 10},
                    "ranges": {"s0": [-20, 20], "e1": [30, 90]}}),
        )
        .await;
    assert_eq!(status, 200, "{part}");
    assert_eq!(part["units"]["angle"], "deg");
    assert_eq!(part["joint_ranges"]["e0"], json!([0.0, 0.0]));
    assert_eq!(part["joint_ranges"]["w2"], json!([10.0, 10.0]));
    assert_eq!(part["joint_ranges"]["s0"], json!([-20.0, 20.0]));
    assert!(part["volume"].as_f64().unwrap() < 0.5 * full["volume"].as_f64().unwrap());
    // With every joint fixed there is one position: the FK of that vector.
    let q = [0.1, -0.4, 0.2, 1.0, -0.3, 0.7, 0.5];
    let (status, one) = app.post("/workspace", &json!({"samples": 100, "fixed": q, "arm": "right"})).await;
    assert_eq!(status, 200, "{one}");
    let robot = Robot::embedded();
    let p = hand_pose(robot.right.chain(KinematicModel::Urdf), &q).translation;
    let (lo, hi) = (xyz(&one["bounding_box"]["min"]), xyz(&one["bounding_box"]["max"]));
    for a in 0..3 {
        assert!((lo[a] - p[a]).abs() < 1e-12 && (hi[a] - p[a]).abs() < 1e-12);
    }
    assert_eq!(one["voxels"]["occupied"], 1);
}

#[tokio::test]
async fn frames_and_tools_move_the_positions() {
    let app = spawn_app().await;
    let robot = Robot::embedded();
    let arm = &robot.left;
    let q = [0.3, -0.2, 0.1, 0.9, 0.2, 0.4, -0.6];
    let tool =
        json!({"position": {"x": 0.0, "y": 0.0, "z": 0.1}, "rpy": {"roll": 0.0, "pitch": 0.0, "yaw": 0.0}});
    for (frame, f) in [("base", Frame::Base), ("arm_mount", Frame::ArmMount), ("shoulder", Frame::Shoulder)] {
        let (status, v) =
            app.post("/workspace", &json!({"samples": 10, "fixed": q, "frame": frame, "tool": tool})).await;
        assert_eq!(status, 200, "{v}");
        assert_eq!(v["frame"], frame);
        let x_base_frame = arm.x_base_frame(f);
        let x_base_hand = hand_pose(arm.chain(KinematicModel::Urdf), &q);
        let p_base_tool = x_base_hand.transform_point(&baxter_kinematics::math::Vec3::new(0.0, 0.0, 0.1));
        let want = x_base_frame.inverse().transform_point(&p_base_tool);
        let got = xyz(&v["bounding_box"]["min"]);
        for a in 0..3 {
            assert!((got[a] - want[a]).abs() < 1e-12, "{frame}: {got:?} vs {want:?}");
        }
    }
}

#[tokio::test]
async fn svg_by_field_and_by_accept_is_xml_of_the_asked_size() {
    let app = spawn_app().await;
    let body = json!({"samples": 30000, "seed": 9, "format": "svg", "width": 1000, "height": 450});
    let (status, ct, svg) = post_raw(&app, &body, None).await;
    assert_eq!(status, 200);
    assert_eq!(ct, "image/svg+xml");
    let text = String::from_utf8(svg.clone()).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    assert_eq!(doc.root_element().attribute("width"), Some("1000"));
    assert_eq!(doc.root_element().attribute("height"), Some("450"));
    assert!(text.contains("Baxter left arm: reachable workspace, 30,000 samples"));
    let (_, _, again) = post_raw(&app, &body, None).await;
    assert_eq!(svg, again, "figures are deterministic too");
    let mut by_accept = body.clone();
    by_accept.as_object_mut().unwrap().remove("format");
    let (status, ct, svg2) = post_raw(&app, &by_accept, Some("image/svg+xml")).await;
    assert_eq!((status, ct.as_str()), (200, "image/svg+xml"));
    assert_eq!(svg, svg2);
}

#[tokio::test]
async fn png_by_accept_decodes_to_the_asked_size() {
    let app = spawn_app().await;
    let body = json!({"samples": 30000, "arm": "right", "width": 800, "height": 360});
    let (status, ct, png_bytes) = post_raw(&app, &body, Some("image/png")).await;
    assert_eq!(status, 200);
    assert_eq!(ct, "image/png");
    let decoder = png::Decoder::new(std::io::Cursor::new(png_bytes));
    let mut reader = decoder.read_info().expect("a PNG header");
    let mut pixels = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut pixels).expect("PNG data");
    assert_eq!((info.width, info.height), (800, 360));
    // "format" wins over Accept.
    let mut json_body = body.clone();
    json_body["format"] = json!("json");
    let (status, ct, _) = post_raw(&app, &json_body, Some("image/png")).await;
    assert_eq!((status, ct.as_str()), (200, "application/json"));
    // An Accept with nothing this endpoint can give is a 406 problem.
    let (status, ct, problem) = post_raw(&app, &body, Some("text/html")).await;
    assert_eq!((status, ct.as_str()), (406, "application/problem+json"));
    let problem: Value = serde_json::from_slice(&problem).unwrap();
    assert_eq!(problem["status"], 406);
}

#[tokio::test]
async fn caps_and_invalid_options_are_422s_with_pointers() {
    let app = spawn_app().await;
    let cases = [
        (json!({"samples": 10_000_001u64}), "/samples"),
        (json!({"samples": 0}), "/samples"),
        (json!({"samples": 1.5}), "/samples"),
        (json!({"samples": "many"}), "/samples"),
        (json!({"seed": -1}), "/seed"),
        (json!({"resolution": 0.001}), "/resolution"),
        (json!({"resolution": 2.0}), "/resolution"),
        (json!({"max_points": 100_001}), "/max_points"),
        (json!({"timeout_ms": 0}), "/timeout_ms"),
        (json!({"timeout_ms": 600_000}), "/timeout_ms"),
        (json!({"width": 10}), "/width"),
        (json!({"ranges": {"e1": [1.0, 0.5]}}), "/ranges/e1"),
        (json!({"ranges": {"e1": [0.0, 9.0]}}), "/ranges/e1"),
        (json!({"ranges": {"e1": [0.0]}}), "/ranges/e1"),
        (json!({"ranges": {"elbow": [0.0, 1.0]}}), "/ranges/elbow"),
        (json!({"ranges": {"right_e1": [0.0, 1.0]}}), "/ranges/right_e1"),
        (json!({"ranges": [0, 1]}), "/ranges"),
        (json!({"fixed": {"e1": 9.0}}), "/fixed/e1"),
        (json!({"fixed": {"e1": 1.0}, "ranges": {"e1": [0.0, 1.0]}}), "/fixed/e1"),
        (json!({"fixed": [0, 0, 0]}), "/fixed"),
        (json!({"tool": {"position": {"x": 0, "y": 0, "z": 0}}}), "/tool"),
        (json!({"slices": [{"axis": "w", "value": 0.0}]}), "/slices/0/axis"),
        (json!({"format": "gif"}), "/format"),
        (json!({"points": 3}), ""),
    ];
    for (body, pointer) in cases {
        let (status, v) = app.post("/workspace", &body).await;
        assert_problem(status, &v, 422, if pointer.is_empty() { None } else { Some(pointer) });
    }
    // Outside the limits is allowed when asked for.
    let (status, v) = app
        .post("/workspace", &json!({"samples": 1000, "check_limits": false, "ranges": {"e1": [0.0, 3.5]}}))
        .await;
    assert_eq!(status, 200, "{v}");
    // An integral float is an integer.
    let (status, v) = app.post("/workspace", &json!({"samples": 2e3})).await;
    assert_eq!(status, 200, "{v}");
    assert_eq!(v["samples"], 2000);
}

#[tokio::test]
async fn a_tiny_budget_stops_early_and_says_so() {
    let app = spawn_app().await;
    let (status, v) = app.post("/workspace", &json!({"samples": 10_000_000u64, "timeout_ms": 1})).await;
    assert_eq!(status, 200, "{v}");
    assert_eq!(v["status"], "timeout");
    assert_eq!(v["samples_requested"], 10_000_000u64);
    assert!(v["samples"].as_u64().unwrap() < 10_000_000);
}
