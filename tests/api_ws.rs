//! `GET /ws` through tokio-tungstenite: every operation answered in order with its id and the very
//! answer of its POST, IK tracking seeded by the stream's previous solution, malformed messages
//! answered with their problem while the stream lives on, the stream's bounds (message size,
//! answers held, idle time, open streams), metrics per op, and authentication on the upgrade.

mod common;

use std::time::Duration;

use baxter_kinematics::api::ServiceLimits;
use baxter_kinematics::api::ops::OpsConfig;
use common::*;
use futures_util::{SinkExt, StreamExt};
use serde_json::{Value, json};
use tokio_tungstenite::tungstenite::Message;
use tokio_tungstenite::tungstenite::client::IntoClientRequest;
use tokio_tungstenite::tungstenite::protocol::frame::coding::CloseCode;

type Ws = tokio_tungstenite::WebSocketStream<tokio_tungstenite::MaybeTlsStream<tokio::net::TcpStream>>;

async fn connect(app: &TestApp) -> Ws {
    let (ws, res) =
        tokio_tungstenite::connect_async(format!("ws://{}/ws", app.addr())).await.expect("upgrade");
    assert_eq!(res.status().as_u16(), 101);
    ws
}

async fn send(ws: &mut Ws, v: &Value) {
    ws.send(Message::text(v.to_string())).await.expect("send");
}

/// The next text message, parsed; fails after 30 s.
async fn recv(ws: &mut Ws) -> Value {
    loop {
        let msg = tokio::time::timeout(Duration::from_secs(30), ws.next())
            .await
            .expect("an answer within 30 s")
            .expect("the stream goes on")
            .expect("a message");
        match msg {
            Message::Text(t) => return serde_json::from_str(t.as_str()).expect("an answer is JSON"),
            Message::Ping(_) | Message::Pong(_) => continue,
            other => panic!("expected a text answer, got {other:?}"),
        }
    }
}

/// The close frame the server sends next.
async fn close_code(ws: &mut Ws) -> CloseCode {
    loop {
        match tokio::time::timeout(Duration::from_secs(30), ws.next()).await.expect("closed within 30 s") {
            Some(Ok(Message::Close(Some(frame)))) => return frame.code,
            Some(Ok(Message::Close(None))) | None => panic!("closed without a code"),
            Some(Ok(_)) => continue,
            Some(Err(e)) => panic!("stream error before the close frame: {e}"),
        }
    }
}

fn q_a() -> Value {
    json!([0.1, -0.5, 0.2, 1.0, 0.1, 0.8, 0.1])
}

fn target_of(pose: &Value) -> Value {
    json!({"position": pose["position"], "orientation": pose["orientation"]})
}

#[tokio::test]
async fn every_op_is_answered_in_order_with_its_id_and_the_post_answer() {
    let app = spawn_app().await;
    let (_, fk) = app.post("/fk", &json!({"joints": q_a()})).await;
    let requests = [
        ("fk", json!({"joints": q_a(), "links": true}), json!(1)),
        ("ik", json!({"target": target_of(&fk["pose"]), "solutions": 2}), json!("two")),
        ("jacobian", json!({"joints": q_a()}), json!({"nested": [3]})),
        (
            "velocity",
            json!({"joints": q_a(), "joint_velocities": [0.1, 0.0, 0.0, 0.2, 0.0, 0.0, 0.3]}),
            json!(null),
        ),
        (
            "dynamics",
            json!({"joints": q_a(), "joint_velocities": vec![0.0; 7], "joint_accelerations": vec![0.5; 7]}),
            json!(5.5),
        ),
        ("fk", json!({"configurations": [q_a(), [0, 0, 0, 0, 0, 0, 0]]}), json!(6)),
    ];
    let mut ws = connect(&app).await;
    // All sent before any is read: pipelined.
    for (op, body, id) in &requests {
        send(&mut ws, &json!({"id": id, "op": op, "body": body})).await;
    }
    for (op, body, id) in &requests {
        let answer = recv(&mut ws).await;
        assert_eq!(&answer["id"], id, "in order, with the request's id");
        assert_eq!(answer["status"], 200, "{op}: {answer}");
        let (status, post) = app.post(&format!("/{op}"), body).await;
        assert_eq!(status, 200);
        assert_eq!(answer["body"], post, "{op}: the stream answers as the POST does");
    }
    assert!(recv_count(&app, "fk").await >= 2.0);
}

