//! `mesh` against the real models in `../shared/models` (skipped, with a printed reason,
//! when that folder is absent), and against small OBJ files written by the tests.

use std::path::PathBuf;

use glam::Vec3;
use mesh::{LoadOptions, Mesh, MeshError};

/// `TOONVK_MODELS`, else `../shared/models` beside the workspace.
fn models_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("TOONVK_MODELS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models")
        });
    if dir.is_dir() {
        Some(dir)
    } else if std::env::var_os("TOONVK_REQUIRE_MODELS").is_some() {
        panic!(
            "TOONVK_REQUIRE_MODELS is set but the model folder {} is absent",
            dir.display()
        );
    } else {
        println!("skipped: model folder {} is absent", dir.display());
        None
    }
}

fn load(rel: &str) -> Option<Mesh> {
    load_with(rel, &LoadOptions::default())
}

fn load_with(rel: &str, options: &LoadOptions) -> Option<Mesh> {
    let path = models_dir()?.join(rel);
    Some(Mesh::load_with(path.to_str().unwrap(), options).unwrap_or_else(|e| panic!("{e}")))
}

fn write_temp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("toonvk-mesh-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn spot_control_mesh_quads_and_pentagons_are_triangulated() {
    // A subdivision cage: its surface is smooth everywhere, so no crease angle (at the
    // default 60° its coarse faces would get hard edges).
    let smooth = LoadOptions {
        crease_degrees: 180.0,
        ..Default::default()
    };
    let Some(m) = load_with("spot_control_mesh/spot_control_mesh.obj", &smooth) else {
        return;
    };
    // 4 triangles + 160 quads (2 each) + 16 pentagons (3 each), as SOURCE.txt counts.
    assert_eq!(m.triangle_count(), 4 + 160 * 2 + 16 * 3);
    // The file has no normals: every vertex got a unit normal.
    for v in &m.vertices {
        assert!((Vec3::from(v.normal).length() - 1.0).abs() < 1e-4);
    }
    // Smooth normals point outward on this closed model: most agree with the direction
    // from the centre (a cow is not convex, so not all of them).
    let c = m.bounds.center();
    let outward = m
        .vertices
        .iter()
        .filter(|v| Vec3::from(v.normal).dot(Vec3::from(v.position) - c) > 0.0)
        .count();
    assert!(outward as f32 > 0.8 * m.vertices.len() as f32);
    // UV seams split vertices, but the welded normals agree across them.
    let mut by_pos = std::collections::HashMap::new();
    for v in &m.vertices {
        let key = v.position.map(f32::to_bits);
        let n = by_pos.entry(key).or_insert(v.normal);
        assert_eq!(
            *n, v.normal,
            "split vertex at {:?} has two normals",
            v.position
        );
    }
}

#[test]
fn cornell_box_has_one_range_per_material() {
    let Some(m) = load("cornell_box/CornellBox-Original.obj") else {
        return;
    };
    assert_eq!(m.triangle_count(), 36);
    assert_eq!(m.ranges.len(), 8, "ranges: {:?}", m.ranges);
    let total: u32 = m.ranges.iter().map(|r| r.count).sum();
    assert_eq!(total as usize, m.indices.len());
    let left = m
        .materials
        .iter()
        .find(|x| x.name == "leftWall")
        .expect("leftWall");
    assert_eq!(left.diffuse, Some([0.63, 0.065, 0.05]));
    // Ranges are contiguous and in order.
    let mut next = 0;
    for r in &m.ranges {
        assert_eq!(r.first, next);
        next += r.count;
    }
}

#[test]
fn holodeck_has_seven_materials_and_its_texture() {
    let Some(m) = load("holodeck/holodeck.obj") else {
        return;
    };
    assert_eq!(
        m.materials.len(),
        7,
        "{:?}",
        m.materials.iter().map(|x| &x.name).collect::<Vec<_>>()
    );
    assert_eq!(m.ranges.len(), 7);
    let wire = m
        .materials
        .iter()
        .find(|x| x.name == "holodeckwirefrane")
        .unwrap();
    assert!(wire.diffuse_texture.as_ref().unwrap().ends_with("wall.png"));
    // Quads and triangles: 4015 triangles by fan triangulation (SOURCE.txt), less the 3
    // whose polygon lists a corner twice.
    assert_eq!(m.triangle_count(), 4012);
}

#[test]
fn skull_is_large_and_gets_normals() {
    let Some(m) = load("skull/skull.obj") else {
        return;
    };
    assert_eq!(m.triangle_count(), 100_002);
    assert!(m
        .vertices
        .iter()
        .all(|v| (Vec3::from(v.normal).length() - 1.0).abs() < 1e-4));
}

