//! RenderDoc's in-app API. RenderDoc captures a frame from one present to the next, and a
//! headless render never presents: under `renderdoccmd capture`, each picture's frame is
//! bracketed with `StartFrameCapture` / `EndFrameCapture` so that the capture holds it (GL
//! programs do the same; RenderDoc's API is the same for both). The library is looked up
//! only among those already loaded (renderdoccmd injects it), so outside RenderDoc nothing
//! happens and nothing is loaded.

use renderdoc::{RenderDoc, V110};

/// RenderDoc's API when the process runs under it.
pub struct FrameCapture(Option<RenderDoc<V110>>);

impl FrameCapture {
    /// Finds RenderDoc if it is loaded in this process.
    pub fn detect() -> Self {
        match RenderDoc::<V110>::new() {
            Ok(rd) => {
                log::info!("running under RenderDoc: each frame is bracketed for capture");
                Self(Some(rd))
            }
            Err(_) => Self(None),
        }
    }

    /// Whether RenderDoc is there.
    pub fn active(&self) -> bool {
        self.0.is_some()
    }

    /// Runs `f` (which records, submits and waits for one frame) inside a capture.
    pub fn frame<T>(&mut self, f: impl FnOnce() -> T) -> T {
        let Some(rd) = &mut self.0 else { return f() };
        // Null device and window: RenderDoc's wildcard, the one Vulkan device there is.
        rd.start_frame_capture(std::ptr::null(), std::ptr::null());
        let out = f();
        rd.end_frame_capture(std::ptr::null(), std::ptr::null());
        out
    }
}
