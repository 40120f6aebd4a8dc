//! `POST /fk`: forward kinematics, single or batch.

use axum::Json;
use axum::extract::State;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use super::error::{ApiError, Errors, Problem};
use super::extract::ApiJson;
use super::types::{
    AngleUnit, ArmName, FrameName, JointVectorSchema, ModelName, PoseIn, PoseOut, Units,
    parse_joint_positions, parse_pose, single_or_batch,
};
use super::{AppState, run_blocking};
use crate::kinematics::fk::joint_frames;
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
    pub joints: Option<Value>,
    /// A batch of joint vectors; the response has `results` in the same order.
    #[schema(value_type = Option<Vec<JointVectorSchema>>)]
    #[serde(default)]
    pub configurations: Option<Vec<Value>>,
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
    ApiJson(req): ApiJson<FkRequest>,
) -> Result<Json<FkResponse>, ApiError> {
    let arm = state.robot.arm(req.arm.into());
    let unit = req.angle_unit;
    let (is_batch, items) = single_or_batch(
        req.joints.as_ref(),
        req.configurations.as_ref(),
        "joints",
        "configurations",
        state.limits.max_batch,
    )?;
    let mut errors = Errors::default();
    let tool = req.tool.as_ref().and_then(|t| errors.take(parse_pose(t, "/tool", unit)));
    let configs: Vec<JointVector> = items
        .iter()
        .filter_map(|(ptr, v)| errors.take(parse_joint_positions(v, ptr, arm, unit, req.check_limits)))
        .collect();
    errors.finish()?;

    let chain = *arm.chain(req.model.into());
    let x_frame_base = arm.x_base_frame(req.frame.into()).inverse();
    let links = req.links;
    let compute = move || -> Vec<FkResult> {
        configs.iter().map(|q| fk_result(&chain, &x_frame_base, q, tool.as_ref(), links, unit)).collect()
    };
    let mut results = if items.len() >= BLOCKING_BATCH { run_blocking(compute).await? } else { compute() };

    let mut resp = FkResponse {
        arm: req.arm,
        frame: req.frame,
        model: req.model,
        units: Units::new(unit),
        pose: None,
        links: None,
        results: None,
    };
    if is_batch {
        resp.results = Some(results);
    } else {
        let r = results.pop().ok_or_else(ApiError::internal)?;
        resp.pose = Some(r.pose);
        resp.links = r.links;
    }
    Ok(Json(resp))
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
