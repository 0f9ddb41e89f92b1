//! Comparison sheets: tiles of the same model under varied parameters, each labelled,
//! like the report's figures 4 (bands), 13 (stages), 15 (light direction) and 9–10
//! (textures), plus one of every built-in style.

use glam::Vec3;

use crate::camera::Camera;
use crate::gpu_mesh::GpuMesh;
use crate::headless::{Headless, RgbaImage};
use crate::light::{Light, LightKind};
use crate::renderer::Scene;
use crate::style::{builtin, PaletteMode, Style, BUILTIN_STYLES};

/// What a sheet compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SheetKind {
    /// 1–6 bands.
    Bands,
    /// Outline only, model only, both.
    Stages,
    /// Light from (0,0,−1), (0,10,−1), (0,100,−1).
    Lights,
    /// Every built-in style.
    Styles,
    /// Texture original, cel levels, palette.
    Textures,
}

impl SheetKind {
    /// Every kind, in the order `toonvk sheet --help` lists them.
    pub const ALL: [SheetKind; 5] = [
        SheetKind::Bands,
        SheetKind::Stages,
        SheetKind::Lights,
        SheetKind::Styles,
        SheetKind::Textures,
    ];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            SheetKind::Bands => "bands",
            SheetKind::Stages => "stages",
            SheetKind::Lights => "lights",
            SheetKind::Styles => "styles",
            SheetKind::Textures => "textures",
        }
    }

    /// What its tiles compare (the command line's help).
    pub fn about(self) -> &'static str {
        match self {
            SheetKind::Bands => "1 to 6 cel bands (the report's figure 4)",
            SheetKind::Stages => "outline pass only, model pass only, both (figure 13)",
            SheetKind::Lights => {
                "directional light along (0,0,-1), (0,10,-1), (0,100,-1) (figure 15)"
            }
            SheetKind::Styles => "every built-in style",
            SheetKind::Textures => {
                "texture: original, cel levels, palette (figures 9 and 10, and the palette the report proposed)"
            }
        }
    }
}

impl std::str::FromStr for SheetKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| format!("no sheet '{s}'"))
    }
}

/// The labelled styles of a sheet's tiles, derived from `base`.
pub fn variants(kind: SheetKind, base: &Style) -> Vec<(String, Style)> {
    let with = |label: String, f: &dyn Fn(&mut Style)| {
        let mut s = base.clone();
        f(&mut s);
        (label, s)
    };
    match kind {
        SheetKind::Bands => (1..=6)
            .map(|n| with(format!("bands = {n}"), &|s| s.bands.count = n))
            .collect(),
        SheetKind::Stages => vec![
            with("outline pass only".into(), &|s| {
                s.outline.enabled = true;
                s.passes.model = false;
            }),
            with("model pass only".into(), &|s| s.outline.enabled = false),
            with("combined".into(), &|s| s.outline.enabled = true),
        ],
        // The report's p = (0,0,−1), (0,10,−1), (0,100,−1): head-on, then from higher and
        // higher above. In toonvk's terms (the direction the light travels, view space) that
        // is (0,0,−1), (0,−10,−1), (0,−100,−1).
        SheetKind::Lights => [[0.0, 0.0, -1.0], [0.0, -10.0, -1.0], [0.0, -100.0, -1.0]]
            .iter()
            .map(|&p| {
                let light = Light {
                    kind: LightKind::Directional,
                    vector: Vec3::from(p),
                    ..Light::default()
                };
                with(format!("light dir ({}, {}, {})", p[0], p[1], p[2]), &|s| {
                    s.lighting.lights = vec![light]
                })
            })
            .collect(),
        SheetKind::Styles => BUILTIN_STYLES
            .iter()
            .map(|&n| {
                let mut s = builtin(n).expect("built-in");
                s.lighting.lights = base.lighting.lights.clone();
                (format!("style {n}"), s)
            })
            .collect(),
        SheetKind::Textures => vec![
            with("texture".into(), &|s| {
                s.texture.levels = 0;
                s.texture.palette = PaletteMode::None;
            }),
            with("cel levels = 3".into(), &|s| {
                s.texture.levels = 3;
                s.texture.palette = PaletteMode::None;
            }),
            with("palette k-means 6".into(), &|s| {
                s.texture.levels = 0;
                s.texture.palette = PaletteMode::Kmeans;
                s.texture.palette_size = 6;
            }),
        ],
    }
}

