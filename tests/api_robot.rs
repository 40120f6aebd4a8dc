//! `GET /robot`, `/healthz` and `/readyz` through HTTP, against the reference vectors.

mod common;

use common::*;
use serde_json::json;

#[tokio::test]
async fn robot_publishes_limits_frames_masses_and_both_dh_tables() {
    let app = spawn_app().await;
    let (status, body) = app.get("/robot").await;
    assert_eq!(status, 200);
    let reference = arm_reference("left");
    let joints = body["arms"]["left"]["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 7);
    for (j, b) in joints.iter().zip(reference["model"]["bodies"].as_array().unwrap()) {
        assert_eq!(j["full_name"], b["joint"]);
        assert_eq!(j["lower"], b["lower"]);
        assert_eq!(j["upper"], b["upper"]);
        assert_eq!(j["velocity"], b["velocity_limit"]);
        assert_eq!(j["effort"], b["effort_limit"]);
    }
    let total = body["arms"]["left"]["total_mass"].as_f64().unwrap();
    assert!((total - reference["model"]["total_moving_mass"].as_f64().unwrap()).abs() < 1e-9);
    let paper = body["dh"]["paper"].as_array().unwrap();
    let exact = body["dh"]["exact"].as_array().unwrap();
    assert_eq!(paper[2]["d"], 0.36435);
    assert!((exact[2]["d"].as_f64().unwrap() - 0.36442).abs() < 1e-15);
    assert_eq!(paper[1]["theta_offset"], std::f64::consts::FRAC_PI_2);
    let alphas: Vec<f64> = paper.iter().map(|r| r["alpha"].as_f64().unwrap().to_degrees().round()).collect();
    assert_eq!(alphas, [-90.0, 90.0, -90.0, 90.0, -90.0, 90.0, 0.0]);
    assert_eq!(body["arms"]["right"]["joints"][0]["full_name"], "right_s0");
}

#[tokio::test]
async fn health_and_readiness() {
    let app = spawn_app().await;
    assert_eq!(app.get("/healthz").await, (200, json!({"status": "ok"})));
    assert_eq!(app.get("/readyz").await, (200, json!({"status": "ok"})));
}

/// `GET /robot` lists the collision model: every URDF `<collision>` element at its URDF origin,
/// and the pairs never checked, which with the checked ones make up every pair of links.
#[tokio::test]
async fn robot_lists_each_links_collision_shapes_and_the_pairs_never_checked() {
    let app = spawn_app().await;
    let (status, body) = app.get("/robot").await;
    assert_eq!(status, 200);
    let c = &body["collision"];
    let links = c["links"].as_array().unwrap();
    let urdf = urdf_rs::read_from_string(baxter_kinematics::model::EMBEDDED_URDF).unwrap();
    let with_geometry: Vec<&urdf_rs::Link> = urdf.links.iter().filter(|l| !l.collision.is_empty()).collect();
    assert_eq!(links.len(), with_geometry.len());
    let mut placed_at_origin = 0;
    for (out, link) in links.iter().zip(&with_geometry) {
        assert_eq!(out["name"], link.name.as_str());
        let shapes = out["shapes"].as_array().unwrap();
        assert_eq!(shapes.len(), link.collision.len(), "{}", link.name);
        for (s, c) in shapes.iter().zip(&link.collision) {
            match &c.geometry {
                urdf_rs::Geometry::Cylinder { radius, length } => {
                    assert_eq!(
                        (s["shape"].as_str(), s["radius"].as_f64(), s["length"].as_f64()),
                        (Some("cylinder"), Some(*radius), Some(*length))
                    )
                }
                urdf_rs::Geometry::Sphere { radius } => {
                    assert_eq!((s["shape"].as_str(), s["radius"].as_f64()), (Some("sphere"), Some(*radius)))
                }
                urdf_rs::Geometry::Box { size } => {
                    assert_eq!(s["shape"], "box");
                    assert_eq!(
                        [&s["size"]["x"], &s["size"]["y"], &s["size"]["z"]].map(|v| v.as_f64().unwrap()),
                        size.0
                    );
                }
                urdf_rs::Geometry::Mesh { filename, .. } => {
                    assert_eq!(
                        (s["shape"].as_str(), s["mesh"].as_str()),
                        (Some("mesh"), Some(filename.as_str()))
                    );
                    assert!(s["pieces"].as_u64().unwrap() >= 1);
                }
                other => panic!("unexpected geometry {other:?}"),
            }
        }
        // An arm joint's child link is placed in that joint's frame: its shapes sit at the URDF
        // origins exactly.
        let child_of = urdf.joints.iter().find(|j| j.child.link == link.name).map(|j| j.name.as_str());
        if child_of == out["frame"].as_str() {
            let p = &shapes[0]["pose"]["position"];
            let xyz = link.collision[0].origin.xyz.0;
            for (k, axis) in ["x", "y", "z"].iter().enumerate() {
                assert!((p[axis].as_f64().unwrap() - xyz[k]).abs() < 1e-12, "{} {axis}", link.name);
            }
            placed_at_origin += 1;
        }
    }
    assert!(placed_at_origin >= 14, "both arms' joint links: {placed_at_origin}");
    let frames: Vec<&str> = links.iter().map(|l| l["frame"].as_str().unwrap()).collect();
    assert!(frames.contains(&"left_w2") && frames.contains(&"right_s0") && frames.contains(&"head"));
    let n = links.len();
    let disabled = c["disabled_pairs"].as_array().unwrap();
    assert_eq!(c["checked_pairs"], 385);
    let names: std::collections::HashSet<&str> = links.iter().map(|l| l["name"].as_str().unwrap()).collect();
    let among: Vec<&serde_json::Value> = disabled
        .iter()
        .filter(|d| names.contains(d["a"].as_str().unwrap()) && names.contains(d["b"].as_str().unwrap()))
        .collect();
    assert_eq!(385 + among.len(), n * (n - 1) / 2, "checked + disabled = every pair of links");
    assert!(disabled.iter().any(|d| d["reason"] == "rigid"));
    assert!(disabled.iter().any(|d| d["reason"] == "Adjacent"));
}
