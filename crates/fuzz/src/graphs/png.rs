//! `png-header`: PNG files with random headers and correct CRCs.

use std::path::Path;

use crate::rng::Rng;
use crate::targets::Input;

use super::pick_of;

/// A PNG whose header is random (dimensions, bit depth, colour type, interlace) over a small
/// valid image's data, with the chunk CRCs recomputed so that the decoder believes it.
pub fn png_file(rng: &mut Rng, corpus: &[(String, Vec<u8>)]) -> Vec<u8> {
    let mut bytes = match corpus.iter().filter(|(n, _)| n.ends_with(".png")).count() {
        0 => small_png(),
        _ => {
            let pngs: Vec<&(String, Vec<u8>)> =
                corpus.iter().filter(|(n, _)| n.ends_with(".png")).collect();
            pick_of(rng, &pngs).1.clone()
        }
    };
    if bytes.len() < 33 || &bytes[12..16] != b"IHDR" {
        bytes = small_png();
    }
    let dims = [
        0u32,
        1,
        2,
        255,
        4096,
        16385,
        20_000,
        65_536,
        70_000,
        1 << 30,
        u32::MAX,
    ];
    let mut put = |at: usize, v: u32| bytes[at..at + 4].copy_from_slice(&v.to_be_bytes());
    put(16, *pick_of(rng, &dims));
    put(20, *pick_of(rng, &dims));
    bytes[24] = *pick_of(rng, &[1u8, 2, 4, 8, 16, 3, 0]);
    bytes[25] = *pick_of(rng, &[0u8, 2, 3, 4, 6, 1, 7]);
    bytes[28] = *pick_of(rng, &[0u8, 1, 2]);
    if rng.below(4) != 0 {
        let crc = crc32(&bytes[12..29]);
        bytes[29..33].copy_from_slice(&crc.to_be_bytes());
    }
    if rng.below(3) == 0 {
        // Cut the file short, or add a random chunk.
        let keep = 33 + rng.below(bytes.len() - 32);
        bytes.truncate(keep);
    }
    bytes
}

fn small_png() -> Vec<u8> {
    toonvk::RgbaImage {
        width: 3,
        height: 2,
        pixels: vec![90; 24],
    }
    .png_bytes()
    .expect("a small PNG")
}

/// CRC-32 (IEEE), as PNG chunks carry it.
fn crc32(bytes: &[u8]) -> u32 {
    let mut c = 0xffff_ffffu32;
    for &b in bytes {
        c ^= u32::from(b);
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xedb8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}

/// `png-header`: the image loader under a low pixel limit: no panic, and a header over
/// the limit is refused before decoding.
pub fn png_header(input: &Input, work: &Path) {
    let path = work.join("header.png");
    let bytes = &input.files[0].1;
    std::fs::write(&path, bytes).expect("write");
    mesh::files::set_image_pixel_limit(4_000_000);
    let r = toonvk::images::load_image(&path);
    if bytes.len() >= 24 && &bytes[12..16] == b"IHDR" {
        let w = u32::from_be_bytes([bytes[16], bytes[17], bytes[18], bytes[19]]);
        let h = u32::from_be_bytes([bytes[20], bytes[21], bytes[22], bytes[23]]);
        if u64::from(w) * u64::from(h) > 4_000_000 {
            assert!(r.is_err(), "a {w}x{h} header over the limit was decoded");
        }
    }
}
