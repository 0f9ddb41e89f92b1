//! The SVG text: one `<g>` per group with its stroke colour and width, round caps and
//! joins; a polyline whose fade varies is cut into runs of about equal opacity, each a
//! path with its `stroke-opacity` (SVG renderers blend in sRGB terms, as the GPU's ink
//! does).

use std::fmt::Write;

use super::{Clip, LineDrawing, Polyline};

/// Opacity steps a faded polyline is cut into.
const LEVELS: f32 = 16.0;

fn hex(c: [f32; 3]) -> String {
    let s = |v: f32| (crate::style::linear_to_srgb(v.clamp(0.0, 1.0)) * 255.0).round() as u8;
    format!("#{:02x}{:02x}{:02x}", s(c[0]), s(c[1]), s(c[2]))
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Runs of `line` of one opacity level: (first point, last point, opacity).
fn runs(line: &Polyline) -> Vec<(usize, usize, f32)> {
    let level = |a: f32| (a.clamp(0.0, 1.0) * LEVELS).round() / LEVELS;
    let n = line.points.len();
    let seg_level = |i: usize| level(0.5 * (line.alpha[i] + line.alpha[i + 1]));
    let mut out: Vec<(usize, usize, f32)> = Vec::new();
    for i in 0..n.saturating_sub(1) {
        let l = seg_level(i);
        match out.last_mut() {
            Some(r) if r.2 == l => r.1 = i + 1,
            _ => out.push((i, i + 1, l)),
        }
    }
    out.retain(|r| r.2 > 0.0);
    out
}

fn path_data(points: &[[f32; 2]]) -> String {
    let mut d = String::new();
    for (i, p) in points.iter().enumerate() {
        let _ = write!(
            d,
            "{}{:.2} {:.2}",
            if i == 0 { "M" } else { "L" },
            p[0],
            p[1]
        );
    }
    d
}

/// The document for `drawing`.
pub fn svg(drawing: &LineDrawing) -> String {
    let (w, h) = (drawing.width, drawing.height);
    let mut s = String::new();
    let _ = writeln!(s, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}">"#
    );
    let _ = writeln!(s, "<title>{}</title>", escape(&drawing.title));
    if let Some(bg) = drawing.background {
        let _ = writeln!(
            s,
            r#"<rect id="background" width="{w}" height="{h}" fill="{}"/>"#,
            hex(bg)
        );
    }
    for g in &drawing.groups {
        let id = escape(&g.id);
        let mut clip = String::new();
        if g.clip != Clip::None {
            let mut d: String = g
                .lines
                .iter()
                .filter(|l| l.points.len() > 2 && l.points.first() == l.points.last())
                .map(|l| path_data(&l.points) + "Z")
                .collect();
            if g.clip == Clip::Outside {
                // The picture's rectangle around the loops: even-odd keeps what is outside them.
                d = format!("M-1 -1L{} -1L{} {}L-1 {}Z{d}", w + 1, w + 1, h + 1, h + 1);
            }
            let _ = writeln!(
                s,
                r#"<defs><clipPath id="{id}-clip"><path clip-rule="evenodd" d="{d}"/></clipPath></defs>"#
            );
            clip = format!(r#" clip-path="url(#{id}-clip)""#);
        }
        let _ = writeln!(
            s,
            r#"<g id="{id}"{clip} fill="none" stroke="{}" stroke-width="{}" stroke-linecap="round" stroke-linejoin="round">"#,
            hex(g.color),
            g.width
        );
        for line in &g.lines {
            if line.points.len() == 1 {
                continue;
            }
            for (a, b, opacity) in runs(line) {
                let d = path_data(&line.points[a..=b]);
                if opacity >= 1.0 {
                    let _ = writeln!(s, r#"<path d="{d}"/>"#);
                } else {
                    let _ = writeln!(s, r#"<path stroke-opacity="{opacity:.4}" d="{d}"/>"#);
                }
            }
        }
        let _ = writeln!(s, "</g>");
    }
    let _ = writeln!(s, "</svg>");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fading_line_is_cut_into_runs_of_one_opacity() {
        let line = Polyline {
            points: vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 0.0]],
            alpha: vec![1.0, 1.0, 0.5, 0.0],
        };
        let r = runs(&line);
        assert_eq!(r[0], (0, 1, 1.0));
        assert_eq!(r.len(), 3);
        assert!(r.iter().all(|x| x.2 > 0.0 && x.2 <= 1.0));
    }
}
