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

/// Where a write to `path` lands: `path` itself, or, when it is a symbolic link, the file
/// the link (and the links it leads to) names, so that the link stays a link.
pub fn destination(path: &Path) -> PathBuf {
    let mut p = path.to_owned();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => match std::fs::read_link(&p) {
                Ok(target) => p = folder(&p).join(target),
                Err(_) => break,
            },
            _ => break,
        }
    }
    p
}

/// Refuses to write `path` if it is (through any link) a file this run read: an output
/// never replaces its own input. The message names both.
pub fn refuse_input(path: &Path) -> Result<()> {
    match mesh::files::input_at(path) {
        Some((input, what)) => Err(err(
            path,
            format!(
                "refusing to write: this is the {what} {} this run reads",
                input.display()
            ),
        )),
        None => Ok(()),
    }
}

/// A file written but not in place yet: its bytes are in a temporary file beside the
/// destination, and [`Staged::commit`] renames it there. Dropped uncommitted (an error
/// later in the run), the temporary file is removed: a run that fails leaves no output and
/// changes no existing file.
pub struct Staged {
    tmp: PathBuf,
    dest: PathBuf,
    done: bool,
}

/// Writes `bytes` for `path` into a temporary file in the same folder (the folder a
/// symbolic link's target is in, for a link), flushed to disk. A `path` that is one of
/// this run's inputs is refused ([`refuse_input`]).
pub fn stage(path: &Path, bytes: &[u8]) -> Result<Staged> {
    let (staged, mut f) = Staged::create(path)?;
    let result = f.write_all(bytes).and_then(|_| f.sync_all());
    result.map_err(|e| err(path, format!("cannot write: {e}")))?;
    Ok(staged)
}

impl Staged {
    /// The temporary file for `path`, open for writing (for output written as it is made,
    /// such as a GIF's frames); `path` is refused if it is an input.
    pub fn create(path: &Path) -> Result<(Staged, std::fs::File)> {
        refuse_input(path)?;
        let dest = destination(path);
        let tmp = temporary(&dest);
        let file =
            std::fs::File::create(&tmp).map_err(|e| err(path, format!("cannot write: {e}")))?;
        Ok((
            Staged {
                tmp,
                dest,
                done: false,
            },
            file,
        ))
    }

    /// Where it will be.
    pub fn path(&self) -> &Path {
        &self.dest
    }

    /// Renames the file into place (over an existing file, which is replaced whole).
    pub fn commit(mut self) -> Result<()> {
        let r = std::fs::rename(&self.tmp, &self.dest);
        self.done = r.is_ok();
        r.map_err(|e| err(&self.dest, format!("cannot write: {e}")))
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        if !self.done {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// Writes `bytes` to `path` atomically: [`stage`], then [`Staged::commit`]. On any error
/// the temporary file is removed and `path` is untouched.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    stage(path, bytes)?.commit()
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
    let mut out = Vec::new();
    {
        let mut gif = GifStream::new(&mut out, fps)?;
        for f in frames {
            gif.push(f)?;
        }
    }
    Ok(out)
}

/// An animated GIF written frame by frame as the frames are made: a turntable of any
/// length holds one frame in memory, not all of them.
pub struct GifStream<W: Write> {
    enc: image::codecs::gif::GifEncoder<W>,
    delay: image::Delay,
}

fn gif_err(e: image::ImageError) -> Error {
    Error::Invalid(format!("cannot encode GIF: {e}"))
}

impl<W: Write> GifStream<W> {
    /// A looping GIF at `fps` frames a second into `out`.
    pub fn new(out: W, fps: u32) -> Result<Self> {
        // Speed 10: NeuQuant samples every 10th pixel, good colours at a tenth of the time.
        let mut enc = image::codecs::gif::GifEncoder::new_with_speed(out, 10);
        enc.set_repeat(image::codecs::gif::Repeat::Infinite)
            .map_err(gif_err)?;
        Ok(Self {
            enc,
            delay: image::Delay::from_numer_denom_ms(1000, fps.clamp(1, 100)),
        })
    }

    /// Ends the GIF: its trailer is written as the encoder goes (to an unbuffered writer,
    /// so nothing is left to flush).
    pub fn finish(self) {
        drop(self.enc);
    }

    /// Encodes and writes one frame.
    pub fn push(&mut self, f: &crate::RgbaImage) -> Result<()> {
        let buf = image::RgbaImage::from_raw(f.width, f.height, f.pixels.clone())
            .expect("width * height * 4 bytes");
        self.enc
            .encode_frame(image::Frame::from_parts(buf, 0, 0, self.delay))
            .map_err(gif_err)
    }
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
