//! What a glTF file claims, checked before it is read: each accessor against its buffer
//! view and buffer (the `gltf` crate's reader asserts or reads past the end otherwise), and
//! the size of the scene its node graph makes (shared children multiply: counted over the
//! graph, never walked).

use ::gltf::mesh::Mode;

/// Deepest node hierarchy followed (a cycle, which the format forbids, stops here).
pub(crate) const MAX_DEPTH: usize = 256;

/// The accessor `a`, as a primitive uses it for `role`, checked against its buffer: a
/// view, a type the role takes (`kinds`), a stride no shorter than one element, and every
/// element inside its view and the view inside its buffer. The reader asserts or reads
/// past the end otherwise.
fn check_accessor(
    a: &::gltf::Accessor,
    role: &str,
    kinds: &[(::gltf::accessor::DataType, ::gltf::accessor::Dimensions)],
    buffers: &[Vec<u8>],
) -> Result<(), String> {
    let what = format!("{role} (accessor {})", a.index());
    let Some(view) = a.view() else {
        return Err(format!(
            "{what} has no buffer view (sparse-only accessors are not read)"
        ));
    };
    if !kinds
        .iter()
        .any(|(t, d)| *t == a.data_type() && *d == a.dimensions())
    {
        return Err(format!(
            "{what} is {:?} {:?}; {role} must be {}",
            a.data_type(),
            a.dimensions(),
            kinds
                .iter()
                .map(|(t, d)| format!("{t:?} {d:?}"))
                .collect::<Vec<_>>()
                .join(" or ")
        ));
    }
    let element = a.size() as u64;
    let stride = view.stride().map(|s| s as u64).unwrap_or(element);
    if stride < element {
        return Err(format!(
            "{what}: byteStride {stride} is shorter than one element ({element} bytes)"
        ));
    }
    let count = a.count() as u64;
    let buffer = buffers
        .get(view.buffer().index())
        .map(|b| b.len() as u64)
        .unwrap_or(0);
    let view_end = view.offset() as u64 + view.length() as u64;
    if view_end > buffer {
        return Err(format!(
            "buffer view {} ends at byte {view_end}, past the end of buffer {} ({buffer} bytes)",
            view.index(),
            view.buffer().index()
        ));
    }
    if count > 0 {
        let end = a.offset() as u64 + stride * (count - 1) + element;
        if end > view.length() as u64 {
            return Err(format!(
                "{what}: {count} elements need {end} bytes of buffer view {}, which has {}",
                view.index(),
                view.length()
            ));
        }
    }
    Ok(())
}

/// A primitive's accessors checked before the reader touches them ([`check_accessor`]).
pub(crate) fn check_primitive(p: &::gltf::Primitive, buffers: &[Vec<u8>]) -> Result<(), String> {
    use ::gltf::accessor::{DataType as T, Dimensions as D};
    use ::gltf::Semantic as S;
    if let Some(a) = p.get(&S::Positions) {
        check_accessor(&a, "POSITION", &[(T::F32, D::Vec3)], buffers)?;
    }
    if let Some(a) = p.get(&S::Normals) {
        check_accessor(&a, "NORMAL", &[(T::F32, D::Vec3)], buffers)?;
    }
    if let Some(a) = p.get(&S::TexCoords(0)) {
        check_accessor(
            &a,
            "TEXCOORD_0",
            &[(T::F32, D::Vec2), (T::U8, D::Vec2), (T::U16, D::Vec2)],
            buffers,
        )?;
    }
    if let Some(a) = p.indices() {
        check_accessor(
            &a,
            "indices",
            &[(T::U8, D::Scalar), (T::U16, D::Scalar), (T::U32, D::Scalar)],
            buffers,
        )?;
    }
    Ok(())
}

/// The triangles a primitive declares (from its accessors' counts, nothing read).
fn primitive_triangles(p: &::gltf::Primitive) -> u64 {
    let count = p
        .indices()
        .map(|a| a.count())
        .or_else(|| p.get(&::gltf::Semantic::Positions).map(|a| a.count()))
        .unwrap_or(0) as u64;
    match p.mode() {
        Mode::Triangles => count / 3,
        Mode::TriangleStrip | Mode::TriangleFan => count.saturating_sub(2),
        _ => 0,
    }
}

/// How many node instances the scene from `roots` places and how many triangles they make,
/// over the node graph (each node once, memoised: a graph of shared children 40 levels deep
/// is counted in 80 steps, not walked 2^41 times); a cycle or a graph deeper than
/// [`MAX_DEPTH`] is an error.
pub(crate) fn scene_size<'a>(
    doc: &'a ::gltf::Document,
    roots: impl Iterator<Item = ::gltf::Node<'a>>,
) -> Result<(u64, u64), String> {
    let n = doc.nodes().len();
    let mut memo: Vec<Option<(u64, u64)>> = vec![None; n];
    let mut on_path = vec![false; n];
    fn visit(
        node: ::gltf::Node,
        depth: usize,
        memo: &mut Vec<Option<(u64, u64)>>,
        on_path: &mut Vec<bool>,
    ) -> Result<(u64, u64), String> {
        let i = node.index();
        if let Some(v) = memo[i] {
            return Ok(v);
        }
        if on_path[i] {
            return Err(format!(
                "node {i} is its own descendant (a cycle in the node graph)"
            ));
        }
        if depth > MAX_DEPTH {
            return Err(format!("the node hierarchy is deeper than {MAX_DEPTH}"));
        }
        on_path[i] = true;
        let own = node
            .mesh()
            .map(|m| m.primitives().map(|p| primitive_triangles(&p)).sum())
            .unwrap_or(0u64);
        let (mut instances, mut triangles) = (1u64, own);
        for c in node.children() {
            let (ci, ct) = visit(c, depth + 1, memo, on_path)?;
            instances = instances.saturating_add(ci);
            triangles = triangles.saturating_add(ct);
        }
        on_path[i] = false;
        memo[i] = Some((instances, triangles));
        Ok((instances, triangles))
    }
    let (mut instances, mut triangles) = (0u64, 0u64);
    for r in roots {
        let (i, t) = visit(r, 0, &mut memo, &mut on_path)?;
        instances = instances.saturating_add(i);
        triangles = triangles.saturating_add(t);
    }
    Ok((instances, triangles))
}
