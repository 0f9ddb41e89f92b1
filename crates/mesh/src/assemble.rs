//! Every format's faces become one [`Mesh`] here: OBJ's parsed form ([`ObjData`]) is the
//! common one, and PLY, STL and glTF are converted to it ([`triangles`]), so that every
//! format gets the same single-index vertices, welding, normals (smoothing groups or the
//! crease angle) and material ranges, and the renderer the report's 9-float stride.

use std::path::Path;

use glam::Vec3;

use crate::error::MeshError;
use crate::feature_size;
use crate::hash::FastMap;
use crate::material::Material;
use crate::normals::{corner_normals, Smoothing};
use crate::obj::parse::{Corner, ObjData, NONE};
use crate::vertex::Vertex;
use crate::{Bounds, LoadOptions, MaterialRange, Mesh};

/// Indexed triangles as [`ObjData`]: `normals` and `texcoords` are per position (empty
/// when the file has none), `tri_material` one index into the materials per triangle.
pub(crate) fn triangles(
    positions: Vec<[f32; 3]>,
    normals: Vec<[f32; 3]>,
    texcoords: Vec<[f32; 2]>,
    tris: &[[u32; 3]],
) -> ObjData {
    let (has_n, has_t) = (!normals.is_empty(), !texcoords.is_empty());
    let corners = tris
        .iter()
        .flatten()
        .map(|&v| Corner {
            v,
            vt: if has_t { v } else { NONE },
            vn: if has_n { v } else { NONE },
        })
        .collect();
    ObjData {
        positions,
        texcoords,
        normals,
        corners,
        tri_material: vec![NONE; tris.len()],
        tri_group: vec![0; tris.len()],
        tri_polygon: (0..tris.len() as u32).collect(),
        ..Default::default()
    }
}

/// The error for a model with more triangles than [`crate::Limits::triangles`].
pub(crate) fn too_many(path: &Path, triangles: usize, limit: usize) -> MeshError {
    MeshError::Parse {
        path: path.to_owned(),
        line: None,
        what: format!(
            "{triangles} triangles: more than {limit} (toonvk's limit; raise it with --max-triangles)"
        ),
    }
}

