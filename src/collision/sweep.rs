//! Checking a motion, not just a configuration: the first contact of every pair along a
//! trajectory, by conservative advancement, so that no contact is stepped over.
//!
//! ## The step
//! Every point of the shapes moved by joint `k` of an arm (the links after it and the objects
//! the hand holds) stays within [`SweepBounds::reach`]`[k]` of joint `k`'s axis, whatever the
//! configuration: the sum of the fixed link offsets after the joint plus the farthest extent of a
//! shape from its own body's frame. Turning joint `k` by `Δq_k` therefore moves no point more than
//! `reach[k]·|Δq_k|`, and a motion where every joint's speed is at most `v_k` moves no point of
//! the robot faster than `S = Σ_k reach[k]·v_k` (both arms and the head summed; a bound on the
//! speed of one link relative to another, too). From time `t`, where the smallest distance of the
//! pairs not yet in contact is `d > 0`, no new contact can start before `t + d / S`: the check
//! steps by exactly that. Near contact the step shrinks; it is never shorter than
//! `min_gap / S` (`min_gap` = 0.1 mm by default), so a contact that is shallower than `min_gap`
//! and shorter than that step is the only kind that can be missed. The number of evaluations is
//! capped (`max_checks`); the result says when the cap ended the check early.

use super::query::{Party, RobotState, Scene, Scratch};
use super::{Body, CollisionModel};
use crate::model::{N_JOINTS, Side};

/// How far from each joint's axis the robot reaches \[m\], per arm, and from the head's axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepBounds {
    /// `reach[arm][k]`: left, right; joint `k` = s0 … w2.
    pub reach: [[f64; N_JOINTS]; 2],
    /// The head shapes' reach from the `head_pan` axis.
    pub head: f64,
}

impl SweepBounds {
    /// Bounds for a model, with `attached_reach` \[m\] the farthest point of any attached object
    /// from its hand frame (0 when nothing is held).
    pub fn new(model: &CollisionModel, attached_reach: f64) -> SweepBounds {
        let extent = |i: usize| {
            let s = &model.shapes[i];
            s.x_frame_shape.translation.norm()
                + (s.half_extents[0].powi(2) + s.half_extents[1].powi(2) + s.half_extents[2].powi(2)).sqrt()
                + nalgebra::Vector3::from(s.outer.center).norm()
        };
        let mut reach = [[0.0; N_JOINTS]; 2];
        for side in [Side::Left, Side::Right] {
            let chain = &model.chains[side as usize];
            for k in 0..N_JOINTS {
                // Offsets from joint k to each later joint, plus the shapes of the later bodies.
                let mut best: f64 = 0.0;
                for (l, link) in model.links.iter().enumerate() {
                    let Body::Arm(s, j) = link.body else { continue };
                    if s != side || j < k {
                        continue;
                    }
                    let offsets: f64 =
                        chain.x_parent_joint[k + 1..=j].iter().map(|x| x.translation.norm()).sum();
                    for i in model.links[l].shapes.clone() {
                        best = best.max(offsets + extent(i));
                    }
                }
                let to_hand: f64 =
                    chain.x_parent_joint[k + 1..].iter().map(|x| x.translation.norm()).sum::<f64>()
                        + chain.x_w2_hand.translation.norm();
                reach[side as usize][k] = best.max(to_hand + attached_reach);
            }
        }
        let head = model
            .links
            .iter()
            .filter(|l| l.body == Body::Head)
            .flat_map(|l| l.shapes.clone())
            .map(extent)
            .fold(0.0, f64::max);
        SweepBounds { reach, head }
    }

    /// The largest speed \[m/s\] of any point of the robot when every joint of the arms moves at
    /// most at `speed[arm][k]` \[rad/s\] and the head at `head_speed`.
    pub fn point_speed(&self, speed: &[[f64; N_JOINTS]; 2], head_speed: f64) -> f64 {
        let arms: f64 =
            (0..2).map(|a| (0..N_JOINTS).map(|k| self.reach[a][k] * speed[a][k].abs()).sum::<f64>()).sum();
        arms + self.head * head_speed.abs()
    }
}

/// The first contact of a pair along a motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FirstContact {
    /// Time of the first configuration found in contact \[s\].
    pub time: f64,
    /// First party.
    pub a: Party,
    /// Second party.
    pub b: Party,
}

/// The outcome of [`first_contacts`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SweepReport {
    /// First contact of every pair, by time.
    pub contacts: Vec<FirstContact>,
    /// Configurations checked.
    pub checks: usize,
    /// Whether `max_checks` ended the sweep before the end of the motion.
    pub truncated: bool,
}

/// Settings of a sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepSettings {
    /// Largest speed of any point of the robot over the motion \[m/s\] (see
    /// [`SweepBounds::point_speed`]).
    pub point_speed: f64,
    /// Shortest step, as a distance travelled \[m\].
    pub min_gap: f64,
    /// Most configurations checked.
    pub max_checks: usize,
}

