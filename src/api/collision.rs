//! `POST /collision`: is the whole robot (both arms, head, torso, pedestal) in collision, with
//! itself, with obstacles and with the objects its hands hold; optionally the distances. Single
//! (`joints`) or batch (`configurations`). The checker is [`crate::collision`].

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::endpoint::{Endpoint, Reply};
use super::error::{ApiError, Errors, FieldError};
use super::wire::envelope::{Answer, Head, Names, Problems};
use super::wire::joints::BothArms;
use super::wire::world::{MAX_LENGTH, WorldInput, WorldOptions};
use super::wire::{AngleUnit, BothArmsName, CommonOptions, JointInput, Takes, Units};
use crate::collision::query::{DistanceReport, PairHit, RobotState, Scene, Scratch};
use crate::collision::{CollisionModel, untucked};
use crate::model::{Robot, Side};

/// A collision request.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({"joints": {"left": [0, -0.55, 0, 0.75, 0, 1.26, 0]}, "distances": true}))]
pub struct CollisionRequest {
    /// The common options: `arm` only `both` (the default: the whole robot is checked),
    /// `angle_unit` (joints and `head_pan`), `check_limits`; no `frame` (obstacles are in the
    /// base frame, attached objects in their hand's), `model` or `tool`.
    #[serde(flatten)]
    pub common: CommonOptions,
    /// One configuration: both arms' joints; an arm left out of `{"left", "right"}` is at the
    /// Baxter SDK's untucked pose (`{}`: both arms untucked).
    #[schema(value_type = Option<BothArms>)]
    pub joints: Option<JointInput>,
    /// A batch of configurations; the answer has `results` in the same order.
    #[schema(value_type = Option<Vec<BothArms>>)]
    pub configurations: Option<Vec<JointInput>>,
    /// The world: `head_pan`, `obstacles`, `attached`, `padding`.
    #[serde(flatten)]
    pub world: WorldOptions,
    /// Pairs not checked in this request: link, obstacle or attached-object names.
    #[serde(default)]
    pub allowed_pairs: Vec<[String; 2]>,
    /// Also the minimum distance, the closest pair and the near pairs (default false).
    #[serde(default)]
    pub distances: bool,
    /// Near pairs are those closer than this \[m\] (default 0.05).
    pub distance_threshold: Option<f64>,
    /// Yes/no answers only (default false): each configuration's check stops at its first
    /// contact, `colliding` is left empty, and a batch runs on every core. Not with `distances`.
    #[serde(default)]
    pub first_contact_only: bool,
}

/// A pair in contact.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct ContactOut {
    /// First party (link, obstacle or attached-object name).
    pub a: String,
    /// Second party.
    pub b: String,
    /// Penetration depth of the padded shapes \[m\].
    pub depth: Option<f64>,
}

impl ContactOut {
    /// Each pair of `hits`, named as in `scene`.
    pub fn of(scene: &Scene, hits: &[PairHit]) -> Vec<ContactOut> {
        let name = |p| scene.name(p).to_string();
        hits.iter().map(|h| ContactOut { a: name(h.a), b: name(h.b), depth: h.depth }).collect()
    }
}

/// The pairs in contact, with their depths, of the robot at `state`.
pub fn contacts_at(scene: &Scene, scratch: &mut Scratch, state: &RobotState) -> Vec<ContactOut> {
    scene.update(scratch, state);
    let mut hits = Vec::new();
    scene.colliding(scratch, true, &mut hits);
    ContactOut::of(scene, &hits)
}

/// The closest pair.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct ClosestOut {
    /// First party.
    pub a: String,
    /// Second party.
    pub b: String,
    /// The point of `a` nearest `b` (base frame) \[m\].
    #[schema(min_items = 3, max_items = 3)]
    pub point_a: [f64; 3],
    /// The point of `b` nearest `a` \[m\].
    #[schema(min_items = 3, max_items = 3)]
    pub point_b: [f64; 3],
    /// Signed distance of the padded shapes \[m\].
    pub distance: f64,
}

