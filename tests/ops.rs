//! The operations layers: request ids, metrics, authentication, CORS, load shedding, time limits.
//!
//! These tests hold requests in flight with [`SlowRequest`] (a body sent in two parts), so they
//! use a multi-threaded runtime: the test thread may block while the server runs on the workers.

mod common;

use std::time::Duration;

use baxter_kinematics::api::ServiceLimits;
use baxter_kinematics::api::ops::OpsConfig;
use common::*;
use serde_json::{Value, json};

const FK_BODY: &str = r#"{"joints": [0, 0, 0, 0, 0, 0, 0]}"#;

async fn problem_of(res: reqwest::Response) -> (u16, reqwest::header::HeaderMap, Value) {
    let status = res.status().as_u16();
    let headers = res.headers().clone();
    let body: Value = serde_json::from_str(&res.text().await.unwrap()).unwrap_or(Value::Null);
    (status, headers, body)
}

#[tokio::test]
async fn every_response_has_a_request_id_and_a_clients_one_is_kept() {
    let app = spawn_app().await;
    let mut seen = std::collections::HashSet::new();
    for (method, path) in
        [("GET", "/healthz"), ("GET", "/robot"), ("GET", "/nope"), ("DELETE", "/fk"), ("POST", "/fk")]
    {
        let res = app
            .client
            .request(method.parse().unwrap(), app.url(path))
            .header("content-type", "application/json")
            .body(FK_BODY)
            .send()
            .await
            .unwrap();
        let id = res.headers().get("x-request-id").unwrap_or_else(|| panic!("{method} {path}: no id"));
        let id = id.to_str().unwrap().to_string();
        assert_eq!(id.len(), 36, "a UUID: {id}");
        assert!(seen.insert(id), "ids are unique");
    }
    let res = app.client.get(app.url("/healthz")).header("x-request-id", "lab-42").send().await.unwrap();
    assert_eq!(res.headers()["x-request-id"], "lab-42");
    let res = app.client.get(app.url("/nope")).header("x-request-id", "lab-43").send().await.unwrap();
    assert_eq!(res.status().as_u16(), 404);
    assert_eq!(res.headers()["x-request-id"], "lab-43");
}

fn metric_value(text: &str, name: &str, labels: &[(&str, &str)]) -> Option<f64> {
    text.lines().filter(|l| l.starts_with(name) && !l.starts_with('#')).find_map(|l| {
        let (series, value) = l.rsplit_once(' ')?;
        let rest = series.strip_prefix(name)?;
        if !(rest.is_empty() || rest.starts_with('{')) {
            return None;
        }
        labels.iter().all(|(k, v)| rest.contains(&format!("{k}=\"{v}\""))).then(|| value.parse().ok())?
    })
}

#[tokio::test]
async fn metrics_count_requests_per_route_template_and_status() {
    let app = spawn_app().await;
    let before = app.client.get(app.url("/metrics")).send().await.unwrap().text().await.unwrap();
    let count = |text: &str, route: &str, status: &str| {
        metric_value(text, "http_requests_total", &[("method", "POST"), ("route", route), ("status", status)])
            .unwrap_or(0.0)
    };
    for _ in 0..3 {
        assert_eq!(app.post("/fk", &json!({"joints": [0, 0, 0, 0, 0, 0, 0]})).await.0, 200);
    }
    assert_eq!(app.post("/fk", &json!({"joints": [0, 0, 0]})).await.0, 422);
    assert_eq!(app.post("/no/such/route/abc123", &json!({})).await.0, 404);
    let res = app.client.get(app.url("/metrics")).send().await.unwrap();
    assert_eq!(res.status().as_u16(), 200);
    assert!(res.headers()["content-type"].to_str().unwrap().starts_with("text/plain"));
    let after = res.text().await.unwrap();
    // Other tests of this binary share the process-wide recorder, so compare differences.
    assert!(count(&after, "/fk", "200") - count(&before, "/fk", "200") >= 3.0, "{after}");
    assert!(count(&after, "/fk", "422") - count(&before, "/fk", "422") >= 1.0, "{after}");
    assert!(count(&after, "unmatched", "404") - count(&before, "unmatched", "404") >= 1.0, "{after}");
    assert!(!after.contains("abc123"), "raw paths never become labels");
    assert!(
        metric_value(
            &after,
            "http_request_duration_seconds_bucket",
            &[("route", "/fk"), ("status", "200"), ("le", "+Inf")]
        )
        .unwrap()
            >= 3.0
    );
    assert!(
        metric_value(&after, "http_requests_in_flight", &[]).unwrap() >= 1.0,
        "the scrape itself is in flight"
    );
}

#[tokio::test]
async fn bearer_token_guards_everything_but_the_probes() {
    let ops = OpsConfig { auth_token: Some("s3cret".into()), ..Default::default() };
    let app = spawn_app_ops(ServiceLimits::default(), ops).await;
    for path in ["/healthz", "/readyz"] {
        assert_eq!(app.get(path).await.0, 200, "{path} needs no token");
    }
    for (path, header) in
        [("/robot", None), ("/metrics", Some("Bearer wrong")), ("/openapi.json", Some("s3cret"))]
    {
        let mut req = app.client.get(app.url(path));
        if let Some(h) = header {
            req = req.header("authorization", h);
        }
        let (status, headers, body) = problem_of(req.send().await.unwrap()).await;
        assert_problem(status, &body, 401, None);
        assert_eq!(headers["content-type"], "application/problem+json");
        let challenge = headers["www-authenticate"].to_str().unwrap();
        assert!(challenge.starts_with("Bearer realm="), "{challenge}");
        assert_eq!(challenge.contains("invalid_token"), header.is_some(), "{challenge}");
    }
    let res = app
        .client
        .post(app.url("/fk"))
        .header("authorization", "Bearer s3cret")
        .header("content-type", "application/json")
        .body(FK_BODY)
        .send()
        .await
        .unwrap();
    assert_eq!(res.status().as_u16(), 200);
    let res = app.client.get(app.url("/metrics")).bearer_auth("s3cret").send().await.unwrap();
    assert_eq!(res.status().as_u16(), 200);
}

