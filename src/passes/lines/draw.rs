//! Drawing the extracted segments, inside rendering after the model and outline passes:
//! hidden lines first (faint, no depth test) if asked for, then the visible ones.
//!
//! Visible lines are drawn as ink in two steps, so that segments that overlap at their
//! joins do not blend twice (beads, had the ends been round and blended): every segment
//! writes the light its ink lets through into the alpha channel with `blendOp = MIN`, then
//! one full-screen triangle lays the line colour down in proportion to it and puts alpha
//! back to 1. Line types of different colours take one ink step each. Transparent pictures
//! need their alpha, so there the segments blend "over" directly. With `lines.ink = false`
//! they blend "over" too, drawn as Mesa draws rtsc's GL_LINE_SMOOTH lines (butt ends).
//!
//! | GL (rtsc)                                          | Vulkan (this file)                              |
//! |----------------------------------------------------|-------------------------------------------------|
//! | `glLineWidth(2.5)` + `GL_LINE_SMOOTH`              | `segments.vert`: a quad per segment, any width; `segments_body.glsl` cuts a capsule with an antialiased edge |
//! | `glDepthFunc(GL_LEQUAL); glDepthMask(GL_FALSE)`    | `depthCompareOp = LESS_OR_EQUAL`, `depthWriteEnable = false` |
//! | `glEnable(GL_BLEND)` (faded lines)                 | ink: `alphaBlendOp = MIN`, `colorWriteMask = A`; then `ONE_MINUS_DST_ALPHA / DST_ALPHA` |
//! | `glDisable(GL_DEPTH_TEST)` (hidden lines pass)     | a pipeline with the depth test off, blended "over" |
//! | `glDrawArrays(GL_LINES, 0, n)` with n from the CPU | `vkCmdDrawIndirect`: the GPU wrote the count    |

use vk_core::pipeline::{
    BlendEquation, BlendFactors, BlendState, DepthState, Pipeline, PipelineDesc, RasterState,
    VertexInput,
};
use vk_core::record::Recorder;
use vk_core::shader::ShaderModule;
use vk_core::vk;

use super::variant::KindSet;
use super::{LinePlan, PreparedLines};
use crate::passes::{PassContext, TargetFormat};
use crate::style::{Style, LINE_KINDS};

/// How a segment pipeline writes colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SegmentPaint {
    /// Hidden lines: the hidden colour, "over", no depth test.
    Hidden,
    /// Each type's colour, "over" (transparent pictures).
    Over,
    /// The light the ink lets through, into alpha with `MIN`.
    Ink,
    /// The full-screen step after [`SegmentPaint::Ink`]: the colour laid down by the ink.
    Composite,
}

impl SegmentPaint {
    const ALL: [SegmentPaint; 4] = [
        SegmentPaint::Hidden,
        SegmentPaint::Over,
        SegmentPaint::Ink,
        SegmentPaint::Composite,
    ];

    /// Whether a frame of `plan` draws with this paint.
    fn drawn_in(self, plan: &LinePlan) -> bool {
        match self {
            SegmentPaint::Hidden => plan.hidden,
            SegmentPaint::Over => !plan.ink,
            SegmentPaint::Ink | SegmentPaint::Composite => plan.ink,
        }
    }
}

/// The ink step's blending: alpha keeps the smaller value (MIN ignores the factors), the
/// colour channels are not written.
const INK: BlendState = BlendState {
    equation: Some(BlendEquation {
        color: BlendEquation::OVER.color,
        alpha: BlendFactors {
            src: vk::BlendFactor::ONE,
            dst: vk::BlendFactor::ONE,
            op: vk::BlendOp::MIN,
        },
    }),
    write_mask: vk::ColorComponentFlags::A,
};

/// The composite's blending: colour = line · (1 − dst.a) + dst · dst.a, alpha = 1.
const COMPOSITE: BlendState = BlendState {
    equation: Some(BlendEquation {
        color: BlendFactors {
            src: vk::BlendFactor::ONE_MINUS_DST_ALPHA,
            dst: vk::BlendFactor::DST_ALPHA,
            op: vk::BlendOp::ADD,
        },
        alpha: BlendFactors {
            src: vk::BlendFactor::ONE,
            dst: vk::BlendFactor::ZERO,
            op: vk::BlendOp::ADD,
        },
    }),
    write_mask: vk::ColorComponentFlags::RGBA,
};

/// The state of the segment pipeline that paints `paint`.
pub fn pipeline_desc(target: TargetFormat, paint: SegmentPaint) -> PipelineDesc {
    let (name, depth_test, blend) = match paint {
        SegmentPaint::Hidden => ("lines (hidden)", false, BlendState::OVER),
        SegmentPaint::Over => ("lines (segments, over)", true, BlendState::OVER),
        SegmentPaint::Ink => ("lines (segments, ink)", true, INK),
        SegmentPaint::Composite => ("lines (ink composite)", false, COMPOSITE),
    };
    PipelineDesc {
        name: name.into(),
        topology: vk::PrimitiveTopology::TRIANGLE_LIST,
        vertex_input: VertexInput::none(),
        raster: RasterState::FILL,
        depth: DepthState {
            test: depth_test,
            write: false,
            compare: vk::CompareOp::LESS_OR_EQUAL,
        },
        stencil: None,
        blend,
        dynamic: vec![],
        samples: target.samples,
        color_format: target.color,
        depth_format: target.depth,
        specialization: vec![],
    }
}