/// Height of the label strip under each tile.
const LABEL_HEIGHT: u32 = 28;
/// Draws `text` at (x, y) in black with the 8×8 public-domain font, each font pixel a
/// square of `scale` pixels.
fn draw_text(img: &mut RgbaImage, x: u32, y: u32, text: &str, scale: u32) {
    use font8x8::UnicodeFonts;
    let mut cx = x;
    for ch in text.chars() {
        let glyph = font8x8::BASIC_FONTS.get(ch).unwrap_or([0; 8]);
        for (row, bits) in glyph.iter().enumerate() {
            for col in 0..8 {
                if bits & (1 << col) != 0 {
                    for dy in 0..scale {
                        for dx in 0..scale {
                            let px = cx + col * scale + dx;
                            let py = y + row as u32 * scale + dy;
                            if px < img.width && py < img.height {
                                let i = ((py * img.width + px) * 4) as usize;
                                img.pixels[i..i + 4].copy_from_slice(&[0, 0, 0, 255]);
                            }
                        }
                    }
                }
            }
        }
        cx += 8 * scale;
    }
}

/// Renders the tiles of a sheet of `mesh` into `headless`: the geometry is uploaded once,
/// each tile makes only its materials (textures and palette follow the tile's style).
pub fn render(
    headless: &mut Headless,
    mesh: &mesh::Mesh,
    kind: SheetKind,
    base: &Style,
    camera: Camera,
) -> crate::Result<Vec<(String, RgbaImage)>> {
    let device = headless.renderer().device().clone();
    let first = GpuMesh::upload(&device, mesh, &base.texture)?;
    let mut tiles = Vec::new();
    for (label, style) in variants(kind, base) {
        let gpu_mesh = if style.texture == base.texture {
            None
        } else {
            Some(first.restyle(&device, mesh, &style.texture)?)
        };
        let scene = Scene {
            mesh: gpu_mesh.as_ref().unwrap_or(&first),
            camera,
            style: &style,
        };
        tiles.push((label, headless.render(&scene)?));
    }
    Ok(tiles)
}

/// Lays out labelled tiles in a row (up to 3 per row), with a label strip under each.
pub fn compose(tiles: &[(String, RgbaImage)]) -> RgbaImage {
    let columns = tiles.len().clamp(1, 3) as u32;
    let rows = (tiles.len() as u32).div_ceil(columns);
    let (tw, th) = tiles
        .first()
        .map(|(_, t)| (t.width, t.height))
        .unwrap_or((1, 1));
    let cell_h = th + LABEL_HEIGHT;
    let mut out = RgbaImage {
        width: tw * columns,
        height: cell_h * rows,
        pixels: vec![255; (tw * columns * cell_h * rows * 4) as usize],
    };
    for (k, (label, tile)) in tiles.iter().enumerate() {
        let (col, row) = (k as u32 % columns, k as u32 / columns);
        let (ox, oy) = (col * tw, row * cell_h);
        for y in 0..th {
            let src = (y * tile.width * 4) as usize;
            let dst = (((oy + y) * out.width + ox) * 4) as usize;
            out.pixels[dst..dst + (tw * 4) as usize]
                .copy_from_slice(&tile.pixels[src..src + (tw * 4) as usize]);
        }
        // Twice the font size where the label fits the tile, else the font's own size.
        let chars = label.chars().count() as u32;
        let scale = if chars * 16 + 8 <= tw { 2 } else { 1 };
        let text_w = chars * 8 * scale;
        let tx = ox + tw.saturating_sub(text_w) / 2;
        draw_text(
            &mut out,
            tx,
            oy + th + (LABEL_HEIGHT - 8 * scale) / 2,
            label,
            scale,
        );
    }
    out
}
