//! The SVG output against the picture of the same frame: the file parses with a real XML
//! parser (one group per line type, the outline first, paths with coordinates in the
//! picture), and its paths rasterised with resvg cover the PNG's line pixels: precision
//! and recall ≥ 0.9 at 2 px (pixels darker than mid-grey), on the sphere, the torus and the
//! skull (where ../shared/models has it), in the `ink` style with its outline, contours
//! and suggestive contours. Hidden lines must be gone: the torus's far contour is behind
//! its near tube.

mod common;

use common::{shared_model, with_gpu};
use toonvk::gpu_mesh::GpuMesh;
use toonvk::headless::Headless;
use toonvk::style::builtin;
use toonvk::svg::LineDrawing;
use toonvk::{Camera, RgbaImage, Scene};
use vk_core::vk;

const W: u32 = 480;
const H: u32 = 400;

fn dark(p: &[u8]) -> bool {
    (p[0] as u32 + p[1] as u32 + p[2] as u32) < 3 * 128
}

/// The picture and the SVG of one frame.
fn both(mesh: &mesh::Mesh, camera: &str) -> (RgbaImage, String) {
    let style = builtin("ink").unwrap();
    with_gpu(|gpu| {
        let gpu_mesh = GpuMesh::upload(&gpu.device, mesh, &style.texture).unwrap();
        let scene = Scene {
            mesh: &gpu_mesh,
            camera: Camera::parse(camera).unwrap(),
            style: &style,
        };
        let mut headless =
            Headless::with_samples(&gpu.device, W, H, vk::SampleCountFlags::TYPE_1).unwrap();
        let (image, frame) = headless.render_capture(&scene).unwrap();
        let svg = LineDrawing::build(&frame, &style, &mesh.name).to_svg();
        (image, svg)
    })
}

/// Checks the document's structure; returns the number of paths.
fn parse(svg: &str) -> usize {
    let doc = roxmltree::Document::parse(svg).expect("well-formed XML");
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    assert_eq!(root.attribute("width"), Some(W.to_string().as_str()));
    assert_eq!(
        root.attribute("viewBox"),
        Some(format!("0 0 {W} {H}").as_str())
    );
    let groups: Vec<&str> = root
        .children()
        .filter(|n| n.has_tag_name("g"))
        .filter_map(|g| g.attribute("id"))
        .collect();
    assert_eq!(
        groups,
        ["outline", "contours", "suggestive"],
        "one group per line type"
    );
    let mut paths = 0;
    for g in root.children().filter(|n| n.has_tag_name("g")) {
        assert!(g
            .attribute("stroke-width")
            .is_some_and(|w| w.parse::<f32>().is_ok()));
        for p in g.children().filter(|n| n.has_tag_name("path")) {
            paths += 1;
            let d = p.attribute("d").expect("path data");
            assert!(d.starts_with('M'), "{d}");
            for number in d.split(['M', 'L', ' ']).filter(|s| !s.is_empty()) {
                let v: f32 = number.parse().expect("a coordinate");
                assert!(
                    (-1.0..=(W.max(H) as f32 + 1.0)).contains(&v),
                    "{v} off the picture"
                );
            }
            if let Some(o) = p.attribute("stroke-opacity") {
                let o: f32 = o.parse().unwrap();
                assert!(o > 0.0 && o < 1.0);
            }
        }
    }
    paths
}

fn rasterise(svg: &str) -> Vec<u8> {
    let tree = resvg::usvg::Tree::from_str(svg, &resvg::usvg::Options::default()).unwrap();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(W, H).unwrap();
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::identity(),
        &mut pixmap.as_mut(),
    );
    // Premultiplied RGBA over the white background rect: already opaque.
    pixmap.data().to_vec()
}

/// The share of `a`'s dark pixels with a dark pixel of `b` within 2 px.
fn within(a: &[u8], b: &[u8]) -> f32 {
    let (w, h) = (W as i64, H as i64);
    let at = |img: &[u8], x: i64, y: i64| dark(&img[4 * (y * w + x) as usize..]);
    let (mut n, mut hit) = (0, 0);
    for y in 0..h {
        for x in 0..w {
            if !at(a, x, y) {
                continue;
            }
            n += 1;
            let found = (-2..=2i64).any(|dy| {
                (-2..=2i64).any(|dx| {
                    let (qx, qy) = (x + dx, y + dy);
                    dx * dx + dy * dy <= 4
                        && qx >= 0
                        && qy >= 0
                        && qx < w
                        && qy < h
                        && at(b, qx, qy)
                })
            });
            hit += found as usize;
        }
    }
    hit as f32 / n.max(1) as f32
}

fn check(name: &str, mesh: &mesh::Mesh, camera: &str) {
    let (png, svg) = both(mesh, camera);
    let paths = parse(&svg);
    let raster = rasterise(&svg);
    let precision = within(&raster, &png.pixels);
    let recall = within(&png.pixels, &raster);
    let lines = png.pixels.chunks_exact(4).filter(|p| dark(p)).count();
    println!(
        "{name}: {paths} paths, {} bytes; {lines} line pixels in the PNG; SVG precision {precision:.3}, recall {recall:.3}",
        svg.len()
    );
    if precision < 0.9 || recall < 0.9 {
        let dir = common::temp_path(&format!("svg-{name}"));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("lines.svg"), &svg).unwrap();
        png.save_png(&dir.join("lines.png")).unwrap();
        panic!(
            "{name}: SVG precision {precision}, recall {recall} (files in {})",
            dir.display()
        );
    }
}

#[test]
fn the_sphere_svg_matches_its_picture() {
    check(
        "sphere",
        &mesh::Mesh::load("builtin:sphere:20000").unwrap(),
        "20,10",
    );
}

#[test]
fn the_torus_svg_matches_its_picture_without_hidden_lines() {
    check(
        "torus",
        &mesh::Mesh::load("builtin:torus:20000").unwrap(),
        "10,20",
    );
}

#[test]
fn the_skull_svg_matches_its_picture() {
    let Some(mesh) = shared_model("skull/skull.obj") else {
        return;
    };
    check("skull", &mesh, "25,15");
}
