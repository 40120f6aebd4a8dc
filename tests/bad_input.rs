//! The bad-input catalogue: every kind of malformed, hostile or out-of-range request, on every
//! endpoint, gets the right 4xx `application/problem+json` answer, and the server keeps answering.
//!
//! Two layers:
//!
//! - **body-level cases** (broken JSON, invalid UTF-8, deep nesting, 10 MB bodies, wrong content
//!   types, wrong JSON types, unknown and duplicate fields) run against *every* `POST` operation of
//!   the OpenAPI document, so a new endpoint is covered the moment it is routed;
//! - **field-level cases** (joint vectors, batches, options) come from [`ENDPOINTS`]: one row per
//!   endpoint with a valid request, where its joint vectors and batch are, and its options with
//!   out-of-range values. Adding an endpoint is adding a row; rows of routes that do not exist
//!   (yet) are skipped, and a test fails when a routed `POST` endpoint has no row.

mod common;

use baxter_kinematics::api::ServiceLimits;
use common::*;
use serde_json::{Value, json};

/// The batch cap of the catalogue's server (small, so a "huge" batch is cheap to send).
const MAX_BATCH: usize = 50;

/// Where an endpoint takes its batch.
struct Batch {
    /// The single-problem field the batch replaces (`joints`, `target`).
    single: &'static str,
    /// Other single-problem fields that move into the batch items (`joint_velocities`).
    also: &'static [&'static str],
    /// The batch field (`configurations`, `targets`).
    field: &'static str,
    /// A valid batch item (JSON).
    item: &'static str,
    /// Pointer of a joint vector inside an item (`""`: the item is the joint vector), if any.
    item_joints: Option<&'static str>,
}

/// One endpoint of the catalogue.
struct Endpoint {
    /// The route.
    path: &'static str,
    /// A valid single-problem request (JSON).
    valid: &'static str,
    /// Pointers of the joint vectors (positions) in `valid`.
    joints: &'static [&'static str],
    /// The batch form.
    batch: Option<Batch>,
    /// Options set to out-of-range values: (pointer, JSON value); each must be a 422 whose error
    /// points at (or below) the pointer.
    bad_options: &'static [(&'static str, &'static str)],
}

/// A joint object nested 5,000 deep.
static DEEP_JOINTS: std::sync::LazyLock<String> =
    std::sync::LazyLock::new(|| format!("{}0{}", "{\"s0\": ".repeat(5000), "}".repeat(5000)));

const Q: &str = "[0, -0.5, 0, 1, 0, 0.5, 0]";

/// A valid request of one joint vector `Q` (as `joints`).
const JOINTS_Q: &str = r#"{"joints": [0, -0.5, 0, 1, 0, 0.5, 0]}"#;

/// A batch of joint vectors `Q` (as `configurations`) replacing `joints`.
const CONFIGURATIONS_OF_Q: Batch =
    Batch { single: "joints", also: &[], field: "configurations", item: Q, item_joints: Some("") };

/// Options every compute endpoint shares.
macro_rules! common_bad_options {
    ($($extra:expr),* $(,)?) => {
        &[
            ("/arm", "\"middle\""),
            ("/arm", "null"),
            ("/arm", "1"),
            ("/frame", "\"world\""),
            ("/model", "\"mdh\""),
            ("/angle_unit", "\"grad\""),
            ("/angle_unit", "\"RAD\""),
            ("/check_limits", "\"yes\""),
            ("/check_limits", "0"),
            ("/tool", "{\"position\": {\"x\": 0, \"y\": 0, \"z\": 0}}"),
            ("/tool", "{\"position\": {\"x\": 0, \"y\": 0, \"z\": 0}, \"orientation\": {\"x\": 0, \"y\": 0, \"z\": 0, \"w\": 2}}"),
            ("/tool", "{\"position\": {\"x\": 0, \"y\": 0, \"z\": 0}, \"rotation\": [[2, 0, 0], [0, 1, 0], [0, 0, 1]]}"),
            ("/tool", "{\"position\": {\"x\": \"0\", \"y\": 0, \"z\": 0}, \"rpy\": {\"roll\": 0, \"pitch\": 0, \"yaw\": 0}}"),
            ("/tool", "[0, 0, 0]"),
            $($extra),*
        ]
    };
}

