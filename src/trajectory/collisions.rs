//! Collision checking of motions: a timed trajectory of one arm (the other arm and the head
//! held where the scene puts them), and the chords between consecutive samples of a Cartesian
//! path.
//!
//! Both are conservative advancement ([`crate::collision::sweep`]): if every joint `k` of the
//! moving arm turns at most at `v_k` \[rad/s\], no point of the robot (or of what its hand
//! holds) moves faster than `S = Σ_k reach_k v_k` \[m/s\] ([`SweepBounds::point_speed`]). From a
//! configuration whose nearest pair not in contact is `d` away, no new contact can begin within
//! `d / S` seconds, so the next configuration checked is that far on. The step never falls below
//! `min_gap / S` (`min_gap` = [`MIN_GAP`], 0.1 mm), so the only contact that can be stepped over
//! is one shallower than 0.1 mm that lasts less than that step; the number of configurations
//! checked per motion is capped ([`MAX_CHECKS`]), and the report says when the cap ended the
//! check early (the motion is then not certified free).
//!
//! - A timed trajectory ([`MotionScene::check`]): the first contact of every pair, with its time
//!   and the polyline segment it lies on. The joint speed bound is the trajectory's own:
//!   closed-form peaks for rest-to-rest scalings, the velocity limits the time-optimal timing
//!   keeps, the largest chord speed between samples of a simulation.
//! - A Cartesian path ([`ChordChecker`]): each new sample is reached from the previous one along
//!   the joint-space chord between them (the timed path follows those samples with cubic Hermite
//!   pieces at 1 mm resolution); the clearance left over from the last configuration checked
//!   carries from chord to chord, so most samples need no query at all.

use crate::collision::query::{Attached, DistanceReport, PairHit, Party, RobotState, Scene, Scratch};
use crate::collision::sweep::SweepBounds;
use crate::model::{JointVector, N_JOINTS, Side};

/// Shortest step, as a distance travelled \[m\].
pub const MIN_GAP: f64 = 1e-4;
/// Most configurations checked along one motion.
pub const MAX_CHECKS: usize = 20_000;

/// The first contact of a pair along a motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// Time of the first configuration found in contact \[s\].
    pub time: f64,
    /// First party.
    pub a: Party,
    /// Second party.
    pub b: Party,
    /// The polyline segment (waypoint `segment` to `segment + 1`) the motion is on then.
    pub segment: usize,
}

/// What a motion check found.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MotionReport {
    /// First contact of every pair, by time.
    pub contacts: Vec<Contact>,
    /// Configurations checked.
    pub checks: usize,
    /// Whether [`MAX_CHECKS`] ended the check before the end of the motion.
    pub truncated: bool,
    /// The speed bound `S` used \[m/s\].
    pub point_speed: f64,
}

impl MotionReport {
    /// No contact, and the whole motion checked.
    pub fn collision_free(&self) -> bool {
        self.contacts.is_empty() && !self.truncated
    }

    /// The earliest contact.
    pub fn first(&self) -> Option<&Contact> {
        self.contacts.first()
    }
}

/// The farthest point \[m\] of the objects held in `side`'s hand from its hand frame (the
/// shapes' outer capsules; 0 when it holds nothing).
pub fn attached_reach(attached: &[Attached], side: Side) -> f64 {
    attached
        .iter()
        .filter(|a| a.side == side)
        .map(|a| {
            let c = a.shape.outer_capsule();
            let centre = (c.center[0].powi(2) + c.center[1].powi(2) + c.center[2].powi(2)).sqrt();
            a.x_hand_object.translation.norm() + centre + c.half_length + c.radius.max(0.0)
        })
        .fold(0.0, f64::max)
}

/// The scene a motion of one arm is checked in.
pub struct MotionScene<'s, 'm> {
    /// Obstacles, attached objects, padding, allowed pairs.
    pub scene: &'s Scene<'m>,
    /// How far each joint's axis reaches (with what the hands hold).
    pub bounds: SweepBounds,
    /// The configuration of everything but the moving arm (the other arm, the head).
    pub rest: RobotState,
    /// The arm that moves.
    pub side: Side,
    /// Most configurations checked ([`MAX_CHECKS`] by default).
    pub max_checks: usize,
    /// The pairs `scene` was built not to check (names), kept when pairs already reported are
    /// set aside.
    pub allowed: Vec<(String, String)>,
    /// A wall-clock limit on the check (`None`: only `max_checks`).
    pub deadline: Option<std::time::Instant>,
}

