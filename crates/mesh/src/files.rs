//! Opening the files a model names, safely: only regular files, at most a size cap.
//!
//! A model's own lines choose what gets opened (`mtllib`, `map_Kd`), so a hostile or broken
//! file could name `/dev/zero` (endless), a FIFO (blocks forever on open) or a huge file.
//! Everything toonvk reads from disk comes through [`read_file`]: the kind of file is
//! checked from its metadata *before* opening it, and reading stops at the cap.

use std::io::Read;
use std::path::{Component, Path, PathBuf};

use crate::error::MeshError;

/// Limits on what a model may make toonvk read and build. The defaults are generous for
/// real models (the largest scans people render are a few hundred MB of OBJ) and stop
/// runaway inputs long before memory runs out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Largest file read (model, material library, texture, style, ramp), in bytes.
    pub file_bytes: u64,
    /// Most corners in one OBJ polygon (fan triangulation of larger ones is not useful).
    pub polygon_vertices: usize,
    /// Most triangles in one model (after triangulation).
    pub triangles: usize,
    /// Most node instances in a glTF scene: a node under two parents is placed twice, so
    /// shared children multiply (a graph 40 levels deep of shared pairs is 2^41 nodes).
    pub node_instances: usize,
}

/// Default [`Limits::file_bytes`]: 2 GiB.
pub const DEFAULT_FILE_BYTES: u64 = 2 << 30;
/// Default [`Limits::polygon_vertices`].
pub const DEFAULT_POLYGON_VERTICES: usize = 65_536;
/// Default [`Limits::triangles`]: 100 million.
pub const DEFAULT_TRIANGLES: usize = 100_000_000;
/// Default [`Limits::node_instances`]: a million placed nodes.
pub const DEFAULT_NODE_INSTANCES: usize = 1_000_000;
/// Default [`image_pixel_limit`]: 100 million pixels (400 MB decoded; a 10000×10000
/// texture).
pub const DEFAULT_IMAGE_PIXELS: u64 = 100_000_000;

static IMAGE_PIXELS: std::sync::atomic::AtomicU64 =
    std::sync::atomic::AtomicU64::new(DEFAULT_IMAGE_PIXELS);

/// Sets the process-wide cap on the pixels of an image toonvk decodes (`--max-image-pixels`):
/// a 400 KB PNG can declare 20000×20000 pixels, 1.6 GB decoded.
pub fn set_image_pixel_limit(pixels: u64) {
    IMAGE_PIXELS.store(pixels, std::sync::atomic::Ordering::Relaxed);
}

/// The process-wide image pixel cap ([`DEFAULT_IMAGE_PIXELS`] unless changed).
pub fn image_pixel_limit() -> u64 {
    IMAGE_PIXELS.load(std::sync::atomic::Ordering::Relaxed)
}

static FILE_LIMIT: std::sync::atomic::AtomicU64 =
    std::sync::atomic::AtomicU64::new(DEFAULT_FILE_BYTES);

/// Sets the process-wide file-size cap that [`Limits::default`] and [`file_limit`] report
/// (the command line's `--max-file-size`: it also covers styles and images, which are read
/// far from the model loader).
pub fn set_file_limit(bytes: u64) {
    FILE_LIMIT.store(bytes, std::sync::atomic::Ordering::Relaxed);
}

/// The process-wide file-size cap ([`DEFAULT_FILE_BYTES`] unless [`set_file_limit`] changed it).
pub fn file_limit() -> u64 {
    FILE_LIMIT.load(std::sync::atomic::Ordering::Relaxed)
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            file_bytes: file_limit(),
            polygon_vertices: DEFAULT_POLYGON_VERTICES,
            triangles: DEFAULT_TRIANGLES,
            node_instances: DEFAULT_NODE_INSTANCES,
        }
    }
}

/// What kind of non-regular file `meta` describes, in words.
fn kind_of(meta: &std::fs::Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let t = meta.file_type();
    if t.is_dir() {
        "a directory"
    } else if t.is_fifo() {
        "a FIFO"
    } else if t.is_char_device() {
        "a character device"
    } else if t.is_block_device() {
        "a block device"
    } else if t.is_socket() {
        "a socket"
    } else {
        "not a regular file"
    }
}

/// Reads `path` whole, if it is a regular file of at most `limit` bytes. `what` names the
/// file's role in errors ("material library", "texture").
pub fn read_file(path: &Path, what: &str, limit: u64) -> Result<Vec<u8>, MeshError> {
    let io = |error: std::io::Error| MeshError::Io {
        path: path.to_owned(),
        error,
    };
    // Metadata first: opening a FIFO would block until a writer comes.
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(MeshError::NotAFile {
            path: path.to_owned(),
            what: what.to_owned(),
            kind: kind_of(&meta),
        });
    }
    let too_large = || MeshError::TooLarge {
        path: path.to_owned(),
        what: what.to_owned(),
        limit,
    };
    if meta.len() > limit {
        return Err(too_large());
    }
    record_input(path, what, &meta);
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    // A file can grow while it is read (or lie about its size, as /proc files do).
    std::fs::File::open(path)
        .map_err(io)?
        .take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(too_large());
    }
    Ok(bytes)
}

/// One file this process read: which file it is on disk (device and inode, so that another
/// name for it, a symbolic or hard link, is the same file), the name it was read by and
/// its role.
struct Input {
    dev: u64,
    ino: u64,
    path: PathBuf,
    what: String,
}

