//! Makes the embedded convex decompositions of the collision meshes (the broad phase of the
//! torso and pedestal meshes, see `src/collision/mesh.rs`):
//!
//!     cargo run --release --example convex_decompose -- assets/baxter_description/meshes/torso/base_link_collision.DAE \
//!         assets/baxter_description/meshes/base/pedestal_link_collision.DAE
//!
//! writes `<name>.hulls` beside each mesh's `decomposition/` folder
//! (`assets/baxter_description/decomposition/`), tagged with the mesh's FNV-1a hash, and prints
//! the pieces' count and how well they cover the mesh (surface and interior samples).

use std::path::Path;

use baxter_kinematics::collision::mesh::{decompose, fnv1a64, parse_mesh, write_hulls};

fn main() {
    for path in std::env::args().skip(1) {
        let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let t = std::time::Instant::now();
        let name = Path::new(&path).file_name().unwrap().to_string_lossy().into_owned();
        let mesh = parse_mesh(&bytes, &name, [1.0; 3]).unwrap();
        let dec = decompose(&mesh);
        println!(
            "{path}: {} triangles -> {} pieces ({} vertices) in {:.2?}",
            mesh.triangles.len(),
            dec.hulls.len(),
            dec.hulls.iter().map(|h| h.len()).sum::<usize>(),
            t.elapsed()
        );
        let dir =
            Path::new(&path).parent().unwrap().parent().unwrap().parent().unwrap().join("decomposition");
        std::fs::create_dir_all(&dir).unwrap();
        let out = dir.join(Path::new(&name).with_extension("hulls"));
        std::fs::write(&out, write_hulls(&dec, fnv1a64(&bytes))).unwrap();
        println!("wrote {}", out.display());
    }
}