impl<'s, 'm> MotionScene<'s, 'm> {
    /// A scene for `side` moving, everything else at `rest`; `attached_reach` \[m\] is the
    /// farthest point of an attached object from its hand frame.
    pub fn new(scene: &'s Scene<'m>, side: Side, rest: RobotState, attached_reach: f64) -> Self {
        Self {
            scene,
            bounds: SweepBounds::new(scene.model, attached_reach),
            rest,
            side,
            max_checks: MAX_CHECKS,
            allowed: Vec::new(),
            deadline: None,
        }
    }

    /// The largest speed \[m/s\] of a point of the robot with the moving arm's joints at most at
    /// `joint_speed` \[rad/s\].
    pub fn point_speed(&self, joint_speed: &JointVector) -> f64 {
        let mut speed = [[0.0; N_JOINTS]; 2];
        speed[self.side as usize] = *joint_speed;
        self.bounds.point_speed(&speed, 0.0)
    }

    fn state(&self, q: &JointVector) -> RobotState {
        let mut s = self.rest;
        *s.arm_mut(self.side) = *q;
        s
    }

    /// The first contact of every pair along `q_at(t)`, `t ∈ [0, duration]` \[s\], whose joint
    /// speeds never exceed `joint_speed` \[rad/s\]; `segment_at(t)` names the polyline segment.
    /// With `first_only` it stops at the first configuration in contact.
    ///
    /// The advancement of [`crate::collision::sweep::first_contacts`], with one change: a pair
    /// is set aside once reported (the scene is rebuilt with it allowed), so the step is sized by
    /// the pairs whose first contact is still to be found, not by a pair that stays in contact.
    pub fn check(
        &self,
        scratch: &mut Scratch,
        duration: f64,
        joint_speed: &JointVector,
        mut q_at: impl FnMut(f64) -> JointVector,
        segment_at: impl FnMut(f64) -> usize,
        first_only: bool,
    ) -> MotionReport {
        let point_speed = self.point_speed(joint_speed);
        self.check_states(scratch, duration, point_speed, |t| self.state(&q_at(t)), segment_at, first_only)
    }

    /// [`Self::check`] for a motion of the whole robot, `state_at(t)` (both arms and the head),
    /// no point of which moves faster than `point_speed` \[m/s\] (see
    /// [`SweepBounds::point_speed`]).
    pub fn check_states(
        &self,
        scratch: &mut Scratch,
        duration: f64,
        point_speed: f64,
        mut state_at: impl FnMut(f64) -> RobotState,
        mut segment_at: impl FnMut(f64) -> usize,
        first_only: bool,
    ) -> MotionReport {
        let point_speed = point_speed.max(1e-9);
        let min_step = MIN_GAP / point_speed;
        let duration = duration.max(0.0);
        let mut report = MotionReport { point_speed, ..MotionReport::default() };
        let mut allowed = self.allowed.clone();
        let mut rebuilt: Option<Scene<'m>> = None;
        let mut hits = Vec::new();
        let mut distances = DistanceReport::default();
        let mut t: f64 = 0.0;
        loop {
            if report.checks >= self.max_checks
                || self.deadline.is_some_and(|d| std::time::Instant::now() >= d)
            {
                report.truncated = true;
                break;
            }
            let state = state_at(t.min(duration));
            let scene = rebuilt.as_ref().unwrap_or(self.scene);
            scene.update(scratch, &state);
            report.checks += 1;
            scene.colliding(scratch, false, &mut hits);
            if !hits.is_empty() {
                for h in &hits {
                    report.contacts.push(Contact {
                        time: t.min(duration),
                        a: h.a,
                        b: h.b,
                        segment: segment_at(t),
                    });
                    allowed.push((self.scene.name(h.a).to_string(), self.scene.name(h.b).to_string()));
                }
                if first_only {
                    break;
                }
                let s = self.scene;
                rebuilt =
                    Scene::with_world(s.model, s.padding, s.obstacles.clone(), s.attached.clone(), &allowed)
                        .ok();
                if let Some(r) = &rebuilt {
                    r.update(scratch, &state);
                }
            }
            if t >= duration {
                break;
            }
            rebuilt.as_ref().unwrap_or(self.scene).distances(scratch, 0.0, &mut distances);
            let gap = distances.min_distance();
            if gap == f64::INFINITY {
                // No pair is left to check.
                break;
            }
            let step = (gap.max(0.0) / point_speed).max(min_step);
            t = if t + step >= duration { duration } else { t + step };
        }
        report
    }

