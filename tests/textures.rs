//! Textures: palettes extracted from `spot`'s texture hold at most K colours, on the CPU and
//! in the rendered picture; a replacement texture reaches every material; a missing
//! replacement texture is an error naming the file.

mod common;

use common::{render_samples, shared_model, with_gpu};
use toonvk::gpu_mesh::GpuMesh;
use toonvk::images::load_image;
use toonvk::palette;
use toonvk::style::{apply_set, builtin, PaletteMode};
use toonvk::Camera;
use vk_core::vk;

fn distinct(pixels: &[u8]) -> usize {
    let mut c: Vec<[u8; 3]> = pixels.chunks_exact(4).map(|p| [p[0], p[1], p[2]]).collect();
    c.sort();
    c.dedup();
    c.len()
}

#[test]
fn spot_palette_mapping_has_at_most_k_colours() {
    let Some(dir) = common::models_dir() else {
        return;
    };
    let img = load_image(&dir.join("spot/spot_texture.png")).unwrap();
    assert!(distinct(&img.pixels) > 100, "the original has many colours");
    let texels = palette::sample_texels(&img.pixels);
    for k in [2usize, 4, 6, 8, 16] {
        for (name, p) in [
            ("kmeans", palette::kmeans(&texels, k, 20)),
            ("median-cut", palette::median_cut(&texels, k)),
        ] {
            assert!(
                p.len() <= k && p.len() >= k.min(2),
                "{name} {k}: {} colours",
                p.len()
            );
            let mapped = palette::map_image(&img.pixels, &p);
            let n = distinct(&mapped);
            assert!(n <= k, "{name} with K = {k}: {n} distinct texel colours");
            // And not fewer: every k-means colour is the mean of the texels nearest to it, so
            // each is used; a median-cut box mean can lose its texels to a neighbour's.
            let least = if name == "kmeans" {
                p.len()
            } else {
                p.len() * 3 / 4
            };
            assert!(
                n >= least,
                "{name} with K = {k}: only {n} of {} colours used",
                p.len()
            );
        }
    }
}

/// Squared error of `colors` against their nearest palette colour.
fn error(colors: &[[f32; 3]], p: &[[f32; 3]]) -> f64 {
    colors
        .iter()
        .map(|c| {
            p.iter()
                .map(|q| (0..3).map(|k| ((c[k] - q[k]) as f64).powi(2)).sum::<f64>())
                .fold(f64::INFINITY, f64::min)
        })
        .sum()
}

/// k-means on a generated texture (no model files needed): the result is a fixed point
/// (each colour the mean of the texels nearest to it), it is no worse than its median-cut
/// start, and it finds the gradient's k strata, not k of its first texels.
#[test]
fn kmeans_converges_to_the_means_of_its_clusters() {
    // A 64x64 texture: four colour regions, each a small gradient.
    let bases = [
        [0.9, 0.1, 0.1],
        [0.1, 0.7, 0.2],
        [0.2, 0.2, 0.9],
        [0.95, 0.9, 0.3],
    ];
    let mut pixels = Vec::new();
    for y in 0..64u32 {
        for x in 0..64u32 {
            let b = bases[((y / 32) * 2 + x / 32) as usize];
            let e = (x % 32) as f32 / 32.0 * 0.08;
            pixels.extend([b[0] - e, b[1] + e, b[2]].map(|c| (c.clamp(0.0, 1.0) * 255.0) as u8));
            pixels.push(255);
        }
    }
    let texels = palette::sample_texels(&pixels);
    let k = 4;
    let p = palette::kmeans(&texels, k, 50);
    assert_eq!(p.len(), k);
    for (i, c) in p.iter().enumerate() {
        let members: Vec<&[f32; 3]> = texels
            .iter()
            .filter(|t| {
                let d = |q: &[f32; 3]| (0..3).map(|k| (t[k] - q[k]).powi(2)).sum::<f32>();
                p.iter().enumerate().all(|(j, q)| j == i || d(c) <= d(q))
            })
            .collect();
        assert!(!members.is_empty(), "colour {i} {c:?} has no texels");
        for ch in 0..3 {
            let mean = members.iter().map(|m| m[ch]).sum::<f32>() / members.len() as f32;
            assert!(
                (mean - c[ch]).abs() < 2e-3,
                "colour {i}: {c:?}, mean of its texels {mean} on channel {ch}"
            );
        }
    }
    let start = palette::median_cut(&texels, k);
    assert!(error(&texels, &p) <= error(&texels, &start) + 1e-9);
    // Each region's mean colour is found.
    for b in bases {
        let mean = [b[0] - 0.04, b[1] + 0.04, b[2]];
        assert!(
            p.iter()
                .any(|q| (0..3).all(|ch| (q[ch] - mean[ch]).abs() < 0.02)),
            "{mean:?} not in {p:?}"
        );
    }
}

#[test]
fn rendered_palette_has_at_most_k_colours() {
    let Some(mesh) = shared_model("spot/spot.obj") else {
        return;
    };
    let k = 5;
    let mut style = builtin("ink").unwrap();
    style = apply_set(&style, "shading.base_color=[1.0, 1.0, 1.0]").unwrap();
    style.texture.enabled = true;
    style.texture.palette = PaletteMode::Kmeans;
    style.texture.palette_size = k;
    style.outline.enabled = false;
    style.lines.contours = false;
    style.lines.suggestive = false;
    style.background = [1.0, 0.0, 1.0]; // magenta: not in spot's palette
    let camera = Camera::parse("210,10").unwrap();
    let img = with_gpu(|gpu| {
        render_samples(
            gpu,
            &mesh,
            camera,
            &style,
            (320, 240),
            vk::SampleCountFlags::TYPE_1,
        )
    });
    let object: Vec<u8> = img
        .pixels
        .chunks_exact(4)
        .filter(|p| p[..3] != [255, 0, 255])
        .flatten()
        .copied()
        .collect();
    assert!(object.len() > 4 * 5000, "spot should cover the picture");
    let n = distinct(&object);
    println!("rendered colours with a {k}-colour palette: {n}");
    assert!(n <= k as usize, "{n} colours with a palette of {k}");
    // The lower bound: this view of spot shows most of the palette, not one flat colour.
    assert!(n >= k as usize - 1, "{n} colours with a palette of {k}");
}

#[test]
fn replacement_texture_must_exist() {
    let mesh = mesh::Mesh::load("builtin:cube").unwrap();
    let mut style = builtin("report").unwrap();
    style.texture.file = Some("/nonexistent/replacement.png".into());
    let err = with_gpu(|gpu| {
        GpuMesh::upload(&gpu.device, &mesh, &style.texture)
            .err()
            .map(|e| e.to_string())
    });
    let err = err.expect("an error");
    assert!(err.contains("/nonexistent/replacement.png"), "{err}");
}

#[test]
fn every_holodeck_material_draws_with_a_replacement_texture() {
    let Some(mesh) = shared_model("holodeck/holodeck.obj") else {
        return;
    };
    let Some(dir) = common::models_dir() else {
        return;
    };
    let mut style = builtin("report").unwrap();
    style.texture.file = Some(dir.join("spot/spot_texture.png"));
    let ranges = with_gpu(|gpu| {
        let m = GpuMesh::upload(&gpu.device, &mesh, &style.texture).unwrap();
        m.ranges().iter().map(|r| r.textured).collect::<Vec<_>>()
    });
    assert_eq!(ranges.len(), 7);
    assert!(
        ranges.iter().all(|t| *t),
        "every material should be textured: {ranges:?}"
    );
}
