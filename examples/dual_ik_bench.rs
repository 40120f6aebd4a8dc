//! The both-arm IK benchmark: pairs of joint vectors drawn uniformly inside both arms' limits
//! with a fixed RNG seed → FK of both → targets; solve from the mid-range seeds with a time
//! budget (default 5 ms). One thread, in process, exact (URDF) model.
//!
//! Cases:
//! - `two_hand`: a full pose per hand. Success: the status is solved and each hand's position
//!   within 1e-6 m and orientation within 1e-6 rad of its target (norms, measured again from FK),
//!   both arms inside their limits, within the budget.
//! - `relative`: the left hand's pose and the relative pose `x_left_right` (the right hand in the
//!   left hand's frame) of the same pair, solved as one 14-joint problem. Success: the left hand
//!   within 1e-6 m / 1e-6 rad of its target and the relative pose held to 1e-6 m / 1e-6 rad
//!   (measured from FK in the left hand's frame), inside the limits, within the budget.
//! - `relative_only`: the relative pose alone (both hands free to move together).
//! - `carry`: a 0.3 m carry (1 mm steps) of the left hand from each of the first 100 solved
//!   `relative` pairs along a random direction, the right hand held: the time per carry and per
//!   sample, the share that went the whole way, and the largest relative-pose error over every
//!   sample.
//!
//!     cargo run --release --example dual_ik_bench [-- --n 1000 --only relative --budget-ms 5]

use std::time::{Duration, Instant};

use baxter_kinematics::kinematics::dual::carry::{CarryProblem, Sampling, carry};
use baxter_kinematics::kinematics::dual::ik::{
    AcceptAll, DualIkProblem, DualSettings, PoseError, solve_with,
};
use baxter_kinematics::kinematics::dual::{ArmPair, arms, hand_poses, relative_pose};
use baxter_kinematics::kinematics::ik::{IkStatus, Tolerance, within_limits};
use baxter_kinematics::math::{Se3, Vec3};
use baxter_kinematics::model::{JointVector, KinematicModel, Robot};
use rand::{Rng, SeedableRng};

fn percentile(v: &[f64], f: f64) -> f64 {
    let mut t = v.to_vec();
    t.sort_by(f64::total_cmp);
    t[((t.len() - 1) as f64 * f) as usize]
}