#[test]
fn missing_file_names_the_file() {
    let e = Mesh::load("/nonexistent/model.obj").unwrap_err();
    let s = e.to_string();
    assert!(matches!(e, MeshError::Io { .. }));
    assert!(
        s.contains("/nonexistent/model.obj") && s.contains("cannot read"),
        "{s}"
    );
}

#[test]
fn bad_number_names_file_and_line() {
    let p = write_temp(
        "badnum.obj",
        "# test\nv 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n",
    );
    let s = Mesh::load(p.to_str().unwrap()).unwrap_err().to_string();
    assert!(s.contains("badnum.obj:3:"), "{s}");
    assert!(!s.contains('\n'), "one line: {s}");
}

#[test]
fn face_index_out_of_range_names_the_line() {
    let p = write_temp("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n");
    let s = Mesh::load(p.to_str().unwrap()).unwrap_err().to_string();
    assert!(s.contains("range.obj:5:") && s.contains("vertex 9"), "{s}");
}

#[test]
fn empty_mesh_is_an_error() {
    let p = write_temp("empty.obj", "# nothing here\nv 0 0 0\n");
    let e = Mesh::load(p.to_str().unwrap()).unwrap_err();
    assert!(matches!(e, MeshError::Empty { .. }), "{e}");
    assert!(e.to_string().contains("empty.obj"));
}

#[test]
fn missing_mtl_and_texture_fall_back() {
    let dir = write_temp("x.txt", "").parent().unwrap().to_owned();
    std::fs::write(
        dir.join("tex.mtl"),
        "newmtl red\nKd 1 0 0\nmap_Kd nothere.png\n",
    )
    .unwrap();
    let p = write_temp(
        "fallback.obj",
        "mtllib tex.mtl\nmtllib absent.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n",
    );
    let m = Mesh::load(p.to_str().unwrap()).unwrap();
    assert_eq!(m.triangle_count(), 1);
    assert!(m.materials.iter().all(|x| x.diffuse_texture.is_none()));
    let p = write_temp(
        "nomtl.obj",
        "mtllib absent.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n",
    );
    let m = Mesh::load(p.to_str().unwrap()).unwrap();
    assert_eq!(
        m.materials[m.ranges[0].material].diffuse_or_fallback(),
        mesh::material::FALLBACK_DIFFUSE
    );
}

/// The Cornell box has no normals and no smoothing groups: at the default crease angle
/// its walls and boxes are flat (every corner's normal is its face's normal); with the
/// crease angle at 180° they are not.
#[test]
fn cornell_box_is_flat_at_the_default_crease_angle() {
    let flatness = |m: &Mesh| {
        m.indices
            .chunks_exact(3)
            .flat_map(|t| {
                let p: Vec<Vec3> = t
                    .iter()
                    .map(|&i| Vec3::from(m.vertices[i as usize].position))
                    .collect();
                let face = (p[1] - p[0]).cross(p[2] - p[0]).normalize();
                t.iter()
                    .map(move |&i| face.dot(Vec3::from(m.vertices[i as usize].normal)))
            })
            .fold(1.0f32, f32::min)
    };
    let Some(m) = load("cornell_box/CornellBox-Original.obj") else {
        return;
    };
    assert!(flatness(&m) > 0.9999, "worst corner {}", flatness(&m));
    let smooth = LoadOptions {
        crease_degrees: 180.0,
        ..Default::default()
    };
    let m = load_with("cornell_box/CornellBox-Original.obj", &smooth).unwrap();
    assert!(flatness(&m) < 0.9, "worst corner {}", flatness(&m));
}

/// Smoothing groups decide where the file has them: two faces of one group share normals,
/// a face in group 0 (`s off`) is flat, whatever the crease angle.
#[test]
fn smoothing_groups_are_honoured() {
    // A roof: two faces at 90° in group 1, and a separate flat-shaded face in group 0.
    let p = write_temp(
        "groups.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 1\nv 1 1 1\nv 0 2 0\nv 1 2 0\nv 5 0 0\nv 6 0 0\nv 5 1 1\n\
         s 1\nf 1 2 4 3\nf 3 4 6 5\ns off\nf 7 8 9\n",
    );
    let m = Mesh::load(p.to_str().unwrap()).unwrap();
    // The ridge vertices (y = 1) are shared and their normal points straight up (+z) …
    let ridge: Vec<_> = m
        .vertices
        .iter()
        .filter(|v| v.position[1] == 1.0 && v.position[0] < 2.0)
        .collect();
    assert_eq!(
        ridge.len(),
        2,
        "ridge split although smoothing group 1 joins it"
    );
    for v in ridge {
        assert!(Vec3::from(v.normal).dot(Vec3::Z) > 0.9999, "{:?}", v.normal);
    }
    // … and the flat face's normal is its own.
    let lone = m
        .vertices
        .iter()
        .find(|v| v.position == [5.0, 0.0, 0.0])
        .unwrap();
    let face = Vec3::new(1.0, 0.0, 0.0)
        .cross(Vec3::new(0.0, 1.0, 1.0))
        .normalize();
    assert!(Vec3::from(lone.normal).dot(face) > 0.9999);
}

