//! Kinematics on a [`Chain`](crate::model::Chain): forward kinematics ([`fk`]), the
//! geometric Jacobian ([`jacobian`]), and the reachable workspace by sampling ([`workspace`]).
//!
//! Every kernel here is stateless, works on fixed-size types and never allocates.

pub mod fk;
pub mod jacobian;
pub mod workspace;
