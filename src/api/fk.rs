//! `POST /fk`: forward kinematics, single or batch.

use axum::body::{Body, Bytes};
use axum::extract::State;
use axum::http::{HeaderValue, header};
use axum::response::Response;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::batch_body::split_joint_batch;
use super::error::{ApiError, Errors, Problem};
use super::extract::{JsonObjectBytes, parse_json};
use super::joints::JointsIn;
use super::types::{
    AngleUnit, ArmName, FrameName, JointVectorSchema, ModelName, PoseIn, PoseOut, Units, parse_pose,
    single_or_batch,
};
use super::{AppState, bytes_response, run_blocking};
use crate::kinematics::fk::{hand_pose, joint_frames};
use crate::math::Se3;
use crate::model::{JOINT_NAMES, JointVector, N_JOINTS};

fn yes() -> bool {
    true
}

/// A forward kinematics request: `joints` (one configuration) or `configurations` (a batch).
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({"arm": "left", "joints": {"s0": 0.0, "s1": -0.55, "e0": 0.0, "e1": 0.75, "w0": 0.0, "w1": 1.26, "w2": 0.0}}))]
pub struct FkRequest {
    /// Which arm (default `left`).
    #[serde(default)]
    pub arm: ArmName,
    /// Frame of the returned poses (default `base`).
    #[serde(default)]
    pub frame: FrameName,
    /// Kinematic model (default `urdf`).
    #[serde(default)]
    pub model: ModelName,
    /// Unit of every angle in the request and response (default `rad`).
    #[serde(default)]
    pub angle_unit: AngleUnit,
    /// Reject joint values outside the URDF limits (default true).
    #[serde(default = "yes")]
    pub check_limits: bool,
    /// One joint vector.
    #[schema(value_type = Option<JointVectorSchema>)]
    #[serde(default)]
    pub joints: Option<JointsIn>,
    /// A batch of joint vectors; the response has `results` in the same order.
    #[schema(value_type = Option<Vec<JointVectorSchema>>)]
    #[serde(default)]
    pub configurations: Option<Vec<JointsIn>>,
    /// Also return every joint frame (`s0` … `w2`), the hand and the tool.
    #[serde(default)]
    pub links: bool,
    /// A tool centre point relative to the hand frame; the returned pose is the tool's.
    #[serde(default)]
    pub tool: Option<PoseIn>,
}

/// A named frame's pose.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct LinkPose {
    /// `s0` … `w2` (the joint's frame after its rotation: the URDF child link), `hand` or `tool`.
    pub name: String,
    /// The frame's pose in the request's `frame`.
    pub pose: PoseOut,
}

/// The forward kinematics of one configuration.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct FkResult {
    /// The end-effector pose (the hand, or the tool when one is given) in `frame`.
    pub pose: PoseOut,
    /// With `links: true`: every joint frame, then `hand` (and `tool`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub links: Option<Vec<LinkPose>>,
}

/// The answer to a forward kinematics request.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct FkResponse {
    /// The arm.
    pub arm: ArmName,
    /// The frame of every pose.
    pub frame: FrameName,
    /// The kinematic model used.
    pub model: ModelName,
    /// Units of the response.
    pub units: Units,
    /// Single request: the end-effector pose.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pose: Option<PoseOut>,
    /// Single request with `links: true`: every frame.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub links: Option<Vec<LinkPose>>,
    /// Batch request: one result per configuration, in order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub results: Option<Vec<FkResult>>,
}

/// Batches at least this large are computed on the blocking pool.
const BLOCKING_BATCH: usize = 256;

/// Configurations per parallel work item of a large batch (computed and serialised together).
const CHUNK: usize = 512;

/// Bodies at least this long that name `configurations` are read by [`split_joint_batch`].
const FAST_READ_BYTES: usize = 2048;

/// Bytes reserved per serialised result (a pose is about 480 bytes of JSON).
const RESULT_BYTES: usize = 512;

