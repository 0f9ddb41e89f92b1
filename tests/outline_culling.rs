//! The outline's occlusion culling (`src/passes/outline/cull.rs`) leaves the picture
//! exactly as drawing every back face does, and culls: closed models, an open one seen
//! from both sides, views with big faces, faces off the image and behind the eye, odd
//! target sizes (partial tiles) and wide lines.

mod common;

use common::{shared_model, with_gpu};
use toonvk::gpu_mesh::GpuMesh;
use toonvk::headless::Headless;
use toonvk::style::{builtin, Style};
use toonvk::{Camera, Gpu, RgbaImage, Scene};
use vk_core::vk;

/// Renders with one sample (culling needs a depth copy) and returns the picture and the
/// faces the culling kept (None when it did not run).
fn render(
    gpu: &Gpu,
    mesh: &GpuMesh,
    camera: Camera,
    style: &Style,
    size: (u32, u32),
) -> (RgbaImage, Option<(u32, u32)>) {
    let (image, kept, _) = render_counts(gpu, mesh, camera, style, size);
    (image, kept)
}

/// As [`render`], with the lines drawn when each edge is drawn once.
fn render_counts(
    gpu: &Gpu,
    mesh: &GpuMesh,
    camera: Camera,
    style: &Style,
    size: (u32, u32),
) -> (RgbaImage, Option<(u32, u32)>, Option<u32>) {
    let mut headless =
        Headless::with_samples(&gpu.device, size.0, size.1, vk::SampleCountFlags::TYPE_1)
            .expect("target");
    let scene = Scene {
        mesh,
        camera,
        style,
    };
    let image = headless.render(&scene).expect("render");
    let r = headless.renderer();
    let kept = r.outline_kept_faces().expect("count");
    (image, kept, r.outline_drawn_edges().expect("count"))
}

fn differing_pixels(a: &RgbaImage, b: &RgbaImage) -> usize {
    assert_eq!((a.width, a.height), (b.width, b.height));
    a.pixels
        .chunks_exact(4)
        .zip(b.pixels.chunks_exact(4))
        .filter(|(p, q)| p != q)
        .count()
}

/// One case: a model, a camera, a size and a line width.
struct Case {
    name: String,
    mesh: mesh::Mesh,
    camera: Camera,
    size: (u32, u32),
    width: f32,
    /// The largest share of all faces the culling may keep (it must cull something).
    max_kept: f32,
}

fn camera(yaw: f32, pitch: f32, fit_times: Option<f32>, mesh: &mesh::Mesh) -> Camera {
    let mut c = Camera::parse(&format!("{yaw},{pitch}")).unwrap();
    if let Some(k) = fit_times {
        c.distance = Some(c.fit_distance(&mesh.bounds, 1.0) * k);
    }
    c
}

/// Generated cases: name, model, yaw, pitch, distance (times the fitting one), size, line
/// width, the largest share of faces kept.
type Row = (
    &'static str,
    &'static str,
    f32,
    f32,
    Option<f32>,
    (u32, u32),
    f32,
    f32,
);
const ROWS: &[Row] = &[
    (
        "blob",
        "builtin:blob",
        30.0,
        20.0,
        None,
        (320, 240),
        5.0,
        0.45,
    ),
    (
        "blob, odd size, wide lines",
        "builtin:blob",
        -70.0,
        -35.0,
        None,
        (203, 157),
        14.0,
        0.45,
    ),
    // Close: big faces, part of the model off the image.
    (
        "blob close up",
        "builtin:blob",
        10.0,
        5.0,
        Some(0.55),
        (320, 240),
        5.0,
        0.1,
    ),
    // A width of 8k + 4 and a partial row of tiles: the right column of tiles is half
    // wide (one vec4 a row).
    (
        "torus",
        "builtin:torus",
        0.0,
        35.0,
        None,
        (324, 244),
        5.0,
        0.35,
    ),
    // 168 faces: faces far bigger than 16 tiles (kept without a test).
    (
        "coarse sphere",
        "builtin:sphere:200",
        15.0,
        10.0,
        None,
        (320, 240),
        5.0,
        0.8,
    ),
    // Open: a height field (a plate facing +Z) seen from its front and from behind, where
    // every face in view is a back face.
    (
        "bump from the front",
        "builtin:bump",
        20.0,
        30.0,
        None,
        (320, 240),
        5.0,
        0.05,
    ),
    (
        "bump from behind",
        "builtin:bump",
        200.0,
        30.0,
        None,
        (320, 240),
        5.0,
        1.0,
    ),
];

