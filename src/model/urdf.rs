//! Reading a Baxter URDF into a [`Robot`].
//!
//! For each arm the chain `<root> → … → <arm>_arm_mount → s0 → s1 → e0 → e1 → w0 → w1 → w2 →
//! hand` is followed; fixed joints between the revolute ones are folded into the next joint's
//! placement. Every link rigidly attached (through fixed joints only) to a joint's child link is
//! merged into that joint's body; links hanging on any other moving joint (the gripper fingers'
//! prismatic joints) are left out. A URDF that lacks a part of this structure is refused with a
//! message naming the part.

use std::collections::HashMap;

use super::{Arm, BodyInertia, Chain, JOINT_NAMES, JointLimit, N_JOINTS, Robot, Side, dh};
use crate::math::{Mat3, Se3, Vec3};

/// Why a URDF cannot be used as a Baxter model.
#[derive(Debug, thiserror::Error)]
pub enum UrdfError {
    /// The text is not a well-formed URDF.
    #[error("the URDF cannot be parsed: {0}")]
    Parse(String),
    /// The file cannot be read.
    #[error("cannot read the URDF file {path}: {message}")]
    Io {
        /// The path given.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// The URDF is well formed but is not a usable Baxter description.
    #[error("not a usable Baxter URDF: {0}")]
    Invalid(String),
}

/// Reads and checks a Baxter URDF file.
pub fn robot_from_urdf_file(path: &std::path::Path) -> Result<Robot, UrdfError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| UrdfError::Io { path: path.display().to_string(), message: e.to_string() })?;
    let source = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    robot_from_urdf_str(&text, &source)
}

/// Builds the model of both arms from URDF text. `source` is recorded in [`Robot::source`].
pub fn robot_from_urdf_str(text: &str, source: &str) -> Result<Robot, UrdfError> {
    let parsed = urdf_rs::read_from_string(text).map_err(|e| UrdfError::Parse(e.to_string()))?;
    let tree = Tree::new(&parsed)?;
    let left = tree.arm(Side::Left)?;
    let right = tree.arm(Side::Right)?;
    Ok(Robot { name: parsed.name.clone(), source: source.to_string(), urdf_text: text.into(), left, right })
}

fn invalid(msg: impl Into<String>) -> UrdfError {
    UrdfError::Invalid(msg.into())
}

fn pose(p: &urdf_rs::Pose) -> Se3 {
    Se3::from_xyz_rpy(p.xyz.0, p.rpy.0)
}

fn finite_pose(p: &urdf_rs::Pose) -> bool {
    p.xyz.0.iter().chain(p.rpy.0.iter()).all(|v| v.is_finite())
}

struct Tree<'a> {
    links: HashMap<&'a str, &'a urdf_rs::Link>,
    /// The joint whose child is the link.
    parent_joint: HashMap<&'a str, &'a urdf_rs::Joint>,
    /// The joints whose parent is the link.
    child_joints: HashMap<&'a str, Vec<&'a urdf_rs::Joint>>,
    joints: HashMap<&'a str, &'a urdf_rs::Joint>,
}

impl<'a> Tree<'a> {
    fn new(robot: &'a urdf_rs::Robot) -> Result<Self, UrdfError> {
        let mut links = HashMap::new();
        for l in &robot.links {
            if links.insert(l.name.as_str(), l).is_some() {
                return Err(invalid(format!("link '{}' is defined twice", l.name)));
            }
        }
        let mut parent_joint = HashMap::new();
        let mut child_joints: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
        let mut joints = HashMap::new();
        for j in &robot.joints {
            if joints.insert(j.name.as_str(), j).is_some() {
                return Err(invalid(format!("joint '{}' is defined twice", j.name)));
            }
            for end in [&j.parent.link, &j.child.link] {
                if !links.contains_key(end.as_str()) {
                    return Err(invalid(format!(
                        "joint '{}' names link '{}', which is not defined",
                        j.name, end
                    )));
                }
            }
            if parent_joint.insert(j.child.link.as_str(), j).is_some() {
                return Err(invalid(format!("link '{}' has two parent joints", j.child.link)));
            }
            child_joints.entry(j.parent.link.as_str()).or_default().push(j);
        }
        Ok(Self { links, parent_joint, child_joints, joints })
    }

    /// The pose of `link` in the tree's root frame, through fixed joints only.
    fn x_root_link(&self, link: &str) -> Result<Se3, UrdfError> {
        let mut x = Se3::identity();
        let mut current = link;
        let mut steps = 0;
        while let Some(j) = self.parent_joint.get(current) {
            if !matches!(j.joint_type, urdf_rs::JointType::Fixed) {
                return Err(invalid(format!(
                    "the path from the base to '{link}' passes through the moving joint '{}'",
                    j.name
                )));
            }
            x = pose(&j.origin) * x;
            current = j.parent.link.as_str();
            steps += 1;
            if steps > self.links.len() {
                return Err(invalid("the joints form a loop"));
            }
        }
        if current != "base" && current != "torso" {
            return Err(invalid(format!("the root link is '{current}', expected 'base' (or 'torso')")));
        }
        Ok(x)
    }

    /// Every link reachable from `link` through fixed joints, with its pose in `link`'s frame.
    fn rigid_subtree(&self, link: &'a str) -> Vec<(&'a str, Se3)> {
        let mut out = vec![(link, Se3::identity())];
        let mut i = 0;
        while i < out.len() {
            let (name, x) = out[i];
            if let Some(children) = self.child_joints.get(name) {
                for j in children {
                    if matches!(j.joint_type, urdf_rs::JointType::Fixed) {
                        out.push((j.child.link.as_str(), x * pose(&j.origin)));
                    }
                }
            }
            i += 1;
        }
        out
    }

