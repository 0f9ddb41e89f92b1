//! Recording the extraction: reset the list, count each face's segments, scan the counts
//! into offsets, write the segments, and hand the list to the draw (and its count to the
//! host).

use vk_core::compute::ComputePipeline;
use vk_core::record::Recorder;
use vk_core::vk;

use super::draw::SegmentPaints;
use super::{LineBuffers, LineHeader, LinePlan};

/// What a frame's lines record, made by [`super::LinePass::prepare`]: the plan and every
/// pipeline and buffer its recording uses, found once (recording looks nothing up).
pub struct PreparedLines<'r> {
    /// The frame's plan.
    pub plan: LinePlan,
    pub(super) buffers: &'r LineBuffers,
    /// The view pass (facing per face, n·v, kr and num per vertex), when the variant needs it.
    pub(super) view: Option<&'r ComputePipeline>,
    /// The ordered extraction's count and scan phases (None: one atomic append).
    pub(super) count_and_scan: Option<(&'r ComputePipeline, &'r ComputePipeline)>,
    /// The phase that writes the segments.
    pub(super) extract: &'r ComputePipeline,
    /// The drawing pipelines the plan draws with.
    pub(super) paints: SegmentPaints<'r>,
}

impl PreparedLines<'_> {
    /// Records the extraction (outside rendering) if the plan asks for it: reset the draw
    /// command, run the compute shader over the faces, copy the count for the host, and
    /// make the writes visible to the draw.
    pub fn extract<'a>(
        &'a self,
        rec: &Recorder<'a>,
        slot: usize,
        frame_set: &'a vk_core::descriptors::DescriptorSet,
        layouts: &'a crate::passes::Layouts,
    ) {
        if !self.plan.extract {
            return;
        }
        let b = self.buffers;
        let header = LineHeader {
            instance_count: 1,
            face_count: b.faces,
            max_segments: b.list.capacity,
            ..Default::default()
        };
        b.list.record_reset(rec, bytemuck::bytes_of(&header));
        rec.bind_compute_descriptor_set(&layouts.lines, 0, frame_set);
        rec.bind_compute_descriptor_set(&layouts.lines, 1, &b.set);
        if let Some(view) = self.view {
            // Facing per face, n·v, kr and num per vertex, once each (line_view.comp).
            rec.bind_compute_pipeline(view);
            rec.dispatch(b.faces.max(b.vertices).div_ceil(64));
            rec.memory_barrier(
                vk::PipelineStageFlags2::COMPUTE_SHADER,
                vk::AccessFlags2::SHADER_STORAGE_WRITE,
                vk::PipelineStageFlags2::COMPUTE_SHADER,
                vk::AccessFlags2::SHADER_STORAGE_READ,
                "the view pass's per-face and per-vertex values (written) before the extraction reads them",
            );
        }
        if let Some((count, scan)) = self.count_and_scan {
            record_count_and_scan(rec, count, scan, b.faces);
        }
        rec.bind_compute_pipeline(self.extract);
        rec.dispatch(b.faces.div_ceil(64));
        b.list.record_done(
            rec,
            slot,
            vk::PipelineStageFlags2::VERTEX_SHADER,
            vk::AccessFlags2::SHADER_STORAGE_READ,
        );
    }
}

/// The first two phases of the ordered extraction: each face's segments counted, the
/// counts scanned into offsets (sets 0 and 1 are bound by the caller).
fn record_count_and_scan<'a>(
    rec: &Recorder<'a>,
    count: &'a ComputePipeline,
    scan: &'a ComputePipeline,
    faces: u32,
) {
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
    rec.bind_compute_pipeline(count);
    rec.dispatch(faces.div_ceil(64));
    between(rec);
    rec.bind_compute_pipeline(scan);
    rec.dispatch(1);
    between(rec);
}
