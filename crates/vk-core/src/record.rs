//! A thin safe wrapper over the `vkCmd*` calls the passes record.
//!
//! The rule that makes these safe to call: whoever owns the command buffer keeps every
//! object passed to a [`Recorder`] alive until the submission has completed (headless
//! renders wait on a fence; the viewer fences each frame in flight). Each method names the
//! GL 3 call it stands for.
//!
//! A recorder made with [`Recorder::traced`] also keeps a list of the commands and their
//! arguments as recorded ([`Traced`]), with the passes marked ([`Recorder::section`]):
//! `toonvk explain` prints the dynamic state a frame really sets from it.

use std::cell::RefCell;

use ash::vk;

use crate::buffer::Buffer;
use crate::commands::{image_barrier, ImageBarrier};
use crate::compute::ComputePipeline;
use crate::device::Device;
use crate::pipeline::{DepthBias, Pipeline, PipelineLayout};
use crate::target::TargetViews;

/// One recorded command: the `vkCmd*` name (or `section` for a pass marker) and its
/// arguments as text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Traced {
    /// `vkCmdSetLineWidth`, …
    pub call: &'static str,
    /// The arguments that matter, e.g. `5` or `constant 8, clamp 0, slope 4`.
    pub args: String,
}

/// Records commands into one command buffer.
pub struct Recorder<'a> {
    device: &'a Device,
    cmd: vk::CommandBuffer,
    trace: Option<RefCell<Vec<Traced>>>,
}

impl<'a> Recorder<'a> {
    /// Wraps `cmd`.
    ///
    /// # Safety
    ///
    /// `cmd` was allocated from a pool of `device`, is not pending execution when
    /// [`Recorder::begin`] is called, and is used by no other thread while this recorder
    /// lives; every object recorded into it stays alive until its submission completes.
    pub unsafe fn new(device: &'a Device, cmd: vk::CommandBuffer) -> Self {
        Self {
            device,
            cmd,
            trace: None,
        }
    }

    /// The same recorder, also keeping the list of what it records.
    pub fn traced(mut self) -> Self {
        self.trace = Some(RefCell::new(Vec::new()));
        self
    }

    /// The commands recorded so far (empty unless [`Recorder::traced`]).
    pub fn take_trace(&self) -> Vec<Traced> {
        self.trace
            .as_ref()
            .map(|t| std::mem::take(&mut *t.borrow_mut()))
            .unwrap_or_default()
    }

    /// Marks the start of a pass in the trace (records nothing into the command buffer).
    pub fn section(&self, name: &str) {
        self.log("section", || name.to_owned());
    }

    fn log(&self, call: &'static str, args: impl FnOnce() -> String) {
        if let Some(t) = &self.trace {
            t.borrow_mut().push(Traced { call, args: args() });
        }
    }

    /// Begins recording (implicitly resetting the buffer; its pool allows that).
    pub fn begin(&self) -> crate::Result<()> {
        let info = vk::CommandBufferBeginInfo::default()
            .flags(vk::CommandBufferUsageFlags::ONE_TIME_SUBMIT);
        // SAFETY: the buffer is not pending: its owner waited for the previous submission.
        unsafe { self.device.raw().begin_command_buffer(self.cmd, &info) }.map_err(|result| {
            crate::VkError::Call {
                call: "vkBeginCommandBuffer",
                result,
            }
        })
    }

    /// The command buffer.
    pub fn cmd(&self) -> vk::CommandBuffer {
        self.cmd
    }

    /// The device.
    pub fn device(&self) -> &Device {
        self.device
    }