/// Warnings and errors that name their line, through the loader's own report.
#[test]
fn warnings_name_file_line_and_key() {
    let dir = write_temp("x.txt", "").parent().unwrap().to_owned();
    std::fs::write(
        dir.join("max.mtl"),
        "newmtl a\n\tKa 0.0000 0.0000 0.0000c\n\tKd 1 0 0\nnewmtl b\n\tKd 0 0 1\n",
    )
    .unwrap();
    let p = write_temp(
        "warn.obj",
        "\u{feff}mtllib max.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl b\nf 1 2 3\nf 1 2\nusemtl nope\nf 3 2 1\n",
    );
    let loaded = mesh::obj::load(&p, &LoadOptions::default()).unwrap();
    let w = loaded.warnings.join("\n");
    assert!(
        w.contains("max.mtl:2: Ka: '0.0000c' is not a number"),
        "{w}"
    );
    assert!(w.contains("warn.obj:7: face 'f 1 2' has 2 vertices"), "{w}");
    assert!(w.contains("warn.obj:8: usemtl 'nope'"), "{w}");
    let m = loaded.mesh;
    let b = m.materials.iter().find(|x| x.name == "b").unwrap();
    assert_eq!(b.diffuse, Some([0.0, 0.0, 1.0]));
    let a = m.materials.iter().find(|x| x.name == "a").unwrap();
    assert_eq!(
        a.diffuse,
        Some([1.0, 0.0, 0.0]),
        "one bad line lost material a"
    );
}

/// Loads `text` on a worker thread and waits for it with a deadline: a quadratic step on
/// a hostile file shows as a hang, not as a slow pass.
fn load_within_deadline(name: &str, text: String) -> Result<Mesh, String> {
    let p = write_temp(name, &text);
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(Mesh::load(p.to_str().unwrap()).map_err(|e| e.to_string()));
    });
    rx.recv_timeout(std::time::Duration::from_secs(60))
        .unwrap_or_else(|_| panic!("{name}: still loading after 60 s"))
}

/// Found by `toonvk-fuzz obj`: inputs that made loading quadratic. The same library named
/// 100,000 times (each read parsed the whole file again), and 100,000 faces on one vertex
/// (pairwise crease tests, and a per-corner fallback sum for degenerate faces).
#[test]
fn fuzzer_findings_load_in_bounded_time() {
    let square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\n";
    let libs = format!("{square}f 1 2 3\n{}", "mtllib libs.obj\n".repeat(100_000));
    assert!(load_within_deadline("libs.obj", libs).is_ok());
    let hub = format!("{square}f 1 2 3\n{}", "f 1 2 \\\n 3\n".repeat(100_000));
    assert!(load_within_deadline("hub.obj", hub).is_ok());
    let degenerate = format!(
        "{square}s 61\ns off\nf 3 2 7\n{}",
        "f 7 7 3\n".repeat(100_000)
    );
    let m = load_within_deadline("degenerate.obj", degenerate).unwrap();
    assert!(m
        .vertices
        .iter()
        .all(|v| v.normal.iter().all(|x| x.is_finite())));
}

/// `mtllib a.mtl b.mtl` reads both libraries; `usemtl` finds materials in either.
#[test]
fn one_mtllib_line_can_name_several_libraries() {
    let dir = write_temp("x.txt", "").parent().unwrap().to_owned();
    std::fs::write(dir.join("one.mtl"), "newmtl red\nKd 1 0 0\n").unwrap();
    std::fs::write(dir.join("two.mtl"), "newmtl blue\nKd 0 0 1\n").unwrap();
    let p = write_temp(
        "two_libs.obj",
        "mtllib one.mtl two.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\nusemtl blue\nf 3 2 1\n",
    );
    let loaded = mesh::obj::load(&p, &LoadOptions::default()).unwrap();
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    let names: Vec<&str> = loaded
        .mesh
        .materials
        .iter()
        .map(|m| m.name.as_str())
        .collect();
    assert_eq!(names, ["red", "blue"]);
    assert_eq!(loaded.mesh.ranges.len(), 2);
}

