//! The run's reports: `junit.xml` (one test case per scene, the figures in the message),
//! `results.json` (everything), and `report.html` (self-contained: reference, actual and
//! FLIP heat map side by side, unexpected results first, then the worst first).

use std::path::Path;

use anyhow::Result;
use base64::Engine;

use super::{SceneResult, Verdict};

/// What ran where.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Header {
    /// The suite.
    pub suite: String,
    /// The device's name.
    pub device: String,
    /// Its driver, as it reports itself.
    pub driver: String,
    /// The driver's key (`lavapipe`).
    pub driver_key: String,
    /// Whose references were compared with.
    pub reference_driver: String,
    /// The CPU drawn on (lavapipe's pictures depend on it).
    pub cpu: String,
    /// The lavapipe variables set (`LP_NUM_THREADS=1`…), or "default".
    pub code_path: String,
}

fn xml(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&apos;")
}

/// JUnit XML as CI systems read it.
pub fn junit(h: &Header, results: &[SceneResult]) -> String {
    let failures = results.iter().filter(|r| r.verdict.unexpected()).count();
    let skipped = results
        .iter()
        .filter(|r| r.verdict == Verdict::Skip)
        .count();
    let time: f64 = results.iter().map(|r| r.millis as f64 / 1000.0).sum();
    let mut s = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"toonvk conformance\" tests=\"{}\" failures=\"{failures}\" skipped=\"{skipped}\" time=\"{time:.3}\">\n  <testsuite name=\"{}\" tests=\"{}\" failures=\"{failures}\" skipped=\"{skipped}\" time=\"{time:.3}\">\n    <properties>\n      <property name=\"device\" value=\"{}\"/>\n      <property name=\"driver\" value=\"{}\"/>\n      <property name=\"reference_driver\" value=\"{}\"/>\n      <property name=\"cpu\" value=\"{}\"/>\n      <property name=\"code_path\" value=\"{}\"/>\n    </properties>\n",
        results.len(),
        xml(&h.suite),
        results.len(),
        xml(&h.device),
        xml(&h.driver),
        xml(&h.reference_driver),
        xml(&h.cpu),
        xml(&h.code_path)
    );
    for r in results {
        let (class, name) = r.name.split_once('.').unwrap_or((&h.suite, &r.name));
        s += &format!(
            "    <testcase classname=\"{}\" name=\"{}\" time=\"{:.3}\">\n",
            xml(class),
            xml(name),
            r.millis as f64 / 1000.0
        );
        match r.verdict {
            Verdict::UnexpectedFail => {
                s += &format!(
                    "      <failure message=\"{}\" type=\"{:?}\"/>\n",
                    xml(&r.message),
                    r.status
                )
            }
            Verdict::UnexpectedPass => {
                s += &format!(
                    "      <failure message=\"{}\" type=\"UnexpectedPass\"/>\n",
                    xml(&format!(
                        "expected to fail (baseline) but passed: remove it from the fails file; {}",
                        r.message
                    ))
                )
            }
            Verdict::Skip => s += "      <skipped message=\"skips file\"/>\n",
            Verdict::ExpectedFail | Verdict::KnownFlake => {
                s += &format!(
                    "      <system-out>{:?}: {}</system-out>\n",
                    r.verdict,
                    xml(&r.message)
                )
            }
            Verdict::Pass => s += &format!("      <system-out>{}</system-out>\n", xml(&r.message)),
        }
        s += "    </testcase>\n";
    }
    s += "  </testsuite>\n</testsuites>\n";
    s
}

/// The order the HTML page shows: unexpected first, then by the pixels beyond the level
/// tolerance and the FLIP mean of those, worst first.
pub fn worst_first(results: &[SceneResult]) -> Vec<&SceneResult> {
    let badness = |r: &SceneResult| -> (bool, u32, f32) {
        match r.levels {
            Some(l) => (r.verdict.unexpected(), l.beyond, r.flip_mean.unwrap_or(0.0)),
            // No picture compared: a crash or missing reference is worse than any picture.
            None if r.verdict.unexpected() => (true, u32::MAX, f32::INFINITY),
            None => (false, 0, 0.0),
        }
    };
    let mut v: Vec<&SceneResult> = results.iter().collect();
    v.sort_by(|a, b| {
        let (x, y) = (badness(a), badness(b));
        y.0.cmp(&x.0)
            .then(y.1.cmp(&x.1))
            .then(y.2.partial_cmp(&x.2).unwrap_or(std::cmp::Ordering::Equal))
            .then(a.name.cmp(&b.name))
    });
    v
}

fn data_uri(path: &Path) -> Option<String> {
    let bytes = std::fs::read(path).ok()?;
    Some(format!(
        "data:image/png;base64,{}",
        base64::engine::general_purpose::STANDARD.encode(bytes)
    ))
}

/// A self-contained HTML page.
pub fn html(out: &Path, h: &Header, results: &[SceneResult]) -> String {
    let bad = results.iter().filter(|r| r.verdict.unexpected()).count();
    let mut s = format!(
        "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>toonvk conformance: {suite}</title>\n<style>body{{font-family:sans-serif}} td{{vertical-align:top;padding:4px}} .bad{{background:#fdd}} img{{max-width:256px;image-rendering:pixelated}}</style></head><body>\n<h1>toonvk conformance: {suite}</h1>\n<p>{n} scenes on {device} ({driver}; CPU {cpu}, {path}), references of {refd}: <b>{bad} unexpected</b>.</p>\n<table>\n<tr><th>scene</th><th>verdict</th><th>figures</th><th>reference</th><th>actual</th><th>FLIP heat map</th></tr>\n",
        suite = xml(&h.suite),
        n = results.len(),
        device = xml(&h.device),
        driver = xml(&h.driver),
        refd = xml(&h.reference_driver),
        cpu = xml(&h.cpu),
        path = xml(&h.code_path),
    );
    for r in worst_first(results) {
        let img = |p: Option<&Path>| {
            p.and_then(data_uri)
                .map(|u| format!("<img src=\"{u}\">"))
                .unwrap_or_default()
        };
        let reference = r.reference.as_deref().map(Path::new);
        let actual = r.actual.as_deref().map(|f| out.join(f));
        let heat = r.heat_map.as_deref().map(|f| out.join(f));
        s += &format!(
            "<tr class=\"{}\" id=\"{}\"><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            if r.verdict.unexpected() { "bad" } else { "ok" },
            xml(&r.name),
            xml(&r.name),
            r.verdict,
            xml(&r.message),
            img(reference),
            img(actual.as_deref()),
            img(heat.as_deref()),
        );
    }
    s += "</table>\n</body></html>\n";
    s
}

/// Writes `junit.xml`, `results.json` and `report.html` into `out`.
pub fn write_all(out: &Path, h: &Header, results: &[SceneResult]) -> Result<()> {
    toonvk::safe_write::write_atomic(&out.join("junit.xml"), junit(h, results).as_bytes())?;
    let json = serde_json::json!({ "header": h, "results": results });
    toonvk::safe_write::write_atomic(
        &out.join("results.json"),
        serde_json::to_string_pretty(&json)?.as_bytes(),
    )?;
    toonvk::safe_write::write_atomic(&out.join("report.html"), html(out, h, results).as_bytes())?;
    Ok(())
}
