//! Wavefront OBJ + MTL loading through tobj.
//!
//! Polygons are triangulated (fan), each (position, texcoord, normal) triple becomes one
//! vertex (single index), faces are grouped by material into index ranges, and vertices
//! without a normal get a smooth one. A missing MTL or texture is a warning and the
//! fallback colour; a file that does not parse is an error naming the file and, where it
//! can be found, the line.

use std::path::{Path, PathBuf};

use crate::error::MeshError;
use crate::material::Material;
use crate::normals::fill_missing_normals;
use crate::vertex::Vertex;
use crate::{Bounds, MaterialRange, Mesh};

/// Loads an OBJ file and its materials.
pub fn load_obj(path: &Path) -> Result<Mesh, MeshError> {
    // Read it ourselves first: a clear I/O error beats tobj's "open file failed".
    let text = std::fs::read(path).map_err(|source| MeshError::Io {
        path: path.to_owned(),
        source,
    })?;
    let options = tobj::LoadOptions {
        single_index: true,
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
    };
    let dir = path.parent().map(Path::to_owned).unwrap_or_default();
    let (models, materials) = tobj::load_obj_buf(&mut text.as_slice(), &options, |mtl| {
        let full = dir.join(mtl);
        // One unreadable library must not lose the others' materials: warn and go on.
        Ok(tobj::load_mtl(&full).unwrap_or_else(|e| {
            log::warn!(
                "{}: material library {} could not be loaded ({e}); its materials use the fallback colour",
                path.display(),
                full.display()
            );
            Default::default()
        }))
    })
    .map_err(|e| {
        let (line, what) = crate::obj::diagnose::locate(&text, e);
        MeshError::Parse {
            path: path.to_owned(),
            line,
            what,
        }
    })?;
    let materials = match materials {
        Ok(m) => m,
        Err(e) => {
            log::warn!(
                "{}: material library could not be loaded ({e}); using the fallback colour",
                path.display()
            );
            Vec::new()
        }
    };
    let mut out_materials: Vec<Material> = materials
        .iter()
        .map(|m| convert_material(m, &dir, path))
        .collect();

    // Group faces by material: one range per material, in material order.
    let fallback = out_materials.len();
    let mut per_material: Vec<Vec<(usize, &tobj::Mesh)>> = vec![Vec::new(); fallback + 1];
    for (k, model) in models.iter().enumerate() {
        let m = model
            .mesh
            .material_id
            .filter(|&id| id < fallback)
            .unwrap_or(fallback);
        if model.mesh.material_id.is_some_and(|id| id >= fallback) {
            log::warn!(
                "{}: object '{}' uses an undefined material; using the fallback colour",
                path.display(),
                model.name
            );
        }
        per_material[m].push((k, &model.mesh));
    }
    if !per_material[fallback].is_empty() {
        out_materials.push(Material {
            name: "(no material)".into(),
            diffuse: None,
            specular: None,
            shininess: None,
            diffuse_texture: None,
        });
    }

    let mut vertices = Vec::new();
    let mut missing_normal = Vec::new();
    let mut indices = Vec::new();
    let mut ranges = Vec::new();
    for (material, meshes) in per_material.iter().enumerate() {
        let first = indices.len() as u32;
        for (_, mesh) in meshes {
            let base = vertices.len() as u32;
            let n = mesh.positions.len() / 3;
            let has_normals = mesh.normals.len() == mesh.positions.len();
            let has_uv = mesh.texcoords.len() / 2 == n;
            for i in 0..n {
                let p = &mesh.positions[3 * i..3 * i + 3];
                let normal = if has_normals {
                    let q = &mesh.normals[3 * i..3 * i + 3];
                    [q[0], q[1], q[2]]
                } else {
                    [0.0; 3]
                };
                let uv = if has_uv {
                    [mesh.texcoords[2 * i], mesh.texcoords[2 * i + 1], 0.0]
                } else {
                    [0.0; 3]
                };
                vertices.push(Vertex {
                    position: [p[0], p[1], p[2]],
                    normal,
                    uvw: uv,
                });
                // A zero-length normal in the file counts as missing.
                let ok = has_normals && normal.iter().any(|c| *c != 0.0);
                missing_normal.push(!ok);
            }
            indices.extend(mesh.indices.iter().map(|&i| base + i));
        }
        let count = indices.len() as u32 - first;
        if count > 0 {
            ranges.push(MaterialRange {
                material,
                first,
                count,
            });
        }
    }
    if indices.is_empty() {
        return Err(MeshError::Empty {
            path: path.to_owned(),
        });
    }
    fill_missing_normals(&mut vertices, &indices, &missing_normal);
    for v in &mut vertices {
        let n = glam::Vec3::from(v.normal).normalize_or(glam::Vec3::Z);
        v.normal = n.into();
    }
    // Bounds over the vertices faces use (files can carry unused vertices).
    let bounds = Bounds::of(indices.iter().map(|&i| vertices[i as usize].position));
    Ok(Mesh {
        name: path.display().to_string(),
        vertices,
        indices,
        materials: out_materials,
        ranges,
        bounds,
    })
}

fn convert_material(m: &tobj::Material, dir: &Path, obj: &Path) -> Material {
    let diffuse_texture = m.diffuse_texture.as_deref().and_then(|t| {
        let full: PathBuf = dir.join(texture_file(t));
        if full.is_file() {
            Some(full)
        } else {
            log::warn!(
                "{}: material '{}': texture {} not found; using the diffuse colour",
                obj.display(),
                m.name,
                full.display()
            );
            None
        }
    });
    Material {
        name: m.name.clone(),
        diffuse: m.diffuse,
        specular: m.specular,
        shininess: m.shininess,
        diffuse_texture,
    }
}

/// The file name of a `map_*` statement: its last word (options such as `-mm 0 0.4` or
/// `-bm 1` come first).
fn texture_file(statement: &str) -> &str {
    statement.split_whitespace().last().unwrap_or(statement)
}

pub mod diagnose;
