//! `mesh` against the real models in `../shared/models` (skipped, with a printed reason,
//! when that folder is absent), and against small OBJ files written by the tests.

use std::path::PathBuf;

use glam::Vec3;
use mesh::{Mesh, MeshError};

/// `TOONVK_MODELS`, else `../shared/models` beside the workspace.
fn models_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("TOONVK_MODELS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models")
        });
    if dir.is_dir() {
        Some(dir)
    } else {
        println!("skipped: model folder {} is absent", dir.display());
        None
    }
}

fn load(rel: &str) -> Option<Mesh> {
    let path = models_dir()?.join(rel);
    Some(Mesh::load(path.to_str().unwrap()).unwrap_or_else(|e| panic!("{e}")))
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
    let Some(m) = load("spot_control_mesh/spot_control_mesh.obj") else {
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
    // Quads and triangles: 4015 triangles by fan triangulation (SOURCE.txt).
    assert_eq!(m.triangle_count(), 4015);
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