async fn recv_count(app: &TestApp, op: &str) -> f64 {
    let text = app.client.get(app.url("/metrics")).send().await.unwrap().text().await.unwrap();
    text.lines()
        .filter(|l| {
            l.starts_with("ws_messages_total{")
                && l.contains(&format!("op=\"{op}\""))
                && l.contains("status=\"200\"")
        })
        .filter_map(|l| l.rsplit(' ').next()?.parse::<f64>().ok())
        .sum()
}

#[tokio::test]
async fn metrics_count_messages_per_op() {
    let app = spawn_app().await;
    let before = recv_count(&app, "jacobian").await;
    let mut ws = connect(&app).await;
    for i in 0..3 {
        send(&mut ws, &json!({"id": i, "op": "jacobian", "body": {"joints": q_a()}})).await;
        assert_eq!(recv(&mut ws).await["status"], 200);
    }
    assert!(recv_count(&app, "jacobian").await >= before + 3.0);
    let text = app.client.get(app.url("/metrics")).send().await.unwrap().text().await.unwrap();
    assert!(text.contains("ws_streams_open"), "{text}");
}

#[tokio::test]
async fn ik_without_seed_tracks_the_previous_solution_or_closest() {
    let app = spawn_app().await;
    let mut ws = connect(&app).await;
    let (_, fk) = app.post("/fk", &json!({"joints": q_a()})).await;
    let a = target_of(&fk["pose"]);
    // The first solve has nothing to track: the default seed, as the POST.
    send(&mut ws, &json!({"id": 1, "op": "ik", "body": {"target": a}})).await;
    let first = recv(&mut ws).await;
    assert_eq!(first["body"]["status"], "solved", "{first}");
    let q1 = first["body"]["solutions"][0]["joints"].clone();

    // 2 mm further: seeded by q1, so the answer is the POST's with seed q1 (and close to q1).
    let mut b = a.clone();
    b["position"]["z"] = json!(a["position"]["z"].as_f64().unwrap() + 0.002);
    send(&mut ws, &json!({"id": 2, "op": "ik", "body": {"target": b}})).await;
    let second = recv(&mut ws).await;
    let (_, seeded) = app.post("/ik", &json!({"target": b, "seed": q1})).await;
    assert_eq!(second["body"], seeded, "seeded by the stream's previous solution");
    let (_, unseeded) = app.post("/ik", &json!({"target": b})).await;
    assert_ne!(
        second["body"]["solutions"][0]["distance_from_seed"], unseeded["solutions"][0]["distance_from_seed"],
        "the default seed would measure another distance"
    );
    let step = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"]
        .iter()
        .map(|k| {
            (second["body"]["solutions"][0]["joints"][k].as_f64().unwrap() - q1[k].as_f64().unwrap()).abs()
        })
        .fold(0.0, f64::max);
    assert!(step < 0.05, "tracking: no jump ({step} rad)");

    // Out of reach: no solution; the next solve starts from its closest joints.
    let far = json!({"position": {"x": 2.0, "y": 2.0, "z": 2.0}, "orientation": a["orientation"]});
    send(&mut ws, &json!({"id": 3, "op": "ik", "body": {"target": far, "timeout_ms": 5}})).await;
    let failed = recv(&mut ws).await;
    assert_ne!(failed["body"]["status"], "solved");
    let closest = failed["body"]["closest"]["joints"].clone();
    send(&mut ws, &json!({"id": 4, "op": "ik", "body": {"target": a}})).await;
    let after = recv(&mut ws).await;
    let (_, from_closest) = app.post("/ik", &json!({"target": a, "seed": closest})).await;
    assert_eq!(after["body"], from_closest, "seeded by the closest joints of the failure");

    // A given seed is kept; another arm has its own track (none yet: the default seed).
    send(&mut ws, &json!({"id": 5, "op": "ik", "body": {"target": a, "seed": q_a()}})).await;
    let (_, given) = app.post("/ik", &json!({"target": a, "seed": q_a()})).await;
    assert_eq!(recv(&mut ws).await["body"], given);
    let (_, fk_right) = app.post("/fk", &json!({"arm": "right", "joints": q_a()})).await;
    let r = target_of(&fk_right["pose"]);
    send(&mut ws, &json!({"id": 6, "op": "ik", "body": {"arm": "right", "target": r}})).await;
    let (_, right) = app.post("/ik", &json!({"arm": "right", "target": r})).await;
    assert_eq!(recv(&mut ws).await["body"], right);
}

