//! A thin safe wrapper over the `vkCmd*` calls the passes record.
//!
//! What the `SAFETY:` lines rely on, and what holds it:
//! - **The command buffer is ours and recording.** Only [`crate::frame_slot::FrameSlot`]
//!   makes a recorder (through the crate-private `unsafe fn Recorder::new`): it owns the
//!   pool, the command buffer and the fence, waits for the buffer's last submission, begins
//!   it, and submits it when the closure that records returns.
//! - **Every object recorded outlives the recording.** A `Recorder<'a>` takes objects as
//!   `&'a` borrows (`&'a Buffer`, `&'a Pipeline`, `&'a DescriptorSet`, images as
//!   [`crate::image::ImageRef`]`<'a>`, views as [`crate::target::TargetViews`]`<'a>`), and
//!   `'a` is invariant and outlives the slot's `record` call, so nothing made inside the
//!   closure can be recorded (the `std::thread::scope` argument).
//! - **…and the submission.** Every vk-core object's `Drop` first waits for the
//!   submissions not yet known complete ([`Device::wait_for_submissions`]), so none is
//!   destroyed while a frame in flight can use it.
//! - **Order and state.** The recorder keeps the bound pipeline and whether a rendering
//!   scope is open, and debug-asserts what the specification requires of each command: a
//!   draw inside rendering with a graphics pipeline bound whose every dynamic state was
//!   set; a dispatch outside it with a compute pipeline bound; buffers with the usage they
//!   are bound or copied with; sets whose layout is the pipeline layout's; pushes inside
//!   its range. Image layouts and hazards are left to the validation layer, which is on in
//!   every test.
//!
//! Each method names the GL 3 call it stands for.
//!
//! A recorder made with [`Recorder::traced`] also keeps a list of the commands and their
//! arguments as recorded ([`Traced`]), with the passes marked ([`Recorder::section`]):
//! `toonvk explain` prints the dynamic state a frame really sets from it.

use std::cell::{Cell, RefCell};
use std::marker::PhantomData;

mod checks;
mod labels;
mod outside;
mod rendering;

use ash::vk;

use crate::buffer::Buffer;
use crate::compute::ComputePipeline;
use crate::descriptors::DescriptorSet;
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

