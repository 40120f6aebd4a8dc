//! Denavit–Hartenberg tables of the arm and their conversion into a [`Chain`].
//!
//! Standard DH: `A_i = Rz(q_i + θoff_i) · Tz(d_i) · Tx(a_i) · Rx(α_i)` and
//! `X_shoulder_hand = A_1 ⋯ A_7`; frame 0 is the shoulder frame (S0 joint at S0 = 0) and frame 7
//! is the hand frame.
//!
//! The chain built from a table reports joint frames that match the URDF's link frames
//! (`s1 = F1·Rz(q2)`, `e0 = F2·Tz(0.102)·Rz(q3)`, `e1 = F3·Rz(−π/2)·Rz(q4)`, …), so `links`
//! answers of the two models can be compared frame by frame.

use std::f64::consts::FRAC_PI_2;

use super::{Chain, N_JOINTS};
use crate::math::{Se3, Vec3};

/// One row of a standard DH table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhRow {
    /// Constant added to the joint angle \[rad\].
    pub theta_offset: f64,
    /// Offset along the previous z axis \[m\].
    pub d: f64,
    /// Length along the new x axis \[m\].
    pub a: f64,
    /// Twist about the new x axis \[rad\].
    pub alpha: f64,
}

const fn row(theta_offset: f64, d: f64, a: f64, alpha: f64) -> DhRow {
    DhRow { theta_offset, d, a, alpha }
}

/// The seed paper's table, sign-corrected, with the paper's own lengths (d3 = 364.35 mm, 0.07 mm
/// short of the URDF). Its hand position agrees with the URDF model to within 0.1 mm.
pub const PAPER_TABLE: [DhRow; N_JOINTS] = [
    row(0.0, 0.27035, 0.069, -FRAC_PI_2),
    row(FRAC_PI_2, 0.0, 0.0, FRAC_PI_2),
    row(0.0, 0.36435, 0.069, -FRAC_PI_2),
    row(0.0, 0.0, 0.0, FRAC_PI_2),
    row(0.0, 0.37429, 0.010, -FRAC_PI_2),
    row(0.0, 0.0, 0.0, FRAC_PI_2),
    row(0.0, 0.229525, 0.0, 0.0),
];

/// The exact table of the URDF geometry (d3 = 0.102 + 0.26242 m, d5 = 0.10359 + 0.2707 m,
/// d7 = 0.115975 + 0.11355 m); it reproduces the URDF chain to about 1e-11.
pub const EXACT_TABLE: [DhRow; N_JOINTS] = [
    row(0.0, 0.27035, 0.069, -FRAC_PI_2),
    row(FRAC_PI_2, 0.0, 0.0, FRAC_PI_2),
    row(0.0, 0.102 + 0.26242, 0.069, -FRAC_PI_2),
    row(0.0, 0.0, 0.0, FRAC_PI_2),
    row(0.0, 0.10359 + 0.2707, 0.010, -FRAC_PI_2),
    row(0.0, 0.0, 0.0, FRAC_PI_2),
    row(0.0, 0.115975 + 0.11355, 0.0, 0.0),
];

/// `C_k`: where the URDF puts joint frame `k` relative to DH frame `k-1` (before the joint's
/// rotation). Each is a translation along or rotation about z, so it commutes with `Rz(q_k)`.
fn urdf_frame_correction(k: usize) -> Se3 {
    match k {
        2 => Se3::from_translation(Vec3::new(0.0, 0.0, 0.102)),
        3 | 5 => Se3::rot_z(-FRAC_PI_2),
        4 => Se3::from_translation(Vec3::new(0.0, 0.0, 0.10359)),
        6 => Se3::from_translation(Vec3::new(0.0, 0.0, 0.115975)),
        _ => Se3::identity(),
    }
}

/// `A_i` at `q_i = 0`: `Rz(θoff) · Tz(d) · Tx(a) · Rx(α)`.
pub fn dh_transform_at_zero(r: &DhRow) -> Se3 {
    Se3::rot_z(r.theta_offset)
        * Se3::from_translation(Vec3::new(0.0, 0.0, r.d))
        * Se3::from_translation(Vec3::new(r.a, 0.0, 0.0))
        * Se3::rot_x(r.alpha)
}

/// The chain of a DH table whose frame 0 sits at `x_base_shoulder` in the base frame.
pub fn chain_from_table(table: &[DhRow; N_JOINTS], x_base_shoulder: &Se3) -> Chain {
    let mut x_parent_joint = [Se3::identity(); N_JOINTS];
    x_parent_joint[0] = *x_base_shoulder * urdf_frame_correction(0);
    for k in 1..N_JOINTS {
        x_parent_joint[k] = urdf_frame_correction(k - 1).inverse()
            * dh_transform_at_zero(&table[k - 1])
            * urdf_frame_correction(k);
    }
    let x_w2_hand =
        urdf_frame_correction(N_JOINTS - 1).inverse() * dh_transform_at_zero(&table[N_JOINTS - 1]);
    Chain { x_parent_joint, x_w2_hand }
}