/// The OBJ text of `mesh` (positions and faces), with `unused` extra `v` lines no face uses.
fn obj_text(mesh: &Mesh, unused: usize) -> String {
    let mut s = String::new();
    for v in &mesh.vertices {
        let [x, y, z] = v.position;
        s += &format!("v {x} {y} {z}\n");
    }
    for _ in 0..unused {
        s += "v 0 0 0\n";
    }
    for t in mesh.indices.chunks_exact(3) {
        s += &format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    s
}

fn feature_size(mesh: &Mesh) -> f32 {
    mesh::curvature::compute_with(&mesh.vertices, &mesh.indices, &mesh.feature_sample).feature_size
}

/// rtsc's feature size is drawn from the file's vertex list, where a vertex no face uses
/// is flat (zero curvature in trimesh2): a unit sphere gets 0.01 / 1; with as many unused
/// vertices as used ones, about half the draws are zeros, the 10th percentile is 0 and the
/// size is its cap, 5 % of the bounding radius.
#[test]
fn unused_file_vertices_count_as_flat_in_the_feature_size() {
    let sphere = mesh::shapes::uv_sphere(1.0, 4000);
    let n = sphere.vertices.len();
    let plain = Mesh::load(
        write_temp("fs-sphere.obj", &obj_text(&sphere, 0))
            .to_str()
            .unwrap(),
    )
    .unwrap();
    let padded = Mesh::load(
        write_temp("fs-sphere-unused.obj", &obj_text(&sphere, n))
            .to_str()
            .unwrap(),
    )
    .unwrap();
    assert_eq!(plain.vertices.len(), padded.vertices.len());
    let (a, b) = (feature_size(&plain), feature_size(&padded));
    println!("unit sphere: feature size {a}; with {n} unused vertices {b}");
    assert!((a - 0.01).abs() < 0.0005, "{a}");
    let cap = 0.05 * padded.bounds.radius();
    assert!((b - cap).abs() < 1e-6 * cap, "{b} against the cap {cap}");
}

/// The feature sizes rtsc itself computes for the shared models (rtsc's draw over
/// trimesh2's curvatures, trimesh2 built with its 2.12 solver; scripts/compare-rtsc.sh):
/// the same 500 vertices give the same value (within 0.1 %: the curvatures agree to about
/// 1e-5 at the median, a little less at single vertices).
#[test]
fn feature_sizes_are_rtscs() {
    for (rel, rtsc) in [
        ("skull/skull.obj", 0.082_982_04f32),
        ("bunny/stanford-bunny.obj", 0.002_137_63),
    ] {
        let Some(m) = load(rel) else { return };
        let fs = feature_size(&m);
        println!("{rel}: feature size {fs} (rtsc {rtsc})");
        assert!(
            (fs / rtsc - 1.0).abs() < 1e-3,
            "{rel}: {fs} against rtsc's {rtsc}"
        );
    }
}

/// A polygon that lists a corner twice gives a triangle with two corners the same: a line
/// with no plane (its depth-bias slope is 0/0), left out; the rest of the polygon is kept.
#[test]
fn triangles_with_a_repeated_corner_are_left_out() {
    // A quad listing its second corner twice (a fan: 1 2 2, 1 2 3, 1 3 4), then a lone
    // triangle with a repeated corner, in a file with texture coordinates and one without.
    let with_uv = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n\
                   f 1/1 2/2 2/2 3/3 4/4\nf 1/1 3/3 3/3\n";
    let bare = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 2 3 4\nf 1 3 3\n";
    for (name, text) in [("repeat-uv.obj", with_uv), ("repeat.obj", bare)] {
        let m = Mesh::load(write_temp(name, text).to_str().unwrap()).unwrap();
        assert_eq!(m.indices.len(), 6, "{name}: two triangles kept");
        for t in m.indices.chunks_exact(3) {
            assert!(
                t[0] != t[1] && t[1] != t[2] && t[0] != t[2],
                "{name}: {t:?}"
            );
        }
        assert_eq!(m.ranges.iter().map(|r| r.count).sum::<u32>(), 6);
    }
    // Only such triangles: nothing to draw, the zero-area error.
    let e = Mesh::load(
        write_temp("only-repeat.obj", "v 0 0 0\nv 1 0 0\nf 1 2 2\n")
            .to_str()
            .unwrap(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("zero area"), "{e}");
}
