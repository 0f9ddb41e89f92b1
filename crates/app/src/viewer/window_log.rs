//! `toonvk view --explain-window FILE`: the window's Vulkan calls as this run made them
//! (swapchain creation and recreation, each frame's fence, acquire, submit and present),
//! beside what LWJGL's GL window did with GLFW, written as Markdown when the viewer exits.
//! `docs/window.md` is that page for the report style on lavapipe under Xvfb
//! (`scripts/gen-window-doc.sh`); a test fails when it is stale.

use vk_core::swapchain::Swapchain;
use vk_core::vk;

/// One logged step.
#[derive(Clone, Debug)]
pub struct WindowStep {
    /// `setup`, `frame N` or `resize`.
    pub when: String,
    /// The Vulkan call.
    pub call: String,
    /// Its values in this run.
    pub args: String,
}

/// The steps of one run, and how many frames since the last (re)creation were logged.
pub struct WindowLog {
    /// Frame slots (the renderer's FRAMES_IN_FLIGHT).
    pub frames_in_flight: usize,
    /// In order.
    pub steps: Vec<WindowStep>,
    /// Frames logged since the swapchain was last made (two are enough to show the slots).
    pub frames_since_creation: usize,
    /// The extent the swapchain was last logged with (a recreation at the same size, as a
    /// second configure event gives, is not logged again).
    pub extent: Option<(u32, u32)>,
}

impl WindowLog {
    /// An empty log for a renderer with `frames_in_flight` frame slots.
    pub fn new(frames_in_flight: usize) -> Self {
        Self {
            frames_in_flight,
            steps: Vec::new(),
            frames_since_creation: 0,
            extent: None,
        }
    }

    /// Logs `call` with `args` at `when`.
    pub fn push(&mut self, when: &str, call: &str, args: impl Into<String>) {
        self.steps.push(WindowStep {
            when: when.into(),
            call: call.into(),
            args: args.into(),
        });
    }

    /// Whether the frame about to be drawn is logged.
    pub fn logs_frame(&self) -> bool {
        self.frames_since_creation < 2
    }

    /// Logs a swapchain just made (and its attachments and semaphores), unless it has the
    /// size of the one logged last (a second configure event at the same size).
    pub fn swapchain_made(
        &mut self,
        swapchain: &Swapchain,
        depth: vk::Format,
        samples: vk::SampleCountFlags,
        semaphores: usize,
    ) {
        let e = swapchain.extent();
        if self.extent == Some((e.width, e.height)) {
            return;
        }
        let when = match self.extent {
            None => {
                let slots = format!(
                    "{} frame slots: a command buffer, a fence (made signalled, so the first wait returns) and an 'image acquired' semaphore each",
                    self.frames_in_flight
                );
                self.push(
                    "setup",
                    "vkAllocateCommandBuffers; vkCreateFence; vkCreateSemaphore",
                    slots,
                );
                "setup".to_owned()
            }
            Some(_) => format!("resize to {}x{}", e.width, e.height),
        };
        self.push(
            &when,
            "vkDeviceWaitIdle",
            "nothing in flight may still use the old swapchain's images or attachments",
        );
        self.push(&when, "vkCreateSwapchainKHR", swapchain.description());
        self.push(
            &when,
            "vkGetSwapchainImagesKHR; vkCreateImageView",
            format!("{} images, a view each", swapchain.images().len()),
        );
        let msaa = if samples == vk::SampleCountFlags::TYPE_1 {
            String::new()
        } else {
            format!(", MSAA colour {samples:?} resolved into the swapchain image")
        };
        self.push(
            &when,
            "vkCreateImage (attachments)",
            format!("depth {depth:?}{msaa}, of the new size"),
        );
        self.push(
            &when,
            "vkCreateSemaphore",
            format!("'render finished' semaphores: {semaphores} in all, one per swapchain image"),
        );
        self.extent = Some((e.width, e.height));
        self.frames_since_creation = 0;
    }

    /// The label of the frame about to be drawn in `slot`.
    pub fn frame_label(&self, slot: usize) -> String {
        let resized = self.steps.iter().any(|s| s.when.starts_with("resize"));
        match (resized, self.frames_since_creation) {
            (false, n) => format!("frame {n} (slot {slot})"),
            (true, 0) => "the first frame after the resize".to_owned(),
            (true, _) => "the second frame after the resize".to_owned(),
        }
    }

    /// Logs a frame's wait and acquire.
    pub fn frame_start(&mut self, when: &str) {
        self.push(when, "vkWaitForFences", "this slot's fence: the frame that used the slot last is done, so its command buffer and semaphore may be used again");
        self.push(when, "vkAcquireNextImageKHR", "signals this slot's 'image acquired' semaphore when the image may be written; returns the image's index at once");
    }

