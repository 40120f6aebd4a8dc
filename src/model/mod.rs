//! The robot model: Baxter's two 7-joint arms, their limits and link inertias, and the two
//! kinematic descriptions of each arm (the exact URDF chain and the seed paper's DH table).
//!
//! A model is immutable once built and shared by every request ([`Robot`] is `Send + Sync`).
//!
//! - [`urdf`] reads a Baxter URDF into a [`Robot`]; [`Robot::embedded`] uses the copy compiled
//!   into the binary (`baxter.urdf`, Rethink Robotics, BSD licence).
//! - [`dh`] holds the Denavit–Hartenberg tables and turns one into a [`Chain`].

pub mod dh;
pub mod urdf;

use crate::math::{Mat3, Se3, Vec3};

/// Number of joints in one arm.
pub const N_JOINTS: usize = 7;

/// Short joint names in chain order (S0 shoulder twist … W2 wrist twist).
pub const JOINT_NAMES: [&str; N_JOINTS] = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];

/// A joint vector in chain order \[rad\] (or rad/s, rad/s², N·m, by context).
pub type JointVector = [f64; N_JOINTS];

/// Which arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// The robot's left arm (`left_*` joints).
    Left,
    /// The robot's right arm (`right_*` joints).
    Right,
}

impl Side {
    /// `"left"` or `"right"`, the prefix of the arm's URDF names.
    pub fn as_str(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
}

/// Which kinematic description of the arm to compute with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum KinematicModel {
    /// The robot's exact geometry, from its URDF.
    #[default]
    Urdf,
    /// The seed paper's sign-corrected Denavit–Hartenberg table with the paper's lengths.
    Dh,
}

/// The frames a pose can be expressed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Frame {
    /// The robot base frame (`base`, identical to `torso`), as in ROS tf and the Baxter SDK.
    #[default]
    Base,
    /// The arm's `<arm>_arm_mount` link.
    ArmMount,
    /// DH frame 0: the S0 joint frame at S0 = 0 (the seed paper's base frame).
    Shoulder,
}

/// Limits of one joint, from the URDF `<limit>`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimit {
    /// Lowest position \[rad\].
    pub lower: f64,
    /// Highest position \[rad\].
    pub upper: f64,
    /// Largest speed \[rad/s\].
    pub velocity: f64,
    /// Largest torque \[N·m\].
    pub effort: f64,
}

impl JointLimit {
    /// Middle of the position range \[rad\].
    pub fn mid(&self) -> f64 {
        0.5 * (self.lower + self.upper)
    }
}

/// Mass properties of one moving body (a joint's child link with every link rigidly attached
/// to it merged in), expressed in that joint's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyInertia {
    /// Mass \[kg\].
    pub mass: f64,
    /// Centre of mass in the joint frame \[m\].
    pub com_in_joint: Vec3,
    /// Rotational inertia about the centre of mass, axes of the joint frame \[kg·m²\].
    pub inertia_about_com: Mat3,
}

impl BodyInertia {
    /// A body with no mass.
    pub fn zero() -> Self {
        Self { mass: 0.0, com_in_joint: Vec3::zeros(), inertia_about_com: Mat3::zeros() }
    }

    /// Merges `other` (already expressed in this body's frame) into `self`: masses add, the
    /// centre of mass is the weighted mean, and inertias move to it by the parallel-axis rule.
    pub fn merged(&self, other: &BodyInertia) -> BodyInertia {
        let mass = self.mass + other.mass;
        if mass <= 0.0 {
            return BodyInertia::zero();
        }
        let com = (self.com_in_joint * self.mass + other.com_in_joint * other.mass) / mass;
        let shift = |b: &BodyInertia| {
            let d = b.com_in_joint - com;
            b.inertia_about_com + (Mat3::identity() * d.dot(&d) - d * d.transpose()) * b.mass
        };
        BodyInertia { mass, com_in_joint: com, inertia_about_com: shift(self) + shift(other) }
    }

