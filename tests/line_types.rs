//! The line types beyond contours, each against a shape whose lines are known exactly:
//! ridges along an elliptic tube's sharp sides (valleys on the same tube turned inside
//! out), a cube's creases, a disc's boundary and the circle between a sphere's two
//! materials. The reference curves are projected with the frame's own matrices; line
//! pixels are those darker than mid-grey; precision is the share of them within 1.5 px of
//! a reference curve, recall the share of curve samples with a line pixel within 1.5 px.
//! Both must be ≥ 0.95, at 1 sample and at 4.

mod common;

use common::{render_samples, sample_counts, with_gpu};
use glam::Vec3;
use mesh::{Bounds, Material, MaterialRange, Mesh, Vertex};
use toonvk::style::{builtin, LineKind, Style};
use toonvk::{Camera, RgbaImage};

const SIZE: u32 = 400;
const TOLERANCE: f32 = 1.5;

/// The `ink` style drawing `kind` only, without the outline and the fade.
fn only(kind: LineKind) -> Style {
    let mut s = builtin("ink").unwrap();
    s.outline.enabled = false;
    for k in LineKind::ALL {
        s.lines.set(k, k == kind);
    }
    s.lines.fade = 0.0;
    s.lines.ridge_threshold = 0.0;
    s
}

fn vertex(p: Vec3, n: Vec3) -> Vertex {
    Vertex {
        position: p.to_array(),
        normal: n.normalize_or_zero().to_array(),
        uvw: [0.0; 3],
    }
}

/// A grid of `(u, v)` samples of `f` (position, normal) into triangles; `flip` reverses
/// the winding (and the normals).
fn grid(
    nu: usize,
    nv: usize,
    wrap_u: bool,
    flip: bool,
    f: impl Fn(f32, f32) -> (Vec3, Vec3),
) -> (Vec<Vertex>, Vec<u32>) {
    let mut vertices = Vec::new();
    for j in 0..=nv {
        for i in 0..=nu {
            let (p, n) = f(i as f32 / nu as f32, j as f32 / nv as f32);
            vertices.push(vertex(p, if flip { -n } else { n }));
        }
    }
    let at = |i: usize, j: usize| (j * (nu + 1) + if wrap_u && i == nu { 0 } else { i }) as u32;
    let mut indices = Vec::new();
    for j in 0..nv {
        for i in 0..nu {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            let tris = [[a, b, c], [a, c, d]];
            for mut t in tris {
                if flip {
                    t.swap(1, 2);
                }
                indices.extend(t);
            }
        }
    }
    (vertices, indices)
}

fn white() -> Material {
    Material::colored("white", [1.0; 3])
}

fn single(name: &str, (vertices, indices): (Vec<Vertex>, Vec<u32>)) -> Mesh {
    Mesh::single(name, vertices, indices, white())
}

/// The elliptic tube x = a cos t, y = b sin t (a = 1, b = 0.5), |z| ≤ 1.5, open at both
/// ends. Its curvature a·b / (a² sin² t + b² cos² t)^(3/2) is largest at t = 0 and π.
fn tube(flip: bool) -> Mesh {
    let (a, b) = (1.0f32, 0.5f32);
    single(
        "tube",
        grid(256, 48, true, flip, |u, v| {
            let t = u * std::f32::consts::TAU;
            let z = -1.5 + 3.0 * v;
            (
                Vec3::new(a * t.cos(), b * t.sin(), z),
                Vec3::new(b * t.cos(), a * t.sin(), 0.0),
            )
        }),
    )
}

/// A disc of radius 1 in the plane z = 0, with a hole of radius 0.02 at its centre.
fn disc() -> Mesh {
    single(
        "disc",
        grid(256, 64, true, false, |u, v| {
            let t = u * std::f32::consts::TAU;
            let r = 0.02 + 0.98 * v;
            (Vec3::new(r * t.cos(), r * t.sin(), 0.0), Vec3::Z)
        }),
    )
}

