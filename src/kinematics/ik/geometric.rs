//! Geometric inverse kinematics (placeholder).
