//! Shading measured against analytic answers on a sphere of radius 1 seen from (0,0,4):
//! cel band counts, where the terminator rim and the Fresnel rim fall, and Gooch's warm and
//! cool poles. Each pixel's true normal comes from intersecting its view ray with the sphere.

mod common;

use common::{lit, render_samples, with_gpu};
use glam::Vec3;
use toonvk::style::{apply_set, builtin, ShadingModel};
use toonvk::{Camera, RgbaImage, Style};
use vk_core::vk;

const SIZE: u32 = 256;
const D: f32 = 4.0;
const FOV: f32 = 40.0;

fn sphere() -> mesh::Mesh {
    mesh::Mesh::load("builtin:sphere:100000").unwrap()
}

fn camera() -> Camera {
    let mut c = Camera::parse(&format!("0,0,{D}")).unwrap();
    c.fov_y_deg = FOV;
    c
}

/// View-space normal of the sphere at pixel (x, y), if the pixel's centre ray hits it at
/// least `margin` px inside the silhouette (so edge pixels are ignored).
fn normal_at(x: u32, y: u32) -> Option<Vec3> {
    let t = (FOV.to_radians() / 2.0).tan();
    let px = (2.0 * (x as f32 + 0.5) / SIZE as f32 - 1.0) * t;
    let py = (1.0 - 2.0 * (y as f32 + 0.5) / SIZE as f32) * t;
    let dir = Vec3::new(px, py, -1.0).normalize();
    let c = Vec3::new(0.0, 0.0, -D);
    // |s·dir − c|² = 1
    let b = dir.dot(c);
    let disc = b * b - (c.length_squared() - 1.0);
    if disc < 0.02 {
        return None; // outside, or within about 1.5 px of the silhouette
    }
    let s = b - disc.sqrt();
    Some((dir * s - c).normalize())
}

