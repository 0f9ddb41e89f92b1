//! The built-in styles: `report`, `gooch`, `tf2`, `mtoon`, `ink`.

use super::*;

/// Names of the built-in styles, in sheet order.
pub const BUILTIN_STYLES: &[&str] = &["report", "gooch", "tf2", "mtoon", "ink"];

/// A built-in style by name.
pub fn builtin(name: &str) -> Option<Style> {
    let mut s = Style {
        name: name.to_owned(),
        ..Style::default()
    };
    match name {
        // The report: Phong + terminator rim + 4 bands + 5-px back-face outlines.
        "report" => {}
        // Technical illustration: cool-to-warm tones, white highlights, thin black lines.
        "gooch" => {
            s.shading.model = ShadingModel::Gooch;
            s.terminator.enabled = false;
            s.bands.count = 0;
            s.lighting.specular = [0.6; 3];
            s.lighting.shininess = 40.0;
            s.outline.width = 3.0;
        }
        // Team Fortress 2: half-Lambert warp ramp, ambient, rim light biased upward.
        "tf2" => {
            s.shading.model = ShadingModel::Tf2;
            s.terminator.enabled = false;
            s.bands.count = 0;
            s.lighting.ambient = [0.12, 0.12, 0.14];
            s.lighting.specular = [0.25; 3];
            s.lighting.shininess = 16.0;
            s.rim = Rim {
                enabled: true,
                color: [0.6, 0.6, 0.6],
                power: 4.0,
                lift: 0.0,
                light_mask: 0.0,
                up_bias: 1.0,
            };
            s.outline.width = 3.0;
        }
        // MToon: a designer's shade colour, a hard shifted edge, a Fresnel rim.
        "mtoon" => {
            s.shading.model = ShadingModel::Mtoon;
            s.mtoon.shift = -0.3;
            s.mtoon.toony = 0.95;
            s.terminator.enabled = false;
            s.bands.count = 0;
            s.rim = Rim {
                enabled: true,
                color: [0.35, 0.35, 0.4],
                power: 5.0,
                lift: 0.05,
                light_mask: 0.5,
                up_bias: 0.0,
            };
            s.outline.width = 4.0;
        }
        // Ink: white fill, lines only (for line drawings); the outline from the silhouette
        // edges, like the other lines (the back-face lines' picture at a fraction of the cost).
        "ink" => {
            s.shading.model = ShadingModel::Unlit;
            s.shading.base_color = Some([1.0; 3]);
            s.terminator.enabled = false;
            s.bands.count = 0;
            s.texture.enabled = false;
            s.outline.width = 3.0;
            s.outline.method = OutlineMethod::Edges;
            s.lines.contours = true;
            s.lines.suggestive = true;
        }
        _ => return None,
    }
    Some(s)
}
