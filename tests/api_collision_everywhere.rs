//! Collision answers wired into more of the API, through HTTP: the yes/no batch of
//! `POST /collision` (`first_contact_only`), checked against the full answer of every pair.

mod common;

use common::*;
use serde_json::{Value, json};

/// Configurations of both arms spread over the joint limits (a fixed low-discrepancy sequence).
fn configurations(robot: &Value, n: usize) -> Vec<Value> {
    let limits = |side: &str| -> Vec<(f64, f64)> {
        robot["arms"][side]["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|j| (j["lower"].as_f64().unwrap(), j["upper"].as_f64().unwrap()))
            .collect()
    };
    let (left, right) = (limits("left"), limits("right"));
    (0..n)
        .map(|i| {
            let q = |l: &[(f64, f64)], o: usize| -> Vec<f64> {
                l.iter()
                    .enumerate()
                    .map(|(k, (lo, hi))| {
                        lo + (hi - lo) * (((i * 7 + k + o) as f64 * 0.754_877_666_2).fract())
                    })
                    .collect()
            };
            json!({"left": q(&left, 0), "right": q(&right, 3)})
        })
        .collect()
}

#[tokio::test]
async fn first_contact_only_answers_yes_or_no_as_the_full_check_does() {
    let app = spawn_app().await;
    let (_, robot) = app.get("/robot").await;
    let configs = configurations(&robot, 300);
    let (status, full) = app.post("/collision", &json!({"configurations": configs})).await;
    assert_eq!(status, 200, "{full}");
    let (status, fast) =
        app.post("/collision", &json!({"configurations": configs, "first_contact_only": true})).await;
    assert_eq!(status, 200, "{fast}");
    let (full, fast) = (full["results"].as_array().unwrap(), fast["results"].as_array().unwrap());
    assert_eq!(fast.len(), configs.len());
    let mut hits = 0;
    for (i, (a, b)) in full.iter().zip(fast).enumerate() {
        assert_eq!(b["in_collision"], a["in_collision"], "configuration {i}");
        assert_eq!(
            a["in_collision"].as_bool().unwrap(),
            !a["colliding"].as_array().unwrap().is_empty(),
            "configuration {i}"
        );
        assert_eq!(b["colliding"], json!([]), "configuration {i}: no pairs listed");
        assert!(b.get("min_distance").is_none());
        hits += a["in_collision"].as_bool().unwrap() as usize;
    }
    assert!(hits > 30 && hits < configs.len() - 30, "{hits} of {} collide", configs.len());
    // One configuration: the tucked pose collides, the untucked one (an empty object) does not.
    let tucked = json!({"left": [-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0], "right": [1.0, -2.07, -3.0, 2.55, 0.0, 0.01, 0.0]});
    let (status, one) = app.post("/collision", &json!({"joints": tucked, "first_contact_only": true})).await;
    assert_eq!(status, 200, "{one}");
    assert_eq!(one["in_collision"], true);
    let (_, one) = app.post("/collision", &json!({"joints": {}, "first_contact_only": true})).await;
    assert_eq!(one["in_collision"], false);
    // An obstacle at the hand counts too.
    let (_, one) = app
        .post(
            "/collision",
            &json!({"joints": {}, "first_contact_only": true, "padding": 0.0,
                    "obstacles": [{"name": "wall", "shape": "plane", "normal": {"x": 0, "y": 0, "z": 1}, "offset": 0.5}]}),
        )
        .await;
    assert_eq!(one["in_collision"], true, "a half-space z <= 0.5 m holds the whole arm: {one}");
}

#[tokio::test]
async fn first_contact_only_with_distances_is_refused_at_its_pointer() {
    let app = spawn_app().await;
    let (status, body) =
        app.post("/collision", &json!({"joints": {}, "first_contact_only": true, "distances": true})).await;
    assert_problem(status, &body, 422, Some("/first_contact_only"));
    let (status, body) = app.post("/collision", &json!({"joints": {}, "first_contact_only": "yes"})).await;
    assert_eq!(status, 422, "{body}");
    assert!(body.to_string().contains("first_contact_only"), "{body}");
}

#[tokio::test]
async fn a_collision_free_workspace_rejects_samples_and_loses_what_is_under_a_table() {
    let app = spawn_app().await;
    let base = json!({"arm": "left", "samples": 20000, "seed": 3, "max_points": 100000});
    let (status, plain) = app.post("/workspace", &base).await;
    assert_eq!(status, 200, "{plain}");
    assert!(plain.get("rejected_samples").is_none());
    // The lowest point the hand reaches in empty space.
    let lowest = plain["points"]
        .as_array()
        .unwrap()
        .iter()
        .min_by(|a, b| a["z"].as_f64().unwrap().total_cmp(&b["z"].as_f64().unwrap()))
        .unwrap()
        .clone();
    let z_low = lowest["z"].as_f64().unwrap();
    // A table 0.3 m above that point: every sample with the hand (and so the gripper) below it
    // collides.
    let offset = z_low + 0.3;
    let mut body = base.clone();
    body["collision_free"] = json!(true);
    body["query"] = json!([lowest]);
    body["obstacles"] =
        json!([{"name": "table", "shape": "plane", "normal": {"x": 0, "y": 0, "z": 1}, "offset": offset}]);
    let (status, free) = app.post("/workspace", &body).await;
    assert_eq!(status, 200, "{free}");
    let rejected = free["rejected_samples"].as_u64().unwrap();
    assert!(rejected > 1000 && rejected < 20000, "{rejected}");
    assert_eq!(free["samples"], 20000, "the drawn samples, kept or not");
    assert!(free["volume"].as_f64().unwrap() < plain["volume"].as_f64().unwrap());
    assert_eq!(free["query"][0]["reachable"], false, "under the table: {}", free["query"]);
    // No kept voxel is wholly under the table (a voxel centre is within half an edge of a kept
    // hand position, and a kept hand is above the table).
    for p in free["points"].as_array().unwrap() {
        assert!(p["z"].as_f64().unwrap() > offset - 0.026, "{p} under the table at {offset}");
    }
    // Without the table, the robot's own body rejects samples too.
    let (status, body_only) = app
        .post("/workspace", &json!({"arm": "left", "samples": 20000, "seed": 3, "collision_free": true}))
        .await;
    assert_eq!(status, 200, "{body_only}");
    let own = body_only["rejected_samples"].as_u64().unwrap();
    assert!(own > 100 && own < rejected, "{own} rejected by the robot alone, {rejected} with the table");
    // The figure: the free-space workspace of every sample above the collision-free one, each a
    // row of three embedded density maps, the rows headed by their counts.
    let mut svg = json!({"arm": "left", "samples": 20000, "seed": 3, "format": "svg"});
    let plain_svg = post_text(&app, "/workspace", svg.to_string()).await;
    svg["collision_free"] = json!(true);
    let free_svg = post_text(&app, "/workspace", svg.to_string()).await;
    assert_eq!((plain_svg.status, free_svg.status), (200, 200));
    assert_eq!(free_svg.content_type, "image/svg+xml");
    let figure = |text: &str| -> (Option<String>, Vec<String>, usize) {
        let doc = roxmltree::Document::parse(text).expect("well-formed SVG");
        let texts = doc
            .descendants()
            .filter(|n| n.is_text())
            .filter_map(|n| n.text())
            .map(|t| t.trim().to_string())
            .collect();
        let images = doc.descendants().filter(|n| n.has_tag_name("image")).count();
        (doc.root_element().attribute("height").map(str::to_string), texts, images)
    };
    let (plain_h, plain_texts, plain_images) = figure(plain_svg.body.as_str().unwrap());
    let (free_h, free_texts, free_images) = figure(free_svg.body.as_str().unwrap());
    assert_eq!((plain_h.as_deref(), plain_images), (Some("600"), 3));
    assert_eq!((free_h.as_deref(), free_images), (Some("1050"), 6), "two rows at the two-row default");
    let thousands = |n: u64| {
        let d = n.to_string();
        let mut out = String::new();
        for (i, c) in d.chars().enumerate() {
            if i > 0 && (d.len() - i) % 3 == 0 {
                out.push(',');
            }
            out.push(c);
        }
        out
    };
    let kept = 20000 - own;
    for want in [
        format!("Baxter left arm: collision-free workspace, {} samples of 20,000 drawn", thousands(kept)),
        "free space: all 20,000 samples, collision ignored".to_string(),
        format!("collision-free: {} samples kept, {} in collision left out", thousands(kept), thousands(own)),
    ] {
        assert!(free_texts.contains(&want), "{want:?} not in {free_texts:?}");
    }
    assert_eq!(free_texts.iter().filter(|t| *t == "top view (x–y)").count(), 2);
    assert!(plain_texts.contains(&"Baxter left arm: reachable workspace, 20,000 samples".to_string()));
    assert!(!plain_texts.iter().any(|t| t.starts_with("free space")), "one row without collision_free");
    // The PNG of the same figure at its default size.
    svg["format"] = json!("png");
    let png_answer = app.client.post(app.url("/workspace")).json(&svg).send().await.unwrap();
    assert_eq!(png_answer.status(), 200);
    let bytes = png_answer.bytes().await.unwrap();
    let info = png::Decoder::new(std::io::Cursor::new(bytes)).read_info().unwrap().info().clone();
    assert_eq!((info.width, info.height), (3000, 2100));
}

#[tokio::test]
async fn bad_collision_options_of_the_workspace_are_a_422_naming_the_field() {
    let app = spawn_app().await;
    let on = |extra: Value| {
        let mut b = json!({"arm": "left", "samples": 100, "collision_free": true});
        for (k, v) in extra.as_object().unwrap() {
            b[k] = v.clone();
        }
        b
    };
    for (body, pointer) in [
        (on(json!({"obstacles": [{"name": "x", "shape": "cone", "radius": 1}]})), "/obstacles/0/shape"),
        (on(json!({"obstacles": [{"name": "x", "shape": "sphere", "radius": 0}]})), "/obstacles/0/radius"),
        (
            on(json!({"obstacles": [{"name": "x", "shape": "box", "size": {"x": 0.1, "y": 0, "z": 0.1}}]})),
            "/obstacles/0/size/y",
        ),
        (
            on(json!({"obstacles": [{"name": "x", "shape": "plane", "normal": {"x": 0, "y": 0, "z": 0}}]})),
            "/obstacles/0/normal",
        ),
        (
            on(
                json!({"obstacles": (0..65).map(|i| json!({"name": format!("o{i}"), "shape": "sphere", "radius": 0.1})).collect::<Vec<_>>()}),
            ),
            "/obstacles",
        ),
        (on(json!({"padding": -1})), "/padding"),
        (on(json!({"other_arm": [0, 0, 0, 0, 0, 0, 9]})), "/other_arm/6"),
        (
            json!({"arm": "left", "samples": 100, "obstacles": [{"name": "x", "shape": "sphere", "radius": 0.1}]}),
            "/obstacles",
        ),
        (json!({"arm": "left", "samples": 100, "padding": 0.01}), "/padding"),
    ] {
        let (status, problem) = app.post("/workspace", &body).await;
        assert_problem(status, &problem, 422, Some(pointer));
    }
}

const TUCKED_LEFT: [f64; 7] = [-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0];
const UNTUCKED_LEFT: [f64; 7] = [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.50];

async fn hand_target(app: &TestApp, q: &[f64; 7]) -> Value {
    let (status, fk) = app.post("/fk", &json!({"arm": "left", "joints": q})).await;
    assert_eq!(status, 200, "{fk}");
    json!({"position": fk["pose"]["position"], "orientation": fk["pose"]["orientation"]})
}

async fn collides(app: &TestApp, left: &Value, obstacles: &Value) -> bool {
    let (status, c) =
        app.post("/collision", &json!({"joints": {"left": left}, "obstacles": obstacles})).await;
    assert_eq!(status, 200, "{c}");
    c["in_collision"].as_bool().unwrap()
}

fn joints_of(solution: &Value) -> Value {
    solution["joints"].clone()
}

#[tokio::test]
async fn ik_avoiding_collisions_returns_a_free_solution_where_the_unaware_one_collides() {
    let app = spawn_app().await;
    // The tucked hand's position, seeded at the tucked pose: the unaware solver stays there, in
    // collision with the head spheres.
    let target = hand_target(&app, &TUCKED_LEFT).await;
    let base =
        json!({"arm": "left", "target": target, "mode": "position", "seed": TUCKED_LEFT, "timeout_ms": 1000});
    let (status, unaware) = app.post("/ik", &base).await;
    assert_eq!(status, 200, "{unaware}");
    assert_eq!(unaware["status"], "solved", "{unaware}");
    assert!(collides(&app, &joints_of(&unaware["solutions"][0]), &json!([])).await);
    let mut aware = base.clone();
    aware["avoid_collisions"] = json!(true);
    let (status, free) = app.post("/ik", &aware).await;
    assert_eq!(status, 200, "{free}");
    assert_eq!(free["status"], "solved", "{free}");
    assert!(free["rejected_solutions"].as_u64().unwrap() >= 1, "{free}");
    let q = joints_of(&free["solutions"][0]);
    assert!(!collides(&app, &q, &json!([])).await, "the returned solution is free: {q}");
    assert!(free["solutions"][0]["position_error"].as_f64().unwrap() < 1e-5);
    // A clearance keeps every pair at least that far apart.
    aware["clearance"] = json!(0.02);
    let (_, clear) = app.post("/ik", &aware).await;
    assert_eq!(clear["status"], "solved", "{clear}");
    let (_, d) = app
        .post(
            "/collision",
            &json!({"joints": {"left": joints_of(&clear["solutions"][0])}, "distances": true}),
        )
        .await;
    assert!(d["min_distance"].as_f64().unwrap() >= 0.02 - 1e-9, "{}", d["min_distance"]);
}

#[tokio::test]
async fn ik_whose_every_solution_collides_says_collision_with_the_pairs() {
    let app = spawn_app().await;
    let target = hand_target(&app, &UNTUCKED_LEFT).await;
    // A ball around the target: every hand there is inside it.
    let ball = json!([{"name": "ball", "shape": "sphere", "radius": 0.15, "pose": {"position": target["position"]}}]);
    let body = json!({"arm": "left", "target": target, "avoid_collisions": true, "obstacles": ball, "timeout_ms": 1000});
    let (status, r) = app.post("/ik", &body).await;
    assert_eq!(status, 200, "{r}");
    assert_eq!(r["status"], "no_solution", "{r}");
    assert_eq!(r["reason"], "collision", "{r}");
    assert_eq!(r["solutions"], json!([]));
    let pairs = r["colliding"].as_array().unwrap();
    assert!(pairs.iter().any(|p| p["a"] == "ball" || p["b"] == "ball"), "{r}");
    assert!(collides(&app, &r["closest"]["joints"], &ball).await, "the closest one reported collides");
    // Without the ball the same request is solved.
    let (_, ok) = app.post("/ik", &json!({"arm": "left", "target": target, "avoid_collisions": true})).await;
    assert_eq!(ok["status"], "solved", "{ok}");
    assert!(ok.get("reason").is_none());
}

#[tokio::test]
async fn bad_collision_options_of_ik_are_a_422_naming_the_field() {
    let app = spawn_app().await;
    let target = hand_target(&app, &UNTUCKED_LEFT).await;
    let on = |extra: Value| {
        let mut b = json!({"arm": "left", "target": target, "avoid_collisions": true});
        for (k, v) in extra.as_object().unwrap() {
            b[k] = v.clone();
        }
        b
    };
    for (body, pointer) in [
        (on(json!({"obstacles": [{"name": "x", "shape": "cone", "radius": 1}]})), "/obstacles/0/shape"),
        (
            on(json!({"obstacles": [{"name": "x", "shape": "capsule", "radius": 0.1, "length": -1}]})),
            "/obstacles/0/length",
        ),
        (
            on(json!({"obstacles": [{"name": "x", "shape": "plane", "normal": {"x": 0, "y": 0, "z": 0}}]})),
            "/obstacles/0/normal",
        ),
        (
            on(
                json!({"obstacles": (0..65).map(|i| json!({"name": format!("o{i}"), "shape": "sphere", "radius": 0.1})).collect::<Vec<_>>()}),
            ),
            "/obstacles",
        ),
        (on(json!({"clearance": -0.1})), "/clearance"),
        (on(json!({"other_arm": [0, 0, 0, 0, 0, 0, 9]})), "/other_arm/6"),
        (on(json!({"method": "geometric"})), "/avoid_collisions"),
        (json!({"arm": "left", "target": target, "clearance": 0.01}), "/clearance"),
        (
            json!({"arm": "left", "target": target, "obstacles": [{"name": "x", "shape": "sphere", "radius": 0.1}]}),
            "/obstacles",
        ),
    ] {
        let (status, problem) = app.post("/ik", &body).await;
        assert_problem(status, &problem, 422, Some(pointer));
    }
}
