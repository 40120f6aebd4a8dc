//! Criterion benchmark of reachable-workspace sampling: 1,000,000 samples of the left arm over
//! its full joint ranges, 0.05 m voxels, on every core of the global rayon pool.
//!
//!     cargo bench --bench workspace

use std::hint::black_box;

use baxter_kinematics::kinematics::workspace::{PositionChain, WorkspaceSpec, sample_workspace};
use baxter_kinematics::model::{Frame, KinematicModel, Robot};
use criterion::{Criterion, criterion_group, criterion_main};

fn spec(robot: &Robot, samples: u64, projections: bool) -> WorkspaceSpec {
    let arm = &robot.left;
    WorkspaceSpec {
        chain: PositionChain::new(arm.chain(KinematicModel::Urdf), None, &arm.x_base_frame(Frame::Base)),
        lower: std::array::from_fn(|k| arm.limits[k].lower),
        upper: std::array::from_fn(|k| arm.limits[k].upper),
        samples,
        seed: 1,
        resolution: 0.05,
        projections,
        deadline: None,
    }
}

fn workspace(c: &mut Criterion) {
    let robot = Robot::embedded();
    let mut group = c.benchmark_group("workspace");
    group.sample_size(20);
    let plain = spec(&robot, 1_000_000, false);
    group.bench_function("sample_1m", |b| b.iter(|| sample_workspace(black_box(&plain)).unwrap()));
    let pictures = spec(&robot, 1_000_000, true);
    group.bench_function("sample_1m_with_projections", |b| {
        b.iter(|| sample_workspace(black_box(&pictures)).unwrap())
    });
    group.finish();
}

criterion_group!(benches, workspace);
criterion_main!(benches);
