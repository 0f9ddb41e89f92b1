//! Outlines measured: the width in pixel and world modes at three distances, and the
//! interior artifacts of the back-face line outline (the report's figure 16) with the
//! report's depth bias against the new default.

mod common;

use common::{lit, render_samples, shared_model, with_gpu};
use toonvk::style::{builtin, OutlineMethod, Style, WidthMode};
use toonvk::{Camera, Gpu, RgbaImage};
use vk_core::vk;

const SIZE: u32 = 400;
const FOV: f32 = 40.0;

fn lum(p: [u8; 4]) -> f32 {
    0.2126 * p[0] as f32 + 0.7152 * p[1] as f32 + 0.0722 * p[2] as f32
}

/// Mean visible outline thickness around a unit sphere at distance `d`: the darkness the
/// outline adds outside the silhouette, as a ring area π t (2r + t).
fn thickness(gpu: &Gpu, method: OutlineMethod, mode: WidthMode, d: f32) -> f32 {
    let mesh = mesh::Mesh::load("builtin:sphere:50000").unwrap();
    let mut style = lit(builtin("report").unwrap(), "dir:0,0,-1");
    style.outline.method = method;
    style.outline.width_mode = mode;
    style.outline.width = 20.0;
    let mut camera = Camera::parse("0,0").unwrap();
    camera.fov_y_deg = FOV;
    let fit = camera.fit_distance(&mesh.bounds, 1.0);
    camera.distance = Some(fit * d);
    let samples = vk::SampleCountFlags::TYPE_4;
    let with = render_samples(gpu, &mesh, camera, &style, (SIZE, SIZE), samples);
    style.outline.enabled = false;
    let without = render_samples(gpu, &mesh, camera, &style, (SIZE, SIZE), samples);
    let ink: f32 = (0..SIZE * SIZE)
        .map(|i| {
            let (x, y) = (i % SIZE, i / SIZE);
            (lum(without.pixel(x, y)) - lum(with.pixel(x, y))).max(0.0) / 255.0
        })
        .sum();
    let f = (SIZE as f32 / 2.0) / (FOV.to_radians() / 2.0).tan();
    let dist = fit * d;
    let r = f / (dist * dist - 1.0).sqrt();
    -r + (r * r + ink / std::f32::consts::PI).sqrt()
}

#[test]
fn pixel_width_is_constant_and_world_width_scales_with_distance() {
    with_gpu(|gpu| {
        for method in [
            OutlineMethod::Lines,
            OutlineMethod::Hull,
            OutlineMethod::Edges,
            OutlineMethod::Stencil,
        ] {
            // 1.5, 2.25 and 3 times the fitting distance: far enough that a hull of constant
            // world thickness is not magnified much by perspective at the limb.
            let distances = [1.5f32, 2.25, 3.0];
            let px: Vec<f32> = distances
                .iter()
                .map(|&d| thickness(gpu, method, WidthMode::Px, d))
                .collect();
            let world: Vec<f32> = distances
                .iter()
                .map(|&d| thickness(gpu, method, WidthMode::World, d))
                .collect();
            println!("{method:?}: px mode widths {px:?}; world mode widths {world:?} at {distances:?} x the fitting distance");
            for w in &px {
                assert!((w - px[0]).abs() <= 0.5, "{method:?} px mode: {px:?}");
            }
            for (k, &d) in distances.iter().enumerate() {
                let expected = match method {
                    // Lines and edges: the line width itself scales as 1/distance.
                    OutlineMethod::Lines | OutlineMethod::Edges | OutlineMethod::Stencil => {
                        world[0] * distances[0] / d
                    }
                    // The hull is a fixed offset δ in model units: its image is the sphere of
                    // radius 1 + δ minus the sphere of radius 1, which perspective magnifies
                    // slightly near the limb. Compare with that exact answer.
                    OutlineMethod::Hull => hull_width(d),
                };
                assert!(
                    (world[k] / expected - 1.0).abs() <= 0.10,
                    "{method:?} world mode at {d}x: {} vs {expected} ({world:?})",
                    world[k]
                );
            }
            // All show half the style's 20-px width outside the silhouette.
            assert!(
                (px[0] - 10.0).abs() < 1.0,
                "{method:?}: visible width {}",
                px[0]
            );
        }
    });
}

