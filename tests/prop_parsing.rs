//! Property tests of the parsing and validation layer, through the whole application in process
//! (no socket): whatever a client sends, the answer is a 2xx JSON body or a 4xx problem+json
//! body — never a 5xx, a panic or a hang — and the fast joint-vector path agrees with the general
//! validator.

use axum::Router;
use axum::body::Body;
use axum::http::Request;
use baxter_kinematics::api::extract::parse_json;
use baxter_kinematics::api::fk::{FkRequest, parse_fk_request};
use baxter_kinematics::api::wire::AngleUnit;
use baxter_kinematics::api::wire::JointInput as JointsIn;
use baxter_kinematics::api::wire::joints::parse_joint_positions;
use baxter_kinematics::api::{AppState, ServiceLimits, app};
use baxter_kinematics::model::Robot;
use proptest::prelude::*;
use serde_json::{Value, json};
use tower::ServiceExt;

thread_local! {
    static RUNTIME: tokio::runtime::Runtime =
        tokio::runtime::Builder::new_current_thread().enable_all().build().unwrap();
    static APP: Router =
        app(AppState::new(Robot::embedded(), ServiceLimits { max_batch: 64, ..Default::default() }));
}

/// The model, parsed once.
static ROBOT: std::sync::LazyLock<Robot> = std::sync::LazyLock::new(Robot::embedded);

/// Runs `f` with the thread's runtime and application (built once: building is the slow part).
fn with_app<T>(f: impl FnOnce(&tokio::runtime::Runtime, &Router) -> T) -> T {
    RUNTIME.with(|rt| APP.with(|router| f(rt, router)))
}

/// POST paths of the OpenAPI document (so endpoints added later are fuzzed too).
fn post_paths() -> &'static [String] {
    static PATHS: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    PATHS.get_or_init(|| {
        let doc: Value = serde_json::from_str(&baxter_kinematics::api::openapi_json()).unwrap();
        doc["paths"]
            .as_object()
            .unwrap()
            .iter()
            .filter(|(_, i)| i.get("post").is_some())
            // A path parameter takes a valid value (the SDK route's limb).
            .map(|(p, _)| p.replace("{limb}", "left"))
            .collect()
    })
}

/// Sends one request in process and checks the answer's class; returns the status and body.
async fn exchange(
    router: &Router,
    path: &str,
    content_type: &str,
    body: Vec<u8>,
) -> Result<(u16, Value), String> {
    let req = Request::post(path).header("content-type", content_type).body(Body::from(body)).unwrap();
    let res = router.clone().oneshot(req).await.map_err(|e| format!("service error: {e}"))?;
    let status = res.status().as_u16();
    let ct = res.headers().get("content-type").and_then(|v| v.to_str().ok()).unwrap_or("").to_string();
    let bytes = axum::body::to_bytes(res.into_body(), usize::MAX).await.map_err(|e| e.to_string())?;
    let parsed: Value =
        serde_json::from_slice(&bytes).map_err(|e| format!("{status} {path}: body is not JSON: {e}"))?;
    match status {
        200..=299 if ct.starts_with("application/json") => Ok((status, parsed)),
        400..=499 if ct == "application/problem+json" => {
            if parsed["status"].as_u64() != Some(status as u64) || !parsed["detail"].is_string() {
                return Err(format!("{status} {path}: not a problem body: {parsed}"));
            }
            Ok((status, parsed))
        }
        _ => Err(format!("{status} {path} ({ct}): {parsed}")),
    }
}

/// Keys the endpoints know, so random objects often reach the validators.
const KEYS: &[&str] = &[
    "joints",
    "configurations",
    "arm",
    "frame",
    "model",
    "angle_unit",
    "check_limits",
    "links",
    "tool",
    "position",
    "orientation",
    "rotation",
    "rpy",
    "x",
    "y",
    "z",
    "w",
    "roll",
    "pitch",
    "yaw",
    "s0",
    "s1",
    "e0",
    "e1",
    "w0",
    "w1",
    "w2",
    "left_s0",
    "right_e1",
    "target",
    "targets",
    "seed",
    "joint_velocities",
    "twist",
    "samples",
    "bogus",
];

fn json_value() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<i64>().prop_map(Value::from),
        (-10.0f64..10.0).prop_map(|x| json!(x)),
        any::<f64>().prop_filter("finite", |x| x.is_finite()).prop_map(|x| json!(x)),
        prop::sample::select(vec![
            "left",
            "right",
            "base",
            "shoulder",
            "arm_mount",
            "urdf",
            "dh",
            "rad",
            "deg",
            ""
        ])
        .prop_map(|s| json!(s)),
        ".{0,8}".prop_map(Value::String),
    ];
    leaf.prop_recursive(5, 64, 9, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..9).prop_map(Value::Array),
            prop::collection::vec((prop::sample::select(KEYS), inner), 0..6)
                .prop_map(|kv| Value::Object(kv.into_iter().map(|(k, v)| (k.to_string(), v)).collect())),
        ]
    })
}

