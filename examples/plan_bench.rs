//! `POST /plan` on benchmark scenes, over HTTP: success, median and p95 wall time per request
//! (plan + simplify + timing, as a client sees it), path length and clearance, per family.
//!
//! ```text
//! cargo run --release &                        # the server on 127.0.0.1:8080
//! cargo run --release --example plan_bench -- [--addr 127.0.0.1:8080] [--clutter 40] [--seed 1]
//!     [--mbm SCENES.json] [--limit N] [--write-clutter FILE.json] [--core] [--min-success 0.9]
//! ```
//! - `--clutter N`: N generated problems of each table-clutter family: a table and 5 to 20
//!   random boxes, spheres and cylinders in front of the robot; both arms to a joint goal, one
//!   arm (the other held) to a joint goal, one arm to a pose goal. Starts and goals are random
//!   configurations free of collision, the hands over the table.
//! - `--mbm SCENES.json`: MotionBenchMaker's Baxter bookshelf problems as
//!   `scripts/plan_scenes.py` writes them; the can a goal's fingers close around is allowed
//!   against that gripper's links (found by the collision checker at the goal).
//! - `--write-clutter FILE.json`: the both-arm clutter problems as `../bench/vamp/bench.py
//!   scenes` reads them, to time VAMP on the same scenes.
//! - `--core`: no HTTP: the planner called in-process (same stages, no JSON; both-arm joint
//!   goals only).
//! - `--min-success F`: exit 1 when a family solves less than that share.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use baxter_kinematics::api::error::Errors;
use baxter_kinematics::api::wire::AngleUnit;
use baxter_kinematics::api::wire::world::{ObjectInput, WorldInput};
use baxter_kinematics::collision::query::{Party, RobotState, Scene, Scratch};
use baxter_kinematics::collision::sweep::SweepBounds;
use baxter_kinematics::collision::{CollisionModel, untucked};
use baxter_kinematics::kinematics::fk::hand_pose;
use baxter_kinematics::kinematics::ik::numeric::SplitMix64;
use baxter_kinematics::model::{KinematicModel, Robot, Side};
use baxter_kinematics::planning::check::Checker;
use baxter_kinematics::planning::space::{Moving, Space};
use baxter_kinematics::planning::{self, PlanSettings};
use serde_json::{Value, json};

/// One benchmark problem, as `/plan` takes it.
struct Problem {
    family: String,
    body: Value,
}

fn world(model: &CollisionModel, obstacles: &Value, allowed: &[[String; 2]]) -> WorldInput {
    let obstacles: Vec<ObjectInput> = serde_json::from_value(obstacles.clone()).expect("obstacles");
    let mut errors = Errors::default();
    let w = WorldInput::validate(model, &obstacles, &[], None, allowed, AngleUnit::Rad, &mut errors);
    assert!(errors.is_empty(), "{:?}", errors.0);
    w
}

/// The pairs a grasp needs: each obstacle touching a gripper at `goal`, against every link of
/// that gripper.
fn grasp_pairs(scene: &Scene, goal: &RobotState) -> Vec<[String; 2]> {
    let mut scratch = Scratch::new(scene.model);
    scene.update(&mut scratch, goal);
    let mut hits = Vec::new();
    scene.colliding(&mut scratch, false, &mut hits);
    let mut out = Vec::new();
    for h in hits {
        let (o, l) = match (h.a, h.b) {
            (Party::Obstacle(o), Party::Link(l)) | (Party::Link(l), Party::Obstacle(o)) => (o, l),
            _ => continue,
        };
        let Some(side) = scene.model.links[l as usize].gripper_of else { continue };
        for link in scene.model.links.iter().filter(|k| k.gripper_of == Some(side)) {
            let pair = [scene.obstacles[o as usize].name.clone(), link.name.clone()];
            if !out.contains(&pair) {
                out.push(pair);
            }
        }
    }
    out
}

fn state14(q: &[f64]) -> RobotState {
    RobotState {
        left: std::array::from_fn(|k| q[k]),
        right: std::array::from_fn(|k| q[7 + k]),
        head_pan: 0.0,
    }
}