/// A mask of the pixels within `radius` of the projection of any silhouette edge of
/// `mesh` (an edge between a face turned toward the eye and one turned away): where a
/// correct outline may be. Visibility is not considered, so hidden silhouettes count too
/// (a lenient oracle: it can only under-count artifacts).
fn silhouette_mask(mesh: &mesh::Mesh, camera: &Camera, radius: f32) -> Vec<bool> {
    use glam::{Vec3, Vec4};
    let (view, proj) = camera.matrices(&mesh.bounds, 1.0);
    let eye = camera.eye(&mesh.bounds, 1.0);
    let welded = mesh::weld::weld_positions(mesh.vertices.iter().map(|v| v.position));
    let pos = |i: u32| Vec3::from(mesh.vertices[i as usize].position);
    let mut edges: std::collections::HashMap<(u32, u32), Vec<bool>> = Default::default();
    for t in mesh.indices.chunks_exact(3) {
        let (a, b, c) = (pos(t[0]), pos(t[1]), pos(t[2]));
        let facing = (b - a).cross(c - a).dot(eye - a) > 0.0;
        for k in 0..3 {
            let (i, j) = (welded.id[t[k] as usize], welded.id[t[(k + 1) % 3] as usize]);
            edges.entry((i.min(j), i.max(j))).or_default().push(facing);
        }
    }
    let mut rep = vec![0u32; welded.count];
    for (i, &g) in welded.id.iter().enumerate() {
        rep[g as usize] = i as u32;
    }
    let to_px = |p: Vec3| {
        let c = proj * view * Vec4::new(p.x, p.y, p.z, 1.0);
        let n = c.truncate() / c.w;
        (
            (n.x + 1.0) / 2.0 * SIZE as f32,
            (1.0 - n.y) / 2.0 * SIZE as f32,
        )
    };
    let mut mask = vec![false; (SIZE * SIZE) as usize];
    let r = radius.ceil() as i32;
    for ((i, j), facing) in &edges {
        // A silhouette edge, or a boundary edge of an open mesh.
        let silhouette =
            facing.len() == 1 || facing.iter().any(|f| *f) && facing.iter().any(|f| !*f);
        if !silhouette {
            continue;
        }
        let (p, q) = (to_px(pos(rep[*i as usize])), to_px(pos(rep[*j as usize])));
        let steps = (((q.0 - p.0).powi(2) + (q.1 - p.1).powi(2)).sqrt() * 2.0)
            .ceil()
            .max(1.0) as i32;
        for s in 0..=steps {
            let t = s as f32 / steps as f32;
            let (x, y) = (p.0 + (q.0 - p.0) * t, p.1 + (q.1 - p.1) * t);
            for dy in -r..=r {
                for dx in -r..=r {
                    let (px, py) = (x as i32 + dx, y as i32 + dy);
                    if px < 0 || py < 0 || px >= SIZE as i32 || py >= SIZE as i32 {
                        continue;
                    }
                    let d = ((px as f32 + 0.5 - x).powi(2) + (py as f32 + 0.5 - y).powi(2)).sqrt();
                    if d <= radius {
                        mask[(py as u32 * SIZE + px as u32) as usize] = true;
                    }
                }
            }
        }
    }
    mask
}

/// The exact visible width of a hull offset δ around a unit sphere seen from `d` times the
/// fitting distance, with δ = half the 20-px width at the fitting distance.
fn hull_width(d: f32) -> f32 {
    let mut camera = Camera::parse("0,0").unwrap();
    camera.fov_y_deg = FOV;
    let bounds = mesh::Mesh::load("builtin:sphere:50000").unwrap().bounds;
    let fit = camera.fit_distance(&bounds, 1.0);
    let f = (SIZE as f32 / 2.0) / (FOV.to_radians() / 2.0).tan();
    let delta = 10.0 * 2.0 * fit * (FOV.to_radians() / 2.0).tan() / SIZE as f32;
    let dist = fit * d;
    let image = |r: f32| f * r / (dist * dist - r * r).sqrt();
    image(1.0 + delta) - image(1.0)
}

