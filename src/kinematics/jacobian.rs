//! The geometric Jacobian of the end-effector (Siciliano et al. 2009, §3.1.3; Featherstone 2008,
//! §4.2): column `k` is `[z_k × (p_ee − p_k); z_k]` for revolute joint `k` with axis `z_k` through
//! `p_k`, all in the base frame. Rows are `[vx, vy, vz, wx, wy, wz]` (linear first); the
//! reference point is the end-effector origin; the axes are the base frame's (Pinocchio's
//! `LOCAL_WORLD_ALIGNED`).

use nalgebra::SMatrix;

use super::fk::{ChainFrames, hand_from_w2, walk};
use crate::math::{Se3, Vec3};
use crate::model::{Chain, JointVector, N_JOINTS};

/// A 6×7 Jacobian, rows `[vx, vy, vz, wx, wy, wz]`, columns in joint order.
pub type Jacobian = SMatrix<f64, 6, N_JOINTS>;

/// The Jacobian of the point at `p_base_ee` \[m\] rigidly attached to the last body, from the
/// chain's joint frames. Linear rows in m/rad, angular rows dimensionless.
#[inline]
pub fn jacobian_from_frames(frames: &ChainFrames, p_base_ee: &Vec3) -> Jacobian {
    let mut j = Jacobian::zeros();
    for k in 0..N_JOINTS {
        let x = &frames.x_base_joint[k];
        let z: Vec3 = x.rotation.column(2).into();
        let v = z.cross(&(p_base_ee - x.translation));
        j[(0, k)] = v.x;
        j[(1, k)] = v.y;
        j[(2, k)] = v.z;
        j[(3, k)] = z.x;
        j[(4, k)] = z.y;
        j[(5, k)] = z.z;
    }
    j
}

/// The end-effector pose (the hand, or `x_hand_tool` past it) in the base frame and its
/// Jacobian with base-frame axes, for joint angles `q` \[rad\].
///
/// Fused with forward kinematics: the recursion keeps only each joint's axis `z_k` and origin
/// `p_k` (no joint frame is stored), and the columns are filled once the end-effector is known.
#[inline]
pub fn ee_pose_and_jacobian(chain: &Chain, q: &JointVector, x_hand_tool: Option<&Se3>) -> (Se3, Jacobian) {
    let mut z = [[0.0; 3]; N_JOINTS];
    let mut p = [[0.0; 3]; N_JOINTS];
    let (r, t) = walk(chain, q, |k, r, t| {
        z[k] = r[2];
        p[k] = *t;
    });
    let x_base_hand = hand_from_w2(chain, &r, &t);
    let x_base_ee = match x_hand_tool {
        Some(tool) => x_base_hand * *tool,
        None => x_base_hand,
    };
    let e = &x_base_ee.translation;
    let mut j = Jacobian::zeros();
    for (k, col) in j.data.0.iter_mut().enumerate() {
        let zk = &z[k];
        let d = [e.x - p[k][0], e.y - p[k][1], e.z - p[k][2]];
        *col = [
            zk[1] * d[2] - zk[2] * d[1],
            zk[2] * d[0] - zk[0] * d[2],
            zk[0] * d[1] - zk[1] * d[0],
            zk[0],
            zk[1],
            zk[2],
        ];
    }
    (x_base_ee, j)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::fk::hand_pose;
    use crate::model::{KinematicModel, Robot};

    #[test]
    fn jacobian_matches_central_differences() {
        let robot = Robot::embedded();
        let chain = robot.right.chain(KinematicModel::Urdf);
        let q = [0.3, -0.7, 1.1, 1.4, -0.6, 0.9, -1.3];
        let (x, j) = ee_pose_and_jacobian(chain, &q, None);
        let h = 1e-6;
        for k in 0..N_JOINTS {
            let mut qp = q;
            let mut qm = q;
            qp[k] += h;
            qm[k] -= h;
            let xp = hand_pose(chain, &qp);
            let xm = hand_pose(chain, &qm);
            let dv = (xp.translation - xm.translation) / (2.0 * h);
            let dr = xp.rotation * xm.rotation.transpose();
            let dw = Vec3::new(dr[(2, 1)] - dr[(1, 2)], dr[(0, 2)] - dr[(2, 0)], dr[(1, 0)] - dr[(0, 1)])
                / (4.0 * h);
            for r in 0..3 {
                assert!((j[(r, k)] - dv[r]).abs() < 1e-8);
                assert!((j[(r + 3, k)] - dw[r]).abs() < 1e-8);
            }
        }
        assert_eq!(x, hand_pose(chain, &q));
    }
}
