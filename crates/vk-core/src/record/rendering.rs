//! The rendering scope: the layout transitions into it, `vkCmdBeginRendering` with the
//! clear and the MSAA resolve, `vkCmdEndRendering`, and GL's viewport orientation
//! (GL: `glBindFramebuffer`, `glClear`, `glBlitFramebuffer`, `glViewport`).

use ash::vk;

use super::Recorder;
use crate::commands::{image_barrier, ImageBarrier};
use crate::target::TargetViews;

impl<'a> Recorder<'a> {
    /// Transitions the target's images for drawing and begins dynamic rendering with the
    /// colour cleared to `clear` and depth to 1 (GL: `glBindFramebuffer` + `glClearColor` +
    /// `glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)`). With `clear` None, rendering
    /// resumes on what an earlier rendering scope of this frame left (loaded, not
    /// cleared). `keep` stores the multisampled colour and the depth at the end, so that a
    /// later scope can resume (otherwise they are discarded after the resolve).
    pub fn begin_rendering(&self, views: &TargetViews<'a>, clear: Option<[f32; 4]>, keep: bool) {
        debug_assert!(
            !self.rendering.get(),
            "vkCmdBeginRendering inside rendering"
        );
        if clear.is_none() {
            // The previous scope's attachment writes before this scope's loads and writes.
            let stages = vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT
                | vk::PipelineStageFlags2::EARLY_FRAGMENT_TESTS
                | vk::PipelineStageFlags2::LATE_FRAGMENT_TESTS;
            let access = vk::AccessFlags2::COLOR_ATTACHMENT_WRITE
                | vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_WRITE;
            self.memory_barrier(
                stages,
                access,
                stages,
                access
                    | vk::AccessFlags2::COLOR_ATTACHMENT_READ
                    | vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_READ,
                "the previous rendering scope's colour and depth writes before this scope loads them and draws on",
            );
            self.begin_rendering_scope(views, None, keep);
            return;
        }
        self.transition_for_rendering(views);
        self.begin_rendering_scope(views, clear, keep);
    }

    fn transition_for_rendering(&self, views: &TargetViews<'a>) {
        let label = self.log_barrier(|| {
            "colour and depth images UNDEFINED -> ATTACHMENT_OPTIMAL — their old contents are \
             discarded (loadOp CLEAR follows), and the frame's attachment writes wait for the layout \
             change (GL does layout changes itself)"
                .into()
        });
        let color_barrier = ImageBarrier {
            old_layout: vk::ImageLayout::UNDEFINED,
            new_layout: vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL,
            src_stage: vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT,
            src_access: vk::AccessFlags2::NONE,
            dst_stage: vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT,
            dst_access: vk::AccessFlags2::COLOR_ATTACHMENT_WRITE,
        };
        self.attachment_barrier(
            views.color_image,
            vk::ImageAspectFlags::COLOR,
            color_barrier,
        );
        if views.resolve.is_some() {
            self.attachment_barrier(
                views.final_image,
                vk::ImageAspectFlags::COLOR,
                color_barrier,
            );
        }
        let depth_stages = vk::PipelineStageFlags2::EARLY_FRAGMENT_TESTS
            | vk::PipelineStageFlags2::LATE_FRAGMENT_TESTS;
        self.attachment_barrier(
            views.depth_image,
            crate::target::depth_aspects(views.depth_format),
            ImageBarrier {
                old_layout: vk::ImageLayout::UNDEFINED,
                new_layout: crate::target::depth_layout(views.depth_format),
                src_stage: depth_stages,
                src_access: vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_WRITE,
                dst_stage: depth_stages,
                dst_access: vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_WRITE
                    | vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_READ,
            },
        );
        if label {
            self.end_label();
        }
    }

