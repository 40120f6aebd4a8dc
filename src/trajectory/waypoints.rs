//! Waypoints given as joint vectors or as end-effector poses; the poses are solved by IK, each
//! from the waypoint before it (the first from a seed), so the path stays on one branch.
//!
//! Poses are `x_base_target`: the end-effector (hand, or the tool `x_hand_tool`) in the chain's
//! base frame; joints in rad.

use std::time::{Duration, Instant};

use crate::kinematics::ik::{IkProblem, IkStatus, numeric};
use crate::math::Se3;
use crate::model::{Chain, JointLimit, JointVector, N_JOINTS};

/// IK time budget of one pose waypoint.
pub const IK_BUDGET_PER_WAYPOINT: Duration = Duration::from_millis(200);
/// IK time budget of all the pose waypoints of one trajectory.
pub const IK_BUDGET_TOTAL: Duration = Duration::from_secs(2);

/// A waypoint: joints \[rad\], or an end-effector pose in the chain's base frame.
#[derive(Clone, Copy, Debug)]
pub enum Waypoint {
    /// Joint angles \[rad\].
    Joints(JointVector),
    /// `x_base_target`.
    Pose(Se3),
}

/// A pose waypoint with no IK solution inside the joint limits (within the budget).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnreachableWaypoint {
    /// Its index among the waypoints.
    pub index: usize,
    /// Whether the search ran out of time (rather than out of options).
    pub timed_out: bool,
    /// The closest pose reached: position error \[m\] and orientation error \[rad\].
    pub closest: Option<(f64, f64)>,
}

impl std::fmt::Display for UnreachableWaypoint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.timed_out {
            "no IK solution within the joint limits found in the time budget"
        } else {
            "no IK solution within the joint limits"
        })?;
        match self.closest {
            Some((p, o)) => write!(f, " (closest: {p:.3e} m, {o:.3e} rad away)"),
            None => Ok(()),
        }
    }
}

/// The waypoints as joint vectors: each pose solved by IK from the previous waypoint (the
/// first from `seed`), at most [`IK_BUDGET_PER_WAYPOINT`] each and [`IK_BUDGET_TOTAL`] in all.
/// CPU-bound: call it off async workers.
pub fn solve_waypoints(
    chain: &Chain,
    limits: &[JointLimit; N_JOINTS],
    x_hand_tool: Option<&Se3>,
    seed: JointVector,
    waypoints: &[Waypoint],
) -> Result<Vec<JointVector>, UnreachableWaypoint> {
    let mut joints: Vec<JointVector> = Vec::with_capacity(waypoints.len());
    let end_of_budget = Instant::now() + IK_BUDGET_TOTAL;
    for (index, w) in waypoints.iter().enumerate() {
        match w {
            Waypoint::Joints(q) => joints.push(*q),
            Waypoint::Pose(x_base_target) => {
                let deadline = (Instant::now() + IK_BUDGET_PER_WAYPOINT).min(end_of_budget);
                let mut problem = IkProblem::new(limits, *x_base_target, deadline);
                problem.seed = joints.last().copied().unwrap_or(seed);
                problem.x_hand_tool = x_hand_tool.copied();
                let outcome = numeric::solve(chain, limits, &problem);
                match (outcome.status, outcome.solutions.first()) {
                    (IkStatus::Solved, Some(s)) => joints.push(s.joints),
                    _ => {
                        return Err(UnreachableWaypoint {
                            index,
                            timed_out: outcome.status == IkStatus::Timeout,
                            closest: outcome.closest.map(|c| (c.position_error, c.orientation_error)),
                        });
                    }
                }
            }
        }
    }
    Ok(joints)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::fk::hand_pose;
    use crate::model::{Robot, Side};

    #[test]
    fn a_pose_waypoint_is_solved_to_that_pose_and_an_unreachable_one_is_named() {
        let robot = Robot::embedded();
        let arm = robot.arm(Side::Left);
        let chain = arm.urdf_chain;
        let q_goal = [0.3, -0.4, 0.1, 1.1, -0.2, 0.9, 0.3];
        let x_goal = hand_pose(&chain, &q_goal);
        let start = arm.mid_range();
        let far = Se3 { translation: crate::math::Vec3::new(3.0, 0.0, 0.0), ..x_goal };
        let solved = solve_waypoints(
            &chain,
            &arm.limits,
            None,
            start,
            &[Waypoint::Joints(start), Waypoint::Pose(x_goal)],
        )
        .unwrap();
        let reached = hand_pose(&chain, &solved[1]);
        assert!((reached.translation - x_goal.translation).norm() < 1e-6);
        let err = solve_waypoints(
            &chain,
            &arm.limits,
            None,
            start,
            &[Waypoint::Joints(start), Waypoint::Pose(far)],
        )
        .unwrap_err();
        assert_eq!(err.index, 1);
        assert!(err.to_string().starts_with("no IK solution within the joint limits"), "{err}");
    }
}
