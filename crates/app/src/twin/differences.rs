//! `toonvk twin --differences`: each known difference between GL's defaults and Vulkan's,
//! drawn both ways: with GL's default (native) the pictures differ, with the option that
//! removes it (matched) they agree. Pictures and heat maps go to `DIR/<difference>/`.

use std::path::Path;

use anyhow::Result;
use toonvk::style::{apply_set, Style};

use super::{figures, pictures, save, Model, Twin};
use crate::cli::Difference;

/// One demonstration: what it changes in the scene and which option matches the APIs.
pub struct Demonstration {
    /// Which difference.
    pub difference: Difference,
    /// Style keys set for it (the flat sphere for the provoking vertex).
    pub set: &'static [&'static str],
    /// The model it needs, if not the one given.
    pub model: Option<&'static str>,
    /// What removes the difference.
    pub matched_by: &'static str,
    /// A style key that removes it on the Vulkan side instead, GL left at its default.
    pub vulkan_match: Option<(&'static str, &'static str)>,
}

/// Every demonstration, in the order of docs/gl-to-vulkan.md.
pub const DEMONSTRATIONS: &[Demonstration] = &[
    Demonstration {
        difference: Difference::ProvokingVertex,
        set: &["shading.interpolation=\"flat\""],
        model: Some("builtin:sphere:320"),
        matched_by: "glProvokingVertex(GL_FIRST_VERTEX_CONVENTION)",
        vulkan_match: Some((
            "shading.provoking_vertex=\"last\"",
            "VK_EXT_provoking_vertex LAST_VERTEX",
        )),
    },
    Demonstration {
        difference: Difference::ClipDepth,
        set: &[],
        model: None,
        matched_by: "glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) with Vulkan's projection",
        vulkan_match: None,
    },
    Demonstration {
        difference: Difference::DepthFormat,
        // A constant offset alone, pulling the lines forward: its unit is what differs
        // (2^-24 everywhere in 24-bit fixed point; 2^(e-23) with e the exponent of the
        // primitive's largest depth in D32_SFLOAT, smaller nearer the camera).
        set: &[
            "outline.depth_bias_slope=0",
            "outline.depth_bias_constant=-10000",
        ],
        model: Some("builtin:cube"),
        matched_by: "GL_DEPTH_COMPONENT32F (Vulkan's D32_SFLOAT)",
        vulkan_match: None,
    },
    Demonstration {
        difference: Difference::Srgb,
        set: &[],
        model: None,
        matched_by: "GL_SRGB8_ALPHA8 + glEnable(GL_FRAMEBUFFER_SRGB)",
        vulkan_match: None,
    },
    Demonstration {
        difference: Difference::WideLines,
        set: &[],
        model: None,
        matched_by:
            "VK_EXT_line_rasterization BRESENHAM (outline.line_rasterization = \"bresenham\")",
        vulkan_match: None,
    },
];

/// Draws every demonstration into `out` and prints its figures.
pub fn demonstrate(twin: &mut Twin<'_>, given: &Model, style: &Style, out: &Path) -> Result<()> {
    println!(
        "{:<18} {:<52} {:<52}",
        "difference", "GL's default against Vulkan", "matched"
    );
    for d in DEMONSTRATIONS {
        let mut s = style.clone();
        for kv in d.set {
            s = apply_set(&s, kv).map_err(anyhow::Error::msg)?;
        }
        let own;
        let model = match d.model {
            Some(source) => {
                let mesh = mesh::Mesh::load(source)?;
                let camera = toonvk::Camera::default();
                own = Model { mesh, camera };
                &own
            }
            None => given,
        };
        let dir = out.join(d.difference.name());
        std::fs::create_dir_all(&dir)?;
        let (gl_native, vk_native) = pictures(twin, model, &s, &[d.difference])?;
        let (gl_matched, vk_matched) = pictures(twin, model, &s, &[])?;
        let (n, n_heat) = figures(&gl_native, &vk_native)?;
        let (m, m_heat) = figures(&gl_matched, &vk_matched)?;
        save(&dir, "gl-native.png", &gl_native)?;
        save(&dir, "vulkan-native.png", &vk_native)?;
        save(&dir, "gl-matched.png", &gl_matched)?;
        save(&dir, "vulkan-matched.png", &vk_matched)?;
        save(&dir, "flip-native.png", &n_heat)?;
        save(&dir, "flip-matched.png", &m_heat)?;
        println!("{:<18} {:<52} {m}", d.difference.name(), n.to_string());
        println!("{:<18} matched by {}", "", d.matched_by);
        if let Some((key, what)) = d.vulkan_match {
            let v = apply_set(&s, key).map_err(anyhow::Error::msg)?;
            let vk = twin.vulkan(model, &super::vulkan_style(&v, &[d.difference]))?;
            let (f, heat) = figures(&gl_native, &vk)?;
            save(&dir, "vulkan-matched-by-vulkan.png", &vk)?;
            save(&dir, "flip-matched-by-vulkan.png", &heat)?;
            println!("{:<18} or on the Vulkan side by {what} ({key}): {f}", "");
        }
    }
    println!(
        "wrote {}/<difference>/: gl-native.png, vulkan-native.png, gl-matched.png, vulkan-matched.png, flip-*.png",
        out.display()
    );
    Ok(())
}
