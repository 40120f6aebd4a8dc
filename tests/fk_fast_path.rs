//! The fast /fk answer paths (hand-written JSON, parallel batch parts) write exactly what
//! serde_json writes for the response types: the same tokens as the body's own re-serialisation,
//! and every number in the shortest form that reads back to its value (serde_json's own format).
//! (Numbers are checked on their own because serde_json's default parser may be 1 ulp off, so a
//! parsed-and-reserialised body can differ in a last digit that the server wrote correctly.)

mod common;

use baxter_kinematics::api::fk::FkResponse;
use baxter_kinematics::api::wire::OneOrMany;
use common::*;
use serde_json::{Value, json};

async fn raw_post(app: &TestApp, body: &Value) -> (u16, Option<String>, String) {
    let res = app.client.post(app.url("/fk")).json(body).send().await.unwrap();
    let status = res.status().as_u16();
    let len = res.headers().get("content-length").map(|v| v.to_str().unwrap().to_string());
    (status, len, res.text().await.unwrap())
}

#[tokio::test]
async fn fast_answers_are_byte_for_byte_serde_json() {
    let app = spawn_app().await;
    let q = |i: usize| {
        json!([0.1 * (i % 7) as f64, -0.5, 0.2, 1.0 + 0.001 * i as f64, -0.3, 0.5, 0.002 * (i % 1000) as f64])
    };
    let tool = json!({"position": {"x": 0.01, "y": -0.02, "z": 0.1}, "rpy": {"roll": 0.1, "pitch": 0.2, "yaw": -0.3}});
    let bodies = [
        json!({"joints": q(1)}),
        json!({"joints": q(2), "angle_unit": "deg", "frame": "shoulder", "model": "dh"}),
        json!({"joints": q(3), "tool": tool, "arm": "right"}),
        json!({"joints": q(4), "links": true}),
        json!({"configurations": (0..10).map(q).collect::<Vec<_>>()}),
        json!({"configurations": (0..1500).map(q).collect::<Vec<_>>(), "frame": "arm_mount", "tool": tool}),
        json!({"configurations": (0..300).map(q).collect::<Vec<_>>(), "links": true}),
    ];
    for body in bodies {
        let (status, len, text) = raw_post(&app, &body).await;
        assert_eq!(status, 200, "{text}");
        assert_eq!(len.as_deref(), Some(text.len().to_string().as_str()), "an exact Content-Length");
        let parsed: FkResponse = serde_json::from_str(&text).unwrap();
        let again = serde_json::to_string(&parsed).unwrap();
        let (ours, theirs) = (split_numbers(&text), split_numbers(&again));
        assert_eq!(ours.0, theirs.0, "the same structure");
        for n in &ours.1 {
            let x: f64 = n.parse().unwrap();
            assert_eq!(zmij::Buffer::new().format_finite(x), n, "shortest form");
        }
        match (body.get("configurations"), parsed.body) {
            (Some(c), OneOrMany::Many { results }) => assert_eq!(results.len(), c.as_array().unwrap().len()),
            (None, OneOrMany::One(_)) => {}
            (_, other) => panic!("the wrong form of answer: {other:?}"),
        }
    }
}

/// The text outside numbers (joined with `#`) and the numbers, of a JSON text.
fn split_numbers(text: &str) -> (String, Vec<String>) {
    let (mut rest, mut numbers, mut in_string, mut num) = (String::new(), Vec::new(), false, String::new());
    let mut prev = ' ';
    for c in text.chars() {
        if in_string {
            rest.push(c);
            if c == '"' && prev != '\\' {
                in_string = false;
            }
        } else if c.is_ascii_digit()
            || (num.is_empty() && c == '-')
            || (!num.is_empty() && "+-.eE".contains(c))
        {
            num.push(c);
        } else {
            if !num.is_empty() {
                numbers.push(std::mem::take(&mut num));
                rest.push('#');
            }
            in_string = c == '"';
            rest.push(c);
        }
        prev = c;
    }
    (rest, numbers)
}
