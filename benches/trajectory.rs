//! Criterion benchmarks of trajectories and simulation on the left arm: planning and sampling a
//! trajectory (the work of one /trajectory request), simulating 1 s at dt = 1 ms (one
//! /simulate request), time-optimal timing of a 10-waypoint path (velocity and acceleration;
//! with effort limits; smoothed for a jerk limit and sampled) and a 0.5 m Cartesian line at 1 mm
//! resolution.
//!
//! When `target/toppra-venv` and `target/toppra_case.json` exist (see
//! `scripts/toppra_compare.py`), toppra is timed on the same path in the same run, after the
//! criterion groups, as the anchor.
//!
//!     cargo bench --bench trajectory

use std::hint::black_box;

use baxter_kinematics::dynamics::DynamicsModel;
use baxter_kinematics::kinematics::fk::hand_pose;
use baxter_kinematics::math::{Se3, Vec3};
use baxter_kinematics::model::{JointVector, N_JOINTS, Robot};
use baxter_kinematics::simulate::{self, Control, SimSettings, control::Gains};
use baxter_kinematics::trajectory::cartesian::{CartesianSpec, plan_cartesian};
use baxter_kinematics::trajectory::smoothing::{Smoothed, window_for};
use baxter_kinematics::trajectory::time_optimal::{
    Effort, Limits, RigidBodyPath, Settings, time_optimal, time_optimal_reachability,
};
use baxter_kinematics::trajectory::{self, Profile, TimingLimits};
use criterion::{Criterion, criterion_group, criterion_main};

/// The 10 waypoints of `examples/toppra_export.rs` (the toppra comparison's path).
const TEN: [JointVector; 10] = [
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

const WAYPOINTS: [JointVector; 3] = [
    [0.0, 0.3, 0.0, 1.5, 0.0, 0.5, 0.0],
    [0.5, 0.6, 0.4, 1.2, -0.6, 0.9, 1.0],
    [-0.2, 0.2, -0.3, 1.8, 0.5, 0.2, -0.5],
];

fn bench(c: &mut Criterion) {
    let robot = Robot::embedded();
    let arm = &robot.left;
    let model = DynamicsModel::new(arm);
    let limits = TimingLimits { velocity: arm.limits.map(|l| l.velocity), acceleration: [4.0; N_JOINTS] };
    let mut g = c.benchmark_group("trajectory");
    g.bench_function("plan_3_waypoints_quintic", |b| {
        b.iter(|| trajectory::plan(black_box(&WAYPOINTS), Profile::Quintic, None, &limits))
    });
    let tr = trajectory::plan(&WAYPOINTS, Profile::Quintic, None, &limits).unwrap();
    g.bench_function("sample_1000", |b| {
        b.iter(|| {
            let d = tr.duration();
            (0..1000).map(|i| tr.sample(black_box(d * i as f64 / 999.0)).q[0]).sum::<f64>()
        })
    });
    let settings = SimSettings {
        dt: 1e-3,
        steps: 1000,
        record_every: 10,
        stops: Some(arm.limits),
        torque_limits: Some(arm.limits.map(|l| l.effort)),
    };
    g.bench_function("simulate_1s_dt1ms_gravity_compensation", |b| {
        b.iter(|| {
            simulate::simulate(&model, &Control::GravityCompensation, &WAYPOINTS[0], &[0.0; 7], &settings)
        })
    });
    let gains = Gains {
        kp: [675.0, 675.0, 225.0, 180.0, 6.75, 11.25, 0.225],
        kd: [90.0, 90.0, 30.0, 24.0, 0.9, 1.5, 0.03],
    };
    g.bench_function("simulate_1s_dt1ms_pd", |b| {
        b.iter(|| {
            simulate::simulate(
                &model,
                &Control::Pd { reference: &tr, gains },
                &WAYPOINTS[0],
                &[0.0; 7],
                &settings,
            )
        })
    });
    g.finish();

    let mut g = c.benchmark_group("motion");
    let lim = Limits { velocity: arm.limits.map(|l| l.velocity), acceleration: [4.0; N_JOINTS] };
    let settings = Settings::default();
    g.bench_function("time_optimal_10_waypoints_phase_plane", |b| {
        b.iter(|| time_optimal(black_box(&TEN), 0.1, &lim, &settings).unwrap().duration())
    });
    g.bench_function("time_optimal_10_waypoints_reachability", |b| {
        b.iter(|| time_optimal_reachability(black_box(&TEN), 0.1, &lim, None, &settings).unwrap().duration())
    });
    // The same, smoothed for a jerk limit of 100 rad/s³ (window 0.08 s), sampled at 1 ms as
    // the API does.
    g.bench_function("time_optimal_10_waypoints_jerk_limited_sampled_1ms", |b| {
        b.iter(|| {
            let tr = time_optimal(black_box(&TEN), 0.1, &lim, &settings).unwrap();
            let tau = window_for(&lim.acceleration, &[100.0; N_JOINTS]).unwrap();
            let sm = Smoothed::new(tr, tau, &lim.acceleration);
            let d = sm.duration();
            let n = (d / 1e-3).ceil() as usize;
            (0..=n).map(|i| sm.sample((i as f64 * 1e-3).min(d)).q[0]).sum::<f64>()
        })
    });
    let dynamics = RigidBodyPath::new(model);
    let effort = Effort { dynamics: &dynamics, limits: arm.limits.map(|l| l.effort) };
    let fast = Limits { velocity: lim.velocity, acceleration: [20.0; N_JOINTS] };
    g.bench_function("time_optimal_10_waypoints_effort_limits", |b| {
        b.iter(|| {
            time_optimal_reachability(black_box(&TEN), 0.1, &fast, Some(&effort), &settings)
                .unwrap()
                .duration()
        })
    });
    let start = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];
    let x0 = hand_pose(&arm.urdf_chain, &start);
    let line = [Se3::new(x0.rotation, x0.translation + Vec3::new(0.0, -0.5, 0.0))];
    g.bench_function("cartesian_line_0.5m_1mm", |b| {
        b.iter(|| {
            let spec = CartesianSpec {
                chain: &arm.urdf_chain,
                limits: &arm.limits,
                x_hand_tool: None,
                start,
                waypoints: black_box(&line),
                max_linear_speed: 0.25,
                max_angular_speed: 1.0,
                joint_velocity: lim.velocity,
                joint_acceleration: lim.acceleration,
                resolution: 1e-3,
                angular_resolution: 0.5f64.to_radians(),
                deadline: std::time::Instant::now() + std::time::Duration::from_secs(5),
            };
            let tr = plan_cartesian(&spec, &mut |_| false).unwrap();
            assert_eq!(tr.fraction, 1.0);
            tr.duration()
        })
    });
    g.finish();
    toppra_anchor();
}

/// Times toppra on the same path with the project's script, when its venv and case exist.
fn toppra_anchor() {
    let python = std::path::Path::new("target/toppra-venv/bin/python");
    let case = std::path::Path::new("target/toppra_case.json");
    if !(python.exists() && case.exists()) {
        println!("toppra anchor skipped (run scripts/toppra_compare.py's setup first)");
        return;
    }
    match std::process::Command::new(python)
        .args(["scripts/toppra_compare.py", "target/toppra_case.json", "--bench-only"])
        .output()
    {
        Ok(out) => print!("{}", String::from_utf8_lossy(&out.stdout)),
        Err(e) => println!("toppra anchor failed: {e}"),
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
