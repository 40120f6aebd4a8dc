//! Times the hot kernels the way `bench/pinocchio` times Pinocchio's, for a paired comparison:
//! 1024 random configurations inside the limits (v in ±2 rad/s, a in ±5 rad/s², τ in ±10 N·m),
//! `--reps` repetitions (15) of `--iters` calls (100,000), cycling through the samples.
//!
//! Prints one line per kernel: `rust <kernel> <median_ns> <min_ns>`, the format `sweep.sh` reads.
//!
//!     cargo build --release --example kernel_bench
//!     target/release/examples/kernel_bench [--reps R] [--iters N] [--only KERNEL]

use std::hint::black_box;
use std::time::Instant;

use baxter_kinematics::dynamics::{self, DynamicsModel};
use baxter_kinematics::kinematics::analysis::JacobianSvd;
use baxter_kinematics::kinematics::velocity::{self, InverseOptions, Twist};
use baxter_kinematics::kinematics::{fk, jacobian};
use baxter_kinematics::model::{KinematicModel, N_JOINTS, Robot};
use baxter_kinematics::simulate::{self, Control};
use baxter_kinematics::trajectory::{self, Profile, TimingLimits};

#[path = "../benches/support/mod.rs"]
mod support;
use support::draw_inputs;

fn time_kernel(reps: usize, iters: usize, samples: usize, mut body: impl FnMut(usize)) -> (f64, f64) {
    let mask = samples - 1;
    for it in 0..iters.min(20_000) {
        body(it & mask);
    }
    let mut per_call = Vec::with_capacity(reps);
    for _ in 0..reps {
        let t0 = Instant::now();
        for it in 0..iters {
            body(it & mask);
        }
        per_call.push(t0.elapsed().as_nanos() as f64 / iters as f64);
    }
    per_call.sort_by(f64::total_cmp);
    (per_call[reps / 2], per_call[0])
}

