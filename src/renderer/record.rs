//! Recording a frame: the passes in order, and the pause in rendering between the model
//! pass and the rest for compute work (`Renderer::prepare`, in `renderer.rs`, decides what
//! the frame draws).

use vk_core::record::Recorder;
use vk_core::target::TargetViews;
use vk_core::vk;

use super::{PreparedFrame, Scene, Timing};
use crate::overlay::PreparedOverlay;

impl PreparedFrame<'_> {
    /// Records the frame for `scene` into `rec`: the model pass, a pause for compute work
    /// (line extraction, outline culling) if there is any, the outline and the lines. The
    /// image is left in `COLOR_ATTACHMENT_OPTIMAL`. `timing`: timestamps between passes.
    pub fn record<'a>(
        &'a self,
        rec: &Recorder<'a>,
        views: &TargetViews<'a>,
        scene: &Scene<'a>,
        timing: Option<Timing<'a>>,
    ) {
        self.record_with_overlay(rec, views, scene, timing, None);
    }

    /// As [`record`](Self::record), with `overlay` (the viewer's panel) drawn last in the
    /// frame's rendering scope, over everything, before the resolve.
    pub fn record_with_overlay<'a>(
        &'a self,
        rec: &Recorder<'a>,
        views: &TargetViews<'a>,
        scene: &Scene<'a>,
        timing: Option<Timing<'a>>,
        overlay: Option<&'a PreparedOverlay<'a>>,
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
        let (set, layouts) = (self.frame_set, self.layouts);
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
        let extract_late = self.model.is_some()
            && !split
            && self.samples == vk::SampleCountFlags::TYPE_1
            && self.lines.as_ref().is_some_and(|l| l.plan.extract);
        let extract = || {
            if let Some(lines) = &self.lines {
                rec.section("lines extraction");
                lines.extract(rec, self.slot, set, layouts);
            }
        };
        // Culling by facing alone needs no depth: before the frame, with no pause (split for
        // per-pass timing, it runs in the pause, timed as the culling).
        let facing = self
            .outline
            .as_ref()
            .is_some_and(|o| o.culls() && !o.culls_after_model());
        let facing_early = facing && !split;
        mark(0, false);
        if !extract_late {
            extract();
        }
        if facing_early {
            if let Some(outline) = &self.outline {
                outline.record_cull(rec, views, set, layouts, &scene.style.outline);
            }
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
        let cull = self.outline.as_ref().is_some_and(|o| o.culls_after_model());
        let pause = cull || extract_late || (facing && split);
        rec.begin_rendering(views, Some(clear), split || self.keep_depth || pause);
        rec.set_viewport_gl(views.extent);
        rec.bind_vertex_buffers(&[&mesh.vertices, &mesh.surface]);
        rec.bind_index_buffer(&mesh.indices);
        rec.bind_descriptor_set(&layouts.model, 0, set);
        if let Some(floor) = &self.floor {
            floor.record(rec, mesh, scene.style.shading.two_sided);
        }
        if let Some(model) = &self.model {
            rec.section("model");
            model.record(
                rec,
                layouts,
                mesh,
                scene.style,
                self.lines
                    .as_ref()
                    .is_some_and(|l| !l.plan.variant.kinds.is_empty()),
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
            if let Some(outline) = self.outline.as_ref().filter(|_| !facing_early) {
                outline.record_cull(rec, views, set, layouts, &scene.style.outline);
            }
            mark(3, false);
            rec.begin_rendering(views, None, split || self.keep_depth);
        } else {
            mark(3, true);
        }
        if let Some(outline) = &self.outline {
            rec.section("outline");
            outline.record(rec, mesh, &scene.style.outline, layouts);
        }
        mark(4, true);
        if let Some(lines) = &self.lines {
            rec.section("lines");
            lines.draw(rec, set, layouts);
        }
        if let Some(overlay) = overlay {
            mark(5, true);
            overlay.record(rec);
        }
        rec.section("end");
        rec.end_rendering();
        mark(if overlay.is_some() { 6 } else { 5 }, false);
        rec.end_sections();
        if frame_label {
            rec.end_label();
        }
    }
}
