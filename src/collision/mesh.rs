//! Collision meshes: reading them (COLLADA, STL, OBJ through `mesh-loader`), resolving a URDF
//! mesh path, and turning a mesh into the convex pieces the checker works with.
//!
//! A triangle mesh is a surface: a link wholly inside it touches no triangle. The checker takes a
//! mesh of a static link as solid: a shape is in contact when it touches a triangle (exact, as
//! coal does) or when its centre is inside the closed mesh (so the whole shape is inside). An
//! approximate convex decomposition (V-HACD, `parry3d`'s implementation) serves as the mesh's
//! broad phase: its pieces cover the solid, so a shape clear of every piece is clear of the mesh.
//! The pieces alone are not the answer: measured on the Baxter torso, their hulls reach up to
//! 45 mm beyond its surface. The decomposition of the two embedded meshes takes about a second
//! in a release build; it is computed once, offline, by `examples/convex_decompose.rs` and
//! embedded as a small text file of hull vertices (`assets/baxter_description/decomposition/*.hulls`, each
//! tagged with the FNV-1a hash of the mesh it came from). A mesh loaded with `--urdf` or
//! `--mesh-dir` whose bytes match an embedded hash uses the embedded pieces; any other is
//! decomposed at start-up.

use std::path::{Path, PathBuf};

use parry3d_f64::math::Vector;
use parry3d_f64::transformation::vhacd::{VHACD, VHACDParameters};

/// A triangle mesh in its own frame \[m\].
#[derive(Clone, Debug, Default)]
pub struct TriMesh {
    /// Vertex positions \[m\].
    pub vertices: Vec<[f64; 3]>,
    /// Triangles, as indices into `vertices`.
    pub triangles: Vec<[u32; 3]>,
}

/// A convex decomposition: every piece as the vertices of its convex hull \[m\], in the mesh frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Decomposition {
    /// Hull vertices of each piece.
    pub hulls: Vec<Vec<[f64; 3]>>,
}

pub use crate::math::hash::fnv1a64;

/// Reads a mesh file's bytes; `name` (the file name) chooses the format by its extension. Every
/// sub-mesh is merged; `scale` multiplies the coordinates (URDF `<mesh scale>`).
pub fn parse_mesh(bytes: &[u8], name: &str, scale: [f64; 3]) -> Result<TriMesh, String> {
    let loader = mesh_loader::Loader::default().merge_meshes(true);
    let scene =
        loader.load_from_slice(bytes, name).map_err(|e| format!("cannot read the mesh {name}: {e}"))?;
    let mut mesh = TriMesh::default();
    for m in &scene.meshes {
        let base = mesh.vertices.len() as u32;
        mesh.vertices.extend(
            m.vertices
                .iter()
                .map(|v| [v[0] as f64 * scale[0], v[1] as f64 * scale[1], v[2] as f64 * scale[2]]),
        );
        for f in &m.faces {
            if f.iter().any(|&i| i as usize >= m.vertices.len()) {
                return Err(format!("the mesh {name} has a face with a vertex index out of range"));
            }
            mesh.triangles.push([f[0] + base, f[1] + base, f[2] + base]);
        }
    }
    if mesh.triangles.is_empty() {
        return Err(format!("the mesh {name} has no triangles"));
    }
    if !mesh.vertices.iter().flatten().all(|v| v.is_finite()) {
        return Err(format!("the mesh {name} has a non-finite vertex"));
    }
    Ok(mesh)
}

/// The V-HACD settings of every decomposition (embedded or made at start-up).
pub fn vhacd_parameters() -> VHACDParameters {
    VHACDParameters { resolution: 64, concavity: 0.002, max_convex_hulls: 64, ..VHACDParameters::default() }
}

/// The convex pieces of a mesh: V-HACD's exact hulls of each part's triangles (which cover the
/// whole surface) and the hulls of its voxel parts (which cover the interior too, the inside of a
/// thick mesh having no triangles). Their union contains the solid, so a shape's distance to the
/// union is a lower bound of its distance to the mesh: the pieces are the broad phase of a mesh,
/// whose exact answer comes from its triangles.
pub fn decompose(mesh: &TriMesh) -> Decomposition {
    let points: Vec<Vector> = mesh.vertices.iter().map(|v| Vector::new(v[0], v[1], v[2])).collect();
    let vhacd = VHACD::decompose(&vhacd_parameters(), &points, &mesh.triangles, true);
    let exact = vhacd.compute_exact_convex_hulls(&points, &mesh.triangles).into_iter().map(|(v, _)| v);
    let voxels = vhacd.compute_convex_hulls(1).into_iter().map(|(v, _)| v);
    let mut hulls: Vec<Vec<[f64; 3]>> = exact
        .chain(voxels)
        .filter(|v| v.len() >= 4)
        .map(|v| v.iter().map(|p| [p.x, p.y, p.z]).collect())
        .collect();
    hulls.extend(interior_cells(mesh, &hulls, POCKET_CELL));
    Decomposition { hulls }
}

/// Side of the cubes that fill the interior pockets the V-HACD hulls leave \[m\].
pub const POCKET_CELL: f64 = 0.02;

