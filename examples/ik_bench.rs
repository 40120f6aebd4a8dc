//! The IK benchmark, after the TRAC-IK protocol (Beeson & Ames 2015): joint vectors drawn
//! uniformly inside the limits with a fixed RNG seed → FK → target; solve from the mid-range seed
//! with a 5 ms budget. Success: every position component within 1e-5 m, every rotation-vector
//! component within 1e-5 rad, the solution inside the limits, the solve within 5 ms.
//!
//! Cases, one thread, in process, left arm, exact (URDF) model:
//! - `pose`: full 6-D pose;
//! - `position`: position only (success judged on position);
//! - `e0_fixed`: targets drawn with E0 = 0, solved with E0 fixed at 0 (the paper's assumption);
//! - `tracking`: seed = truth + N(0, 0.1 rad) per joint (clamped), counting answers more than
//!   0.5 rad (max-norm) from the seed;
//! - `solutions8`: 8 distinct solutions of a typical pose (the SDK's neutral pose, 200 RNG
//!   seeds) and of the first 200 random targets (time to get all 8, 50 ms budget);
//! - `geometric`: the paper's closed form on targets drawn with E0 = 0: time, the true error of
//!   the best branch against the exact model (the size of the paper's approximation), and
//!   `geometric+refine` (every branch polished by the numeric solver, E0 held at 0).
//!
//! `--diag` also counts the failed solves during which the thread was preempted (Linux).
//! `--budget-ms` changes the 5 ms budget (a large one shows the success rate without the time
//! limit, e.g. on a loaded machine).
//!
//!     cargo run --release --example ik_bench [-- --n 10000 --only pose --budget-ms 5]

use std::time::{Duration, Instant};

use baxter_kinematics::kinematics::fk::hand_pose;
use baxter_kinematics::kinematics::ik::geometric::{self, GeometricModel, SphericalWristArm};
use baxter_kinematics::kinematics::ik::numeric::{NumericSettings, solve_with};
use baxter_kinematics::kinematics::ik::{
    IkMode, IkProblem, IkStatus, max_norm_distance, rotation_error_vector,
};
use baxter_kinematics::model::dh::EXACT_TABLE;
use baxter_kinematics::model::{JointVector, KinematicModel, N_JOINTS, Robot};
use rand::{Rng, SeedableRng};

struct Stats {
    name: &'static str,
    times_us: Vec<f64>,
    successes: usize,
    jumps: usize,
    iterations: u64,
    restarts: u64,
    /// Per-solve iteration counts (deterministic: the machine's load does not change them).
    iters: Vec<u32>,
    /// Failed solves during which the thread was preempted (`--diag` only).
    preempted_failures: usize,
}

/// The thread's count of involuntary context switches (Linux; 0 elsewhere).
fn preemptions() -> u64 {
    std::fs::read_to_string("/proc/thread-self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("nonvoluntary_ctxt_switches:").map(|v| v.trim().parse().ok()))
                .flatten()
        })
        .unwrap_or(0)
}

impl Stats {
    fn print(&mut self, with_jumps: bool) {
        let n = self.times_us.len();
        let mut t = self.times_us.clone();
        t.sort_by(f64::total_cmp);
        let median = t[n / 2];
        let p99 = t[(n * 99) / 100];
        let mean = t.iter().sum::<f64>() / n as f64;
        let rate = 100.0 * self.successes as f64 / n as f64;
        print!(
            "{:<11} n={n:<6} success={rate:7.3}%  median={median:8.1} us  mean={mean:8.1} us  p99={p99:8.1} us  iters/solve={:6.1}  starts/solve={:5.2}",
            self.name,
            self.iterations as f64 / n as f64,
            self.restarts as f64 / n as f64
        );
        if with_jumps {
            print!("  jumps>0.5rad={}", self.jumps);
        }
        println!();
        let mut it = self.iters.clone();
        it.sort_unstable();
        println!(
            "    iterations/solve: median={} p99={} p99.9={} p99.95={} max={}  failures preempted={}/{}",
            it[n / 2],
            it[(n * 99) / 100],
            it[(n * 999) / 1000],
            it[(n * 9995) / 10000],
            it[n - 1],
            self.preempted_failures,
            n - self.successes
        );
    }
}