/// Forward kinematics.
///
/// The end-effector pose for one joint vector (`joints`) or many (`configurations`), in the
/// base, arm-mount or shoulder frame, with the exact URDF model or the paper's DH table.
#[utoipa::path(
    post,
    path = "/fk",
    tag = "kinematics",
    request_body = FkRequest,
    responses(
        (status = 200, description = "The pose (or poses)", body = FkResponse),
        (status = 400, description = "Malformed JSON", body = Problem, content_type = "application/problem+json"),
        (status = 413, description = "Body too large", body = Problem, content_type = "application/problem+json"),
        (status = 415, description = "Not JSON", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "Invalid request (limits, lengths, names, options)", body = Problem, content_type = "application/problem+json"),
    )
)]
pub async fn fk(
    State(state): State<AppState>,
    JsonObjectBytes(body): JsonObjectBytes,
) -> Result<Response, ApiError> {
    let max_batch = state.limits.max_batch;
    let req = parse_fk_request(&body, max_batch)?;
    drop(body);
    let arm = state.robot.arm(req.arm.into());
    let unit = req.angle_unit;
    // The usual shapes are checked here without a pointer string per item; any other shape gets
    // its error from `single_or_batch`.
    let (is_batch, items): (bool, &[JointsIn]) = match (&req.joints, &req.configurations) {
        (Some(j), None) => (false, std::slice::from_ref(j)),
        (None, Some(c)) if !c.is_empty() && c.len() <= max_batch => (true, c.as_slice()),
        (j, c) => {
            single_or_batch(j.as_ref(), c.as_ref(), "joints", "configurations", max_batch)?;
            return Err(ApiError::internal());
        }
    };
    let pointer = |i: usize| if is_batch { format!("/configurations/{i}") } else { "/joints".to_string() };
    let mut errors = Errors::default();
    let tool = req.tool.as_ref().and_then(|t| errors.take(parse_pose(t, "/tool", unit)));
    let mut configs: Vec<JointVector> = Vec::with_capacity(items.len());
    for (i, item) in items.iter().enumerate() {
        if let Some(q) = errors.take(item.positions(|| pointer(i), arm, unit, req.check_limits)) {
            configs.push(q);
        }
    }
    errors.finish()?;

    let chain = *arm.chain(req.model.into());
    let x_frame_base = arm.x_base_frame(req.frame.into()).inverse();
    let links = req.links;
    let head = FkResponse {
        arm: req.arm,
        frame: req.frame,
        model: req.model,
        units: Units::new(unit),
        pose: None,
        links: None,
        results: None,
    };
    if !is_batch {
        let r = fk_result(&chain, &x_frame_base, &configs[0], tool.as_ref(), links, unit);
        if links {
            let resp = FkResponse { pose: Some(r.pose), links: r.links, ..head };
            return json_response(&resp, RESULT_BYTES * 10);
        }
        // `pose` follows `units` in the response: reopen the object and append it.
        let mut out = Vec::with_capacity(RESULT_BYTES + 128);
        serde_json::to_writer(&mut out, &head).map_err(serialise_error)?;
        out.pop();
        out.extend_from_slice(b",\"pose\":");
        super::json_out::write_pose(&mut out, &r.pose);
        out.push(b'}');
        return Ok(bytes_response("application/json", out));
    }
    let write_results = move |configs: &[JointVector], out: &mut Vec<u8>| -> Result<(), ApiError> {
        for (i, q) in configs.iter().enumerate() {
            if i > 0 {
                out.push(b',');
            }
            let r = fk_result(&chain, &x_frame_base, q, tool.as_ref(), links, unit);
            super::json_out::write_fk_result(out, &r).map_err(serialise_error)?;
        }
        Ok(())
    };
    let per_result = RESULT_BYTES * if links { 10 } else { 1 };
    let mut out = serde_json::to_vec(&head).map_err(serialise_error)?;
    // `results` is the last field of the response: reopen the object and append it.
    debug_assert_eq!(out.last(), Some(&b'}'));
    out.pop();
    out.extend_from_slice(b",\"results\":[");
    if configs.len() < BLOCKING_BATCH {
        out.reserve(configs.len() * per_result + 2);
        write_results(&configs, &mut out)?;
    } else {
        // Large batches: computed and serialised in parallel chunks, off the async workers.
        let chunks = run_blocking(move || {
            configs
                .par_chunks(CHUNK)
                .map(|c| {
                    let mut buf = super::body::pooled_buffer(c.len() * per_result);
                    write_results(c, &mut buf).map(|()| buf)
                })
                .collect::<Result<Vec<Vec<u8>>, ApiError>>()
        })
        .await??;
        // The parts go out as they are, one frame each, with their total as Content-Length.
        let mut parts = Vec::with_capacity(2 * chunks.len() + 1);
        parts.push(Bytes::from(out));
        for (i, c) in chunks.into_iter().enumerate() {
            if i > 0 {
                parts.push(Bytes::from_static(b","));
            }
            parts.push(super::body::pooled_part(c));
        }
        parts.push(Bytes::from_static(b"]}"));
        let mut res = Response::new(Body::new(super::body::Parts::new(parts)));
        res.headers_mut().insert(header::CONTENT_TYPE, HeaderValue::from_static("application/json"));
        return Ok(res);
    }
    out.extend_from_slice(b"]}");
    Ok(bytes_response("application/json", out))
}

/// The request in `body`: a batch of plain joint arrays is read by [`split_joint_batch`], the
/// other fields (and any other body) by serde, with the same answer either way.
pub fn parse_fk_request(body: &[u8], max_batch: usize) -> Result<FkRequest, ApiError> {
    // Small bodies (single requests, a few configurations) gain nothing from a second reader.
    let large_batch =
        body.len() >= FAST_READ_BYTES && memchr::memmem::find(body, b"\"configurations\"").is_some();
    if let Some(split) = large_batch.then(|| split_joint_batch(body, "configurations", max_batch)).flatten() {
        if let Ok(mut req) = parse_json::<FkRequest>(&split.rest) {
            req.configurations = Some(split.items);
            return Ok(req);
        }
    }
    parse_json(body)
}

