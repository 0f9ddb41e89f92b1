//! `toonvk conformance --traces DIR`: the suite's bit-stable scenes as gfxreconstruct traces
//! with a piglit `traces.yml`, for Mesa CI's trace jobs (piglit's replayer replays each
//! trace, takes a screenshot of its last frame and compares the MD5 of its pixels).
//!
//! Why these scenes: piglit compares exact checksums, so a trace belongs there only if its
//! picture is the same bytes on every CPU. The measured spread decides
//! (conformance/spread/): a scene qualifies when no run on any CPU or lavapipe code path
//! differed from the reference in a single pixel. Smooth shading never does: lavapipe's sRGB
//! store depends on the CPU's rsqrt estimate (docs/conformance.md), and a gradient has
//! pixels near every rounding boundary.
//!
//! Why the viewer: gfxreconstruct ends a frame at `vkQueuePresentKHR` and the replayer's
//! screenshots are taken there, so a headless render (which never presents) is a trace of
//! zero frames. `toonvk view --frames 1 --present-path swapchain` draws the scene into a
//! swapchain image of the same size and presents it once; that image is byte for byte the
//! headless picture (checked here against the reference), so the checksum is the suite's.

use std::path::Path;
use std::process::Command;

use anyhow::{bail, Context, Result};
use md5::{Digest, Md5};
use toonvk::RgbaImage;

use super::{spread, Scene, Suite};

/// The gfxreconstruct capture layer.
const LAYER: &str = "VK_LAYER_LUNARG_gfxreconstruct";

/// MD5 of the picture's RGB bytes, rows top first: what piglit's replayer computes from the
/// screenshot (`hashlib.md5(PIL.Image.open(bmp).tobytes())`, the BMP read as RGB).
pub fn checksum(image: &RgbaImage) -> String {
    let mut h = Md5::new();
    for p in image.pixels.chunks_exact(4) {
        h.update(&p[..3]);
    }
    format!("{:x}", h.finalize())
}

/// The scenes of `suite` that every measured run drew exactly as the reference.
pub fn stable(suite: &Suite, spreads: &[spread::Spread]) -> Vec<String> {
    let runs: Vec<&spread::Run> = spreads
        .iter()
        .filter(|s| s.suite == suite.name)
        .flat_map(|s| &s.run)
        .collect();
    suite
        .scenes
        .iter()
        .filter(|s| {
            !runs.is_empty()
                && runs
                    .iter()
                    .all(|r| r.scenes.get(&s.name).is_some_and(|row| row[0] == 0))
        })
        .map(|s| s.name.clone())
        .collect()
}

/// Captures `scene` into `trace` by drawing it once through the viewer's swapchain under the
/// gfxreconstruct layer; returns the picture presented.
fn capture(scene: &Scene, trace: &Path, device: Option<&str>, work: &Path) -> Result<RgbaImage> {
    let style = work.join(format!("{}.style.toml", scene.name));
    toonvk::safe_write::write_atomic(&style, toml::to_string(&scene.style)?.as_bytes())?;
    let shot = work.join(format!("{}.png", scene.name));
    let mut cmd = Command::new(std::env::current_exe()?);
    cmd.arg("view")
        .arg(&scene.model)
        .arg("--style")
        .arg(&style)
        .args(["--size", &format!("{}x{}", scene.size[0], scene.size[1])])
        .args(["--msaa", &scene.samples.to_string()])
        .args([
            "--frames",
            "1",
            "--present-path",
            "swapchain",
            "--screenshot",
        ])
        .arg(&shot)
        .arg("-q");
    if let Some(c) = &scene.camera_spec {
        cmd.arg(format!("--camera={c}"));
    }
    if let Some(v) = &scene.view_spec {
        cmd.args(["--view", v]);
    }
    if let Some(d) = device {
        cmd.args(["--device", d]);
    }
    let layers = match std::env::var("VK_INSTANCE_LAYERS") {
        Ok(l) if !l.is_empty() => format!("{l}:{LAYER}"),
        _ => LAYER.to_owned(),
    };
    let out = cmd
        .env("VK_INSTANCE_LAYERS", layers)
        .env("GFXRECON_CAPTURE_FILE", trace)
        .env("GFXRECON_CAPTURE_FILE_TIMESTAMP", "false")
        .env("GFXRECON_LOG_LEVEL", "warning")
        .output()
        .context("starting toonvk view for the capture")?;
    if !out.status.success() {
        bail!(
            "{}: the capture (toonvk view under {LAYER}) failed: {}",
            scene.full_name,
            String::from_utf8_lossy(&out.stderr).trim()
        );
    }
    if !trace.is_file() {
        bail!(
            "{}: {LAYER} wrote no {} (is gfxreconstruct installed? Debian: apt install gfxreconstruct)",
            scene.full_name,
            trace.display()
        );
    }
    let image = RgbaImage::load_png(&shot)?;
    let _ = std::fs::remove_file(&style);
    let _ = std::fs::remove_file(&shot);
    Ok(image)
}

