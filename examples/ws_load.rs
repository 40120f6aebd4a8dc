//! WebSocket load of `GET /ws` on a running server, over one connection, in two parts:
//!
//! 1. **FK pipelined**: `{"id", "op": "fk", "body": {"joints": [...]}}` messages kept `--window`
//!    in flight (configurations drawn inside the limits with a fixed seed) for `--fk-seconds`;
//!    every answer is checked (the request's id, in order, status 200, a pose in the body).
//!    Reports the FK messages per second.
//! 2. **IK tracking**: one `ik` message every `1 / --ik-hz` seconds, without `seed` (the stream
//!    seeds each from its previous solution), along a circle of `--radius` m in the y-z plane
//!    (hand orientation fixed, `--period` s a turn) for `--ik-seconds`; one in flight. Reports
//!    the round-trip times (p50, p99, p99.9, max), how many were solved, and the largest joint
//!    step between consecutive solutions (tracking: no jumps).
//!
//! Goals (issue 16): ≥ 50,000 FK messages/s and an IK round trip p99 ≤ 1 ms at 1 kHz; with
//! `--goals enforce` the exit status is 1 when one is missed (any protocol error always fails).
//! Traffic goes to the address given (loopback in scripts/ws_load.sh); every loop is bounded in
//! time.
//!
//!     cargo run --release &        # the server on 127.0.0.1:8080
//!     cargo run --release --example ws_load -- [--addr 127.0.0.1:8080] [--token T] [--window 256]
//!         [--fk-seconds 5] [--ik-seconds 5] [--ik-hz 1000] [--goals report|enforce]

use std::collections::VecDeque;
use std::sync::Arc;
use std::time::{Duration, Instant};

use baxter_kinematics::kinematics::fk::hand_pose;
use baxter_kinematics::math::{Se3, Vec3};
use baxter_kinematics::model::{JointVector, KinematicModel, N_JOINTS, Robot};
use futures_util::{SinkExt, StreamExt};
use rand::{Rng, SeedableRng};
use serde::Deserialize;
use serde_json::{Value, json};
use tokio::sync::Semaphore;
use tokio_tungstenite::tungstenite::Message;
use tokio_tungstenite::tungstenite::client::IntoClientRequest;

/// Command-line options.
struct Options {
    addr: String,
    token: Option<String>,
    window: usize,
    fk_seconds: f64,
    ik_seconds: f64,
    ik_hz: f64,
    radius: f64,
    period: f64,
    enforce: bool,
}

impl Options {
    fn parse() -> Self {
        let mut o = Options {
            addr: "127.0.0.1:8080".into(),
            token: None,
            window: 256,
            fk_seconds: 5.0,
            ik_seconds: 5.0,
            ik_hz: 1000.0,
            radius: 0.05,
            period: 2.0,
            enforce: false,
        };
        let mut args = std::env::args().skip(1);
        while let Some(a) = args.next() {
            let mut value = || args.next().unwrap_or_else(|| panic!("{a} needs a value"));
            match a.as_str() {
                "--addr" => o.addr = value(),
                "--token" => o.token = Some(value()),
                "--window" => o.window = value().parse().expect("--window N"),
                "--fk-seconds" => o.fk_seconds = value().parse().expect("--fk-seconds S"),
                "--ik-seconds" => o.ik_seconds = value().parse().expect("--ik-seconds S"),
                "--ik-hz" => o.ik_hz = value().parse().expect("--ik-hz HZ"),
                "--radius" => o.radius = value().parse().expect("--radius M"),
                "--period" => o.period = value().parse().expect("--period S"),
                "--goals" => o.enforce = value() == "enforce",
                other => panic!("unknown option {other}"),
            }
        }
        assert!(o.window >= 1 && o.fk_seconds > 0.0 && o.ik_seconds > 0.0 && o.ik_hz > 0.0);
        o
    }
}

/// The part of an answer every message's check reads (the body is skipped, not built).
#[derive(Deserialize)]
struct Answer {
    id: u64,
    status: u16,
}

/// The body of an answer, read in full.
fn body_of(text: &str) -> Value {
    let mut v: Value = serde_json::from_str(text).expect("an answer");
    v["body"].take()
}

type Ws = tokio_tungstenite::WebSocketStream<tokio_tungstenite::MaybeTlsStream<tokio::net::TcpStream>>;

async fn connect(o: &Options) -> Ws {
    let mut request = format!("ws://{}/ws", o.addr).into_client_request().expect("a ws:// URL");
    if let Some(token) = &o.token {
        request
            .headers_mut()
            .insert("authorization", format!("Bearer {token}").parse().expect("a header value"));
    }
    let (ws, response) =
        tokio_tungstenite::connect_async(request).await.unwrap_or_else(|e| panic!("GET /ws: {e}"));
    assert_eq!(response.status().as_u16(), 101, "the upgrade answer");
    ws
}

fn text_of(msg: Message) -> Option<String> {
    match msg {
        Message::Text(t) => Some(t.as_str().to_owned()),
        Message::Ping(_) | Message::Pong(_) | Message::Frame(_) => None,
        Message::Binary(_) => panic!("a binary message where text was expected"),
        Message::Close(c) => panic!("the server closed the stream: {c:?}"),
    }
}

