//! Criterion benchmarks of the dynamics kernels on the left arm, with inputs drawn as Pinocchio's
//! benchmark draws them (q inside the limits, v in ±2 rad/s, a in ±5 rad/s², τ in ±10 N·m).
//!
//!     cargo bench --bench dynamics

use std::hint::black_box;

use baxter_kinematics::dynamics::{self, DynamicsModel, MassPlacement, Payload, PointMassModel};
use baxter_kinematics::math::Vec3;
use baxter_kinematics::model::Robot;
use criterion::{Criterion, criterion_group, criterion_main};

mod support;
use support::draw_inputs;

const SAMPLES: usize = 256;

fn bench(c: &mut Criterion) {
    let robot = Robot::embedded();
    let model = DynamicsModel::new(&robot.left);
    let x = draw_inputs(&robot.left, SAMPLES, 7);
    let mut g = c.benchmark_group("dynamics");
    let mut i = 0usize;
    let mut next = || {
        i = (i + 1) % SAMPLES;
        i
    };
    g.bench_function("rnea", |b| {
        b.iter(|| {
            let k = next();
            dynamics::rnea(black_box(&model), black_box(&x.q[k]), black_box(&x.v[k]), black_box(&x.a[k]))
        })
    });
    g.bench_function("gravity", |b| {
        b.iter(|| {
            let k = next();
            dynamics::gravity_torques(black_box(&model), black_box(&x.q[k]))
        })
    });
    g.bench_function("crba", |b| {
        b.iter(|| {
            let k = next();
            dynamics::mass_matrix(black_box(&model), black_box(&x.q[k]))
        })
    });
    g.bench_function("aba", |b| {
        b.iter(|| {
            let k = next();
            dynamics::aba(black_box(&model), black_box(&x.q[k]), black_box(&x.v[k]), black_box(&x.tau[k]))
        })
    });
    g.bench_function("coriolis", |b| {
        b.iter(|| {
            let k = next();
            dynamics::coriolis_matrix(black_box(&model), black_box(&x.q[k]), black_box(&x.v[k]))
        })
    });
    g.bench_function("coriolis_torques", |b| {
        b.iter(|| {
            let k = next();
            dynamics::coriolis_torques(black_box(&model), black_box(&x.q[k]), black_box(&x.v[k]))
        })
    });
    g.bench_function("energies", |b| {
        b.iter(|| {
            let k = next();
            dynamics::kinetic_energy(black_box(&model), black_box(&x.q[k]), black_box(&x.v[k]))
                + dynamics::potential_energy(black_box(&model), black_box(&x.q[k]))
        })
    });
    let payload = Payload { mass: 1.0, com_in_hand: Vec3::new(0.0, 0.0, 0.05), inertia_about_com: None };
    g.bench_function("model_with_payload", |b| {
        b.iter(|| DynamicsModel::new(black_box(&robot.left)).with_payload(black_box(&payload)))
    });
    let pm = PointMassModel::new(&robot.left, MassPlacement::CenterOfMass, Vec3::new(0.0, 0.0, -9.81), None)
        .expect("no payload");
    g.bench_function("point_mass_terms", |b| {
        b.iter(|| {
            let k = next();
            pm.terms(black_box(&x.q[k]), black_box(&x.v[k]))
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
