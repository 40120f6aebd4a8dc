//! What a new user meets first, through the binary: plain-text logs when standard error is not a
//! terminal, and an "address already in use" that says how to choose another address.

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_baxter-kinematics");

/// A free loopback port (bound and released; the server binds it again at once).
fn free_addr() -> String {
    let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    l.local_addr().unwrap().to_string()
}

fn healthy(addr: &str) -> bool {
    Command::new(BIN)
        .args(["healthcheck", "--listen", addr, "--timeout-ms", "500"])
        .output()
        .unwrap()
        .status
        .success()
}

#[test]
fn human_logs_written_to_a_file_carry_no_colour_codes() {
    let addr = free_addr();
    let dir = std::env::temp_dir().join(format!("baxter-first-run-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let log_path = dir.join("server.log");
    let log = std::fs::File::create(&log_path).unwrap();
    let mut child = Command::new(BIN)
        .args(["serve", "--listen", &addr, "--log-format", "human"])
        .env("RUST_LOG", "info")
        .env_remove("NO_COLOR")
        .stdout(Stdio::null())
        .stderr(log)
        .spawn()
        .unwrap();
    let deadline = Instant::now() + Duration::from_secs(20);
    while !healthy(&addr) {
        assert!(Instant::now() < deadline, "the server did not come up");
        std::thread::sleep(Duration::from_millis(50));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let text = std::fs::read_to_string(&log_path).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    assert!(text.contains("serving"), "{text}");
    assert!(text.contains("INFO"), "{text}");
    assert!(!text.contains('\u{1b}'), "ANSI escape codes in a log file: {text:?}");
}

#[test]
fn address_in_use_says_how_to_choose_another() {
    let taken = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let addr = taken.local_addr().unwrap().to_string();
    for (args, env) in
        [(vec!["serve", "--listen", addr.as_str()], None), (vec![], Some(("BAXTER_LISTEN", addr.as_str())))]
    {
        let mut cmd = Command::new(BIN);
        cmd.args(&args).env_remove("BAXTER_LISTEN");
        if let Some((k, v)) = env {
            cmd.env(k, v);
        }
        let out = cmd.output().unwrap();
        assert_eq!(out.status.code(), Some(1), "{out:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(&format!("cannot listen on {addr}")), "{err}");
        assert!(err.to_lowercase().contains("in use"), "{err}");
        assert!(err.contains("--listen") && err.contains("BAXTER_LISTEN"), "{err}");
    }
    drop(taken);
}

/// `serve` is the default command: its flags work without it (`baxter-kinematics --listen ADDR`),
/// after it, and from the environment, and each of the three serves on the address it names.
#[test]
fn serve_flags_work_at_the_top_level_after_serve_and_from_the_environment() {
    for how in ["top level", "serve", "environment"] {
        let addr = free_addr();
        let mut cmd = Command::new(BIN);
        match how {
            "top level" => cmd.args(["--listen", &addr, "--max-batch", "7"]),
            "serve" => cmd.args(["serve", "--listen", &addr, "--max-batch", "7"]),
            _ => cmd.env("BAXTER_LISTEN", &addr).env("BAXTER_MAX_BATCH", "7"),
        };
        let mut child = cmd.stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
        let deadline = Instant::now() + Duration::from_secs(20);
        while !healthy(&addr) {
            if let Some(status) = child.try_wait().unwrap() {
                panic!("{how}: the server exited with {status} instead of serving on {addr}");
            }
            assert!(Instant::now() < deadline, "{how}: the server did not come up on {addr}");
            std::thread::sleep(Duration::from_millis(50));
        }
        // The other flag took effect too: a batch of 8 is over the cap of 7.
        let body = r#"{"configurations": [[0,0,0,0,0,0,0],[0,0,0,0,0,0,0],[0,0,0,0,0,0,0],[0,0,0,0,0,0,0],[0,0,0,0,0,0,0],[0,0,0,0,0,0,0],[0,0,0,0,0,0,0],[0,0,0,0,0,0,0]]}"#;
        let answer = post(&addr, "/fk", body);
        child.kill().unwrap();
        child.wait().unwrap();
        assert!(answer.starts_with("HTTP/1.1 422"), "{how}: {answer}");
        assert!(answer.contains("at most 7 items"), "{how}: {answer}");
    }
    // A typo is still refused, naming the flag.
    let out = Command::new(BIN).args(["--lisen", "127.0.0.1:1"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--lisen"));
}

/// One HTTP/1.1 POST on a plain TCP connection; the whole answer, head and body.
fn post(addr: &str, path: &str, body: &str) -> String {
    use std::io::{Read, Write};
    let mut s = std::net::TcpStream::connect(addr).unwrap();
    s.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
    write!(
        s,
        "POST {path} HTTP/1.1\r\nHost: {addr}\r\ncontent-type: application/json\r\ncontent-length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    )
    .unwrap();
    let mut out = String::new();
    s.read_to_string(&mut out).unwrap();
    out
}