    /// This body's mass properties seen from another frame: `x_new_old` is the pose of the frame
    /// they are expressed in now, in the new frame.
    pub fn transformed(&self, x_new_old: &Se3) -> BodyInertia {
        let r = x_new_old.rotation;
        BodyInertia {
            mass: self.mass,
            com_in_joint: x_new_old.transform_point(&self.com_in_joint),
            inertia_about_com: r * self.inertia_about_com * r.transpose(),
        }
    }
}

/// A serial chain of seven revolute joints, each turning about its own +z axis.
///
/// Joint frame `k` at angle `q_k` is `x_base_joint[k] = x_base_joint[k-1] · x_parent_joint[k] ·
/// Rz(q_k)` (with `x_base_joint[-1]` the base frame itself), and the hand is
/// `x_base_hand = x_base_joint[6] · x_w2_hand`. Both the URDF geometry and a DH table take this
/// form, so the kernels are written once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Chain {
    /// Joint frame `k` at `q_k = 0` in joint frame `k-1` (`k = 0`: in the base frame).
    pub x_parent_joint: [Se3; N_JOINTS],
    /// The hand frame in the W2 joint frame.
    pub x_w2_hand: Se3,
}

/// One arm: its geometry, limits and inertias.
#[derive(Clone, Debug)]
pub struct Arm {
    /// Which arm this is.
    pub side: Side,
    /// Full ROS joint names (`left_s0` …).
    pub joint_names: [String; N_JOINTS],
    /// Name of the hand link in the loaded URDF (`left_hand` or `left_hand_link`).
    pub hand_link: String,
    /// The `<arm>_arm_mount` frame in the base frame.
    pub x_base_mount: Se3,
    /// The shoulder frame (S0 joint at S0 = 0, DH frame 0) in the arm-mount frame.
    pub x_mount_shoulder: Se3,
    /// The exact chain from the URDF.
    pub urdf_chain: Chain,
    /// The chain of the seed paper's DH table (its own lengths), from the shoulder frame.
    pub dh_chain: Chain,
    /// Joint limits in chain order.
    pub limits: [JointLimit; N_JOINTS],
    /// Moving bodies in chain order, each in its joint frame.
    pub bodies: [BodyInertia; N_JOINTS],
}

impl Arm {
    /// The shoulder frame in the base frame.
    pub fn x_base_shoulder(&self) -> Se3 {
        self.x_base_mount * self.x_mount_shoulder
    }

    /// The pose of `frame` in the base frame.
    pub fn x_base_frame(&self, frame: Frame) -> Se3 {
        match frame {
            Frame::Base => Se3::identity(),
            Frame::ArmMount => self.x_base_mount,
            Frame::Shoulder => self.x_base_shoulder(),
        }
    }

    /// The chain of a kinematic model.
    pub fn chain(&self, model: KinematicModel) -> &Chain {
        match model {
            KinematicModel::Urdf => &self.urdf_chain,
            KinematicModel::Dh => &self.dh_chain,
        }
    }

    /// The middle of every joint range \[rad\].
    pub fn mid_range(&self) -> JointVector {
        std::array::from_fn(|k| self.limits[k].mid())
    }

    /// Total moving mass \[kg\].
    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass).sum()
    }
}

/// The whole robot: both arms.
#[derive(Clone, Debug)]
pub struct Robot {
    /// The `<robot name>` of the URDF.
    pub name: String,
    /// Where the model came from: `"embedded"` or the file name given with `--urdf`.
    pub source: String,
    /// The URDF text the model was read from (calibration writes a corrected copy of it).
    pub urdf_text: std::sync::Arc<str>,
    /// The left arm.
    pub left: Arm,
    /// The right arm.
    pub right: Arm,
}

/// The URDF compiled into the binary (Rethink Robotics' `baxter_description`, BSD licence).
pub const EMBEDDED_URDF: &str = include_str!("baxter.urdf");

impl Robot {
    /// The model of the embedded Baxter URDF.
    pub fn embedded() -> Robot {
        urdf::robot_from_urdf_str(EMBEDDED_URDF, "embedded").expect("the embedded Baxter URDF is valid")
    }

    /// One arm.
    pub fn arm(&self, side: Side) -> &Arm {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }
}