    fn arm(&self, side: Side) -> Result<Arm, UrdfError> {
        let prefix = side.as_str();
        let mount_name = format!("{prefix}_arm_mount");
        if !self.links.contains_key(mount_name.as_str()) {
            return Err(invalid(format!("link '{mount_name}' is missing")));
        }
        let x_base_mount = self.x_root_link(&mount_name)?;

        let mut joint_names: [String; N_JOINTS] = Default::default();
        let mut x_parent_joint = [Se3::identity(); N_JOINTS];
        let mut limits = [JointLimit { lower: 0.0, upper: 0.0, velocity: 0.0, effort: 0.0 }; N_JOINTS];
        let mut bodies = [BodyInertia::zero(); N_JOINTS];
        // The link the previous joint moves (the arm mount for s0).
        let mut previous_child: &str = mount_name.as_str();
        for (k, short) in JOINT_NAMES.iter().enumerate() {
            let name = format!("{prefix}_{short}");
            let j = self
                .joints
                .get(name.as_str())
                .ok_or_else(|| invalid(format!("joint '{name}' is missing")))?;
            if !matches!(j.joint_type, urdf_rs::JointType::Revolute) {
                return Err(invalid(format!("joint '{name}' must be revolute")));
            }
            let axis = Vec3::from(j.axis.xyz.0);
            if !axis.iter().all(|v| v.is_finite()) || (axis - Vec3::z()).norm() > 1e-9 {
                return Err(invalid(format!(
                    "joint '{name}' turns about {:?}; every Baxter arm joint turns about its own +z (0 0 1)",
                    j.axis.xyz.0
                )));
            }
            if !finite_pose(&j.origin) {
                return Err(invalid(format!("joint '{name}' has a non-finite origin")));
            }
            // The joint must hang off the previous moving link, possibly through fixed joints.
            let x_prev_parent = self
                .rigid_subtree(previous_child)
                .into_iter()
                .find(|(l, _)| *l == j.parent.link)
                .map(|(_, x)| x)
                .ok_or_else(|| {
                    invalid(format!(
                        "joint '{name}' hangs off link '{}', which is not rigidly attached to '{previous_child}'",
                        j.parent.link
                    ))
                })?;
            x_parent_joint[k] = x_prev_parent * pose(&j.origin);
            let l = &j.limit;
            let lim = JointLimit { lower: l.lower, upper: l.upper, velocity: l.velocity, effort: l.effort };
            if !(lim.lower.is_finite() && lim.upper.is_finite() && lim.lower < lim.upper) {
                return Err(invalid(format!(
                    "joint '{name}' needs position limits with lower < upper (found {} .. {})",
                    lim.lower, lim.upper
                )));
            }
            if !(lim.velocity.is_finite() && lim.velocity > 0.0 && lim.effort.is_finite() && lim.effort > 0.0)
            {
                return Err(invalid(format!("joint '{name}' needs positive velocity and effort limits")));
            }
            limits[k] = lim;
            joint_names[k] = name;
            previous_child = j.child.link.as_str();

            // The moving body: the child link and everything rigidly attached to it.
            let mut body = BodyInertia::zero();
            for (link_name, x_joint_link) in self.rigid_subtree(previous_child) {
                let link = self.links[link_name];
                let inertial = &link.inertial;
                let m = inertial.mass.value;
                if !(m.is_finite() && m >= 0.0) {
                    return Err(invalid(format!("link '{link_name}' has a negative or non-finite mass")));
                }
                if m == 0.0 {
                    continue;
                }
                let i = &inertial.inertia;
                let inertia = Mat3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz);
                if !inertia.iter().all(|v| v.is_finite()) || !finite_pose(&inertial.origin) {
                    return Err(invalid(format!("link '{link_name}' has a non-finite inertia")));
                }
                let x_joint_inertial = x_joint_link * pose(&inertial.origin);
                let part = BodyInertia { mass: m, com_in_joint: Vec3::zeros(), inertia_about_com: inertia }
                    .transformed(&x_joint_inertial);
                body = body.merged(&part);
            }
            bodies[k] = body;
        }

        // The hand frame, rigidly attached to the W2 link.
        let candidates = [format!("{prefix}_hand"), format!("{prefix}_hand_link")];
        let subtree = self.rigid_subtree(previous_child);
        let (hand_link, x_w2_hand) = candidates
            .iter()
            .find_map(|c| subtree.iter().find(|(l, _)| *l == c.as_str()).map(|(l, x)| (l.to_string(), *x)))
            .ok_or_else(|| {
                invalid(format!(
                    "no hand link ('{}' or '{}') is rigidly attached to the W2 link '{previous_child}'",
                    candidates[0], candidates[1]
                ))
            })?;

        let x_mount_shoulder = x_parent_joint[0];
        x_parent_joint[0] = x_base_mount * x_mount_shoulder;
        let urdf_chain = Chain { x_parent_joint, x_w2_hand };
        let dh_chain = dh::chain_from_table(&dh::PAPER_TABLE, &(x_base_mount * x_mount_shoulder));
        Ok(Arm {
            side,
            joint_names,
            hand_link,
            x_base_mount,
            x_mount_shoulder,
            urdf_chain,
            dh_chain,
            limits,
            bodies,
        })
    }
}
