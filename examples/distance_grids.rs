//! Makes the stored signed-distance grids of the embedded torso and pedestal meshes
//! (`src/collision/grid.rs`), in `assets/baxter_description/distance_grid/`:
//!
//!     cargo run --release --example distance_grids
//!
//! Each grid is tagged with the hash of the mesh's triangles in the base frame; a model whose
//! meshes differ (another URDF, another pose) finds no stored grid and uses the exact test alone.

use baxter_kinematics::collision::CollisionModel;
use baxter_kinematics::collision::grid::DistanceGrid;

fn main() {
    let model = CollisionModel::embedded();
    let dir =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/baxter_description/distance_grid");
    for (l, mesh) in model.solid_meshes.iter().enumerate() {
        let Some(mesh) = mesh else { continue };
        let name = &model.links[l].name;
        let t = std::time::Instant::now();
        let grid = DistanceGrid::compute(&mesh.trimesh, |p| mesh.contains(p));
        let path = dir.join(format!("{name}.grid"));
        let bytes = grid.to_bytes();
        std::fs::write(&path, &bytes).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        println!("{name}: {:?} nodes in {:.2?}, {} bytes", grid.dims(), t.elapsed(), bytes.len());
    }
}