/// A unit sphere whose faces above z = 0.5 have one material and the rest another; a
/// ring of vertices lies exactly on z = 0.5.
fn two_material_sphere() -> Mesh {
    let theta0 = 0.5f32.acos();
    let rings: Vec<f32> = (0..=16)
        .map(|i| 0.02 + (theta0 - 0.02) * i as f32 / 16.0)
        .chain((1..=48).map(|i| theta0 + (std::f32::consts::PI - 0.02 - theta0) * i as f32 / 48.0))
        .collect();
    let (vertices, indices) = grid(256, rings.len() - 1, true, true, |u, v| {
        let t = u * std::f32::consts::TAU;
        let theta = rings[(v * (rings.len() - 1) as f32).round() as usize];
        let p = Vec3::new(theta.sin() * t.cos(), theta.sin() * t.sin(), theta.cos());
        // The (t, θ) grid winds inward: flipped, with the normal given inward too.
        (p, -p)
    });
    // Faces in order of rings: the first 16 rings' faces are the cap.
    let cap = (16 * 256 * 2 * 3) as u32;
    let bounds = Bounds::of(vertices.iter().map(|v| v.position));
    let count = indices.len() as u32;
    Mesh {
        name: "two-material sphere".into(),
        vertices,
        indices,
        materials: vec![
            Material::colored("cap", [1.0; 3]),
            Material::colored("rest", [1.0; 3]),
        ],
        ranges: vec![
            MaterialRange {
                material: 0,
                first: 0,
                count: cap,
            },
            MaterialRange {
                material: 1,
                first: cap,
                count: count - cap,
            },
        ],
        bounds,
        feature_sample: Vec::new(),
    }
}

fn camera(mesh: &Mesh, eye: Vec3, up: Vec3) -> Camera {
    looking(mesh, eye, Vec3::ZERO, up)
}

fn looking(mesh: &Mesh, eye: Vec3, target: Vec3, up: Vec3) -> Camera {
    let mut c = Camera::look_at(eye, Some(target), up, &mesh.bounds).unwrap();
    c.fov_y_deg = 40.0;
    c
}

