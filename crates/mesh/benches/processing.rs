//! `cargo bench -p mesh`: the CPU cost of preparing a model, against tobj's bare parse of
//! the same file, so our overhead is a ratio: `tobj` is `tobj::load_obj` with the options
//! toonvk uses (single index, triangulated); `load` is `mesh::Mesh::load` (tobj, then
//! normals, welding, bounds, material ranges); `load_and_curvature` adds the per-vertex
//! curvature the line passes need (what `toonvk render` does before the GPU).
//!
//! Files: generated blobs of 10k, 100k and 1M triangles written as OBJ to a temporary
//! folder (no shared files needed), and the skull from `../shared/models` (or
//! `TOONVK_MODELS`) when present. Divan prints the median, mean and extremes of each.

use std::path::PathBuf;
use std::sync::OnceLock;

fn main() {
    divan::main();
}

/// The files benchmarked: (name, path).
fn files() -> &'static [(String, PathBuf)] {
    static FILES: OnceLock<Vec<(String, PathBuf)>> = OnceLock::new();
    FILES.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("toonvk-bench-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut out = Vec::new();
        for n in [10_000usize, 100_000, 1_000_000] {
            let mesh = mesh::Mesh::load(&format!("builtin:blob:{n}")).unwrap();
            let path = dir.join(format!("blob-{n}.obj"));
            std::fs::write(&path, to_obj(&mesh)).unwrap();
            out.push((format!("blob {}k", mesh.triangle_count() / 1000), path));
        }
        let models = std::env::var_os("TOONVK_MODELS")
            .map(PathBuf::from)
            .unwrap_or_else(|| {
                PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models")
            });
        let skull = models.join("skull/skull.obj");
        if skull.is_file() {
            out.push(("skull 100k".into(), skull));
        } else {
            eprintln!("skull: skipped ({} is absent)", skull.display());
        }
        out
    })
}

/// An OBJ of `mesh`: positions, normals, texture coordinates, one triangle per face.
fn to_obj(mesh: &mesh::Mesh) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    for v in &mesh.vertices {
        let [x, y, z] = v.position;
        let [a, b, c] = v.normal;
        let [u, w, _] = v.uvw;
        writeln!(s, "v {x} {y} {z}\nvn {a} {b} {c}\nvt {u} {w}").unwrap();
    }
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [t[0] + 1, t[1] + 1, t[2] + 1];
        writeln!(s, "f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}").unwrap();
    }
    s
}

fn names() -> Vec<&'static str> {
    files().iter().map(|(n, _)| n.as_str()).collect()
}

fn path(name: &str) -> &'static PathBuf {
    &files().iter().find(|(n, _)| n == name).expect("a file").1
}

#[divan::bench(args = names(), sample_count = 5, sample_size = 1)]
fn tobj(name: &str) {
    let options = tobj::LoadOptions {
        single_index: true,
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, materials) = tobj::load_obj(path(name), &options).unwrap();
    divan::black_box((models, materials.ok()));
}

#[divan::bench(args = names(), sample_count = 5, sample_size = 1)]
fn load(name: &str) {
    divan::black_box(mesh::Mesh::load(path(name).to_str().unwrap()).unwrap());
}

#[divan::bench(args = names(), sample_count = 5, sample_size = 1)]
fn load_and_curvature(name: &str) {
    let mesh = mesh::Mesh::load(path(name).to_str().unwrap()).unwrap();
    divan::black_box(mesh::curvature::compute(&mesh.vertices, &mesh.indices));
}
