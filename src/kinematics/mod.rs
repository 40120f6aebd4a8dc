//! Kinematics on a [`Chain`](crate::model::Chain): forward kinematics ([`fk`]) and the
//! geometric Jacobian ([`jacobian`]), inverse kinematics ([`ik`]).
//!
//! Every kernel here is stateless, works on fixed-size types and never allocates.

pub mod fk;
pub mod ik;
pub mod jacobian;
