//! glTF 2.0, JSON (`.gltf`) and binary (`.glb`), through the `gltf` crate.
//!
//! The default scene (else the first, else every mesh) is walked from its root nodes with
//! each node's transform applied (normals by the inverse transpose; a mirroring transform
//! flips the winding back). Triangle lists, strips and fans are drawn; points and lines are
//! skipped with a warning. A material gives its base colour factor (linear, as toonvk's
//! colours) and base colour texture: a file beside the model, a `data:` URI, or an image
//! inside the GLB. Buffers are read from the GLB chunk, `data:` URIs or files beside the
//! model (each a regular file under the size cap). glTF's texture coordinates start at the
//! top of the image; OBJ's, which toonvk's shaders use, at the bottom: v becomes 1 − v.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use ::gltf::buffer::Source as BufferSource;
use ::gltf::image::Source as ImageSource;
use ::gltf::mesh::Mode;
use base64::Engine;
use glam::{Mat3, Mat4, Vec3};

use crate::assemble::{build, too_many};
use crate::error::MeshError;
use crate::files::{outside, quietly, read_file};
use crate::gltf_bounds::{check_primitive, scene_size, MAX_DEPTH};
use crate::material::Material;
use crate::obj::parse::{Corner, ObjData, MAX_COORDINATE, NONE};
use crate::obj::Loaded;
use crate::LoadOptions;

