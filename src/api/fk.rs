//! `POST /fk`: forward kinematics, single or batch.
//!
//! Large batches of plain joint arrays are read and written by the fenced fast path
//! ([`crate::api::fast_fk`]); everything else goes the general way, with the same answers.

use axum::body::Bytes;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::endpoint::{Endpoint, OneOrBoth, Reply, serialise_error};
use super::error::{ApiError, Errors};
use super::extract::parse_json;
use super::fast_fk::batch_body::{single_joint_array, split_joint_batch};
use super::fast_fk::{body, json_out};
use super::wire::joints::{BothJoints, JointsOrBothArms};
use super::wire::{
    Answer, ArmName, BothArmsName, Common, CommonOptions, FrameName, Head, JointInput, ModelName, Names,
    OneOrMany, PoseOut, Problems, Takes, Units,
};
use crate::kinematics::fk::{end_effector, hand_pose, joint_frames};
use crate::math::Se3;
use crate::model::{Chain, JOINT_NAMES, JointVector, N_JOINTS};

/// A forward kinematics request: `joints` (one configuration) or `configurations` (a batch).
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({"arm": "left", "joints": {"s0": 0.0, "s1": -0.55, "e0": 0.0, "e1": 0.75, "w0": 0.0, "w1": 1.26, "w2": 0.0}}))]
pub struct FkRequest {
    /// The common options (`arm`, `frame`, `model`, `angle_unit`, `check_limits`, `tool`).
    #[serde(flatten)]
    pub common: CommonOptions,
    /// One joint vector (with `"arm": "both"`: both arms' joints, an arm left out not computed).
    #[schema(value_type = Option<JointsOrBothArms>)]
    pub joints: Option<JointInput>,
    /// A batch of joint vectors; the response has `results` in the same order.
    #[schema(value_type = Option<Vec<JointsOrBothArms>>)]
    pub configurations: Option<Vec<JointInput>>,
    /// Also return every joint frame (`s0` … `w2`), the hand and the tool.
    #[serde(default)]
    pub links: bool,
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

/// What every FK answer echoes.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct FkHead {
    /// The arm.
    pub arm: ArmName,
    /// The frame of every pose.
    pub frame: FrameName,
    /// The kinematic model used.
    pub model: ModelName,
    /// Units of the response.
    pub units: Units,
}

impl Head for FkHead {
    const ANSWER: &'static str = "FkResponse";
}

/// The answer to a forward kinematics request: the head, then `pose` (and `links`) or `results`.
pub type FkResponse = Answer<FkHead, FkResult>;

super::endpoint::one_or_both_answer! {
    /// The answer of forward kinematics: one arm's, or with `"arm": "both"` each arm's part keyed by arm.
    FkAnswer = FkResponse | FkBothResponse
}

/// The forward kinematics of both arms' configuration (`"arm": "both"`): each arm's answer
/// keyed by arm (only the arms the request gave).
#[serde_with::skip_serializing_none]
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct FkBothResult {
    /// The left arm's answer.
    pub left: Option<FkResult>,
    /// The right arm's answer.
    pub right: Option<FkResult>,
}

/// What a both-arm FK answer echoes.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct FkBothHead {
    /// `both`.
    pub arm: BothArmsName,
    /// The frame of every pose (`arm_mount` and `shoulder`: each arm's own).
    pub frame: FrameName,
    /// The kinematic model used.
    pub model: ModelName,
    /// Units of the response.
    pub units: Units,
}

impl Head for FkBothHead {
    const ANSWER: &'static str = "FkBothResponse";
}

/// The answer to a both-arm forward kinematics request (`"arm": "both"`).
pub type FkBothResponse = Answer<FkBothHead, FkBothResult>;

/// Configurations per parallel work item of a large batch (computed and serialised together).
const CHUNK: usize = 512;

/// Batches at least this large are computed on the blocking pool, in parallel chunks.
const BLOCKING_BATCH: usize = 256;

/// Bodies at least this long that name `configurations` are read by [`split_joint_batch`].
const FAST_READ_BYTES: usize = 2048;
/// Bodies shorter than this may be a single plain request (`{"joints": [7 numbers]}`).
const SINGLE_READ_BYTES: usize = 512;

/// Bytes reserved per serialised result (a pose is about 480 bytes of JSON).
const RESULT_BYTES: usize = 512;

