//! The binary as it is deployed: configuration from the environment, JSON logs, the
//! `healthcheck` subcommand, and a graceful shutdown on SIGTERM that finishes in-flight requests.

mod common;

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use common::SlowRequest;

const BIN: &str = env!("CARGO_BIN_EXE_baxter-kinematics");

/// A free loopback port (bound and released; the server binds it again at once).
fn free_addr() -> String {
    let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    l.local_addr().unwrap().to_string()
}

fn healthcheck(addr: &str) -> std::process::Output {
    Command::new(BIN).args(["healthcheck", "--listen", addr, "--timeout-ms", "500"]).output().unwrap()
}

/// Starts the server with `env` and no arguments (as the container runs it) and waits until
/// `healthcheck` passes.
fn start(env: &[(&str, &str)]) -> Child {
    let mut cmd = Command::new(BIN);
    cmd.env_remove("RUST_LOG").stdout(Stdio::null()).stderr(Stdio::piped());
    for (k, v) in env {
        cmd.env(k, v);
    }
    let child = cmd.spawn().unwrap();
    let addr = env.iter().find(|(k, _)| *k == "BAXTER_LISTEN").unwrap().1;
    let deadline = Instant::now() + Duration::from_secs(20);
    while !healthcheck(addr).status.success() {
        assert!(Instant::now() < deadline, "the server did not come up");
        std::thread::sleep(Duration::from_millis(50));
    }
    child
}

fn sigterm(child: &Child) {
    let ok = Command::new("kill").args(["-TERM", &child.id().to_string()]).status().unwrap().success();
    assert!(ok, "kill -TERM");
}

fn wait_with_timeout(child: &mut Child, limit: Duration) -> std::process::ExitStatus {
    let deadline = Instant::now() + limit;
    loop {
        if let Some(s) = child.try_wait().unwrap() {
            return s;
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            panic!("the server did not exit within {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn sigterm_finishes_the_in_flight_request_then_exits_cleanly() {
    let addr = free_addr();
    let mut child = start(&[("BAXTER_LISTEN", &addr), ("BAXTER_LOG_FORMAT", "json")]);
    // A batch request whose body is only half sent is in flight when the signal arrives.
    let configs: Vec<[f64; 7]> =
        (0..2000).map(|i| [0.0, -0.5, 0.0, 1.0, 0.0, (i % 100) as f64 * 0.01, 0.0]).collect();
    let body = serde_json::to_vec(&serde_json::json!({"configurations": configs})).unwrap();
    let slow = SlowRequest::start(&addr, "/fk", &body, body.len() / 2, "x-request-id: in-flight-1\r\n");
    std::thread::sleep(Duration::from_millis(300));
    sigterm(&child);
    std::thread::sleep(Duration::from_millis(300));
    assert!(child.try_wait().unwrap().is_none(), "the server waits for the in-flight request");
    // New connections are no longer accepted while it drains.
    assert!(!healthcheck(&addr).status.success(), "the listener is closed after SIGTERM");
    let (status, head, answer) = slow.finish();
    assert_eq!(status, 200, "{head}");
    let answer: serde_json::Value = serde_json::from_str(&answer).unwrap();
    assert_eq!(answer["results"].as_array().unwrap().len(), 2000);
    let exit = wait_with_timeout(&mut child, Duration::from_secs(10));
    assert!(exit.success(), "clean exit: {exit:?}");
    // The logs are JSON lines, with the request id on the request's line.
    let logs: Vec<serde_json::Value> = BufReader::new(child.stderr.take().unwrap())
        .lines()
        .map(|l| {
            let l = l.unwrap();
            serde_json::from_str(&l).unwrap_or_else(|_| panic!("not a JSON log line: {l}"))
        })
        .collect();
    assert!(logs.iter().any(|l| l["fields"]["message"] == "serving"));
    assert!(logs.iter().any(|l| l["span"]["request_id"] == "in-flight-1" && l["fields"]["status"] == 200));
    assert!(logs.iter().any(|l| l["fields"]["message"] == "stopped"));
}

#[test]
fn healthcheck_exits_zero_only_for_a_healthy_server() {
    let addr = free_addr();
    let port = addr.rsplit_once(':').unwrap().1.to_string();
    let mut child = start(&[("BAXTER_LISTEN", &addr), ("BAXTER_AUTH_TOKEN", "s3cret")]);
    let out = healthcheck(&addr);
    assert!(out.status.success(), "{out:?}");
    // An unspecified address (the container's 0.0.0.0) is checked on loopback.
    assert!(healthcheck(&format!("0.0.0.0:{port}")).status.success());
    // The token does not guard the probe the health check uses, but it does guard the API.
    let mut stream = std::net::TcpStream::connect(&addr).unwrap();
    std::io::Write::write_all(&mut stream, b"GET /robot HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
        .unwrap();
    let (status, head, _) = common::read_http_response(&mut stream);
    assert_eq!(status, 401, "{head}");
    sigterm(&child);
    assert!(wait_with_timeout(&mut child, Duration::from_secs(10)).success());
    let out = healthcheck(&addr);
    assert_eq!(out.status.code(), Some(1), "nothing listens any more");
    assert!(String::from_utf8_lossy(&out.stderr).contains("unhealthy"));
}

#[test]
fn help_documents_every_option_and_its_environment_variable() {
    let out = Command::new(BIN).args(["serve", "--help"]).output().unwrap();
    let help = String::from_utf8(out.stdout).unwrap();
    for word in [
        "--listen",
        "BAXTER_LISTEN",
        "--body-limit",
        "BAXTER_BODY_LIMIT",
        "--max-batch",
        "--request-timeout-ms",
        "BAXTER_REQUEST_TIMEOUT_MS",
        "--max-concurrency",
        "BAXTER_MAX_CONCURRENCY",
        "--cors-origin",
        "BAXTER_CORS_ORIGINS",
        "--auth-token",
        "BAXTER_AUTH_TOKEN",
        "--log-format",
        "BAXTER_LOG_FORMAT",
        "--shutdown-timeout",
    ] {
        assert!(help.contains(word), "--help lacks {word}");
    }
}
