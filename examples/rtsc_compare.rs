//! The toonvk side of `scripts/compare-rtsc.sh` (rtsc itself is GPL: the script builds and
//! runs it outside the repository; nothing of it is here).
//!
//! - `rtsc_compare view MODEL YAW PITCH WIDTH HEIGHT`: prints the view for both programs:
//!   line 1, the 4×4 world-to-camera matrix rtsc reads from `MODEL.xf` (row by row);
//!   line 2, toonvk's render options for the same camera (eye at 5 bounding radii, rtsc's
//!   default distance; trimesh2's field of view, 0.7 across the window diagonal).
//! - `rtsc_compare score OURS.png THEIRS.png [OURS_BASE.png THEIRS_BASE.png]`: precision,
//!   recall and F1 of the line pixels (darker than 128) at 2 px, and, with the base pictures
//!   (the same without suggestive contours), the ratio of the suggestive contours' ink.

use glam::Vec3;

/// A binary PPM (P6, 8 bits), as rtsc's `I` key writes it, as grey.
fn read_ppm(path: &str) -> image::GrayImage {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut fields = Vec::new();
    let mut i = 0;
    while fields.len() < 4 {
        while bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        if bytes[i] == b'#' {
            while bytes[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        let start = i;
        while !bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        fields.push(String::from_utf8_lossy(&bytes[start..i]).into_owned());
    }
    assert_eq!(fields[0], "P6", "{path}: not a binary PPM");
    let (w, h): (u32, u32) = (fields[1].parse().unwrap(), fields[2].parse().unwrap());
    let data = &bytes[i + 1..];
    image::GrayImage::from_fn(w, h, |x, y| {
        let o = 3 * (y * w + x) as usize;
        let l = 0.299 * data[o] as f32 + 0.587 * data[o + 1] as f32 + 0.114 * data[o + 2] as f32;
        image::Luma([l.round() as u8])
    })
}

fn lines(path: &str) -> (u32, u32, Vec<bool>, f64) {
    let img = if path.ends_with(".ppm") {
        read_ppm(path)
    } else {
        image::open(path)
            .unwrap_or_else(|e| panic!("{path}: {e}"))
            .to_luma8()
    };
    let ink: f64 = img.pixels().map(|p| 1.0 - p.0[0] as f64 / 255.0).sum();
    let dark = img.pixels().map(|p| p.0[0] < 128).collect();
    (img.width(), img.height(), dark, ink)
}

/// The share of `a`'s line pixels with one of `b`'s within `r` pixels.
fn near_share(w: u32, h: u32, a: &[bool], b: &[bool], r: i64) -> f64 {
    let (mut n, mut hit) = (0u64, 0u64);
    for y in 0..h as i64 {
        for x in 0..w as i64 {
            if !a[(y * w as i64 + x) as usize] {
                continue;
            }
            n += 1;
            let found = (-r..=r).any(|dy| {
                (-r..=r).any(|dx| {
                    let (qx, qy) = (x + dx, y + dy);
                    dx * dx + dy * dy <= r * r
                        && qx >= 0
                        && qy >= 0
                        && qx < w as i64
                        && qy < h as i64
                        && b[(qy * w as i64 + qx) as usize]
                })
            });
            hit += found as u64;
        }
    }
    hit as f64 / n.max(1) as f64
}

fn view(args: &[String]) {
    let mesh = mesh::Mesh::load(&args[0]).expect("the model");
    let yaw: f32 = args[1].parse().unwrap();
    let pitch: f32 = args[2].parse().unwrap();
    let (w, h): (f32, f32) = (args[3].parse().unwrap(), args[4].parse().unwrap());
    let b = mesh.bounds;
    let target = b.center();
    let (y, p) = (yaw.to_radians(), pitch.to_radians());
    let dir = Vec3::new(p.cos() * y.sin(), p.sin(), p.cos() * y.cos());
    let eye = target + dir * 5.0 * b.radius();
    let view = glam::camera::rh::view::look_at_mat4(eye, target, Vec3::Y);
    let rows: Vec<String> = (0..4)
        .flat_map(|r| (0..4).map(move |c| (r, c)))
        .map(|(r, c)| format!("{:.9}", view.col(c)[r]))
        .collect();
    println!("{}", rows.join(" "));
    let fov = 2.0 * (0.35 * h / (w * w + h * h).sqrt()).atan();
    println!(
        "--camera-position={},{},{} --camera-target={},{},{} --camera-up=0,1,0 --fov={} --size={}x{}",
        eye.x,
        eye.y,
        eye.z,
        target.x,
        target.y,
        target.z,
        fov.to_degrees(),
        w,
        h
    );
}

fn score(args: &[String]) {
    let (w, h, ours, ours_ink) = lines(&args[0]);
    let (w2, h2, theirs, theirs_ink) = lines(&args[1]);
    assert_eq!((w, h), (w2, h2), "the pictures differ in size");
    let precision = near_share(w, h, &ours, &theirs, 2);
    let recall = near_share(w, h, &theirs, &ours, 2);
    let f1 = 2.0 * precision * recall / (precision + recall).max(1e-12);
    let mut line = format!("precision {precision:.3} recall {recall:.3} F1 {f1:.3}");
    if args.len() >= 4 {
        let (_, _, _, ours_base) = lines(&args[2]);
        let (_, _, _, theirs_base) = lines(&args[3]);
        let ratio = (ours_ink - ours_base) / (theirs_ink - theirs_base).max(1e-9);
        line += &format!(" suggestive-ink {ratio:.3}");
    }
    println!("{line}");
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("view") if args.len() == 6 => view(&args[1..]),
        Some("score") if args.len() == 3 || args.len() == 5 => score(&args[1..]),
        _ => {
            eprintln!("usage: rtsc_compare view MODEL YAW PITCH WIDTH HEIGHT | score OURS THEIRS [OURS_BASE THEIRS_BASE]");
            std::process::exit(2);
        }
    }
}