/// Cubes of side `cell` over every grid cell with a sampled point (its centre or a corner) inside
/// the mesh but in no hull: V-HACD's voxel fill leaks through a mesh that is not watertight and
/// leaves such pockets (about 1 % of the Baxter torso's volume, up to 80 mm deep).
fn interior_cells(mesh: &TriMesh, hulls: &[Vec<[f64; 3]>], cell: f64) -> Vec<Vec<[f64; 3]>> {
    use parry3d_f64::query::PointQuery;
    use parry3d_f64::shape::ConvexPolyhedron;
    let verts: Vec<Vector> = mesh.vertices.iter().map(|v| Vector::new(v[0], v[1], v[2])).collect();
    let Ok(tm) = parry3d_f64::shape::TriMesh::new(verts, mesh.triangles.clone()) else { return Vec::new() };
    let polys: Vec<ConvexPolyhedron> = hulls
        .iter()
        .filter_map(|h| {
            ConvexPolyhedron::from_convex_hull(
                &h.iter().map(|p| Vector::new(p[0], p[1], p[2])).collect::<Vec<_>>(),
            )
        })
        .collect();
    let inside = |p: Vector| {
        let q = [p.x, p.y, p.z];
        super::narrow::RAY_DIRECTIONS.iter().filter(|d| super::narrow::ray_parity(&tm, &q, d)).count() >= 2
    };
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for v in &mesh.vertices {
        for i in 0..3 {
            lo[i] = lo[i].min(v[i]);
            hi[i] = hi[i].max(v[i]);
        }
    }
    let n: [usize; 3] = std::array::from_fn(|i| ((hi[i] - lo[i]) / cell).ceil() as usize);
    let mut out = Vec::new();
    for ix in 0..n[0] {
        for iy in 0..n[1] {
            for iz in 0..n[2] {
                let c0 = [lo[0] + ix as f64 * cell, lo[1] + iy as f64 * cell, lo[2] + iz as f64 * cell];
                let samples = (0..9).map(|k| {
                    if k == 8 {
                        Vector::new(c0[0] + 0.5 * cell, c0[1] + 0.5 * cell, c0[2] + 0.5 * cell)
                    } else {
                        let f = |b: usize| if k & b != 0 { cell } else { 0.0 };
                        Vector::new(c0[0] + f(1), c0[1] + f(2), c0[2] + f(4))
                    }
                });
                let pocket = samples
                    .into_iter()
                    .any(|p| inside(p) && !polys.iter().any(|h| h.contains_local_point(p)));
                if pocket {
                    let e = 1e-3;
                    out.push(
                        (0..8)
                            .map(|k| {
                                let f = |b: usize| if k & b != 0 { cell + e } else { -e };
                                [c0[0] + f(1), c0[1] + f(2), c0[2] + f(4)]
                            })
                            .collect(),
                    );
                }
            }
        }
    }
    out
}

/// The text form of a stored decomposition: a header line with the mesh hash, then one line
/// `hull N` per piece followed by its N vertices, `x y z` in metres.
pub fn write_hulls(dec: &Decomposition, mesh_hash: u64) -> String {
    use std::fmt::Write;
    let mut s =
        format!("# convex decomposition (V-HACD) of a collision mesh\nmesh_fnv1a64 {mesh_hash:016x}\n");
    for h in &dec.hulls {
        let _ = writeln!(s, "hull {}", h.len());
        for p in h {
            let _ = writeln!(s, "{:?} {:?} {:?}", p[0], p[1], p[2]);
        }
    }
    s
}

/// Reads [`write_hulls`]' text: the mesh hash and the pieces.
pub fn read_hulls(text: &str) -> Result<(u64, Decomposition), String> {
    let mut lines = text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty());
    let hash = lines
        .next()
        .and_then(|l| l.strip_prefix("mesh_fnv1a64 "))
        .and_then(|h| u64::from_str_radix(h.trim(), 16).ok())
        .ok_or("a hull file starts with 'mesh_fnv1a64 <hex>'")?;
    let mut dec = Decomposition::default();
    while let Some(line) = lines.next() {
        let n: usize = line
            .strip_prefix("hull ")
            .and_then(|n| n.trim().parse().ok())
            .ok_or_else(|| format!("expected 'hull N', found '{line}'"))?;
        let mut hull = Vec::with_capacity(n);
        for _ in 0..n {
            let l = lines.next().ok_or("a hull file ends inside a hull")?;
            let v: Vec<f64> = l.split_whitespace().filter_map(|t| t.parse().ok()).collect();
            if v.len() != 3 || !v.iter().all(|x| x.is_finite()) {
                return Err(format!("bad hull vertex '{l}'"));
            }
            hull.push([v[0], v[1], v[2]]);
        }
        dec.hulls.push(hull);
    }
    Ok((hash, dec))
}

