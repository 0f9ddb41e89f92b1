//! The pipeline cache kept between runs: `$XDG_CACHE_HOME/toonvk/pipelines.bin` (or
//! `~/.cache/toonvk/pipelines.bin`); `TOONVK_PIPELINE_CACHE=off` disables it, any other
//! value is the file to use. The driver checks the header of what it is given (vendor,
//! device and cache UUID) and starts cold on a mismatch, so a stale file is harmless; a
//! file that cannot be read or written is a warning, never an error.

use std::path::PathBuf;

use vk_core::device::Device;

/// Where the cache lives, or None when disabled or no home is known.
pub fn path() -> Option<PathBuf> {
    match std::env::var_os("TOONVK_PIPELINE_CACHE") {
        Some(v) if v == "off" || v == "0" => return None,
        Some(v) if !v.is_empty() => return Some(PathBuf::from(v)),
        _ => {}
    }
    let base = std::env::var_os("XDG_CACHE_HOME")
        .filter(|v| !v.is_empty())
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))?;
    Some(base.join("toonvk").join("pipelines.bin"))
}

/// The saved cache (empty when there is none).
pub fn load() -> Vec<u8> {
    let Some(path) = path() else {
        return Vec::new();
    };
    // A regular file only (a FIFO there would block the start), and not absurdly large.
    match std::fs::metadata(&path) {
        Ok(m) if !m.is_file() || m.len() > 1 << 30 => {
            log::warn!(
                "pipeline cache {}: not a regular file of at most 1 GiB; starting cold",
                path.display()
            );
            return Vec::new();
        }
        _ => {}
    }
    match std::fs::read(&path) {
        Ok(data) => {
            log::info!(
                "pipeline cache: {} bytes from {}",
                data.len(),
                path.display()
            );
            data
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Vec::new(),
        Err(e) => {
            log::warn!("pipeline cache {}: {e}; starting cold", path.display());
            Vec::new()
        }
    }
}

/// Saves the device's cache (written to a temporary file, then renamed, so a reader never
/// sees half a file).
pub fn save(device: &Device) {
    let Some(path) = path() else { return };
    let data = match device.pipeline_cache_data() {
        Ok(d) => d,
        Err(e) => {
            log::warn!("pipeline cache: {e}");
            return;
        }
    };
    let result = (|| {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let tmp = path.with_extension(format!("tmp{}", std::process::id()));
        std::fs::write(&tmp, &data)?;
        std::fs::rename(&tmp, &path)
    })();
    match result {
        Ok(()) => log::info!("pipeline cache: {} bytes to {}", data.len(), path.display()),
        Err(e) => log::warn!("pipeline cache {}: {e}; not saved", path.display()),
    }
}