/// The catalogue's endpoints. Rows for routes the server does not have are skipped.
const ENDPOINTS: &[Endpoint] = &[
    Endpoint {
        path: "/fk",
        valid: JOINTS_Q,
        joints: &["/joints"],
        batch: Some(CONFIGURATIONS_OF_Q),
        bad_options: common_bad_options![
            ("/links", "\"yes\""),
            ("/links", "null"),
            // A tool keyed by arm goes with "arm": "both".
            (
                "/tool",
                "{\"left\": {\"position\": {\"x\": 0.6, \"y\": 0.3, \"z\": 0.2}, \"rpy\": {\"roll\": 0, \"pitch\": 0, \"yaw\": 0}}}"
            ),
        ],
    },
    Endpoint {
        path: "/collision",
        valid: r#"{"joints": {"left": [0, -0.5, 0, 1, 0, 0.5, 0]}}"#,
        joints: &["/joints/left"],
        batch: Some(Batch {
            single: "joints",
            also: &[],
            field: "configurations",
            item: r#"{"left": [0, -0.5, 0, 1, 0, 0.5, 0]}"#,
            item_joints: Some("/left"),
        }),
        bad_options: common_bad_options![
            // The whole robot, in the base frame, with the URDF's geometry and no tool.
            ("/arm", "\"left\""),
            ("/arm", "\"right\""),
            ("/frame", "\"base\""),
            ("/model", "\"urdf\""),
            (
                "/tool",
                "{\"position\": {\"x\": 0, \"y\": 0, \"z\": 0.1}, \"rpy\": {\"roll\": 0, \"pitch\": 0, \"yaw\": 0}}"
            ),
            ("/padding", "-1"),
            ("/distance_threshold", "\"far\""),
            ("/head_pan", "1e300"),
            ("/obstacles", "[{\"name\": \"x\", \"shape\": \"cone\"}]"),
            ("/obstacles", "[{\"name\": \"x\", \"shape\": \"sphere\", \"radius\": -1}]"),
            ("/allowed_pairs", "[[\"torso\", \"nowhere\"]]"),
        ],
    },
    Endpoint {
        path: "/calibrate",
        valid: r#"{"point": {"x": 0, "y": 0, "z": 0.05}, "measurements": [
            {"joints": [0, -0.5, 0, 1, 0, 0.5, 0], "position": {"x": 0.8, "y": 0.3, "z": 0.2}},
            {"joints": [0.3, -0.2, 0.5, 1.2, -0.4, 0.9, 0.2], "position": {"x": 0.7, "y": 0.4, "z": 0.3}},
            {"joints": [-0.4, 0.1, -0.6, 0.8, 0.7, -0.3, 1.0], "position": {"x": 0.6, "y": 0.2, "z": 0.4}},
            {"joints": [0.6, -0.8, 1.0, 1.6, -1.0, 1.2, -0.8], "position": {"x": 0.5, "y": 0.6, "z": 0.1}}]}"#,
        joints: &["/measurements/0/joints", "/measurements/3/joints"],
        batch: None,
        bad_options: common_bad_options![
            ("/arm", "\"both\""),
            ("/frame", "\"shoulder\""),
            ("/point", "{\"x\": 1e6, \"y\": 0, \"z\": 0}"),
            ("/loss", "\"cauchy\""),
            ("/loss_scale", "0.001"),
            ("/holdout", "2"),
            ("/suggest", "0"),
            ("/max_iterations", "1000"),
            ("/measurements", "[]"),
            ("/measurements", "[{\"joints\": [0, 0, 0, 1, 0, 0, 0]}]"),
            ("/parameters", "[\"all\"]"),
            ("/format", "\"gif\""),
        ],
    },
    Endpoint {
        path: "/jacobian",
        valid: JOINTS_Q,
        joints: &["/joints"],
        batch: Some(CONFIGURATIONS_OF_Q),
        bad_options: common_bad_options![
            ("/expressed_in", "\"world\""),
            ("/singular_directions", "1"),
            ("/arm", "\"both\""),
        ],
    },
    Endpoint {
        path: "/velocity",
        valid: r#"{"joints": [0, -0.5, 0, 1, 0, 0.5, 0], "joint_velocities": [0.1, 0, 0, 0, 0, 0, 0]}"#,
        joints: &["/joints"],
        batch: Some(Batch {
            single: "joints",
            also: &["joint_velocities"],
            field: "configurations",
            item: r#"{"joints": [0, -0.5, 0, 1, 0, 0.5, 0], "joint_velocities": [0.1, 0, 0, 0, 0, 0, 0]}"#,
            item_joints: Some("/joints"),
        }),
        bad_options: common_bad_options![
            ("/method", "\"magic\""),
            ("/expressed_in", "\"world\""),
            ("/arm", "\"both\""),
        ],
    },
    Endpoint {
        path: "/dynamics",
        valid: r#"{"joints": [0, -0.5, 0, 1, 0, 0.5, 0], "joint_velocities": [0, 0, 0, 0, 0, 0, 0], "joint_accelerations": [0, 0, 0, 0, 0, 0, 0]}"#,
        joints: &["/joints"],
        batch: None,
        bad_options: &[
            ("/arm", "\"middle\""),
            ("/angle_unit", "\"grad\""),
            ("/gravity", "[0, 0]"),
            ("/gravity", "\"down\""),
            ("/arm", "\"both\""),
        ],
    },
    Endpoint {
        path: "/ik",
        valid: r#"{"target": {"position": {"x": 0.6, "y": 0.3, "z": 0.2}, "rpy": {"roll": 3.14159, "pitch": 0, "yaw": 0}}, "timeout_ms": 50}"#,
        joints: &[],
        batch: Some(Batch {
            single: "target",
            also: &[],
            field: "targets",
            item: r#"{"position": {"x": 0.6, "y": 0.3, "z": 0.2}, "rpy": {"roll": 3.14159, "pitch": 0, "yaw": 0}}"#,
            item_joints: None,
        }),
        bad_options: common_bad_options![
            ("/mode", "\"joints\""),
            ("/method", "\"magic\""),
            // Both-arm fields on a one-arm request.
            (
                "/relative_pose",
                "{\"position\": {\"x\": 0.6, \"y\": 0.3, \"z\": 0.2}, \"rpy\": {\"roll\": 0, \"pitch\": 0, \"yaw\": 0}}"
            ),
            (
                "/target",
                "{\"left\": {\"position\": {\"x\": 0.6, \"y\": 0.3, \"z\": 0.2}, \"rpy\": {\"roll\": 0, \"pitch\": 0, \"yaw\": 0}}}"
            ),
            ("/solutions", "-1"),
            ("/solutions", "\"two\""),
            ("/timeout_ms", "\"soon\""),
            ("/tolerance", "{\"position\": \"tight\"}"),
            ("/seed", "[0, 0, 0]"),
            ("/target", "{\"position\": {\"x\": 0.6, \"y\": 0.3, \"z\": 0.2}}"),
            (
                "/target",
                "{\"position\": {\"x\": 0.6, \"y\": 0.3}, \"rpy\": {\"roll\": 0, \"pitch\": 0, \"yaw\": 0}}"
            ),
        ],
    },
    Endpoint {
        path: "/trajectory",
        valid: r#"{"waypoints": [[0, -0.5, 0, 1, 0, 0.5, 0], [0.2, -0.4, 0.1, 1.2, 0, 0.6, 0.1]]}"#,
        joints: &["/waypoints/1"],
        batch: None,
        bad_options: &[
            ("/arm", "\"middle\""),
            ("/angle_unit", "\"grad\""),
            ("/waypoints", "[]"),
            ("/waypoints", "\"a to b\""),
            ("/profile", "\"magic\""),
            ("/durations", "\"soon\""),
            ("/velocity_scale", "\"fast\""),
            ("/dt", "\"x\""),
            ("/include", "[\"everything\"]"),
            ("/gravity", "[0, 0]"),
        ],
    },
    // Time-optimal timing (issue 14): the same route, its own options.
    Endpoint {
        path: "/trajectory",
        valid: r#"{"profile": "time_optimal", "max_deviation": 0.05, "waypoints": [[0, 0.2, 0, 1, 0, 0.5, 0], [0.2, 0.3, 0.1, 1.2, 0, 0.6, 0.1], [0.4, 0.2, 0.2, 1.0, 0.1, 0.7, 0.2]]}"#,
        joints: &["/waypoints/0", "/waypoints/2"],
        batch: None,
        bad_options: &[
            ("/waypoints", "[[0, 0.2, 0, 1, 0, 0.5, 0]]"),
            ("/max_deviation", "-0.1"),
            ("/max_deviation", "\"wide\""),
            ("/max_deviation", "null"),
            ("/max_acceleration", "0"),
            ("/max_acceleration", "-2"),
            ("/max_acceleration", "[1, 1, 1, 1, 1, 1, 0]"),
            ("/velocity_scale", "0"),
            ("/velocity_scale", "-0.5"),
            ("/durations", "[1, 1]"),
            ("/effort_limits", "\"yes\""),
            ("/format", "\"gif\""),
            ("/start", "[0, 0, 0, 0, 0, 0, 0]"),
            ("/max_linear_speed", "0.1"),
        ],
    },
    // Cartesian paths (issue 14).
    Endpoint {
        path: "/trajectory",
        valid: r#"{"path": "cartesian", "start": [0, -0.55, 0, 0.75, 0, 1.26, 0], "waypoints": [{"position": {"x": 0.6, "y": 0.85, "z": 0.1}, "rpy": {"roll": 3.1, "pitch": 0.1, "yaw": 0.5}}]}"#,
        joints: &["/start"],
        batch: None,
        bad_options: &[
            ("/waypoints", "[]"),
            ("/waypoints/0", "[0, 0, 0, 0, 0, 0, 0]"),
            ("/waypoints/0", "{\"position\": {\"x\": 0.6, \"y\": 0.8, \"z\": 0.1}}"),
            ("/max_linear_speed", "0"),
            ("/max_linear_speed", "-1"),
            ("/max_angular_speed", "0"),
            ("/resolution", "0"),
            ("/resolution", "1e-9"),
            ("/angular_resolution", "-1"),
            ("/profile", "\"cubic\""),
            ("/durations", "[1]"),
            ("/max_deviation", "0.1"),
            ("/effort_limits", "true"),
            ("/path", "\"curvy\""),
        ],
    },
    Endpoint {
        path: "/simulate",
        valid: r#"{"joints": [0, -0.5, 0, 1, 0, 0.5, 0], "duration": 0.05}"#,
        joints: &["/joints"],
        batch: None,
        bad_options: &[
            ("/arm", "\"middle\""),
            ("/angle_unit", "\"grad\""),
            ("/duration", "\"long\""),
            ("/dt", "\"x\""),
            ("/control", "\"magic\""),
            ("/joint_velocities", "[0, 0]"),
            ("/torques", "\"strong\""),
            ("/arm", "\"both\""),
        ],
    },
    Endpoint {
        path: "/plan",
        valid: r#"{"start": [0, -0.5, 0, 1, 0, 0.5, 0], "goal": [0.2, -0.4, 0.1, 1.2, 0, 0.6, 0.1], "seed": 1}"#,
        joints: &["/start", "/goal"],
        batch: None,
        bad_options: common_bad_options![
            ("/goal", "null"),
            ("/goals", "[]"),
            ("/goals", "\"many\""),
            ("/goal_pose", "{\"position\": {\"x\": 0.6}}"),
            ("/timeout_ms", "0"),
            ("/timeout_ms", "1e9"),
            ("/timeout_ms", "\"soon\""),
            ("/seed", "-1"),
            ("/simplify", "\"yes\""),
            ("/max_deviation", "-0.1"),
            ("/max_deviation", "\"wide\""),
            ("/velocity_scale", "0"),
            ("/max_acceleration", "-2"),
            ("/effort_limits", "\"yes\""),
            ("/dt", "0"),
            ("/include", "[\"everything\"]"),
            ("/format", "\"gif\""),
            ("/other_arm", "[0, 0]"),
            ("/obstacles", "[{\"name\": \"b\", \"shape\": \"cube\"}]"),
            ("/padding", "-1"),
            ("/allowed_pairs", "[[\"left_hand\", \"nothing\"]]"),
            ("/problems", "[]"),
            ("/problems", "[1]"),
            ("/relative_pose", "{\"position\": {\"x\": 0, \"y\": 0, \"z\": 0.2}}"),
        ],
    },
    Endpoint {
        path: "/ExternalTools/left/PositionKinematicsNode/IKService",
        valid: r#"{"pose_stamp": [{"header": {"frame_id": "base"}, "pose": {"position": {"x": 0.657579481614, "y": 0.851981417433, "z": 0.0388352386502}, "orientation": {"x": -0.366894936773, "y": 0.885980397775, "z": 0.108155782462, "w": 0.262162481772}}}]}"#,
        joints: &[],
        batch: None,
        bad_options: &[
            ("/pose_stamp", "[]"),
            ("/pose_stamp", "\"pose\""),
            ("/pose_stamp/0/header/frame_id", "\"world\""),
            ("/pose_stamp/0/pose/orientation", "{\"x\": 0, \"y\": 0, \"z\": 0, \"w\": 2}"),
            ("/pose_stamp/0/pose/position", "{\"x\": 0, \"y\": 0}"),
            ("/seed_mode", "4"),
            ("/seed_mode", "-1"),
            ("/seed_mode", "\"auto\""),
            ("/seed_angles", "[{\"name\": [\"left_s0\"], \"position\": [0]}]"),
            ("/seed_angles", "[{}, {}]"),
        ],
    },
    Endpoint {
        path: "/workspace",
        valid: r#"{"samples": 100, "seed": 1}"#,
        joints: &[],
        batch: None,
        bad_options: &[
            ("/arm", "\"middle\""),
            ("/samples", "-5"),
            ("/samples", "\"many\""),
            ("/samples", "1e12"),
            ("/seed", "\"x\""),
            ("/format", "\"gif\""),
            ("/arm", "\"both\""),
        ],
    },
];

