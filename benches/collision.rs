//! Criterion benchmarks of the collision queries on the whole robot, both arms drawn uniformly
//! inside the limits (the inputs of `examples/collision_bench.rs`, which prints the same kernels
//! for the side-by-side run with Pinocchio + coal).
//!
//! `collision/batch_10k` is [`batch_in_collision`] of 10,000 configurations on the rayon pool
//! (both cores), the core of a yes/no batch `POST /collision`.
//!
//!     cargo bench --bench collision -- --warm-up-time 1 --measurement-time 3

use std::hint::black_box;

use baxter_kinematics::collision::query::{DistanceReport, RobotState, Scene, Scratch};
use baxter_kinematics::collision::{CollisionModel, batch_in_collision};
use baxter_kinematics::model::{JointVector, Robot};
use criterion::{Criterion, criterion_group, criterion_main};
use rand::{Rng, SeedableRng};

fn states(robot: &Robot, n: usize) -> Vec<RobotState> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(42);
    let mut draw = |limits: &[baxter_kinematics::model::JointLimit; 7]| -> JointVector {
        std::array::from_fn(|k| rng.random_range(limits[k].lower..=limits[k].upper))
    };
    (0..n)
        .map(|_| RobotState {
            left: draw(&robot.left.limits),
            right: draw(&robot.right.limits),
            head_pan: 0.0,
        })
        .collect()
}

fn collision(c: &mut Criterion) {
    let robot = Robot::embedded();
    let model = CollisionModel::embedded();
    let scene = Scene::new(&model);
    let qs = states(&robot, 256);
    let mask = qs.len() - 1;
    let mut scratch = Scratch::new(&model);
    let mut i = 0usize;
    c.bench_function("collision/update", |b| {
        b.iter(|| {
            i = (i + 1) & mask;
            scene.update(&mut scratch, black_box(&qs[i]));
        })
    });
    c.bench_function("collision/collision_first", |b| {
        b.iter(|| {
            i = (i + 1) & mask;
            scene.update(&mut scratch, black_box(&qs[i]));
            scene.in_collision(&mut scratch, 0.0)
        })
    });
    let mut hits = Vec::with_capacity(64);
    c.bench_function("collision/collision_all", |b| {
        b.iter(|| {
            i = (i + 1) & mask;
            scene.update(&mut scratch, black_box(&qs[i]));
            scene.colliding(&mut scratch, false, &mut hits);
            hits.len()
        })
    });
    c.bench_function("collision/collision_all_depths", |b| {
        b.iter(|| {
            i = (i + 1) & mask;
            scene.update(&mut scratch, black_box(&qs[i]));
            scene.colliding(&mut scratch, true, &mut hits);
            hits.len()
        })
    });
    let mut report = DistanceReport::default();
    c.bench_function("collision/distance", |b| {
        b.iter(|| {
            i = (i + 1) & mask;
            scene.update(&mut scratch, black_box(&qs[i]));
            scene.distances(&mut scratch, 0.05, &mut report);
            report.near.len()
        })
    });
    let many = states(&robot, 10_000);
    let mut group = c.benchmark_group("collision");
    group.throughput(criterion::Throughput::Elements(many.len() as u64));
    group.bench_function("batch_10k", |b| b.iter(|| batch_in_collision(&scene, black_box(&many), 0.0)));
    group.finish();
}

criterion_group!(benches, collision);
criterion_main!(benches);
