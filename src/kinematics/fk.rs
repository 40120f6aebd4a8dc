//! Forward kinematics of a 7-joint chain (Craig 2005, ch. 3; Featherstone 2008, §4.1).
//!
//! `x_base_joint[k] = x_base_joint[k-1] · x_parent_joint[k] · Rz(q_k)`; the hand is
//! `x_base_hand = x_base_joint[6] · x_w2_hand`. Poses are in the chain's base frame (the robot
//! base frame for both models), lengths in metres, angles in radians.
//!
//! One recursion (`walk`) serves every caller, for the URDF and the DH chain alike. It is
//! written out on rotation columns: per joint `t_k = R_{k-1}·t_p + t_{k-1}` (9 multiplications),
//! `A = R_{k-1}·R_p` (27) and `R_k = [A₀c + A₁s, A₁c − A₀s, A₂]` (12), with all seven sines and
//! cosines computed up front by [`sincos::joint_sin_cos`](crate::math::sincos::joint_sin_cos). The first
//! joint starts from its placement (no product with the identity), and a hand placement whose
//! rotation is exactly the identity (both Baxter models) costs 9 multiplications instead of 36.

use nalgebra::ArrayStorage;

use crate::math::sincos::joint_sin_cos;
use crate::math::{Mat3, Se3, Vec3};
use crate::model::{Chain, JointVector, N_JOINTS};

/// The end-effector pose in the frame of `x_frame_hand` (the hand's pose in it): the hand, or
/// `x_hand_tool` past it.
#[inline]
pub fn end_effector(x_frame_hand: Se3, x_hand_tool: Option<&Se3>) -> Se3 {
    match x_hand_tool {
        Some(t) => x_frame_hand * *t,
        None => x_frame_hand,
    }
}

/// A rotation as its three columns (the child frame's axes in the parent frame).
pub(crate) type Cols = [[f64; 3]; 3];

/// Every joint frame (after its rotation) and the hand frame, in the base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChainFrames {
    /// Joint frame `k` (the URDF child link of joint `k`) in the base frame.
    pub x_base_joint: [Se3; N_JOINTS],
    /// The hand frame in the base frame.
    pub x_base_hand: Se3,
}

#[inline(always)]
fn cols(m: &Mat3) -> &Cols {
    &m.data.0
}

#[inline(always)]
fn to_se3(r: &Cols, t: &[f64; 3]) -> Se3 {
    Se3 { rotation: Mat3::from_data(ArrayStorage(*r)), translation: Vec3::new(t[0], t[1], t[2]) }
}

/// `r · v` for a rotation given by columns.
#[inline(always)]
pub(crate) fn rot_vec(r: &Cols, v: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| r[0][i] * v[0] + r[1][i] * v[1] + r[2][i] * v[2])
}

/// `r · v + t`.
#[inline(always)]
fn transform(r: &Cols, v: &[f64; 3], t: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| r[0][i] * v[0] + r[1][i] * v[1] + r[2][i] * v[2] + t[i])
}

/// `[a·c + b·s, b·c − a·s]`: columns `a`, `b` turned by the angle with sine `s`, cosine `c`.
#[inline(always)]
fn turn(a: &[f64; 3], b: &[f64; 3], s: f64, c: f64) -> ([f64; 3], [f64; 3]) {
    (std::array::from_fn(|i| a[i] * c + b[i] * s), std::array::from_fn(|i| b[i] * c - a[i] * s))
}

