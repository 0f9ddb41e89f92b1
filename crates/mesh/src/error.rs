//! Errors from loading or generating a mesh: one line each, naming the file (and line).

use std::path::PathBuf;

/// Why a mesh could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The file could not be read.
    #[error("{}: cannot read: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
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
    /// A `builtin:` name or parameter is wrong.
    #[error("{0}")]
    Builtin(String),
}