/// Outline pixels farther than width/2 + 1 px from every silhouette edge: dark pixels the
/// outline pass added (against the same picture without it) where no outline belongs.
fn artifacts(with: &RgbaImage, without: &RgbaImage, near_silhouette: &[bool]) -> usize {
    (0..SIZE * SIZE)
        .filter(|&i| {
            let (x, y) = (i % SIZE, i / SIZE);
            let added = lum(without.pixel(x, y)) - lum(with.pixel(x, y)) > 60.0;
            added && !near_silhouette[i as usize]
        })
        .count()
}

fn artifact_count(
    gpu: &Gpu,
    mesh: &mesh::Mesh,
    camera: Camera,
    constant: f32,
    slope: f32,
) -> (usize, usize) {
    artifact_count_with(gpu, mesh, camera, constant, slope, OutlineMethod::Lines)
}

fn artifact_count_with(
    gpu: &Gpu,
    mesh: &mesh::Mesh,
    camera: Camera,
    constant: f32,
    slope: f32,
    method: OutlineMethod,
) -> (usize, usize) {
    let mut style: Style = lit(builtin("report").unwrap(), "dir:0.3,-0.4,-1");
    style.outline.method = method;
    style.bands.count = 0;
    style.outline.depth_bias_constant = constant;
    style.outline.depth_bias_slope = slope;
    let s1 = vk::SampleCountFlags::TYPE_1;
    let with = render_samples(gpu, mesh, camera, &style, (SIZE, SIZE), s1);
    style.outline.enabled = false;
    let without = render_samples(gpu, mesh, camera, &style, (SIZE, SIZE), s1);
    let radius = style.outline.width / 2.0 + 1.0;
    let lenient = artifacts(&with, &without, &silhouette_mask(mesh, &camera, radius));
    let strict = artifacts(
        &with,
        &without,
        &visible_silhouette_mask(gpu, mesh, camera, &without, radius),
    );
    (lenient, strict)
}

/// A mask of the pixels within `radius` of the visible silhouette: the outer boundary of the
/// model's coverage in `without`, and the visible contours as the exact extraction draws
/// them (segments method, contours only, 1 px, depth-tested).
fn visible_silhouette_mask(
    gpu: &Gpu,
    mesh: &mesh::Mesh,
    camera: Camera,
    without: &RgbaImage,
    radius: f32,
) -> Vec<bool> {
    let mut lines = builtin("ink").unwrap();
    lines.outline.enabled = false;
    lines.lines.suggestive = false;
    lines.lines.method = toonvk::style::LineMethod::Segments;
    lines.lines.width = 1.0;
    lines.lines.fade = 0.0;
    let contours = render_samples(
        gpu,
        mesh,
        camera,
        &lines,
        (SIZE, SIZE),
        vk::SampleCountFlags::TYPE_1,
    );
    let covered = |x: i32, y: i32| {
        x >= 0
            && y >= 0
            && x < SIZE as i32
            && y < SIZE as i32
            && without.pixel(x as u32, y as u32)[0] < 250
    };
    let mut seeds = Vec::new();
    for y in 0..SIZE as i32 {
        for x in 0..SIZE as i32 {
            let on_contour = lum(contours.pixel(x as u32, y as u32)) < 128.0;
            let on_boundary = covered(x, y)
                && [(1, 0), (-1, 0), (0, 1), (0, -1)]
                    .iter()
                    .any(|(dx, dy)| !covered(x + dx, y + dy));
            if on_contour || on_boundary {
                seeds.push((x, y));
            }
        }
    }
    let mut mask = vec![false; (SIZE * SIZE) as usize];
    let r = radius.ceil() as i32;
    for (x, y) in seeds {
        for dy in -r..=r {
            for dx in -r..=r {
                let (px, py) = (x + dx, y + dy);
                if px >= 0
                    && py >= 0
                    && px < SIZE as i32
                    && py < SIZE as i32
                    && ((dx * dx + dy * dy) as f32).sqrt() <= radius
                {
                    mask[(py as u32 * SIZE + px as u32) as usize] = true;
                }
            }
        }
    }
    mask
}

