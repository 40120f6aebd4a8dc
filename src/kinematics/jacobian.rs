//! The geometric Jacobian of the end-effector (Siciliano et al. 2009, §3.1.3; Featherstone 2008,
//! §4.2): column `k` is `[z_k × (p_ee − p_k); z_k]` for revolute joint `k` with axis `z_k` through
//! `p_k`, all in the base frame. Rows are `[vx, vy, vz, wx, wy, wz]` (linear first); the
//! reference point is the end-effector origin; the axes are the base frame's (Pinocchio's
//! `LOCAL_WORLD_ALIGNED`).

use nalgebra::SMatrix;

use super::fk::{ChainFrames, hand_from_w2, walk};
use crate::math::{Mat3, Se3, Vec3};
use crate::model::{Arm, Chain, Frame, JointVector, N_JOINTS};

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

/// Which axes the rows of a Jacobian are expressed in; the reference point is always the
/// end-effector (Pinocchio's `ReferenceFrame`: `Frame` is `LOCAL_WORLD_ALIGNED` when the frame
/// is the base, `EndEffector` is `LOCAL`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum ExpressedIn {
    /// The axes of the request's frame (`base`, `arm_mount` or `shoulder`).
    #[default]
    Frame,
    /// The end-effector's own axes (the hand, or the tool when one is given).
    EndEffector,
}

/// The same Jacobian with its rows in other axes: `r_base_axes` is the orientation of the new
/// axes in the base frame, and both 3-row blocks are turned by its transpose,
/// `J_new = diag(Rᵀ, Rᵀ) · J_base`. Singular values do not change.
#[inline]
pub fn rotate_rows(j_base: &Jacobian, r_base_axes: &Mat3) -> Jacobian {
    let rt = r_base_axes.transpose();
    let mut j = Jacobian::zeros();
    for k in 0..N_JOINTS {
        let c = j_base.column(k);
        let v = rt * Vec3::new(c[0], c[1], c[2]);
        let w = rt * Vec3::new(c[3], c[4], c[5]);
        j.column_mut(k).copy_from_slice(&[v.x, v.y, v.z, w.x, w.y, w.z]);
    }
    j
}

/// The Jacobian for joint rates in degrees: it maps q̇ \[deg/s\] to the twist with the linear
/// part in m/s and the angular part in deg/s. The linear rows are multiplied by π/180 (they
/// become m/deg); the angular rows are unchanged (deg/deg = rad/rad).
#[inline]
pub fn per_degree(j: &Jacobian) -> Jacobian {
    let mut out = *j;
    for k in 0..N_JOINTS {
        for r in 0..3 {
            out[(r, k)] *= std::f64::consts::PI / 180.0;
        }
    }
    out
}

/// Where the rows of a Jacobian or twist are expressed: the axes of a frame of the arm
/// (rotation `r_base_frame`) or the end-effector's own; the reference point is always the
/// end-effector.
#[derive(Clone, Copy, Debug)]
pub struct Axes {
    /// The request frame's orientation in the base frame.
    pub r_base_frame: Mat3,
    /// Frame or end-effector axes.
    pub expressed_in: ExpressedIn,
}

impl Axes {
    /// The axes of `frame` of `arm`, or the end-effector's.
    pub fn new(arm: &Arm, frame: Frame, expressed_in: ExpressedIn) -> Self {
        Self { r_base_frame: arm.x_base_frame(frame).rotation, expressed_in }
    }

    /// The end-effector pose and the SI Jacobian (m/rad, rad/rad) with rows in these axes.
    pub fn jacobian(&self, chain: &Chain, q: &JointVector, x_hand_tool: Option<&Se3>) -> (Se3, Jacobian) {
        let (x_base_ee, j_base) = ee_pose_and_jacobian(chain, q, x_hand_tool);
        let r = match self.expressed_in {
            ExpressedIn::Frame => self.r_base_frame,
            ExpressedIn::EndEffector => x_base_ee.rotation,
        };
        (x_base_ee, rotate_rows(&j_base, &r))
    }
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

    #[test]
    fn rows_in_end_effector_axes_match_body_frame_differences() {
        let robot = Robot::embedded();
        let chain = robot.left.chain(KinematicModel::Dh);
        let q = [-0.4, 0.2, -1.0, 0.6, 2.0, -0.3, 0.7];
        let (x, j) = ee_pose_and_jacobian(chain, &q, None);
        let j_ee = rotate_rows(&j, &x.rotation);
        let h = 1e-6;
        for k in 0..N_JOINTS {
            let (mut qp, mut qm) = (q, q);
            qp[k] += h;
            qm[k] -= h;
            let (xp, xm) = (hand_pose(chain, &qp), hand_pose(chain, &qm));
            // Linear velocity of the origin in the current hand axes; angular velocity from
            // the body-frame rotation difference xᵀ·(x_p − x_m)/2h (skew part).
            let dv = x.rotation.transpose() * (xp.translation - xm.translation) / (2.0 * h);
            let d = x.rotation.transpose() * (xp.rotation - xm.rotation) / (2.0 * h);
            let dw = Vec3::new(d[(2, 1)] - d[(1, 2)], d[(0, 2)] - d[(2, 0)], d[(1, 0)] - d[(0, 1)]) / 2.0;
            for r in 0..3 {
                assert!((j_ee[(r, k)] - dv[r]).abs() < 1e-8);
                assert!((j_ee[(r + 3, k)] - dw[r]).abs() < 1e-8);
            }
        }
    }

    #[test]
    fn per_degree_scales_only_the_linear_rows() {
        let robot = Robot::embedded();
        let (_, j) = ee_pose_and_jacobian(robot.right.chain(KinematicModel::Urdf), &[0.1; 7], None);
        let d = per_degree(&j);
        let qd_deg = nalgebra::SVector::<f64, 7>::from([10.0, -5.0, 3.0, 1.0, 0.0, 2.0, -7.0]);
        let twist_si = j * (qd_deg * std::f64::consts::PI / 180.0);
        let twist_deg = d * qd_deg;
        for r in 0..3 {
            assert!((twist_deg[r] - twist_si[r]).abs() < 1e-15);
            assert!((twist_deg[r + 3] - twist_si[r + 3].to_degrees()).abs() < 1e-12);
        }
    }

    #[test]
    fn tool_point_jacobian_adds_the_lever_arm() {
        let robot = Robot::embedded();
        let chain = robot.left.chain(KinematicModel::Urdf);
        let q = [0.5, -0.3, 0.2, 1.0, 0.4, 0.6, -0.8];
        let tool = Se3::from_xyz_rpy([0.02, -0.01, 0.13], [0.1, 0.2, 0.3]);
        let (x_hand, j_hand) = ee_pose_and_jacobian(chain, &q, None);
        let (x_tool, j_tool) = ee_pose_and_jacobian(chain, &q, Some(&tool));
        assert_eq!(x_tool, x_hand * tool);
        let lever = x_tool.translation - x_hand.translation;
        for k in 0..N_JOINTS {
            let w = Vec3::new(j_hand[(3, k)], j_hand[(4, k)], j_hand[(5, k)]);
            let v = Vec3::new(j_hand[(0, k)], j_hand[(1, k)], j_hand[(2, k)]) + w.cross(&lever);
            for r in 0..3 {
                assert!((j_tool[(r, k)] - v[r]).abs() < 1e-15);
                assert_eq!(j_tool[(r + 3, k)], j_hand[(r + 3, k)]);
            }
        }
    }
}
