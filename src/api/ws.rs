//! `GET /ws`: one WebSocket, many requests.
//!
//! Each text message is one request `{"id": any, "op": "fk" | "ik" | "jacobian" | "velocity" |
//! "dynamics" | "collision" | "workspace" | "trajectory" | "simulate" | "calibrate", "body": {...}}` (every
//! [`crate::api::Op`]), `body` exactly the POST body of that endpoint; each is answered,
//! in order, by one text message `{"id", "status", "body"}`: the request's `id` (verbatim; `null`
//! when it could not be read), the HTTP status the POST would have had, and its answer or
//! problem+json. The body runs through [`crate::api::dispatch`], the very path of the POST
//! handlers, so an answer is byte for byte the POST answer.
//!
//! - **Tracking**: an `ik` request (a single `target`) without `seed` is seeded by this stream's
//!   previous `ik` solution for the same arm, or by its `closest` joints after a failure; so a
//!   stream of nearby targets follows one branch without jumps.
//! - **Malformed messages** (not JSON, no or unknown `op`, no `body`, a binary message) get their
//!   problem+json answer with the matching status, and the stream goes on. Envelope problems point
//!   into the message (`/op`); problems of a `body` point into the body, as over HTTP.
//! - **Bounded cost**: a message is at most `ws_max_message` bytes (a larger one closes the
//!   stream with code 1009); at most `ws_max_in_flight` answers are held for one write, so a client
//!   that does not read its answers is not read either; a stream idle for `ws_idle_timeout` is
//!   closed (code 1000); at most `ws_max_streams` streams are open at once (the upgrade of one
//!   more is answered 503). Requests are answered one after another, each within its endpoint's
//!   own caps (batch sizes, IK time budgets).
//! - Metrics: `ws_messages_total{op, status}`, `ws_streams_open`.
//! - Authentication, CORS and the request layers apply to the upgrade request like any other.

use std::time::Duration;

use axum::extract::State;
use axum::extract::ws::{
    CloseFrame, Message, WebSocket, WebSocketUpgrade, rejection::WebSocketUpgradeRejection,
};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use futures_util::{FutureExt, SinkExt, StreamExt};
use serde::Deserialize;
use serde_json::value::RawValue;
use serde_json::{Map, Value};
use tokio::sync::OwnedSemaphorePermit;

use crate::api::endpoint::Op;
use crate::api::error::{ApiError, FieldError, Problem};
use crate::api::extract::starts_object;
use crate::api::wire::pointer::from_path;
use crate::api::{AppState, dispatch};
use crate::model::{JOINT_NAMES, JointVector, N_JOINTS};

/// Bodies up to this size of operations other than `ik` are answered on the stream's own task
/// (they cost microseconds); larger ones and every `ik` run on the blocking pool.
const INLINE_BODY: usize = 16 * 1024;

/// Close code: the message is larger than the limit (RFC 6455, 1009).
const CLOSE_TOO_BIG: u16 = 1009;
/// Close code: normal closure (RFC 6455, 1000).
const CLOSE_NORMAL: u16 = 1000;

