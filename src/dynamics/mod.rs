//! Dynamics of one arm: the exact rigid-body model (Featherstone 2008) and the seed paper's
//! point-mass Euler–Lagrange model.
//!
//! | file | algorithm | Featherstone (2008) |
//! |---|---|---|
//! | [`spatial`] | spatial motion/force vectors, rigid and articulated inertias | ch. 2 |
//! | [`model`] | [`DynamicsModel`]: placements, inertias, gravity, payload | §4.1, §2.13 |
//! | [`rnea`](mod@rnea) | inverse dynamics, `C q̇ + g`, `C q̇` (recursive Newton–Euler) | §5.3, Table 5.1 |
//! | [`gravity`] | gravity torques `g(q)` | §5.3 at `q̇ = q̈ = 0` |
//! | [`crba`] | mass matrix `M(q)` (composite rigid body) | §6.2, Table 6.2 |
//! | [`aba`](mod@aba) | forward dynamics (articulated body) | §7.3, Table 7.1 |
//! | [`coriolis`] | Christoffel Coriolis matrix `C(q, q̇)`, `Ṁ = C + Cᵀ` | ch. 2 + Echeandia & Wensing 2021 |
//! | [`energy`] | kinetic and potential energy | §2.13 |
//! | [`evaluate`] | one question of either model: inverse, forward or terms; the effort check | |
//! | [`point_mass`] | massless links with point masses, Euler–Lagrange | (Spong et al. 2006, ch. 7) |
//!
//! Model and data are apart, as in Pinocchio: every algorithm reads an immutable
//! [`DynamicsModel`] and joint vectors and returns its result by value; nothing allocates.
//! The equations of motion are `M(q) q̈ + C(q, q̇) q̇ + g(q) = τ`; torques in N·m, angles in rad.

pub mod aba;
pub mod coriolis;
pub mod crba;
pub mod energy;
pub mod evaluate;
pub mod gravity;
pub mod model;
pub mod point_mass;
pub mod rnea;
pub mod spatial;

pub use aba::aba;
pub use coriolis::coriolis_matrix;
pub use crba::{JointMatrix, mass_matrix};
pub use energy::{kinetic_energy, potential_energy};
pub use gravity::gravity_torques;
pub use model::{DEFAULT_GRAVITY, DynamicsModel, Payload, PayloadError};
pub use point_mass::{MassPlacement, PointMassModel};
pub use rnea::{coriolis_torques, nonlinear_effects, rnea};