// ---------------------------------------------------------------------------------------------
// Helpers

fn parse(s: &str) -> Value {
    serde_json::from_str(s).unwrap()
}

fn routed_post_paths() -> Vec<String> {
    let doc: Value = serde_json::from_str(&baxter_kinematics::api::openapi_json()).unwrap();
    doc["paths"]
        .as_object()
        .unwrap()
        .iter()
        .filter(|(_, item)| item.get("post").is_some())
        // A path parameter takes a valid value (the SDK route's limb).
        .map(|(p, _)| p.replace("{limb}", "left"))
        .collect()
}

fn endpoints() -> impl Iterator<Item = &'static Endpoint> {
    let routed = routed_post_paths();
    ENDPOINTS.iter().filter(move |e| routed.iter().any(|p| p == e.path))
}

async fn catalogue_app() -> TestApp {
    spawn_app_with(ServiceLimits { max_batch: MAX_BATCH, ..Default::default() }).await
}

/// The server still answers: health, and a valid request to `path`.
async fn still_answers(app: &TestApp, path: &str, valid: &str, after: &str) {
    assert_eq!(app.get("/healthz").await.0, 200, "after {after}");
    let a = post_text(app, path, valid).await;
    assert_eq!(a.status, 200, "a valid request to {path} after {after}: {}", a.body);
}