#[tokio::test]
async fn cors_allows_only_the_configured_origins() {
    let ops = OpsConfig {
        cors_origins: vec!["http://lab.example".into()],
        auth_token: Some("t".into()),
        ..Default::default()
    };
    let app = spawn_app_ops(ServiceLimits::default(), ops).await;
    let preflight = |origin: &'static str| {
        app.client
            .request(reqwest::Method::OPTIONS, app.url("/fk"))
            .header("origin", origin)
            .header("access-control-request-method", "POST")
            .header("access-control-request-headers", "content-type,authorization")
            .send()
    };
    // A preflight carries no credentials; it is answered before authentication.
    let res = preflight("http://lab.example").await.unwrap();
    assert_eq!(res.status().as_u16(), 200);
    assert_eq!(res.headers()["access-control-allow-origin"], "http://lab.example");
    let allowed = res.headers()["access-control-allow-headers"].to_str().unwrap();
    assert!(allowed.contains("authorization") && allowed.contains("content-type"), "{allowed}");
    let res = preflight("http://evil.example").await.unwrap();
    assert!(res.headers().get("access-control-allow-origin").is_none());
    // Without configured origins there are no CORS headers at all.
    let plain = spawn_app().await;
    let res =
        plain.client.get(plain.url("/healthz")).header("origin", "http://lab.example").send().await.unwrap();
    assert!(res.headers().get("access-control-allow-origin").is_none());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn over_the_concurrency_limit_requests_are_shed_with_retry_after() {
    let ops = OpsConfig { max_concurrency: 2, retry_after_s: 7, ..Default::default() };
    let app = spawn_app_ops(ServiceLimits::default(), ops).await;
    let body = FK_BODY.as_bytes();
    let held: Vec<SlowRequest> =
        (0..2).map(|_| SlowRequest::start(&app.addr(), "/fk", body, 5, "")).collect();
    tokio::time::sleep(Duration::from_millis(200)).await;
    let (status, headers, problem) =
        problem_of(app.client.get(app.url("/robot")).send().await.unwrap()).await;
    assert_problem(status, &problem, 503, None);
    assert_eq!(headers["retry-after"], "7");
    assert_eq!(headers["content-type"], "application/problem+json");
    assert!(headers.get("x-request-id").is_some());
    // Probes and metrics are never shed.
    assert_eq!(app.get("/healthz").await.0, 200);
    assert_eq!(app.get("/readyz").await.0, 200);
    assert_eq!(app.get("/metrics").await.0, 200);
    // The held requests complete normally, and their permits come back.
    for r in held {
        let (status, _, body) = r.finish();
        assert_eq!(status, 200, "{body}");
    }
    assert_eq!(app.get("/robot").await.0, 200);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_request_over_the_time_limit_is_a_503_with_retry_after() {
    let ops = OpsConfig { request_timeout: Duration::from_millis(300), ..Default::default() };
    let app = spawn_app_ops(ServiceLimits::default(), ops).await;
    let started = std::time::Instant::now();
    let (status, head, body) =
        SlowRequest::start(&app.addr(), "/fk", FK_BODY.as_bytes(), 5, "x-request-id: slow-1\r\n")
            .read_answer();
    assert!(started.elapsed() < Duration::from_secs(10));
    assert_eq!(status, 503, "{head}\n{body}");
    let head = head.to_ascii_lowercase();
    assert!(head.contains("content-type: application/problem+json"), "{head}");
    assert!(head.contains("retry-after: 1"), "{head}");
    assert!(head.contains("x-request-id: slow-1"), "{head}");
    let problem: Value = serde_json::from_str(&body).unwrap();
    assert_problem(503, &problem, 503, None);
    assert!(problem["type"].as_str().unwrap().ends_with("/timeout"), "{problem}");
    // A quick request is unaffected.
    assert_eq!(app.post("/fk", &json!({"joints": [0, 0, 0, 0, 0, 0, 0]})).await.0, 200);
}

#[test]
fn the_openapi_document_lists_the_layers_answers_on_every_operation() {
    let doc: Value = serde_json::from_str(&baxter_kinematics::api::openapi_json()).unwrap();
    assert_eq!(doc["components"]["securitySchemes"]["bearer"]["scheme"], "bearer");
    let mut checked = 0;
    for (path, item) in doc["paths"].as_object().unwrap() {
        for (method, op) in item.as_object().unwrap() {
            let responses = &op["responses"];
            let probe = path == "/healthz" || path == "/readyz";
            assert_eq!(responses.get("401").is_some(), !probe, "{method} {path}");
            if !probe && path != "/metrics" {
                assert!(responses["503"]["headers"]["Retry-After"].is_object(), "{method} {path}");
            }
            checked += 1;
        }
    }
    assert!(checked >= 5);
}