/// `%20` and friends in a URI path.
fn percent_decode(uri: &str) -> String {
    let b = uri.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        let hex = |c: u8| (c as char).to_digit(16);
        if b[i] == b'%' {
            if let (Some(h), Some(l)) = (
                b.get(i + 1).copied().and_then(hex),
                b.get(i + 2).copied().and_then(hex),
            ) {
                out.push((h * 16 + l) as u8);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// The bytes of a `data:…;base64,…` URI; `None` if `uri` is not a data URI.
fn data_uri(uri: &str) -> Option<Result<Vec<u8>, String>> {
    let rest = uri.strip_prefix("data:")?;
    let (meta, payload) = match rest.split_once(',') {
        Some(p) => p,
        None => return Some(Err("a data: URI without ','".into())),
    };
    Some(if meta.ends_with(";base64") {
        base64::engine::general_purpose::STANDARD
            .decode(payload.trim())
            .map_err(|e| format!("bad base64 in a data: URI ({e})"))
    } else {
        Ok(percent_decode(payload).into_bytes())
    })
}

/// Loads a glTF or GLB file already read from `path`.
pub fn load(path: &Path, bytes: &[u8], options: &LoadOptions) -> Result<Loaded, MeshError> {
    let mut warnings = Vec::new();
    match read(path, bytes, options, &mut warnings) {
        Ok(mesh) => Ok(Loaded { mesh, warnings }),
        // What was noticed on the way (a buffer from outside the folder, primitives that
        // are not triangles) often says why: it goes with the error, not away.
        Err(e) if !warnings.is_empty() => {
            let strip = |m: String| {
                m.strip_prefix(&format!("{}: ", path.display()))
                    .map(str::to_owned)
                    .unwrap_or(m)
            };
            Err(MeshError::Parse {
                path: path.to_owned(),
                line: None,
                what: format!(
                    "{}; noticed before: {}",
                    strip(e.to_string()),
                    warnings
                        .into_iter()
                        .map(strip)
                        .collect::<Vec<_>>()
                        .join("; ")
                ),
            })
        }
        Err(e) => Err(e),
    }
}

fn read(
    path: &Path,
    bytes: &[u8],
    options: &LoadOptions,
    warnings: &mut Vec<String>,
) -> Result<crate::Mesh, MeshError> {
    let err = |what: String| MeshError::Parse {
        path: path.to_owned(),
        line: None,
        what,
    };
    // The crate's validation indexes arrays the file may leave empty (it panics on a
    // primitive without attributes): a panic is a bad file too.
    let file = quietly(|| ::gltf::Gltf::from_slice(bytes))
        .map_err(|why| err(format!("bad glTF: the reader failed on this file ({why})")))?
        .map_err(|e| err(format!("bad glTF: {e}")))?;
    let dir = path.parent().map(Path::to_owned).unwrap_or_default();

    // Every buffer's bytes.
    let mut buffers: Vec<Vec<u8>> = Vec::new();
    for b in file.document.buffers() {
        let data = match b.source() {
            BufferSource::Bin => file.blob.clone().ok_or_else(|| {
                err(format!(
                    "buffer {} is the GLB chunk, which is missing",
                    b.index()
                ))
            })?,
            BufferSource::Uri(uri) => match data_uri(uri) {
                Some(d) => d.map_err(|e| err(format!("buffer {}: {e}", b.index())))?,
                None => {
                    let name = percent_decode(uri);
                    if outside(&dir, Path::new(&name)) {
                        warnings.push(format!(
                            "{}: buffer {} is outside the model's folder",
                            path.display(),
                            dir.join(&name).display()
                        ));
                    }
                    read_file(&dir.join(&name), "glTF buffer", options.limits.file_bytes)?
                }
            },
        };
        if data.len() < b.length() {
            let from = match b.source() {
                BufferSource::Uri(uri) if data_uri(uri).is_none() => {
                    format!(" ({})", dir.join(percent_decode(uri)).display())
                }
                _ => String::new(),
            };
            return Err(err(format!(
                "buffer {}{from} has {} bytes; the file says {}",
                b.index(),
                data.len(),
                b.length()
            )));
        }
        buffers.push(data);
    }

    // Materials: glTF's own, then the fallback for primitives without one.
    let mut materials: Vec<Material> = file
        .document
        .materials()
        .map(|m| material(&m, path, &dir, &buffers, warnings))
        .collect();
    let fallback = materials.len();
    materials.push(Material::none());

    // Nodes from the scene's roots, with their transforms.
    let mut todo: Vec<(::gltf::Node, Mat4, usize)> = Vec::new();
    let scene = file
        .document
        .default_scene()
        .or_else(|| file.document.scenes().next());
    let mut meshes: Vec<(::gltf::Mesh, Mat4)> = Vec::new();
    match scene {
        Some(s) => {
            // What the graph makes, counted before it is walked: shared children multiply.
            let (instances, triangles) = scene_size(&file.document, s.nodes()).map_err(err)?;
            if instances > options.limits.node_instances as u64 {
                return Err(err(format!(
                    "the scene places {instances} node instances (a node under two parents counts twice): more than toonvk's limit of {} (raise it with --max-instances)",
                    options.limits.node_instances
                )));
            }
            if triangles > options.limits.triangles as u64 {
                return Err(too_many(
                    path,
                    triangles.min(usize::MAX as u64) as usize,
                    options.limits.triangles,
                ));
            }
            todo.extend(s.nodes().map(|n| (n, Mat4::IDENTITY, 0)))
        }
        None => meshes.extend(file.document.meshes().map(|m| (m, Mat4::IDENTITY))),
    }
    while let Some((node, parent, depth)) = todo.pop() {
        if depth > MAX_DEPTH {
            return Err(err(format!(
                "the node hierarchy is deeper than {MAX_DEPTH} (a cycle?)"
            )));
        }
        let m = parent * Mat4::from_cols_array_2d(&node.transform().matrix());
        if let Some(mesh) = node.mesh() {
            meshes.push((mesh, m));
        }
        todo.extend(node.children().map(|c| (c, m, depth + 1)));
    }

    let mut data = ObjData::default();
    let mut tri_material: Vec<usize> = Vec::new();
    let mut skipped = 0;
    let read = |data: &mut ObjData,
                tri_material: &mut Vec<usize>,
                skipped: &mut usize|
     -> Result<(), MeshError> {
        for (mesh, m) in &meshes {
            let normal_matrix = Mat3::from_mat4(*m).inverse().transpose();
            let mirrored = m.determinant() < 0.0;
            for p in mesh.primitives() {
                let mode = p.mode();
                if !matches!(
                    mode,
                    Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan
                ) {
                    *skipped += 1;
                    continue;
                }
                check_primitive(&p, &buffers).map_err(|why| {
                    err(format!(
                        "mesh {} primitive {}: {why}",
                        mesh.index(),
                        p.index()
                    ))
                })?;
                let reader = p.reader(|b| buffers.get(b.index()).map(|v| v.as_slice()));
                let Some(positions) = reader.read_positions() else {
                    *skipped += 1;
                    continue;
                };
                let base = data.positions.len() as u32;
                for q in positions {
                    let q = m.transform_point3(Vec3::from(q));
                    if !q.is_finite() || q.abs().max_element() as f64 > MAX_COORDINATE {
                        return Err(err(format!(
                            "mesh {}: a vertex at {q} is not finite or beyond ±{MAX_COORDINATE:e}",
                            mesh.index()
                        )));
                    }
                    data.positions.push(q.into());
                }
                let count = data.positions.len() as u32 - base;
                let normals = reader.read_normals().map(|n| {
                    n.map(|n| (normal_matrix * Vec3::from(n)).normalize_or_zero().into())
                        .collect::<Vec<[f32; 3]>>()
                });
                let uvs = reader
                    .read_tex_coords(0)
                    .map(|t| t.into_f32().map(|[u, v]| [u, 1.0 - v]).collect::<Vec<_>>());
                let nbase = data.normals.len() as u32;
                let tbase = data.texcoords.len() as u32;
                let has_n = normals.as_ref().is_some_and(|n| n.len() == count as usize);
                let has_t = uvs.as_ref().is_some_and(|t| t.len() == count as usize);
                if has_n {
                    data.normals.extend(normals.unwrap());
                }
                if has_t {
                    data.texcoords.extend(uvs.unwrap());
                }
                let list: Vec<u32> = match reader.read_indices() {
                    Some(i) => i.into_u32().collect(),
                    None => (0..count).collect(),
                };
                if let Some(&bad) = list.iter().find(|&&i| i >= count) {
                    return Err(err(format!(
                        "mesh {} primitive {}: index {bad} is out of range ({count} vertices)",
                        mesh.index(),
                        p.index()
                    )));
                }
                let tris: Vec<[u32; 3]> = match mode {
                    Mode::Triangles => list.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
                    Mode::TriangleStrip => (2..list.len())
                        .map(|k| {
                            if k % 2 == 0 {
                                [list[k - 2], list[k - 1], list[k]]
                            } else {
                                [list[k - 1], list[k - 2], list[k]]
                            }
                        })
                        .collect(),
                    _ => (2..list.len())
                        .map(|k| [list[0], list[k - 1], list[k]])
                        .collect(),
                };
                let mat = p.material().index().unwrap_or(fallback);
                for mut t in tris {
                    if mirrored {
                        t.swap(1, 2);
                    }
                    for v in t {
                        data.corners.push(Corner {
                            v: base + v,
                            vt: if has_t { tbase + v } else { NONE },
                            vn: if has_n { nbase + v } else { NONE },
                        });
                    }
                    tri_material.push(mat);
                    data.tri_polygon.push(data.tri_group.len() as u32);
                    data.tri_group.push(0);
                    if tri_material.len() > options.limits.triangles {
                        return Err(too_many(path, tri_material.len(), options.limits.triangles));
                    }
                }
            }
        }
        Ok(())
    };
    quietly(|| read(&mut data, &mut tri_material, &mut skipped))
        .map_err(|why| err(format!("the glTF reader failed on this file ({why})")))??;
    if skipped > 0 {
        warnings.push(format!(
            "{}: {} skipped (points, lines or no positions; toonvk draws triangles)",
            path.display(),
            crate::files::count(skipped, "primitive", "primitives")
        ));
    }
    build(path, &data, &tri_material, materials, options)
}

/// A glTF material as toonvk's: base colour and its texture.
fn material(
    m: &::gltf::Material,
    path: &Path,
    dir: &Path,
    buffers: &[Vec<u8>],
    warnings: &mut Vec<String>,
) -> Material {
    let pbr = m.pbr_metallic_roughness();
    let [r, g, b, _] = pbr.base_color_factor();
    let name = m
        .name()
        .map(str::to_owned)
        .unwrap_or_else(|| format!("material {}", m.index().unwrap_or(0)));
    let mut out = Material::colored(&name, [r, g, b]);
    let here = |w: String| format!("{}: material '{name}': {w}", path.display());
    if let Some(info) = pbr.base_color_texture() {
        if info.tex_coord() != 0 {
            warnings.push(here(format!(
                "base colour texture uses TEXCOORD_{}; toonvk reads TEXCOORD_0",
                info.tex_coord()
            )));
        }
        let image = info.texture().source();
        let label = PathBuf::from(format!("{}#image{}", path.display(), image.index()));
        match image.source() {
            ImageSource::View { view, .. } => {
                let bytes = buffers
                    .get(view.buffer().index())
                    .and_then(|b| b.get(view.offset()..view.offset() + view.length()));
                match bytes {
                    Some(b) => {
                        out.diffuse_texture = Some(label);
                        out.texture_bytes = Some(Arc::from(b));
                    }
                    None => warnings.push(here(format!(
                        "image {} lies outside its buffer; using the base colour",
                        image.index()
                    ))),
                }
            }
            ImageSource::Uri { uri, .. } => match data_uri(uri) {
                Some(Ok(b)) => {
                    out.diffuse_texture = Some(label);
                    out.texture_bytes = Some(Arc::from(b));
                }
                Some(Err(e)) => warnings.push(here(format!("{e}; using the base colour"))),
                None => {
                    let name = percent_decode(uri);
                    let full = dir.join(&name);
                    if !full.is_file() {
                        warnings.push(here(format!(
                            "texture {} not found; using the base colour",
                            full.display()
                        )));
                    } else {
                        if outside(dir, Path::new(&name)) {
                            warnings.push(here(format!(
                                "texture {} is outside the model's folder",
                                full.display()
                            )));
                        }
                        out.diffuse_texture = Some(full);
                    }
                }
            },
        }
    }
    out
}