/// A near pair.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct PairOut {
    /// First party.
    pub a: String,
    /// Second party.
    pub b: String,
    /// Signed distance \[m\].
    pub distance: f64,
}

/// The answer for one configuration.
#[serde_with::skip_serializing_none]
#[derive(Debug, Default, Serialize, Deserialize, ToSchema)]
pub struct CollisionResult {
    /// Whether any checked pair is in contact.
    pub in_collision: bool,
    /// Every pair in contact.
    pub colliding: Vec<ContactOut>,
    /// With `distances`: the minimum signed distance \[m\] (negative: a penetration depth).
    pub min_distance: Option<f64>,
    /// With `distances`: the closest pair and its witness points.
    pub closest: Option<ClosestOut>,
    /// With `distances`: every pair closer than `distance_threshold`.
    pub pairs: Option<Vec<PairOut>>,
}

/// What every collision answer echoes.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct CollisionHead {
    /// Always `both`.
    pub arm: BothArmsName,
    /// Units.
    pub units: Units,
    /// Link pairs and obstacle pairs checked.
    pub checked_pairs: usize,
}

impl Head for CollisionHead {
    const ANSWER: &'static str = "CollisionResponse";
}

/// The answer: the echo, then one configuration's result fields (with `joints`) or `results`
/// in the order of `configurations`.
pub type CollisionResponse = Answer<CollisionHead, CollisionResult>;

super::endpoint::post_handler! {
    /// Self-collision and obstacles of the whole robot.
    ///
    /// Both arms (an omitted arm at the SDK's untucked pose), the head at `head_pan`, obstacles,
    /// attached objects, `padding`, `allowed_pairs`; with `distances`, the minimum distance, the
    /// closest pair with witness points and the pairs under `distance_threshold`.
    collision: CollisionOp, "/collision", tag "collision", body CollisionRequest,
    ok (status = 200, description = "Collision answer (or answers)", body = CollisionResponse),
    invalid "Invalid request (limits, shapes, sizes, names, caps)"
}

/// The validated request.
pub struct CollisionProblems {
    model: std::sync::Arc<CollisionModel>,
    world: WorldInput,
    unit: AngleUnit,
    states: Problems<RobotState>,
    distances: bool,
    threshold: f64,
    first_contact_only: bool,
}

/// `POST /collision` as an [`Endpoint`].
pub struct CollisionOp;

/// The robot's state of both arms' joints `joints` at `pointer` (an arm not given is at its
/// untucked pose, as are both with `{}`), the head at `head_pan` \[rad\]. The pointer is built
/// only when an error needs it.
fn arms_state(
    robot: &Robot,
    joints: &JointInput,
    head_pan: f64,
    pointer: impl FnOnce() -> String,
    unit: AngleUnit,
    check: bool,
) -> Result<RobotState, Vec<FieldError>> {
    let mut s = RobotState { head_pan, ..RobotState::default() };
    *s.arm_mut(Side::Left) = untucked(Side::Left);
    *s.arm_mut(Side::Right) = untucked(Side::Right);
    if matches!(joints, JointInput::Json(serde_json::Value::Object(m)) if m.is_empty()) {
        return Ok(s);
    }
    let b = joints.both_positions(pointer, robot, unit, check)?;
    for (side, q) in [(Side::Left, b.left), (Side::Right, b.right)] {
        if let Some(q) = q {
            *s.arm_mut(side) = q;
        }
    }
    Ok(s)
}

impl Endpoint for CollisionOp {
    const TAKES: Takes = Takes::WHOLE_ROBOT;
    type Request = CollisionRequest;
    type Valid = CollisionProblems;

