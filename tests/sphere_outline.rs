//! Analytic test: a sphere of radius R seen from distance D with vertical field of view F
//! has an image-space silhouette radius r = f·R/√(D²−R²), f = (H/2)/tan(F/2). The outline
//! pass draws back-face edges as lines of width w centred on the silhouette; the model
//! covers their inner half, so the picture shows the surface out to r and black from r to
//! r + w/2. Both edges must lie within 1.5 px of those radii, in every direction.

mod common;

use common::{classify, lit, render_samples, sample_counts, with_gpu, Class};
use toonvk::{Camera, Style};

const SIZE: u32 = 512;
const R: f32 = 1.0;
const D: f32 = 4.0;
const FOV: f32 = 40.0;

fn expected_radius() -> f32 {
    let f = (SIZE as f32 / 2.0) / (FOV.to_radians() / 2.0).tan();
    f * R / (D * D - R * R).sqrt()
}

/// Along each of 360 rays from the image centre (0.1-px steps): the last radius where the
/// pixel is not background, and the radius where the first line pixel starts (the outer
/// edge of the surface; anti-aliased grey at the line's outer edge is not surface).
fn edges(img: &toonvk::RgbaImage) -> Vec<(f32, f32)> {
    let c = SIZE as f32 / 2.0;
    (0..360)
        .map(|deg| {
            let (s, co) = (deg as f32).to_radians().sin_cos();
            let (mut outer, mut inner) = (0.0f32, None);
            let mut r = 0.0f32;
            while r < c - 1.0 {
                let (x, y) = (c + r * co, c + r * s);
                match classify(img.pixel(x as u32, y as u32)) {
                    Class::Background => {}
                    Class::Line => {
                        outer = r;
                        inner.get_or_insert(r);
                    }
                    Class::Surface => outer = r,
                }
                r += 0.1;
            }
            (outer, inner.unwrap_or(outer))
        })
        .collect()
}

fn sphere() -> mesh::Mesh {
    // Fine enough that the polygon's silhouette is within 0.01 px of the sphere's.
    mesh::Mesh::load("builtin:sphere:200000").unwrap()
}

fn camera() -> Camera {
    let mut c = Camera::parse(&format!("0,0,{D}")).unwrap();
    c.fov_y_deg = FOV;
    c
}

#[test]
fn outline_radius_matches_the_analytic_silhouette() {
    let mesh = sphere();
    let style = Style::report();
    let w = style.outline.width;
    for (samples, img) in renders(&mesh, &lit(style.clone(), "dir:0,0,-1")) {
        check_outline(samples, w, &img);
    }
}

/// The silhouette-edge outline (`outline.method = "edges"`): the same picture, the band
/// from r to r + w/2, drawn from the extracted silhouette edges instead of every back face.
#[test]
fn edges_outline_radius_matches_the_analytic_silhouette() {
    let mesh = sphere();
    let mut style = Style::report();
    style.outline.method = toonvk::style::OutlineMethod::Edges;
    let w = style.outline.width;
    for (samples, img) in renders(&mesh, &lit(style.clone(), "dir:0,0,-1")) {
        check_outline(samples, w, &img);
    }
}

/// The sphere at each sample count of 1 and 4 the device has.
fn renders(mesh: &mesh::Mesh, style: &Style) -> Vec<(u32, toonvk::RgbaImage)> {
    with_gpu(|gpu| {
        sample_counts(gpu)
            .into_iter()
            .map(|s| {
                let img = render_samples(gpu, mesh, camera(), style, (SIZE, SIZE), s);
                (s.as_raw(), img)
            })
            .collect()
    })
}

fn check_outline(samples: u32, w: f32, img: &toonvk::RgbaImage) {
    let r = expected_radius();
    let tol = 1.5;
    let e = edges(img);
    let worst_outer = e
        .iter()
        .map(|(o, _)| (o - (r + w / 2.0)).abs())
        .fold(0.0, f32::max);
    let worst_inner = e.iter().map(|(_, i)| (i - r).abs()).fold(0.0, f32::max);
    println!("{samples} sample(s): r = {r:.2} px; worst outer error {worst_outer:.2} px, worst surface error {worst_inner:.2} px");
    assert!(
        worst_outer <= tol,
        "{samples} sample(s): outline edge off by {worst_outer} px (r + w/2 = {})",
        r + w / 2.0
    );
    assert!(
        worst_inner <= tol,
        "{samples} sample(s): surface edge off by {worst_inner} px (r = {r})"
    );
}

#[test]
fn without_outline_the_surface_ends_at_the_silhouette() {
    let mesh = sphere();
    let mut style = Style::report();
    style.outline.enabled = false;
    for (samples, img) in renders(&mesh, &lit(style.clone(), "dir:0,0,-1")) {
        let r = expected_radius();
        let e = edges(&img);
        let worst = e.iter().map(|(o, _)| (o - r).abs()).fold(0.0, f32::max);
        println!("{samples} sample(s): r = {r:.2} px; worst edge error {worst:.2} px");
        assert!(
            worst <= 1.5,
            "{samples} sample(s): silhouette off by {worst} px"
        );
        assert!(
            img.pixels
                .chunks_exact(4)
                .all(|p| classify([p[0], p[1], p[2], p[3]]) != Class::Line),
            "no outline pixels expected"
        );
    }
}
