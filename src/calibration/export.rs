//! A calibrated geometry written out: as a standard DH table ([`dh_table`]) and as a corrected
//! copy of the URDF the robot was loaded from ([`patched_urdf`]).

use super::Geometry;
use crate::math::{Se3, Vec3, rpy_from_rotation};
use crate::model::dh::DhRow;
use crate::model::{Arm, N_JOINTS, Side};

/// A standard DH description of a calibrated arm: `x_base_hand = x_base_shoulder · A_1 ⋯ A_7`
/// with `A_i = Rz(q_i + θoff_i) · Tz(d_i) · Tx(a_i) · Rx(α_i)` (q the joint readings).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhTable {
    /// DH frame 0 (on the S0 axis) in the base frame.
    pub x_base_shoulder: Se3,
    /// The seven rows.
    pub rows: [DhRow; N_JOINTS],
    /// The hand frame in DH frame 7: the identity up to a rotation about z (a DH row has four
    /// numbers, a frame six).
    pub x_dh7_hand: Se3,
}

/// `Rz(θ) · Tz(d) · Tx(a) · Rx(α)`.
pub fn dh_transform(theta: f64, r: &DhRow) -> Se3 {
    crate::model::dh::dh_transform_at_zero(&DhRow { theta_offset: theta + r.theta_offset, ..*r })
}

impl DhTable {
    /// The hand pose for joint readings `q` \[rad\].
    pub fn hand_pose(&self, q: &[f64; N_JOINTS]) -> Se3 {
        let mut x = self.x_base_shoulder;
        for (k, r) in self.rows.iter().enumerate() {
            x = x * dh_transform(q[k], r);
        }
        x * self.x_dh7_hand
    }
}

fn angle_about(from: &Vec3, to: &Vec3, axis: &Vec3) -> f64 {
    from.cross(to).dot(axis).atan2(from.dot(to))
}

/// The DH table of `g`: each frame's x axis is the common normal of consecutive joint axes, its
/// sign the one closer to the URDF link frame's (so the table reads as the seed paper's).
pub fn dh_table(g: &Geometry) -> DhTable {
    let chain = g.chain();
    let frames = crate::kinematics::fk::joint_frames(&chain, &[0.0; N_JOINTS]);
    let f0 = g.x_base_mount * g.x_parent_joint[0];
    let mut o = f0.translation;
    let mut z: Vec3 = f0.rotation.column(2).into();
    let mut x: Vec3 = f0.rotation.column(0).into();
    let mut rows = [DhRow { theta_offset: 0.0, d: 0.0, a: 0.0, alpha: 0.0 }; N_JOINTS];
    for i in 1..N_JOINTS {
        let j = &frames.x_base_joint[i];
        let zi: Vec3 = j.rotation.column(2).into();
        let oi = j.translation;
        // The URDF link frames of e1 and w1 are the DH frames turned by −π/2 about z.
        let x_ref: Vec3 =
            if i == 3 || i == 5 { j.rotation.column(1).into() } else { j.rotation.column(0).into() };
        let n = z.cross(&zi);
        let w0 = o - oi;
        let (pa, pb, xi) = if n.norm() > 1e-9 {
            let b = z.dot(&zi);
            let (d, e) = (z.dot(&w0), zi.dot(&w0));
            let den = 1.0 - b * b;
            let s = (b * e - d) / den;
            let t = (e - b * d) / den;
            let mut xi = n.normalize();
            if xi.dot(&x_ref) < 0.0 {
                xi = -xi;
            }
            (o + z * s, oi + zi * t, xi)
        } else {
            // Parallel axes: the normal through the previous origin.
            let pb = oi + zi * zi.dot(&(o - oi));
            let v = pb - o;
            let xi = if v.norm() > 1e-9 { v.normalize() } else { (x_ref - zi * zi.dot(&x_ref)).normalize() };
            (o, pb, xi)
        };
        rows[i - 1] = DhRow {
            theta_offset: angle_about(&x, &xi, &z),
            d: (pa - o).dot(&z),
            a: (pb - pa).dot(&xi),
            alpha: angle_about(&z, &zi, &xi),
        };
        o = pb;
        z = zi;
        x = xi;
    }
    let hand = frames.x_base_hand;
    let v = hand.translation - o;
    let d7 = v.dot(&z);
    let radial = v - z * d7;
    let x7: Vec3 = if radial.norm() > 1e-9 {
        radial.normalize()
    } else {
        let hx: Vec3 = hand.rotation.column(0).into();
        let p = hx - z * z.dot(&hx);
        if p.norm() > 1e-9 { p.normalize() } else { x }
    };
    let zh: Vec3 = hand.rotation.column(2).into();
    rows[N_JOINTS - 1] = DhRow {
        theta_offset: angle_about(&x, &x7, &z),
        d: d7,
        a: radial.norm(),
        alpha: angle_about(&z, &zh, &x7),
    };
    let mut table = DhTable { x_base_shoulder: f0, rows, x_dh7_hand: Se3::identity() };
    let x_base_dh7 = table.hand_pose(&[0.0; N_JOINTS]);
    table.x_dh7_hand = x_base_dh7.inverse() * hand;
    table
}