fn cases() -> Vec<Case> {
    let case = |name: String, mesh: &mesh::Mesh, cam: Camera, size, width, max_kept| Case {
        name,
        mesh: mesh.clone(),
        camera: cam,
        size,
        width,
        max_kept,
    };
    let mut out: Vec<Case> = ROWS
        .iter()
        .map(|&(name, model, yaw, pitch, fit, size, width, max_kept)| {
            let m = mesh::Mesh::load(model).unwrap();
            let cam = camera(yaw, pitch, fit, &m);
            case(name.to_owned(), &m, cam, size, width, max_kept)
        })
        .collect();
    // A turn around the torus with wide lines: the views put silhouettes at every offset
    // within the 8-pixel tiles, so a box that did not reach as far as the lines would
    // drop a line that shows in some of them.
    let torus = mesh::Mesh::load("builtin:torus").unwrap();
    for yaw in (0..360).step_by(20) {
        let cam = camera(yaw as f32, 25.0, None, &torus);
        let name = format!("torus at {yaw} degrees, 11-px lines");
        out.push(case(name, &torus, cam, (256, 192), 11.0, 0.5));
    }
    for (rel, yaw) in [("spot/spot.obj", 40.0), ("skull/skull.obj", -20.0)] {
        if let Some(m) = shared_model(rel) {
            let cam = camera(yaw, 10.0, None, &m);
            out.push(case(rel.to_owned(), &m, cam, (400, 300), 5.0, 0.4));
        }
    }
    out
}

#[test]
fn culled_back_face_lines_draw_exactly_the_same_picture() {
    with_gpu(|gpu| {
        for case in cases() {
            let mut style = builtin("report").unwrap();
            style.outline.width = case.width;
            // Every case culls, small meshes too (they are culled from 5000 faces by default).
            style.outline.cull_min_faces = 0;
            let gpu_mesh = GpuMesh::upload(&gpu.device, &case.mesh, &style.texture).unwrap();
            let (culled, kept) = render(gpu, &gpu_mesh, case.camera, &style, case.size);
            style.outline.cull = false;
            let (all, none) = render(gpu, &gpu_mesh, case.camera, &style, case.size);
            assert_eq!(none, None, "{}: cull = false still culled", case.name);
            let (kept, faces) = kept.unwrap_or_else(|| panic!("{}: no culling ran", case.name));
            let share = kept as f32 / faces as f32;
            let differ = differing_pixels(&culled, &all);
            println!(
                "{}: kept {kept} of {faces} faces ({:.0} %), {differ} pixels differ",
                case.name,
                100.0 * share
            );
            if differ > 0 {
                culled.save_png(&common::temp_path("culled.png")).unwrap();
                all.save_png(&common::temp_path("all-faces.png")).unwrap();
            }
            assert_eq!(
                differ,
                0,
                "{}: the culled outline differs (pictures in {})",
                case.name,
                common::temp_path("").display()
            );
            assert!(
                share <= case.max_kept,
                "{}: kept {:.0} % of the faces",
                case.name,
                100.0 * share
            );
        }
    });
}

