//! Criterion benchmarks of the stages of a batch `POST /fk` answer on one thread, for a body of
//! 10,000 configurations inside the left arm's joint limits written with six decimals (the body
//! `scripts/load.sh` sends): JSON parse (the batch reader, and serde alone), validation, FK and pose conversion, JSON output, and all
//! of them in a row. Throughput is in configurations.
//!
//! `single_fk`: one configuration, parse (the plain reader, and serde alone) and the whole request
//! (as `api::dispatch` runs it; `request_serde` with an option, so serde reads it).
//!
//!     cargo bench --bench batch_fk

use std::hint::black_box;

use baxter_kinematics::api::extract::parse_json;
use baxter_kinematics::api::fk::{FkRequest, fk_result, parse_fk_request, write_fk_result};
use baxter_kinematics::api::wire::AngleUnit;
use baxter_kinematics::math::Se3;
use baxter_kinematics::model::{JointVector, KinematicModel, Robot};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rand::{Rng, SeedableRng};

const BATCH: usize = 10_000;

fn body(robot: &Robot) -> Vec<u8> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let configs: Vec<String> = (0..BATCH)
        .map(|_| {
            let q: Vec<String> = robot
                .left
                .limits
                .iter()
                .map(|l| format!("{:.6}", rng.random_range(l.lower + 0.01..l.upper - 0.01)))
                .collect();
            format!("[{}]", q.join(","))
        })
        .collect();
    format!("{{\"configurations\":[{}]}}", configs.join(",")).into_bytes()
}

fn batch_fk(c: &mut Criterion) {
    let robot = Robot::embedded();
    let arm = &robot.left;
    let chain = *arm.chain(KinematicModel::Urdf);
    let x_frame_base = Se3::identity();
    let body = body(&robot);
    let unit = AngleUnit::Rad;
    let validate = |req: &FkRequest| -> Vec<JointVector> {
        let items = req.configurations.as_ref().expect("a batch");
        items.iter().map(|j| j.positions(String::new, arm, unit, true).expect("inside the limits")).collect()
    };
    let req: FkRequest = parse_json(&body).expect("a valid body");
    let configs = validate(&req);
    let results: Vec<_> =
        configs.iter().map(|q| fk_result(&chain, &x_frame_base, q, None, false, unit)).collect();

    let mut g = c.benchmark_group("batch_fk");
    g.throughput(Throughput::Elements(BATCH as u64));
    g.sample_size(30);
    g.bench_function("parse", |b| b.iter(|| black_box(parse_fk_request(black_box(&body), BATCH).unwrap())));
    g.bench_function("parse_serde", |b| {
        b.iter(|| black_box(parse_json::<FkRequest>(black_box(&body)).unwrap()))
    });
    g.bench_function("validate", |b| b.iter(|| black_box(validate(black_box(&req)))));
    g.bench_function("pose", |b| {
        b.iter(|| {
            for q in &configs {
                black_box(fk_result(&chain, &x_frame_base, black_box(q), None, false, unit));
            }
        })
    });
    let mut out = Vec::with_capacity(BATCH * 512);
    g.bench_function("write", |b| {
        b.iter(|| {
            out.clear();
            for r in &results {
                write_fk_result(&mut out, r).unwrap();
            }
            black_box(out.len())
        })
    });
    g.bench_function("all", |b| {
        b.iter(|| {
            let req = parse_fk_request(black_box(&body), BATCH).unwrap();
            let configs = validate(&req);
            let mut out = Vec::with_capacity(BATCH * 512);
            for q in &configs {
                write_fk_result(&mut out, &fk_result(&chain, &x_frame_base, q, None, false, unit)).unwrap();
            }
            black_box(out.len())
        })
    });
    g.finish();
}

/// One configuration, the request most clients send: the whole request as `POST /fk` runs it
/// (parse, validate, answer) without the HTTP stack, and its parse alone.
fn single_fk(c: &mut Criterion) {
    use baxter_kinematics::api::{AppState, ServiceLimits, dispatch, endpoint::Op};
    let state = AppState::new(Robot::embedded(), ServiceLimits::default());
    let body = br#"{"joints": [0.1, -0.5, 0.2, 1.2, -0.3, 0.8, 0.4]}"#;
    let mut g = c.benchmark_group("single_fk");
    g.bench_function("parse", |b| b.iter(|| black_box(parse_fk_request(black_box(body), BATCH).unwrap())));
    g.bench_function("parse_serde", |b| {
        b.iter(|| black_box(parse_json::<FkRequest>(black_box(body)).unwrap()))
    });
    g.bench_function("request", |b| b.iter(|| black_box(dispatch(&state, Op::Fk, black_box(body)))));
    // The same request with an option, which the plain reader leaves to serde.
    let framed = br#"{"joints": [0.1, -0.5, 0.2, 1.2, -0.3, 0.8, 0.4], "frame": "base"}"#;
    g.bench_function("request_serde", |b| b.iter(|| black_box(dispatch(&state, Op::Fk, black_box(framed)))));
    g.finish();
}

criterion_group!(benches, batch_fk, single_fk);
criterion_main!(benches);
