//! HTTP batch throughput of `POST /ik` against a running server: `--rounds` requests of
//! `--batch` full-pose targets each (FK of joint vectors drawn uniformly inside the limits with a
//! fixed seed), sent one after another; prints the targets solved per second of wall clock and
//! the median request time.
//!
//!     cargo run --release &            # the server on 127.0.0.1:8080
//!     cargo run --release --example ik_http_bench -- [--addr 127.0.0.1:8080] [--batch 1000] [--rounds 10] [--timeout-ms 50]

use std::time::Instant;

use baxter_kinematics::kinematics::fk::hand_pose;
use baxter_kinematics::model::{JointVector, KinematicModel, Robot};
use rand::{Rng, SeedableRng};
use serde_json::{Value, json};

#[tokio::main(flavor = "current_thread")]
async fn main() {
    let mut addr = "127.0.0.1:8080".to_string();
    let mut batch = 1000usize;
    let mut rounds = 10usize;
    let mut timeout_ms = 50.0f64;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--addr" => addr = args.next().expect("--addr HOST:PORT"),
            "--batch" => batch = args.next().and_then(|v| v.parse().ok()).expect("--batch N"),
            "--timeout-ms" => timeout_ms = args.next().and_then(|v| v.parse().ok()).expect("--timeout-ms MS"),
            "--rounds" => rounds = args.next().and_then(|v| v.parse().ok()).expect("--rounds N"),
            _ => {}
        }
    }
    let robot = Robot::embedded();
    let arm = &robot.left;
    let chain = arm.chain(KinematicModel::Urdf);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(20150601);
    let targets: Vec<Value> = (0..batch)
        .map(|_| {
            let q: JointVector =
                std::array::from_fn(|k| rng.random_range(arm.limits[k].lower..=arm.limits[k].upper));
            let x = hand_pose(chain, &q);
            let o = x.quaternion_xyzw();
            json!({
                "position": {"x": x.translation.x, "y": x.translation.y, "z": x.translation.z},
                "orientation": {"x": o[0], "y": o[1], "z": o[2], "w": o[3]}
            })
        })
        .collect();
    let body = serde_json::to_vec(&json!({"targets": targets, "timeout_ms": timeout_ms})).expect("json");
    let client = reqwest::Client::new();
    let url = format!("http://{addr}/ik");
    let mut times = Vec::with_capacity(rounds);
    let mut solved = 0usize;
    let t_all = Instant::now();
    for _ in 0..rounds {
        let t0 = Instant::now();
        let res = client
            .post(&url)
            .header("content-type", "application/json")
            .body(body.clone())
            .send()
            .await
            .expect("request");
        assert_eq!(res.status().as_u16(), 200);
        let v: Value = res.json().await.expect("json");
        times.push(t0.elapsed().as_secs_f64());
        solved +=
            v["results"].as_array().expect("results").iter().filter(|r| r["status"] == "solved").count();
    }
    let wall = t_all.elapsed().as_secs_f64();
    times.sort_by(f64::total_cmp);
    println!(
        "ik_http batch={batch} rounds={rounds}: {:.0} targets/s, median request {:.1} ms, solved {:.3}%",
        (batch * rounds) as f64 / wall,
        times[rounds / 2] * 1e3,
        100.0 * solved as f64 / (batch * rounds) as f64
    );
}
