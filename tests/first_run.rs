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

/// The README's first commands: the run command shows `--listen`, which `serve` accepts.
#[test]
fn the_readme_shows_how_to_choose_the_address() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let first_block = readme.split("```sh").nth(1).and_then(|b| b.split("```").next()).unwrap();
    assert!(first_block.contains("cargo run --release -- --listen"), "{first_block}");
    let help = Command::new(BIN).args(["serve", "--help"]).output().unwrap();
    assert!(String::from_utf8_lossy(&help.stdout).contains("--listen <LISTEN>"));
}