/// `GET /ws`: upgrades to a WebSocket stream of requests and answers.
#[utoipa::path(
    get,
    path = "/ws",
    tag = "streaming",
    summary = "A WebSocket stream of compute requests.",
    description = "Upgrades to a WebSocket. Each text message is one request \
`{\"id\": any, \"op\": \"fk\" | \"ik\" | \"jacobian\" | \"velocity\" | \"dynamics\" | \"collision\" | \"workspace\" | \"trajectory\" | \"simulate\" | \"calibrate\", \"body\": {...}}` with \
`body` the POST body of that endpoint; answers come in order as `{\"id\", \"status\", \"body\"}` (the \
HTTP status and the answer or problem+json the POST would have had; answers are JSON, so a `format` \
asking for a picture or CSV is a 422 at `/format`). An `ik` request without `seed` \
is seeded by the stream's previous solution for the same arm (its `closest` after a failure). A \
malformed message is answered with its problem and the stream goes on. Bounded: message size, answers \
held for one write, idle time, open streams (server flags `--ws-*`).",
    responses(
        (status = 101, description = "Switched to the WebSocket protocol"),
        (status = 400, description = "Not a WebSocket upgrade request", body = Problem, content_type = "application/problem+json"),
        (status = 503, description = "As many streams open as the server allows; retry after the given seconds", body = Problem, content_type = "application/problem+json",
            headers(("Retry-After" = u64, description = "Seconds"))),
    ),
)]
pub async fn ws(
    State(state): State<AppState>,
    upgrade: Result<WebSocketUpgrade, WebSocketUpgradeRejection>,
) -> Response {
    let upgrade = match upgrade {
        Ok(u) => u,
        Err(e) => {
            let status = e.status();
            return ApiError::from_status(
                if status == StatusCode::METHOD_NOT_ALLOWED { status } else { StatusCode::BAD_REQUEST },
                format!("GET /ws takes a WebSocket upgrade request: {}", e.body_text()),
            )
            .into_response();
        }
    };
    let Ok(permit) = state.ws_streams.clone().try_acquire_owned() else {
        return ApiError::overloaded(1).into_response();
    };
    let max = state.limits.ws_max_message;
    upgrade
        .max_message_size(max)
        .max_frame_size(max)
        .on_upgrade(move |socket| serve(socket, state, permit))
        .into_response()
}

/// Serves one stream until the client closes it, it idles out, or it breaks a limit.
async fn serve(mut socket: WebSocket, state: AppState, _permit: OwnedSemaphorePermit) {
    metrics::gauge!("ws_streams_open").increment(1.0);
    let idle = Duration::from_millis(state.limits.ws_idle_timeout_ms);
    let max_in_flight = state.limits.ws_max_in_flight.max(1);
    let mut tracking = Tracking::default();
    let mut unflushed = 0usize;
    loop {
        // Read on while messages are already there (answers are fed, not flushed); when none
        // is, write out what was answered and wait, at most the idle timeout.
        let next = match socket.next().now_or_never() {
            Some(next) => next,
            None => {
                if unflushed > 0 {
                    if socket.flush().await.is_err() {
                        break;
                    }
                    unflushed = 0;
                }
                match tokio::time::timeout(idle, socket.next()).await {
                    Ok(next) => next,
                    Err(_) => {
                        let reason = format!("idle for {} s", idle.as_secs_f64());
                        close(&mut socket, CLOSE_NORMAL, reason).await;
                        break;
                    }
                }
            }
        };
        let answer = match next {
            None | Some(Ok(Message::Close(_))) => break,
            Some(Ok(Message::Text(text))) => answer(&state, &mut tracking, text.as_bytes()).await,
            Some(Ok(Message::Binary(_))) => {
                let e = ApiError::unsupported_media_type(
                    "send each request as a text message (JSON), not binary",
                );
                count("invalid", e.status);
                envelope_answer(None, e.status, &e.problem_bytes())
            }
            Some(Ok(Message::Ping(_) | Message::Pong(_))) => continue,
            Some(Err(e)) => {
                let text = e.to_string();
                if text.contains("too long") || text.contains("Space limit") {
                    let reason = format!("a message is at most {} bytes", state.limits.ws_max_message);
                    close(&mut socket, CLOSE_TOO_BIG, reason).await;
                }
                break;
            }
        };
        if socket.feed(Message::text(answer)).await.is_err() {
            break;
        }
        unflushed += 1;
        if unflushed >= max_in_flight {
            if socket.flush().await.is_err() {
                break;
            }
            unflushed = 0;
        }
    }
    metrics::gauge!("ws_streams_open").decrement(1.0);
}

async fn close(socket: &mut WebSocket, code: u16, reason: String) {
    let _ = socket.send(Message::Close(Some(CloseFrame { code, reason: reason.into() }))).await;
}