fn mbm_problems(file: &str, model: &CollisionModel) -> Vec<Problem> {
    let rows: Vec<Value> =
        serde_json::from_str(&std::fs::read_to_string(file).expect("scenes file")).expect("json");
    rows.into_iter()
        .map(|p| {
            let goal: Vec<f64> = serde_json::from_value(p["goal"].clone()).expect("goal");
            let scene0 = world(model, &p["obstacles"], &[]);
            let allowed = grasp_pairs(&scene0.scene(model).expect("scene"), &state14(&goal));
            let split =
                |q: &Value| json!({"left": q.as_array().unwrap()[..7], "right": q.as_array().unwrap()[7..]});
            Problem {
                family: p["family"].as_str().unwrap_or("mbm").to_string(),
                body: json!({"arm": "both", "start": split(&p["start"]), "goal": split(&p["goal"]),
                             "obstacles": p["obstacles"], "allowed_pairs": allowed,
                             "seed": p["index"]}),
            }
        })
        .collect()
}

/// A table in front of the robot and `n` random boxes, spheres and cylinders on it.
fn clutter_scene(rng: &mut SplitMix64) -> Value {
    let mut obstacles =
        vec![json!({"name": "table", "shape": "box", "size": {"x": 0.8, "y": 1.6, "z": 0.05},
                                    "pose": {"position": {"x": 0.9, "y": 0.0, "z": -0.25}}})];
    let n = 5 + (rng.next_f64() * 16.0) as usize;
    let mut u = |lo: f64, hi: f64| lo + rng.next_f64() * (hi - lo);
    for i in 0..n {
        let (x, y) = (u(0.6, 1.25), u(-0.75, 0.75));
        let o = match i % 3 {
            0 => {
                let (sx, sy, sz) = (u(0.04, 0.15), u(0.04, 0.15), u(0.05, 0.3));
                let yaw: f64 = u(0.0, 3.0);
                json!({"name": format!("box{i}"), "shape": "box", "size": {"x": sx, "y": sy, "z": sz},
                       "pose": {"position": {"x": x, "y": y, "z": -0.225 + sz / 2.0},
                                "orientation": {"x": 0.0, "y": 0.0, "z": (yaw / 2.0).sin(), "w": (yaw / 2.0).cos()}}})
            }
            1 => {
                let r = u(0.03, 0.08);
                json!({"name": format!("ball{i}"), "shape": "sphere", "radius": r,
                       "pose": {"position": {"x": x, "y": y, "z": -0.225 + r + u(0.0, 0.3)}}})
            }
            _ => {
                let (r, l) = (u(0.02, 0.06), u(0.08, 0.3));
                json!({"name": format!("can{i}"), "shape": "cylinder", "radius": r, "length": l,
                       "pose": {"position": {"x": x, "y": y, "z": -0.225 + l / 2.0}}})
            }
        };
        obstacles.push(o);
    }
    Value::Array(obstacles)
}

/// A random configuration of `space`, free in `checker`'s scene, with the moving hands over the
/// table (x in 0.45 … 1.3 m, z above it), or `None` after 2000 tries.
fn free_over_table<const N: usize>(
    checker: &mut Checker<'_, '_, N>,
    robot: &Robot,
    rng: &mut SplitMix64,
) -> Option<[f64; N]> {
    let space = checker.space().clone();
    for _ in 0..2000 {
        let q: [f64; N] =
            std::array::from_fn(|k| space.lower[k] + rng.next_f64() * (space.upper[k] - space.lower[k]));
        let state = space.state(&q);
        let sides: &[Side] = match space.moving {
            Moving::One(s) => {
                if s == Side::Left {
                    &[Side::Left]
                } else {
                    &[Side::Right]
                }
            }
            Moving::Both => &[Side::Left, Side::Right],
        };
        let over = sides.iter().all(|s| {
            let x = hand_pose(robot.arm(*s).chain(KinematicModel::Urdf), state.arm(*s));
            let p = x.translation;
            (0.45..1.3).contains(&p.x) && p.z > -0.1 && p.z < 0.4 && p.y.abs() < 0.9
        });
        if over && checker.free(&q) {
            return Some(q);
        }
    }
    None
}

fn pose_json(x: &baxter_kinematics::math::Se3) -> Value {
    let o = x.quaternion_xyzw();
    json!({"position": {"x": x.translation.x, "y": x.translation.y, "z": x.translation.z},
           "orientation": {"x": o[0], "y": o[1], "z": o[2], "w": o[3]}})
}