/// The push constants of one draw (`glsl/line_draw.glsl`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, bytemuck::Pod, bytemuck::Zeroable)]
struct LineDraw {
    kind_mask: u32,
    pad: [u32; 3],
    color: [f32; 4],
}

/// The ink steps of a frame: each distinct line colour with the types that have it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InkGroups {
    groups: [(KindSet, [f32; 3]); LINE_KINDS + 1],
    count: usize,
}

impl InkGroups {
    /// The groups of `kinds` by their colour under `style`.
    pub fn of(style: &Style, kinds: KindSet) -> Self {
        let mut out = Self {
            groups: [(KindSet::default(), [0.0; 3]); LINE_KINDS + 1],
            count: 0,
        };
        // The outline's edges first, in the outline's colour.
        if kinds.0 & KindSet::OUTLINE != 0 {
            let c = style.outline.color;
            out.groups[0] = (KindSet(KindSet::OUTLINE), [c[0], c[1], c[2]]);
            out.count = 1;
        }
        for kind in kinds.iter() {
            let color = style.lines.color_of(kind);
            match out.groups[..out.count].iter_mut().find(|g| g.1 == color) {
                Some(g) => g.0 .0 |= 1 << kind.index(),
                None => {
                    out.groups[out.count] = (KindSet::of([kind]), color);
                    out.count += 1;
                }
            }
        }
        out
    }

    /// The groups.
    pub fn iter(&self) -> impl Iterator<Item = &(KindSet, [f32; 3])> {
        self.groups[..self.count].iter()
    }
}

/// The pipelines one frame's segments are drawn with.
pub(super) struct SegmentPaints<'r> {
    /// Hidden lines first (None: not drawn).
    hidden: Option<&'r Pipeline>,
    /// Then the visible ones.
    visible: Visible<'r>,
}

/// How the visible segments are drawn.
enum Visible<'r> {
    /// Blended over the picture (transparent pictures).
    Over(&'r Pipeline),
    /// As ink, one step per colour: the ink pass, then the composite.
    Ink {
        ink: &'r Pipeline,
        composite: &'r Pipeline,
    },
}

/// The drawing half of the line pass: one pipeline per [`SegmentPaint`], built when first
/// needed.
pub(super) struct SegmentPipelines {
    built: [Option<Pipeline>; 4],
    vertex: ShaderModule,
    fullscreen: ShaderModule,
    fragments: [ShaderModule; 4],
}

impl SegmentPipelines {
    pub(super) fn new(device: &std::sync::Arc<vk_core::device::Device>) -> crate::Result<Self> {
        use crate::shaders;
        Ok(Self {
            built: [None, None, None, None],
            vertex: ShaderModule::new(device, shaders::SEGMENTS_VERT)?,
            fullscreen: ShaderModule::new(device, shaders::FULLSCREEN_VERT)?,
            fragments: [
                ShaderModule::new(device, shaders::SEGMENTS_HIDDEN_FRAG)?,
                ShaderModule::new(device, shaders::SEGMENTS_FRAG)?,
                ShaderModule::new(device, shaders::SEGMENTS_INK_FRAG)?,
                ShaderModule::new(device, shaders::SEGMENTS_COMPOSITE_FRAG)?,
            ],
        })
    }

    /// Builds the pipelines `plan` draws with.
    pub(super) fn build(&mut self, cx: &PassContext<'_>, plan: &LinePlan) -> crate::Result<()> {
        for (i, paint) in SegmentPaint::ALL.into_iter().enumerate() {
            if paint.drawn_in(plan) && self.built[i].is_none() {
                let vertex = if paint == SegmentPaint::Composite {
                    &self.fullscreen
                } else {
                    &self.vertex
                };
                self.built[i] = Some(Pipeline::new(
                    cx.device,
                    &cx.layouts.lines,
                    &pipeline_desc(cx.target, paint),
                    vertex,
                    Some(&self.fragments[i]),
                )?);
            }
        }
        Ok(())
    }

    /// The pipelines `plan` draws with (after [`SegmentPipelines::build`] for it).
    pub(super) fn paints(&self, plan: &LinePlan) -> SegmentPaints<'_> {
        let get = |paint: SegmentPaint| {
            self.built[paint as usize]
                .as_ref()
                .expect("built for this plan by `build`")
        };
        SegmentPaints {
            hidden: plan.hidden.then(|| get(SegmentPaint::Hidden)),
            visible: if plan.ink {
                Visible::Ink {
                    ink: get(SegmentPaint::Ink),
                    composite: get(SegmentPaint::Composite),
                }
            } else {
                Visible::Over(get(SegmentPaint::Over))
            },
        }
    }

    /// The pipelines built so far.
    pub(super) fn iter(&self) -> impl Iterator<Item = &Pipeline> {
        self.built.iter().flatten()
    }
}

