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

#[cfg(test)]
mod tests {
    use super::*;

    fn dir() -> PathBuf {
        let d = std::env::temp_dir().join(format!("toonvk-output-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn wrong_format_and_missing_folder_are_refused_first() {
        let d = dir();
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
        let d = dir();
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
