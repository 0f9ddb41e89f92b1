//! Debug labels: the frame's passes as sections, and labels around barriers, for
//! RenderDoc, gfxreconstruct and the validation layer's messages (GL: KHR_debug's
//! `glPushDebugGroup`/`glPopDebugGroup`).

use ash::vk;

use super::Recorder;

impl Recorder<'_> {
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

    pub(super) fn raw_begin_label(&self, d: &ash::ext::debug_utils::Device, name: &str) {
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
}
