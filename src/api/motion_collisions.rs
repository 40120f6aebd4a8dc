//! The collision options of the motion endpoints (`/trajectory`, `/simulate`), flattened into
//! their requests: `check_collisions`, `on_collision`, and the world of `/collision`
//! (`other_arm`, `head_pan`, `obstacles`, `attached`, `padding`, `allowed_pairs`). The motion is
//! checked by [`crate::trajectory::collisions`] (conservative advancement: no contact deeper than
//! 0.1 mm is stepped over); the answer gains `collisions` (the first contact of each pair) and
//! `collision_free`.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::error::{ApiError, Errors};
use super::wire::world::{WorldInput, WorldOptions};
use super::wire::{AngleUnit, JointInput};
use crate::collision::CollisionModel;
use crate::collision::query::{Party, RobotState, Scene, Scratch};
use crate::model::{JointVector, N_JOINTS, Side};
use crate::trajectory::collisions::{ChordStop, MotionReport, MotionScene, attached_reach};

/// What to do when the motion collides.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum OnCollision {
    /// Answer the motion with its `collisions` (default).
    #[default]
    Report,
    /// `/trajectory` only: refuse it, 422 at `/waypoints/<i>` of the segment where the first
    /// contact begins.
    Reject,
}

/// Collision checking of the motion (flattened into the request).
#[derive(Clone, Debug, Default, Deserialize, ToSchema)]
pub struct MotionCollisionOptions {
    /// Check the whole motion for collisions (default false): against the robot's own body,
    /// `other_arm`, the head at `head_pan`, `obstacles` and `attached` objects, with `padding`.
    /// The answer then has `collisions` and `collision_free`; a Cartesian path stops before a
    /// collision (`stopped_by.reason` `collision`).
    #[serde(default)]
    pub check_collisions: bool,
    /// `report` (default) or `reject` (`/trajectory`: a 422 at `/waypoints/<i>` of the segment
    /// where the first contact begins).
    #[schema(value_type = Option<OnCollision>)]
    pub on_collision: Option<String>,
    /// The other arm's joints (default: the Baxter SDK's untucked pose).
    pub other_arm: Option<JointInput>,
    /// Pairs not checked: link, obstacle or attached-object names.
    #[serde(default)]
    pub allowed_pairs: Vec<[String; 2]>,
}

/// The first contact of a pair along the motion.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct CollisionOut {
    /// Time of the first configuration found in contact \[s\].
    pub time: f64,
    /// First party (link, obstacle or attached-object name).
    pub a: String,
    /// Second party.
    pub b: String,
    /// `/trajectory`: the segment (waypoint `segment` to `segment + 1`) the motion is on then.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub segment: Option<usize>,
}

/// What stopped a Cartesian path's chord check.
#[derive(Clone, Debug, PartialEq)]
pub enum ChordOutcome {
    /// The pair that would meet on the next chord.
    Contact([String; 2]),
    /// The check's cap on configurations was reached (not certified free beyond).
    Cap,
}

/// The validated collision options.
pub struct MotionCollisions {
    model: std::sync::Arc<CollisionModel>,
    world: WorldInput,
    rest: RobotState,
    /// The arm that moves (`None`: both).
    side: Option<Side>,
    /// `on_collision` is `reject`.
    pub reject: bool,
}