fn clutter_problems(n: usize, seed: u64, model: &CollisionModel, robot: &Robot) -> Vec<Problem> {
    let mut rng = SplitMix64::new(seed);
    let mut out = Vec::new();
    let limits = [&robot.arm(Side::Left).limits, &robot.arm(Side::Right).limits];
    let bounds = SweepBounds::new(model, 0.0);
    let mut made = [0usize; 3];
    while made.iter().any(|m| *m < n) {
        let obstacles = clutter_scene(&mut rng);
        let w = world(model, &obstacles, &[]);
        let scene = w.scene(model).expect("scene");
        let family = made.iter().position(|m| *m < n).expect("one left");
        let rest = RobotState::default();
        let problem = if family == 0 {
            let space = Space::<14>::new(Moving::Both, limits, rest, &bounds);
            let mut c = Checker::new(&scene, &space);
            let (Some(s), Some(g)) =
                (free_over_table(&mut c, robot, &mut rng), free_over_table(&mut c, robot, &mut rng))
            else {
                continue;
            };
            Problem {
                family: "clutter_both_arms".into(),
                body: json!({"arm": "both", "start": {"left": s[..7], "right": s[7..]},
                             "goal": {"left": g[..7], "right": g[7..]}, "obstacles": obstacles, "seed": made[0]}),
            }
        } else {
            let space = Space::<7>::new(Moving::One(Side::Left), limits, rest, &bounds);
            let mut c = Checker::new(&scene, &space);
            let (Some(s), Some(g)) =
                (free_over_table(&mut c, robot, &mut rng), free_over_table(&mut c, robot, &mut rng))
            else {
                continue;
            };
            let mut body = json!({"arm": "left", "start": s, "other_arm": untucked(Side::Right),
                                  "obstacles": obstacles, "seed": made[family]});
            if family == 1 {
                body["goal"] = json!(g);
            } else {
                // The hand's pose at g, in the base frame (the default frame).
                let x = hand_pose(robot.left.chain(KinematicModel::Urdf), &g);
                body["goal_pose"] = pose_json(&x);
            }
            Problem {
                family: if family == 1 { "clutter_one_arm".into() } else { "clutter_one_arm_pose".into() },
                body,
            }
        };
        made[family] += 1;
        out.push(problem);
    }
    out
}

