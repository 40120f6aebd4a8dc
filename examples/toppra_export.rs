//! Exports a time-optimal problem and our answers as JSON for an independent solver
//! (`scripts/toppra_compare.py` runs toppra on it).
//!
//! Two cases on the left arm's 10-waypoint path of the benchmark (max_deviation 0.1 rad): the
//! velocity and acceleration limits (timed by the phase-plane method), and the same with the
//! URDF effort limits and a 0.5 kg payload (timed by reachability analysis). The JSON holds the
//! blended path's exact segments, the limits, our durations, the rigid-body model (joint
//! placements, inertias, gravity) and a few of our inverse-dynamics values to check an
//! independent implementation against.
//!
//!     cargo run --release --example toppra_export > target/toppra_case.json

use baxter_kinematics::dynamics::{DynamicsModel, Payload, rnea};
use baxter_kinematics::math::Vec3;
use baxter_kinematics::model::{N_JOINTS, Robot};
use baxter_kinematics::trajectory::kunz_stilman_path::{BlendedPath, Shape};
use baxter_kinematics::trajectory::time_optimal::{
    Effort, Limits, RigidBodyPath, Settings, time_optimal, time_optimal_reachability,
};
use serde_json::{Value, json};

/// The benchmark's 10 waypoints (benches/trajectory.rs), S1 low enough that the URDF's static S1
/// torque stays under its limit.
const WAYPOINTS: [[f64; N_JOINTS]; 10] = [
    [0.0, 0.05, 0.0, 0.75, 0.0, 1.26, 0.0],
    [0.4, 0.3, 0.3, 1.0, -0.5, 1.0, 0.8],
    [0.8, 0.0, 0.5, 1.6, -0.2, 0.4, 1.5],
    [0.5, -0.3, 0.0, 2.0, 0.6, 0.2, 0.5],
    [0.0, 0.2, -0.5, 1.4, 1.0, 0.9, -0.4],
    [-0.5, 0.4, -0.8, 0.8, 0.4, 1.4, -1.2],
    [-0.8, -0.1, -0.3, 1.2, -0.6, 1.0, -0.2],
    [-0.3, -0.4, 0.4, 1.8, -1.0, 0.6, 0.7],
    [0.2, 0.1, 0.6, 1.1, -0.3, 1.2, 1.6],
    [0.6, 0.3, 0.2, 0.6, 0.2, 1.5, 0.3],
];
const MAX_DEVIATION: f64 = 0.1;

fn path_json(path: &BlendedPath<N_JOINTS>) -> Value {
    let pieces: Vec<Value> = path
        .pieces
        .iter()
        .map(|p| {
            let segments: Vec<Value> = p
                .segments
                .iter()
                .map(|s| match &s.shape {
                    Shape::Linear { start, end, .. } => {
                        json!({"kind": "linear", "s0": s.start, "length": s.length, "start": start, "end": end})
                    }
                    Shape::Circular { center, x, y, radius } => json!({
                        "kind": "circular", "s0": s.start, "length": s.length,
                        "center": center, "x": x, "y": y, "radius": radius
                    }),
                })
                .collect();
            json!({"length": p.length, "segments": segments})
        })
        .collect();
    json!(pieces)
}

fn main() {
    let arm = Robot::embedded().left;
    let limits = Limits { velocity: arm.limits.map(|l| l.velocity), acceleration: [4.0; N_JOINTS] };
    let settings = Settings::default();
    let free = time_optimal(&WAYPOINTS, MAX_DEVIATION, &limits, &settings).expect("timing");
    let payload = Payload { mass: 0.5, com_in_hand: Vec3::new(0.0, 0.0, 0.05), inertia_about_com: None };
    let model = DynamicsModel::new(&arm).with_payload(&payload).expect("payload");
    let dynamics = RigidBodyPath::new(model);
    let effort_limits = arm.limits.map(|l| l.effort);
    let effort = Effort { dynamics: &dynamics, limits: effort_limits };
    let fast = Limits { velocity: limits.velocity, acceleration: [20.0; N_JOINTS] };
    let loaded = time_optimal_reachability(&WAYPOINTS, MAX_DEVIATION, &fast, Some(&effort), &settings)
        .expect("timing");

    let bodies: Vec<Value> = model
        .bodies
        .iter()
        .map(|b| {
            let i = b.inertia_about_com;
            json!({
                "mass": b.mass,
                "com": [b.com_in_joint.x, b.com_in_joint.y, b.com_in_joint.z],
                "inertia": [[i[(0, 0)], i[(0, 1)], i[(0, 2)]], [i[(1, 0)], i[(1, 1)], i[(1, 2)]], [i[(2, 0)], i[(2, 1)], i[(2, 2)]]],
            })
        })
        .collect();
    let placements: Vec<Value> = model
        .x_parent_joint
        .iter()
        .map(|x| {
            let r = x.rotation;
            json!({
                "rotation": [[r[(0, 0)], r[(0, 1)], r[(0, 2)]], [r[(1, 0)], r[(1, 1)], r[(1, 2)]], [r[(2, 0)], r[(2, 1)], r[(2, 2)]]],
                "translation": [x.translation.x, x.translation.y, x.translation.z],
            })
        })
        .collect();
    let checks: Vec<Value> = (0..5)
        .map(|i| {
            let f = i as f64 * 0.37;
            let q: [f64; N_JOINTS] = std::array::from_fn(|k| WAYPOINTS[i][k]);
            let v: [f64; N_JOINTS] = std::array::from_fn(|k| (f + k as f64).sin());
            let a: [f64; N_JOINTS] = std::array::from_fn(|k| (2.0 * f - k as f64).cos() * 3.0);
            json!({"q": q, "v": v, "a": a, "tau": rnea(&model, &q, &v, &a)})
        })
        .collect();
    let out = json!({
        "waypoints": WAYPOINTS,
        "max_deviation": MAX_DEVIATION,
        "cases": [
            {"name": "velocity_acceleration", "method": "phase_plane", "velocity": limits.velocity,
             "acceleration": limits.acceleration, "effort": null, "duration": free.duration(),
             "pieces": path_json(&free.path)},
            {"name": "effort_payload_0.5kg", "method": "reachability", "velocity": fast.velocity,
             "acceleration": fast.acceleration, "effort": effort_limits, "duration": loaded.duration(),
             "pieces": path_json(&loaded.path)},
        ],
        "model": {"placements": placements, "bodies": bodies, "gravity": [model.gravity.x, model.gravity.y, model.gravity.z]},
        "rnea_checks": checks,
    });
    println!("{}", serde_json::to_string_pretty(&out).expect("json"));
}