// ---------------------------------------------------------------------------------------------
// Tests

#[test]
fn every_routed_post_endpoint_has_a_catalogue_row() {
    for path in routed_post_paths() {
        assert!(
            ENDPOINTS.iter().any(|e| e.path == path),
            "POST {path} has no row in tests/bad_input.rs ENDPOINTS: add one (a valid request, its joint pointers, batch and options)"
        );
    }
}

#[tokio::test]
async fn body_level_garbage_on_every_post_endpoint() {
    let app = catalogue_app().await;
    let deep_array = format!("{}{}", "[".repeat(5000), "]".repeat(5000));
    let deep_object = format!("{}1{}", "{\"a\":".repeat(5000), "}".repeat(5000));
    let mut ten_mb = b"{\"pad\": \"".to_vec();
    ten_mb.resize(10 * 1024 * 1024, b'x');
    ten_mb.extend_from_slice(b"\"}");
    let invalid_utf8 = [&b"{\"arm\": \"le"[..], &[0xff, 0xfe, 0xc0, 0x80], b"ft\"}"].concat();
    type Case = (&'static str, Option<&'static str>, Vec<u8>, u16);
    let cases: Vec<Case> = vec![
        ("empty body", Some("application/json"), vec![], 400),
        ("truncated", Some("application/json"), b"{\"arm\": ".to_vec(), 400),
        ("trailing garbage", Some("application/json"), b"{} {}".to_vec(), 400),
        ("single quotes", Some("application/json"), b"{'arm': 'left'}".to_vec(), 400),
        ("comment", Some("application/json"), b"{/* c */}".to_vec(), 400),
        ("trailing comma", Some("application/json"), b"{\"arm\": \"left\",}".to_vec(), 400),
        ("bare NaN", Some("application/json"), b"NaN".to_vec(), 400),
        ("invalid UTF-8", Some("application/json"), invalid_utf8, 400),
        ("UTF-16 BOM", Some("application/json"), b"\xfe\xff\x00{\x00}".to_vec(), 400),
        ("nested 5,000 deep (arrays)", Some("application/json"), deep_array.into_bytes(), 400),
        ("nested 5,000 deep (objects)", Some("application/json"), deep_object.into_bytes(), 400),
        ("10 MB body", Some("application/json"), ten_mb, 413),
        ("null", Some("application/json"), b"null".to_vec(), 422),
        ("an array", Some("application/json"), b"[]".to_vec(), 422),
        ("a string", Some("application/json"), b"\"fk\"".to_vec(), 422),
        ("a number", Some("application/json"), b"7".to_vec(), 422),
        ("unknown field", Some("application/json"), b"{\"bogus\": 1}".to_vec(), 422),
        (
            "duplicate field",
            Some("application/json"),
            b"{\"arm\": \"left\", \"arm\": \"left\"}".to_vec(),
            422,
        ),
        ("no content type", None, b"{}".to_vec(), 415),
        ("text/plain", Some("text/plain"), b"{}".to_vec(), 415),
        ("form", Some("application/x-www-form-urlencoded"), b"arm=left".to_vec(), 415),
        ("multipart", Some("multipart/form-data; boundary=x"), b"--x--".to_vec(), 415),
        ("xml", Some("application/xml"), b"<fk/>".to_vec(), 415),
        ("json look-alike", Some("application/jsonx"), b"{}".to_vec(), 415),
        ("garbage content type", Some("???"), b"{}".to_vec(), 415),
    ];
    let paths = routed_post_paths();
    assert!(paths.iter().any(|p| p == "/fk"));
    for path in &paths {
        for (name, ct, body, expected) in &cases {
            let a = send(&app, "POST", path, *ct, body.clone()).await;
            check(&format!("POST {path}: {name}"), &a, *expected, None);
        }
        // Wrong methods on a POST route.
        for method in ["GET", "PUT", "DELETE", "PATCH"] {
            let a = send(&app, method, path, Some("application/json"), b"{}".to_vec()).await;
            check(&format!("{method} {path}"), &a, 405, None);
        }
        assert_eq!(app.get("/healthz").await.0, 200, "the server answers after the garbage on {path}");
    }
}