/// One problem planned in-process: (solved, wall ms, path length, clearance).
fn core_plan(p: &Problem, model: &CollisionModel, robot: &Robot) -> (bool, f64, f64, f64) {
    let allowed: Vec<[String; 2]> =
        serde_json::from_value(p.body.get("allowed_pairs").cloned().unwrap_or(json!([]))).unwrap();
    let w = world(model, &p.body["obstacles"], &allowed);
    let scene = w.scene(model).expect("scene");
    let limits = [&robot.arm(Side::Left).limits, &robot.arm(Side::Right).limits];
    let bounds = SweepBounds::new(model, 0.0);
    if p.body["arm"] != "both" || p.body.get("goal").is_none() {
        return (false, f64::NAN, f64::NAN, f64::NAN);
    }
    let both = |v: &Value| -> [f64; 14] {
        let l: Vec<f64> = serde_json::from_value(v["left"].clone()).unwrap();
        let r: Vec<f64> = serde_json::from_value(v["right"].clone()).unwrap();
        std::array::from_fn(|k| if k < 7 { l[k] } else { r[k - 7] })
    };
    let space = Space::<14>::new(Moving::Both, limits, RobotState::default(), &bounds);
    let mut checker = Checker::new(&scene, &space);
    let (s, g) = (both(&p.body["start"]), both(&p.body["goal"]));
    let t0 = Instant::now();
    let settings = PlanSettings::new(p.body["seed"].as_u64().unwrap_or(0), Duration::from_secs(1));
    let report = planning::plan(&mut checker, &s, &[g], &settings);
    let Ok(path) = report.outcome else {
        return (false, t0.elapsed().as_secs_f64() * 1e3, f64::NAN, f64::NAN);
    };
    let proven = planning::prove_blends(&mut checker, &path, 0.1).expect("blends");
    let ms = t0.elapsed().as_secs_f64() * 1e3;
    let _ = proven;
    (true, ms, planning::space::path_length(&path), f64::NAN)
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

#[tokio::main(flavor = "current_thread")]
async fn main() {
    let mut addr = "127.0.0.1:8080".to_string();
    let (mut clutter, mut seed, mut limit) = (0usize, 1u64, usize::MAX);
    let (mut mbm, mut write_clutter, mut core) = (None, None, false);
    let mut min_success = 0.0f64;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--addr" => addr = args.next().expect("--addr HOST:PORT"),
            "--clutter" => clutter = args.next().and_then(|v| v.parse().ok()).expect("--clutter N"),
            "--seed" => seed = args.next().and_then(|v| v.parse().ok()).expect("--seed N"),
            "--limit" => limit = args.next().and_then(|v| v.parse().ok()).expect("--limit N"),
            "--mbm" => mbm = Some(args.next().expect("--mbm FILE")),
            "--write-clutter" => write_clutter = Some(args.next().expect("--write-clutter FILE")),
            "--core" => core = true,
            "--min-success" => {
                min_success = args.next().and_then(|v| v.parse().ok()).expect("--min-success F")
            }
            other => panic!("unknown argument {other}"),
        }
    }
    let robot = Robot::embedded();
    let model = CollisionModel::embedded();
    let mut problems = Vec::new();
    if clutter > 0 {
        problems.extend(clutter_problems(clutter, seed, &model, &robot));
    }
    if let Some(path) = &write_clutter {
        let rows: Vec<Value> = problems
            .iter()
            .filter(|p| p.family == "clutter_both_arms")
            .map(|p| {
                let cat = |v: &Value| {
                    let mut q: Vec<Value> = v["left"].as_array().unwrap().clone();
                    q.extend(v["right"].as_array().unwrap().iter().cloned());
                    Value::Array(q)
                };
                json!({"start": cat(&p.body["start"]), "goal": cat(&p.body["goal"]), "obstacles": p.body["obstacles"]})
            })
            .collect();
        std::fs::write(path, serde_json::to_vec(&rows).unwrap()).expect("write");
        println!("{} both-arm clutter problems written to {path}", rows.len());
    }
    if let Some(file) = &mbm {
        let mut by_family: BTreeMap<String, usize> = BTreeMap::new();
        for p in mbm_problems(file, &model) {
            let n = by_family.entry(p.family.clone()).or_default();
            if *n < limit {
                *n += 1;
                problems.push(p);
            }
        }
    }
    let client = reqwest::Client::new();
    let url = format!("http://{addr}/plan");
    let mut rows: BTreeMap<String, Vec<(bool, f64, f64, f64)>> = BTreeMap::new();
    let mut failures = 0;
    for p in &problems {
        let row = if core {
            core_plan(p, &model, &robot)
        } else {
            let t0 = Instant::now();
            let res = client.post(&url).json(&p.body).send().await.expect("is the server running? (--addr)");
            let status = res.status();
            let v: Value = res.json().await.expect("json");
            let ms = t0.elapsed().as_secs_f64() * 1e3;
            if status != 200 {
                failures += 1;
                eprintln!("{}: {status}: {v}", p.family);
                continue;
            }
            let solved = v["status"] == "solved";
            if !solved && std::env::var_os("PLAN_BENCH_VERBOSE").is_some() {
                eprintln!("{}: {}", p.family, v["status"]);
            }
            (
                solved,
                ms,
                v["path_length"].as_f64().unwrap_or(f64::NAN),
                v["clearance"].as_f64().unwrap_or(f64::NAN),
            )
        };
        rows.entry(p.family.clone()).or_default().push(row);
    }
    println!("| family | solved | median ms | p95 ms | path length (rad, median) | clearance (m, median) |");
    println!("| --- | ---: | ---: | ---: | ---: | ---: |");
    for (fam, r) in &rows {
        let mut t: Vec<f64> = r.iter().map(|x| x.1).collect();
        t.sort_by(f64::total_cmp);
        let med = |i: usize| {
            let mut v: Vec<f64> =
                r.iter().filter(|x| x.0).map(|x| [x.1, x.2, x.3][i]).filter(|x| x.is_finite()).collect();
            v.sort_by(f64::total_cmp);
            percentile(&v, 0.5)
        };
        println!(
            "| {fam} | {}/{} | {:.1} | {:.1} | {:.2} | {:.3} |",
            r.iter().filter(|x| x.0).count(),
            r.len(),
            percentile(&t, 0.5),
            percentile(&t, 0.95),
            med(1),
            med(2)
        );
    }
    if failures > 0 {
        eprintln!("{failures} requests refused (see above)");
        std::process::exit(1);
    }
    for (fam, r) in &rows {
        let share = r.iter().filter(|x| x.0).count() as f64 / r.len().max(1) as f64;
        if share < min_success {
            eprintln!("{fam}: solved {:.0} % < --min-success {:.0} %", 100.0 * share, 100.0 * min_success);
            std::process::exit(1);
        }
    }
}
