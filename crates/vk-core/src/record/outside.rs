//! Commands recorded outside a rendering scope: compute dispatches, buffer updates and
//! copies, the read-back copy, and the barriers between them (GL: `glDispatchCompute`,
//! `glBufferSubData`, `glCopyBufferSubData`, `glReadPixels`, `glMemoryBarrier`).

use ash::vk;

use super::{ComputePipeline, DescriptorSet, PipelineLayout, Recorder};
use crate::buffer::Buffer;
use crate::commands::ImageBarrier;
use crate::image::ImageRef;

impl<'a> Recorder<'a> {
    /// Copies `size` bytes from `src` at `src_offset` to `dst` at `dst_offset`, outside
    /// rendering (GL: `glCopyBufferSubData`).
    pub fn copy_buffer(
        &self,
        src: &'a Buffer,
        src_offset: u64,
        dst: &'a Buffer,
        dst_offset: u64,
        size: u64,
    ) {
        self.log("vkCmdCopyBuffer", || format!("{size} bytes"));
        debug_assert!(!self.rendering.get(), "vkCmdCopyBuffer inside rendering");
        Self::check_usage(src, vk::BufferUsageFlags::TRANSFER_SRC, "a copy source");
        Self::check_usage(
            dst,
            vk::BufferUsageFlags::TRANSFER_DST,
            "a copy destination",
        );
        debug_assert!(
            src_offset + size <= src.size() && dst_offset + size <= dst.size(),
            "a copy of {size} bytes past a buffer's end"
        );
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
    pub fn bind_compute_pipeline(&self, pipeline: &'a ComputePipeline) {
        self.log("vkCmdBindPipeline", || {
            format!("COMPUTE '{}'", pipeline.name())
        });
        self.compute.set(true);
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
        layout: &'a PipelineLayout,
        index: u32,
        set: &'a DescriptorSet,
    ) {
        self.log("vkCmdBindDescriptorSets", || format!("COMPUTE set {index}"));
        Self::check_set(layout, index, set);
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
        debug_assert!(!self.rendering.get(), "vkCmdDispatch inside rendering");
        debug_assert!(
            self.compute.get(),
            "vkCmdDispatch with no compute pipeline bound"
        );
        // SAFETY: recording (`Recorder::new`) outside rendering with a compute pipeline bound.
        unsafe {
            self.device
                .raw()
                .cmd_dispatch(self.cmd, groups.max(1), 1, 1)
        };
    }
    /// Writes `data` (at most 64 KiB, a multiple of 4 bytes) into `buffer` at `offset`
    /// (GL: `glBufferSubData`).
    pub fn update_buffer(&self, buffer: &'a Buffer, offset: u64, data: &[u8]) {
        self.log("vkCmdUpdateBuffer", || {
            format!("{} bytes at {offset}", data.len())
        });
        debug_assert!(!self.rendering.get(), "vkCmdUpdateBuffer inside rendering");
        Self::check_usage(
            buffer,
            vk::BufferUsageFlags::TRANSFER_DST,
            "an update's destination",
        );
        debug_assert!(
            data.len() <= 65536
                && data.len().is_multiple_of(4)
                && offset + data.len() as u64 <= buffer.size(),
            "vkCmdUpdateBuffer of {} bytes at {offset}",
            data.len()
        );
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
        image: ImageRef<'a>,
        buffer: &'a Buffer,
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
    pub fn copy_depth_to_buffer(
        &self,
        image: ImageRef<'a>,
        buffer: &'a Buffer,
        extent: vk::Extent2D,
    ) {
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
        image: ImageRef<'a>,
        aspect: vk::ImageAspectFlags,
        buffer: &'a Buffer,
        extent: vk::Extent2D,
        row_length: u32,
    ) {
        self.log("vkCmdCopyImageToBuffer", || {
            format!(
                "{aspect:?}, {}x{} texels, rows of {row_length}",
                extent.width, extent.height
            )
        });
        debug_assert!(
            !self.rendering.get(),
            "vkCmdCopyImageToBuffer inside rendering"
        );
        Self::check_usage(
            buffer,
            vk::BufferUsageFlags::TRANSFER_DST,
            "a copy destination",
        );
        debug_assert!(
            u64::from(row_length) * u64::from(extent.height) * 4 <= buffer.size(),
            "a read-back buffer too small for {}x{} texels",
            row_length,
            extent.height
        );
        // SAFETY: recording (`Recorder::new`), and by the same contract `image` is a live
        // image of this device with `aspect`, here in TRANSFER_SRC_OPTIMAL; `buffer` is a
        // live buffer the caller sized for `row_length * height` texels of the aspect.
        unsafe {
            crate::commands::copy_image_to_buffer(
                self.device,
                self.cmd,
                image.raw(),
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
        image: ImageRef<'a>,
        buffer: &'a Buffer,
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

    /// Records `barrier` for all mips and layers of `image` (GL did layout changes itself).
    /// `why` names the hazard in words, as for [`Recorder::memory_barrier`].
    pub fn image_barrier(
        &self,
        image: ImageRef<'a>,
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
        // SAFETY: `self.cmd` is recording and ours ([`Recorder::new`]); `image` is borrowed
        // from its live owner for `'a`; its layout is the caller's (validation checks it).
        unsafe {
            crate::commands::image_barrier(self.device, self.cmd, image.raw(), aspect, barrier)
        };
        if label {
            self.end_label();
        }
    }

    /// What ends a recording: no rendering scope or label left open (checked), the
    /// last section's label closed.
    pub(crate) fn finish(&self) {
        assert!(!self.rendering.get(), "a rendering scope is still open");
        self.end_sections();
        assert_eq!(self.depth.get(), 0, "a debug label is still open");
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
