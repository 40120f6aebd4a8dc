//! Collision-free inverse kinematics: the numeric solver with every converged solution checked
//! against the scene (the other arm, the head, obstacles, attached objects, padding), and
//! rejected ones replaced by further restarts ([`crate::kinematics::ik::numeric::solve_filtered`]).
//!
//! Both arms at once ([`solve_dual_collision_free`]): the both-arm solver of
//! [`crate::kinematics::dual::ik`] with a [`CollisionFreePairs`] filter, so that every pair it
//! returns is free of collision, the arms against each other, the body, the head, obstacles and
//! attached objects. The kinematics never see the collision model: the filter is passed in.
//!
//! `clearance` asks for at least that distance between every checked pair of the padded
//! geometry: a solution is accepted when no pair is closer than its padding plus the clearance.

use std::cell::RefCell;

use super::query::{RobotState, Scene, Scratch};
use crate::kinematics::dual::ArmKinematics;
use crate::kinematics::dual::ArmPair;
use crate::kinematics::dual::ik::{
    DualIkError, DualIkOutcome, DualIkProblem, DualSettings, PairFilter, solve_with,
};
use crate::kinematics::ik::numeric::{FilteredOutcome, NumericSettings, solve_filtered};
use crate::kinematics::ik::{IkProblem, IkSolution};
use crate::model::{Chain, JointLimit, JointVector, N_JOINTS, Side};

/// Solves `problem` for arm `side`, with the rest of the robot at `state` (its `side` arm is
/// ignored), keeping only solutions free of collision with `clearance` \[m\] to spare.
///
/// `chain` must be the URDF chain of that arm (the one the scene places shapes with).
pub fn solve_collision_free(
    scene: &Scene,
    scratch: &mut Scratch,
    state: &RobotState,
    side: Side,
    chain: &Chain,
    limits: &[JointLimit; N_JOINTS],
    problem: &IkProblem,
    settings: &NumericSettings,
    clearance: f64,
) -> FilteredOutcome {
    scene.update(scratch, state);
    solve_filtered(chain, limits, problem, settings, |s: &IkSolution| {
        scene.update_arm(scratch, side, &s.joints);
        !scene.in_collision(scratch, clearance)
    })
}

/// The both-arm [`PairFilter`] of a scene: a pair (left, right) \[rad\] is accepted when the
/// robot with both arms there and the head at the scene's pan is free of collision with
/// `clearance` \[m\] to spare (the arms against each other, the body and head, obstacles,
/// attached objects; the scene's padding and allowed pairs apply).
///
/// The scene places the shapes with its own (URDF) chains from the joint angles, whatever
/// kinematic model the IK used.
pub struct CollisionFreePairs<'s, 'm> {
    scene: &'s Scene<'m>,
    scratch: RefCell<&'s mut Scratch>,
    clearance: f64,
}

impl<'s, 'm> CollisionFreePairs<'s, 'm> {
    /// The filter of `scene`, the head at `head_pan` \[rad\].
    pub fn new(scene: &'s Scene<'m>, scratch: &'s mut Scratch, head_pan: f64, clearance: f64) -> Self {
        scene.update(scratch, &RobotState { head_pan, ..RobotState::default() });
        Self { scene, scratch: RefCell::new(scratch), clearance }
    }
}

impl PairFilter for CollisionFreePairs<'_, '_> {
    fn accept(&self, q_left: &JointVector, q_right: &JointVector) -> bool {
        let mut s = self.scratch.borrow_mut();
        self.scene.update_arm(&mut s, Side::Left, q_left);
        self.scene.update_arm(&mut s, Side::Right, q_right);
        !self.scene.in_collision(&mut s, self.clearance)
    }
}

/// Solves the both-arm `problem`, keeping only pairs free of collision in `scene` (the head at
/// `head_pan` \[rad\], `clearance` \[m\] to spare). When solutions were found but every one
/// collides, the status is `NoSolution` with `rejected > 0` and `closest` the first refused pair
/// (its colliding pairs: [`Scene::colliding`] at that pair).
pub fn solve_dual_collision_free(
    scene: &Scene,
    scratch: &mut Scratch,
    head_pan: f64,
    arms: &ArmPair<ArmKinematics<'_>>,
    problem: &DualIkProblem,
    settings: &DualSettings,
    clearance: f64,
) -> Result<DualIkOutcome, DualIkError> {
    let filter = CollisionFreePairs::new(scene, scratch, head_pan, clearance);
    solve_with(arms, problem, &filter, settings)
}