/// Triangles grouped by material, vertices made single-index, normals filled in.
pub(crate) fn build(
    path: &Path,
    data: &ObjData,
    tri_material: &[usize],
    materials: Vec<Material>,
    options: &LoadOptions,
) -> Result<Mesh, MeshError> {
    let triangles = tri_material.len();
    if data.corners.is_empty() {
        return Err(MeshError::Empty {
            path: path.to_owned(),
        });
    }
    if triangles > options.limits.triangles {
        return Err(too_many(path, triangles, options.limits.triangles));
    }
    // Stable order by material: one index range per material.
    let mut order: Vec<u32> = (0..triangles as u32).collect();
    order.sort_by_key(|&t| tri_material[t as usize]);

    // Where normals must be computed, how faces share them: by smoothing group when the
    // file uses groups (group 0 is flat: each polygon alone), else by the crease angle.
    let smoothing = if data.groups_used {
        Smoothing::Groups
    } else {
        Smoothing::Crease(options.crease_degrees)
    };
    let key_of = |t: usize| -> u64 {
        match smoothing {
            Smoothing::Groups if data.tri_group[t] == 0 => (1 << 32) | data.tri_polygon[t] as u64,
            Smoothing::Groups => data.tri_group[t] as u64,
            Smoothing::Crease(_) => 0,
        }
    };
    let mut vertices: Vec<Vertex> = Vec::new();
    let mut missing: Vec<bool> = Vec::new();
    let mut indices: Vec<u32> = Vec::with_capacity(3 * triangles);
    let mut face_group: Vec<u64> = Vec::with_capacity(triangles);
    let mut seen: FastMap<(Corner, u64), u32> = FastMap::default();
    // A file of bare positions (no `vt`, no `vn`) smoothed by angle: a corner's vertex is
    // its position's, found in a table instead of the hash map (the same vertices).
    let by_position = data.texcoords.is_empty()
        && data.normals.is_empty()
        && matches!(smoothing, Smoothing::Crease(_));
    let mut position_vertex = vec![NONE; if by_position { data.positions.len() } else { 0 }];
    // A triangle with two corners that become one vertex (a polygon listing a corner twice,
    // or two corners at one position in a bare-position file) is a line, not a face: it
    // covers no pixel, has no normal, and its plane, which GL's and Vulkan's depth bias
    // take their slope from, is 0/0 (lavapipe draws such a face's outline edge in front of
    // the model). Dropped here, for every pass.
    let same = |a: &Corner, b: &Corner| if by_position { a.v == b.v } else { a == b };
    order.retain(|&t| {
        let c = &data.corners[3 * t as usize..3 * t as usize + 3];
        !(same(&c[0], &c[1]) || same(&c[1], &c[2]) || same(&c[0], &c[2]))
    });
    let kept = order.len();
    if kept < triangles {
        log::info!(
            "{}: {} triangles with two corners the same (lines, not faces) left out",
            path.display(),
            triangles - kept
        );
    }
    if !by_position {
        seen.reserve(data.positions.len());
    }
    // rtsc's feature-size draw over the file's vertices: the first vertex made at each
    // drawn position (those no face uses stay UNUSED).
    let mut drawn: FastMap<u32, u32> = feature_size::draws(data.positions.len())
        .map(|j| (j as u32, feature_size::UNUSED))
        .collect();
    let mut made = |v: u32, vertex: u32| {
        if let Some(slot) = drawn.get_mut(&v) {
            if *slot == feature_size::UNUSED {
                *slot = vertex;
            }
        }
    };
    for &t in &order {
        let t = t as usize;
        let key = key_of(t);
        face_group.push(key);
        for c in &data.corners[3 * t..3 * t + 3] {
            if by_position {
                let slot = &mut position_vertex[c.v as usize];
                if *slot == NONE {
                    *slot = vertices.len() as u32;
                    made(c.v, *slot);
                    vertices.push(Vertex {
                        position: data.positions[c.v as usize],
                        normal: [0.0; 3],
                        uvw: [0.0; 3],
                    });
                    missing.push(true);
                }
                indices.push(*slot);
                continue;
            }
            // Corners with a file normal do not depend on the smoothing group.
            let k = if c.vn == NONE { key } else { 0 };
            let next = vertices.len() as u32;
            let i = *seen.entry((*c, k)).or_insert_with(|| {
                let normal = if c.vn == NONE {
                    [0.0; 3]
                } else {
                    data.normals[c.vn as usize]
                };
                let uv = if c.vt == NONE {
                    [0.0; 2]
                } else {
                    data.texcoords[c.vt as usize]
                };
                vertices.push(Vertex {
                    position: data.positions[c.v as usize],
                    normal,
                    uvw: [uv[0], uv[1], 0.0],
                });
                missing.push(normal.iter().all(|&x| x == 0.0));
                made(c.v, next);
                next
            });
            indices.push(i);
        }
    }
    drop(seen);
    // Splitting below keeps every vertex where it is (copies go at the end).
    let feature_sample = feature_size::draws(data.positions.len())
        .map(|j| drawn[&(j as u32)])
        .collect();

    // Nothing to draw if every triangle has zero area.
    let area = |t: &[u32]| {
        let p = t
            .iter()
            .map(|&i| Vec3::from(vertices[i as usize].position))
            .collect::<Vec<_>>();
        (p[1] - p[0]).cross(p[2] - p[0]).length_squared()
    };
    if kept == 0 || !indices.chunks_exact(3).any(|t| area(t) > 0.0) {
        return Err(MeshError::Degenerate {
            path: path.to_owned(),
            faces: triangles,
        });
    }

    let (mut vertices, indices) =
        corner_normals(vertices, indices, &missing, &face_group, smoothing);
    for v in &mut vertices {
        v.normal = Vec3::from(v.normal).normalize_or(Vec3::Z).into();
    }

    let mut ranges = Vec::new();
    let mut first = 0;
    for k in 0..=kept {
        let boundary = k == kept
            || (k > 0 && tri_material[order[k] as usize] != tri_material[order[k - 1] as usize]);
        if boundary && k > first {
            ranges.push(MaterialRange {
                material: tri_material[order[first] as usize],
                first: 3 * first as u32,
                count: 3 * (k - first) as u32,
            });
            first = k;
        }
    }
    // Bounds over the vertices faces use (files can carry unused vertices).
    let bounds = Bounds::of(indices.iter().map(|&i| vertices[i as usize].position));
    Ok(Mesh {
        name: path.display().to_string(),
        vertices,
        indices,
        materials,
        ranges,
        bounds,
        feature_sample,
    })
}
