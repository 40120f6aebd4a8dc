//! Collision-free IK benchmark: targets from random left-arm configurations that are themselves
//! free of collision (the right arm untucked, the head at 0), solved from the mid-range seed with
//! a 5 ms budget, every converged solution checked against the scene and rejected ones replaced
//! by restarts (`collision::ik::solve_collision_free`). Success: the pose within 1e-5 m and
//! 1e-5 rad per component, inside the limits, within the budget, and free of collision (checked
//! again here). Cases:
//!
//! - `self`: the robot alone;
//! - `table`: a table top, the half-space z ≤ -0.2 m (0.2 m under the base), the configurations
//!   free of it too.
//!
//! For the same targets it also runs the collision-unaware solver and counts how often its
//! answer collides.
//!
//!     cargo run --release --example collision_ik_bench [-- --n 10000 --budget-ms 5]

use std::time::{Duration, Instant};

use baxter_kinematics::collision::query::{Obstacle, ObstacleShape, RobotState, Scene, Scratch};
use baxter_kinematics::collision::{CollisionModel, ik::solve_collision_free};
use baxter_kinematics::kinematics::fk::hand_pose;
use baxter_kinematics::kinematics::ik::numeric::{NumericSettings, solve_with};
use baxter_kinematics::kinematics::ik::{IkProblem, IkStatus, rotation_error_vector};
use baxter_kinematics::math::{Se3, Vec3};
use baxter_kinematics::model::{JointVector, N_JOINTS, Robot, Side};
use rand::{Rng, SeedableRng};

fn main() {
    let mut n = 10_000usize;
    let mut budget_ms = 5.0f64;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--n" => n = args.next().and_then(|v| v.parse().ok()).expect("--n N"),
            "--budget-ms" => budget_ms = args.next().and_then(|v| v.parse().ok()).expect("--budget-ms MS"),
            _ => {}
        }
    }
    let budget = Duration::from_secs_f64(budget_ms / 1e3);
    let robot = Robot::embedded();
    let model = CollisionModel::embedded();
    let arm = &robot.left;
    let chain = &arm.urdf_chain;
    let limits = &arm.limits;
    let settings = NumericSettings::default();
    println!("# collision_ik_bench: left arm, right arm untucked, {n} targets, budget {budget_ms} ms");
    let table = Obstacle {
        name: "table".into(),
        shape: ObstacleShape::Plane { normal: Vec3::z(), offset: -0.2 },
        x_base_obstacle: Se3::identity(),
    };
    for (case, obstacles) in [("self", vec![]), ("table", vec![table])] {
        let scene = Scene::with_world(&model, 0.0, obstacles, vec![], &[]).unwrap();
        let mut scratch = Scratch::new(&model);
        let mut check = Scratch::new(&model);
        let base = RobotState::default();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(20150601);
        let (mut truths, mut drawn) = (Vec::with_capacity(n), 0usize);
        while truths.len() < n {
            let q: JointVector = std::array::from_fn(|k| rng.random_range(limits[k].lower..=limits[k].upper));
            drawn += 1;
            let mut s = base;
            s.left = q;
            scene.update(&mut check, &s);
            if !scene.in_collision(&mut check, 0.0) {
                truths.push(q);
            }
        }
        let mut collides = |q: &JointVector| {
            let mut s = base;
            s.left = *q;
            scene.update(&mut check, &s);
            scene.in_collision(&mut check, 0.0)
        };
        let (mut times, mut ok, mut free_answers, mut rejected) =
            (Vec::with_capacity(n), 0usize, 0usize, 0u64);
        let (mut plain_solved, mut plain_colliding) = (0usize, 0usize);
        for (i, truth) in truths.iter().enumerate() {
            let target = hand_pose(chain, truth);
            let t0 = Instant::now();
            let mut problem = IkProblem::new(limits, target, t0 + budget);
            problem.rng_seed = i as u64;
            let out = solve_collision_free(
                &scene,
                &mut scratch,
                &base,
                Side::Left,
                chain,
                limits,
                &problem,
                &settings,
                0.0,
            );
            let dt = t0.elapsed();
            rejected += out.rejected as u64;
            let solved = out.outcome.status == IkStatus::Solved && dt <= budget && {
                let q = out.outcome.solutions[0].joints;
                let x = hand_pose(chain, &q);
                let dp = target.translation - x.translation;
                let w = rotation_error_vector(&target.rotation, &x.rotation);
                dp.iter().all(|c| c.abs() <= 1e-5)
                    && w.iter().all(|c| c.abs() <= 1e-5)
                    && (0..N_JOINTS).all(|k| q[k] >= limits[k].lower && q[k] <= limits[k].upper)
            };
            if out.outcome.status == IkStatus::Solved {
                let free = out.outcome.solutions.iter().all(|s| !collides(&s.joints));
                free_answers += free as usize;
                assert!(free, "target {i}: a returned solution collides");
            }
            if solved {
                ok += 1;
                times.push(dt.as_secs_f64() * 1e6);
            } else {
                times.push(budget.as_secs_f64() * 1e6);
            }
            // The collision-unaware solver on the same target.
            let mut problem = IkProblem::new(limits, target, Instant::now() + budget);
            problem.rng_seed = i as u64;
            let plain = solve_with(chain, limits, &problem, &settings);
            if plain.status == IkStatus::Solved {
                plain_solved += 1;
                plain_colliding += collides(&plain.solutions[0].joints) as usize;
            }
        }
        times.sort_by(f64::total_cmp);
        println!(
            "{case:<6} n={n} (free of {drawn} drawn: {:.1} %)  success={:.3}%  median={:.1} us  p99={:.1} us  rejected solutions/target={:.3}  answers checked free={free_answers}",
            100.0 * n as f64 / drawn as f64,
            100.0 * ok as f64 / n as f64,
            times[n / 2],
            times[n * 99 / 100],
            rejected as f64 / n as f64
        );
        println!(
            "       collision-unaware solver: solved {plain_solved}, of which collide {plain_colliding} ({:.2} %)",
            100.0 * plain_colliding as f64 / plain_solved.max(1) as f64
        );
    }
}
