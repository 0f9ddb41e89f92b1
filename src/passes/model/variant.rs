//! Which code of the model shaders a style needs: the specialization constants of
//! `glsl/model_variant.glsl`, derived from the style and the mesh.
//!
//! Two styles that differ only in values the shaders read from the uniform block (colours,
//! band count, thresholds) share one variant and one pipeline; a switch that adds or
//! removes code (a shading model, a rim, a palette, a light kind) is a new variant. Fields
//! that do not matter under the chosen shading model are normalised away, so equivalent
//! styles never build a second pipeline.

use vk_core::pipeline::SpecConstant;

use crate::gpu_mesh::GpuMesh;
use crate::light::LightKind;
use crate::style::{BandMode, Interpolation, LineMethod, ShadingModel, Style, MAX_LIGHTS};

/// How bands are applied (`BAND_MODE`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BandVariant {
    /// No bands: the clamped light as is.
    Off = 0,
    /// `even`: levels spread over the clamp.
    Even = 1,
    /// `report`: floor(c·n)/n.
    Report = 2,
}

/// The specialization of the model pipeline for one style on one mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ModelVariant {
    /// `SHADING_MODEL`.
    pub shading: ShadingModel,
    /// `FLAT`: per-face normals.
    pub flat: bool,
    /// `LIGHT_COUNT`.
    pub lights: u32,
    /// `POINT_LIGHTS`: bit i set when light i is a point light.
    pub point_lights: u32,
    /// `BAND_MODE`.
    pub bands: BandVariant,
    /// `BAND_AA`: band edges smoothed with `fwidth` (even bands only).
    pub band_aa: bool,
    /// `TERMINATOR`: the report's rim (Phong only).
    pub terminator: bool,
    /// `SPECULAR`: a Blinn-Phong term (Phong, Gooch, TF2, with a non-black specular light).
    pub specular: bool,
    /// `TEXTURE`: textures on and the mesh has one.
    pub texture: bool,
    /// `TEXTURE_LEVELS`: per-channel cel levels of texels.
    pub texture_levels: bool,
    /// `PALETTE_SIZE`: texels mapped to a palette of this many colours (0: off).
    pub palette: u32,
    /// `RIM`: the Fresnel view rim.
    pub rim: bool,
    /// `RIM_LIGHT_MASK`.
    pub rim_light_mask: bool,
    /// `RIM_UP_BIAS`.
    pub rim_up_bias: bool,
    /// `BAND_CONTOURS`: contours as a band in this pass (the `band` line method).
    pub band_contours: bool,
    /// `BAND_SUGGESTIVE`: suggestive contours likewise.
    pub band_suggestive: bool,
    /// `RAMP_STOPS`: TF2 warp ramp stops.
    pub ramp_stops: u32,
    /// `GREY_LIGHT`: ambient, specular and every light are grey, so the banded light has
    /// equal channels and is banded once (Phong and TF2 band a colour).
    pub grey_light: bool,
    /// Not a specialization constant: the pipeline writes 1 into the stencil buffer
    /// wherever the model is drawn (`StencilTest::WRITE_ONE`), for the stencil outline.
    pub stencil: bool,
    /// Not a specialization constant: `flat` inputs from the last vertex (GL's rule,
    /// VK_EXT_provoking_vertex); only where the variant is flat.
    pub provoking_last: bool,
}