impl PreparedLines<'_> {
    /// Draws the extracted segments (inside rendering, after the model pass): hidden ones
    /// first if asked for, then the visible ones, as ink per colour or blended "over".
    pub fn draw<'a>(
        &'a self,
        rec: &Recorder<'a>,
        frame_set: &'a vk_core::descriptors::DescriptorSet,
        layouts: &'a crate::passes::Layouts,
    ) {
        let (plan, b) = (&self.plan, self.buffers);
        let push = |mask: KindSet, color: [f32; 3]| {
            let c = LineDraw {
                kind_mask: mask.0 as u32,
                color: [color[0], color[1], color[2], 1.0],
                ..Default::default()
            };
            rec.push_constants(
                &layouts.lines,
                vk::ShaderStageFlags::VERTEX | vk::ShaderStageFlags::FRAGMENT,
                bytemuck::bytes_of(&c),
            );
        };
        let segments = |pipeline: &'a Pipeline, mask: KindSet| {
            rec.bind_pipeline(pipeline);
            rec.bind_descriptor_set(&layouts.lines, 0, frame_set);
            rec.bind_descriptor_set(&layouts.lines, 1, &b.set);
            push(mask, [0.0; 3]);
            rec.draw_indirect(&b.list.header);
        };
        let mut all = plan.variant.kinds;
        if plan.variant.outline {
            all.0 |= KindSet::OUTLINE;
        }
        if let Some(hidden) = self.paints.hidden {
            segments(hidden, plan.variant.kinds);
        }
        let (ink, composite) = match self.paints.visible {
            Visible::Over(over) => {
                segments(over, all);
                return;
            }
            Visible::Ink { ink, composite } => (ink, composite),
        };
        let [x, y, width, height] = plan.area;
        let area = vk::Rect2D {
            offset: vk::Offset2D {
                x: x as i32,
                y: y as i32,
            },
            extent: vk::Extent2D { width, height },
        };
        for &(mask, color) in plan.groups.iter() {
            segments(ink, mask);
            // The composite only where lines can be: the rest of the target is untouched.
            rec.set_scissor(area);
            rec.bind_pipeline(composite);
            push(mask, color);
            rec.draw(3);
            rec.set_scissor(vk::Rect2D {
                offset: vk::Offset2D::default(),
                extent: plan.extent,
            });
        }
    }
}

impl LinePlan {
    /// Limits the ink composite to where lines can be drawn: the screen rectangle of
    /// `bounds` under `mvp` (object to clip space), widened by `margin` pixels, within
    /// `extent`. The whole target where a corner is behind the eye.
    pub fn limit_to(
        &mut self,
        mvp: glam::Mat4,
        bounds: &mesh::Bounds,
        extent: vk::Extent2D,
        margin: f32,
    ) {
        self.extent = extent;
        let (lo, hi) = (glam::Vec3::from(bounds.min), glam::Vec3::from(bounds.max));
        let (mut min, mut max) = (glam::Vec2::splat(f32::MAX), glam::Vec2::splat(f32::MIN));
        for i in 0..8 {
            let p = glam::Vec3::new(
                if i & 1 == 0 { lo.x } else { hi.x },
                if i & 2 == 0 { lo.y } else { hi.y },
                if i & 4 == 0 { lo.z } else { hi.z },
            );
            let c = mvp * p.extend(1.0);
            if c.w <= 1e-6 {
                self.area = [0, 0, extent.width, extent.height];
                return;
            }
            let px = glam::Vec2::new(
                (c.x / c.w + 1.0) * 0.5 * extent.width as f32,
                (1.0 - c.y / c.w) * 0.5 * extent.height as f32,
            );
            min = min.min(px);
            max = max.max(px);
        }
        let size = glam::Vec2::new(extent.width as f32, extent.height as f32);
        let min = (min - margin).clamp(glam::Vec2::ZERO, size).floor();
        let max = (max + margin).clamp(glam::Vec2::ZERO, size).ceil();
        self.area = [
            min.x as u32,
            min.y as u32,
            (max.x - min.x) as u32,
            (max.y - min.y) as u32,
        ];
    }
}

/// Whether `style` draws any extracted segments (lines, or the outline's edges).
pub fn uses_segments(style: &Style) -> bool {
    style.lines.segment_kinds().next().is_some() || outline_edges(style)
}

/// Whether `style`'s outline is drawn from extracted silhouette edges.
pub fn outline_edges(style: &Style) -> bool {
    style.outline.enabled && style.outline.method == crate::style::OutlineMethod::Edges
}

/// The line types `style` extracts as segments.
pub fn segment_kinds(style: &Style) -> KindSet {
    KindSet::of(style.lines.segment_kinds())
}