super::endpoint::post_handler! {
    /// Forward kinematics.
    ///
    /// The end-effector pose for one joint vector (`joints`) or many (`configurations`), in the
    /// base, arm-mount or shoulder frame, with the exact URDF model or the paper's DH table.
    fk: Fk, "/fk", tag "kinematics", body FkRequest,
    ok (status = 200, description = "The pose (or poses); with `\"arm\": \"both\"` an FkBothResponse, each arm's part keyed by arm", body = FkAnswer),
    invalid "Invalid request (limits, lengths, names, options)"
}

/// The validated both-arm FK request.
pub struct FkBoth {
    common: Common,
    /// Each arm's chain, left then right.
    chains: [Chain; 2],
    /// Each arm's `x_frame_base`.
    x_frame_base: [Se3; 2],
    links: bool,
    configs: Problems<BothJoints>,
}

/// The validated one-arm FK request.
pub struct FkOne {
    common: Common,
    chain: Chain,
    x_frame_base: Se3,
    links: bool,
    configs: Problems<JointVector>,
}

/// `POST /fk` as an [`Endpoint`].
pub struct Fk;

impl Endpoint for Fk {
    const TAKES: Takes = Takes { both_arms: true, calibration: true, ..Takes::ONE_ARM };
    type Request = FkRequest;
    type Valid = OneOrBoth<FkOne, FkBoth>;

    fn parse(body: &[u8], state: &AppState) -> Result<FkRequest, ApiError> {
        parse_fk_request(body, state.limits.max_batch)
    }

    fn validate(req: Self::Request, state: &AppState, _: Option<&str>) -> Result<Self::Valid, ApiError> {
        let mut errors = Errors::default();
        let common = req.common.validate(Self::TAKES, &mut errors);
        let problems =
            Problems::select(req.joints, req.configurations, Names::JOINTS, state.limits.max_batch)
                .map_err(|e| errors.fail(e))?;
        if common.both {
            let robot = &state.robot;
            let configs = problems.validate(&mut errors, |pointer, item| {
                item.both_positions(|| pointer.get(), robot, common.unit, common.check_limits)
            });
            errors.finish()?;
            let (model, frame) = (common.model.into(), common.frame.into());
            return Ok(OneOrBoth::Both(Box::new(FkBoth {
                common,
                chains: [*robot.left.chain(model), *robot.right.chain(model)],
                x_frame_base: [
                    robot.left.x_base_frame(frame).inverse(),
                    robot.right.x_base_frame(frame).inverse(),
                ],
                links: req.links,
                configs,
            })));
        }
        let robot = common.robot(&state.robot);
        let arm = robot.arm(common.side());
        let configs = problems.validate(&mut errors, |pointer, item| {
            item.positions(|| pointer.get(), arm, common.unit, common.check_limits)
        });
        errors.finish()?;
        Ok(OneOrBoth::One(FkOne {
            common,
            chain: *arm.chain(common.model.into()),
            x_frame_base: arm.x_base_frame(common.frame.into()).inverse(),
            links: req.links,
            configs,
        }))
    }

    fn heavy(valid: &Self::Valid) -> bool {
        match valid {
            OneOrBoth::One(v) => v.configs.len() >= BLOCKING_BATCH,
            OneOrBoth::Both(v) => v.configs.len() >= BLOCKING_BATCH / 2,
        }
    }

    fn answer(v: Self::Valid) -> Result<Reply, ApiError> {
        let v = match v {
            OneOrBoth::One(v) => v,
            OneOrBoth::Both(v) => return answer_both(*v),
        };
        let c = v.common;
        let head = FkHead { arm: c.arm, frame: c.frame, model: c.model, units: c.units() };
        let result = |q: &JointVector| {
            fk_result(&v.chain, &v.x_frame_base, q, c.x_hand_tool.as_ref(), v.links, c.unit)
        };
        let per_result = RESULT_BYTES * if v.links { 10 } else { 1 };
        if !v.configs.is_batch {
            let r = result(&v.configs.items[0]);
            if v.links {
                return Reply::json(&FkResponse { head, body: OneOrMany::One(r) });
            }
            // `pose` follows `units` in the answer: reopen the object and append it.
            let mut out = Vec::with_capacity(per_result + 128);
            crate::api::wire::json::to_writer(&mut out, &head).map_err(serialise_error)?;
            out.pop();
            out.extend_from_slice(b",\"pose\":");
            json_out::write_pose(&mut out, &r.pose);
            out.push(b'}');
            return Ok(Reply::Json(out));
        }
        let write_results = |configs: &[JointVector], out: &mut Vec<u8>| -> Result<(), ApiError> {
            for (i, q) in configs.iter().enumerate() {
                if i > 0 {
                    out.push(b',');
                }
                write_fk_result(out, &result(q)).map_err(serialise_error)?;
            }
            Ok(())
        };
        let configs = &v.configs.items;
        // `results` is the last field of the answer: reopen the object and append it.
        let mut out = crate::api::wire::json::to_vec(&head).map_err(serialise_error)?;
        out.pop();
        out.extend_from_slice(b",\"results\":[");
        if configs.len() < BLOCKING_BATCH {
            out.reserve(configs.len() * per_result + 2);
            write_results(configs, &mut out)?;
            out.extend_from_slice(b"]}");
            return Ok(Reply::Json(out));
        }
        // Large batches: computed and serialised in parallel chunks, sent as they are.
        let chunks = configs
            .par_chunks(CHUNK)
            .map(|c| {
                let mut buf = body::pooled_buffer(c.len() * per_result);
                write_results(c, &mut buf).map(|()| buf)
            })
            .collect::<Result<Vec<Vec<u8>>, ApiError>>()?;
        let mut parts = Vec::with_capacity(2 * chunks.len() + 1);
        parts.push(Bytes::from(out));
        for (i, c) in chunks.into_iter().enumerate() {
            if i > 0 {
                parts.push(Bytes::from_static(b","));
            }
            parts.push(body::pooled_part(c));
        }
        parts.push(Bytes::from_static(b"]}"));
        Ok(Reply::JsonParts(parts))
    }
}