    /// The first contact of every pair along the piecewise-linear motion through samples
    /// `q[i]` at `times[i]` \[s\] (ascending; a simulation's record): its joint speed bound is
    /// the largest chord speed `|Δq_k|/Δt`. Contacts carry segment 0.
    pub fn check_samples(&self, scratch: &mut Scratch, times: &[f64], q: &[JointVector]) -> MotionReport {
        let n = times.len().min(q.len());
        if n == 0 {
            return MotionReport::default();
        }
        let mut speed = [0.0f64; N_JOINTS];
        for i in 1..n {
            let dt = times[i] - times[i - 1];
            if dt > 0.0 {
                for k in 0..N_JOINTS {
                    speed[k] = speed[k].max((q[i][k] - q[i - 1][k]).abs() / dt);
                }
            }
        }
        let (t0, duration) = (times[0], times[n - 1] - times[0]);
        let at = |t: f64| {
            let t = t + t0;
            let i = times[..n].partition_point(|x| *x <= t).clamp(1, n) - 1;
            if i + 1 >= n {
                return q[n - 1];
            }
            let dt = times[i + 1] - times[i];
            let u = if dt > 0.0 { ((t - times[i]) / dt).clamp(0.0, 1.0) } else { 1.0 };
            std::array::from_fn(|k| q[i][k] + u * (q[i + 1][k] - q[i][k]))
        };
        let mut report = self.check(scratch, duration, &speed, at, |_| 0, false);
        for c in &mut report.contacts {
            c.time += t0;
        }
        report
    }

    /// A checker of consecutive chords, starting at `q0`.
    pub fn chords(&self, q0: &JointVector) -> ChordChecker<'_, 's, 'm> {
        ChordChecker {
            motion: self,
            at: *q0,
            budget: None,
            checks: 0,
            hits: Vec::new(),
            report: DistanceReport::default(),
        }
    }
}

/// Conservative advancement along a chain of joint-space chords (a Cartesian path's samples),
/// carrying the clearance from one chord to the next.
pub struct ChordChecker<'c, 's, 'm> {
    motion: &'c MotionScene<'s, 'm>,
    /// The configuration reached so far.
    at: JointVector,
    /// Clearance left at `at` \[m\]: the distance at the last configuration checked minus the
    /// farthest any point may have moved since (`None` before the first check).
    budget: Option<f64>,
    /// Configurations checked.
    pub checks: usize,
    hits: Vec<PairHit>,
    report: DistanceReport,
}

impl ChordChecker<'_, '_, '_> {
    /// Checks one configuration: the first pair in contact, or the smallest distance.
    fn probe(&mut self, scratch: &mut Scratch, q: &JointVector) -> Result<f64, (Party, Party)> {
        let m = self.motion;
        self.checks += 1;
        m.scene.update(scratch, &m.state(q));
        m.scene.colliding(scratch, false, &mut self.hits);
        if let Some(h) = self.hits.first() {
            return Err((h.a, h.b));
        }
        m.scene.distances(scratch, 0.0, &mut self.report);
        Ok(self.report.min_distance())
    }

    /// Moves along the chord to `q1`. `Err` with the pair and the chord fraction \[0, 1\] at the
    /// first configuration found in contact (the start included); also `Err` when the checks'
    /// budget runs out (with the pair of a link with itself: no contact is certified).
    pub fn advance(&mut self, scratch: &mut Scratch, q1: &JointVector) -> Result<(), ChordStop> {
        let q0 = self.at;
        let budget = match self.budget {
            Some(b) => b,
            None => self.probe(scratch, &q0).map_err(|(a, b)| ChordStop::Contact { a, b, fraction: 0.0 })?,
        };
        let delta: JointVector = std::array::from_fn(|k| q1[k] - q0[k]);
        // The farthest any point moves along the whole chord [m].
        let travel = self.motion.point_speed(&delta.map(f64::abs));
        let mut sigma = 0.0;
        let mut left = budget;
        loop {
            if left >= travel * (1.0 - sigma) {
                self.budget = Some(left - travel * (1.0 - sigma));
                self.at = *q1;
                return Ok(());
            }
            if self.checks >= self.motion.max_checks {
                return Err(ChordStop::Budget);
            }
            sigma = (sigma + left.max(MIN_GAP) / travel).min(1.0);
            let q: JointVector = std::array::from_fn(|k| q0[k] + sigma * delta[k]);
            left = self.probe(scratch, &q).map_err(|(a, b)| ChordStop::Contact { a, b, fraction: sigma })?;
            if sigma >= 1.0 {
                self.budget = Some(left);
                self.at = *q1;
                return Ok(());
            }
        }
    }
}

