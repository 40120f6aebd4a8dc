//! Many configurations at once: yes/no answers for a batch on every core of the current rayon
//! pool, and the workspace sampler's filter.
//!
//! Each worker takes its own [`Scratch`] (one per chunk of [`BATCH_CHUNK`] configurations), so
//! the per-configuration work is [`Scene::update`] and [`Scene::in_collision`] only: the broad
//! phase and the first contact found end the search, and nothing is allocated per
//! configuration.

use rayon::prelude::*;

use super::query::{RobotState, Scene, Scratch};
use crate::model::{JointVector, Side};

/// Configurations per parallel task (each task warms one scratch).
pub const BATCH_CHUNK: usize = 128;

/// Whether each configuration is in collision in `scene` (any checked pair closer than its
/// padding plus `clearance` \[m\]), in the order given, computed in parallel.
pub fn batch_in_collision(scene: &Scene, states: &[RobotState], clearance: f64) -> Vec<bool> {
    let mut out = vec![false; states.len()];
    batch_in_collision_into(scene, states, clearance, &mut out);
    out
}

/// [`batch_in_collision`] into `out` (`out.len() == states.len()`).
pub fn batch_in_collision_into(scene: &Scene, states: &[RobotState], clearance: f64, out: &mut [bool]) {
    assert_eq!(states.len(), out.len(), "one answer per configuration");
    out.par_chunks_mut(BATCH_CHUNK).zip(states.par_chunks(BATCH_CHUNK)).for_each(|(out, states)| {
        let mut scratch = Scratch::new(scene.model);
        for (o, s) in out.iter_mut().zip(states) {
            scene.update(&mut scratch, s);
            *o = scene.in_collision(&mut scratch, clearance);
        }
    });
}

/// A filter for [`crate::kinematics::workspace::sample_workspace_filtered`]: a sample of arm
/// `side` is kept when the robot, with that arm at the sample's joints and the rest at `state`
/// (its `side` arm ignored), is free of collision in `scene` with `clearance` \[m\] to spare.
/// Each call makes one predicate with its own scratch (one per chunk of samples).
pub fn free_sample_filter<'a>(
    scene: &'a Scene<'a>,
    state: RobotState,
    side: Side,
    clearance: f64,
) -> impl Fn() -> Box<dyn FnMut(&JointVector) -> bool + 'a> + Sync + 'a {
    move || {
        let mut scratch = Scratch::new(scene.model);
        scene.update(&mut scratch, &state);
        Box::new(move |q: &JointVector| {
            scene.update_arm(&mut scratch, side, q);
            !scene.in_collision(&mut scratch, clearance)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::CollisionModel;
    use crate::kinematics::workspace::{
        PositionChain, WorkspaceSpec, sample_joints, sample_workspace_filtered,
    };
    use crate::model::{KinematicModel, Robot};
    use rand::{Rng, SeedableRng};

    #[test]
    fn a_batch_answers_as_one_configuration_at_a_time_in_order() {
        let model = CollisionModel::embedded_shared();
        let robot = Robot::embedded();
        let scene = Scene::new(&model);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut draw = |side: Side| -> JointVector {
            let l = &robot.arm(side).limits;
            std::array::from_fn(|k| rng.random_range(l[k].lower..=l[k].upper))
        };
        let states: Vec<RobotState> = (0..3 * BATCH_CHUNK + 17)
            .map(|_| RobotState { left: draw(Side::Left), right: draw(Side::Right), head_pan: 0.0 })
            .collect();
        let mut scratch = Scratch::new(&model);
        let one_by_one: Vec<bool> = states
            .iter()
            .map(|s| {
                scene.update(&mut scratch, s);
                scene.in_collision(&mut scratch, 0.02)
            })
            .collect();
        let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
        let batch = pool.install(|| batch_in_collision(&scene, &states, 0.02));
        assert_eq!(batch, one_by_one);
        let hits = batch.iter().filter(|&&b| b).count();
        assert!(hits > 50 && hits < states.len() - 50, "{hits} of {}", states.len());
        assert!(batch_in_collision(&scene, &[], 0.0).is_empty());
    }

    #[test]
    fn the_workspace_filter_keeps_only_free_samples() {
        let model = CollisionModel::embedded_shared();
        let robot = Robot::embedded();
        let scene = Scene::new(&model);
        let arm = &robot.left;
        let spec = WorkspaceSpec {
            chain: PositionChain::new(arm.chain(KinematicModel::Urdf), None, &crate::math::Se3::identity()),
            lower: std::array::from_fn(|k| arm.limits[k].lower),
            upper: std::array::from_fn(|k| arm.limits[k].upper),
            samples: 3000,
            seed: 11,
            resolution: 0.05,
            projections: false,
            deadline: None,
        };
        let state = RobotState::default();
        let filter = free_sample_filter(&scene, state, Side::Left, 0.0);
        let ws = sample_workspace_filtered(&spec, Some(&filter)).unwrap();
        let mut scratch = Scratch::new(&model);
        let mut kept = Vec::new();
        let mut rejected = 0;
        for i in 0..spec.samples {
            let mut s = state;
            s.left = sample_joints(&spec, i);
            scene.update(&mut scratch, &s);
            if scene.in_collision(&mut scratch, 0.0) {
                rejected += 1;
            } else {
                kept.push(spec.chain.position(&s.left));
            }
        }
        assert!(rejected > 100, "{rejected}");
        assert_eq!(ws.rejected, rejected);
        assert_eq!(ws.samples, spec.samples);
        let mut bbox_min = [f64::INFINITY; 3];
        for p in &kept {
            assert!(ws.grid.contains(*p), "a free sample's voxel is occupied");
            for a in 0..3 {
                bbox_min[a] = bbox_min[a].min(p[a]);
            }
        }
        assert_eq!(ws.bbox_min, bbox_min, "the summaries are of the free samples only");
        assert!(ws.occupied_voxels <= kept.len() as u64);
    }
}