/// The report's outline: back-face lines pushed back by a constant offset only ("the
/// polygons are drawn slightly offset"), which is what a bare glPolygonOffset(0, 1) does.
const REPORT_BIAS: (f32, f32) = (1.0, 0.0);

/// A depth bias of the wrong sign: back-face lines drawn in front of the model.
const PULLED_BIAS: (f32, f32) = (-2000.0, -8.0);

#[test]
fn new_depth_bias_removes_interior_outline_artifacts() {
    let torus = mesh::Mesh::load("builtin:torus:40000").unwrap();
    let skull = shared_model("skull/skull.obj");
    let default = Style::report().outline;
    let new_bias = (default.depth_bias_constant, default.depth_bias_slope);
    with_gpu(|gpu| {
        let cam = Camera::parse("30,40").unwrap();
        let report = artifact_count(gpu, &torus, cam, REPORT_BIAS.0, REPORT_BIAS.1);
        let new = artifact_count(gpu, &torus, cam, new_bias.0, new_bias.1);
        println!(
            "torus: interior outline pixels (any silhouette edge, visible silhouette): report bias {REPORT_BIAS:?}: {report:?}; new default {new_bias:?}: {new:?}"
        );
        assert_eq!(
            new,
            (0, 0),
            "the new default must show no interior outline pixels on the torus"
        );
        let edges = artifact_count_with(gpu, &torus, cam, 0.0, 0.0, OutlineMethod::Edges);
        println!("torus: silhouette-edge outline: {edges:?}");
        assert_eq!(edges, (0, 0), "the edges outline must show none either");
        // The positive control: a bias that pulls the back-face lines towards the camera
        // puts them over the front surface, and the counter must see it (so the zeros
        // above are measured, not a counter that cannot count).
        let pulled = artifact_count(gpu, &torus, cam, PULLED_BIAS.0, PULLED_BIAS.1);
        println!("torus: bias {PULLED_BIAS:?} (lines pulled forward): {pulled:?}");
        assert!(
            pulled.0 >= 100 && pulled.1 >= 10,
            "lines pulled over the surface must count as artifacts: {pulled:?}"
        );
        if let Some(skull) = &skull {
            let cam = Camera::default();
            let report = artifact_count(gpu, skull, cam, REPORT_BIAS.0, REPORT_BIAS.1);
            let new = artifact_count(gpu, skull, cam, new_bias.0, new_bias.1);
            println!(
                "skull: interior outline pixels (any silhouette edge, visible silhouette): report bias {REPORT_BIAS:?}: {report:?}; new default {new_bias:?}: {new:?}"
            );
            assert!(
                new.1 * 10 <= report.1,
                "the new default should remove the report's jaw artifacts: {new:?} vs {report:?}"
            );
            // The edges outline: about half the report's own interior pixels, all in the
            // teeth, where small folds run deeper than its offset behind the surface.
            let edges = artifact_count_with(gpu, skull, cam, 0.0, 0.0, OutlineMethod::Edges);
            println!("skull: silhouette-edge outline: {edges:?}");
            assert!(
                edges.1 * 3 <= report.1 * 2,
                "edges outline: {edges:?} vs {report:?}"
            );
        }
    });
}

#[test]
#[ignore = "exploration: prints artifact counts for a grid of depth biases"]
fn depth_bias_sweep() {
    let torus = mesh::Mesh::load("builtin:torus:40000").unwrap();
    let skull = shared_model("skull/skull.obj").unwrap();
    with_gpu(|gpu| {
        for (c, s) in [
            (0.0, 0.0),
            (1.0, 0.0),
            (1.0, 1.0),
            (4.0, 2.0),
            (8.0, 4.0),
            (16.0, 8.0),
            (30.0, 5.0),
            (64.0, 16.0),
        ] {
            let t = artifact_count(gpu, &torus, Camera::parse("30,40").unwrap(), c, s);
            let k = artifact_count(gpu, &skull, Camera::default(), c, s);
            println!("bias constant {c:>5} slope {s:>5}: torus {t:?}, skull {k:?} (any edge, visible silhouette)");
        }
    });
}