#[test]
fn culling_runs_only_where_it_cannot_change_the_picture() {
    with_gpu(|gpu| {
        let mesh = mesh::Mesh::load("builtin:blob").unwrap();
        let cam = camera(0.0, 0.0, None, &mesh);
        let report = builtin("report").unwrap();
        let gpu_mesh = GpuMesh::upload(&gpu.device, &mesh, &report.texture).unwrap();
        let culls_mesh = |mesh: &GpuMesh, style: &Style, samples| {
            let mut h = Headless::with_samples(&gpu.device, 64, 48, samples).unwrap();
            let scene = Scene {
                mesh,
                camera: cam,
                style,
            };
            h.render(&scene).unwrap();
            h.renderer().outline_kept_faces().unwrap().is_some()
        };
        let culls = |style: &Style, samples| culls_mesh(&gpu_mesh, style, samples);
        let one = vk::SampleCountFlags::TYPE_1;
        assert!(culls(&report, one));
        // A bias that pulls lines forward could show a line the depth test rules out.
        let mut forward = report.clone();
        forward.outline.depth_bias_constant = -8.0;
        assert!(!culls(&forward, one));
        let mut hull = report.clone();
        hull.outline.method = toonvk::style::OutlineMethod::Hull;
        assert!(!culls(&hull, one));
        // A multisampled depth image cannot be copied out.
        if gpu.device.supports_samples(vk::SampleCountFlags::TYPE_4) {
            assert!(!culls(&report, vk::SampleCountFlags::TYPE_4));
        }
        // A mesh under `outline.cull_min_faces` faces is drawn whole (the culling would cost
        // more than it saves), unless the floor is lowered.
        let small = mesh::Mesh::load("builtin:blob:1000").unwrap();
        let small = GpuMesh::upload(&gpu.device, &small, &report.texture).unwrap();
        assert!(small.triangles < report.outline.cull_min_faces as usize);
        let culls_small = |style: &Style| culls_mesh(&small, style, one);
        assert!(!culls_small(&report));
        // Its back faces' edges are still drawn once each, found by facing alone.
        let edges_small = {
            let mut h = Headless::with_samples(&gpu.device, 64, 48, one).unwrap();
            let scene = Scene {
                mesh: &small,
                camera: cam,
                style: &report,
            };
            h.render(&scene).unwrap();
            h.renderer().outline_drawn_edges().unwrap()
        };
        assert!(edges_small.is_some_and(|e| e > 0), "{edges_small:?}");
        let mut lowered = report.clone();
        lowered.outline.cull_min_faces = 0;
        assert!(culls_small(&lowered));
    });
}

/// The culling's measure (`Headless::outline_faces_shown`, what `toonvk bench` reports the
/// culling against): the faces whose lines show are all back faces as seen from the eye
/// (their plane faces away from it: the outline draws back faces only), there are some,
/// and the culling kept at least as many as show, and at least those whose lines pass the
/// model's depth test, of which those that show are some. Writing each corner's number
/// instead of its face's into the face-number target fails it (front faces and
/// out-of-range numbers appear).
#[test]
fn the_faces_whose_lines_show_are_back_faces_and_no_more_than_those_kept() {
    with_gpu(|gpu| {
        let style = builtin("report").unwrap();
        for (model, yaw, pitch) in [
            ("builtin:blob", 30.0, 20.0),
            ("builtin:torus:8000", -40.0, 35.0),
        ] {
            let mesh = mesh::Mesh::load(model).unwrap();
            let camera = camera(yaw, pitch, None, &mesh);
            let gpu_mesh = GpuMesh::upload(&gpu.device, &mesh, &style.texture).unwrap();
            let size = (320, 240);
            let mut headless =
                Headless::with_samples(&gpu.device, size.0, size.1, vk::SampleCountFlags::TYPE_1)
                    .unwrap();
            let scene = Scene {
                mesh: &gpu_mesh,
                camera,
                style: &style,
            };
            headless.render(&scene).unwrap();
            let (kept, faces) = headless.renderer().outline_kept_faces().unwrap().unwrap();
            let measure = headless.outline_faces_shown(&scene).unwrap().unwrap();
            let shown = measure.shown;
            assert!(!shown.is_empty(), "{model}: some back face's lines show");
            // Those in front of the model: every face that shows is among them (its last
            // pixel passed the depth test against the model and the lines), the culling
            // kept them all, and on a closed mesh neighbours' 5-pixel lines hide some.
            let unoccluded = measure
                .unoccluded
                .expect("lavapipe has fragmentStoresAndAtomics");
            let missing: Vec<_> = shown
                .iter()
                .filter(|f| unoccluded.binary_search(f).is_err())
                .collect();
            assert!(
                missing.is_empty(),
                "{model}: faces {missing:?} show but were not found in front of the model"
            );
            assert!(
                unoccluded.len() as u32 <= kept,
                "{model}: {} faces in front of the model, the culling kept {kept}",
                unoccluded.len()
            );
            assert!(
                unoccluded.len() > shown.len(),
                "{model}: as many faces in front of the model ({}) as show",
                unoccluded.len()
            );
            assert!(
                shown.len() as u32 <= kept,
                "{model}: {} faces show, the culling kept {kept}",
                shown.len()
            );
            let eye = toonvk::frame::FrameParams::new(
                &camera,
                &style,
                &mesh.bounds,
                [size.0, size.1],
                gpu_mesh.feature_size,
            )
            .eye;
            let p = |i: u32| glam::Vec3::from(mesh.vertices[i as usize].position);
            for &f in &shown {
                assert!(f < faces, "{model}: face {f} of {faces}");
                let t = &mesh.indices[3 * f as usize..][..3];
                let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
                let n = (b - a).cross(c - a);
                let facing = n.dot(eye - a) / (n.length() * (eye - a).length()).max(1e-12);
                assert!(facing < 1e-3, "{model}: face {f} faces the eye ({facing})");
            }
            eprintln!(
                "{model}: {} faces show, {} in front of the model, {kept} kept of {faces}",
                shown.len(),
                unoccluded.len()
            );
        }
    });
}