static INPUTS: std::sync::Mutex<Vec<Input>> = std::sync::Mutex::new(Vec::new());

fn record_input(path: &Path, what: &str, meta: &std::fs::Metadata) {
    use std::os::unix::fs::MetadataExt;
    if let Ok(mut inputs) = INPUTS.lock() {
        if !inputs
            .iter()
            .any(|i| i.dev == meta.dev() && i.ino == meta.ino())
        {
            inputs.push(Input {
                dev: meta.dev(),
                ino: meta.ino(),
                path: path.to_owned(),
                what: what.to_owned(),
            });
        }
    }
}

/// Counts `path` as an input of this run without reading it here (a file another reader
/// opens, or one named on the command line before it is read).
pub fn note_input(path: &Path, what: &str) {
    if let Ok(meta) = std::fs::metadata(path) {
        record_input(path, what, &meta);
    }
}

/// If the file `path` names (following symbolic links) is one this run read, the name it
/// was read by and its role ("texture", "model"): an output must never be written over an
/// input. `None` when `path` does not exist yet or is another file.
pub fn input_at(path: &Path) -> Option<(PathBuf, String)> {
    use std::os::unix::fs::MetadataExt;
    let meta = std::fs::metadata(path).ok()?;
    let inputs = INPUTS.lock().ok()?;
    inputs
        .iter()
        .find(|i| i.dev == meta.dev() && i.ino == meta.ino())
        .map(|i| (i.path.clone(), i.what.clone()))
}

/// Stops counting `path` as an input: for a file the run reads on purpose to replace it
/// (a reference being blessed, compared with its new picture first).
pub fn release_input(path: &Path) {
    use std::os::unix::fs::MetadataExt;
    let Ok(meta) = std::fs::metadata(path) else {
        return;
    };
    if let Ok(mut inputs) = INPUTS.lock() {
        inputs.retain(|i| !(i.dev == meta.dev() && i.ino == meta.ino()));
    }
}

/// Whether `path` (absolute, or relative to `base`) lies outside `base` once `..` and
/// symbolic links are resolved: a model that reads files from elsewhere is allowed but
/// worth a warning.
pub fn outside(base: &Path, path: &Path) -> bool {
    let resolve = |p: &Path| std::fs::canonicalize(p).unwrap_or_else(|_| lexical(p));
    // A bare file name's folder is the empty path: the current folder.
    let base = resolve(if base.as_os_str().is_empty() {
        Path::new(".")
    } else {
        base
    });
    !resolve(&base.join(path)).starts_with(&base)
}

/// `path` with `.` and `..` folded away without touching the disk.
fn lexical(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

pub use crate::error::count;

thread_local! {
    /// Set while [`quietly`] runs `f` on this thread: its panic is an error, not a message.
    static QUIET: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `f`, turning a panic into `Err(message)` without printing it. Image decoders and
/// the PLY, STL and glTF readers are third-party code fed untrusted files (the `png` crate panics on a palette chunk shorter
/// than one entry, found by AFL++): a malformed texture must be an error naming the file,
/// never a crash. The panic hook is wrapped once so that only this thread's panics inside
/// `f` are silenced.
pub fn quietly<T>(f: impl FnOnce() -> T) -> std::result::Result<T, String> {
    static HOOK: std::sync::Once = std::sync::Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !QUIET.with(|q| q.get()) {
                previous(info);
            }
        }));
    });
    QUIET.with(|q| q.set(true));
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f));
    QUIET.with(|q| q.set(false));
    result.map_err(|payload| {
        payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "a panic".into())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn devices_and_fifos_are_refused_without_opening() {
        let e = read_file(Path::new("/dev/zero"), "material library", 1 << 20).unwrap_err();
        assert!(e.to_string().contains("a character device"), "{e}");
        let dir = std::env::temp_dir().join(format!("toonvk-files-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let fifo = dir.join("fifo");
        let _ = std::fs::remove_file(&fifo);
        let ok = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .is_ok_and(|s| s.success());
        if ok {
            // Would block forever if it were opened.
            let e = read_file(&fifo, "model", 1 << 20).unwrap_err();
            assert!(e.to_string().contains("a FIFO"), "{e}");
        }
        let e = read_file(&dir, "model", 1 << 20).unwrap_err();
        assert!(e.to_string().contains("a directory"), "{e}");
    }

    #[test]
    fn the_size_cap_is_enforced() {
        let dir = std::env::temp_dir().join(format!("toonvk-files-cap-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("big.obj");
        std::fs::write(&f, vec![b'#'; 1000]).unwrap();
        assert!(read_file(&f, "model", 1000).is_ok());
        let e = read_file(&f, "model", 999).unwrap_err();
        assert!(e.to_string().contains("larger than"), "{e}");
    }

    #[test]
    fn paths_outside_the_folder_are_detected() {
        let base = Path::new("/usr/share");
        assert!(outside(base, Path::new("../../etc/passwd")));
        assert!(outside(base, Path::new("/etc/passwd")));
        assert!(!outside(base, Path::new("doc")));
        assert!(!outside(base, Path::new("./a/../b")));
        assert!(outside(Path::new(""), Path::new("../x.mtl")));
        assert!(!outside(Path::new(""), Path::new("x.mtl")));
    }
}
