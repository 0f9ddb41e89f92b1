//! `toonvk conformance compare A B`: two runs side by side, scene by scene: results that
//! changed, and pictures that differ (FLIP), with their heat maps.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use serde_json::Value;
use toonvk::compare::flip;
use toonvk::RgbaImage;

/// A run's results.json and the folder its pictures are in.
fn load(path: &Path) -> Result<(Value, PathBuf)> {
    let file = if path.is_dir() {
        path.join("results.json")
    } else {
        path.to_owned()
    };
    let bytes = mesh::files::read_file(&file, "results", mesh::files::file_limit())?;
    let v: Value = serde_json::from_slice(&bytes).with_context(|| file.display().to_string())?;
    Ok((v, file.parent().map(Path::to_owned).unwrap_or_default()))
}

fn by_name(v: &Value) -> BTreeMap<String, &Value> {
    v["results"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|r| Some((r["name"].as_str()?.to_owned(), r)))
        .collect()
}

/// Compares two runs; returns how many scenes differ.
pub fn compare(a: &Path, b: &Path, out: &Path, threshold: f32) -> Result<usize> {
    let (va, da) = load(a)?;
    let (vb, db) = load(b)?;
    std::fs::create_dir_all(out).with_context(|| out.display().to_string())?;
    let (ra, rb) = (by_name(&va), by_name(&vb));
    let mut names: Vec<&String> = ra.keys().chain(rb.keys()).collect();
    names.sort();
    names.dedup();
    println!(
        "A: {} ({}), B: {} ({})",
        va["header"]["device"].as_str().unwrap_or("?"),
        va["header"]["driver"].as_str().unwrap_or("?"),
        vb["header"]["device"].as_str().unwrap_or("?"),
        vb["header"]["driver"].as_str().unwrap_or("?")
    );
    let mut differ = 0;
    for n in &names {
        let (x, y) = (ra.get(*n), rb.get(*n));
        let (Some(x), Some(y)) = (x, y) else {
            differ += 1;
            println!("{n}: only in {}", if x.is_some() { "A" } else { "B" });
            continue;
        };
        let status = (x["status"].as_str(), y["status"].as_str());
        let pictures = (x["actual"].as_str(), y["actual"].as_str());
        let mut note = Vec::new();
        if status.0 != status.1 {
            note.push(format!(
                "{} in A, {} in B",
                status.0.unwrap_or("?"),
                status.1.unwrap_or("?")
            ));
        }
        if let (Some(pa), Some(pb)) = pictures {
            let (ia, ib) = (
                RgbaImage::load_png(&da.join(pa))?,
                RgbaImage::load_png(&db.join(pb))?,
            );
            match flip(&ia, &ib) {
                Ok(c) if c.mean > threshold => {
                    let heat = out.join(format!("{n}.diff.png"));
                    c.heat_map.save_png(&heat)?;
                    note.push(format!("{c}; heat map {}", heat.display()));
                }
                Ok(_) => {}
                Err(e) => note.push(e.to_string()),
            }
        }
        if !note.is_empty() {
            differ += 1;
            println!("{n}: {}", note.join("; "));
        }
    }
    println!("{differ} of {} differ", names.len());
    Ok(differ)
}
