//! Kernel inputs drawn as Pinocchio's benchmark draws them, shared by the dynamics benchmark and
//! the `kernel_bench` example: q uniform inside the joint limits \[rad\], v in ±2 rad/s, a in
//! ±5 rad/s², τ in ±10 N·m.

use baxter_kinematics::model::{Arm, JointVector, N_JOINTS};
use rand::{Rng, SeedableRng};

/// One batch of inputs, index `i` of every vector belonging together.
pub struct Inputs {
    /// Joint positions \[rad\].
    pub q: Vec<JointVector>,
    /// Joint velocities \[rad/s\].
    pub v: Vec<JointVector>,
    /// Joint accelerations \[rad/s²\].
    pub a: Vec<JointVector>,
    /// Joint torques \[N·m\].
    pub tau: Vec<JointVector>,
}

/// `samples` inputs for `arm` from the ChaCha8 stream of `seed`.
pub fn draw_inputs(arm: &Arm, samples: usize, seed: u64) -> Inputs {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut draw = |lo: f64, hi: f64| -> JointVector { std::array::from_fn(|_| rng.random_range(lo..hi)) };
    let mut out = Inputs { q: vec![], v: vec![], a: vec![], tau: vec![] };
    for _ in 0..samples {
        let mut q = draw(0.0, 1.0);
        for k in 0..N_JOINTS {
            q[k] = arm.limits[k].lower + q[k] * (arm.limits[k].upper - arm.limits[k].lower);
        }
        out.q.push(q);
        out.v.push(draw(-2.0, 2.0));
        out.a.push(draw(-5.0, 5.0));
        out.tau.push(draw(-10.0, 10.0));
    }
    out
}