impl MotionCollisionOptions {
    /// The options given (with the request's `world`), by pointer.
    fn given(&self, world: &WorldOptions) -> Vec<&'static str> {
        [
            ("/check_collisions", self.check_collisions),
            ("/on_collision", self.on_collision.is_some()),
            ("/other_arm", self.other_arm.is_some()),
        ]
        .into_iter()
        .filter_map(|(p, g)| g.then_some(p))
        .chain(world.given())
        .chain((!self.allowed_pairs.is_empty()).then_some("/allowed_pairs"))
        .collect()
    }

    /// Refuses every option given (with the request's `world`), saying `why`.
    pub fn refuse(&self, world: &WorldOptions, why: &str, errors: &mut Errors) {
        for pointer in self.given(world) {
            errors.push(pointer, format!("{} {why}", &pointer[1..]));
        }
    }

    /// Validates the options, with the request's `world`, for a motion of `side` (`None`: both
    /// arms, which take no `other_arm`; errors point at the request's root); `None` when
    /// `check_collisions` is off (then no other option may be given). `reject_ok`: the endpoint
    /// takes `"on_collision": "reject"`.
    pub fn validate(
        &self,
        world: &WorldOptions,
        state: &AppState,
        side: Option<Side>,
        unit: AngleUnit,
        check_limits: bool,
        reject_ok: bool,
        errors: &mut Errors,
    ) -> Option<MotionCollisions> {
        if !self.check_collisions {
            self.refuse(world, "applies with \"check_collisions\": true only", errors);
            return None;
        }
        let reject = match self.on_collision.as_deref() {
            None | Some("report") => false,
            Some("reject") => true,
            Some(other) => {
                errors.push(
                    "/on_collision",
                    format!("unknown on_collision '{other}': expected report or reject"),
                );
                false
            }
        };
        if reject && !reject_ok {
            errors
                .push("/on_collision", "this endpoint reports collisions only: on_collision must be report");
        }
        if side.is_none() && self.other_arm.is_some() {
            errors.push("/other_arm", "with \"arm\": \"both\" both arms move: there is no other arm");
        }
        let moving = side.map(|s| (s, self.other_arm.as_ref()));
        let (world, rest) = world.validate(state, moving, &self.allowed_pairs, unit, check_limits, errors);
        let model = state.collision.clone();
        Some(MotionCollisions { model, world, rest, side, reject })
    }
}

/// What the check found, ready for the answer.
pub struct CollisionAnswer {
    /// The first contact of every pair, by time.
    pub collisions: Vec<CollisionOut>,
    /// No contact, and the whole motion checked.
    pub collision_free: bool,
    /// A note when the check's cap ended it early.
    pub note: Option<String>,
    /// The earliest contact's segment (for `reject`).
    pub first_segment: Option<usize>,
}

impl CollisionAnswer {
    /// An answer's `collisions` and `collision_free` (both absent without a check); the check's
    /// note, if any, goes to `notes`.
    pub fn fields(
        answer: Option<CollisionAnswer>,
        notes: &mut Vec<String>,
    ) -> (Option<Vec<CollisionOut>>, Option<bool>) {
        match answer {
            Some(c) => {
                notes.extend(c.note);
                (Some(c.collisions), Some(c.collision_free))
            }
            None => (None, None),
        }
    }
}

/// The 422 of a collision check of a motion that has no speed bound.
fn needs_speed_bound(joint_speed: &[f64]) -> Result<(), ApiError> {
    if joint_speed.iter().all(|v| v.is_finite()) {
        return Ok(());
    }
    Err(ApiError::invalid_field(
        "/check_collisions",
        "a joint without a velocity limit has no speed bound: a collision check needs one",
    ))
}

/// The wall-clock budget of one motion's collision check (the answer says when it ran out).
pub const CHECK_BUDGET: std::time::Duration = std::time::Duration::from_secs(10);