/// The embedded meshes and their stored decompositions: (path under `baxter_description/`,
/// mesh bytes, hull file).
pub const EMBEDDED_MESHES: [(&str, &[u8], &str); 2] = [
    (
        "meshes/torso/base_link_collision.DAE",
        include_bytes!("../../assets/baxter_description/meshes/torso/base_link_collision.DAE"),
        include_str!("../../assets/baxter_description/decomposition/base_link_collision.hulls"),
    ),
    (
        "meshes/base/pedestal_link_collision.DAE",
        include_bytes!("../../assets/baxter_description/meshes/base/pedestal_link_collision.DAE"),
        include_str!("../../assets/baxter_description/decomposition/pedestal_link_collision.hulls"),
    ),
];

/// The stored decomposition of mesh bytes, if they are one of the embedded meshes.
pub fn stored_decomposition(bytes: &[u8]) -> Option<Decomposition> {
    let hash = fnv1a64(bytes);
    EMBEDDED_MESHES.iter().find_map(|(_, _, hulls)| match read_hulls(hulls) {
        Ok((h, dec)) if h == hash => Some(dec),
        _ => None,
    })
}

/// The candidate files for a URDF mesh `filename`, most specific first: a `package://pkg/a/b/f`
/// URI tries `dir/pkg/a/b/f`, `dir/a/b/f`, `dir/b/f` and `dir/f`; a `file://` URI or an absolute
/// path is itself; a relative path is `dir/path`.
pub fn candidate_paths(filename: &str, dir: &Path) -> Vec<PathBuf> {
    if let Some(rest) = filename.strip_prefix("package://") {
        let parts: Vec<&str> = rest.split('/').filter(|p| !p.is_empty()).collect();
        (0..parts.len()).map(|i| parts[i..].iter().fold(dir.to_path_buf(), |p, s| p.join(s))).collect()
    } else if let Some(rest) = filename.strip_prefix("file://") {
        vec![PathBuf::from(rest)]
    } else {
        let p = Path::new(filename);
        if p.is_absolute() { vec![p.to_path_buf()] } else { vec![dir.join(p)] }
    }
}

/// Where the meshes of a URDF come from.
#[derive(Clone, Debug)]
pub enum MeshSource {
    /// The meshes embedded in the binary (the Baxter torso and pedestal collision meshes).
    Embedded,
    /// Files under this folder (`--mesh-dir`, or the URDF's own folder).
    Dir(PathBuf),
}

/// Reads the mesh a URDF names: its bytes and the path (or embedded name) it was found at. A
/// missing or unreadable file is an error naming the path.
pub fn read_mesh_bytes(filename: &str, source: &MeshSource) -> Result<(Vec<u8>, String), String> {
    match source {
        MeshSource::Embedded => {
            let candidates = candidate_paths(filename, Path::new(""));
            for c in &candidates {
                let c = c.to_string_lossy().replace('\\', "/");
                if let Some((name, bytes, _)) = EMBEDDED_MESHES.iter().find(|(n, _, _)| *n == c) {
                    return Ok((bytes.to_vec(), format!("embedded:{name}")));
                }
            }
            Err(format!("the mesh '{filename}' is not embedded; give --mesh-dir"))
        }
        MeshSource::Dir(dir) => {
            let candidates = candidate_paths(filename, dir);
            let found = candidates.iter().find(|c| c.is_file());
            let Some(path) = found else {
                let first = candidates.last().map(|p| p.display().to_string()).unwrap_or_default();
                return Err(format!("the mesh '{filename}' is missing: no file at {first}"));
            };
            std::fs::read(path)
                .map(|b| (b, path.display().to_string()))
                .map_err(|e| format!("cannot read the mesh {}: {e}", path.display()))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn package_uris_resolve_by_suffix() {
        let c = candidate_paths("package://pkg/robots/meshes/a.DAE", Path::new("/m"));
        assert_eq!(
            c,
            ["/m/pkg/robots/meshes/a.DAE", "/m/robots/meshes/a.DAE", "/m/meshes/a.DAE", "/m/a.DAE"]
                .map(PathBuf::from)
        );
        assert_eq!(candidate_paths("meshes/a.stl", Path::new("/u")), vec![PathBuf::from("/u/meshes/a.stl")]);
        assert_eq!(candidate_paths("/abs/a.stl", Path::new("/u")), vec![PathBuf::from("/abs/a.stl")]);
    }

    #[test]
    fn hull_files_round_trip_and_match_their_meshes() {
        for (name, bytes, hulls) in EMBEDDED_MESHES {
            let (hash, dec) = read_hulls(hulls).unwrap();
            assert_eq!(hash, fnv1a64(bytes), "{name}: the stored decomposition is of another mesh");
            assert!(!dec.hulls.is_empty());
            assert_eq!(read_hulls(&write_hulls(&dec, hash)).unwrap(), (hash, dec.clone()));
            assert_eq!(stored_decomposition(bytes), Some(dec));
        }
        assert!(read_hulls("mesh_fnv1a64 12\nhull 2\n0 0 0\n").is_err());
    }

    #[test]
    fn embedded_meshes_parse() {
        for (name, bytes, _) in EMBEDDED_MESHES {
            let m = parse_mesh(bytes, name, [1.0; 3]).unwrap();
            assert!(m.triangles.len() > 100, "{name}");
        }
        assert!(parse_mesh(b"not a mesh", "x.DAE", [1.0; 3]).is_err());
    }
}
