//! Errors from loading or generating a mesh: one line each, naming the file (and line).

use std::path::PathBuf;

/// "1 vertex", "3 vertices": a count with its noun (for messages).
pub fn count(n: usize, one: &str, many: &str) -> String {
    if n == 1 {
        format!("1 {one}")
    } else {
        format!("{n} {many}")
    }
}

/// "a" or "an" before `word`.
fn article(word: &str) -> &'static str {
    match word.chars().next() {
        Some('a' | 'e' | 'i' | 'o' | 'u') => "an",
        _ => "a",
    }
}

/// Why a mesh could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The file could not be read. (The OS error is part of the message, not a `source`,
    /// so that error chains do not print it twice.)
    #[error("{}: cannot read: {error}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        error: std::io::Error,
    },
    /// The path names a directory, device, FIFO or socket.
    #[error("{}: is {kind}, not {} {what} file", path.display(), article(what))]
    NotAFile {
        /// The path.
        path: PathBuf,
        /// The file's role ("model", "material library").
        what: String,
        /// What it is instead ("a FIFO").
        kind: &'static str,
    },
    /// The file is larger than [`crate::Limits::file_bytes`].
    #[error("{}: {what} file larger than {limit} bytes (toonvk's limit; raise it with --max-file-size)", path.display())]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// The file's role.
        what: String,
        /// The limit in bytes.
        limit: u64,
    },
    /// The file is not valid OBJ.
    #[error("{}{}: {what}", path.display(), line.map(|l| format!(":{l}")).unwrap_or_default())]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line of the problem, when it can be found.
        line: Option<usize>,
        /// What is wrong.
        what: String,
    },
    /// The file parsed but has no triangles.
    #[error("{}: contains no faces (nothing to render)", path.display())]
    Empty {
        /// The file.
        path: PathBuf,
    },
    /// Every face has zero area: nothing would be drawn.
    #[error("{}: degenerate model: all {} have zero area (nothing to render)", path.display(), count(*faces, "triangle", "triangles"))]
    Degenerate {
        /// The file.
        path: PathBuf,
        /// Number of triangles.
        faces: usize,
    },
    /// A `builtin:` name or parameter is wrong.
    #[error("{0}")]
    Builtin(String),
}