fn srgb_to_linear(c: u8) -> f32 {
    let c = c as f32 / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// A plain style for measuring: no outline, no specular, no terminator rim, no ambient,
/// lit from 60° to the side (head-on light puts the darkest bands in a sub-pixel ring at
/// the limb; from the side every band has area).
fn plain() -> Style {
    let mut s = lit(Style::report(), "dir:0.866,0,-0.5");
    s.outline.enabled = false;
    s.terminator.enabled = false;
    s.lighting.specular = [0.0; 3];
    s.lighting.ambient = [0.0; 3];
    s.lighting.lights[0].intensity = 1.0;
    s
}

/// One sample per pixel: every pixel is exactly one fragment's colour.
fn render1(gpu: &toonvk::Gpu, mesh: &mesh::Mesh, style: &Style) -> RgbaImage {
    render_samples(
        gpu,
        mesh,
        camera(),
        style,
        (SIZE, SIZE),
        vk::SampleCountFlags::TYPE_1,
    )
}

fn interior_colors(img: &RgbaImage) -> Vec<[u8; 3]> {
    let mut out = Vec::new();
    for y in 0..SIZE {
        for x in 0..SIZE {
            if normal_at(x, y).is_some() {
                let p = img.pixel(x, y);
                out.push([p[0], p[1], p[2]]);
            }
        }
    }
    out
}

#[test]
fn n_bands_give_n_levels() {
    let mesh = sphere();
    with_gpu(|gpu| {
        for n in 1..=8u32 {
            let mut style = plain();
            style.bands.count = n;
            style.bands.antialias = false;
            // One sample per pixel: every pixel is exactly one fragment's colour.
            let img = render1(gpu, &mesh, &style);
            let mut distinct: Vec<[u8; 3]> = interior_colors(&img);
            distinct.sort();
            distinct.dedup();
            assert_eq!(
                distinct.len(),
                n as usize,
                "{n} bands: colours {distinct:?}"
            );
            // And they are the predicted levels: Kd × (lo + (hi−lo)·i/(n−1)), sRGB-encoded.
            let [lo, hi] = style.lighting.clamp;
            let kd = 0.85f32;
            for c in &distinct {
                let v = srgb_to_linear(c[0]) / kd;
                let i = if n == 1 {
                    0.0
                } else {
                    (v - lo) / (hi - lo) * (n - 1) as f32
                };
                assert!(
                    (i - i.round()).abs() < 0.02 * n as f32,
                    "{n} bands: level {v} is not a band value"
                );
            }
            // With fwidth anti-aliasing the same n levels still cover almost every pixel.
            style.bands.antialias = true;
            let img = render1(gpu, &mesh, &style);
            let colors = interior_colors(&img);
            let on_levels = colors.iter().filter(|c| distinct.contains(c)).count();
            assert!(
                on_levels as f32 > 0.9 * colors.len() as f32,
                "{n} bands with AA: only {on_levels} of {} pixels on the band levels",
                colors.len()
            );
            if n > 1 {
                assert!(
                    on_levels < colors.len(),
                    "{n} bands with AA: band edges were not smoothed"
                );
            }
        }
    });
}

/// Fraction of `a` in `b` and of `b` in `a` (recall, precision) over pixels.
fn agreement(expected: &[bool], actual: &[bool]) -> (f32, f32) {
    let both = expected
        .iter()
        .zip(actual)
        .filter(|(e, a)| **e && **a)
        .count() as f32;
    let e = expected.iter().filter(|x| **x).count() as f32;
    let a = actual.iter().filter(|x| **x).count() as f32;
    (both / e.max(1.0), both / a.max(1.0))
}

#[test]
fn terminator_rim_lies_where_n_dot_l_is_below_0_16() {
    let mesh = sphere();
    let mut off = plain();
    off.bands.count = 0;
    let mut on = off.clone();
    on.terminator.enabled = true;
    // Light from the side so the terminator crosses the visible disc.
    off = lit(off, "dir:1,0,-0.3");
    on = lit(on, "dir:1,0,-0.3");
    let l = -Vec3::new(1.0, 0.0, -0.3).normalize();
    // At every sample count: MSAA changes only pixels on a polygon's edge, and the
    // comparison is of whole pictures with and without the rim.
    let pairs = with_gpu(|gpu| {
        common::sample_counts(gpu)
            .into_iter()
            .map(|s| {
                (
                    s.as_raw(),
                    render_samples(gpu, &mesh, camera(), &off, (SIZE, SIZE), s),
                    render_samples(gpu, &mesh, camera(), &on, (SIZE, SIZE), s),
                )
            })
            .collect::<Vec<_>>()
    });
    for (samples, a, b) in pairs {
        terminator_agrees(samples, &a, &b, l);
    }
}

fn terminator_agrees(samples: u32, a: &RgbaImage, b: &RgbaImage, l: Vec3) {
    let (mut expected, mut actual) = (Vec::new(), Vec::new());
    for y in 0..SIZE {
        for x in 0..SIZE {
            let Some(n) = normal_at(x, y) else { continue };
            let d = n.dot(l);
            let differs = a.pixel(x, y) != b.pixel(x, y);
            // Inside the band with a margin for interpolated normals; outside it with one.
            if (0.01..0.15).contains(&d) {
                expected.push(true);
                actual.push(differs);
            } else if !(-0.01..=0.17).contains(&d) {
                expected.push(false);
                actual.push(differs);
            }
        }
    }
    let (recall, precision) = agreement(&expected, &actual);
    println!("terminator rim, {samples} sample(s): recall {recall:.3}, precision {precision:.3}");
    assert!(
        recall >= 0.95 && precision >= 0.95,
        "{samples} sample(s): recall {recall}, precision {precision}"
    );
}

#[test]
fn fresnel_rim_follows_one_minus_n_dot_v_to_the_power() {
    let mesh = sphere();
    let mut style = plain();
    style = apply_set(&style, "shading.model=unlit").unwrap();
    style = apply_set(&style, "shading.base_color=[0.0, 0.0, 0.0]").unwrap();
    style.rim.enabled = true;
    style.rim.power = 3.0;
    style.rim.lift = 0.0;
    let img = with_gpu(|gpu| render1(gpu, &mesh, &style));
    let mut worst = 0.0f32;
    for y in 0..SIZE {
        for x in 0..SIZE {
            let Some(n) = normal_at(x, y) else { continue };
            // v points from the surface to the eye at the origin.
            let c = Vec3::new(0.0, 0.0, -D);
            let p = c + n;
            let v = -p.normalize();
            let expected = (1.0 - n.dot(v)).clamp(0.0, 1.0).powf(3.0);
            let got = srgb_to_linear(img.pixel(x, y)[0]);
            worst = worst.max((got - expected).abs());
        }
    }
    println!("Fresnel rim: worst error {worst:.4} (linear)");
    assert!(worst < 0.03, "rim differs from (1 - n.v)^3 by {worst}");
}

#[test]
fn gooch_is_warm_at_the_lit_pole_and_cool_at_the_dark_pole() {
    let mesh = sphere();
    let mut style = lit(builtin("gooch").unwrap(), "dir:1,0,0");
    assert_eq!(style.shading.model, ShadingModel::Gooch);
    style.outline.enabled = false;
    style.lighting.specular = [0.0; 3];
    let g = style.gooch.clone();
    let kd = Vec3::splat(0.85);
    let cool = Vec3::new(0.0, 0.0, g.blue) + kd * g.alpha;
    let warm = Vec3::new(g.yellow, g.yellow, 0.0) + kd * g.beta;
    let l = Vec3::new(-1.0, 0.0, 0.0); // toward the light
    let img = with_gpu(|gpu| render1(gpu, &mesh, &style));
    let mut worst = 0.0f32;
    let (mut warmest, mut coolest) = ((0.0f32, Vec3::ZERO), (0.0f32, Vec3::ZERO));
    for y in 0..SIZE {
        for x in 0..SIZE {
            let Some(n) = normal_at(x, y) else { continue };
            let t = (1.0 + n.dot(l)) / 2.0;
            let expected = cool.lerp(warm, t);
            let p = img.pixel(x, y);
            let got = Vec3::new(
                srgb_to_linear(p[0]),
                srgb_to_linear(p[1]),
                srgb_to_linear(p[2]),
            );
            worst = worst.max((got - expected).abs().max_element());
            if t > warmest.0 {
                warmest = (t, got);
            }
            if 1.0 - t > coolest.0 {
                coolest = (1.0 - t, got);
            }
        }
    }
    println!(
        "Gooch: worst error {worst:.4}; near the lit pole {:?}, near the dark pole {:?}",
        warmest.1, coolest.1
    );
    assert!(worst < 0.02, "Gooch colour off by {worst}");
    // The poles themselves lie on the silhouette; the pixels nearest them are within 0.05.
    assert!(
        (warmest.1 - warm).abs().max_element() < 0.05,
        "lit pole {:?} vs warm {warm:?}",
        warmest.1
    );
    assert!(
        (coolest.1 - cool).abs().max_element() < 0.05,
        "dark pole {:?} vs cool {cool:?}",
        coolest.1
    );
}

#[test]
fn the_normals_model_shows_each_pixel_s_view_space_normal() {
    let mesh = sphere();
    with_gpu(|gpu| {
        let mut style = plain();
        style.shading.model = ShadingModel::Normals;
        let img = render1(gpu, &mesh, &style);
        let (mut n, mut worst) = (0, 0i32);
        for y in (0..SIZE).step_by(3) {
            for x in (0..SIZE).step_by(3) {
                let Some(normal) = normal_at(x, y) else {
                    continue;
                };
                let p = img.pixel(x, y);
                let want = (normal * 0.5 + Vec3::splat(0.5)) * 255.0;
                for (k, w) in want.to_array().iter().enumerate() {
                    worst = worst.max((p[k] as i32 - w.round() as i32).abs());
                }
                n += 1;
            }
        }
        // The mesh's interpolated normals against the true sphere's: within 4 levels.
        assert!(
            n > 500 && worst <= 4,
            "{n} pixels, worst channel error {worst}"
        );
    });
}

/// `shading.two_sided = false` culls back faces (GL: `glEnable(GL_CULL_FACE)`): an open
/// plate seen from behind disappears, and a closed model looks the same either way.
#[test]
fn one_sided_drawing_leaves_out_back_faces_only() {
    with_gpu(|gpu| {
        let mut style = builtin("report").unwrap();
        style.outline.enabled = false;
        let one = vk::SampleCountFlags::TYPE_1;
        let model_pixels = |img: &RgbaImage| {
            img.pixels
                .chunks_exact(4)
                .filter(|p| p[..3] != [255, 255, 255])
                .count()
        };
        let bump = mesh::Mesh::load("builtin:bump").unwrap();
        let behind = Camera::parse("200,30").unwrap();
        let both = render_samples(gpu, &bump, behind, &style, (160, 120), one);
        let mut front_only = style.clone();
        front_only.shading.two_sided = false;
        let culled = render_samples(gpu, &bump, behind, &front_only, (160, 120), one);
        assert!(model_pixels(&both) > 2000, "{}", model_pixels(&both));
        assert_eq!(model_pixels(&culled), 0);
        let front = Camera::parse("20,30").unwrap();
        let a = render_samples(gpu, &bump, front, &style, (160, 120), one);
        let b = render_samples(gpu, &bump, front, &front_only, (160, 120), one);
        assert_eq!(
            a.pixels, b.pixels,
            "the plate's front looks different one-sided"
        );
        let blob = mesh::Mesh::load("builtin:blob").unwrap();
        let cam = Camera::default();
        let a = render_samples(gpu, &blob, cam, &style, (160, 120), one);
        let b = render_samples(gpu, &blob, cam, &front_only, (160, 120), one);
        assert_eq!(
            a.pixels, b.pixels,
            "a closed model looks different one-sided"
        );
    });
}
