//! The range checks every section's `check` uses: each message names the key and what is
//! allowed.

/// `v` finite and in `lo..=hi`.
pub(super) fn range(key: &str, v: f32, lo: f32, hi: f32) -> Result<(), String> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(format!("{key} = {v}: allowed {lo} to {hi}"))
    }
}

/// Each component of a linear colour from 0 to 16 (lights may be brighter than white).
pub(super) fn color(key: &str, c: &[f32]) -> Result<(), String> {
    for &v in c {
        range(key, v, 0.0, 16.0)?;
    }
    Ok(())
}