    /// Logs a frame's recording, submission and present.
    pub fn frame_end(&mut self, when: &str) {
        self.push(when, "vkResetFences; vkBeginCommandBuffer … vkEndCommandBuffer", "this slot's fence unsignalled; the frame recorded (gl-to-vulkan.md), then a barrier taking the image to PRESENT_SRC_KHR");
        self.push(when, "vkQueueSubmit2", "waits on 'image acquired' at COLOR_ATTACHMENT_OUTPUT (only the colour writes wait for the image), signals the image's 'render finished' semaphore, then this slot's fence");
        self.push(when, "vkQueuePresentKHR", "waits on 'render finished'; the presentation engine shows the image (GL: glfwSwapBuffers)");
        self.frames_since_creation += 1;
    }

    /// The page, for a run on `driver`.
    pub fn markdown(&self, driver: &str) -> String {
        let frames_in_flight = self.frames_in_flight;
        let created = |n: usize| {
            self.steps
                .iter()
                .filter(|s| s.call == "vkCreateSwapchainKHR")
                .nth(n)
                .map(|s| s.args.clone())
                .unwrap_or_else(|| "(not made in this run)".into())
        };
        let rows = [
            (
                "glfwCreateWindow; glfwMakeContextCurrent (the window comes with a GL context and its default framebuffer)",
                "a VkSurfaceKHR for the window (ash-window: the X11, XCB or Wayland surface extension), and a device whose graphics queue can present to it (vkGetPhysicalDeviceSurfaceSupportKHR)",
                "the window's surface; the device chosen among those that can present".to_owned(),
            ),
            (
                "the default framebuffer's front and back buffers (double buffering, chosen when the context is made)",
                "vkCreateSwapchainKHR: the images the presentation engine shows, their count, format and size chosen by the program from vkGetPhysicalDeviceSurfaceCapabilitiesKHR / FormatsKHR / PresentModesKHR",
                created(0),
            ),
            (
                "glfwSwapInterval(1) (vsync)",
                "presentMode: FIFO waits for the display like vsync; MAILBOX and IMMEDIATE do not (toonvk view --present-mode)",
                "the presentMode above".into(),
            ),
            (
                "glfwSwapBuffers(window)",
                "vkAcquireNextImageKHR (an image, and a semaphore signalled when it may be written), vkQueueSubmit2 (waits on that semaphore at COLOR_ATTACHMENT_OUTPUT, signals 'render finished'), vkQueuePresentKHR (waits on 'render finished')",
                "each frame below".into(),
            ),
            (
                "(implicit: GL orders the frame's drawing before the swap, and the driver throttles the CPU)",
                "semaphores order the GPU's work (acquire before drawing, drawing before presenting); a fence per frame slot lets the CPU wait before reusing that slot's command buffer and semaphore",
                "one 'image acquired' semaphore and one fence per frame slot, one 'render finished' semaphore per swapchain image (indexed by the image, as validation requires)".to_owned(),
            ),
            (
                "(implicit: the driver queues a frame or two)",
                "frames in flight: FRAMES_IN_FLIGHT slots, each a command buffer, a fence and a semaphore; frame n uses slot n mod FRAMES_IN_FLIGHT and first waits for that slot's fence",
                format!("FRAMES_IN_FLIGHT = {frames_in_flight}"),
            ),
            (
                "glfwSetFramebufferSizeCallback, then glViewport(0, 0, w, h) (GL resizes the default framebuffer itself)",
                "a resize (or VK_ERROR_OUT_OF_DATE_KHR / SUBOPTIMAL from acquire or present) recreates the swapchain, passing the old one as oldSwapchain, and remakes the depth and MSAA attachments of the new size",
                created(1),
            ),
        ];
        let mut s = format!(
            "# The window: swapchain, frames in flight and present, against LWJGL's GL window\n\n\
             Generated by `toonvk view --present-path swapchain --frames 6 --explain-window docs/window.md` on {driver} \
             under Xvfb (`scripts/gen-window-doc.sh` regenerates it; a test fails when it is stale). The run \
             resizes its window after the second frame, so the recreation is in the log. The frame drawn \
             into each image is the one in [gl-to-vulkan.md](gl-to-vulkan.md); on CPU devices the viewer's \
             default is the software present instead ([viewer.md](viewer.md)).\n\n\
             ## Contents\n\n- [GL and Vulkan](#gl-and-vulkan)\n- [In recording order](#in-recording-order)\n\n\
             ## GL and Vulkan\n\n| GL 3 with GLFW (LWJGL) | Vulkan | in this run |\n|---|---|---|\n"
        );
        for (gl, vulkan, value) in rows {
            s += &format!("| `{gl}` | {vulkan} | {value} |\n");
        }
        s += "\n## In recording order\n\nThe window's calls as this run made them: the setup, the first two frames after each \
              (re)creation of the swapchain (frame n uses frame slot n mod FRAMES_IN_FLIGHT).\n";
        let mut when = "";
        for st in &self.steps {
            if st.when != when {
                when = &st.when;
                s += &format!("\n**{when}**\n\n");
            }
            s += &format!("- `{}`: {}\n", st.call, st.args);
        }
        s
    }
}
