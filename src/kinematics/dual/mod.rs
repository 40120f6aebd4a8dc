//! Both arms at once: forward kinematics of the pair ([`hand_poses`], [`joint_frames`]), two-hand
//! inverse kinematics with an optional relative pose between the hands ([`ik`]), and the
//! both-arm Cartesian carry ([`carry`]).
//!
//! A both-arm joint vector is the left arm's seven angles followed by the right arm's
//! ([`DualJointVector`], `[left s0 … w2, right s0 … w2]`, rad). Per-arm values are an
//! [`ArmPair`]. Every pose is in the robot base frame (both arms' chains share it).
//!
//! The relative pose of the two hands is `x_left_right`: the right end-effector's pose in the
//! left end-effector's frame (each end-effector the hand, or its tool when one is given), so that
//! `x_base_right = x_base_left · x_left_right`, as when both hands carry one object.

pub mod carry;
pub mod ik;

use crate::kinematics::fk;
use crate::kinematics::fk::ChainFrames;
use crate::math::Se3;
use crate::model::{Chain, JointLimit, JointVector, KinematicModel, N_JOINTS, Robot, Side};

/// Number of joints of both arms.
pub const DUAL_JOINTS: usize = 2 * N_JOINTS;

/// Both arms' joint angles \[rad\]: left s0 … w2, then right s0 … w2.
pub type DualJointVector = [f64; DUAL_JOINTS];

/// One value per arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct ArmPair<T> {
    /// The left arm's.
    pub left: T,
    /// The right arm's.
    pub right: T,
}

impl<T> ArmPair<T> {
    /// A pair from its two parts.
    pub const fn new(left: T, right: T) -> Self {
        Self { left, right }
    }

    /// The part of one arm.
    pub fn get(&self, side: Side) -> &T {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }

    /// The part of one arm, mutably.
    pub fn get_mut(&mut self, side: Side) -> &mut T {
        match side {
            Side::Left => &mut self.left,
            Side::Right => &mut self.right,
        }
    }

    /// Applies `f` to both parts (left first).
    pub fn map<U>(self, mut f: impl FnMut(Side, T) -> U) -> ArmPair<U> {
        ArmPair { left: f(Side::Left, self.left), right: f(Side::Right, self.right) }
    }

    /// Both parts by reference.
    pub fn as_ref(&self) -> ArmPair<&T> {
        ArmPair { left: &self.left, right: &self.right }
    }
}

impl ArmPair<JointVector> {
    /// The 14-vector `[left…, right…]`.
    pub fn joined(&self) -> DualJointVector {
        join(&self.left, &self.right)
    }
}

/// `[left…, right…]` from the two arms' joint vectors.
#[inline]
pub fn join(q_left: &JointVector, q_right: &JointVector) -> DualJointVector {
    std::array::from_fn(|k| if k < N_JOINTS { q_left[k] } else { q_right[k - N_JOINTS] })
}

/// The two arms' joint vectors of a 14-vector `[left…, right…]`.
#[inline]
pub fn split(q: &DualJointVector) -> ArmPair<JointVector> {
    ArmPair { left: std::array::from_fn(|k| q[k]), right: std::array::from_fn(|k| q[N_JOINTS + k]) }
}

/// One arm's kinematic description and limits, borrowed from a [`Robot`].
#[derive(Clone, Copy, Debug)]
pub struct ArmKinematics<'a> {
    /// The chain from the base frame to the hand.
    pub chain: &'a Chain,
    /// Joint limits in chain order.
    pub limits: &'a [JointLimit; N_JOINTS],
}

/// Both arms' kinematic descriptions of one model.
pub fn arms(robot: &Robot, model: KinematicModel) -> ArmPair<ArmKinematics<'_>> {
    ArmPair::new(
        ArmKinematics { chain: robot.left.chain(model), limits: &robot.left.limits },
        ArmKinematics { chain: robot.right.chain(model), limits: &robot.right.limits },
    )
}

/// Both hand poses in the base frame for both arms' joint angles \[rad\]: each is exactly (to
/// the last bit) the single-arm [`fk::hand_pose`] of that arm.
#[inline]
pub fn hand_poses(chains: ArmPair<&Chain>, q: &ArmPair<JointVector>) -> ArmPair<Se3> {
    ArmPair::new(fk::hand_pose(chains.left, &q.left), fk::hand_pose(chains.right, &q.right))
}

/// Every joint frame and both hand poses in the base frame (each arm's part is exactly its
/// single-arm [`fk::joint_frames`]).
#[inline]
pub fn joint_frames(chains: ArmPair<&Chain>, q: &ArmPair<JointVector>) -> ArmPair<ChainFrames> {
    ArmPair::new(fk::joint_frames(chains.left, &q.left), fk::joint_frames(chains.right, &q.right))
}

/// The right end-effector's pose in the left end-effector's frame, `x_left_right =
/// x_base_left⁻¹ · x_base_right`.
#[inline]
pub fn relative_pose(x_base_left: &Se3, x_base_right: &Se3) -> Se3 {
    x_base_left.inverse() * *x_base_right
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn join_and_split_are_inverse() {
        let q: DualJointVector = std::array::from_fn(|k| k as f64 * 0.1 - 0.7);
        let p = split(&q);
        for k in 0..N_JOINTS {
            assert_eq!(p.left[k], q[k]);
            assert_eq!(p.right[k], q[N_JOINTS + k]);
        }
        assert_eq!(p.joined(), q);
        assert_eq!(join(&p.left, &p.right), q);
    }

    #[test]
    fn relative_pose_composes_back() {
        let a = Se3::from_xyz_rpy([0.6, 0.3, 0.1], [0.2, -0.4, 1.0]);
        let b = Se3::from_xyz_rpy([0.5, -0.2, 0.3], [-1.0, 0.3, 0.2]);
        let x = a * relative_pose(&a, &b);
        assert!((x.translation - b.translation).norm() < 1e-15);
        assert!((x.rotation - b.rotation).abs().max() < 1e-15);
    }
}
