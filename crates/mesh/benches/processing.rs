//! `cargo bench -p mesh`: CPU cost of preparing a model for the renderer — generating or
//! loading it (with normals) and computing per-vertex curvature — at 10k to 1M triangles.
//! Medians of several runs; `TOONVK_MODELS` or `../shared/models` adds the skull.

use std::time::Instant;

fn median_ms(runs: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn report(name: &str, mesh: &mesh::Mesh, load_ms: f64) {
    let curv_ms = median_ms(5, || {
        std::hint::black_box(mesh::curvature::compute(&mesh.vertices, &mesh.indices));
    });
    println!(
        "{name:<28} {:>9} triangles   load/generate {load_ms:9.1} ms   curvature {curv_ms:9.1} ms   ({:.2} µs per triangle)",
        mesh.triangle_count(),
        curv_ms * 1e3 / mesh.triangle_count() as f64
    );
}

fn main() {
    println!("mesh processing (median of 5 runs)");
    for tris in [10_000usize, 100_000, 1_000_000] {
        let spec = format!("builtin:blob:{tris}");
        let load = median_ms(5, || {
            std::hint::black_box(mesh::Mesh::load(&spec).unwrap());
        });
        report(&spec, &mesh::Mesh::load(&spec).unwrap(), load);
    }
    let dir = std::env::var_os("TOONVK_MODELS")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| {
            std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models")
        });
    let skull = dir.join("skull/skull.obj");
    if skull.is_file() {
        let path = skull.to_string_lossy().into_owned();
        let load = median_ms(5, || {
            std::hint::black_box(mesh::Mesh::load(&path).unwrap());
        });
        report("skull.obj", &mesh::Mesh::load(&path).unwrap(), load);
    } else {
        println!("skull.obj: skipped ({} is absent)", skull.display());
    }
}
