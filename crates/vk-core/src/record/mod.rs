//! A thin safe wrapper over the `vkCmd*` calls the passes record.
//!
//! What the `SAFETY:` lines rely on: [`Recorder::new`] is an `unsafe fn` whose caller
//! promises the command buffer is ours, recording after [`Recorder::begin`], and that every
//! object recorded stays alive until the submission completes (headless renders wait on a
//! fence; the viewer fences each frame in flight). The objects themselves come as wrapper
//! types (`&Buffer`, `&Pipeline`, `DescriptorSet`), so a handle cannot be made up. What is
//! left to the passes, and checked by the validation layer in every test, is order: a draw
//! inside a rendering scope with a pipeline bound, dynamic state set before the draw that
//! needs it. Each method names the GL 3 call it stands for.
//!
//! A recorder made with [`Recorder::traced`] also keeps a list of the commands and their
//! arguments as recorded ([`Traced`]), with the passes marked ([`Recorder::section`]):
//! `toonvk explain` prints the dynamic state a frame really sets from it.

use std::cell::{Cell, RefCell};

mod outside;
mod rendering;

use ash::vk;

use crate::buffer::Buffer;
use crate::device::Device;
use crate::pipeline::{DepthBias, Pipeline, PipelineLayout};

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
    /// The depth of [`Recorder::begin_label`] labels under which a [`Recorder::section`]'s
    /// debug label is open, if one is (sections sit beside each other, not inside labels
    /// opened after them).
    section_open: Cell<Option<u32>>,
    /// Labels opened by [`Recorder::begin_label`] and not closed yet.
    depth: Cell<u32>,
}