impl MotionCollisions {
    fn scene(&self) -> Result<Scene<'_>, ApiError> {
        self.world.scene(&self.model)
    }

    fn motion<'s, 'm>(&self, scene: &'s Scene<'m>) -> MotionScene<'s, 'm> {
        // With both arms moving, the side only names the arm of `check`; the reach covers both hands.
        let side = self.side.unwrap_or(Side::Left);
        let reach = match self.side {
            Some(side) => attached_reach(&self.world.attached, side),
            None => attached_reach(&self.world.attached, Side::Left)
                .max(attached_reach(&self.world.attached, Side::Right)),
        };
        let mut motion = MotionScene::new(scene, side, self.rest, reach);
        motion.allowed = self.world.allowed.clone();
        motion.deadline = Some(std::time::Instant::now() + CHECK_BUDGET);
        motion
    }

    fn answer(&self, scene: &Scene<'_>, report: &MotionReport, with_segments: bool) -> CollisionAnswer {
        let name = |p: Party| scene.name(p).to_string();
        CollisionAnswer {
            collisions: report
                .contacts
                .iter()
                .map(|c| CollisionOut {
                    time: c.time,
                    a: name(c.a),
                    b: name(c.b),
                    segment: with_segments.then_some(c.segment),
                })
                .collect(),
            collision_free: report.collision_free(),
            note: report.truncated.then(|| {
                format!(
                    "the collision check stopped after {} configurations (the server's cap on checks or time): \
                     the motion is not certified free",
                    report.checks
                )
            }),
            first_segment: report.first().map(|c| c.segment),
        }
    }

    /// Runs `check` on the motion scene of this world; its report as the answer.
    fn run(
        &self,
        with_segments: bool,
        check: impl FnOnce(&MotionScene<'_, '_>, &mut Scratch) -> MotionReport,
    ) -> Result<CollisionAnswer, ApiError> {
        let scene = self.scene()?;
        let motion = self.motion(&scene);
        let report = check(&motion, &mut Scratch::new(&self.model));
        Ok(self.answer(&scene, &report, with_segments))
    }

    /// Checks `q_at(t)`, `t ∈ [0, duration]` \[s\], whose joint speeds stay within
    /// `joint_speed` \[rad/s\]; `segment_at(t)` names the polyline segment. A 422 when a joint
    /// has no speed bound, or with `on_collision: reject` when the motion collides.
    pub fn check(
        &self,
        duration: f64,
        joint_speed: &JointVector,
        q_at: impl FnMut(f64) -> JointVector,
        segment_at: impl FnMut(f64) -> usize,
    ) -> Result<CollisionAnswer, ApiError> {
        needs_speed_bound(joint_speed)?;
        self.unless_rejected(self.run(true, |motion, scratch| {
            motion.check(scratch, duration, joint_speed, q_at, segment_at, self.reject)
        })?)
    }

    /// Both arms' motion `q_at(t)` (left s0…w2, then right), `t ∈ [0, duration]` \[s\], whose
    /// joint speeds never exceed `joint_speed` \[rad/s\], left then right; its 422s as
    /// [`Self::check`].
    pub fn check_both(
        &self,
        duration: f64,
        joint_speed: &[f64; 2 * N_JOINTS],
        mut q_at: impl FnMut(f64) -> [f64; 2 * N_JOINTS],
        segment_at: impl FnMut(f64) -> usize,
    ) -> Result<CollisionAnswer, ApiError> {
        needs_speed_bound(joint_speed)?;
        let speed: [JointVector; 2] =
            [std::array::from_fn(|k| joint_speed[k]), std::array::from_fn(|k| joint_speed[N_JOINTS + k])];
        let head_pan = self.rest.head_pan;
        let state_at = move |t: f64| {
            let q = q_at(t);
            RobotState {
                left: std::array::from_fn(|k| q[k]),
                right: std::array::from_fn(|k| q[N_JOINTS + k]),
                head_pan,
            }
        };
        self.unless_rejected(self.run(true, |motion, scratch| {
            let point_speed = motion.bounds.point_speed(&speed, 0.0);
            motion.check_states(scratch, duration, point_speed, state_at, segment_at, self.reject)
        })?)
    }

    /// Checks the motion through samples `q` at `times` (joined by joint-space chords).
    pub fn check_samples(&self, times: &[f64], q: &[JointVector]) -> Result<CollisionAnswer, ApiError> {
        self.run(false, |motion, scratch| motion.check_samples(scratch, times, q))
    }

    /// Runs `plan` with a hook that says whether the chord from the previous sample (from
    /// `start`) to the next one meets a contact; returns its result and what stopped it.
    pub fn with_chords<T>(
        &self,
        start: &JointVector,
        plan: impl FnOnce(&mut dyn FnMut(&JointVector) -> bool) -> T,
    ) -> Result<(T, Option<ChordOutcome>), ApiError> {
        let scene = self.scene()?;
        let motion = self.motion(&scene);
        let mut scratch = Scratch::new(&self.model);
        let mut chords = motion.chords(start);
        let mut stop = None;
        let out = plan(&mut |q: &JointVector| match chords.advance(&mut scratch, q) {
            Ok(()) => false,
            Err(e) => {
                stop = Some(e);
                true
            }
        });
        let outcome = stop.map(|e| match e {
            ChordStop::Contact { a, b, .. } => {
                ChordOutcome::Contact([scene.name(a).to_string(), scene.name(b).to_string()])
            }
            ChordStop::Budget => ChordOutcome::Cap,
        });
        Ok((out, outcome))
    }

    /// The answer, or the 422 of `on_collision: reject` when the motion collides.
    fn unless_rejected(&self, answer: CollisionAnswer) -> Result<CollisionAnswer, ApiError> {
        let Some(first) = answer.collisions.first().filter(|_| self.reject) else {
            return Ok(answer);
        };
        let segment = answer.first_segment.unwrap_or(0);
        Err(ApiError::invalid_field(
            format!("/waypoints/{segment}"),
            format!(
                "the motion collides: {} meets {} at {:.3} s, on the segment from waypoint {segment} to {}",
                first.a,
                first.b,
                first.time,
                segment + 1
            ),
        ))
    }
}
