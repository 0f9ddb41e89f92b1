//! Recording the extraction: reset the list, count each face's segments, scan the counts
//! into offsets, write the segments, and hand the list to the draw (and its count to the
//! host).

use vk_core::record::Recorder;
use vk_core::vk;

use super::{ExtractVariant, LineHeader, LinePass, LinePlan, Phase};

impl LinePass {
    /// Records the extraction (outside rendering) if `plan` asks for it: reset the draw
    /// command, run the compute shader over the faces, copy the count for the host, and
    /// make the writes visible to the draw.
    pub fn extract<'a>(
        &'a self,
        rec: &Recorder<'a>,
        plan: &LinePlan,
        slot: usize,
        frame_set: &'a vk_core::descriptors::DescriptorSet,
        layouts: &'a crate::passes::Layouts,
    ) {
        if !plan.extract {
            return;
        }
        let b = self.buffers.as_ref().expect("prepared");
        let header = LineHeader {
            instance_count: 1,
            face_count: b.faces,
            max_segments: b.list.capacity,
            ..Default::default()
        };
        b.list.record_reset(rec, bytemuck::bytes_of(&header));
        rec.bind_compute_descriptor_set(&layouts.lines, 0, frame_set);
        rec.bind_compute_descriptor_set(&layouts.lines, 1, &b.set);
        if plan.variant.needs_view_pass() {
            // Facing per face, n·v, kr and num per vertex, once each (line_view.comp).
            rec.bind_compute_pipeline(&self.view[&plan.variant.view_pass()]);
            rec.dispatch(b.faces.max(b.vertices).div_ceil(64));
            rec.memory_barrier(
                vk::PipelineStageFlags2::COMPUTE_SHADER,
                vk::AccessFlags2::SHADER_STORAGE_WRITE,
                vk::PipelineStageFlags2::COMPUTE_SHADER,
                vk::AccessFlags2::SHADER_STORAGE_READ,
                "the view pass's per-face and per-vertex values (written) before the extraction reads them",
            );
        }
        if plan.variant.phase != Phase::Append {
            self.record_count_and_scan(rec, plan, b.faces);
        }
        rec.bind_compute_pipeline(&self.compute[&plan.variant]);
        rec.dispatch(b.faces.div_ceil(64));
        b.list.record_done(
            rec,
            slot,
            vk::PipelineStageFlags2::VERTEX_SHADER,
            vk::AccessFlags2::SHADER_STORAGE_READ,
        );
    }

    /// The first two phases of the ordered extraction: each face's segments counted, the
    /// counts scanned into offsets (sets 0 and 1 are bound by the caller).
    fn record_count_and_scan<'a>(&'a self, rec: &Recorder<'a>, plan: &LinePlan, faces: u32) {
        // Count, scan, write: the segments land in face order whatever the threads do
        // (one atomic append would order them by timing, and overlapping faded quads would
        // blend in a different order from run to run).
        let between = |rec: &Recorder<'_>| {
            rec.memory_barrier(
                vk::PipelineStageFlags2::COMPUTE_SHADER,
                vk::AccessFlags2::SHADER_STORAGE_WRITE,
                vk::PipelineStageFlags2::COMPUTE_SHADER,
                vk::AccessFlags2::SHADER_STORAGE_READ | vk::AccessFlags2::SHADER_STORAGE_WRITE,
                "each phase's counts or offsets (written) before the next phase reads and writes them",
            )
        };
        let count = ExtractVariant {
            phase: Phase::Count,
            ..plan.variant
        };
        rec.bind_compute_pipeline(&self.compute[&count]);
        rec.dispatch(faces.div_ceil(64));
        between(rec);
        rec.bind_compute_pipeline(self.scan.as_ref().expect("prepared"));
        rec.dispatch(1);
        between(rec);
    }
}