/// `--traces DIR`: one `SUITE.SCENE.gfxr` per bit-stable scene and `traces.yml` with their
/// checksums for `device_name` (`lavapipe`). A scene whose presented picture is not its
/// reference is still captured (its checksum is what was drawn) and named on standard error.
pub fn write(
    suite: &Suite,
    dir: &Path,
    references: &Path,
    device: Option<&str>,
    device_name: &str,
) -> Result<i32> {
    if std::env::var_os("DISPLAY").is_none() && std::env::var_os("WAYLAND_DISPLAY").is_none() {
        bail!("--traces captures through the viewer's swapchain (a trace's frame ends at a present): it needs a display; run it under Xvfb (e.g. `xvfb-run -a toonvk conformance --traces DIR`)");
    }
    let spreads = spread::load_dir(&super::suite::dir().join("spread"))?;
    let names = stable(suite, &spreads);
    if names.is_empty() {
        bail!(
            "suite {}: no scene was drawn identically in every measured run (conformance/spread/), so none can be a trace compared by checksum",
            suite.name
        );
    }
    std::fs::create_dir_all(dir).with_context(|| format!("--traces {}", dir.display()))?;
    let work = dir.join(".capture");
    std::fs::create_dir_all(&work)?;
    let mut yml = format!(
        "# piglit replayer traces: toonvk conformance suite '{}', written by `toonvk conformance --traces`.\n# Only the scenes every measured CPU and lavapipe code path drew exactly alike (conformance/spread/).\n# Replay: replayer.py compare yaml --device-name {device_name} --yaml-file traces.yml --db-path . --output OUT\ntraces:\n",
        suite.name
    );
    let mut changed = 0;
    for scene in suite.scenes.iter().filter(|s| names.contains(&s.name)) {
        let file = format!("{}.gfxr", scene.full_name);
        let image = capture(scene, &dir.join(&file), device, &work)?;
        let reference = references
            .join(&suite.name)
            .join(format!("{}.png", scene.name));
        let same = RgbaImage::load_png(&reference).is_ok_and(|r| r.pixels == image.pixels);
        if !same {
            changed += 1;
            eprintln!(
                "{}: the picture presented is not the reference {} byte for byte",
                scene.full_name,
                reference.display()
            );
        }
        let sum = checksum(&image);
        println!("{file}: {sum}");
        yml += &format!(
            "  - path: {file}\n    expectations:\n      - device: {device_name}\n        checksum: \"{sum}\"\n"
        );
    }
    let _ = std::fs::remove_dir_all(&work);
    toonvk::safe_write::write_atomic(&dir.join("traces.yml"), yml.as_bytes())?;
    println!(
        "{}: {} traces and traces.yml in {}; the other {} scenes differ on some CPU (see conformance/spread/)",
        suite.name,
        names.len(),
        dir.display(),
        suite.scenes.len() - names.len()
    );
    Ok(i32::from(changed > 0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_checksum_is_md5_of_the_rgb_bytes() {
        // md5 of the 6 bytes 01 02 03 05 06 07 (alpha dropped).
        let img = RgbaImage {
            width: 2,
            height: 1,
            pixels: vec![1, 2, 3, 4, 5, 6, 7, 8],
        };
        let mut h = Md5::new();
        h.update([1u8, 2, 3, 5, 6, 7]);
        assert_eq!(checksum(&img), format!("{:x}", h.finalize()));
        // A known value: md5 of nothing.
        let empty = RgbaImage {
            width: 0,
            height: 0,
            pixels: vec![],
        };
        assert_eq!(checksum(&empty), "d41d8cd98f00b204e9800998ecf8427e");
    }
}
