//! Helpers shared by the integration tests: the reference vectors and a spawned server.
#![allow(dead_code)]

use std::path::PathBuf;

use serde_json::{Value, json};

/// Path of a file under `tests/fixtures`.
pub fn fixture_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures").join(name)
}

/// A reference-vector file parsed as JSON (`vectors/<name>`).
pub fn vectors(name: &str) -> Value {
    let text = std::fs::read_to_string(fixture_path(&format!("vectors/{name}"))).expect("fixture exists");
    serde_json::from_str(&text).expect("fixture is JSON")
}

/// The main reference file of one arm (`"left"` or `"right"`).
pub fn arm_reference(side: &str) -> Value {
    vectors(&format!("baxter_{side}_arm_ref.json"))
}

/// A JSON array of numbers as a `Vec<f64>`.
pub fn floats(v: &Value) -> Vec<f64> {
    v.as_array().expect("array").iter().map(|x| x.as_f64().expect("number")).collect()
}

/// A JSON array of arrays of numbers as rows.
pub fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().expect("array").iter().map(floats).collect()
}

/// A joint vector from a JSON array of 7 numbers.
pub fn joints7(v: &Value) -> [f64; 7] {
    let f = floats(v);
    f.try_into().expect("7 numbers")
}

/// Largest absolute difference between two equally sized slices.
pub fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// A server on a free loopback port, driven through reqwest.
pub struct TestApp {
    /// `http://127.0.0.1:PORT`.
    pub base: String,
    /// A client for it.
    pub client: reqwest::Client,
}

impl TestApp {
    /// The URL of `path`.
    pub fn url(&self, path: &str) -> String {
        format!("{}{path}", self.base)
    }

    /// POSTs `body` as JSON to `path`; returns the status and the parsed body.
    pub async fn post(&self, path: &str, body: &Value) -> (u16, Value) {
        let res = self.client.post(self.url(path)).json(body).send().await.expect("request");
        let status = res.status().as_u16();
        let text = res.text().await.expect("body");
        (status, serde_json::from_str(&text).unwrap_or(Value::String(text)))
    }

    /// GETs `path`; returns the status and the parsed body.
    pub async fn get(&self, path: &str) -> (u16, Value) {
        let res = self.client.get(self.url(path)).send().await.expect("request");
        let status = res.status().as_u16();
        let text = res.text().await.expect("body");
        (status, serde_json::from_str(&text).unwrap_or(Value::String(text)))
    }
}

/// Starts the application with the embedded model and default caps on 127.0.0.1:0.
pub async fn spawn_app() -> TestApp {
    spawn_app_with(baxter_kinematics::api::ServiceLimits::default()).await
}

/// Starts the application with the embedded model and the given caps on 127.0.0.1:0.
pub async fn spawn_app_with(limits: baxter_kinematics::api::ServiceLimits) -> TestApp {
    use baxter_kinematics::api::{AppState, app};
    use baxter_kinematics::model::Robot;
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.expect("bind");
    let addr = listener.local_addr().unwrap();
    let router = app(AppState::new(Robot::embedded(), limits));
    tokio::spawn(async move {
        axum::serve(listener, router).await.expect("serve");
    });
    TestApp { base: format!("http://{addr}"), client: reqwest::Client::new() }
}

/// Asserts that `body` is a problem+json body of `status` with an error at `pointer`.
pub fn assert_problem(status: u16, body: &Value, expected: u16, pointer: Option<&str>) {
    assert_eq!(status, expected, "{body}");
    assert_eq!(body["status"].as_u64(), Some(expected as u64), "{body}");
    assert!(body["type"].as_str().is_some() && body["title"].as_str().is_some(), "{body}");
    assert!(body["detail"].as_str().is_some(), "{body}");
    if let Some(p) = pointer {
        let errors = body["errors"].as_array().unwrap_or_else(|| panic!("no errors in {body}"));
        assert!(errors.iter().any(|e| e["pointer"] == p), "no error at {p} in {body}");
    }
}

/// Starts the application with the given caps and operations configuration on 127.0.0.1:0.
pub async fn spawn_app_ops(
    limits: baxter_kinematics::api::ServiceLimits,
    ops: baxter_kinematics::api::ops::OpsConfig,
) -> TestApp {
    use baxter_kinematics::api::{AppState, app_with};
    use baxter_kinematics::model::Robot;
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.expect("bind");
    let addr = listener.local_addr().unwrap();
    let router = app_with(AppState::new(Robot::embedded(), limits), &ops);
    tokio::spawn(async move {
        axum::serve(listener, router).await.expect("serve");
    });
    TestApp { base: format!("http://{addr}"), client: reqwest::Client::new() }
}

impl TestApp {
    /// The `host:port` the app listens on.
    pub fn addr(&self) -> String {
        self.base.trim_start_matches("http://").to_string()
    }
}

/// A request sent over a raw TCP connection whose body is held back: the headers and the first
/// `sent` bytes go out now, the rest with [`SlowRequest::finish`]. It keeps a request in flight
/// for as long as a test needs.
pub struct SlowRequest {
    stream: std::net::TcpStream,
    rest: Vec<u8>,
}