/// The both-arm answer: each arm's FK (the single-arm computation, bit for bit) keyed by arm.
fn answer_both(v: FkBoth) -> Result<Reply, ApiError> {
    let c = v.common;
    let head = FkBothHead { arm: BothArmsName::Both, frame: c.frame, model: c.model, units: c.units() };
    let one = |k: usize, q: &Option<JointVector>| {
        q.as_ref()
            .map(|q| fk_result(&v.chains[k], &v.x_frame_base[k], q, c.tools[k].as_ref(), v.links, c.unit))
    };
    let result = |b: &BothJoints| FkBothResult { left: one(0, &b.left), right: one(1, &b.right) };
    let results: Vec<FkBothResult> = if v.configs.len() < BLOCKING_BATCH {
        v.configs.items.iter().map(result).collect()
    } else {
        v.configs.items.par_iter().map(result).collect()
    };
    Reply::json(&FkBothResponse { head, body: v.configs.answer(results)? })
}

/// The request in `body`: a batch of plain joint arrays is read by [`split_joint_batch`], the
/// other fields (and any other body) by serde, with the same answer either way.
pub fn parse_fk_request(body: &[u8], max_batch: usize) -> Result<FkRequest, ApiError> {
    // The most common request of all, one plain joint array and no option: no serde at all.
    if body.len() < SINGLE_READ_BYTES
        && let Some(q) = single_joint_array(body, "joints")
    {
        // Every option at its serde default, as serde reads `{}`.
        static DEFAULTS: std::sync::LazyLock<CommonOptions> = std::sync::LazyLock::new(|| {
            serde_json::from_str("{}").expect("every common option has a default")
        });
        let common = DEFAULTS.clone();
        return Ok(FkRequest {
            common,
            joints: Some(JointInput::Array(q)),
            configurations: None,
            links: false,
        });
    }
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

/// Appends one FK result as serde_json would write it (results with links go through serde_json).
pub fn write_fk_result(out: &mut Vec<u8>, r: &FkResult) -> Result<(), serde_json::Error> {
    if r.links.is_some() {
        return crate::api::wire::json::to_writer(out, r);
    }
    out.extend_from_slice(b"{\"pose\":");
    json_out::write_pose(out, &r.pose);
    out.push(b'}');
    Ok(())
}

/// The FK answer of one configuration `q` \[rad\] with poses in the frame whose inverse pose is
/// `x_frame_base`.
pub fn fk_result(
    chain: &Chain,
    x_frame_base: &Se3,
    q: &JointVector,
    x_hand_tool: Option<&Se3>,
    links: bool,
    unit: super::wire::AngleUnit,
) -> FkResult {
    if !links {
        let x_frame_ee = end_effector(*x_frame_base * hand_pose(chain, q), x_hand_tool);
        return FkResult { pose: PoseOut::from_se3(&x_frame_ee, unit), links: None };
    }
    let frames = joint_frames(chain, q);
    let x_frame_hand = *x_frame_base * frames.x_base_hand;
    let x_frame_ee = end_effector(x_frame_hand, x_hand_tool);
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
    FkResult { pose: PoseOut::from_se3(&x_frame_ee, unit), links: Some(v) }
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