/// A request message as first read: the body stays raw bytes for [`dispatch`].
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Envelope<'a> {
    #[serde(borrow, default)]
    id: Option<&'a RawValue>,
    op: Option<std::borrow::Cow<'a, str>>,
    #[serde(borrow, default)]
    body: Option<&'a RawValue>,
}

/// Only the `id` of a message whose envelope is wrong otherwise.
#[derive(Deserialize)]
struct IdOnly<'a> {
    #[serde(borrow, default)]
    id: Option<&'a RawValue>,
}

/// The answer message to one request message.
async fn answer(state: &AppState, tracking: &mut Tracking, text: &[u8]) -> String {
    // serde's derive would also read the envelope from an array `[id, op, body]`.
    let envelope: Envelope = match serde_json::from_slice(text) {
        Ok(_) if !starts_object(text) => {
            let err = ApiError::invalid_field("", "a message is {\"id\", \"op\", \"body\"}: found an array");
            count("invalid", err.status);
            return envelope_answer(None, err.status, &err.problem_bytes());
        }
        Ok(e) => e,
        Err(e) => {
            let id = serde_json::from_slice::<IdOnly>(text).ok().and_then(|i| i.id);
            let err = if e.is_syntax() || e.is_eof() {
                ApiError::malformed_json(format!("the message is not valid JSON: {e}"))
            } else {
                let (pointer, detail) = envelope_error(text);
                ApiError::invalid_field(pointer, detail)
            };
            count("invalid", err.status);
            return envelope_answer(id, err.status, &err.problem_bytes());
        }
    };
    let id = envelope.id;
    let mut errors = Vec::new();
    let op = match envelope.op.as_deref() {
        None => {
            errors.push(FieldError::new("/op", format!("give the operation: one of {}", op_names())));
            None
        }
        Some(name) => {
            let op = Op::from_name(name);
            if op.is_none() {
                errors.push(FieldError::new(
                    "/op",
                    format!("unknown operation `{name}`: one of {}", op_names()),
                ));
            }
            op
        }
    };
    if envelope.body.is_none() {
        errors.push(FieldError::new("/body", "give the request body of the operation (a JSON object)"));
    }
    let (Some(op), Some(body), true) = (op, envelope.body, errors.is_empty()) else {
        let err = ApiError::invalid(errors);
        count(op.map_or("invalid", Op::name), err.status);
        return envelope_answer(id, err.status, &err.problem_bytes());
    };

    let (status, bytes) = if op == Op::Ik {
        let seeded = tracking.seeded(body.get());
        let body = seeded.unwrap_or_else(|| body.get().as_bytes().to_vec());
        let st = state.clone();
        let (status, bytes) = match tokio::task::spawn_blocking(move || dispatch(&st, Op::Ik, &body)).await {
            Ok(r) => r,
            Err(_) => internal(),
        };
        if status == StatusCode::OK {
            tracking.learn(&bytes);
        }
        (status, bytes)
    } else if body.get().len() <= INLINE_BODY {
        dispatch(state, op, body.get().as_bytes())
    } else {
        let st = state.clone();
        let body = body.get().as_bytes().to_vec();
        tokio::task::spawn_blocking(move || dispatch(&st, op, &body)).await.unwrap_or_else(|_| internal())
    };
    count(op.name(), status);
    envelope_answer(id, status, &bytes)
}

fn internal() -> (StatusCode, Vec<u8>) {
    let e = ApiError::internal();
    (e.status, e.problem_bytes())
}

fn op_names() -> String {
    Op::ALL.iter().map(|op| op.name()).collect::<Vec<_>>().join(", ")
}

/// The pointer and message of an envelope that does not read (`op` of the wrong type, an unknown
/// field, named by the path), from a second, path-tracking pass.
fn envelope_error(text: &[u8]) -> (String, String) {
    let mut de = serde_json::Deserializer::from_slice(text);
    match serde_path_to_error::deserialize::<_, Envelope>(&mut de) {
        Ok(_) => (String::new(), "a message is {\"id\", \"op\", \"body\"}".into()),
        Err(e) => {
            let inner = crate::api::wire::words::serde_detail(e.inner());
            (from_path(e.path()), format!("a message is {{\"id\", \"op\", \"body\"}}: {inner}"))
        }
    }
}