fn main() {
    let mut n = 10_000usize;
    let mut only: Option<String> = None;
    let mut budget_ms = 5.0f64;
    let mut diag = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--n" => n = args.next().and_then(|v| v.parse().ok()).expect("--n N"),
            "--only" => only = args.next(),
            "--diag" => diag = true,
            "--budget-ms" => budget_ms = args.next().and_then(|v| v.parse().ok()).expect("--budget-ms MS"),
            _ => {}
        }
    }
    let budget = Duration::from_secs_f64(budget_ms / 1e3);
    let want = |name: &str| only.as_deref().is_none_or(|o| o == name);
    let mut settings = NumericSettings::default();
    // IK_TUNE=bias,max_iterations,stall_ratio,stall_window overrides the settings (for tuning).
    if let Ok(v) = std::env::var("IK_TUNE") {
        let f: Vec<f64> = v.split(',').map(|x| x.parse().unwrap()).collect();
        settings.damping_bias = f[0];
        settings.max_iterations_per_attempt = f[1] as u32;
        settings.stall_ratio = f[2];
        settings.stall_window = f[3] as u32;
    }
    let robot = Robot::embedded();
    let arm = &robot.left;
    let chain = arm.chain(KinematicModel::Urdf);
    let limits = &arm.limits;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(20150601);
    let truths: Vec<JointVector> = (0..n)
        .map(|_| std::array::from_fn(|k| rng.random_range(limits[k].lower..=limits[k].upper)))
        .collect();
    let mid = arm.mid_range();
    println!(
        "# ik_bench: left arm, URDF model, {n} targets, budget {budget_ms} ms, tolerance 1e-6 (solver), 1e-5 (success)"
    );

    let run = |name: &'static str, mode: IkMode, fix_e0: bool, tracking: bool| {
        let mut stats = Stats {
            name,
            times_us: Vec::with_capacity(n),
            successes: 0,
            jumps: 0,
            iterations: 0,
            restarts: 0,
            iters: Vec::with_capacity(n),
            preempted_failures: 0,
        };
        let mut noise = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for (i, truth) in truths.iter().enumerate() {
            let mut truth = *truth;
            if fix_e0 {
                truth[2] = 0.0;
            }
            let target = hand_pose(chain, &truth);
            let mut seed = mid;
            if tracking {
                for k in 0..N_JOINTS {
                    // Box–Muller normal, σ = 0.1 rad.
                    let u1: f64 = noise.random_range(f64::EPSILON..1.0);
                    let u2: f64 = noise.random::<f64>();
                    let g = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
                    seed[k] = (truth[k] + 0.1 * g).clamp(limits[k].lower, limits[k].upper);
                }
            }
            let switches = if diag { preemptions() } else { 0 };
            let t0 = Instant::now();
            let mut problem = IkProblem::new(limits, target, t0 + budget);
            problem.mode = mode;
            problem.seed = seed;
            problem.rng_seed = i as u64;
            if fix_e0 {
                problem.fixed[2] = Some(0.0);
            }
            let out = solve_with(chain, limits, &problem, &settings);
            let dt = t0.elapsed();
            let preempted = diag && preemptions() > switches;
            stats.iters.push(out.iterations);
            stats.iterations += out.iterations as u64;
            stats.restarts += out.restarts as u64;
            let ok = out.status == IkStatus::Solved
                && dt <= budget
                && {
                    let q = out.solutions[0].joints;
                    let x = hand_pose(chain, &q);
                    let dp = target.translation - x.translation;
                    let w = rotation_error_vector(&target.rotation, &x.rotation);
                    let pos_ok = dp.iter().all(|c| c.abs() <= 1e-5);
                    let rot_ok = mode == IkMode::Position || w.iter().all(|c| c.abs() <= 1e-5);
                    let lim_ok = (0..N_JOINTS).all(|k| q[k] >= limits[k].lower && q[k] <= limits[k].upper);
                    let fix_ok = !fix_e0 || q[2] == 0.0;
                    if tracking && max_norm_distance(&q, &seed) > 0.5 {
                        stats.jumps += 1;
                        if diag {
                            let x0 = hand_pose(chain, &seed);
                            println!(
                                "    jump at target {i}: seed pose off by {:.3} m, {:.3} rad; answer {:.3} rad from the seed, truth {:.3}",
                                (x0.translation - target.translation).norm(),
                                rotation_error_vector(&target.rotation, &x0.rotation).norm(),
                                max_norm_distance(&q, &seed),
                                max_norm_distance(&truth, &seed)
                            );
                        }
                    }
                    pos_ok && rot_ok && lim_ok && fix_ok
                };
            if ok {
                stats.successes += 1;
                stats.times_us.push(dt.as_secs_f64() * 1e6);
            } else {
                stats.times_us.push(budget.as_secs_f64() * 1e6);
                stats.preempted_failures += preempted as usize;
            }
        }
        stats
    };

    if want("pose") {
        run("pose", IkMode::Pose, false, false).print(false);
    }
    if want("position") {
        run("position", IkMode::Position, false, false).print(false);
    }
    if want("e0_fixed") {
        run("e0_fixed", IkMode::Pose, true, false).print(false);
    }
    if want("tracking") {
        run("tracking", IkMode::Pose, false, true).print(true);
    }
    if want("solutions8") {
        // A typical pose (the Baxter SDK's neutral arm pose), 200 random seeds, and the first 200
        // random targets.
        let neutral: JointVector = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];
        let m = n.min(200);
        for (label, typical) in [("neutral pose", true), ("random targets", false)] {
            let mut times = Vec::with_capacity(m);
            let mut iters = Vec::with_capacity(m);
            let mut complete = 0;
            for (i, truth) in truths.iter().take(m).enumerate() {
                let target = hand_pose(chain, if typical { &neutral } else { truth });
                let t0 = Instant::now();
                let mut problem = IkProblem::new(limits, target, t0 + Duration::from_millis(50));
                problem.max_solutions = 8;
                problem.rng_seed = i as u64;
                let out = solve_with(chain, limits, &problem, &settings);
                times.push(t0.elapsed().as_secs_f64() * 1e6);
                iters.push(out.iterations);
                if out.solutions.len() == 8 {
                    complete += 1;
                }
            }
            times.sort_by(f64::total_cmp);
            iters.sort_unstable();
            println!(
                "solutions8  {label:<14} n={m:<4} all 8 found={complete}/{m}  median={:8.1} us  p99={:8.1} us  max={:8.1} us  iterations median={} p99={} max={}",
                times[m / 2],
                times[(m * 99) / 100],
                times[m - 1],
                iters[m / 2],
                iters[(m * 99) / 100],
                iters[m - 1]
            );
        }
    }
    if want("geometric") {
        let model = GeometricModel {
            approx: SphericalWristArm::from_table(&EXACT_TABLE, &arm.x_base_shoulder()),
            exact: chain,
            limits,
        };
        for refine in [false, true] {
            let mut times = Vec::with_capacity(n);
            let (mut ep, mut eo, mut branches) = (Vec::with_capacity(n), Vec::with_capacity(n), 0usize);
            let mut none = 0;
            let mut solved = 0;
            for (i, truth) in truths.iter().enumerate() {
                let mut truth = *truth;
                truth[2] = 0.0;
                let target = hand_pose(chain, &truth);
                let t0 = Instant::now();
                let mut problem = IkProblem::new(limits, target, t0 + budget);
                problem.fixed[2] = Some(0.0);
                problem.rng_seed = i as u64;
                problem.max_solutions = 8;
                let out = geometric::solve(&model, &problem, refine);
                times.push(t0.elapsed().as_secs_f64() * 1e6);
                branches += out.solutions.len();
                if out.status == IkStatus::Solved {
                    solved += 1;
                }
                match out.solutions.iter().min_by(|a, b| a.position_error.total_cmp(&b.position_error)) {
                    Some(s) => {
                        ep.push(s.position_error * 1e3);
                        eo.push(s.orientation_error.to_degrees());
                    }
                    None => none += 1,
                }
            }
            let q = |v: &mut Vec<f64>, f: f64| {
                v.sort_by(f64::total_cmp);
                if v.is_empty() { f64::NAN } else { v[((v.len() - 1) as f64 * f) as usize] }
            };
            times.sort_by(f64::total_cmp);
            println!(
                "{:<16} n={n:<6} solved={solved} no branch in limits={none} branches/target={:.2}  median={:8.1} us  p99={:8.1} us",
                if refine { "geometric+refine" } else { "geometric" },
                branches as f64 / n as f64,
                times[n / 2],
                times[(n * 99) / 100]
            );
            println!(
                "    best-branch true error: position median={:.3} p95={:.3} max={:.3} mm; orientation median={:.3} p95={:.3} max={:.3} deg",
                q(&mut ep, 0.5),
                q(&mut ep, 0.95),
                q(&mut ep, 1.0),
                q(&mut eo, 0.5),
                q(&mut eo, 0.95),
                q(&mut eo, 1.0)
            );
        }
    }
}