/// Why a chord check stopped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ChordStop {
    /// A pair in contact at `fraction` of the chord.
    Contact {
        /// First party.
        a: Party,
        /// Second party.
        b: Party,
        /// Where on the chord \[0, 1\].
        fraction: f64,
    },
    /// [`MAX_CHECKS`] configurations were checked.
    Budget,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::CollisionModel;
    use crate::collision::query::{Obstacle, ObstacleShape};
    use crate::collision::shape::Shape;
    use crate::kinematics::fk::hand_pose;
    use crate::math::Se3;
    use crate::model::Robot;
    use crate::trajectory::time_optimal::{Limits, Settings, time_optimal};

    fn left_limits() -> Limits<N_JOINTS> {
        let arm = Robot::embedded().left;
        Limits { velocity: arm.limits.map(|l| l.velocity), acceleration: [4.0; N_JOINTS] }
    }

    /// A time-optimal motion swinging the left hand through a small ball: the ball's pair is
    /// reported once, at a time in contact, on the segment that crosses it; without the ball
    /// the same motion is free; the chord checker stops at the same ball.
    #[test]
    fn a_ball_on_the_path_is_found_on_its_segment() {
        let model = CollisionModel::embedded();
        let w = [
            [-0.6, -0.5, 0.0, 0.5, 0.0, 1.0, 0.0],
            [-0.1, -0.5, 0.0, 0.5, 0.0, 1.0, 0.0],
            [0.6, -0.5, 0.0, 0.5, 0.0, 1.0, 0.0],
            [0.6, -0.3, 0.0, 0.8, 0.0, 1.0, 0.0],
        ];
        let mut at = w[1];
        at[0] = 0.3;
        let p = hand_pose(&model.chains[0], &at).translation;
        let ball = Obstacle {
            name: "ball".into(),
            shape: ObstacleShape::Solid(Shape::Sphere { radius: 0.01 }),
            x_base_obstacle: Se3::from_translation(p),
        };
        // What a hand holds adds its farthest point to the reach.
        let held = Attached {
            name: "rod".into(),
            side: Side::Left,
            shape: Shape::Capsule { radius: 0.02, half_length: 0.1 },
            x_hand_object: Se3::from_translation(crate::math::Vec3::new(0.0, 0.0, 0.05)),
        };
        assert!((attached_reach(std::slice::from_ref(&held), Side::Left) - 0.17).abs() < 1e-12);
        assert_eq!(attached_reach(&[held], Side::Right), 0.0);
        let lim = left_limits();
        let tr = time_optimal(&w, 0.05, &lim, &Settings::default()).unwrap();
        let speed = lim.velocity.map(|v| 1.01 * v);
        let rest = RobotState::default();
        let free_scene = Scene::new(&model);
        let mut scratch = Scratch::new(&model);
        let free = MotionScene::new(&free_scene, Side::Left, rest, 0.0);
        let report =
            free.check(&mut scratch, tr.duration(), &speed, |t| tr.sample(t).q, |t| tr.segment_at(t), false);
        assert!(report.collision_free(), "{:?}", report.contacts);
        assert!(report.checks > 2 && report.checks < 5000, "{}", report.checks);

        let scene = Scene::with_world(&model, 0.0, vec![ball], vec![], &[]).unwrap();
        let motion = MotionScene::new(&scene, Side::Left, rest, 0.0);
        let report = motion.check(
            &mut scratch,
            tr.duration(),
            &speed,
            |t| tr.sample(t).q,
            |t| tr.segment_at(t),
            false,
        );
        let ball = scene.party("ball").unwrap();
        let hits: Vec<_> = report.contacts.iter().filter(|c| c.b == ball || c.a == ball).collect();
        // Each link of the hand that touches it is its own pair, each reported once.
        assert!(!hits.is_empty(), "{:?}", report.contacts);
        let mut pairs: Vec<_> = hits.iter().map(|c| (c.a, c.b)).collect();
        pairs.dedup();
        assert_eq!(pairs.len(), hits.len());
        let hit = hits[0];
        // On the second segment (s0 from -0.1 to 0.6), in contact then, free a little before.
        assert!(hits.iter().all(|c| c.segment == 1), "{hits:?}");
        scene.update(&mut scratch, &motion.state(&tr.sample(hit.time).q));
        assert!(scene.in_collision(&mut scratch, 0.0));
        scene.update(&mut scratch, &motion.state(&tr.sample(hit.time - 0.05).q));
        assert!(!scene.in_collision(&mut scratch, 0.0));
        assert!(!report.collision_free());

        // The same as chords at 1 ms samples: stopped at the ball, after the free stretch.
        let n = (tr.duration() / 1e-3).ceil() as usize;
        let mut chords = motion.chords(&tr.sample(0.0).q);
        let mut stop = None;
        for i in 1..=n {
            let t = (i as f64 * 1e-3).min(tr.duration());
            if let Err(e) = chords.advance(&mut scratch, &tr.sample(t).q) {
                stop = Some((t, e));
                break;
            }
        }
        let (t, e) = stop.expect("the chords reach the ball");
        assert!(matches!(e, ChordStop::Contact { b, .. } if b == ball), "{e:?}");
        assert!((t - hit.time).abs() < 0.01, "{t} vs {}", hit.time);
        // Far fewer queries than samples: the clearance carries over.
        assert!(chords.checks < n / 2, "{} checks for {n} chords", chords.checks);

        // As samples joined by chords (a simulation's record, every 10 ms): the same pair.
        let times: Vec<f64> = (0..=(tr.duration() / 0.01).ceil() as usize)
            .map(|i| (i as f64 * 0.01).min(tr.duration()))
            .collect();
        let qs: Vec<JointVector> = times.iter().map(|t| tr.sample(*t).q).collect();
        let sampled = motion.check_samples(&mut scratch, &times, &qs);
        let first = sampled.contacts.iter().find(|c| c.b == ball).expect("the ball is hit");
        assert!((first.time - hit.time).abs() < 0.02, "{} vs {}", first.time, hit.time);
    }

    /// A Cartesian line down towards a table: the chord checker stops it at the table, with the
    /// last sample free and close to it; without the table the line is followed to its end.
    #[test]
    fn a_cartesian_line_stops_at_the_table() {
        use crate::math::Vec3;
        use crate::trajectory::cartesian::{CartesianSpec, StopReason, plan_cartesian};
        let model = CollisionModel::embedded();
        let arm = Robot::embedded().left;
        let start = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];
        let x0 = hand_pose(&arm.urdf_chain, &start);
        let line = [Se3::new(x0.rotation, x0.translation + Vec3::new(0.0, 0.0, -0.24))];
        let spec = CartesianSpec {
            chain: &arm.urdf_chain,
            limits: &arm.limits,
            x_hand_tool: None,
            start,
            waypoints: &line,
            max_linear_speed: 0.25,
            max_angular_speed: 1.0,
            joint_velocity: arm.limits.map(|l| l.velocity),
            joint_acceleration: [4.0; N_JOINTS],
            resolution: 1e-3,
            angular_resolution: 0.5f64.to_radians(),
            deadline: std::time::Instant::now() + std::time::Duration::from_secs(10),
        };
        let table = Obstacle {
            name: "table".into(),
            shape: ObstacleShape::Plane { normal: Vec3::z(), offset: x0.translation.z - 0.2 },
            x_base_obstacle: Se3::identity(),
        };
        let mut scratch = Scratch::new(&model);
        for with_table in [false, true] {
            let obstacles = if with_table { vec![table.clone()] } else { vec![] };
            let scene = Scene::with_world(&model, 0.0, obstacles, vec![], &[]).unwrap();
            let motion = MotionScene::new(&scene, Side::Left, RobotState::default(), 0.0);
            let mut chords = motion.chords(&start);
            let mut stop = None;
            let tr = plan_cartesian(&spec, &mut |q| match chords.advance(&mut scratch, q) {
                Ok(()) => false,
                Err(e) => {
                    stop = Some(e);
                    true
                }
            })
            .unwrap();
            if !with_table {
                assert_eq!(tr.fraction, 1.0, "{:?}", tr.stop);
                assert!(stop.is_none());
                continue;
            }
            assert_eq!(tr.stop.map(|s| s.reason), Some(StopReason::Collision));
            assert!(tr.fraction > 0.05 && tr.fraction < 0.7, "{}", tr.fraction);
            let table = scene.party("table").unwrap();
            assert!(matches!(stop, Some(ChordStop::Contact { b, .. }) if b == table), "{stop:?}");
            // The last sample kept is free, within a few millimetres of the table.
            let last = *tr.q.last().unwrap();
            scene.update(&mut scratch, &motion.state(&last));
            assert!(!scene.in_collision(&mut scratch, 0.0));
            let mut d = DistanceReport::default();
            scene.distances(&mut scratch, 0.0, &mut d);
            assert!(d.min_distance() < 5e-3, "{} m left", d.min_distance());
        }
    }
}
