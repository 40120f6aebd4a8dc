//! Self-collision timing of the whole robot, the counterpart of the Pinocchio + coal benchmark
//! (`VARIANT=collision run.sh` of the shared Pinocchio bench, `collision_bench.py`): the same
//! kernels over both arms drawn uniformly inside the limits, head and fingers at 0, in ns per
//! configuration (median and min over `--reps` passes over `--samples` configurations):
//!
//! - `collision_all`: every checked pair, no early exit (the colliding set, no depths);
//! - `collision_first`: stop at the first pair in contact;
//! - `distance`: the minimum distance with its pair and witness points, and every pair under
//!   0.05 m (the `/collision` answer with `"distances": true`); pairs that can be neither are
//!   pruned by their bounds, where coal's `computeDistances` computes every pair's distance.
//!
//! Placement of the shapes (forward kinematics of both arms) is included in every kernel.
//! Output: `#` context lines, then `rust <kernel> <median_ns> <min_ns>` (what `sweep.sh` reads).
//!
//!     cargo run --release --example collision_bench [-- --samples 200 --reps 5 --seed 42 --only KERNEL]

use std::time::Instant;

use baxter_kinematics::collision::CollisionModel;
use baxter_kinematics::collision::query::{DistanceReport, RobotState, Scene, Scratch};
use baxter_kinematics::model::{JointVector, Robot};
use rand::{Rng, SeedableRng};

fn main() {
    let (mut samples, mut reps, mut seed) = (200usize, 5usize, 42u64);
    let mut only: Option<String> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut num = || args.next().and_then(|v| v.parse::<u64>().ok()).expect("a number");
        match a.as_str() {
            "--samples" => samples = num() as usize,
            "--reps" => reps = num() as usize,
            "--seed" => seed = num(),
            "--only" => only = args.next(),
            _ => {}
        }
    }
    let t0 = Instant::now();
    let model = CollisionModel::embedded();
    let load_ms = t0.elapsed().as_secs_f64() * 1e3;
    let robot = Robot::embedded();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut draw = |limits: &[baxter_kinematics::model::JointLimit; 7]| -> JointVector {
        std::array::from_fn(|k| rng.random_range(limits[k].lower..=limits[k].upper))
    };
    let states: Vec<RobotState> = (0..samples)
        .map(|_| RobotState {
            left: draw(&robot.left.limits),
            right: draw(&robot.right.limits),
            head_pan: 0.0,
        })
        .collect();
    let scene = Scene::new(&model);
    let mut scratch = Scratch::new(&model);
    let mut hits = Vec::with_capacity(64);
    let mut report = DistanceReport::default();
    let colliding = states
        .iter()
        .filter(|s| {
            scene.update(&mut scratch, s);
            scene.in_collision(&mut scratch, 0.0)
        })
        .count();
    println!(
        "# rust collision: {} link pairs, {} configurations ({colliding} in collision), {reps} reps, model built in {load_ms:.1} ms",
        model.pairs.len(),
        samples
    );
    let mut sink = 0usize;
    let mut time = |name: &str, f: &mut dyn FnMut(&RobotState) -> usize| {
        if only.as_ref().is_some_and(|o| o != name) {
            return;
        }
        // One warm-up pass, then the timed ones.
        for s in &states {
            sink += f(s);
        }
        let mut t = Vec::with_capacity(reps);
        for _ in 0..reps {
            let start = Instant::now();
            for s in &states {
                sink += f(s);
            }
            t.push(start.elapsed().as_nanos() as f64 / samples as f64);
        }
        t.sort_by(f64::total_cmp);
        println!("rust {name} {:.1} {:.1}", t[t.len() / 2], t[0]);
    };
    time("collision_all", &mut |s| {
        scene.update(&mut scratch, s);
        scene.colliding(&mut scratch, false, &mut hits);
        hits.len()
    });
    let mut scratch2 = Scratch::new(&model);
    time("collision_first", &mut |s| {
        scene.update(&mut scratch2, s);
        scene.in_collision(&mut scratch2, 0.0) as usize
    });
    let mut scratch3 = Scratch::new(&model);
    time("distance", &mut |s| {
        scene.update(&mut scratch3, s);
        scene.distances(&mut scratch3, 0.05, &mut report);
        report.near.len()
    });
    println!("# checksum {sink}");
}
