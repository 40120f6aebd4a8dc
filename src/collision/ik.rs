//! Collision-free inverse kinematics: the numeric solver with every converged solution checked
//! against the scene (the other arm, the head, obstacles, attached objects, padding), and
//! rejected ones replaced by further restarts ([`crate::kinematics::ik::numeric::solve_filtered`]).
//!
//! `clearance` asks for at least that distance between every checked pair of the padded
//! geometry: a solution is accepted when no pair is closer than its padding plus the clearance.

use super::query::{RobotState, Scene, Scratch};
use crate::kinematics::ik::numeric::{FilteredOutcome, NumericSettings, solve_filtered};
use crate::kinematics::ik::{IkProblem, IkSolution};
use crate::model::{Chain, JointLimit, N_JOINTS, Side};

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