/// Joint vectors drawn inside the limits (a margin of 0.01 rad), fixed seed.
fn configurations(robot: &Robot, n: usize) -> Vec<JointVector> {
    let arm = &robot.left;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(16);
    (0..n)
        .map(|_| {
            std::array::from_fn(|k| rng.random_range(arm.limits[k].lower + 0.01..=arm.limits[k].upper - 0.01))
        })
        .collect()
}

struct FkReport {
    answers: u64,
    seconds: f64,
}

/// Part 1: pipelined FK for `o.fk_seconds` (after a one-second warm-up that is not counted).
async fn fk_pipelined(o: &Options, robot: &Robot) -> FkReport {
    let ws = connect(o).await;
    let (mut sink, mut stream) = ws.split();
    let qs = configurations(robot, 1024);
    let bodies: Vec<String> = qs.iter().map(|q| json!({"joints": q}).to_string()).collect();
    let window = Arc::new(Semaphore::new(o.window));
    let warmup = Duration::from_secs(1);
    let total = warmup + Duration::from_secs_f64(o.fk_seconds);
    let started = Instant::now();

    let writer = {
        let window = window.clone();
        tokio::spawn(async move {
            let mut id: u64 = 0;
            while started.elapsed() < total {
                let permit = match window.clone().try_acquire_owned() {
                    Ok(p) => p,
                    Err(_) => {
                        // The window is full: send what is buffered, then wait for answers.
                        sink.flush().await.expect("flush");
                        window.clone().acquire_owned().await.expect("the semaphore stays open")
                    }
                };
                permit.forget();
                let body = &bodies[(id % bodies.len() as u64) as usize];
                let text = format!(r#"{{"id":{id},"op":"fk","body":{body}}}"#);
                sink.feed(Message::text(text)).await.expect("send");
                id += 1;
            }
            sink.flush().await.expect("flush");
            (sink, id)
        })
    };

    let mut expected: u64 = 0;
    let mut counted: u64 = 0;
    let mut t_count = None;
    loop {
        let Some(msg) = tokio::time::timeout(Duration::from_secs(10), stream.next())
            .await
            .expect("an answer within 10 s")
        else {
            panic!("the stream ended")
        };
        let Some(text) = text_of(msg.expect("a message")) else { continue };
        let answer: Answer =
            serde_json::from_str(&text).unwrap_or_else(|e| panic!("an answer `{text}`: {e}"));
        assert_eq!(answer.id, expected, "answers come in order with the request's id");
        assert_eq!(answer.status, 200, "FK answer {}: {text}", answer.id);
        if expected % 4096 == 0 {
            let body = body_of(&text);
            let q = &qs[(expected % qs.len() as u64) as usize];
            let p = hand_pose(robot.left.chain(KinematicModel::Urdf), q).translation;
            let got = &body["pose"]["position"];
            let d = Vec3::new(
                got["x"].as_f64().expect("x") - p.x,
                got["y"].as_f64().expect("y") - p.y,
                got["z"].as_f64().expect("z") - p.z,
            );
            assert!(d.norm() < 1e-9, "answer {expected}: the pose is {got}, FK says {p:?}");
        }
        expected += 1;
        window.add_permits(1);
        let elapsed = started.elapsed();
        if elapsed >= warmup {
            if t_count.is_none() {
                t_count = Some(Instant::now());
            }
            counted += 1;
        }
        if elapsed >= total && writer.is_finished() {
            break;
        }
    }
    let seconds = t_count.map_or(0.0, |t| t.elapsed().as_secs_f64());
    let (mut sink, sent) = writer.await.expect("the writer");
    // Drain what is still in flight, so that the stream closes cleanly.
    while expected < sent {
        let msg = stream.next().await.expect("an answer").expect("a message");
        if let Some(text) = text_of(msg) {
            let answer: Answer = serde_json::from_str(&text).expect("an answer");
            assert_eq!(answer.id, expected);
            expected += 1;
        }
    }
    sink.send(Message::Close(None)).await.ok();
    FkReport { answers: counted, seconds }
}

struct IkReport {
    sent: usize,
    solved: usize,
    late_ticks: usize,
    rtt_us: Vec<f64>,
    max_step: f64,
    seconds: f64,
}

/// Part 2: IK tracking at `o.ik_hz`, one request in flight, for `o.ik_seconds`.
async fn ik_tracking(o: &Options, robot: &Robot) -> IkReport {
    let mut ws = connect(o).await;
    let arm = &robot.left;
    // The circle's centre: the hand pose at a comfortable configuration in front of the robot.
    let q_centre: JointVector = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];
    let x_base_centre: Se3 = hand_pose(arm.chain(KinematicModel::Urdf), &q_centre);
    let o_xyzw = x_base_centre.quaternion_xyzw();
    let orientation = json!({"x": o_xyzw[0], "y": o_xyzw[1], "z": o_xyzw[2], "w": o_xyzw[3]});

    let step = Duration::from_secs_f64(1.0 / o.ik_hz);
    let n = (o.ik_seconds * o.ik_hz).round() as usize;
    let mut ticker = tokio::time::interval(step);
    ticker.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let mut report = IkReport {
        sent: 0,
        solved: 0,
        late_ticks: 0,
        rtt_us: Vec::with_capacity(n),
        max_step: 0.0,
        seconds: 0.0,
    };
    let mut previous: Option<JointVector> = None;
    let mut recent: VecDeque<Instant> = VecDeque::new();
    let started = Instant::now();
    for i in 0..n {
        let tick = ticker.tick().await;
        if tick.elapsed() > step {
            report.late_ticks += 1;
        }
        recent.push_back(Instant::now());
        let angle = std::f64::consts::TAU * (i as f64 / o.ik_hz) / o.period;
        let p = x_base_centre.translation
            + Vec3::new(0.0, o.radius * angle.cos() - o.radius, o.radius * angle.sin());
        let text = json!({
            "id": i,
            "op": "ik",
            "body": {"target": {"position": {"x": p.x, "y": p.y, "z": p.z}, "orientation": orientation}}
        })
        .to_string();
        let t0 = Instant::now();
        ws.send(Message::text(text)).await.expect("send");
        let text = loop {
            let msg = tokio::time::timeout(Duration::from_secs(10), ws.next())
                .await
                .expect("an answer within 10 s")
                .expect("the stream goes on")
                .expect("a message");
            if let Some(t) = text_of(msg) {
                break t;
            }
        };
        report.rtt_us.push(t0.elapsed().as_secs_f64() * 1e6);
        report.sent += 1;
        let answer: Answer = serde_json::from_str(&text).expect("an answer");
        assert_eq!(answer.id, i as u64, "answers carry the request's id");
        assert_eq!(answer.status, 200, "IK answer {i}: {text}");
        let body = body_of(&text);
        if body["status"] == "solved" {
            report.solved += 1;
            let j = &body["solutions"][0]["joints"];
            let q: JointVector = std::array::from_fn(|k| {
                j[baxter_kinematics::model::JOINT_NAMES[k]].as_f64().expect("a joint")
            });
            if let Some(prev) = previous {
                let jump = (0..N_JOINTS).map(|k| (q[k] - prev[k]).abs()).fold(0.0, f64::max);
                report.max_step = report.max_step.max(jump);
            }
            previous = Some(q);
        }
    }
    report.seconds = started.elapsed().as_secs_f64();
    ws.send(Message::Close(None)).await.ok();
    report
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let rank = ((p / 100.0) * sorted.len() as f64).ceil() as usize;
    sorted[rank.clamp(1, sorted.len()) - 1]
}

