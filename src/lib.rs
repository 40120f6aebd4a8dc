//! # baxter-kinematics
//!
//! Kinematics and dynamics of the Rethink Robotics Baxter robot's two 7-DOF arms, served over
//! HTTP/JSON.
//!
//! ## Module map
//!
//! | module | what lives there |
//! |---|---|
//! | [`math`] | [`math::Se3`] rigid transforms, rotation conversions |
//! | [`model`] | the robot: arms, joints, limits, inertias, the embedded URDF, DH tables |
//! | [`kinematics`] | forward kinematics and the kernels built on it |
//! | [`plot`] | pictures (SVG, PNG): the reachable-workspace figure, joint time series |
//! | [`calibration`] | kinematic calibration: identification Jacobian, Gauss–Newton, identifiability, DH and URDF export, the next poses to measure |
//! | [`collision`] | the robot's collision shapes (URDF + SRDF), obstacles, collision and distance queries |
//! | [`dynamics`] | rigid-body (Featherstone) and point-mass (Euler–Lagrange) dynamics |
//! | [`trajectory`] | time-scaled joint trajectories through waypoints, and their plots |
//! | [`simulate`] | forward-dynamics simulation (RK4) under joint-torque controllers |
//! | [`viewer`] | the browser viewer's page and its embedded assets (three.js, the robot's meshes) |
//! | [`sdk`] | the Baxter SDK's `SolvePositionIK` service shape: checks, seeds, answers |
//! | [`api`] | the HTTP layer: router, request and response types, validation, errors, OpenAPI |
//!
//! The math core ([`math`], [`model`], [`kinematics`], [`dynamics`]) never sees JSON or HTTP: the
//! [`api`] layer parses requests into validated values first.
//!
//! ## Notation
//!
//! Frames appear in names, in Drake's monogram style written in snake case:
//!
//! | name | meaning |
//! |---|---|
//! | `x_a_b` | pose ([`math::Se3`]) of frame `b` in frame `a`; `x_a_c = x_a_b * x_b_c` |
//! | `p_a_b` | position of `b`'s origin in frame `a` \[m\] |
//! | `r_a_b` | rotation of `b`'s axes in `a` |
//! | `base` | the robot base frame (URDF `base`, identical to `torso`) |
//! | `mount` | the arm's `<arm>_arm_mount` link |
//! | `shoulder` | DH frame 0: the S0 joint frame at S0 = 0 |
//! | `joint[k]` | joint `k`'s frame after its rotation (the URDF child link of joint `k`) |
//! | `hand` | `<arm>_hand` (0.11355 m along W2's z axis) |
//! | `tool` | a tool centre point given relative to the hand |
//!
//! Units are SI throughout (m, rad, s, kg, N·m); the API converts degrees at its edge.

pub mod api;
pub mod calibration;
pub mod collision;
pub mod dynamics;
pub mod kinematics;
pub mod math;
pub mod model;
pub mod planning;
pub mod plot;
pub mod sdk;
pub mod simulate;
pub mod trajectory;
pub mod viewer;
