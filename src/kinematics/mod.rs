//! Kinematics on a [`Chain`](crate::model::Chain): forward kinematics ([`fk`]), the
//! geometric Jacobian ([`jacobian`]), its singular value analysis ([`analysis`]) and velocity
//! kinematics ([`velocity`]), inverse kinematics ([`ik`]), both arms at once ([`dual`]: FK of
//! the pair, two-hand and relative-pose IK, the both-arm Cartesian carry); [`workspace`]
//! samples the reachable workspace; [`self_check`] checks a loaded model. The joint-angle
//! sine/cosine kernel under them is [`crate::math::sincos`].
//!
//! Every kernel here is stateless, works on fixed-size types and never allocates.

pub mod analysis;
pub mod dual;
pub mod fk;
pub mod ik;
pub mod jacobian;
pub mod self_check;
pub mod velocity;
pub mod workspace;
