//! A pipeline description printed state by state, as `toonvk passes` shows it (dynamic
//! states say so; their values are what the passes record).

use std::fmt;

use ash::vk;

use super::PipelineDesc;

impl fmt::Display for PipelineDesc {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let r = &self.raster;
        writeln!(f, "pipeline '{}'", self.name)?;
        writeln!(f, "  inputAssembly.topology     = {:?}", self.topology)?;
        for (b, stride) in self.vertex_input.strides.iter().enumerate() {
            writeln!(f, "  vertexInput.binding[{b}]     = stride {stride} bytes")?;
        }
        for a in &self.vertex_input.attributes {
            writeln!(
                f,
                "  vertexInput.attribute[{}]   = {:?} at binding {} offset {}",
                a.location, a.format, a.binding, a.offset
            )?;
        }
        writeln!(f, "  rasterization.polygonMode  = {:?}", r.polygon_mode)?;
        if self.dynamic.contains(&vk::DynamicState::CULL_MODE) {
            writeln!(
                f,
                "  rasterization.cullMode     = dynamic (vkCmdSetCullMode)"
            )?;
        } else if r.cull_mode.is_empty() {
            writeln!(f, "  rasterization.cullMode     = NONE")?;
        } else {
            writeln!(f, "  rasterization.cullMode     = {:?}", r.cull_mode)?;
        }
        writeln!(f, "  rasterization.frontFace    = {:?}", r.front_face)?;
        if self.dynamic.contains(&vk::DynamicState::LINE_WIDTH) {
            writeln!(
                f,
                "  rasterization.lineWidth    = dynamic (vkCmdSetLineWidth)"
            )?;
        } else {
            writeln!(f, "  rasterization.lineWidth    = {}", r.line_width)?;
        }
        match r.depth_bias {
            // Dynamic: the values are whatever the pass records (`toonvk passes` prints them).
            Some(_) if self.dynamic.contains(&vk::DynamicState::DEPTH_BIAS) => writeln!(
                f,
                "  rasterization.depthBias    = on, dynamic (vkCmdSetDepthBias)"
            )?,
            Some(b) => writeln!(
                f,
                "  rasterization.depthBias    = on, constant {} slope {} clamp {}",
                b.constant, b.slope, b.clamp
            )?,
            None => writeln!(f, "  rasterization.depthBias    = off")?,
        }
        writeln!(
            f,
            "  depthStencil               = test {} write {} compare {:?}",
            self.depth.test, self.depth.write, self.depth.compare
        )?;
        if let Some(st) = &self.stencil {
            writeln!(
                f,
                "  depthStencil.stencil       = test on, front = back: compareOp {:?} reference {} compareMask 0x{:02X} passOp {:?} failOp KEEP depthFailOp KEEP writeMask 0x{:02X}",
                st.compare, st.reference, st.compare_mask, st.pass, st.write_mask
            )?;
        }
        match self.blend.equation {
            Some(e) => {
                writeln!(
                    f,
                    "  colorBlend.color           = {:?} * src {:?} {:?} * dst",
                    e.color.src, e.color.op, e.color.dst
                )?;
                writeln!(
                    f,
                    "  colorBlend.alpha           = {:?} * src {:?} {:?} * dst",
                    e.alpha.src, e.alpha.op, e.alpha.dst
                )?;
            }
            None => writeln!(f, "  colorBlend                 = off")?,
        }
        writeln!(
            f,
            "  colorBlend.writeMask       = {}",
            write_mask(self.blend.write_mask)
        )?;
        writeln!(f, "  multisample.samples        = {:?}", self.samples)?;
        writeln!(f, "  dynamic                    = {:?}", self.dynamic)?;
        for c in &self.specialization {
            writeln!(
                f,
                "  specialization[{:>2}]        = {} = {}",
                c.id, c.name, c.value
            )?;
        }
        write!(
            f,
            "  rendering                  = colour {:?}, depth {:?}",
            self.color_format, self.depth_format
        )
    }
}

/// `RGBA`, `A`, `none`: the channels a write mask lets through.
fn write_mask(mask: vk::ColorComponentFlags) -> String {
    let names = [
        (vk::ColorComponentFlags::R, 'R'),
        (vk::ColorComponentFlags::G, 'G'),
        (vk::ColorComponentFlags::B, 'B'),
        (vk::ColorComponentFlags::A, 'A'),
    ];
    let s: String = names
        .iter()
        .filter(|(f, _)| mask.contains(*f))
        .map(|(_, c)| *c)
        .collect();
    if s.is_empty() {
        "none".into()
    } else {
        s
    }
}
