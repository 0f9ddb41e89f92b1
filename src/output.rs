//! Writing result files without destroying anything: the path and format are checked
//! before any work starts, and the bytes go to a temporary file in the same folder that is
//! renamed over the target only once it is complete. A failed render, a full disk or a
//! crash leaves the old file as it was and no partial or empty file behind.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::{Error, Result};

fn err(path: &Path, message: impl Into<String>) -> Error {
    Error::Output {
        path: path.display().to_string(),
        message: message.into(),
    }
}

/// The folder a path's file goes in ("." for a bare name).
fn folder(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Checks that `path` can take a file of one of `formats` (lower-case extensions, the
/// first one the format's name): the extension matches, the folder exists, the path is not
/// a directory, and the folder is writable (a temporary file is created there and removed).
pub fn check(path: &Path, formats: &[&str]) -> Result<()> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    match ext {
        Some(e) if formats.contains(&e.as_str()) => {}
        Some(e) => {
            return Err(err(
                path,
                format!(
                    "'.{e}' is not a supported output format; use {}",
                    formats
                        .iter()
                        .map(|f| format!(".{f}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ))
        }
        None => return Err(err(path, format!("no file extension; use .{}", formats[0]))),
    }
    if path.is_dir() {
        return Err(err(path, "is a directory"));
    }
    let dir = folder(path);
    if !dir.is_dir() {
        return Err(err(
            path,
            format!("the folder {} does not exist", dir.display()),
        ));
    }
    let probe = temporary(path);
    std::fs::File::create(&probe)
        .map_err(|e| err(path, format!("cannot write in {}: {e}", dir.display())))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// A temporary name beside `path`: hidden, unique to this process.
fn temporary(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    folder(path).join(format!(".{name}.toonvk-{}.tmp", std::process::id()))
}

/// Writes `bytes` to `path` atomically: a temporary file in the same folder, flushed to
/// disk, then renamed over `path`. On any error the temporary file is removed and `path`
/// is untouched.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = temporary(path);
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        drop(f);
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(err(path, format!("cannot write: {e}")));
    }
    Ok(())
}

/// An image file format toonvk writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    /// PNG, RGBA (alpha kept: `--transparent`).
    Png,
    /// JPEG (no alpha), quality 0 to 100.
    Jpeg,
    /// GIF: a turntable as one animated file (colours quantised per frame).
    Gif,
    /// SVG: the visible lines as vector paths (no shading; [`crate::svg`]).
    Svg,
}

/// Extensions of the image formats, for [`check`] (`-o -` is PNG on standard output).
pub const IMAGE_EXTENSIONS: &[&str] = &["png", "jpg", "jpeg", "gif", "svg"];

impl ImageFormat {
    /// The format `path`'s extension names (PNG for `-`).
    pub fn of(path: &Path) -> Option<Self> {
        if path == Path::new("-") {
            return Some(ImageFormat::Png);
        }
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        Some(match ext.as_str() {
            "png" => ImageFormat::Png,
            "jpg" | "jpeg" => ImageFormat::Jpeg,
            "gif" => ImageFormat::Gif,
            "svg" => ImageFormat::Svg,
            _ => return None,
        })
    }
}

impl crate::RgbaImage {
    /// The image encoded as JPEG (alpha dropped), `quality` 1 to 100.
    pub fn jpeg_bytes(&self, quality: u8) -> Result<Vec<u8>> {
        use image::ImageEncoder;
        let rgb: Vec<u8> = self
            .pixels
            .chunks_exact(4)
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect();
        let mut out = Vec::new();
        image::codecs::jpeg::JpegEncoder::new_with_quality(&mut out, quality.clamp(1, 100))
            .write_image(
                &rgb,
                self.width,
                self.height,
                image::ExtendedColorType::Rgb8,
            )
            .map_err(|e| Error::Invalid(format!("cannot encode JPEG: {e}")))?;
        Ok(out)
    }
}

/// Frames as one animated GIF that loops forever, `fps` (1 to 100) frames per second (GIF
/// counts delays in hundredths of a second). Alpha below 128 is transparent.
pub fn gif_bytes(frames: &[crate::RgbaImage], fps: u32) -> Result<Vec<u8>> {
    use image::codecs::gif::{GifEncoder, Repeat};
    let mut out = Vec::new();
    {
        // Speed 10: NeuQuant samples every 10th pixel, good colours at a tenth of the time.
        let mut enc = GifEncoder::new_with_speed(&mut out, 10);
        let gif_err = |e: image::ImageError| Error::Invalid(format!("cannot encode GIF: {e}"));
        enc.set_repeat(Repeat::Infinite).map_err(gif_err)?;
        let delay = image::Delay::from_numer_denom_ms(1000, fps.clamp(1, 100));
        for f in frames {
            let buf = image::RgbaImage::from_raw(f.width, f.height, f.pixels.clone())
                .expect("width * height * 4 bytes");
            enc.encode_frame(image::Frame::from_parts(buf, 0, 0, delay))
                .map_err(gif_err)?;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A folder of the test's own (tests run in parallel: one test's probe file must not
    /// show up in another's scan for leftovers).
    fn dir(test: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("toonvk-output-{}-{test}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn wrong_format_and_missing_folder_are_refused_first() {
        let d = dir("refused");
        let jpg = d.join("out.jpg");
        std::fs::write(&jpg, b"old").unwrap();
        let e = check(&jpg, &["png"]).unwrap_err().to_string();
        assert!(
            e.contains("'.jpg' is not a supported output format; use .png"),
            "{e}"
        );
        assert_eq!(std::fs::read(&jpg).unwrap(), b"old");
        let e = check(&d.join("nope/out.png"), &["png"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("does not exist"), "{e}");
        let e = check(&d, &["png"]).unwrap_err().to_string();
        assert!(
            e.contains("no file extension") || e.contains("is a directory"),
            "{e}"
        );
        assert!(check(&d.join("fine.PNG"), &["png"]).is_ok());
    }

    #[test]
    fn a_failed_write_leaves_the_old_file() {
        let d = dir("failed-write");
        let out = d.join("keep.png");
        std::fs::write(&out, b"old").unwrap();
        write_atomic(&out, b"new").unwrap();
        assert_eq!(std::fs::read(&out).unwrap(), b"new");
        // A path whose folder vanished: the write fails, nothing is left behind.
        let gone = d.join("gone/keep.png");
        assert!(write_atomic(&gone, b"x").is_err());
        let leftovers: Vec<_> = std::fs::read_dir(&d)
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
            .collect();
        assert!(leftovers.is_empty(), "{leftovers:?}");
    }
}
