//! What the binary's tests share: running `toonvk` on lavapipe with validation on, temporary
//! folders, and image comparison with FLIP.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `toonvk ARGS` in `dir` with the validation layer on (a message exits 3) on lavapipe.
pub fn toonvk(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_toonvk"))
        .args(args)
        .current_dir(dir)
        .env("TOONVK_VALIDATE", "1")
        .env("TOONVK_DEVICE", "driver:lavapipe")
        .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1")
        .env_remove("RUST_LOG")
        .output()
        .expect("run toonvk")
}

/// Like [`toonvk`], and the run must succeed.
pub fn ok(dir: &Path, args: &[&str]) -> Output {
    let o = toonvk(dir, args);
    assert!(o.status.success(), "toonvk {args:?} failed: {}", stderr(&o));
    o
}

/// A fresh folder, unique to this call (tests run in parallel).
pub fn temp_dir(name: &str) -> PathBuf {
    static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let d = std::env::temp_dir().join(format!("toonvk-cli-{}-{name}-{k}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// An image file decoded as RGBA8.
pub fn rgba(path: &Path) -> image::RgbaImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8()
}

/// Mean FLIP error between two images of the same size (0 identical, 1 opposite).
pub fn flip_mean(a: &image::RgbaImage, b: &image::RgbaImage) -> f32 {
    assert_eq!(a.dimensions(), b.dimensions(), "images differ in size");
    let rgb = |i: &image::RgbaImage| image::DynamicImage::ImageRgba8(i.clone()).to_rgb8();
    let (w, h) = a.dimensions();
    let fa = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(a));
    let fb = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(b));
    let err = nv_flip::flip(fa, fb, nv_flip::DEFAULT_PIXELS_PER_DEGREE);
    nv_flip::FlipPool::from_image(&err).mean()
}

/// Asserts FLIP(`reference`, `test`) ≤ `limit`; on failure writes both and their
/// difference beside `test` and names them.
pub fn assert_similar(reference: &Path, test: &Path, limit: f32) {
    let (a, b) = (rgba(reference), rgba(test));
    let mean = flip_mean(&a, &b);
    if mean > limit {
        let diff = image::RgbaImage::from_fn(a.width(), a.height(), |x, y| {
            let (p, q) = (a.get_pixel(x, y).0, b.get_pixel(x, y).0);
            let d = |k: usize| (p[k] as i32 - q[k] as i32).unsigned_abs() as u8;
            image::Rgba([d(0), d(1), d(2), 255])
        });
        let diff_path = test.with_extension("diff.png");
        diff.save(&diff_path).unwrap();
        panic!(
            "{} differs from {}: FLIP mean {mean:.4} > {limit} (difference: {})",
            test.display(),
            reference.display(),
            diff_path.display()
        );
    }
}

/// Runs `cmd` as a hostile-input case: validation on, lavapipe, no pipeline cache, no
/// standard input or output, standard error into `log`; killed after `deadline` (a hang is
/// a failure, not a stuck test). Returns its exit status, or why there is none.
pub fn run_case(
    mut cmd: Command,
    log: &Path,
    deadline: std::time::Duration,
) -> Result<std::process::ExitStatus, String> {
    use std::process::Stdio;
    let mut child = cmd
        .env("TOONVK_VALIDATE", "1")
        .env("TOONVK_DEVICE", "driver:lavapipe")
        .env("TOONVK_PIPELINE_CACHE", "off")
        .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1")
        .env_remove("RUST_LOG")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(log).map_err(|e| e.to_string())?)
        .spawn()
        .map_err(|e| e.to_string())?;
    let start = std::time::Instant::now();
    loop {
        if let Some(s) = child.try_wait().map_err(|e| e.to_string())? {
            return Ok(s);
        }
        if start.elapsed() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("still running after {deadline:?}"));
        }
        // Polling the exit (try_wait), not a fixed wait: the deadline bounds it.
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
}

/// Whether the outside tools a test needs are here (`have`); without them the test says
/// so and passes, unless TOONVK_REQUIRE_TRACE_TOOLS=1 (CI sets it), where it fails.
pub fn tools_present(have: bool, what: &str) -> bool {
    if !have {
        assert!(
            std::env::var("TOONVK_REQUIRE_TRACE_TOOLS").is_err(),
            "TOONVK_REQUIRE_TRACE_TOOLS is set but {what} is missing (scripts/setup-conformance.sh)"
        );
        println!("skipped: no {what} (scripts/setup-conformance.sh installs it)");
    }
    have
}

/// A closed box as OBJ lines, outward faces, material `name`, its vertices numbered from
/// `first` + 1 (for several boxes in one file).
pub fn box_obj(name: &str, c: [f32; 3], h: [f32; 3], first: usize) -> String {
    let mut t = format!("usemtl {name}\n");
    for dx in [-1.0, 1.0] {
        for dy in [-1.0, 1.0] {
            for dz in [-1.0, 1.0] {
                t += &format!(
                    "v {} {} {}\n",
                    c[0] + dx * h[0],
                    c[1] + dy * h[1],
                    c[2] + dz * h[2]
                );
            }
        }
    }
    for f in [
        [1, 2, 4, 3],
        [5, 7, 8, 6],
        [1, 5, 6, 2],
        [3, 4, 8, 7],
        [1, 3, 7, 5],
        [2, 6, 8, 4],
    ] {
        t += &format!(
            "f {} {} {} {}\n",
            f[0] + first,
            f[1] + first,
            f[2] + first,
            f[3] + first
        );
    }
    t
}