impl<'a> Recorder<'a> {
    /// Wraps `cmd`.
    ///
    /// # Safety
    ///
    /// `cmd` was allocated from a pool of `device`, is not pending execution when
    /// [`Recorder::begin`] is called, and is used by no other thread while this recorder
    /// lives; every object recorded into it stays alive until its submission completes,
    /// and every raw handle given to its methods ([`Recorder::image_barrier`],
    /// [`Recorder::copy_image_to_buffer`], the views of a `TargetViews`) is a live object
    /// of `device` in the layout the method says.
    pub unsafe fn new(device: &'a Device, cmd: vk::CommandBuffer) -> Self {
        Self {
            device,
            cmd,
            trace: None,
            section_open: Cell::new(None),
            depth: Cell::new(0),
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

    /// Marks the start of a pass: in the trace, and, with VK_EXT_debug_utils, as a debug
    /// label that ends where the next section starts or at [`Recorder::end_sections`]
    /// (RenderDoc and gfxreconstruct show the frame as these passes; GL: KHR_debug's
    /// `glPushDebugGroup`/`glPopDebugGroup`).
    pub fn section(&self, name: &str) {
        self.log("section", || name.to_owned());
        self.end_sections();
        if let Some(d) = self.device.debug_utils() {
            self.raw_begin_label(d, name);
            self.section_open.set(Some(self.depth.get()));
        }
    }

    /// Ends the last section's label (call before the command buffer ends).
    pub fn end_sections(&self) {
        if let Some(depth) = self.section_open.take() {
            assert_eq!(
                depth,
                self.depth.get(),
                "a label opened inside a section is still open where the section ends"
            );
            if let Some(d) = self.device.debug_utils() {
                // SAFETY: recording; closes the section label `section` opened.
                unsafe { d.cmd_end_debug_utils_label(self.cmd) };
            }
        }
    }

    fn raw_begin_label(&self, d: &ash::ext::debug_utils::Device, name: &str) {
        let name = std::ffi::CString::new(name.replace('\0', "")).unwrap_or_default();
        let label = vk::DebugUtilsLabelEXT::default().label_name(&name);
        // SAFETY: recording (`Recorder::new`); the label struct and its name outlive the call.
        unsafe { d.cmd_begin_debug_utils_label(self.cmd, &label) };
    }

    /// Opens a debug label called `name` (`vkCmdBeginDebugUtilsLabelEXT`); returns whether
    /// one was opened (the extension is on). Each must be closed by [`Recorder::end_label`]
    /// in the same command buffer.
    pub fn begin_label(&self, name: &str) -> bool {
        let Some(d) = self.device.debug_utils() else {
            return false;
        };
        self.raw_begin_label(d, name);
        self.depth.set(self.depth.get() + 1);
        true
    }

    /// Closes the innermost label [`Recorder::begin_label`] opened (no-op without the
    /// extension, or with none open).
    pub fn end_label(&self) {
        let Some(d) = self.device.debug_utils() else {
            return;
        };
        if self.depth.get() == 0 {
            return;
        }
        self.depth.set(self.depth.get() - 1);
        // SAFETY: recording; a `begin_label` of this command buffer is open (depth > 0).
        unsafe { d.cmd_end_debug_utils_label(self.cmd) };
    }

    /// Records `f` inside a debug label called `name`.
    pub fn labelled<T>(&self, name: &str, f: impl FnOnce() -> T) -> T {
        let open = self.begin_label(name);
        let r = f();
        if open {
            self.end_label();
        }
        r
    }

    /// Logs `call` like [`Recorder::log`] and opens a debug label `barrier: ARGS` around
    /// it when labels are on; returns whether a label was opened (close it after the call).
    fn log_barrier(&self, args: impl FnOnce() -> String) -> bool {
        if self.trace.is_none() && self.device.debug_utils().is_none() {
            return false;
        }
        let text = args();
        let open = self.begin_label(&format!("barrier: {text}"));
        self.log("vkCmdPipelineBarrier2", || text);
        open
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

    /// Binds a graphics pipeline (GL: `glUseProgram` plus all the fixed-function state).
    pub fn bind_pipeline(&self, pipeline: &Pipeline) {
        self.log("vkCmdBindPipeline", || {
            format!("GRAPHICS '{}'", pipeline.desc().name)
        });
        // SAFETY: recording (`Recorder::new`); the pipeline is alive.
        unsafe {
            self.device.raw().cmd_bind_pipeline(
                self.cmd,
                vk::PipelineBindPoint::GRAPHICS,
                pipeline.raw(),
            )
        };
    }

    /// Binds descriptor set number `index` (GL: `glBindBufferBase` / `glBindTexture`).
    pub fn bind_descriptor_set(
        &self,
        layout: &PipelineLayout,
        index: u32,
        set: crate::descriptors::DescriptorSet,
    ) {
        self.log("vkCmdBindDescriptorSets", || {
            format!("GRAPHICS set {index}")
        });
        // SAFETY: recording (`Recorder::new`); the set matches set `index` of `layout` and is fully written.
        unsafe {
            self.device.raw().cmd_bind_descriptor_sets(
                self.cmd,
                vk::PipelineBindPoint::GRAPHICS,
                layout.raw(),
                index,
                &[set.raw()],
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
        // SAFETY: recording (`Recorder::new`); the range lies within the layout's push-constant range.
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
        // SAFETY: recording (`Recorder::new`); the buffers are alive and have VERTEX_BUFFER usage.
        unsafe {
            self.device
                .raw()
                .cmd_bind_vertex_buffers(self.cmd, 0, &raw[..n], &offsets[..n])
        };
    }

    /// Binds a 32-bit index buffer (GL: `GL_ELEMENT_ARRAY_BUFFER`).
    pub fn bind_index_buffer(&self, buffer: &Buffer) {
        self.log("vkCmdBindIndexBuffer", || "UINT32".into());
        // SAFETY: recording (`Recorder::new`); the buffer is alive and has INDEX_BUFFER usage.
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
        // SAFETY: recording (`Recorder::new`) inside rendering with a pipeline and buffers bound.
        unsafe {
            self.device
                .raw()
                .cmd_draw_indexed(self.cmd, index_count, 1, first_index, 0, 0)
        };
    }

    /// Draws non-indexed vertices (GL: `glDrawArrays`).
    pub fn draw(&self, vertex_count: u32) {
        self.log("vkCmdDraw", || format!("{vertex_count} vertices"));
        // SAFETY: recording (`Recorder::new`) inside rendering with a pipeline bound.
        unsafe { self.device.raw().cmd_draw(self.cmd, vertex_count, 1, 0, 0) };
    }

    /// Draws indexed triangles with parameters from `buffer`, which holds one
    /// `VkDrawIndexedIndirectCommand` (GL: `glDrawElementsIndirect`).
    pub fn draw_indexed_indirect(&self, buffer: &Buffer) {
        self.log("vkCmdDrawIndexedIndirect", || {
            "count written by the GPU".into()
        });
        // SAFETY: recording (`Recorder::new`) inside rendering with a pipeline and an index buffer bound;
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
        // SAFETY: recording (`Recorder::new`); the bound pipeline has CULL_MODE dynamic.
        unsafe { self.device.raw().cmd_set_cull_mode(self.cmd, mode) };
    }

    /// Draws with parameters from `buffer` (GL: `glDrawArraysIndirect`).
    pub fn draw_indirect(&self, buffer: &Buffer) {
        self.log("vkCmdDrawIndirect", || "count written by the GPU".into());
        // SAFETY: recording (`Recorder::new`) inside rendering; the buffer holds one VkDrawIndirectCommand and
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
        // SAFETY: recording (`Recorder::new`); the bound pipeline has LINE_WIDTH dynamic; `width` is legal.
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
        // SAFETY: recording (`Recorder::new`); the bound pipeline has DEPTH_BIAS dynamic.
        unsafe {
            self.device
                .raw()
                .cmd_set_depth_bias(self.cmd, bias.constant, clamp, bias.slope)
        };
    }
}