fn main() {
    let mut reps = 15usize;
    let mut iters = 100_000usize;
    let mut only: Option<String> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--reps" => reps = args.next().and_then(|v| v.parse().ok()).expect("--reps N"),
            "--iters" => iters = args.next().and_then(|v| v.parse().ok()).expect("--iters N"),
            "--only" => only = args.next(),
            _ => {}
        }
    }
    let robot = Robot::embedded();
    let arm = &robot.left;
    let chain = *arm.chain(KinematicModel::Urdf);
    let samples = 1024;
    let inputs = draw_inputs(arm, samples, 42);
    let want = |name: &str| only.as_deref().is_none_or(|o| o == name);
    let mut results: Vec<(&str, (f64, f64))> = Vec::new();

    if want("fk") {
        results.push((
            "fk",
            time_kernel(reps, iters, samples, |i| {
                black_box(fk::hand_pose(black_box(&chain), black_box(&inputs.q[i])));
            }),
        ));
    }
    // All seven joint frames and the hand: the work of Pinocchio's `forwardKinematics` +
    // `updateFramePlacement` (its `fk`), which also stores every joint placement.
    if want("fk_frames") {
        results.push((
            "fk_frames",
            time_kernel(reps, iters, samples, |i| {
                black_box(fk::joint_frames(black_box(&chain), black_box(&inputs.q[i])));
            }),
        ));
    }
    if want("jacobian") {
        results.push((
            "jacobian",
            time_kernel(reps, iters, samples, |i| {
                black_box(jacobian::ee_pose_and_jacobian(black_box(&chain), black_box(&inputs.q[i]), None));
            }),
        ));
    }
    let model = DynamicsModel::new(arm);
    if want("rnea") {
        results.push((
            "rnea",
            time_kernel(reps, iters, samples, |i| {
                black_box(dynamics::rnea(
                    black_box(&model),
                    black_box(&inputs.q[i]),
                    black_box(&inputs.v[i]),
                    black_box(&inputs.a[i]),
                ));
            }),
        ));
    }
    if want("gravity") {
        results.push((
            "gravity",
            time_kernel(reps, iters, samples, |i| {
                black_box(dynamics::gravity_torques(black_box(&model), black_box(&inputs.q[i])));
            }),
        ));
    }
    if want("crba") {
        results.push((
            "crba",
            time_kernel(reps, iters, samples, |i| {
                black_box(dynamics::mass_matrix(black_box(&model), black_box(&inputs.q[i])));
            }),
        ));
    }
    if want("aba") {
        results.push((
            "aba",
            time_kernel(reps, iters, samples, |i| {
                black_box(dynamics::aba(
                    black_box(&model),
                    black_box(&inputs.q[i]),
                    black_box(&inputs.v[i]),
                    black_box(&inputs.tau[i]),
                ));
            }),
        ));
    }
    if want("coriolis") {
        results.push((
            "coriolis",
            time_kernel(reps, iters, samples, |i| {
                black_box(dynamics::coriolis_matrix(
                    black_box(&model),
                    black_box(&inputs.q[i]),
                    black_box(&inputs.v[i]),
                ));
            }),
        ));
    }

    // No Pinocchio counterpart: FK + Jacobian + SVD + damped least-squares solve, the work of
    // one inverse /velocity item (compare with Pinocchio's `jacobian` for the extra cost).
    if want("velocity_damped") {
        let twist = Twist::new(0.05, -0.02, 0.03, 0.1, -0.2, 0.05);
        let opts = InverseOptions::default();
        results.push((
            "velocity_damped",
            time_kernel(reps, iters / 10, samples, |i| {
                let q = black_box(&inputs.q[i]);
                let (_, j) = jacobian::ee_pose_and_jacobian(black_box(&chain), q, None);
                if let Some(svd) = JacobianSvd::new(&j) {
                    black_box(velocity::inverse(&j, &svd, black_box(&twist), q, &arm.limits, &opts));
                }
            }),
        ));
    }

    // No Pinocchio counterpart: one RK4 step of the simulator under gravity compensation
    // (4 ABA + 4 gravity evaluations), the unit of /simulate's cost.
    if want("rk4_step") {
        let model = DynamicsModel::new(arm);
        results.push((
            "rk4_step",
            time_kernel(reps, iters / 10, samples, |i| {
                let (q, v) = (black_box(&inputs.q[i]), black_box(&inputs.v[i]));
                black_box(simulate::rk4_step(0.0, 1e-3, q, v, |t, q, v| {
                    let tau = Control::GravityCompensation.torques(&model, t, q, v);
                    dynamics::aba(&model, q, v, &tau)
                }));
            }),
        ));
    }

    // No Pinocchio counterpart: one sample of a 3-waypoint quintic trajectory.
    if want("traj_sample") {
        let limits = TimingLimits { velocity: arm.limits.map(|l| l.velocity), acceleration: [4.0; N_JOINTS] };
        let tr = trajectory::plan(&inputs.q[..3], Profile::Quintic, None, &limits).expect("3 waypoints");
        let duration = tr.duration();
        results.push((
            "traj_sample",
            time_kernel(reps, iters, samples, |i| {
                black_box(tr.sample(black_box(duration * i as f64 / samples as f64)));
            }),
        ));
    }

    // No Pinocchio counterpart: one full-pose numeric IK solve from the mid-range seed, targets
    // = FK of the sample configurations (the TRAC-IK protocol's problem, without a time limit).
    if want("ik") {
        use baxter_kinematics::kinematics::ik::{IkProblem, numeric};
        let targets: Vec<_> = inputs.q.iter().map(|q| fk::hand_pose(&chain, q)).collect();
        let far = Instant::now() + std::time::Duration::from_secs(3600);
        results.push((
            "ik",
            time_kernel(reps, (iters / 100).max(1), samples, |i| {
                let mut problem = IkProblem::new(&arm.limits, targets[i], far);
                problem.rng_seed = i as u64;
                black_box(numeric::solve(black_box(&chain), &arm.limits, black_box(&problem)));
            }),
        ));
    }

    println!("# baxter-kinematics kernels, left arm, samples={samples} reps={reps} iters/rep={iters}");
    for (name, (median, min)) in results {
        println!("rust {name} {median:.1} {min:.1}");
    }
}
