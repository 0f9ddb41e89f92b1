//! Recording a frame: the passes in order, and the pause in rendering between the model
//! pass and the rest for compute work (`Renderer::prepare`, in `renderer.rs`, decides what
//! the frame draws).

use vk_core::record::Recorder;
use vk_core::target::TargetViews;
use vk_core::vk;

use super::{FramePlan, Renderer, Scene, Timing};
use crate::passes::outline::OutlineDraw;

impl Renderer {
    /// Records `plan` for `scene` into `rec`: the model pass, a pause for compute work
    /// (line extraction, outline culling) if there is any, the outline and the lines. The
    /// image is left in `COLOR_ATTACHMENT_OPTIMAL`. `timing`: timestamps between passes.
    pub fn record<'a>(
        &'a self,
        rec: &Recorder<'a>,
        plan: &FramePlan,
        views: &TargetViews<'a>,
        scene: &Scene<'a>,
        timing: Option<Timing<'a>>,
    ) {
        let split = timing.is_some_and(|t| t.per_pass);
        let mark = |i: u32, inside: bool| {
            if let Some(t) = timing {
                if inside && split {
                    rec.end_rendering();
                }
                t.queries
                    .write(rec, vk::PipelineStageFlags2::ALL_COMMANDS, i);
                if inside && split {
                    rec.begin_rendering(views, None, true);
                }
            }
        };
        let set = &self.slots[plan.slot].set;
        let mesh = scene.mesh;
        // The whole frame under one debug label, the passes under theirs (sections).
        let frame_label = rec.begin_label(&format!(
            "toonvk frame: style {}, {}x{}",
            scene.style.name, views.extent.width, views.extent.height
        ));
        // On one sample (CPU devices' default) the line extraction runs after the model
        // pass, while rendering pauses (with the outline's culling when it culls):
        // lavapipe's compute threads then find the lines while its rasterizer threads draw
        // the model, instead of one waiting for the other. A multisampled target would
        // store, resolve and load its samples for the pause: there it runs first, as it
        // does with per-pass timing, where each pass is timed by itself.
        let extract_late = plan.model.is_some()
            && !split
            && self.target.samples == vk::SampleCountFlags::TYPE_1
            && plan.lines.as_ref().is_some_and(|l| l.extract);
        let extract = || {
            if let Some(lines) = &plan.lines {
                rec.section("lines extraction");
                self.lines
                    .extract(rec, lines, plan.slot, set, &self.layouts);
            }
        };
        mark(0, false);
        if !extract_late {
            extract();
        }
        mark(1, false);
        // Transparent: cleared to zero, so that blending leaves colour premultiplied by
        // coverage (un-premultiplied on read-back, `RgbaImage::unpremultiply`).
        let bg = scene.style.background;
        let clear = if scene.style.transparent {
            [0.0; 4]
        } else {
            [bg[0], bg[1], bg[2], 1.0]
        };
        rec.section("frame");
        let cull = matches!(plan.outline, Some(OutlineDraw::Lines { cull: true, .. }));
        let pause = cull || extract_late;
        rec.begin_rendering(views, Some(clear), split || self.keep_depth || pause);
        rec.set_viewport_gl(views.extent);
        rec.bind_vertex_buffers(&[&mesh.vertices, &mesh.surface]);
        rec.bind_index_buffer(&mesh.indices);
        rec.bind_descriptor_set(&self.layouts.model, 0, set);
        if plan.floor {
            self.floor.record(rec, mesh, scene.style.shading.two_sided);
        }
        if let Some(variant) = &plan.model {
            rec.section("model");
            self.model.record(
                rec,
                &self.layouts,
                variant,
                mesh,
                scene.style,
                plan.lines.is_some_and(|l| !l.variant.kinds.is_empty()),
            );
        }
        mark(2, true);
        if pause {
            // Compute work between the model pass and the rest: the line extraction, and
            // the culling, which reads the model's depth.
            rec.end_rendering();
            if extract_late {
                extract();
            }
            if let Some(draw) = plan.outline.filter(|_| cull) {
                self.outline
                    .record_cull(rec, draw, views, set, &self.layouts);
            }
            rec.begin_rendering(views, None, split || self.keep_depth);
        }
        if let Some(draw) = plan.outline {
            rec.section("outline");
            self.outline.record(rec, draw, mesh, &scene.style.outline);
        }
        mark(3, true);
        if let Some(lines) = &plan.lines {
            rec.section("lines");
            self.lines.draw(rec, lines, set, &self.layouts);
        }
        rec.section("end");
        rec.end_rendering();
        mark(4, false);
        rec.end_sections();
        if frame_label {
            rec.end_label();
        }
    }
}