/// `outline.each_edge_once`: the kept back faces' edges are drawn once each, a shared edge
/// with the nearer of its faces' offsets (computed in the shader as the rasterizer's depth
/// bias), and the picture is pixel for pixel the one every kept face's three lines give,
/// with between half and all of their lines (half on a closed mesh's interior).
#[test]
fn each_edge_once_draws_the_same_picture_with_fewer_lines() {
    with_gpu(|gpu| {
        for case in cases() {
            let mut style = builtin("report").unwrap();
            style.outline.width = case.width;
            style.outline.cull_min_faces = 0;
            let gpu_mesh = GpuMesh::upload(&gpu.device, &case.mesh, &style.texture).unwrap();
            let draw = |style: &Style| {
                let (image, kept, edges) =
                    render_counts(gpu, &gpu_mesh, case.camera, style, case.size);
                (image, kept.map(|(k, _)| k), edges)
            };
            style.outline.each_edge_once = true;
            let (once, kept, edges) = draw(&style);
            // Under the culling's floor: the back faces by facing alone, before the frame.
            style.outline.cull_min_faces = u32::MAX;
            let (facing, no_occlusion, facing_edges) = draw(&style);
            assert_eq!(no_occlusion, None, "{}: the occlusion test ran", case.name);
            let facing_edges = facing_edges.expect("edges drawn by facing alone");
            style.outline.cull_min_faces = 0;
            style.outline.each_edge_once = false;
            let (faces, kept_faces, none) = draw(&style);
            style.outline.cull = false;
            let (every_face, _, _) = draw(&style);
            assert_eq!(
                none, None,
                "{}: each_edge_once = false drew edges",
                case.name
            );
            let (kept, edges) = (kept.unwrap(), edges.expect("edges were drawn"));
            // Each edge once, a face's own offset is in its depth test (its lines are drawn
            // with exactly that offset): no more faces kept than drawing faces keeps.
            let kept_faces = kept_faces.expect("faces kept");
            assert!(
                kept <= kept_faces,
                "{}: {kept} faces kept for their edges, {kept_faces} as faces",
                case.name
            );
            let differ = differing_pixels(&once, &faces);
            let facing_differ = differing_pixels(&facing, &every_face);
            println!(
                "{}: {kept} faces kept ({kept_faces} as faces), {edges} lines instead of {} ({:.0} %), {differ} pixels differ; \
                 by facing alone {facing_edges} lines, {facing_differ} pixels differ from every back face",
                case.name,
                3 * kept,
                100.0 * edges as f64 / (3 * kept).max(1) as f64
            );
            assert_eq!(
                facing_differ, 0,
                "{}: each back face's edge once, by facing alone, changed the picture",
                case.name
            );
            assert!(
                facing_edges >= edges,
                "{}: facing alone drew fewer lines",
                case.name
            );
            if differ > 0 {
                once.save_png(&common::temp_path("edges-once.png")).unwrap();
                faces
                    .save_png(&common::temp_path("every-face.png"))
                    .unwrap();
            }
            assert_eq!(
                differ,
                0,
                "{}: drawing each edge once changed the picture (pictures in {})",
                case.name,
                common::temp_path("").display()
            );
            assert!(
                edges <= 3 * kept,
                "{}: {edges} lines for {kept} faces",
                case.name
            );
            if kept > 100 {
                // Most kept back faces share most of their edges with other kept ones.
                assert!(
                    (edges as f64) < 0.75 * (3 * kept) as f64,
                    "{}: {edges} lines for {kept} faces: shared edges were not drawn once",
                    case.name
                );
            }
        }
    });
}