/// The joint recursion. Calls `visit(k, r_base_joint, p_base_joint)` for every joint `k` in
/// order and returns the W2 joint frame (rotation columns, origin) in the base frame.
#[inline(always)]
pub(crate) fn walk(
    chain: &Chain,
    q: &JointVector,
    mut visit: impl FnMut(usize, &Cols, &[f64; 3]),
) -> (Cols, [f64; 3]) {
    let (s, c) = joint_sin_cos(q);
    let p0 = &chain.x_parent_joint[0];
    let rp = cols(&p0.rotation);
    let (n0, n1) = turn(&rp[0], &rp[1], s[0], c[0]);
    let mut r: Cols = [n0, n1, rp[2]];
    let mut t: [f64; 3] = p0.translation.into();
    visit(0, &r, &t);
    for k in 1..N_JOINTS {
        let p = &chain.x_parent_joint[k];
        let rp = cols(&p.rotation);
        t = transform(&r, &p.translation.into(), &t);
        let a0 = rot_vec(&r, &rp[0]);
        let a1 = rot_vec(&r, &rp[1]);
        let a2 = rot_vec(&r, &rp[2]);
        let (n0, n1) = turn(&a0, &a1, s[k], c[k]);
        r = [n0, n1, a2];
        visit(k, &r, &t);
    }
    (r, t)
}

/// The hand frame from the W2 joint frame: `x_base_w2 · x_w2_hand`.
#[inline(always)]
pub(crate) fn hand_from_w2(chain: &Chain, r: &Cols, t: &[f64; 3]) -> Se3 {
    let h = &chain.x_w2_hand;
    let th = transform(r, &h.translation.into(), t);
    if h.rotation == Mat3::identity() {
        to_se3(r, &th)
    } else {
        let rh = cols(&h.rotation);
        to_se3(&[rot_vec(r, &rh[0]), rot_vec(r, &rh[1]), rot_vec(r, &rh[2])], &th)
    }
}

/// The hand pose in the base frame for joint angles `q` \[rad\].
#[inline]
pub fn hand_pose(chain: &Chain, q: &JointVector) -> Se3 {
    let (r, t) = walk(chain, q, |_, _, _| {});
    hand_from_w2(chain, &r, &t)
}

/// Every joint frame and the hand pose in the base frame for joint angles `q` \[rad\].
#[inline]
pub fn joint_frames(chain: &Chain, q: &JointVector) -> ChainFrames {
    let mut x_base_joint = [Se3::identity(); N_JOINTS];
    let (r, t) = walk(chain, q, |k, r, t| x_base_joint[k] = to_se3(r, t));
    ChainFrames { x_base_joint, x_base_hand: hand_from_w2(chain, &r, &t) }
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

    /// The textbook product `x · x_parent_joint[k] · Rz(q_k)` on nalgebra types.
    fn naive(chain: &Chain, q: &JointVector) -> ChainFrames {
        let mut x_base_joint = [Se3::identity(); N_JOINTS];
        let mut x = Se3::identity();
        for k in 0..N_JOINTS {
            x = x * chain.x_parent_joint[k] * Se3::rot_z(q[k]);
            x_base_joint[k] = x;
        }
        ChainFrames { x_base_joint, x_base_hand: x * chain.x_w2_hand }
    }

    fn assert_close(a: &Se3, b: &Se3, tol: f64) {
        assert!((a.rotation - b.rotation).abs().max() <= tol, "{a:?} {b:?}");
        assert!((a.translation - b.translation).abs().max() <= tol, "{a:?} {b:?}");
    }

    #[test]
    fn written_out_recursion_equals_the_matrix_product() {
        let robot = Robot::embedded();
        let mut tilted = robot.left.urdf_chain;
        tilted.x_w2_hand = Se3::from_xyz_rpy([0.01, -0.02, 0.11], [0.3, -0.2, 0.1]);
        for chain in [&robot.left.urdf_chain, &robot.right.urdf_chain, &robot.left.dh_chain, &tilted] {
            for i in 0..200 {
                let q: JointVector =
                    std::array::from_fn(|k| ((i * 7 + k) as f64 * 0.754_877_666).fract() * 8.0 - 4.0);
                let a = joint_frames(chain, &q);
                let b = naive(chain, &q);
                for k in 0..N_JOINTS {
                    assert_close(&a.x_base_joint[k], &b.x_base_joint[k], 1e-14);
                }
                assert_close(&a.x_base_hand, &b.x_base_hand, 1e-14);
                assert_eq!(hand_pose(chain, &q), a.x_base_hand);
            }
        }
    }
}