fn serialise_error(e: serde_json::Error) -> ApiError {
    tracing::error!(error = %e, "cannot serialise a response");
    ApiError::internal()
}

/// `value` as an `application/json` response, serialised into a buffer of `capacity` bytes.
fn json_response<T: Serialize>(value: &T, capacity: usize) -> Result<Response, ApiError> {
    let mut out = Vec::with_capacity(capacity);
    serde_json::to_writer(&mut out, value).map_err(serialise_error)?;
    Ok(bytes_response("application/json", out))
}

/// The FK answer of one configuration `q` \[rad\] with poses in the frame whose inverse pose is
/// `x_frame_base`.
pub fn fk_result(
    chain: &crate::model::Chain,
    x_frame_base: &Se3,
    q: &JointVector,
    x_hand_tool: Option<&Se3>,
    links: bool,
    unit: AngleUnit,
) -> FkResult {
    if !links {
        let x_frame_hand = *x_frame_base * hand_pose(chain, q);
        let x_frame_ee = match x_hand_tool {
            Some(t) => x_frame_hand * *t,
            None => x_frame_hand,
        };
        return FkResult { pose: PoseOut::from_se3(&x_frame_ee, unit), links: None };
    }
    let frames = joint_frames(chain, q);
    let x_frame_hand = *x_frame_base * frames.x_base_hand;
    let x_frame_ee = match x_hand_tool {
        Some(t) => x_frame_hand * *t,
        None => x_frame_hand,
    };
    let links = links.then(|| {
        let mut v: Vec<LinkPose> = (0..N_JOINTS)
            .map(|k| LinkPose {
                name: JOINT_NAMES[k].to_string(),
                pose: PoseOut::from_se3(&(*x_frame_base * frames.x_base_joint[k]), unit),
            })
            .collect();
        v.push(LinkPose { name: "hand".into(), pose: PoseOut::from_se3(&x_frame_hand, unit) });
        if x_hand_tool.is_some() {
            v.push(LinkPose { name: "tool".into(), pose: PoseOut::from_se3(&x_frame_ee, unit) });
        }
        v
    });
    FkResult { pose: PoseOut::from_se3(&x_frame_ee, unit), links }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fast batch reader and serde read every body alike: the same request, or the same error.
    #[test]
    fn batch_bodies_read_alike_both_ways() {
        let q = "[0.1, -0.5, 0.25, 1.5, -0.3, 0.5, 0.002]";
        let tool = r#"{"position": {"x": 0.01, "y": -0.02, "z": 0.1}, "rpy": {"roll": 0.1, "pitch": 0.2, "yaw": -0.3}}"#;
        let bodies = [
            format!(r#"{{"configurations": [{q}, {q}]}}"#),
            format!(r#"{{"arm": "right", "configurations": [{q}], "frame": "shoulder", "tool": {tool}}}"#),
            format!(
                r#"{{"configurations": [{q}], "angle_unit": "deg", "check_limits": false, "links": true}}"#
            ),
            format!(r#"{{"configurations": [{q}], "joints": {q}}}"#),
            format!(r#"{{"configurations": [{q}], "arm": "middle"}}"#),
            format!(r#"{{"configurations": [{q}], "arm": "left", "arm": "right"}}"#),
            format!(r#"{{"configurations": [{q}], "bogus": 1}}"#),
            format!(r#"{{"configurations": [{q}], "tool": {{"position": {{"x": 1, "x": 2}}}}}}"#),
            format!(r#"{{"configurations": [{q}], "model": null}}"#),
            format!(r#"{{"configurations": [{q}, {q}, {q}, {q}]}}"#),
            format!(r#"{{"configurations": [{q}, [1, 2, 3]]}}"#),
            format!(r#"{{"configurations": [{q}, [1, 2, 3, 4, 5, 6, NaN]]}}"#),
            format!(r#"{{"configurations": [{q}, [1e-5, 2, 3, 4, 5, 6, 7], {{"s0": 1, "left_w2": 2}}]}}"#),
            format!(r#"{{"configurations": [{q}, {{"s0": 1, "s0": 2}}]}}"#),
            format!(r#"{{"configurations": [{q}, [1, 2, 3, 4, 5, 6, 1e400]]}}"#),
            format!(r#"{{"configurations": [{q}], "x": {}{}}}"#, "[".repeat(5000), "]".repeat(5000)),
            format!(r#"{{"configurations": [{q}], "tool": {}{}}}"#, "[".repeat(5000), "]".repeat(5000)),
        ];
        for body in &bodies {
            // Padded with blanks, so that the batch reader reads them.
            let body = &format!("{body}{}", " ".repeat(FAST_READ_BYTES));
            let fast = parse_fk_request(body.as_bytes(), 3);
            let general = parse_json::<FkRequest>(body.as_bytes());
            assert_eq!(format!("{fast:?}"), format!("{general:?}"), "{body}");
        }
        assert!(split_joint_batch(bodies[1].as_bytes(), "configurations", 3).is_some());
    }
}