/// 3D polylines projected to pixels and sampled every quarter pixel, inside the picture.
fn project(camera: &Camera, mesh: &Mesh, curves: &[Vec<Vec3>]) -> Vec<[f32; 2]> {
    let (view, proj) = camera.matrices(&mesh.bounds, 1.0);
    let mvp = proj * view;
    let px = |p: Vec3| {
        let c = mvp * p.extend(1.0);
        let n = c.truncate() / c.w;
        [
            (n.x + 1.0) * 0.5 * SIZE as f32,
            (1.0 - n.y) * 0.5 * SIZE as f32,
        ]
    };
    let mut out = Vec::new();
    for curve in curves {
        for w in curve.windows(2) {
            let (a, b) = (px(w[0]), px(w[1]));
            let n = ((a[0] - b[0]).hypot(a[1] - b[1]) / 0.25).ceil().max(1.0) as usize;
            for k in 0..=n {
                let t = k as f32 / n as f32;
                let p = [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
                // Only what the picture shows.
                if p.iter().all(|&c| (0.0..SIZE as f32).contains(&c)) {
                    out.push(p);
                }
            }
        }
    }
    out
}

/// (precision, recall, line pixels) of `img`'s dark pixels against the samples.
fn score(img: &RgbaImage, reference: &[[f32; 2]]) -> (f32, f32, usize) {
    let n = SIZE as usize;
    let dark = |x: usize, y: usize| {
        let p = img.pixel(x as u32, y as u32);
        (p[0] as u32 + p[1] as u32 + p[2] as u32) < 3 * 128
    };
    let mut near = vec![false; n * n];
    let r = TOLERANCE.ceil() as i64 + 1;
    for s in reference {
        let (cx, cy) = (s[0].floor() as i64, s[1].floor() as i64);
        for y in cy - r..=cy + r {
            for x in cx - r..=cx + r {
                if x < 0 || y < 0 || x >= n as i64 || y >= n as i64 {
                    continue;
                }
                let d = (x as f32 + 0.5 - s[0]).hypot(y as f32 + 0.5 - s[1]);
                if d <= TOLERANCE {
                    near[y as usize * n + x as usize] = true;
                }
            }
        }
    }
    let mut lines = 0;
    let mut good = 0;
    for y in 0..n {
        for x in 0..n {
            if dark(x, y) {
                lines += 1;
                good += near[y * n + x] as usize;
            }
        }
    }
    let found = reference
        .iter()
        .filter(|s| {
            let (cx, cy) = (s[0].floor() as i64, s[1].floor() as i64);
            (cy - r..=cy + r).any(|y| {
                (cx - r..=cx + r).any(|x| {
                    x >= 0
                        && y >= 0
                        && x < n as i64
                        && y < n as i64
                        && dark(x as usize, y as usize)
                        && (x as f32 + 0.5 - s[0]).hypot(y as f32 + 0.5 - s[1]) <= TOLERANCE
                })
            })
        })
        .count();
    (
        good as f32 / lines.max(1) as f32,
        found as f32 / reference.len().max(1) as f32,
        lines,
    )
}

fn check(name: &str, mesh: &Mesh, camera: Camera, style: &Style, curves: &[Vec<Vec3>]) {
    let reference = project(&camera, mesh, curves);
    let images = with_gpu(|gpu| {
        sample_counts(gpu)
            .into_iter()
            .map(|s| {
                (
                    s.as_raw(),
                    render_samples(gpu, mesh, camera, style, (SIZE, SIZE), s),
                )
            })
            .collect::<Vec<_>>()
    });
    for (samples, img) in images {
        let (p, r, n) = score(&img, &reference);
        println!("{name} at {samples} sample(s): {n} line pixels, precision {p:.3}, recall {r:.3}");
        if p < 0.95 || r < 0.95 {
            let path = common::temp_path(&format!("line-types-{name}-{samples}.png"));
            img.save_png(&path).unwrap();
            panic!(
                "{name} at {samples} sample(s): precision {p}, recall {r} (picture: {})",
                path.display()
            );
        }
    }
}

fn line(a: Vec3, b: Vec3) -> Vec<Vec3> {
    vec![a, b]
}

fn circle(center: Vec3, radius: f32) -> Vec<Vec3> {
    (0..=512)
        .map(|k| {
            let t = k as f32 / 512.0 * std::f32::consts::TAU;
            center + radius * Vec3::new(t.cos(), t.sin(), 0.0)
        })
        .collect()
}

#[test]
fn an_elliptic_tube_has_ridges_along_its_sharp_sides() {
    let mesh = tube(false);
    // Seen from +x: the ridge at x = a faces the camera; the one at x = −a is behind.
    let cam = camera(&mesh, Vec3::new(5.0, 0.0, 0.0), Vec3::Z);
    let ridge = line(Vec3::new(1.0, 0.0, -1.5), Vec3::new(1.0, 0.0, 1.5));
    check("tube ridges", &mesh, cam, &only(LineKind::Ridge), &[ridge]);
}

/// Turned inside out, the tube's sharp sides are valleys, seen from inside (rtsc, and so
/// toonvk, draws no ridges or valleys on faces turned away from the eye).
#[test]
fn the_tube_turned_inside_out_has_valleys_there() {
    let mesh = tube(true);
    let cam = looking(
        &mesh,
        Vec3::new(-0.5, 0.0, 0.0),
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::Z,
    );
    let valley = line(Vec3::new(1.0, 0.0, -1.5), Vec3::new(1.0, 0.0, 1.5));
    check(
        "tube valleys",
        &mesh,
        cam,
        &only(LineKind::Valley),
        &[valley],
    );
    // And no ridges at all.
    let img = with_gpu(|gpu| {
        render_samples(
            gpu,
            &mesh,
            cam,
            &only(LineKind::Ridge),
            (SIZE, SIZE),
            vk_core::vk::SampleCountFlags::TYPE_1,
        )
    });
    let (_, _, n) = score(&img, &[]);
    assert_eq!(
        n, 0,
        "ridges on a tube whose curvature is negative everywhere"
    );
}

#[test]
fn a_cube_has_its_visible_edges_as_creases() {
    let mesh = Mesh::load("builtin:cube").unwrap();
    let eye = Vec3::new(3.1, 2.3, 2.6);
    let cam = camera(&mesh, eye, Vec3::Y);
    let (lo, hi) = (Vec3::from(mesh.bounds.min), Vec3::from(mesh.bounds.max));
    let corner = |i: usize| {
        Vec3::new(
            if i & 1 == 0 { lo.x } else { hi.x },
            if i & 2 == 0 { lo.y } else { hi.y },
            if i & 4 == 0 { lo.z } else { hi.z },
        )
    };
    // An edge of a convex box is seen when one of its two faces faces the eye.
    let faces_eye = |axis: usize, high: bool| {
        let on = if high { hi[axis] } else { lo[axis] };
        let side = if high { 1.0 } else { -1.0 };
        (eye[axis] - on) * side > 0.0
    };
    let mut edges = Vec::new();
    for a in 0..8usize {
        for bit in [1usize, 2, 4] {
            let b = a | bit;
            if b == a {
                continue;
            }
            let axis = bit.trailing_zeros() as usize;
            let others: Vec<usize> = (0..3).filter(|&k| k != axis).collect();
            let seen = others.iter().any(|&k| faces_eye(k, a & (1 << k) != 0));
            if seen {
                edges.push(line(corner(a), corner(b)));
            }
        }
    }
    assert_eq!(edges.len(), 9, "three faces seen, nine edges");
    check("cube creases", &mesh, cam, &only(LineKind::Crease), &edges);
}

#[test]
fn a_disc_has_its_rim_as_boundary() {
    let mesh = disc();
    let cam = camera(&mesh, Vec3::new(0.8, 0.9, 3.0), Vec3::Y);
    let rims = [circle(Vec3::ZERO, 1.0), circle(Vec3::ZERO, 0.02)];
    check(
        "disc boundary",
        &mesh,
        cam,
        &only(LineKind::Boundary),
        &rims,
    );
}

#[test]
fn a_two_material_sphere_has_the_circle_between_them() {
    let mesh = two_material_sphere();
    let cam = camera(&mesh, Vec3::new(0.0, 0.6, 4.0), Vec3::Y);
    let rho = (1.0f32 - 0.25).sqrt();
    check(
        "material boundary",
        &mesh,
        cam,
        &only(LineKind::MaterialBoundary),
        &[circle(Vec3::new(0.0, 0.0, 0.5), rho)],
    );
}

/// The segments one frame extracts from `mesh` (read back from the line buffer, in face
/// order), as (kind, the two ends) with the ends in a fixed order.
fn extracted(mesh: &Mesh, style: &Style) -> Vec<(u32, [[i32; 3]; 2])> {
    use toonvk::gpu_mesh::GpuMesh;
    use toonvk::headless::Headless;
    use toonvk::Scene;
    let camera = camera(mesh, Vec3::new(0.0, 0.0, 4.0), Vec3::Y);
    with_gpu(|gpu| {
        let gpu_mesh = GpuMesh::upload(&gpu.device, mesh, &style.texture).unwrap();
        let scene = Scene {
            mesh: &gpu_mesh,
            camera,
            style,
        };
        let mut headless = Headless::with_samples(
            &gpu.device,
            SIZE,
            SIZE,
            vk_core::vk::SampleCountFlags::TYPE_1,
        )
        .unwrap();
        let (_, frame) = headless.render_capture(&scene).unwrap();
        // Millimetre grid: exact for the corners, and for midpoints, of these meshes.
        let key = |p: [f32; 3]| p.map(|c| (c * 1000.0).round() as i32);
        let mut out: Vec<_> = frame
            .segments
            .iter()
            .map(|s| {
                let (a, b) = (key(s.a), key(s.b));
                (s.kind, if a <= b { [a, b] } else { [b, a] })
            })
            .collect();
        out.sort();
        out
    })
}

/// Every edge of triangle (a, b, c) as `kind`, ends ordered as `extracted` orders them.
fn edges_of(kind: u32, t: [Vec3; 3]) -> Vec<(u32, [[i32; 3]; 2])> {
    let key = |p: Vec3| p.to_array().map(|c| (c * 1000.0).round() as i32);
    (0..3)
        .map(|k| {
            let (a, b) = (key(t[k]), key(t[(k + 1) % 3]));
            (kind, if a <= b { [a, b] } else { [b, a] })
        })
        .collect()
}

#[test]
fn a_face_hands_over_every_segment_it_finds() {
    // The segment list holds at most as many segments per face as the variant's line
    // types can give one face (ExtractVariant::face_segments): a mesh whose faces give
    // them all must lose none. (It held 4 per face: the lone triangle below lost two of
    // its six segments, its list full after four.)
    const CONTOUR: u32 = 0;
    const CREASE: u32 = 7;
    const BOUNDARY: u32 = 8;
    const MATERIAL_BOUNDARY: u32 = 9;
    const OUTLINE: u32 = 10;
    let t = [
        Vec3::new(-1.0, -1.0, 0.0),
        Vec3::new(1.0, -1.0, 0.0),
        Vec3::new(0.0, 1.0, 0.0),
    ];
    let lone = single(
        "triangle",
        (
            t.iter().map(|&p| vertex(p, Vec3::Z)).collect(),
            vec![0, 1, 2],
        ),
    );
    // One triangle facing the eye: each edge is a boundary and a silhouette edge.
    let mut style = only(LineKind::Boundary);
    style.outline.enabled = true;
    style.outline.method = toonvk::style::OutlineMethod::Edges;
    let mut only_outline = style.clone();
    only_outline.lines.set(LineKind::Boundary, false);
    let mut want = edges_of(OUTLINE, t);
    want.sort();
    assert_eq!(extracted(&lone, &only_outline), want, "outline edges");
    let mut want = edges_of(BOUNDARY, t);
    want.extend(edges_of(OUTLINE, t));
    want.sort();
    assert_eq!(
        extracted(&lone, &style),
        want,
        "boundaries and outline edges"
    );
    // The report's contours: every edge of a face whose neighbour across is missing.
    let mut style = only(LineKind::Contour);
    style.lines.method = toonvk::style::LineMethod::Report;
    let mut want = edges_of(CONTOUR, t);
    want.sort();
    assert_eq!(extracted(&lone, &style), want, "the report's contours");
    // Two faces of different materials folded at a right angle along the edge they
    // share: the first has a boundary on two edges and a crease and a material boundary
    // on the third.
    let d = Vec3::new(0.0, -1.0, -2.0);
    let vertices = vec![
        vertex(t[0], Vec3::Z),
        vertex(t[1], Vec3::Z),
        vertex(t[2], Vec3::Z),
        vertex(d, Vec3::Y),
    ];
    let folded = Mesh {
        name: "fold".into(),
        bounds: Bounds::of(vertices.iter().map(|v| v.position)),
        vertices,
        indices: vec![0, 1, 2, 1, 0, 3],
        materials: vec![white(), Material::colored("other", [1.0; 3])],
        ranges: vec![
            MaterialRange {
                material: 0,
                first: 0,
                count: 3,
            },
            MaterialRange {
                material: 1,
                first: 3,
                count: 3,
            },
        ],
        feature_sample: Vec::new(),
    };
    let mut style = only(LineKind::Boundary);
    style.lines.set(LineKind::Crease, true);
    style.lines.set(LineKind::MaterialBoundary, true);
    let shared = edges_of(CREASE, t)[0].1;
    let mut want: Vec<_> = edges_of(BOUNDARY, t)
        .into_iter()
        .chain(edges_of(BOUNDARY, [t[1], t[0], d]))
        .filter(|e| e.1 != shared)
        .collect();
    want.push((CREASE, shared));
    want.push((MATERIAL_BOUNDARY, shared));
    want.sort();
    assert_eq!(
        extracted(&folded, &style),
        want,
        "boundaries, crease, material"
    );
}
