//! Wavefront OBJ + MTL loading.
//!
//! The files are read through [`crate::files::read_file`] (regular files under a size cap),
//! parsed line by line ([`parse`]; in pieces on every core, [`pieces`]; [`mtl`]) so that
//! every error and warning names its file and line, triangulated as fans, and turned into single-index vertices: each distinct
//! (position, texture coordinate, normal) triple is one vertex, faces are grouped by
//! material into index ranges. Where the file has no normals they are computed: smoothing
//! groups (`s N`) decide where surfaces are smooth when the file uses them, else faces that
//! meet at more than the crease angle get separate normals ([`crate::normals`]).
//!
//! A missing or broken MTL or texture is a warning and the fallback colour; a file that does
//! not parse is an error naming the file and the line.

pub mod mtl;
pub mod parse;
pub mod pieces;
pub mod text;

use std::path::Path;

use crate::assemble::build;
use crate::error::MeshError;
use crate::files::{outside, read_file};
use crate::material::Material;
use crate::{LoadOptions, Mesh};
use parse::NONE;

/// A loaded model and the warnings about its files (each "file:line: what").
pub struct Loaded {
    /// The mesh.
    pub mesh: Mesh,
    /// Problems that did not stop loading, for the user.
    pub warnings: Vec<String>,
}

/// Loads an OBJ file and its materials.
pub fn load(path: &Path, options: &LoadOptions) -> Result<Loaded, MeshError> {
    let bytes = read_file(path, "model", options.limits.file_bytes)?;
    load_bytes(path, bytes, options)
}

/// Loads OBJ text already read from `path` (its material libraries are read from `path`'s
/// folder).
pub fn load_bytes(path: &Path, bytes: Vec<u8>, options: &LoadOptions) -> Result<Loaded, MeshError> {
    let data = pieces::parse(&bytes, &options.limits).map_err(|(line, what)| MeshError::Parse {
        path: path.to_owned(),
        line,
        what,
    })?;
    drop(bytes);
    let mut warnings: Vec<String> = data.warnings.iter().map(|w| at(path, w)).collect();
    let dir = path.parent().map(Path::to_owned).unwrap_or_default();

    // Material libraries, in order; the first definition of a name wins.
    let mut materials: Vec<Material> = Vec::new();
    let mut read: std::collections::HashSet<&str> = Default::default();
    // `mtllib a.mtl b.mtl` names two libraries; a file name with spaces is one.
    let libraries = data.libraries.iter().flat_map(|(rest, line)| {
        let names: Vec<&str> = if dir.join(rest).exists() || !rest.contains(' ') {
            vec![rest.as_str()]
        } else {
            rest.split_ascii_whitespace().collect()
        };
        names.into_iter().map(move |n| (n, line))
    });
    for (name, line) in libraries {
        // Each library once: a file that names the same one 100,000 times is read once.
        if !read.insert(name) {
            continue;
        }
        let lib = dir.join(name);
        let here = |w: String| format!("{}:{line}: {w}", path.display());
        if outside(&dir, Path::new(name)) {
            warnings.push(here(format!(
                "material library {} is outside the model's folder",
                lib.display()
            )));
        }
        let text = match read_file(&lib, "material library", options.limits.file_bytes) {
            Ok(t) => t,
            Err(e) => {
                warnings.push(here(format!(
                    "material library not loaded ({e}); its materials use the fallback colour"
                )));
                continue;
            }
        };
        let (found, lib_warnings) = mtl::parse(&text);
        warnings.extend(lib_warnings.iter().map(|w| at(&lib, w)));
        let lib_dir = lib.parent().map(Path::to_owned).unwrap_or_default();
        for m in found {
            if materials.iter().any(|k| k.name == m.name) {
                continue;
            }
            materials.push(convert_material(m, &lib, &lib_dir, &dir, &mut warnings));
        }
    }

    // Each usemtl name to its material (undefined ones to the fallback).
    let fallback = materials.len();
    let lookup: Vec<usize> = data
        .material_names
        .iter()
        .map(|(name, line)| {
            materials
                .iter()
                .position(|m| &m.name == name)
                .unwrap_or_else(|| {
                    let libs = if data.libraries.is_empty() {
                        "the file names no material library".to_owned()
                    } else {
                        "no loaded material library defines it".to_owned()
                    };
                    warnings.push(format!(
                        "{}:{line}: usemtl '{name}': {libs}; its faces use the fallback colour",
                        path.display()
                    ));
                    fallback
                })
        })
        .collect();
    let tri_material: Vec<usize> = data
        .tri_material
        .iter()
        .map(|&m| {
            if m == NONE {
                fallback
            } else {
                lookup[m as usize]
            }
        })
        .collect();
    if tri_material.contains(&fallback) {
        materials.push(Material::none());
    }
    let mesh = build(path, &data, &tri_material, materials, options)?;
    Ok(Loaded { mesh, warnings })
}

/// "file:N: what" from "line N: what"; "file: what" for the others.
fn at(file: &Path, warning: &str) -> String {
    match warning.strip_prefix("line ") {
        Some(rest) => format!("{}:{rest}", file.display()),
        None => format!("{}: {warning}", file.display()),
    }
}

fn convert_material(
    m: mtl::MtlMaterial,
    lib: &Path,
    lib_dir: &Path,
    obj_dir: &Path,
    warnings: &mut Vec<String>,
) -> Material {
    let diffuse_texture = m.diffuse_map.and_then(|(file, line)| {
        let here = |w: String| format!("{}:{line}: material '{}': {w}", lib.display(), m.name);
        // Relative to the MTL's folder, as the format says; exporters that wrote it
        // relative to the model's folder are honoured too.
        let candidates = [lib_dir.join(&file), obj_dir.join(&file)];
        let Some(full) = candidates.iter().find(|p| p.is_file()).cloned() else {
            let why = if candidates[0].exists() {
                "is not a regular file"
            } else {
                "not found"
            };
            warnings.push(here(format!(
                "texture {} {why}; using the diffuse colour",
                candidates[0].display()
            )));
            return None;
        };
        if outside(lib_dir, Path::new(&file)) {
            warnings.push(here(format!(
                "texture {} is outside the material library's folder",
                full.display()
            )));
        }
        Some(full)
    });
    Material {
        name: m.name,
        diffuse: m.diffuse,
        specular: m.specular,
        shininess: m.shininess,
        diffuse_texture,
        texture_bytes: None,
    }
}