    fn validate(req: Self::Request, state: &AppState, _: Option<&str>) -> Result<Self::Valid, ApiError> {
        let mut errors = Errors::default();
        let c = req.common.validate(Self::TAKES, &mut errors);
        let problems =
            Problems::select(req.joints, req.configurations, Names::JOINTS, state.limits.max_batch)
                .map_err(|e| errors.fail(e))?;
        let model = state.collision.clone();
        let (world, rest) =
            req.world.validate(state, None, &req.allowed_pairs, c.unit, c.check_limits, &mut errors);
        let head_pan = rest.head_pan;
        let threshold = match req.distance_threshold {
            None => 0.05,
            Some(t) if t.is_finite() && (0.0..=MAX_LENGTH).contains(&t) => t,
            Some(t) => {
                errors.push("/distance_threshold", format!("must be between 0 and {MAX_LENGTH} m (got {t})"));
                0.05
            }
        };
        let states = problems.validate(&mut errors, |pointer, joints| {
            arms_state(&state.robot, &joints, head_pan, || pointer.get(), c.unit, c.check_limits)
        });
        if req.first_contact_only && req.distances {
            errors.push("/first_contact_only", "first_contact_only answers yes or no: not with distances");
        }
        errors.finish()?;
        Ok(CollisionProblems {
            model,
            world,
            unit: c.unit,
            states,
            distances: req.distances,
            threshold,
            first_contact_only: req.first_contact_only,
        })
    }

    fn heavy(v: &Self::Valid) -> bool {
        v.states.len() >= super::endpoint::BLOCKING_BATCH || v.distances && v.states.len() > 4
    }

    fn answer(v: Self::Valid) -> Result<Reply, ApiError> {
        let scene = v.world.scene(&v.model)?;
        if v.first_contact_only {
            // The broad phase and the first contact end each check; both cores share the batch.
            let hits = crate::collision::batch_in_collision(&scene, &v.states.items, 0.0);
            let results =
                hits.into_iter().map(|in_collision| CollisionResult { in_collision, ..Default::default() });
            return Self::reply(&v, &scene, results.collect());
        }
        let one =
            |scratch: &mut Scratch, hits: &mut Vec<PairHit>, report: &mut DistanceReport, s: &RobotState| {
                scene.update(scratch, s);
                let name = |p| scene.name(p).to_string();
                if v.distances {
                    scene.distances(scratch, v.threshold, report);
                    CollisionResult {
                        in_collision: !report.colliding.is_empty(),
                        colliding: ContactOut::of(&scene, &report.colliding),
                        min_distance: report.closest.map(|c| c.distance),
                        closest: report.closest.map(|c| ClosestOut {
                            a: name(c.a),
                            b: name(c.b),
                            point_a: c.point_a,
                            point_b: c.point_b,
                            distance: c.distance,
                        }),
                        pairs: Some(
                            report
                                .near
                                .iter()
                                .map(|p| PairOut { a: name(p.a), b: name(p.b), distance: p.distance })
                                .collect(),
                        ),
                    }
                } else {
                    // Without distances, one configuration: its pairs with their depths. A batch:
                    // the yes/no answer, its first pair only is cheap; the pairs without depths.
                    scene.colliding(scratch, !v.states.is_batch, hits);
                    CollisionResult {
                        in_collision: !hits.is_empty(),
                        colliding: ContactOut::of(&scene, hits),
                        ..Default::default()
                    }
                }
            };
        let results: Vec<CollisionResult> = v
            .states
            .items
            .par_chunks(256)
            .flat_map_iter(|chunk| {
                let mut scratch = Scratch::new(&v.model);
                let (mut hits, mut report) = (Vec::new(), DistanceReport::default());
                chunk.iter().map(|s| one(&mut scratch, &mut hits, &mut report, s)).collect::<Vec<_>>()
            })
            .collect();
        Self::reply(&v, &scene, results)
    }
}

impl CollisionOp {
    fn reply(v: &CollisionProblems, scene: &Scene, results: Vec<CollisionResult>) -> Result<Reply, ApiError> {
        let checked_pairs = scene.checked_pairs();
        let units = Units::new(v.unit);
        let head = CollisionHead { arm: BothArmsName::Both, units, checked_pairs };
        let answer = CollisionResponse { head, body: v.states.answer(results)? };
        Reply::json(&answer)
    }
}