/// Random requests shaped like FK requests: every field sometimes valid, sometimes not.
fn fk_like() -> impl Strategy<Value = (Value, bool)> {
    let joints = prop::collection::vec(-3.5f64..3.5, 5..9);
    (
        joints,
        prop::sample::select(vec![None, Some("left"), Some("right"), Some("up")]),
        prop::sample::select(vec![None, Some("base"), Some("shoulder"), Some("arm_mount"), Some("world")]),
        prop::sample::select(vec![None, Some("urdf"), Some("dh"), Some("x")]),
        any::<bool>(),
        any::<bool>(),
    )
        .prop_map(|(q, arm, frame, model, check, as_batch)| {
            let robot = &*ROBOT;
            let side_arm = if arm == Some("right") { &robot.right } else { &robot.left };
            let inside = q.iter().zip(&side_arm.limits).all(|(x, l)| *x >= l.lower && *x <= l.upper);
            let options_ok = arm != Some("up") && frame != Some("world") && model != Some("x");
            let ok = q.len() == 7 && (inside || !check) && options_ok;
            let mut req = serde_json::Map::new();
            if as_batch {
                req.insert("configurations".into(), json!([q.clone(), q]));
            } else {
                req.insert("joints".into(), json!(q));
            }
            for (k, v) in [("arm", arm), ("frame", frame), ("model", model)] {
                if let Some(v) = v {
                    req.insert(k.into(), json!(v));
                }
            }
            req.insert("check_limits".into(), json!(check));
            (Value::Object(req), ok)
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 384, ..ProptestConfig::default() })]

    #[test]
    fn random_json_never_fails_the_server(v in json_value()) {
        let body = serde_json::to_vec(&v).unwrap();
        for path in post_paths() {
            let r = with_app(|rt, router| rt.block_on(exchange(router, path, "application/json", body.clone())));
            prop_assert!(r.is_ok(), "{}: {}", v, r.unwrap_err());
        }
    }

    #[test]
    fn random_bytes_are_a_4xx_problem(bytes in prop::collection::vec(any::<u8>(), 0..256)) {
        for path in post_paths() {
            let r = with_app(|rt, router| rt.block_on(exchange(router, path, "application/json", bytes.clone())));
            prop_assert!(r.is_ok(), "{:?}: {}", bytes, r.as_ref().unwrap_err());
            let (status, _) = r.unwrap();
            if serde_json::from_slice::<Value>(&bytes).is_err() {
                prop_assert_eq!(status, 400);
            }
        }
    }

    #[test]
    fn fk_answers_200_exactly_for_valid_requests((req, ok) in fk_like()) {
        let body = serde_json::to_vec(&req).unwrap();
        let r = with_app(|rt, router| rt.block_on(exchange(router, "/fk", "application/json", body)));
        prop_assert!(r.is_ok(), "{}", r.as_ref().unwrap_err());
        let (status, body) = r.unwrap();
        prop_assert_eq!(status == 200, ok, "{} -> {} {}", req, status, body);
        if !ok {
            prop_assert_eq!(status, 422);
        }
    }

    #[test]
    fn the_batch_reader_reads_bodies_as_serde_does(
        items in prop::collection::vec(
            prop_oneof![
                prop::collection::vec(
                    prop_oneof![-3.5f64..3.5, any::<f64>().prop_filter("finite", |x| x.is_finite())],
                    7..=7,
                ).prop_map(|q| json!(q)),
                prop::collection::vec(-1e-3f64..1e-3, 6..=8).prop_map(|q| json!(q)),
                (-3.0f64..3.0).prop_map(|x| json!({"s0": x, "w2": -x})),
                Just(json!(null)),
            ],
            0..6,
        ),
        (req, _) in fk_like(),
        spaced in any::<bool>(),
        max_batch in 1usize..8,
    ) {
        let mut req = req;
        req.as_object_mut().unwrap().insert("configurations".into(), Value::Array(items));
        let mut body = if spaced { serde_json::to_vec_pretty(&req) } else { serde_json::to_vec(&req) }.unwrap();
        // Long enough for the batch reader to read it.
        body.extend_from_slice(&[b' '; 4096]);
        let fast = parse_fk_request(&body, max_batch);
        let general = parse_json::<FkRequest>(&body);
        prop_assert_eq!(format!("{fast:?}"), format!("{general:?}"), "{}", String::from_utf8_lossy(&body));
    }

    #[test]
    fn the_single_reader_reads_bodies_as_serde_does(
        q in prop::collection::vec(
            prop_oneof![-3.5f64..3.5, any::<f64>().prop_filter("finite", |x| x.is_finite()), Just(-0.0), Just(0.0)],
            6..=8,
        ),
        key in prop_oneof![Just("joints"), Just("configurations"), Just("joint")],
        spaced in any::<bool>(),
        extra in any::<bool>(),
    ) {
        let mut req = json!({key: q});
        if extra {
            req.as_object_mut().unwrap().insert("frame".into(), json!("shoulder"));
        }
        let body = if spaced { serde_json::to_vec_pretty(&req) } else { serde_json::to_vec(&req) }.unwrap();
        let fast = parse_fk_request(&body, 8);
        let general = parse_json::<FkRequest>(&body);
        prop_assert_eq!(format!("{fast:?}"), format!("{general:?}"), "{}", String::from_utf8_lossy(&body));
    }

    #[test]
    fn the_fast_joint_path_agrees_with_the_general_validator(
        q in prop::collection::vec(prop_oneof![-3.5f64..3.5, any::<f64>().prop_filter("finite", |x| x.is_finite())], 0..10),
        deg in any::<bool>(),
        check in any::<bool>(),
        right in any::<bool>(),
    ) {
        let robot = &*ROBOT;
        let arm = if right { &robot.right } else { &robot.left };
        let unit = if deg { AngleUnit::Deg } else { AngleUnit::Rad };
        let v = json!(q);
        let fast: JointsIn = serde_json::from_value(v.clone()).unwrap();
        prop_assert_eq!(matches!(fast, JointsIn::Array(_)), q.len() == 7);
        let a = fast.positions(|| "/joints".to_string(), arm, unit, check);
        let b = parse_joint_positions(&v, "/joints", arm, unit, check);
        prop_assert_eq!(a, b);
    }
}
