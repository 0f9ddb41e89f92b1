//! Commands recorded outside a rendering scope: compute dispatches, buffer updates and
//! copies, the read-back copy, and the barriers between them (GL: `glDispatchCompute`,
//! `glBufferSubData`, `glCopyBufferSubData`, `glReadPixels`, `glMemoryBarrier`).

use ash::vk;

use std::sync::Arc;

use super::Recorder;
use crate::buffer::Buffer;
use crate::commands::{Fence, ImageBarrier, Semaphore};
use crate::compute::ComputePipeline;
use crate::device::Device;
use crate::error::Result;
use crate::pipeline::PipelineLayout;

impl Recorder<'_> {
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
        // SAFETY: recording (`Recorder::new`) outside rendering; both ranges lie inside buffers with
        // TRANSFER_SRC and TRANSFER_DST usage, alive until the submission completes.
        unsafe {
            self.device
                .raw()
                .cmd_copy_buffer(self.cmd, src.raw(), dst.raw(), &[region])
        };
    }
    /// Binds a compute pipeline (GL: `glUseProgram` of a compute program).
    pub fn bind_compute_pipeline(&self, pipeline: &ComputePipeline) {
        self.log("vkCmdBindPipeline", || {
            format!("COMPUTE '{}'", pipeline.name())
        });
        // SAFETY: recording (`Recorder::new`); the pipeline is alive.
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
        set: crate::descriptors::DescriptorSet,
    ) {
        self.log("vkCmdBindDescriptorSets", || format!("COMPUTE set {index}"));
        // SAFETY: recording (`Recorder::new`); the set matches set `index` of `layout`.
        unsafe {
            self.device.raw().cmd_bind_descriptor_sets(
                self.cmd,
                vk::PipelineBindPoint::COMPUTE,
                layout.raw(),
                index,
                &[set.raw()],
                &[],
            )
        };
    }
    /// Runs `groups` workgroups (GL: `glDispatchCompute`).
    pub fn dispatch(&self, groups: u32) {
        self.log("vkCmdDispatch", || format!("{} workgroups", groups.max(1)));
        // SAFETY: recording (`Recorder::new`) outside rendering with a compute pipeline bound.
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
        // SAFETY: recording (`Recorder::new`) outside rendering; the range lies inside the buffer, which has
        // TRANSFER_DST usage.
        unsafe {
            self.device
                .raw()
                .cmd_update_buffer(self.cmd, buffer.raw(), offset, data)
        };
    }
    /// A global memory barrier (GL: `glMemoryBarrier`). `why` names the hazard in words
    /// (which write, which read), for the frame's walkthrough and the debug label.
    pub fn memory_barrier(
        &self,
        src_stage: vk::PipelineStageFlags2,
        src_access: vk::AccessFlags2,
        dst_stage: vk::PipelineStageFlags2,
        dst_access: vk::AccessFlags2,
        why: &str,
    ) {
        let label = self.log_barrier(|| {
            format!(
                "{src_stage:?} {} -> {dst_stage:?} {} — {why}",
                access_text(src_access),
                access_text(dst_access)
            )
        });
        let b = [vk::MemoryBarrier2::default()
            .src_stage_mask(src_stage)
            .src_access_mask(src_access)
            .dst_stage_mask(dst_stage)
            .dst_access_mask(dst_access)];
        let dep = vk::DependencyInfo::default().memory_barriers(&b);
        // SAFETY: recording (`Recorder::new`) (the contract of `Recorder::new`); a global barrier names no object.
        unsafe { self.device.raw().cmd_pipeline_barrier2(self.cmd, &dep) };
        if label {
            self.end_label();
        }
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
        self.copy_aspect_to_buffer(
            image,
            vk::ImageAspectFlags::COLOR,
            buffer,
            extent,
            row_length,
        );
    }

    /// Copies the depth aspect of a single-sample `D32_SFLOAT` image in
    /// `TRANSFER_SRC_OPTIMAL` into `buffer`, one float per texel in tight rows, top row first
    /// (GL: `glReadPixels(GL_DEPTH_COMPONENT, GL_FLOAT)` into a pixel-pack buffer).
    pub fn copy_depth_to_buffer(&self, image: vk::Image, buffer: &Buffer, extent: vk::Extent2D) {
        self.copy_aspect_to_buffer(
            image,
            vk::ImageAspectFlags::DEPTH,
            buffer,
            extent,
            extent.width,
        );
    }

    fn copy_aspect_to_buffer(
        &self,
        image: vk::Image,
        aspect: vk::ImageAspectFlags,
        buffer: &Buffer,
        extent: vk::Extent2D,
        row_length: u32,
    ) {
        self.log("vkCmdCopyImageToBuffer", || {
            format!(
                "{aspect:?}, {}x{} texels, rows of {row_length}",
                extent.width, extent.height
            )
        });
        // SAFETY: recording (`Recorder::new`), and by the same contract `image` is a live
        // image of this device with `aspect`, here in TRANSFER_SRC_OPTIMAL; `buffer` is a
        // live buffer the caller sized for `row_length * height` texels of the aspect.
        unsafe {
            crate::commands::copy_image_to_buffer(
                self.device,
                self.cmd,
                image,
                aspect,
                buffer.raw(),
                extent,
                row_length,
            )
        };
    }

    /// Records the read-back of a rendered colour `image` (in `COLOR_ATTACHMENT_OPTIMAL`)
    /// into `buffer`, tight rows of `extent.width` texels, for the host to read after the
    /// submission's fence: the layout change to a copy source, the copy, and the barrier
    /// that makes the copy's writes visible to the host ([`crate::commands::COPY_TO_HOST`];
    /// a fence wait alone does not). GL: `glReadPixels`. `what` names the reader, for the
    /// barriers' hazards. The image is left in `TRANSFER_SRC_OPTIMAL`.
    pub fn read_back_rendered(
        &self,
        image: vk::Image,
        buffer: &Buffer,
        extent: vk::Extent2D,
        what: &str,
    ) {
        self.image_barrier(
            image,
            vk::ImageAspectFlags::COLOR,
            ImageBarrier::RENDERED_TO_TRANSFER_SRC,
            &format!("the frame's colour writes finish, and the image becomes a copy source, before {what} copies it"),
        );
        self.copy_image_to_buffer(image, buffer, extent, extent.width);
        let (src_stage, src_access, dst_stage, dst_access) = crate::commands::COPY_TO_HOST;
        self.memory_barrier(
            src_stage,
            src_access,
            dst_stage,
            dst_access,
            &format!("the copy's writes made visible to the host, which reads them for {what} after the fence"),
        );
    }

    /// Records `barrier` for all mips and layers of `image` (a raw handle: a swapchain
    /// image, under [`Recorder::new`]'s contract; GL did layout changes itself).
    /// `why` names the hazard in words, as for [`Recorder::memory_barrier`].
    pub fn image_barrier(
        &self,
        image: vk::Image,
        aspect: vk::ImageAspectFlags,
        barrier: ImageBarrier,
        why: &str,
    ) {
        let label = self.log_barrier(|| {
            format!(
                "{:?} -> {:?}, {:?} {} -> {:?} {} — {why}",
                barrier.old_layout,
                barrier.new_layout,
                barrier.src_stage,
                access_text(barrier.src_access),
                barrier.dst_stage,
                access_text(barrier.dst_access)
            )
        });
        // SAFETY: `self.cmd` is recording and ours ([`Recorder::new`]); `image` is a live
        // image of this device in `barrier.old_layout` by the same contract.
        unsafe { crate::commands::image_barrier(self.device, self.cmd, image, aspect, barrier) };
        if label {
            self.end_label();
        }
    }

    /// Ends the command buffer, submits it alone and waits for it (GL: `glFinish`).
    /// `device` must be the recorder's own (checked).
    pub fn submit_and_wait(&self, device: &Arc<Device>) -> Result<()> {
        self.same_device(device)?;
        // SAFETY: `self.cmd` was allocated from a pool of this device, is recording and is
        // ours alone ([`Recorder::new`]); what it recorded is alive until the wait returns.
        unsafe { crate::commands::submit_and_wait(device, self.cmd) }
    }

    /// Ends the command buffer and submits it for a frame: waits on `wait` at `wait_stage`,
    /// signals `signal`, and `fence` at completion.
    pub fn submit_frame(
        &self,
        wait: &Semaphore,
        wait_stage: vk::PipelineStageFlags2,
        signal: &Semaphore,
        fence: &Fence,
    ) -> Result<()> {
        // SAFETY: `self.cmd` is recording and ours ([`Recorder::new`]), and what it recorded
        // stays alive until `fence` signals by the same contract.
        unsafe {
            crate::swapchain::submit_frame(self.device, self.cmd, wait, wait_stage, signal, fence)
        }
    }

    /// Ends the command buffer and submits it with only `fence` to signal (a frame copied
    /// out by the CPU instead of presented: see the viewer's software output).
    pub fn submit_with_fence(&self, fence: &Fence) -> Result<()> {
        // SAFETY: `self.cmd` is recording and ours ([`Recorder::new`]), and what it recorded
        // stays alive until `fence` signals by the same contract.
        unsafe { crate::commands::submit_with_fence(self.device, self.cmd, fence) }
    }

    fn same_device(&self, device: &Device) -> Result<()> {
        if device.raw().handle() == self.device.raw().handle() {
            Ok(())
        } else {
            Err(crate::VkError::Unsupported(
                "submit_and_wait: the command buffer belongs to another device".into(),
            ))
        }
    }
}

/// An access mask as the trace prints it (`NONE` for no access).
fn access_text(a: vk::AccessFlags2) -> String {
    if a.is_empty() {
        "NONE".to_owned()
    } else {
        format!("{a:?}")
    }
}
