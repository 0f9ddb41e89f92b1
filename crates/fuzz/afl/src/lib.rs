//! Shared by the AFL++ targets: one folder per process for the files an input becomes.

use std::path::PathBuf;

/// A work folder with the fixed files inputs refer to (texture, FIFO, folder).
pub fn work(target: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("toonvk-afl-{target}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("work folder");
    toonvk_fuzz::targets::prepare(&dir);
    dir
}

/// Splits an input into the OBJ and the MTL at the first line `#MTL`.
pub fn split(data: &[u8]) -> (Vec<u8>, Vec<u8>) {
    let marker = b"\n#MTL\n";
    match data.windows(marker.len()).position(|w| w == marker) {
        Some(i) => (data[..i].to_vec(), data[i + marker.len()..].to_vec()),
        None => (data.to_vec(), Vec::new()),
    }
}