/// `{"id":…,"status":…,"body":…}` from the request's raw id and the answer's bytes.
fn envelope_answer(id: Option<&RawValue>, status: StatusCode, body: &[u8]) -> String {
    let id = id.map_or("null", |r| r.get());
    let body = std::str::from_utf8(body).unwrap_or("null");
    let mut out = String::with_capacity(id.len() + body.len() + 32);
    out.push_str("{\"id\":");
    out.push_str(id);
    out.push_str(",\"status\":");
    out.push_str(status.as_str());
    out.push_str(",\"body\":");
    out.push_str(body);
    out.push('}');
    out
}

fn count(op: &'static str, status: StatusCode) {
    let status: &'static str = match status.as_u16() {
        200 => "200",
        400 => "400",
        413 => "413",
        415 => "415",
        422 => "422",
        500 => "500",
        503 => "503",
        _ => "other",
    };
    metrics::counter!("ws_messages_total", "op" => op, "status" => status).increment(1);
}

/// A stream's previous IK solution of each arm \[rad\]: the seed of its next `ik` without one.
#[derive(Default)]
struct Tracking {
    left: Option<JointVector>,
    right: Option<JointVector>,
}

impl Tracking {
    fn get(&self, arm: &str) -> Option<JointVector> {
        match arm {
            "left" => self.left,
            "right" => self.right,
            _ => None,
        }
    }

    /// The body with `seed` set from the previous solution, when it is a single-target `ik`
    /// without a seed and there is one; `None` leaves the body as it is.
    fn seeded(&self, body: &str) -> Option<Vec<u8>> {
        if self.left.is_none() && self.right.is_none() {
            return None;
        }
        let Ok(Value::Object(mut map)) = serde_json::from_str::<Value>(body) else { return None };
        if map.get("seed").is_some_and(|s| !s.is_null()) || map.get("targets").is_some_and(|t| !t.is_null()) {
            return None;
        }
        let arm = map.get("arm").and_then(Value::as_str).unwrap_or("left").to_string();
        let scale = if map.get("angle_unit").and_then(Value::as_str) == Some("deg") {
            180.0 / std::f64::consts::PI
        } else {
            1.0
        };
        let as_json = |q: JointVector| Value::from(q.iter().map(|v| v * scale).collect::<Vec<f64>>());
        let seed = if arm == "both" {
            let mut both = Map::new();
            for side in ["left", "right"] {
                if let Some(q) = self.get(side) {
                    both.insert(side.into(), as_json(q));
                }
            }
            Value::Object(both)
        } else {
            as_json(self.get(&arm)?)
        };
        map.insert("seed".into(), seed);
        serde_json::to_vec(&map).ok()
    }

    /// Keeps the first solution of an `ik` answer (or its closest joints) as the next seed.
    fn learn(&mut self, answer: &[u8]) {
        let Ok(v) = serde_json::from_slice::<Value>(answer) else { return };
        let joints = match v["solutions"].get(0) {
            Some(s) => &s["joints"],
            None => &v["closest"]["joints"],
        };
        let scale = if v["units"]["angle"] == "deg" { std::f64::consts::PI / 180.0 } else { 1.0 };
        let read = |j: &Value| -> Option<JointVector> {
            let mut q = [0.0; N_JOINTS];
            for (k, name) in JOINT_NAMES.iter().enumerate() {
                q[k] = j.get(name)?.as_f64()? * scale;
            }
            Some(q)
        };
        match v["arm"].as_str() {
            Some("left") => self.left = read(joints).or(self.left),
            Some("right") => self.right = read(joints).or(self.right),
            Some("both") => {
                self.left = read(&joints["left"]).or(self.left);
                self.right = read(&joints["right"]).or(self.right);
            }
            _ => {}
        }
    }
}