impl ModelVariant {
    /// The variant `style` needs to draw `mesh`.
    pub fn of(style: &Style, mesh: &GpuMesh) -> Self {
        let model = style.shading.model;
        let lit = !matches!(model, ShadingModel::Unlit | ShadingModel::Normals);
        let lights: Vec<_> = style.lighting.lights.iter().take(MAX_LIGHTS).collect();
        let point_lights = lights
            .iter()
            .enumerate()
            .filter(|(_, l)| l.kind == LightKind::Point)
            .fold(0, |bits, (i, _)| bits | 1 << i);
        let bands = match (lit, style.bands.count, style.bands.mode) {
            (false, _, _) | (_, 0, _) => BandVariant::Off,
            (true, _, BandMode::Even) => BandVariant::Even,
            // MToon and Gooch band a 0..1 scalar evenly whatever the mode.
            (true, _, BandMode::Report)
                if matches!(model, ShadingModel::Gooch | ShadingModel::Mtoon) =>
            {
                BandVariant::Even
            }
            (true, _, BandMode::Report) => BandVariant::Report,
        };
        let texture = style.texture.enabled && mesh.ranges().iter().any(|r| r.textured);
        let rim = style.rim.enabled;
        let grey = |c: &[f32]| c.iter().all(|&x| x == c[0]);
        let grey_light = matches!(model, ShadingModel::Phong)
            && bands == BandVariant::Even
            && grey(&style.lighting.ambient)
            && grey(&style.lighting.specular)
            && mesh
                .mesh_materials()
                .iter()
                .all(|m| grey(&m.specular.unwrap_or([1.0; 3])))
            && lights
                .iter()
                .all(|l| grey(&(l.color * l.intensity).to_array()));
        let lines = style.lines.method == LineMethod::Band;
        Self {
            shading: model,
            flat: lit && style.shading.interpolation == Interpolation::Flat,
            lights: if lit || rim { lights.len() as u32 } else { 0 },
            point_lights: if lit || rim { point_lights } else { 0 },
            bands,
            band_aa: bands == BandVariant::Even && style.bands.antialias,
            terminator: model == ShadingModel::Phong && style.terminator.enabled,
            specular: matches!(
                model,
                ShadingModel::Phong | ShadingModel::Gooch | ShadingModel::Tf2
            ) && !lights.is_empty()
                && style.lighting.specular.iter().any(|&c| c != 0.0),
            texture,
            texture_levels: texture && style.texture.levels >= 1,
            palette: if texture {
                mesh.palette().len() as u32
            } else {
                0
            },
            rim,
            rim_light_mask: rim && style.rim.light_mask != 0.0,
            rim_up_bias: rim && style.rim.up_bias != 0.0,
            band_contours: lines && style.lines.contours,
            band_suggestive: lines && style.lines.suggestive,
            ramp_stops: if model == ShadingModel::Tf2 {
                style.tf2.ramp.len().min(crate::style::MAX_RAMP_STOPS) as u32
            } else {
                0
            },
            grey_light,
            stencil: style.needs_stencil(),
            provoking_last: lit
                && style.shading.interpolation == Interpolation::Flat
                && style.shading.provoking_vertex == crate::style::ProvokingVertex::Last,
        }
    }

    /// The specialization constants, in `constant_id` order.
    pub fn constants(&self) -> Vec<SpecConstant> {
        let c = |id, name, value| SpecConstant { id, name, value };
        let b = |x: bool| x as u32;
        vec![
            c(0, "SHADING_MODEL", self.shading as u32),
            c(1, "FLAT", b(self.flat)),
            c(2, "LIGHT_COUNT", self.lights),
            c(3, "POINT_LIGHTS", self.point_lights),
            c(4, "BAND_MODE", self.bands as u32),
            c(5, "BAND_AA", b(self.band_aa)),
            c(6, "TERMINATOR", b(self.terminator)),
            c(7, "SPECULAR", b(self.specular)),
            c(8, "TEXTURE", b(self.texture)),
            c(9, "TEXTURE_LEVELS", b(self.texture_levels)),
            c(10, "PALETTE_SIZE", self.palette),
            c(11, "RIM", b(self.rim)),
            c(12, "RIM_LIGHT_MASK", b(self.rim_light_mask)),
            c(13, "RIM_UP_BIAS", b(self.rim_up_bias)),
            c(14, "BAND_CONTOURS", b(self.band_contours)),
            c(15, "BAND_SUGGESTIVE", b(self.band_suggestive)),
            c(16, "RAMP_STOPS", self.ramp_stops),
            c(17, "GREY_LIGHT", b(self.grey_light)),
        ]
    }

    /// The optional code this variant compiles in, by name (for `toonvk passes` and tests):
    /// every switch that is on, the shading model first.
    pub fn features(&self) -> Vec<&'static str> {
        let model = match self.shading {
            ShadingModel::Phong => "phong",
            ShadingModel::Gooch => "gooch",
            ShadingModel::Tf2 => "tf2",
            ShadingModel::Mtoon => "mtoon",
            ShadingModel::Unlit => "unlit",
            ShadingModel::Normals => "normals",
        };
        let mut out = vec![model];
        let bands = match self.bands {
            BandVariant::Off => None,
            BandVariant::Even => Some("bands"),
            BandVariant::Report => Some("report bands"),
        };
        out.extend(bands);
        for (on, name) in [
            (self.band_aa, "band aa"),
            (self.flat, "flat"),
            (self.terminator, "terminator"),
            (self.specular, "specular"),
            (self.point_lights != 0, "point lights"),
            (self.texture, "texture"),
            (self.texture_levels, "texture levels"),
            (self.palette > 0, "palette"),
            (self.rim, "rim"),
            (self.rim_light_mask, "rim light mask"),
            (self.rim_up_bias, "rim up bias"),
            (self.band_contours, "band contours"),
            (self.stencil, "stencil write"),
            (self.provoking_last, "last provoking vertex"),
            (self.band_suggestive, "band suggestive"),
            (self.ramp_stops > 0, "ramp"),
            (self.grey_light, "grey light"),
        ] {
            if on {
                out.push(name);
            }
        }
        out
    }
}