#[cfg(test)]
mod tests {
    use std::time::{Duration, Instant};

    use super::*;
    use crate::collision::CollisionModel;
    use crate::kinematics::dual::ik::AcceptAll;
    use crate::kinematics::dual::{arms, hand_poses, relative_pose};
    use crate::kinematics::ik::IkStatus;
    use crate::kinematics::ik::numeric::SplitMix64;
    use crate::model::{KinematicModel, Robot};

    fn colliding(scene: &Scene, scratch: &mut Scratch, q: &ArmPair<JointVector>) -> bool {
        scene.update(scratch, &RobotState { left: q.left, right: q.right, head_pan: 0.0 });
        let mut hits = Vec::new();
        scene.colliding(scratch, false, &mut hits);
        !hits.is_empty()
    }

    /// Targets made from random pairs, some of them with the arms in each other: without the
    /// filter some answers collide; with it every answer is free (checked again by listing the
    /// colliding pairs), and some of the targets whose first answer collided are still solved.
    #[test]
    fn avoiding_collisions_returns_only_free_pairs() {
        let robot = Robot::embedded();
        let model = CollisionModel::embedded();
        let scene = Scene::new(&model);
        let mut scratch = Scratch::new(&model);
        let arms = arms(&robot, KinematicModel::Urdf);
        let chains = ArmPair::new(arms.left.chain, arms.right.chain);
        let mut rng = SplitMix64::new(7);
        let (mut collided_unfiltered, mut rescued) = (0, 0);
        for i in 0..200 {
            let draw = |rng: &mut SplitMix64, l: &[JointLimit; N_JOINTS]| -> JointVector {
                std::array::from_fn(|k| l[k].lower + (l[k].upper - l[k].lower) * rng.next_f64())
            };
            let truth = ArmPair::new(draw(&mut rng, arms.left.limits), draw(&mut rng, arms.right.limits));
            let x = hand_poses(chains, &truth);
            // Alternately the relative pose (one 14-joint problem) and a pose per hand.
            let (target, rel) = if i % 2 == 0 {
                (ArmPair::new(Some(x.left), None), Some(relative_pose(&x.left, &x.right)))
            } else {
                (ArmPair::new(Some(x.left), Some(x.right)), None)
            };
            let mut p = DualIkProblem::new(&arms, target, rel, Instant::now() + Duration::from_secs(1));
            p.rng_seed = i;
            let plain = solve_with(&arms, &p, &AcceptAll, &DualSettings::default()).unwrap();
            if plain.status != IkStatus::Solved
                || !colliding(&scene, &mut scratch, &plain.solutions[0].joints)
            {
                continue;
            }
            collided_unfiltered += 1;
            let out = solve_dual_collision_free(
                &scene,
                &mut scratch,
                0.0,
                &arms,
                &p,
                &DualSettings::default(),
                0.0,
            )
            .unwrap();
            assert!(out.rejected > 0, "case {i}: the first answer collides, so it is refused");
            match out.status {
                IkStatus::Solved => {
                    rescued += 1;
                    for s in &out.solutions {
                        assert!(
                            !colliding(&scene, &mut scratch, &s.joints),
                            "case {i}: a colliding pair returned"
                        );
                    }
                }
                IkStatus::NoSolution => {
                    let c = out.closest.expect("the first refused pair");
                    assert!(
                        colliding(&scene, &mut scratch, &c.joints),
                        "case {i}: closest is a refused pair"
                    );
                }
                IkStatus::Timeout => panic!("case {i}: timed out"),
            }
        }
        assert!(collided_unfiltered >= 5, "only {collided_unfiltered} unfiltered answers collided");
        assert!(rescued >= 1, "no colliding target was solved free of collision");
    }
}