fn main() {
    let mut n = 1_000usize;
    let mut only: Option<String> = None;
    let mut budget_ms = 5.0f64;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--n" => n = args.next().and_then(|v| v.parse().ok()).expect("--n N"),
            "--only" => only = args.next(),
            "--budget-ms" => budget_ms = args.next().and_then(|v| v.parse().ok()).expect("--budget-ms MS"),
            _ => {}
        }
    }
    let budget = Duration::from_secs_f64(budget_ms / 1e3);
    let want = |name: &str| only.as_deref().is_none_or(|o| o == name);
    let mut settings = DualSettings::default();
    // DUAL_TUNE=bias,max_iterations,stall_ratio,stall_window overrides the coupled solver's
    // settings (for tuning).
    if let Ok(v) = std::env::var("DUAL_TUNE") {
        let f: Vec<f64> = v.split(',').map(|x| x.parse().unwrap()).collect();
        settings.coupled.damping_bias = f[0];
        settings.coupled.max_iterations_per_attempt = f[1] as u32;
        settings.coupled.stall_ratio = f[2];
        settings.coupled.stall_window = f[3] as u32;
    }
    let robot = Robot::embedded();
    let arms = arms(&robot, KinematicModel::Urdf);
    let chains = ArmPair::new(arms.left.chain, arms.right.chain);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(20260415);
    let draw = |rng: &mut rand_chacha::ChaCha8Rng,
                limits: &[baxter_kinematics::model::JointLimit; 7]|
     -> JointVector {
        std::array::from_fn(|k| rng.random_range(limits[k].lower..=limits[k].upper))
    };
    let truths: Vec<ArmPair<JointVector>> = (0..n)
        .map(|_| ArmPair::new(draw(&mut rng, arms.left.limits), draw(&mut rng, arms.right.limits)))
        .collect();
    let tol = Tolerance::default();
    println!(
        "# dual_ik_bench: both arms, URDF model, {n} target pairs, budget {budget_ms} ms, tolerance 1e-6 m / 1e-6 rad"
    );

    let in_limits = |q: &ArmPair<JointVector>| {
        within_limits(arms.left.limits, &q.left) && within_limits(arms.right.limits, &q.right)
    };
    let ok_err = |e: PoseError| e.position <= 1e-6 && e.orientation <= 1e-6;

    let mut solved_relative: Vec<ArmPair<JointVector>> = Vec::new();
    for case in ["two_hand", "relative", "relative_only"] {
        let needed = want(case) || (case == "relative" && want("carry"));
        if !needed {
            continue;
        }
        let mut times = Vec::with_capacity(n);
        let mut iters: Vec<u32> = Vec::with_capacity(n);
        let mut successes = 0usize;
        let (mut iterations, mut restarts) = (0u64, 0u64);
        let mut worst = PoseError { position: 0.0, orientation: 0.0 };
        for (i, truth) in truths.iter().enumerate() {
            let x = hand_poses(chains, truth);
            let x_left_right = relative_pose(&x.left, &x.right);
            let t0 = Instant::now();
            let (target, rel) = match case {
                "two_hand" => (ArmPair::new(Some(x.left), Some(x.right)), None),
                "relative" => (ArmPair::new(Some(x.left), None), Some(x_left_right)),
                _ => (ArmPair::new(None, None), Some(x_left_right)),
            };
            let mut problem = DualIkProblem::new(&arms, target, rel, t0 + budget);
            problem.rng_seed = i as u64;
            let out = solve_with(&arms, &problem, &AcceptAll, &settings).expect("well-formed");
            iters.push(out.iterations);
            let dt = t0.elapsed();
            iterations += out.iterations as u64;
            restarts += out.restarts as u64;
            let ok = out.status == IkStatus::Solved && dt <= budget && {
                let q = out.solutions[0].joints;
                let reached = hand_poses(chains, &q);
                let mut ok = in_limits(&q);
                for (t, r) in [(target.left, reached.left), (target.right, reached.right)] {
                    if let Some(t) = t {
                        let e = PoseError::between(&t, &r);
                        ok &= ok_err(e);
                        worst.position = worst.position.max(e.position);
                        worst.orientation = worst.orientation.max(e.orientation);
                    }
                }
                if let Some(rel) = rel {
                    let e = PoseError::between(&rel, &relative_pose(&reached.left, &reached.right));
                    ok &= ok_err(e);
                    worst.position = worst.position.max(e.position);
                    worst.orientation = worst.orientation.max(e.orientation);
                }
                if ok && case == "relative" {
                    solved_relative.push(q);
                }
                ok
            };
            if ok {
                successes += 1;
                times.push(dt.as_secs_f64() * 1e6);
            } else {
                times.push(budget.as_secs_f64() * 1e6);
            }
        }
        if !want(case) {
            continue;
        }
        let mean = times.iter().sum::<f64>() / n as f64;
        println!(
            "{case:<14} n={n:<5} success={:7.3}%  median={:8.1} us  mean={mean:8.1} us  p99={:8.1} us  iters/solve={:6.1}  starts/solve={:5.2}  worst error of successes: {:.2e} m, {:.2e} rad",
            100.0 * successes as f64 / n as f64,
            percentile(&times, 0.5),
            percentile(&times, 0.99),
            iterations as f64 / n as f64,
            restarts as f64 / n as f64,
            worst.position,
            worst.orientation,
        );
        iters.sort_unstable();
        println!(
            "    iterations/solve (independent of the machine's load): median={} p99={} p99.9={} max={}",
            iters[n / 2],
            iters[(n * 99) / 100],
            iters[(n * 999) / 1000],
            iters[n - 1]
        );
    }

    if want("carry") {
        let m = solved_relative.len().min(100);
        let mut dir_rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let mut times = Vec::with_capacity(m);
        let mut per_sample = Vec::with_capacity(m);
        let (mut whole, mut worst) = (0usize, PoseError { position: 0.0, orientation: 0.0 });
        let mut reasons = std::collections::BTreeMap::new();
        for start in solved_relative.iter().take(m) {
            let x = hand_poses(chains, start);
            let d = loop {
                let v = Vec3::new(
                    dir_rng.random_range(-1.0..1.0),
                    dir_rng.random_range(-1.0..1.0),
                    dir_rng.random_range(-1.0..1.0),
                );
                if v.norm() > 0.1 && v.norm() <= 1.0 {
                    break v.normalize();
                }
            };
            let end = Se3 { rotation: x.left.rotation, translation: x.left.translation + d * 0.3 };
            let waypoints = [end];
            let t0 = Instant::now();
            let problem = CarryProblem {
                start: *start,
                waypoints: &waypoints,
                x_left_right: None,
                arm: DualIkProblem::new(&arms, ArmPair::new(None, None), None, t0).arm,
                sampling: Sampling::default(),
                tolerance: tol,
                deadline: t0 + Duration::from_secs(1),
            };
            let path = carry(&arms, &problem, &AcceptAll).expect("a valid carry");
            let dt = t0.elapsed().as_secs_f64() * 1e6;
            times.push(dt);
            per_sample.push(dt / path.samples.len() as f64);
            let rel = path.x_left_right.unwrap();
            for s in &path.samples {
                let q = baxter_kinematics::kinematics::dual::split(&s.joints);
                let r = hand_poses(chains, &q);
                let e = PoseError::between(&rel, &relative_pose(&r.left, &r.right));
                worst.position = worst.position.max(e.position);
                worst.orientation = worst.orientation.max(e.orientation);
            }
            match path.stopped_by {
                None => whole += 1,
                Some(s) => *reasons.entry(s.reason.as_str()).or_insert(0usize) += 1,
            }
        }
        println!(
            "carry 0.3 m   n={m:<5} whole way={whole}/{m} (stopped: {reasons:?})  median={:8.1} us per carry, {:6.2} us per sample  worst relative error over every sample: {:.2e} m, {:.2e} rad",
            percentile(&times, 0.5),
            percentile(&per_sample, 0.5),
            worst.position,
            worst.orientation,
        );
    }
}