/// Why a URDF cannot be patched.
#[derive(Debug, thiserror::Error)]
pub enum PatchError {
    /// The robot's URDF text does not parse (it did when the robot was loaded).
    #[error("the robot's URDF cannot be read again: {0}")]
    Parse(String),
    /// An element the arm's chain was read from is not found.
    #[error("the URDF has no joint '{0}' with an origin to correct")]
    Missing(String),
}

fn fmt_triple(v: [f64; 3]) -> String {
    format!("{} {} {}", v[0], v[1], v[2])
}

fn origin_of(node: roxmltree::Node) -> Se3 {
    let parse = |s: Option<&str>| -> [f64; 3] {
        let v: Vec<f64> = s.unwrap_or("0 0 0").split_whitespace().filter_map(|t| t.parse().ok()).collect();
        if v.len() == 3 { [v[0], v[1], v[2]] } else { [0.0; 3] }
    };
    match node.children().find(|c| c.has_tag_name("origin")) {
        Some(o) => Se3::from_xyz_rpy(parse(o.attribute("xyz")), parse(o.attribute("rpy"))),
        None => Se3::identity(),
    }
}

/// A copy of `urdf` (the text `arm` was read from) whose joints place `side`'s arm as `g` does:
/// the mount joint, the seven arm joints (offsets folded into their `rpy`) and the hand joint get
/// new `<origin>` elements; everything else is kept byte for byte.
pub fn patched_urdf(urdf: &str, arm: &Arm, g: &Geometry) -> Result<String, PatchError> {
    let doc = roxmltree::Document::parse(urdf).map_err(|e| PatchError::Parse(e.to_string()))?;
    let prefix = match arm.side {
        Side::Left => "left",
        Side::Right => "right",
    };
    let joints: Vec<roxmltree::Node> = doc.descendants().filter(|n| n.has_tag_name("joint")).collect();
    let by_name = |name: &str| joints.iter().copied().find(|j| j.attribute("name") == Some(name));
    let by_child = |link: &str| {
        joints
            .iter()
            .copied()
            .find(|j| j.children().any(|c| c.has_tag_name("child") && c.attribute("link") == Some(link)))
    };
    // (joint element, its new origin)
    let mut edits: Vec<(roxmltree::Node, Se3)> = Vec::new();
    let mount_link = format!("{prefix}_arm_mount");
    let mount_joint = by_child(&mount_link).ok_or_else(|| PatchError::Missing(format!("→ {mount_link}")))?;
    // x_base_mount = x_base_parent · origin: keep x_base_parent, change the origin.
    let x_base_parent = arm.x_base_mount * origin_of(mount_joint).inverse();
    edits.push((mount_joint, x_base_parent.inverse() * g.x_base_mount));
    for k in 0..N_JOINTS {
        let name = &arm.joint_names[k];
        let node = by_name(name).ok_or_else(|| PatchError::Missing(name.clone()))?;
        let nominal = if k == 0 { arm.x_mount_shoulder } else { arm.urdf_chain.x_parent_joint[k] };
        let x_prev_parent = nominal * origin_of(node).inverse();
        let new = g.x_parent_joint[k] * Se3::rot_z(g.joint_offsets[k]);
        edits.push((node, x_prev_parent.inverse() * new));
    }
    let hand_joint =
        by_child(&arm.hand_link).ok_or_else(|| PatchError::Missing(format!("→ {}", arm.hand_link)))?;
    let x_w2_parent = arm.urdf_chain.x_w2_hand * origin_of(hand_joint).inverse();
    edits.push((hand_joint, x_w2_parent.inverse() * g.x_w2_hand));

    // (byte range to replace, replacement), applied from the end.
    let mut spans: Vec<(std::ops::Range<usize>, String)> = Vec::new();
    for (node, x) in edits {
        let tag = format!(
            "<origin rpy=\"{}\" xyz=\"{}\"/>",
            fmt_triple(rpy_from_rotation(&x.rotation)),
            fmt_triple(x.translation.into())
        );
        match node.children().find(|c| c.has_tag_name("origin")) {
            Some(o) => spans.push((o.range(), tag)),
            None => {
                let at = node.first_element_child().map(|c| c.range().start).unwrap_or(node.range().end);
                spans.push((at..at, tag));
            }
        }
    }
    spans.sort_by_key(|(r, _)| std::cmp::Reverse(r.start));
    let mut out = urdf.to_string();
    for (r, s) in spans {
        out.replace_range(r, &s);
    }
    Ok(out)
}