impl Default for SweepSettings {
    fn default() -> Self {
        Self { point_speed: 1.0, min_gap: 1e-4, max_checks: 200_000 }
    }
}

/// Finds the first contact of every pair along `state_at(t)` for `t` in `[0, duration]` \[s\].
pub fn first_contacts(
    scene: &Scene,
    scratch: &mut Scratch,
    duration: f64,
    settings: &SweepSettings,
    mut state_at: impl FnMut(f64) -> RobotState,
) -> SweepReport {
    let mut report = SweepReport::default();
    let speed = settings.point_speed.max(1e-9);
    let min_step = settings.min_gap.max(1e-7) / speed;
    let mut seen: Vec<(Party, Party)> = Vec::new();
    let mut hits = Vec::new();
    let mut distances = super::query::DistanceReport::default();
    let mut t: f64 = 0.0;
    loop {
        if report.checks >= settings.max_checks {
            report.truncated = true;
            break;
        }
        let state = state_at(t.min(duration));
        scene.update(scratch, &state);
        report.checks += 1;
        // Contacts at t (the cheap query first; the distances only to size the step).
        scene.colliding(scratch, false, &mut hits);
        for h in &hits {
            if !seen.contains(&(h.a, h.b)) {
                seen.push((h.a, h.b));
                report.contacts.push(FirstContact { time: t.min(duration), a: h.a, b: h.b });
            }
        }
        if t >= duration {
            break;
        }
        // The smallest distance of the pairs not in contact now.
        scene.distances(scratch, 0.0, &mut distances);
        let gap = if hits.is_empty() {
            distances.min_distance()
        } else {
            // Some pairs are in contact: step by the smallest distance among the others, found
            // from the pairs under a threshold (a pair in contact stays reported once).
            let threshold = 0.05;
            scene.distances(scratch, threshold, &mut distances);
            distances.near.iter().filter(|p| p.distance > 0.0).map(|p| p.distance).fold(threshold, f64::min)
        };
        let step = (gap.max(0.0) / speed).max(min_step);
        t = if t + step >= duration { duration } else { t + step };
    }
    report.contacts.sort_by(|x, y| x.time.total_cmp(&y.time));
    report
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::query::{Obstacle, ObstacleShape};
    use crate::collision::shape::Shape;
    use crate::kinematics::fk::hand_pose;
    use crate::math::Se3;

    #[test]
    fn a_thin_obstacle_crossed_fast_is_not_stepped_over() {
        let model = CollisionModel::embedded();
        let base = RobotState { left: [0.0, -0.5, 0.0, 0.5, 0.0, 1.0, 0.0], ..RobotState::default() };
        // A 5 mm ball where the hand is at s0 = 0.3 rad: the motion swings s0 from -0.6 to 0.6
        // in 0.1 s, so the hand sweeps past it in well under a millisecond.
        let mut at = base;
        at.left[0] = 0.3;
        let p = hand_pose(&model.chains[0], &at.left).translation;
        let ball = Obstacle {
            name: "pin".into(),
            shape: ObstacleShape::Solid(Shape::Sphere { radius: 0.005 }),
            x_base_obstacle: Se3::from_translation(p),
        };
        let scene = Scene::with_world(&model, 0.0, vec![ball], vec![], &[]).unwrap();
        let mut scratch = Scratch::new(&model);
        let duration = 0.1;
        let state_at = |t: f64| {
            let mut s = base;
            s.left[0] = -0.6 + 1.2 * t / duration;
            s
        };
        let bounds = SweepBounds::new(&model, 0.0);
        let mut speed = [[0.0; N_JOINTS]; 2];
        speed[0][0] = 1.2 / duration;
        let settings =
            SweepSettings { point_speed: bounds.point_speed(&speed, 0.0), ..SweepSettings::default() };
        let report = first_contacts(&scene, &mut scratch, duration, &settings, state_at);
        let pin = scene.party("pin").unwrap();
        let first = report.contacts.iter().find(|c| c.b == pin).expect("the pin is hit");
        // The reported time is in contact, and just before it is not (up to the shortest step).
        scene.update(&mut scratch, &state_at(first.time));
        assert!(scene.in_collision(&mut scratch, 0.0));
        assert!(first.time < 0.075, "hit before the hand centre passes: {}", first.time);
        assert!(!report.truncated && report.checks < 5000, "{}", report.checks);
        // The hand is about 1 m from S0's axis: the reach bound is above it, and not absurdly so.
        assert!(bounds.reach[0][0] > 0.9 && bounds.reach[0][0] < 2.0, "{:?}", bounds.reach);
        // Every step moved the robot no more than the distance it had: a check at half the
        // first contact's time (same motion) is free.
        scene.update(&mut scratch, &state_at(0.5 * first.time));
        assert!(!scene.in_collision(&mut scratch, 0.0));
    }
}
