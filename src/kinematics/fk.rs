//! Forward kinematics of a 7-joint chain (Craig 2005, ch. 3; Featherstone 2008, §4.1).
//!
//! `x_base_joint[k] = x_base_joint[k-1] · x_parent_joint[k] · Rz(q_k)`; the hand is
//! `x_base_hand = x_base_joint[6] · x_w2_hand`. Poses are in the chain's base frame (the robot
//! base frame for both models), lengths in metres, angles in radians.

use crate::math::Se3;
use crate::model::{Chain, JointVector, N_JOINTS};

/// Every joint frame (after its rotation) and the hand frame, in the base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChainFrames {
    /// Joint frame `k` (the URDF child link of joint `k`) in the base frame.
    pub x_base_joint: [Se3; N_JOINTS],
    /// The hand frame in the base frame.
    pub x_base_hand: Se3,
}

/// The hand pose in the base frame for joint angles `q` \[rad\].
#[inline]
pub fn hand_pose(chain: &Chain, q: &JointVector) -> Se3 {
    let mut x = Se3::identity();
    for k in 0..N_JOINTS {
        let (s, c) = q[k].sin_cos();
        x = (x * chain.x_parent_joint[k]).then_rot_z(s, c);
    }
    x * chain.x_w2_hand
}

/// Every joint frame and the hand pose in the base frame for joint angles `q` \[rad\].
#[inline]
pub fn joint_frames(chain: &Chain, q: &JointVector) -> ChainFrames {
    let mut x_base_joint = [Se3::identity(); N_JOINTS];
    let mut x = Se3::identity();
    for k in 0..N_JOINTS {
        let (s, c) = q[k].sin_cos();
        x = (x * chain.x_parent_joint[k]).then_rot_z(s, c);
        x_base_joint[k] = x;
    }
    ChainFrames { x_base_joint, x_base_hand: x * chain.x_w2_hand }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{KinematicModel, Robot, dh};

    #[test]
    fn exact_dh_table_reproduces_the_urdf_chain() {
        let robot = Robot::embedded();
        for arm in [&robot.left, &robot.right] {
            let exact = dh::chain_from_table(&dh::EXACT_TABLE, &arm.x_base_shoulder());
            for i in 0..50 {
                let q: JointVector = std::array::from_fn(|k| {
                    let l = arm.limits[k];
                    l.lower + (l.upper - l.lower) * (((i * 7 + k) as f64 * 0.618_033_988_7).fract())
                });
                let a = joint_frames(arm.chain(KinematicModel::Urdf), &q);
                let b = joint_frames(&exact, &q);
                for k in 0..N_JOINTS {
                    assert!((a.x_base_joint[k].translation - b.x_base_joint[k].translation).norm() < 1e-10);
                    assert!((a.x_base_joint[k].rotation - b.x_base_joint[k].rotation).abs().max() < 1e-10);
                }
                assert!((a.x_base_hand.translation - b.x_base_hand.translation).norm() < 1e-10);
                assert!((a.x_base_hand.rotation - b.x_base_hand.rotation).abs().max() < 1e-10);
            }
        }
    }

    #[test]
    fn hand_pose_equals_last_of_joint_frames() {
        let robot = Robot::embedded();
        let q = [0.1, -0.5, 0.3, 1.2, -0.4, 0.8, 0.2];
        let chain = robot.left.chain(KinematicModel::Urdf);
        assert_eq!(hand_pose(chain, &q), joint_frames(chain, &q).x_base_hand);
    }
}