    /// Transitions the target's images for drawing and begins dynamic rendering with the
    /// colour cleared to `clear` and depth to 1 (GL: `glBindFramebuffer` + `glClearColor` +
    /// `glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)`). With `clear` None, rendering
    /// resumes on what an earlier rendering scope of this frame left (loaded, not
    /// cleared). `keep` stores the multisampled colour and the depth at the end, so that a
    /// later scope can resume (otherwise they are discarded after the resolve).
    pub fn begin_rendering(&self, views: &TargetViews, clear: Option<[f32; 4]>, keep: bool) {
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
            );
            self.begin_rendering_scope(views, None, keep);
            return;
        }
        self.transition_for_rendering(views);
        self.begin_rendering_scope(views, clear, keep);
    }

    fn transition_for_rendering(&self, views: &TargetViews) {
        self.log("vkCmdPipelineBarrier2", || "colour and depth images UNDEFINED -> ATTACHMENT_OPTIMAL (GL does layout changes itself)".into());
        let color_barrier = ImageBarrier {
            old_layout: vk::ImageLayout::UNDEFINED,
            new_layout: vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL,
            src_stage: vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT,
            src_access: vk::AccessFlags2::NONE,
            dst_stage: vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT,
            dst_access: vk::AccessFlags2::COLOR_ATTACHMENT_WRITE,
        };
        image_barrier(
            self.device,
            self.cmd,
            views.color_image,
            vk::ImageAspectFlags::COLOR,
            color_barrier,
        );
        if views.resolve.is_some() {
            image_barrier(
                self.device,
                self.cmd,
                views.final_image,
                vk::ImageAspectFlags::COLOR,
                color_barrier,
            );
        }
        let depth_stages = vk::PipelineStageFlags2::EARLY_FRAGMENT_TESTS
            | vk::PipelineStageFlags2::LATE_FRAGMENT_TESTS;
        image_barrier(
            self.device,
            self.cmd,
            views.depth_image,
            vk::ImageAspectFlags::DEPTH,
            ImageBarrier {
                old_layout: vk::ImageLayout::UNDEFINED,
                new_layout: vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL,
                src_stage: depth_stages,
                src_access: vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_WRITE,
                dst_stage: depth_stages,
                dst_access: vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_WRITE
                    | vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_READ,
            },
        );
    }

    fn begin_rendering_scope(&self, views: &TargetViews, clear: Option<[f32; 4]>, keep: bool) {
        self.log("vkCmdBeginRendering", || {
            format!(
                "{}x{}, colour {}{}, depth {}",
                views.extent.width,
                views.extent.height,
                match clear {
                    Some(c) => format!("loadOp CLEAR to ({}, {}, {}, {})", c[0], c[1], c[2], c[3]),
                    None => "loadOp LOAD".into(),
                },
                if views.resolve.is_some() {
                    ", resolveMode AVERAGE into the single-sample image"
                } else {
                    ""
                },
                if clear.is_some() {
                    "loadOp CLEAR to 1.0"
                } else {
                    "loadOp LOAD"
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
            .image_layout(vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL)
            .load_op(load)
            .store_op(kept)
            .clear_value(vk::ClearValue {
                depth_stencil: vk::ClearDepthStencilValue {
                    depth: 1.0,
                    stencil: 0,
                },
            });
        let info = vk::RenderingInfo::default()
            .render_area(vk::Rect2D {
                offset: vk::Offset2D::default(),
                extent: views.extent,
            })
            .layer_count(1)
            .color_attachments(&colors)
            .depth_attachment(&depth);
        // SAFETY: recording; the views are alive and in the layouts just transitioned to.
        unsafe { self.device.raw().cmd_begin_rendering(self.cmd, &info) };
    }

    /// Ends dynamic rendering; the final image stays in `COLOR_ATTACHMENT_OPTIMAL`.
    pub fn end_rendering(&self) {
        self.log("vkCmdEndRendering", String::new);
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
        // SAFETY: recording; viewport and scissor are dynamic in every pipeline.
        unsafe {
            self.device.raw().cmd_set_viewport(self.cmd, 0, &[viewport]);
            self.device.raw().cmd_set_scissor(self.cmd, 0, &[scissor]);
        }
    }

    /// Binds a graphics pipeline (GL: `glUseProgram` plus all the fixed-function state).
    pub fn bind_pipeline(&self, pipeline: &Pipeline) {
        self.log("vkCmdBindPipeline", || {
            format!("GRAPHICS '{}'", pipeline.desc().name)
        });
        // SAFETY: recording; the pipeline is alive.
        unsafe {
            self.device.raw().cmd_bind_pipeline(
                self.cmd,
                vk::PipelineBindPoint::GRAPHICS,
                pipeline.raw(),
            )
        };
    }

    /// Binds descriptor set number `index` (GL: `glBindBufferBase` / `glBindTexture`).
    pub fn bind_descriptor_set(&self, layout: &PipelineLayout, index: u32, set: vk::DescriptorSet) {
        self.log("vkCmdBindDescriptorSets", || {
            format!("GRAPHICS set {index}")
        });
        // SAFETY: recording; the set matches set `index` of `layout` and is fully written.
        unsafe {
            self.device.raw().cmd_bind_descriptor_sets(
                self.cmd,
                vk::PipelineBindPoint::GRAPHICS,
                layout.raw(),
                index,
                &[set],
                &[],
            )
        };
    }

    /// Pushes constants (GL: `glUniform*` for small per-draw values).
    pub fn push_constants(
        &self,
        layout: &PipelineLayout,
        stages: vk::ShaderStageFlags,
        bytes: &[u8],
    ) {
        self.log("vkCmdPushConstants", || {
            format!("{} bytes to {stages:?}", bytes.len())
        });
        // SAFETY: recording; the range lies within the layout's push-constant range.
        unsafe {
            self.device
                .raw()
                .cmd_push_constants(self.cmd, layout.raw(), stages, 0, bytes)
        };
    }

    /// Binds vertex buffers to bindings 0, 1, ... (at most 4; GL: `glBindVertexArray`).
    pub fn bind_vertex_buffers(&self, buffers: &[&Buffer]) {
        self.log("vkCmdBindVertexBuffers", || {
            format!("{} bindings from 0", buffers.len())
        });
        let n = buffers.len().min(4);
        let mut raw = [vk::Buffer::null(); 4];
        for (r, b) in raw.iter_mut().zip(buffers) {
            *r = b.raw();
        }
        let offsets = [0; 4];
        // SAFETY: recording; the buffers are alive and have VERTEX_BUFFER usage.
        unsafe {
            self.device
                .raw()
                .cmd_bind_vertex_buffers(self.cmd, 0, &raw[..n], &offsets[..n])
        };
    }

    /// Copies `size` bytes from `src` at `src_offset` to `dst` at `dst_offset`, outside
    /// rendering (GL: `glCopyBufferSubData`).
    pub fn copy_buffer(
        &self,
        src: &Buffer,
        src_offset: u64,
        dst: &Buffer,
        dst_offset: u64,
        size: u64,
    ) {
        self.log("vkCmdCopyBuffer", || format!("{size} bytes"));
        let region = vk::BufferCopy {
            src_offset,
            dst_offset,
            size,
        };
        // SAFETY: recording outside rendering; both ranges lie inside buffers with
        // TRANSFER_SRC and TRANSFER_DST usage, alive until the submission completes.
        unsafe {
            self.device
                .raw()
                .cmd_copy_buffer(self.cmd, src.raw(), dst.raw(), &[region])
        };
    }

    /// Binds a 32-bit index buffer (GL: `GL_ELEMENT_ARRAY_BUFFER`).
    pub fn bind_index_buffer(&self, buffer: &Buffer) {
        self.log("vkCmdBindIndexBuffer", || "UINT32".into());
        // SAFETY: recording; the buffer is alive and has INDEX_BUFFER usage.
        unsafe {
            self.device.raw().cmd_bind_index_buffer(
                self.cmd,
                buffer.raw(),
                0,
                vk::IndexType::UINT32,
            )
        };
    }

    /// Draws indexed triangles (GL: `glDrawElements`).
    pub fn draw_indexed(&self, index_count: u32, first_index: u32) {
        self.log("vkCmdDrawIndexed", || {
            format!("{index_count} indices from {first_index}")
        });
        // SAFETY: recording inside rendering with a pipeline and buffers bound.
        unsafe {
            self.device
                .raw()
                .cmd_draw_indexed(self.cmd, index_count, 1, first_index, 0, 0)
        };
    }

    /// Draws non-indexed vertices (GL: `glDrawArrays`).
    pub fn draw(&self, vertex_count: u32) {
        self.log("vkCmdDraw", || format!("{vertex_count} vertices"));
        // SAFETY: recording inside rendering with a pipeline bound.
        unsafe { self.device.raw().cmd_draw(self.cmd, vertex_count, 1, 0, 0) };
    }

    /// Binds a compute pipeline (GL: `glUseProgram` of a compute program).
    pub fn bind_compute_pipeline(&self, pipeline: &ComputePipeline) {
        self.log("vkCmdBindPipeline", || {
            format!("COMPUTE '{}'", pipeline.name())
        });
        // SAFETY: recording; the pipeline is alive.
        unsafe {
            self.device.raw().cmd_bind_pipeline(
                self.cmd,
                vk::PipelineBindPoint::COMPUTE,
                pipeline.raw(),
            )
        };
    }

    /// Binds descriptor set `index` for compute.
    pub fn bind_compute_descriptor_set(
        &self,
        layout: &PipelineLayout,
        index: u32,
        set: vk::DescriptorSet,
    ) {
        self.log("vkCmdBindDescriptorSets", || format!("COMPUTE set {index}"));
        // SAFETY: recording; the set matches set `index` of `layout`.
        unsafe {
            self.device.raw().cmd_bind_descriptor_sets(
                self.cmd,
                vk::PipelineBindPoint::COMPUTE,
                layout.raw(),
                index,
                &[set],
                &[],
            )
        };
    }

    /// Runs `groups` workgroups (GL: `glDispatchCompute`).
    pub fn dispatch(&self, groups: u32) {
        self.log("vkCmdDispatch", || format!("{} workgroups", groups.max(1)));
        // SAFETY: recording outside rendering with a compute pipeline bound.
        unsafe {
            self.device
                .raw()
                .cmd_dispatch(self.cmd, groups.max(1), 1, 1)
        };
    }

    /// Writes `data` (at most 64 KiB, a multiple of 4 bytes) into `buffer` at `offset`
    /// (GL: `glBufferSubData`).
    pub fn update_buffer(&self, buffer: &Buffer, offset: u64, data: &[u8]) {
        self.log("vkCmdUpdateBuffer", || {
            format!("{} bytes at {offset}", data.len())
        });
        // SAFETY: recording outside rendering; the range lies inside the buffer, which has
        // TRANSFER_DST usage.
        unsafe {
            self.device
                .raw()
                .cmd_update_buffer(self.cmd, buffer.raw(), offset, data)
        };
    }

    /// A global memory barrier (GL: `glMemoryBarrier`).
    pub fn memory_barrier(
        &self,
        src_stage: vk::PipelineStageFlags2,
        src_access: vk::AccessFlags2,
        dst_stage: vk::PipelineStageFlags2,
        dst_access: vk::AccessFlags2,
    ) {
        self.log("vkCmdPipelineBarrier2", || {
            let access = |a: vk::AccessFlags2| {
                if a.is_empty() {
                    "NONE".to_owned()
                } else {
                    format!("{a:?}")
                }
            };
            format!(
                "{src_stage:?} {} -> {dst_stage:?} {}",
                access(src_access),
                access(dst_access)
            )
        });
        let b = [vk::MemoryBarrier2::default()
            .src_stage_mask(src_stage)
            .src_access_mask(src_access)
            .dst_stage_mask(dst_stage)
            .dst_access_mask(dst_access)];
        let dep = vk::DependencyInfo::default().memory_barriers(&b);
        // SAFETY: recording.
        unsafe { self.device.raw().cmd_pipeline_barrier2(self.cmd, &dep) };
    }

    /// Draws indexed triangles with parameters from `buffer`, which holds one
    /// `VkDrawIndexedIndirectCommand` (GL: `glDrawElementsIndirect`).
    pub fn draw_indexed_indirect(&self, buffer: &Buffer) {
        self.log("vkCmdDrawIndexedIndirect", || {
            "count written by the GPU".into()
        });
        // SAFETY: recording inside rendering with a pipeline and an index buffer bound;
        // the buffer has INDIRECT_BUFFER usage and holds the 20-byte command at offset 0.
        unsafe {
            self.device
                .raw()
                .cmd_draw_indexed_indirect(self.cmd, buffer.raw(), 0, 1, 20)
        };
    }

    /// Sets the dynamic cull mode (Vulkan 1.3; GL: `glCullFace`).
    pub fn set_cull_mode(&self, mode: vk::CullModeFlags) {
        self.log("vkCmdSetCullMode", || {
            if mode.is_empty() {
                "NONE".into()
            } else {
                format!("{mode:?}")
            }
        });
        // SAFETY: recording; the bound pipeline has CULL_MODE dynamic.
        unsafe { self.device.raw().cmd_set_cull_mode(self.cmd, mode) };
    }

    /// Draws with parameters from `buffer` (GL: `glDrawArraysIndirect`).
    pub fn draw_indirect(&self, buffer: &Buffer) {
        self.log("vkCmdDrawIndirect", || "count written by the GPU".into());
        // SAFETY: recording inside rendering; the buffer holds one VkDrawIndirectCommand and
        // has INDIRECT_BUFFER usage.
        unsafe {
            self.device
                .raw()
                .cmd_draw_indirect(self.cmd, buffer.raw(), 0, 1, 16)
        };
    }

    /// Sets the dynamic line width, clamped to what the device draws (GL: `glLineWidth`).
    pub fn set_line_width(&self, width: f32) {
        let asked = width;
        let width = self.device.clamp_line_width(width);
        self.log("vkCmdSetLineWidth", || {
            if asked == width {
                format!("{width}")
            } else {
                format!("{width} (asked {asked}; clamped to what the device draws)")
            }
        });
        // SAFETY: recording; the bound pipeline has LINE_WIDTH dynamic; `width` is legal.
        unsafe { self.device.raw().cmd_set_line_width(self.cmd, width) };
    }

    /// Sets the dynamic depth bias (GL: `glPolygonOffset(slope, constant)`).
    pub fn set_depth_bias(&self, bias: DepthBias) {
        let clamp = if self.device.features().depth_bias_clamp {
            bias.clamp
        } else {
            0.0
        };
        self.log("vkCmdSetDepthBias", || {
            format!(
                "constant {}, clamp {clamp}, slope {}",
                bias.constant, bias.slope
            )
        });
        // SAFETY: recording; the bound pipeline has DEPTH_BIAS dynamic.
        unsafe {
            self.device
                .raw()
                .cmd_set_depth_bias(self.cmd, bias.constant, clamp, bias.slope)
        };
    }

    /// Copies a colour image in `TRANSFER_SRC_OPTIMAL` into `buffer` with rows of
    /// `row_length` texels (GL: `glReadPixels` with `GL_PACK_ROW_LENGTH`).
    pub fn copy_image_to_buffer(
        &self,
        image: vk::Image,
        buffer: &Buffer,
        extent: vk::Extent2D,
        row_length: u32,
    ) {
        self.log("vkCmdCopyImageToBuffer", || {
            format!(
                "{}x{} texels, rows of {row_length}",
                extent.width, extent.height
            )
        });
        let region = vk::BufferImageCopy::default()
            .buffer_row_length(row_length)
            .image_subresource(
                vk::ImageSubresourceLayers::default()
                    .aspect_mask(vk::ImageAspectFlags::COLOR)
                    .layer_count(1),
            )
            .image_extent(vk::Extent3D {
                width: extent.width,
                height: extent.height,
                depth: 1,
            });
        // SAFETY: recording; the image is in TRANSFER_SRC layout and the buffer is large enough.
        unsafe {
            self.device.raw().cmd_copy_image_to_buffer(
                self.cmd,
                image,
                vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                buffer.raw(),
                &[region],
            )
        };
    }
}
