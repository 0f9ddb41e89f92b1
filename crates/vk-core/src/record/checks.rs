//! What the recorder checks of each command (debug builds; the tests run them): the
//! specification's requirements that types cannot hold — a draw inside rendering with a
//! pipeline whose dynamic state was all set, buffers with the usage they are used with,
//! sets compatible with the layout they are bound with.

use ash::vk;

use super::Recorder;
use crate::buffer::Buffer;
use crate::descriptors::DescriptorSet;
use crate::pipeline::PipelineLayout;

impl Recorder<'_> {
    /// Notes that dynamic state `state` was set.
    pub(super) fn set_dynamic(&self, state: vk::DynamicState) {
        if !cfg!(debug_assertions) {
            return; // only the debug checks read it
        }
        let mut set = self.dynamic_set.borrow_mut();
        if !set.contains(&state) {
            set.push(state);
        }
    }

    /// What a draw needs: an open rendering scope and a graphics pipeline whose every
    /// dynamic state (viewport and scissor included) was set and whose every vertex
    /// binding has a buffer.
    pub(super) fn check_draw(&self, call: &str) {
        debug_assert!(self.rendering.get(), "{call} outside a rendering scope");
        let Some(p) = self.graphics.get() else {
            panic!("{call} with no graphics pipeline bound");
        };
        debug_assert!(
            self.vertex_buffers.get() >= p.desc().vertex_input.strides.len(),
            "{call} with pipeline '{}' reading {} vertex bindings, {} bound",
            p.desc().name,
            p.desc().vertex_input.strides.len(),
            self.vertex_buffers.get()
        );
        if cfg!(debug_assertions) {
            let set = self.dynamic_set.borrow();
            for state in p
                .desc()
                .dynamic
                .iter()
                .chain(&[vk::DynamicState::VIEWPORT, vk::DynamicState::SCISSOR])
            {
                assert!(
                    set.contains(state),
                    "{call} with pipeline '{}' whose dynamic {state:?} was never set",
                    p.desc().name
                );
            }
        }
    }

    /// What binding `buffer` for `usage` needs.
    pub(super) fn check_usage(buffer: &Buffer, usage: vk::BufferUsageFlags, what: &str) {
        debug_assert!(
            buffer.usage().contains(usage),
            "a buffer of usage {:?} bound as {what} (needs {usage:?})",
            buffer.usage()
        );
    }

    /// What an indirect draw from `buffer` needs: INDIRECT_BUFFER usage and room for its
    /// `bytes`-byte command at offset 0.
    pub(super) fn check_indirect(buffer: &Buffer, bytes: u64) {
        Self::check_usage(
            buffer,
            vk::BufferUsageFlags::INDIRECT_BUFFER,
            "an indirect draw",
        );
        debug_assert!(
            buffer.size() >= bytes,
            "an indirect buffer without room for the command"
        );
    }

    /// What binding `set` as set `index` of `layout` needs.
    pub(super) fn check_set(layout: &PipelineLayout, index: u32, set: &DescriptorSet) {
        debug_assert_eq!(
            layout.set_layout(index).map(|l| l.bindings()),
            Some(set.bindings()),
            "descriptor set {index} was allocated with a layout not compatible with the pipeline layout's"
        );
    }
}
