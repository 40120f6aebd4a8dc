//! Helpers shared by the integration tests: the reference vectors and a spawned server.
#![allow(dead_code)]

use std::path::PathBuf;

use serde_json::Value;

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
