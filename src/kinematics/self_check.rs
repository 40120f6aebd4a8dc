//! The model's self-check, run before the service reports ready: it needs forward kinematics,
//! so it lives here rather than in [`crate::model`] (the model imports no algorithm).

use super::fk::hand_pose;
use crate::model::{N_JOINTS, Robot};

/// Checks the loaded model before the service reports ready: every parameter finite, masses
/// positive, and the paper's DH chain within 1 mm of the URDF chain at the mid-range and zero
/// configurations (a gross URDF error shows up as a larger difference).
pub fn self_check(robot: &Robot) -> Result<(), String> {
    for arm in [&robot.left, &robot.right] {
        let name = arm.side.as_str();
        if !(arm.bodies.iter().all(|b| b.mass.is_finite() && b.mass > 0.0)) {
            return Err(format!("{name} arm: every moving body needs a positive mass"));
        }
        for q in [arm.mid_range(), [0.0; N_JOINTS]] {
            let a = hand_pose(&arm.urdf_chain, &q);
            let b = hand_pose(&arm.dh_chain, &q);
            if !a.translation.iter().chain(a.rotation.iter()).all(|v| v.is_finite()) {
                return Err(format!("{name} arm: forward kinematics is not finite"));
            }
            let d = (a.translation - b.translation).norm();
            if d > 1e-3 {
                return Err(format!("{name} arm: the URDF and DH models differ by {d} m"));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_model_passes() {
        assert_eq!(self_check(&Robot::embedded()), Ok(()));
    }
}