#[tokio::test]
async fn malformed_messages_get_their_problem_and_the_stream_lives_on() {
    let app = spawn_app().await;
    let mut ws = connect(&app).await;
    let cases: Vec<(Message, Value, u16, Option<&str>)> = vec![
        (Message::text("{not json"), Value::Null, 400, None),
        (Message::text(r#"{"id": 7, "op": "nope", "body": {}}"#), json!(7), 422, Some("/op")),
        (Message::text(r#"{"id": 8, "body": {}}"#), json!(8), 422, Some("/op")),
        (Message::text(r#"{"id": 9, "op": "fk"}"#), json!(9), 422, Some("/body")),
        (Message::text(r#"{"id": 10, "op": "fk", "body": {}, "extra": 1}"#), json!(10), 422, Some("/extra")),
        (Message::text(r#"{"id": 11, "op": 5, "body": {}}"#), json!(11), 422, Some("/op")),
        (
            Message::text(r#"{"id": 12, "op": "fk", "body": {"joints": [9, 0, 0, 0, 0, 0, 0]}}"#),
            json!(12),
            422,
            Some("/joints/0"),
        ),
        (Message::text(r#"{"id": 13, "op": "fk", "body": [1, 2]}"#), json!(13), 422, None),
        (Message::text("[1, 2]"), Value::Null, 422, None),
        // An envelope given as an array of its fields is not read as one.
        (Message::text(r#"[14, "fk", {"joints": [0, 0, 0, 0, 0, 0, 0]}]"#), Value::Null, 422, Some("")),
        (Message::binary(vec![1u8, 2, 3]), Value::Null, 415, None),
    ];
    for (msg, id, status, pointer) in cases {
        let shown = format!("{msg:?}");
        ws.send(msg).await.expect("send");
        let answer = recv(&mut ws).await;
        assert_eq!(answer["id"], id, "{shown}: {answer}");
        assert_problem(answer["status"].as_u64().unwrap() as u16, &answer["body"], status, pointer);
    }
    send(&mut ws, &json!({"id": "still", "op": "fk", "body": {"joints": q_a()}})).await;
    let answer = recv(&mut ws).await;
    assert_eq!((answer["id"].as_str(), answer["status"].as_u64()), (Some("still"), Some(200)));
}

#[tokio::test]
async fn a_message_over_the_size_limit_closes_the_stream_with_1009() {
    let limits = ServiceLimits { ws_max_message: 4096, ..Default::default() };
    let app = spawn_app_with(limits).await;
    let mut ws = connect(&app).await;
    let big = json!({"id": 1, "op": "fk", "body": {"configurations": vec![q_a(); 200]}});
    assert!(big.to_string().len() > 4096);
    send(&mut ws, &big).await;
    assert_eq!(close_code(&mut ws).await, CloseCode::Size);
    // The server goes on serving others.
    let mut other = connect(&app).await;
    send(&mut other, &json!({"id": 2, "op": "fk", "body": {"joints": q_a()}})).await;
    assert_eq!(recv(&mut other).await["status"], 200);
}

#[tokio::test]
async fn an_idle_stream_is_closed() {
    let limits = ServiceLimits { ws_idle_timeout_ms: 300, ..Default::default() };
    let app = spawn_app_with(limits).await;
    let mut ws = connect(&app).await;
    send(&mut ws, &json!({"id": 1, "op": "fk", "body": {"joints": q_a()}})).await;
    assert_eq!(recv(&mut ws).await["status"], 200);
    let t0 = std::time::Instant::now();
    assert_eq!(close_code(&mut ws).await, CloseCode::Normal);
    assert!(t0.elapsed() >= Duration::from_millis(250), "closed after the idle time, not before");
}

#[tokio::test]
async fn many_pipelined_messages_with_few_answers_held_are_all_answered_in_order() {
    let limits = ServiceLimits { ws_max_in_flight: 4, ..Default::default() };
    let app = spawn_app_with(limits).await;
    let mut ws = connect(&app).await;
    let n = 2000;
    let (mut tx, mut rx) = ws.split();
    let writer = tokio::spawn(async move {
        for i in 0..n {
            tx.feed(Message::text(json!({"id": i, "op": "fk", "body": {"joints": q_a()}}).to_string()))
                .await
                .unwrap();
        }
        tx.flush().await.unwrap();
        tx
    });
    for i in 0..n {
        let msg = tokio::time::timeout(Duration::from_secs(30), rx.next()).await.unwrap().unwrap().unwrap();
        let v: Value = serde_json::from_str(msg.to_text().unwrap()).unwrap();
        assert_eq!((v["id"].as_i64(), v["status"].as_u64()), (Some(i), Some(200)));
    }
    let tx = writer.await.unwrap();
    ws = tx.reunite(rx).unwrap();
    ws.close(None).await.ok();
}

#[tokio::test]
async fn streams_over_the_cap_are_refused_with_503() {
    let limits = ServiceLimits { ws_max_streams: 1, ..Default::default() };
    let app = spawn_app_with(limits).await;
    let mut first = connect(&app).await;
    let refused = tokio_tungstenite::connect_async(format!("ws://{}/ws", app.addr())).await;
    match refused {
        Err(tokio_tungstenite::tungstenite::Error::Http(res)) => {
            assert_eq!(res.status().as_u16(), 503);
            let body: Value = serde_json::from_slice(res.body().as_deref().unwrap_or_default()).unwrap();
            assert_problem(503, &body, 503, None);
        }
        other => panic!("expected a 503 answer, got {other:?}"),
    }
    // Closing the first frees its place.
    first.close(None).await.ok();
    drop(first);
    let mut again = None;
    for _ in 0..50 {
        if let Ok((ws, _)) = tokio_tungstenite::connect_async(format!("ws://{}/ws", app.addr())).await {
            again = Some(ws);
            break;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    let mut again = again.expect("a place again once the first stream closed");
    send(&mut again, &json!({"id": 1, "op": "fk", "body": {"joints": q_a()}})).await;
    assert_eq!(recv(&mut again).await["status"], 200);
}

#[tokio::test]
async fn the_upgrade_needs_the_token_when_one_is_set() {
    let ops = OpsConfig { auth_token: Some("s3cret".into()), ..Default::default() };
    let app = spawn_app_ops(ServiceLimits::default(), ops).await;
    match tokio_tungstenite::connect_async(format!("ws://{}/ws", app.addr())).await {
        Err(tokio_tungstenite::tungstenite::Error::Http(res)) => assert_eq!(res.status().as_u16(), 401),
        other => panic!("expected 401, got {other:?}"),
    }
    let mut req = format!("ws://{}/ws", app.addr()).into_client_request().unwrap();
    req.headers_mut().insert("authorization", "Bearer s3cret".parse().unwrap());
    let (mut ws, res) = tokio_tungstenite::connect_async(req).await.expect("upgrade with the token");
    assert_eq!(res.status().as_u16(), 101);
    send(&mut ws, &json!({"id": 1, "op": "fk", "body": {"joints": q_a()}})).await;
    assert_eq!(recv(&mut ws).await["status"], 200);
}

#[tokio::test]
async fn a_plain_get_is_a_problem_not_an_upgrade() {
    let app = spawn_app().await;
    let res = app.client.get(app.url("/ws")).send().await.unwrap();
    assert_eq!(res.status().as_u16(), 400);
    assert_eq!(res.headers()["content-type"], "application/problem+json");
    let body: Value = res.json().await.unwrap();
    assert_problem(400, &body, 400, None);
    assert!(body["detail"].as_str().unwrap().contains("WebSocket"), "{body}");
    let (status, body) = app.post("/ws", &json!({})).await;
    assert_problem(status, &body, 405, None);
}