#[tokio::test]
async fn joint_vector_cases_on_every_endpoint() {
    let app = catalogue_app().await;
    // (case, raw JSON of the joint vector, status, pointer below the vector: None = anywhere)
    let cases: &[(&str, &str, u16, Option<&str>)] = &[
        ("NaN literal", "[NaN, 0, 0, 1, 0, 0, 0]", 400, None),
        ("Infinity literal", "[Infinity, 0, 0, 1, 0, 0, 0]", 400, None),
        ("-Infinity literal", "[0, 0, 0, 1, 0, 0, -Infinity]", 400, None),
        ("1e400", "[1e400, 0, 0, 1, 0, 0, 0]", 400, None),
        ("-1e400", "[0, 0, 0, 1, 0, 0, -1e400]", 400, None),
        ("hex number", "[0x1, 0, 0, 1, 0, 0, 0]", 400, None),
        ("leading zero", "[01, 0, 0, 1, 0, 0, 0]", 400, None),
        ("null element", "[null, 0, 0, 1, 0, 0, 0]", 422, Some("/0")),
        ("string element", "[\"0\", 0, 0, 1, 0, 0, 0]", 422, Some("/0")),
        ("boolean element", "[0, 0, 0, true, 0, 0, 0]", 422, Some("/3")),
        ("nested array element", "[[0], 0, 0, 1, 0, 0, 0]", 422, Some("/0")),
        ("object element", "[0, 0, 0, 1, 0, 0, {}]", 422, Some("/6")),
        ("doubly nested vector", "[[0, 0, 0, 1, 0, 0, 0]]", 422, Some("")),
        ("6 joints", "[0, 0, 0, 1, 0, 0]", 422, Some("")),
        ("8 joints", "[0, 0, 0, 1, 0, 0, 0, 0]", 422, Some("")),
        ("no joints", "[]", 422, Some("")),
        ("a string", "\"zeros\"", 422, Some("")),
        ("a number", "0", 422, Some("")),
        ("a boolean", "true", 422, Some("")),
        ("empty object", "{}", 422, Some("")),
        (
            "unknown joint name",
            r#"{"s0": 0, "s1": 0, "e0": 0, "e1": 1, "w0": 0, "w1": 0, "wrist": 0}"#,
            422,
            Some("/wrist"),
        ),
        ("missing joint", r#"{"s0": 0, "s1": 0, "e0": 0, "e1": 1, "w0": 0, "w1": 0}"#, 422, Some("/w2")),
        (
            "other arm's name",
            r#"{"right_s0": 0, "s1": 0, "e0": 0, "e1": 1, "w0": 0, "w1": 0, "w2": 0}"#,
            422,
            Some("/right_s0"),
        ),
        (
            "unknown arm prefix",
            r#"{"top_s0": 0, "s1": 0, "e0": 0, "e1": 1, "w0": 0, "w1": 0, "w2": 0}"#,
            422,
            Some("/top_s0"),
        ),
        (
            "duplicate key",
            r#"{"s0": 0, "s0": 0.1, "s1": 0, "e0": 0, "e1": 1, "w0": 0, "w1": 0, "w2": 0}"#,
            422,
            Some(""),
        ),
        (
            "short and full name",
            r#"{"s0": 0, "left_s0": 0, "s1": 0, "e0": 0, "e1": 1, "w0": 0, "w1": 0, "w2": 0}"#,
            422,
            Some(""),
        ),
        (
            "string value by name",
            r#"{"s0": "0", "s1": 0, "e0": 0, "e1": 1, "w0": 0, "w1": 0, "w2": 0}"#,
            422,
            Some("/s0"),
        ),
        (
            "null value by name",
            r#"{"s0": null, "s1": 0, "e0": 0, "e1": 1, "w0": 0, "w1": 0, "w2": 0}"#,
            422,
            Some("/s0"),
        ),
        ("above the upper limit", "[0, 0, 0, 3, 0, 0, 0]", 422, Some("/3")),
        ("below the lower limit", "[-2, 0, 0, 1, 0, 0, 0]", 422, Some("/0")),
        ("far outside", "[1e300, 0, 0, 1, 0, 0, 0]", 422, Some("/0")),
        ("nested 5,000 deep inside", &DEEP_JOINTS, 400, None),
        ("huge integer", "[18446744073709551616, 0, 0, 1, 0, 0, 0]", 422, Some("/0")),
    ];
    let mut covered = 0;
    for ep in endpoints() {
        let valid = parse(ep.valid);
        let mut sites: Vec<(String, Value)> =
            ep.joints.iter().map(|p| (p.to_string(), valid.clone())).collect();
        if let Some(b) = &ep.batch {
            if let Some(inner) = b.item_joints {
                // The same cases inside the fourth item of a batch.
                let mut doc = valid.clone();
                for f in std::iter::once(&b.single).chain(b.also) {
                    doc.as_object_mut().unwrap().remove(*f);
                }
                set(&mut doc, &format!("/{}", b.field), Value::Array(vec![parse(b.item); 5]));
                sites.push((format!("/{}/3{inner}", b.field), doc));
            }
        }
        for (site, doc) in &sites {
            for (name, raw, status, below) in cases {
                let body = with_raw(doc, site, raw);
                let a = post_text(&app, ep.path, body).await;
                let pointer = below.map(|b| format!("{site}{b}"));
                check(&format!("{} {site}: {name}", ep.path), &a, *status, pointer.as_deref());
                covered += 1;
            }
            // Limits are not checked when the request says so.
            let mut d = doc.clone();
            set(&mut d, site, json!([0, 0, 0, 3, 0, 0, 0]));
            set(&mut d, "/check_limits", json!(false));
            let a = post_text(&app, ep.path, serde_json::to_vec(&d).unwrap()).await;
            if ep.path == "/plan" {
                // e1 = 3 folds the forearm into the body: the limits pass, the collision check
                // then refuses it at the same pointer.
                let v = &a.body;
                assert_eq!((a.status, &v["errors"][0]["pointer"]), (422, &json!(site)), "{}", a.body);
                assert!(v["detail"].as_str().unwrap().contains("in collision"), "{}", a.body);
                continue;
            }
            assert_eq!(a.status, 200, "{} {site} with check_limits false: {}", ep.path, a.body);
        }
        still_answers(&app, ep.path, ep.valid, "the joint-vector cases").await;
    }
    assert!(covered >= cases.len() * 2, "at least /fk single and batch");
}

#[tokio::test]
async fn batch_cases_on_every_endpoint() {
    let app = catalogue_app().await;
    for ep in endpoints() {
        let Some(b) = &ep.batch else { continue };
        let valid = parse(ep.valid);
        let batch_of = |n: usize| {
            let mut d = valid.clone();
            for f in std::iter::once(&b.single).chain(b.also) {
                d.as_object_mut().unwrap().remove(*f);
            }
            set(&mut d, &format!("/{}", b.field), Value::Array(vec![parse(b.item); n]));
            d
        };
        let field = format!("/{}", b.field);
        let path = ep.path;
        // A full batch works, one over the cap is a 422 naming the batch.
        let a = post_text(&app, path, serde_json::to_vec(&batch_of(MAX_BATCH)).unwrap()).await;
        assert_eq!(a.status, 200, "{path}: a batch at the cap: {}", a.body);
        assert_eq!(a.body["results"].as_array().map(|r| r.len()), Some(MAX_BATCH), "{path}");
        // Every endpoint reads its single-or-batch envelope alike: the same pointers, the same words.
        let only_error = |case: &str, a: &Answer, pointer: &str, detail: &str| {
            check(case, a, 422, None);
            assert_eq!(a.body["errors"], json!([{"pointer": pointer, "detail": detail}]), "{case}");
        };
        let a = post_text(&app, path, serde_json::to_vec(&batch_of(MAX_BATCH + 1)).unwrap()).await;
        let over =
            format!("a batch holds at most {MAX_BATCH} items (the server's cap), found {}", MAX_BATCH + 1);
        only_error(&format!("{path}: over the cap"), &a, &field, &over);
        let a = post_text(&app, path, serde_json::to_vec(&batch_of(0)).unwrap()).await;
        only_error(&format!("{path}: empty batch"), &a, &field, "a batch needs at least one item");
        for (name, site, raw) in [
            ("null batch item", format!("{field}/0"), "null"),
            ("string batch", field.clone(), "\"all\""),
            ("object batch", field.clone(), "{}"),
            ("null batch", field.clone(), "[null]"),
        ] {
            let a = post_text(&app, path, with_raw(&batch_of(1), &site, raw)).await;
            check(&format!("{path}: {name}"), &a, 422, None);
        }
        // Both the single and the batch field, or neither.
        let (single, batch) = (b.single, b.field);
        let mut both = batch_of(1);
        set(&mut both, &format!("/{single}"), valid[single].clone());
        only_error(
            &format!("{path}: single and batch"),
            &post_text(&app, path, serde_json::to_vec(&both).unwrap()).await,
            "",
            &format!("give either \"{single}\" (one problem) or \"{batch}\" (a batch), not both"),
        );
        let mut neither = valid.clone();
        for f in std::iter::once(&single).chain(b.also) {
            neither.as_object_mut().unwrap().remove(*f);
        }
        only_error(
            &format!("{path}: neither"),
            &post_text(&app, path, serde_json::to_vec(&neither).unwrap()).await,
            "",
            &format!("the request needs \"{single}\" (one problem) or \"{batch}\" (a batch)"),
        );
        // Several bad items are all reported, each with its index.
        if b.item_joints == Some("") {
            let mut d = batch_of(5);
            set(&mut d, &format!("{field}/1"), json!([0, 0, 0]));
            set(&mut d, &format!("{field}/4/3"), json!(9));
            let a = post_text(&app, path, serde_json::to_vec(&d).unwrap()).await;
            check(&format!("{path}: two bad items"), &a, 422, Some(&format!("{field}/1")));
            check(&format!("{path}: two bad items"), &a, 422, Some(&format!("{field}/4/3")));
        }
        still_answers(&app, path, ep.valid, "the batch cases").await;
    }
}

#[tokio::test]
async fn a_huge_batch_is_refused_by_the_default_cap() {
    let app = spawn_app().await;
    let cap = ServiceLimits::default().max_batch;
    let body = format!("{{\"configurations\": [{}]}}", vec![Q; cap + 1].join(","));
    let a = post_text(&app, "/fk", body).await;
    check("a batch one over the default cap", &a, 422, Some("/configurations"));
    assert!(a.body["errors"][0]["detail"].as_str().unwrap().contains(&cap.to_string()));
    still_answers(&app, "/fk", r#"{"joints": [0, 0, 0, 1, 0, 0, 0]}"#, "a huge batch").await;
}

#[tokio::test]
async fn out_of_range_options_on_every_endpoint() {
    let app = catalogue_app().await;
    let mut n = 0;
    for ep in endpoints() {
        let valid = parse(ep.valid);
        for (pointer, raw) in ep.bad_options {
            let body = with_raw(&valid, pointer, raw);
            let a = post_text(&app, ep.path, body.clone()).await;
            check(&format!("{} {pointer} = {raw}", ep.path), &a, 422, Some(pointer));
            n += 1;
        }
        still_answers(&app, ep.path, ep.valid, "the option cases").await;
    }
    assert!(n >= 10);
}

#[tokio::test]
async fn get_endpoints_refuse_other_methods_and_ignore_garbage() {
    let app = catalogue_app().await;
    for path in ["/robot", "/healthz", "/readyz", "/openapi.json", "/metrics"] {
        for method in ["POST", "PUT", "DELETE", "PATCH"] {
            let a = send(&app, method, path, Some("application/json"), b"{\"x\": NaN}".to_vec()).await;
            check(&format!("{method} {path}"), &a, 405, None);
        }
        // A body or query string on a GET changes nothing.
        let res = app
            .client
            .get(app.url(&format!("{path}?arm=middle&x=%ff")))
            .body("garbage")
            .send()
            .await
            .unwrap();
        assert_eq!(res.status().as_u16(), 200, "GET {path} with garbage");
    }
    for path in ["/robot/", "/robot/left", "/fk/", "/FK", "/%ff", "/robot%2F.."] {
        let a = send(&app, "GET", path, None, vec![]).await;
        assert!(a.status == 404 || a.status == 405, "GET {path}: {}", a.status);
        check(&format!("GET {path}"), &a, a.status, None);
    }
    // Header abuse: a large header is served as usual; one over hyper's limit is refused with
    // 431 (or the connection is closed while the client is still sending it), never a 5xx.
    let r = app.client.get(app.url("/robot")).header("x-junk", "a".repeat(200_000)).send().await.unwrap();
    assert_eq!(r.status().as_u16(), 200, "200 kB header");
    match app.client.get(app.url("/robot")).header("x-junk", "a".repeat(2_000_000)).send().await {
        Ok(r) => assert_eq!(r.status().as_u16(), 431, "2 MB header"),
        Err(e) => assert!(e.is_request() || e.is_connect() || e.is_body(), "2 MB header: {e}"),
    }
    assert_eq!(app.get("/robot").await.0, 200);
}