impl SlowRequest {
    /// Starts `POST path` with a JSON `body`, sending only its first `sent` bytes.
    pub fn start(addr: &str, path: &str, body: &[u8], sent: usize, extra_headers: &str) -> Self {
        use std::io::Write;
        let mut stream = std::net::TcpStream::connect(addr).expect("connect");
        stream.set_read_timeout(Some(std::time::Duration::from_secs(60))).unwrap();
        write!(
            stream,
            "POST {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n{extra_headers}\r\n",
            body.len()
        )
        .unwrap();
        stream.write_all(&body[..sent]).unwrap();
        stream.flush().unwrap();
        SlowRequest { stream, rest: body[sent..].to_vec() }
    }

    /// Sends the rest of the body and reads the whole answer: (status, head, body).
    pub fn finish(mut self) -> (u16, String, String) {
        use std::io::Write;
        let _ = self.stream.write_all(&self.rest);
        let _ = self.stream.flush();
        read_http_response(&mut self.stream)
    }

    /// Reads the answer without sending the rest of the body (for a request the server gave up on).
    pub fn read_answer(mut self) -> (u16, String, String) {
        read_http_response(&mut self.stream)
    }
}

/// Reads an HTTP/1.1 response up to the end of the connection: (status, head, body).
pub fn read_http_response(stream: &mut std::net::TcpStream) -> (u16, String, String) {
    use std::io::Read;
    let mut buf = Vec::new();
    let _ = stream.read_to_end(&mut buf);
    let text = String::from_utf8_lossy(&buf).to_string();
    let (head, body) = text.split_once("\r\n\r\n").unwrap_or((&text, ""));
    let status = head.split_whitespace().nth(1).and_then(|s| s.parse().ok()).unwrap_or(0);
    (status, head.to_string(), body.to_string())
}

// ---------------------------------------------------------------------------------------------
// Raw requests and strict problem+json checks (the bad-input catalogue and others)

/// An answer as a client sees it: status, media type and body (JSON, or the text as a string).
pub struct Answer {
    pub status: u16,
    pub content_type: String,
    pub body: Value,
}

/// Sends `body` as it is (any bytes, any content type) and reads the answer.
pub async fn send(
    app: &TestApp,
    method: &str,
    path: &str,
    content_type: Option<&str>,
    body: Vec<u8>,
) -> Answer {
    let mut req = app.client.request(method.parse().unwrap(), app.url(path)).body(body);
    if let Some(ct) = content_type {
        req = req.header("content-type", ct);
    }
    let res = req.send().await.unwrap_or_else(|e| panic!("{method} {path}: the server did not answer: {e}"));
    let status = res.status().as_u16();
    let content_type =
        res.headers().get("content-type").map(|v| v.to_str().unwrap_or("").to_string()).unwrap_or_default();
    let text = res.text().await.unwrap_or_default();
    Answer { status, content_type, body: serde_json::from_str(&text).unwrap_or(Value::String(text)) }
}

/// POSTs `body` (JSON text, or any bytes) as `application/json`.
pub async fn post_text(app: &TestApp, path: &str, body: impl Into<Vec<u8>>) -> Answer {
    send(app, "POST", path, Some("application/json"), body.into()).await
}

/// Asserts a problem+json answer of `expected` (status, media type, body), with an error at or
/// below `pointer` if given.
pub fn check(case: &str, a: &Answer, expected: u16, pointer: Option<&str>) {
    assert_eq!(a.status, expected, "{case}: {}", a.body);
    assert_eq!(a.content_type, "application/problem+json", "{case}");
    assert_eq!(a.body["status"].as_u64(), Some(expected as u64), "{case}: {}", a.body);
    assert!(
        a.body["type"].is_string() && a.body["title"].is_string() && a.body["detail"].is_string(),
        "{case}"
    );
    if let Some(p) = pointer {
        let errors = a.body["errors"].as_array().unwrap_or_else(|| panic!("{case}: no errors in {}", a.body));
        assert!(
            errors
                .iter()
                .any(|e| e["pointer"].as_str().is_some_and(|ep| ep == p || ep.starts_with(&format!("{p}/")))),
            "{case}: no error at {p} in {}",
            a.body
        );
    }
}

/// Sets the value at a JSON Pointer, creating objects on the way.
pub fn set(doc: &mut Value, pointer: &str, v: Value) {
    if pointer.is_empty() {
        *doc = v;
        return;
    }
    let mut cur = doc;
    let parts: Vec<&str> = pointer[1..].split('/').collect();
    for (i, part) in parts.iter().enumerate() {
        let last = i + 1 == parts.len();
        cur = match cur {
            Value::Array(a) => {
                let k: usize = part.parse().unwrap();
                if last {
                    a[k] = v;
                    return;
                }
                &mut a[k]
            }
            other => {
                if !other.is_object() {
                    *other = json!({});
                }
                let m = other.as_object_mut().unwrap();
                if last {
                    m.insert(part.to_string(), v);
                    return;
                }
                m.entry(part.to_string()).or_insert(json!({}))
            }
        };
    }
}

/// A body with `raw` JSON text put at `pointer` of `doc` (for literals that are not JSON values).
pub fn with_raw(doc: &Value, pointer: &str, raw: &str) -> String {
    const MARK: &str = "\"@@RAW@@\"";
    let mut d = doc.clone();
    set(&mut d, pointer, Value::String("@@RAW@@".into()));
    serde_json::to_string(&d).unwrap().replacen(MARK, raw, 1)
}
