//! Criterion benchmarks of trajectories and simulation on the left arm: planning and sampling a
//! trajectory (the work of one /trajectory request) and simulating 1 s at dt = 1 ms (one
//! /simulate request).
//!
//!     cargo bench --bench trajectory

use std::hint::black_box;

use baxter_kinematics::dynamics::DynamicsModel;
use baxter_kinematics::model::{JointVector, N_JOINTS, Robot};
use baxter_kinematics::simulate::{self, Control, SimSettings, control::Gains};
use baxter_kinematics::trajectory::{self, Profile, TimingLimits};
use criterion::{Criterion, criterion_group, criterion_main};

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
}

criterion_group!(benches, bench);
criterion_main!(benches);