    fn begin_rendering_scope(&self, views: &TargetViews<'a>, clear: Option<[f32; 4]>, keep: bool) {
        self.log("vkCmdBeginRendering", || {
            let store = if keep {
                "STORE (a later scope or the read-back loads it)"
            } else {
                "DONT_CARE (nothing reads it after the frame)"
            };
            let load = match clear {
                Some(c) => format!("loadOp CLEAR to ({}, {}, {}, {})", c[0], c[1], c[2], c[3]),
                None => "loadOp LOAD".into(),
            };
            let color = if views.resolve.is_some() {
                format!("{load}, storeOp {store}, resolveMode AVERAGE into the single-sample image (storeOp STORE)")
            } else {
                format!("{load}, storeOp STORE")
            };
            format!(
                "{}x{}, colour {color}, depth {}, storeOp {store}{}",
                views.extent.width,
                views.extent.height,
                if clear.is_some() {
                    "loadOp CLEAR to 1.0"
                } else {
                    "loadOp LOAD"
                },
                match (crate::target::has_stencil(views.depth_format), clear.is_some()) {
                    (false, _) => "",
                    (true, true) => ", stencil (the same image) loadOp CLEAR to 0",
                    (true, false) => ", stencil (the same image) loadOp LOAD",
                }
            )
        });
        let load = if clear.is_some() {
            vk::AttachmentLoadOp::CLEAR
        } else {
            vk::AttachmentLoadOp::LOAD
        };
        let kept = if keep {
            vk::AttachmentStoreOp::STORE
        } else {
            vk::AttachmentStoreOp::DONT_CARE
        };
        let mut color = vk::RenderingAttachmentInfo::default()
            .image_view(views.color)
            .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
            .load_op(load)
            .store_op(vk::AttachmentStoreOp::STORE)
            .clear_value(vk::ClearValue {
                color: vk::ClearColorValue {
                    float32: clear.unwrap_or_default(),
                },
            });
        if let Some(resolve) = views.resolve {
            // The multisampled image is resolved into the single-sample one at the end of
            // rendering (GL: glBlitFramebuffer from the MSAA FBO), then discarded.
            color = color
                .store_op(kept)
                .resolve_mode(vk::ResolveModeFlags::AVERAGE)
                .resolve_image_view(resolve)
                .resolve_image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL);
        }
        let colors = [color];
        let depth = vk::RenderingAttachmentInfo::default()
            .image_view(views.depth)
            .image_layout(crate::target::depth_layout(views.depth_format))
            .load_op(load)
            .store_op(kept)
            .clear_value(vk::ClearValue {
                depth_stencil: vk::ClearDepthStencilValue {
                    depth: 1.0,
                    stencil: 0,
                },
            });
        let mut info = vk::RenderingInfo::default()
            .render_area(vk::Rect2D {
                offset: vk::Offset2D::default(),
                extent: views.extent,
            })
            .layer_count(1)
            .color_attachments(&colors)
            .depth_attachment(&depth);
        // A depth/stencil image is both attachments, the same view (GL: one
        // GL_DEPTH_STENCIL_ATTACHMENT); the stencil is cleared to 0 with the depth.
        if crate::target::has_stencil(views.depth_format) {
            info = info.stencil_attachment(&depth);
        }
        // SAFETY: recording (`Recorder::new`); the views are alive and in the layouts just transitioned to.
        unsafe { self.device.raw().cmd_begin_rendering(self.cmd, &info) };
        self.rendering.set(true);
    }

    /// Ends dynamic rendering; the final image stays in `COLOR_ATTACHMENT_OPTIMAL`.
    pub fn end_rendering(&self) {
        self.log("vkCmdEndRendering", String::new);
        debug_assert!(
            self.rendering.get(),
            "vkCmdEndRendering with no rendering scope open"
        );
        self.rendering.set(false);
        // SAFETY: matches `begin_rendering`.
        unsafe { self.device.raw().cmd_end_rendering(self.cmd) };
    }

    /// Sets a full-target viewport with GL's orientation (GL: `glViewport`).
    ///
    /// The height is negative (core since Vulkan 1.1): clip-space +Y then points up as in GL,
    /// and counter-clockwise triangles stay front-facing. The scissor covers the target.
    pub fn set_viewport_gl(&self, extent: vk::Extent2D) {
        self.log("vkCmdSetViewport", || {
            format!(
                "x 0, y {h}, width {}, height -{h}, depth 0 to 1",
                extent.width,
                h = extent.height
            )
        });
        let viewport = vk::Viewport {
            x: 0.0,
            y: extent.height as f32,
            width: extent.width as f32,
            height: -(extent.height as f32),
            min_depth: 0.0,
            max_depth: 1.0,
        };
        let scissor = vk::Rect2D {
            offset: vk::Offset2D::default(),
            extent,
        };
        self.log("vkCmdSetScissor", || {
            format!(
                "x 0, y 0, width {}, height {} (the whole target)",
                extent.width, extent.height
            )
        });
        self.set_dynamic(vk::DynamicState::VIEWPORT);
        self.set_dynamic(vk::DynamicState::SCISSOR);
        // SAFETY: recording (`Recorder::new`); viewport and scissor are dynamic in every pipeline.
        unsafe {
            self.device.raw().cmd_set_viewport(self.cmd, 0, &[viewport]);
            self.device.raw().cmd_set_scissor(self.cmd, 0, &[scissor]);
        }
    }

    /// Limits drawing to `rect` (pixels from the top left; GL: `glScissor` with
    /// `GL_SCISSOR_TEST`), until the next `set_scissor` or `set_viewport_gl`.
    pub fn set_scissor(&self, rect: vk::Rect2D) {
        self.log("vkCmdSetScissor", || {
            format!(
                "x {}, y {}, width {}, height {}",
                rect.offset.x, rect.offset.y, rect.extent.width, rect.extent.height
            )
        });
        self.set_dynamic(vk::DynamicState::SCISSOR);
        // SAFETY: recording (`Recorder::new`); the scissor is dynamic in every pipeline, and
        // a rectangle with a non-negative offset is valid whatever its size.
        unsafe { self.device.raw().cmd_set_scissor(self.cmd, 0, &[rect]) };
    }

    /// A barrier on one of the target's attachments.
    fn attachment_barrier(
        &self,
        image: crate::image::ImageRef<'a>,
        aspect: vk::ImageAspectFlags,
        barrier: ImageBarrier,
    ) {
        // SAFETY: `self.cmd` is recording and ours, and the target's images are live images
        // of this device ([`Recorder::new`]'s contract covers the views of `TargetViews`);
        // every barrier here starts from UNDEFINED.
        unsafe { image_barrier(self.device, self.cmd, image.raw(), aspect, barrier) };
    }
}