#[tokio::main(flavor = "current_thread")]
async fn main() {
    let o = Options::parse();
    let robot = Robot::embedded();

    println!(
        "== ws_load: ws://{}/ws, FK window {}, {} s; IK at {} Hz, {} s",
        o.addr, o.window, o.fk_seconds, o.ik_hz, o.ik_seconds
    );
    let fk = fk_pipelined(&o, &robot).await;
    let fk_rate = fk.answers as f64 / fk.seconds;
    let mut ik = ik_tracking(&o, &robot).await;
    ik.rtt_us.sort_by(f64::total_cmp);
    let (p50, p99, p999, max) = (
        percentile(&ik.rtt_us, 50.0),
        percentile(&ik.rtt_us, 99.0),
        percentile(&ik.rtt_us, 99.9),
        ik.rtt_us.last().copied().unwrap_or(f64::NAN),
    );

    println!();
    println!("| case | messages | rate | p50 µs | p99 µs | p99.9 µs | max µs | notes |");
    println!("| --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |");
    println!(
        "| fk pipelined (window {}) | {} | {:.0} msg/s | - | - | - | - | every answer in order, status 200 |",
        o.window, fk.answers, fk_rate
    );
    println!(
        "| ik tracking ({} Hz) | {} | {:.0} msg/s | {:.0} | {:.0} | {:.0} | {:.0} | solved {}/{}, largest joint step {:.4} rad, late ticks {} |",
        o.ik_hz,
        ik.sent,
        ik.sent as f64 / ik.seconds,
        p50,
        p99,
        p999,
        max,
        ik.solved,
        ik.sent,
        ik.max_step,
        ik.late_ticks
    );
    println!();
    let fk_ok = fk_rate >= 50_000.0;
    let ik_ok = p99 <= 1000.0;
    println!(
        "FK pipelined: {fk_rate:.0} messages/s (goal >= 50,000): {}",
        if fk_ok { "met" } else { "missed" }
    );
    println!(
        "IK tracking p99 round trip: {p99:.0} µs (goal <= 1,000 µs): {}",
        if ik_ok { "met" } else { "missed" }
    );
    if ik.solved != ik.sent {
        println!("FAIL: {} of {} tracking targets were not solved", ik.sent - ik.solved, ik.sent);
        std::process::exit(1);
    }
    if o.enforce && !(fk_ok && ik_ok) {
        println!("FAIL: a goal was missed");
        std::process::exit(1);
    }
}
