//! Criterion benchmarks of the kinematics kernels on the left arm's URDF chain, over 1024 random
//! configurations inside the joint limits (the inputs of `examples/kernel_bench.rs`).
//!
//!     cargo bench --bench kinematics

use std::hint::black_box;

use baxter_kinematics::kinematics::analysis::JacobianSvd;
use baxter_kinematics::kinematics::velocity::{self, InverseOptions, Twist};
use baxter_kinematics::kinematics::{fk, jacobian};
use baxter_kinematics::model::{JointVector, KinematicModel, Robot};
use criterion::{Criterion, criterion_group, criterion_main};
use rand::{Rng, SeedableRng};

fn configurations(robot: &Robot) -> Vec<JointVector> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(42);
    (0..1024)
        .map(|_| {
            std::array::from_fn(|k: usize| {
                let l = robot.left.limits[k];
                l.lower + rng.random_range(0.0..1.0) * (l.upper - l.lower)
            })
        })
        .collect()
}

fn kinematics(c: &mut Criterion) {
    let robot = Robot::embedded();
    let arm = &robot.left;
    let qs = configurations(&robot);
    let mask = qs.len() - 1;
    for model in [KinematicModel::Urdf, KinematicModel::Dh] {
        let chain = *arm.chain(model);
        let tag = match model {
            KinematicModel::Urdf => "urdf",
            KinematicModel::Dh => "dh",
        };
        let mut i = 0usize;
        c.bench_function(&format!("hand_pose/{tag}"), |b| {
            b.iter(|| {
                i = (i + 1) & mask;
                fk::hand_pose(black_box(&chain), black_box(&qs[i]))
            })
        });
        c.bench_function(&format!("joint_frames/{tag}"), |b| {
            b.iter(|| {
                i = (i + 1) & mask;
                fk::joint_frames(black_box(&chain), black_box(&qs[i]))
            })
        });
        c.bench_function(&format!("jacobian/{tag}"), |b| {
            b.iter(|| {
                i = (i + 1) & mask;
                jacobian::ee_pose_and_jacobian(black_box(&chain), black_box(&qs[i]), None)
            })
        });
    }
    let chain = arm.urdf_chain;
    let js: Vec<_> = qs.iter().map(|q| jacobian::ee_pose_and_jacobian(&chain, q, None).1).collect();
    let mut i = 0usize;
    c.bench_function("jacobian_svd", |b| {
        b.iter(|| {
            i = (i + 1) & mask;
            JacobianSvd::new(black_box(&js[i]))
        })
    });
    let twist = Twist::new(0.05, -0.02, 0.03, 0.1, -0.2, 0.05);
    let opts = InverseOptions::default();
    c.bench_function("velocity_damped", |b| {
        b.iter(|| {
            i = (i + 1) & mask;
            let q = black_box(&qs[i]);
            let (_, j) = jacobian::ee_pose_and_jacobian(&chain, q, None);
            JacobianSvd::new(&j).map(|svd| velocity::inverse(&j, &svd, &twist, q, &arm.limits, &opts))
        })
    });
}

criterion_group!(benches, kinematics);
criterion_main!(benches);