/// Records commands into one command buffer; everything it records is borrowed for `'a`
/// (see the module's text). Made by [`crate::frame_slot::FrameSlot::record`].
pub struct Recorder<'a> {
    device: &'a Device,
    cmd: vk::CommandBuffer,
    /// The graphics pipeline bound last (its description holds its dynamic state).
    graphics: Cell<Option<&'a Pipeline>>,
    /// Whether a compute pipeline is bound.
    compute: Cell<bool>,
    /// Whether a rendering scope is open.
    rendering: Cell<bool>,
    /// How many vertex buffers are bound (bindings 0, 1, …).
    vertex_buffers: Cell<usize>,
    /// The dynamic states set so far (a draw needs each of its pipeline's).
    dynamic_set: RefCell<Vec<vk::DynamicState>>,
    /// `'a` is invariant: a callee cannot shorten it to record something that dies sooner.
    _invariant: PhantomData<fn(&'a ()) -> &'a ()>,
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
    /// lives; it is submitted only after the recorder is dropped, and `'a` outlives that
    /// submission's recording (what [`crate::frame_slot::FrameSlot::record`] does).
    pub(crate) unsafe fn new(device: &'a Device, cmd: vk::CommandBuffer) -> Self {
        Self {
            device,
            cmd,
            graphics: Cell::new(None),
            compute: Cell::new(false),
            rendering: Cell::new(false),
            vertex_buffers: Cell::new(0),
            dynamic_set: RefCell::new(Vec::new()),
            _invariant: PhantomData,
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
    pub(crate) fn begin(&self) -> crate::Result<()> {
        let info = vk::CommandBufferBeginInfo::default()
            .flags(vk::CommandBufferUsageFlags::ONE_TIME_SUBMIT);
        // SAFETY: the buffer is not pending (its owner waited for the previous submission)
        // and not recording (`FrameSlot` resets one whose recording was left unfinished).
        unsafe { self.device.raw().begin_command_buffer(self.cmd, &info) }.map_err(|result| {
            crate::VkError::Call {
                call: "vkBeginCommandBuffer",
                result,
            }
        })
    }

    /// The command buffer.
    pub(crate) fn cmd(&self) -> vk::CommandBuffer {
        self.cmd
    }

    /// The device.
    pub fn device(&self) -> &Device {
        self.device
    }

    /// Binds a graphics pipeline (GL: `glUseProgram` plus all the fixed-function state).
    pub fn bind_pipeline(&self, pipeline: &'a Pipeline) {
        self.log("vkCmdBindPipeline", || {
            format!("GRAPHICS '{}'", pipeline.desc().name)
        });
        self.graphics.set(Some(pipeline));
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
        layout: &'a PipelineLayout,
        index: u32,
        set: &'a DescriptorSet,
    ) {
        self.log("vkCmdBindDescriptorSets", || {
            format!("GRAPHICS set {index}")
        });
        Self::check_set(layout, index, set);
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
        layout: &'a PipelineLayout,
        stages: vk::ShaderStageFlags,
        bytes: &[u8],
    ) {
        self.log("vkCmdPushConstants", || {
            format!("{} bytes to {stages:?}", bytes.len())
        });
        debug_assert!(
            bytes.len() as u32 <= layout.push_constant_bytes(),
            "{} bytes pushed into a layout of {}",
            bytes.len(),
            layout.push_constant_bytes()
        );
        // SAFETY: recording (`Recorder::new`); the range lies within the layout's push-constant range.
        unsafe {
            self.device
                .raw()
                .cmd_push_constants(self.cmd, layout.raw(), stages, 0, bytes)
        };
    }

    /// Binds vertex buffers to bindings 0, 1, ... (at most 4; GL: `glBindVertexArray`).
    pub fn bind_vertex_buffers(&self, buffers: &[&'a Buffer]) {
        self.log("vkCmdBindVertexBuffers", || {
            format!("{} bindings from 0", buffers.len())
        });
        debug_assert!(buffers.len() <= 4, "at most 4 vertex buffers");
        self.vertex_buffers.set(buffers.len());
        for b in buffers {
            Self::check_usage(b, vk::BufferUsageFlags::VERTEX_BUFFER, "a vertex buffer");
        }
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
    pub fn bind_index_buffer(&self, buffer: &'a Buffer) {
        self.log("vkCmdBindIndexBuffer", || "UINT32".into());
        Self::check_usage(
            buffer,
            vk::BufferUsageFlags::INDEX_BUFFER,
            "an index buffer",
        );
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
        self.check_draw("vkCmdDrawIndexed");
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
        self.check_draw("vkCmdDraw");
        // SAFETY: recording (`Recorder::new`) inside rendering with a pipeline bound.
        unsafe { self.device.raw().cmd_draw(self.cmd, vertex_count, 1, 0, 0) };
    }

    /// Draws indexed triangles with parameters from `buffer`, which holds one
    /// `VkDrawIndexedIndirectCommand` (GL: `glDrawElementsIndirect`).
    pub fn draw_indexed_indirect(&self, buffer: &'a Buffer) {
        self.log("vkCmdDrawIndexedIndirect", || {
            "count written by the GPU".into()
        });
        self.check_draw("vkCmdDrawIndexedIndirect");
        Self::check_indirect(buffer, 20);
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
        self.set_dynamic(vk::DynamicState::CULL_MODE);
        // SAFETY: recording (`Recorder::new`); dynamic state may be set whatever is bound
        // (a draw checks its pipeline's dynamic states were set).
        unsafe { self.device.raw().cmd_set_cull_mode(self.cmd, mode) };
    }

    /// Draws with parameters from `buffer` (GL: `glDrawArraysIndirect`).
    pub fn draw_indirect(&self, buffer: &'a Buffer) {
        self.log("vkCmdDrawIndirect", || "count written by the GPU".into());
        self.check_draw("vkCmdDrawIndirect");
        Self::check_indirect(buffer, 16);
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
        self.set_dynamic(vk::DynamicState::LINE_WIDTH);
        // SAFETY: recording (`Recorder::new`); `width` is clamped to the device's range (and
        // to 1 without wideLines).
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
        self.set_dynamic(vk::DynamicState::DEPTH_BIAS);
        // SAFETY: recording (`Recorder::new`); the clamp is 0 without depthBiasClamp.
        unsafe {
            self.device
                .raw()
                .cmd_set_depth_bias(self.cmd, bias.constant, clamp, bias.slope)
        };
    }
}
