//! `toonvk view`: the model in a window, with an orbit camera and every effect on a key.
//!
//! winit drives the event loop; [`window_renderer`] owns the swapchain and frames in
//! flight; [`controls`] maps mouse and keys to the camera, the light and the toggles. The
//! picture comes from the same `Renderer::record` as `toonvk render`.
//!
//! Length: the viewer's state and winit's `ApplicationHandler` for it are one state
//! machine (resume, events, redraw, reloads); its parts with their own concern are the
//! submodules.

pub mod controls;
mod frame_stats;
pub mod panel;
mod screenshot;
mod software_output;
mod window_log;
mod window_renderer;

use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant, SystemTime};

use anyhow::{anyhow, Context, Result};
use toonvk::gpu_mesh::GpuMesh;
use toonvk::style::{builtin, BUILTIN_STYLES};
use toonvk::{load_style, Scene, Style};
use vk_core::device::{Device, DeviceDesc};
use vk_core::instance::{Instance, InstanceDesc};
use vk_core::surface::{required_extensions, Surface};
use vk_core::validation::ValidationMessage;
use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::{ElementState, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::raw_window_handle::{HasDisplayHandle, HasWindowHandle};
use winit::window::{Window, WindowId};

use crate::cli::{PresentPath, ViewArgs};
use controls::{Action, LightControl, Orbit, Toggles};
use software_output::SoftwareOutput;
use window_renderer::{Drawn, WindowRenderer, WindowTarget};

/// Everything that exists once the window does. Field order is drop order: GPU objects
/// before the device, the surface before the window.
struct Live {
    renderer: WindowRenderer,
    mesh: GpuMesh,
    _surface: Arc<Surface>,
    device: Arc<Device>,
    window: Arc<Window>,
}

struct App {
    args: ViewArgs,
    validate: bool,
    live: Option<Live>,
    mesh_source: mesh::Mesh,
    /// The model's up axis (`--up`), for reloads and saved cameras.
    up: mesh::Up,
    style: Style,
    style_file: Option<(PathBuf, Option<SystemTime>)>,
    style_index: usize,
    toggles: Toggles,
    orbit: Orbit,
    light: LightControl,
    frames: u64,
    fps: (Instant, u64, f32),
    stats: frame_stats::FrameStats,
    /// The style a frame draws (toggles and the light applied), for the camera distance
    /// it was made at; None when something changed.
    frame_style: Option<(f32, Style)>,
    last_style_check: Instant,
    status: String,
    screenshot_next: Option<PathBuf>,
    error: Option<anyhow::Error>,
    sink: Option<Arc<vk_core::validation::ValidationSink>>,
    minimized: bool,
    /// RenderDoc's API under `renderdoccmd capture`: one frame is captured (the last of
    /// `--frames`, else the first), on either present path.
    renderdoc: crate::frame_capture::FrameCapture,
    captured: bool,
    /// The control panel (made with the window).
    panel: Option<panel::Panel>,
}

/// winit's OS errors read "os error at /path/to/winit/src/….rs:765: what": the user needs
/// only the what.
fn without_source_path(message: &str) -> &str {
    match message.find(".rs:") {
        Some(i) => message[i..]
            .split_once(": ")
            .map(|(_, what)| what.trim_end_matches('.'))
            .unwrap_or(message),
        None => message,
    }
}

/// Runs the viewer; returns the validation messages.
pub fn run(args: ViewArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    if let Some(shot) = &args.screenshot {
        toonvk::safe_write::check(shot, &["png"])
            .map_err(|e| crate::usage::Usage(format!("--screenshot: {e}")))?;
    }
    let style = crate::scene_args::build_style(&args.scene)?;
    let plan = args.scene.view.plan()?;
    let mesh_source =
        mesh::Mesh::load_with(&args.model, &args.scene.load_options(&style, plan.up))?;
    let camera = plan.camera(&mesh_source.bounds)?;
    let style_file = {
        let p = PathBuf::from(&args.scene.style);
        p.is_file().then(|| {
            let t = std::fs::metadata(&p).and_then(|m| m.modified()).ok();
            (p, t)
        })
    };
    let event_loop = EventLoop::new().map_err(|e| {
        anyhow!(
            "cannot open a window: {} (is DISPLAY or WAYLAND_DISPLAY set? `toonvk render` needs no display)",
            without_source_path(&e.to_string())
        )
    })?;
    event_loop.set_control_flow(ControlFlow::Poll);
    let light = LightControl::from_light(&style.lighting.lights[0]);
    let mut app = App {
        toggles: Toggles::from_style(&style),
        style_index: BUILTIN_STYLES
            .iter()
            .position(|s| *s == style.name)
            .unwrap_or(0),
        args,
        validate,
        live: None,
        mesh_source,
        up: plan.up,
        style,
        style_file,
        orbit: Orbit::new(camera),
        light,
        frames: 0,
        fps: (Instant::now(), 0, 0.0),
        stats: frame_stats::FrameStats::default(),
        frame_style: None,
        last_style_check: Instant::now(),
        status: String::new(),
        screenshot_next: None,
        error: None,
        sink: None,
        minimized: false,
        renderdoc: crate::frame_capture::FrameCapture::detect(),
        captured: false,
        panel: None,
    };
    event_loop.run_app(&mut app).context("event loop")?;
    if app.frames > 0 {
        println!("{}", app.stats.line());
        println!(
            "uploads: geometry {}, materials {}",
            toonvk::gpu_mesh::geometry::uploads(),
            toonvk::gpu_mesh::materials::uploads()
        );
    }
    if let Some(e) = app.error.take() {
        return Err(e);
    }
    let sink = app.sink.take();
    drop(app);
    Ok(sink.map(|s| s.take()).unwrap_or_default())
}

impl App {
    fn start(&mut self, event_loop: &ActiveEventLoop) -> Result<()> {
        let (w, h) = self.args.size;
        let window = Arc::new(
            event_loop.create_window(
                Window::default_attributes()
                    .with_title("toonvk")
                    .with_inner_size(PhysicalSize::new(w, h)),
            )?,
        );
        let display = window.display_handle()?.as_raw();
        let instance = Instance::new(&InstanceDesc {
            validation: self.validate,
            extensions: required_extensions(display)?,
        })?;
        self.sink = Some(instance.sink().clone());
        let surface = Surface::new(&instance, display, window.window_handle()?.as_raw())?;
        let device = Device::new(
            instance,
            &DeviceDesc {
                choice: crate::cli::device_choice(self.args.scene.device.as_deref()),
                extensions: vec![vk_core::swapchain::EXTENSION],
                present_to: Some(surface.clone()),
                pipeline_cache: crate::pipeline_cache::load(),
            },
        )?;
        let mesh = GpuMesh::upload(&device, &self.mesh_source, &self.style.texture)?;
        let samples = toonvk::headless::sample_count(&device, self.style.passes.msaa)?;
        let swapchain = || WindowTarget::Swapchain(surface.clone(), self.args.present_mode.into());
        // The window's explanation is of the swapchain (the software present has none).
        let path = if self.args.explain_window.is_some() {
            PresentPath::Swapchain
        } else {
            self.args.present_path
        };
        let target = match path {
            PresentPath::Software => WindowTarget::Software(SoftwareOutput::new(&window)?),
            PresentPath::Swapchain => swapchain(),
            PresentPath::Auto
                if device.info().device_type == vk_core::vk::PhysicalDeviceType::CPU =>
            {
                match SoftwareOutput::new(&window) {
                    Ok(out) => WindowTarget::Software(out),
                    Err(e) => {
                        log::warn!("{e:#}: presenting through the swapchain instead");
                        swapchain()
                    }
                }
            }
            PresentPath::Auto => swapchain(),
        };
        let mut renderer = WindowRenderer::new(&device, target, samples)?;
        if self.args.explain_window.is_some() {
            renderer.explain();
        }
        println!(
            "toonvk view: {} on {}, {} (H for keys)",
            self.mesh_source.name,
            device.info().name,
            renderer.output_name()
        );
        self.panel = Some(panel::Panel::new(
            &window,
            panel::ui::PanelState::new(&self.style, &self.mesh_source.name),
            self.args.panel,
        ));
        self.live = Some(Live {
            renderer,
            mesh,
            _surface: surface,
            device,
            window,
        });
        Ok(())
    }

    fn effective_style(&self, distance: f32) -> Style {
        let mut s = self.toggles.apply(&self.style);
        let base = s.lighting.lights[0];
        s.lighting.lights[0] = self.light.light(&base, distance);
        s
    }

    fn update_title(&self) {
        let Some(live) = &self.live else { return };
        let mut title = format!(
            "toonvk - {} - {} - {} - {:.1} fps",
            self.mesh_source.name,
            self.style.name,
            self.toggles.summary(),
            self.fps.2
        );
        if !self.status.is_empty() {
            title.push_str(" - ");
            title.push_str(&self.status);
        }
        live.window.set_title(&title);
    }

    fn set_status(&mut self, message: String) {
        log::warn!("{message}");
        self.status = message;
        self.update_title();
    }

    fn load_model(&mut self, path: PathBuf) {
        let Some(live) = &mut self.live else { return };
        let options = self.args.scene.load_options(&self.style, self.up);
        let result = mesh::Mesh::load_with(&path.to_string_lossy(), &options)
            .map_err(anyhow::Error::from)
            .and_then(|m| {
                live.device.wait_idle()?;
                let gpu = GpuMesh::upload(&live.device, &m, &self.style.texture)?;
                Ok((m, gpu))
            });
        match result {
            Ok((m, gpu)) => {
                live.mesh = gpu;
                self.mesh_source = m;
                self.orbit.frame();
                self.status.clear();
                self.update_title();
            }
            Err(e) => self.set_status(format!("error: {e:#} (kept the previous model)")),
        }
    }

    fn set_style(&mut self, style: Style) {
        self.frame_style = None;
        let textures_changed = style.texture != self.style.texture;
        // The crease angle shapes the vertices: the model is read again.
        let reload = (style.shading.crease_angle != self.style.shading.crease_angle
            && !self.mesh_source.name.starts_with("builtin:"))
        .then(|| PathBuf::from(&self.mesh_source.name));
        let samples = self.live.as_mut().map(|live| {
            toonvk::headless::sample_count(&live.device, style.passes.msaa)
                .map(|samples| live.renderer.set_samples(samples))
        });
        if let Some(Err(e)) = samples {
            self.set_status(format!("style error: {e}"));
        }
        self.style = style;
        self.toggles = Toggles::from_style(&self.style);
        self.light = LightControl::from_light(&self.style.lighting.lights[0]);
        if textures_changed {
            if let Some(live) = &mut self.live {
                let r = live
                    .device
                    .wait_idle()
                    .map_err(anyhow::Error::from)
                    .and_then(|_| {
                        // The geometry stays: only textures and palette are made again.
                        Ok(live.mesh.restyle(
                            &live.device,
                            &self.mesh_source,
                            &self.style.texture,
                        )?)
                    });
                match r {
                    Ok(m) => live.mesh = m,
                    Err(e) => self.set_status(format!("error: {e:#}")),
                }
            }
        }
        if let Some(path) = reload {
            self.load_model(path);
        }
        self.update_title();
    }

    fn check_style_file(&mut self) {
        if self.last_style_check.elapsed() < Duration::from_millis(500) {
            return;
        }
        self.last_style_check = Instant::now();
        let Some((path, seen)) = &self.style_file else {
            return;
        };
        let now = std::fs::metadata(path).and_then(|m| m.modified()).ok();
        if now == *seen {
            return;
        }
        let path = path.clone();
        self.style_file = Some((path.clone(), now));
        match load_style(&path.to_string_lossy()) {
            Ok(s) => {
                println!("reloaded {}", path.display());
                self.status.clear();
                self.set_style(s);
            }
            Err(e) => self.set_status(format!("style error: {e} (kept the previous style)")),
        }
    }

    fn act(&mut self, action: Action, event_loop: &ActiveEventLoop) {
        self.frame_style = None;
        let t = &mut self.toggles;
        match action {
            Action::Quit => event_loop.exit(),
            Action::Frame => self.orbit.frame(),
            Action::Reset => self.orbit.reset(),
            Action::Outline => t.outline = !t.outline,
            Action::Terminator => t.terminator = !t.terminator,
            Action::Rim => t.rim = !t.rim,
            Action::Specular => t.specular = !t.specular,
            Action::Bands => t.bands = !t.bands,
            Action::MoreBands => t.band_count = (t.band_count + 1).min(16),
            Action::FewerBands => t.band_count = t.band_count.saturating_sub(1).max(1),
            Action::BandAa => t.band_aa = !t.band_aa,
            Action::Texture => t.texture = !t.texture,
            Action::Flat => t.flat = !t.flat,
            Action::Lines(kind) => t.lines[kind.index()] = !t.lines[kind.index()],
            Action::Light(da, de) => {
                self.light.azimuth += da;
                self.light.elevation = (self.light.elevation + de).clamp(-89.0, 89.0);
            }
            Action::LightKind => {
                self.light.kind = match self.light.kind {
                    toonvk::light::LightKind::Directional => toonvk::light::LightKind::Point,
                    toonvk::light::LightKind::Point => toonvk::light::LightKind::Directional,
                }
            }
            Action::NextStyle => {
                self.builtin_style((self.style_index + 1) % BUILTIN_STYLES.len());
            }
            Action::Screenshot => {
                let stamp = SystemTime::now()
                    .duration_since(SystemTime::UNIX_EPOCH)
                    .map(|d| d.as_millis())
                    .unwrap_or(0);
                self.screenshot_next = Some(PathBuf::from(format!("toonvk-{stamp}.png")));
            }
            Action::SaveCamera => {
                self.save_camera();
            }
            Action::Help => controls::print_keymap(),
            Action::Panel => {
                if let Some(p) = &mut self.panel {
                    p.shown = !p.shown;
                }
            }
        }
        self.update_title();
    }

    /// Switches to built-in style `index`, keeping the lights.
    fn builtin_style(&mut self, index: usize) {
        self.style_index = index;
        let mut s = builtin(BUILTIN_STYLES[index]).expect("built-in");
        s.lighting.lights = self.style.lighting.lights.clone();
        self.set_style(s);
    }

    /// Does what the panel asked.
    fn panel_action(&mut self, action: panel::ui::PanelAction) {
        use panel::ui::PanelAction;
        self.frame_style = None;
        let message = match action {
            PanelAction::Style(s) => {
                self.set_style(*s);
                None
            }
            PanelAction::Builtin(name) => {
                let i = BUILTIN_STYLES.iter().position(|s| *s == name).unwrap_or(0);
                self.builtin_style(i);
                None
            }
            PanelAction::Model(m) => {
                self.load_model(PathBuf::from(m));
                None
            }
            PanelAction::SaveStyle(path) => Some(self.save_style(&path)),
            PanelAction::SaveCamera => self.save_camera(),
        };
        if let (Some(p), Some(m)) = (&mut self.panel, message) {
            p.state.message = Some(m);
        }
    }

    /// Writes the style drawn (keys and light applied) as TOML `--style` loads.
    fn save_style(&mut self, path: &std::path::Path) -> String {
        let style = match &self.frame_style {
            Some((_, s)) => s.clone(),
            None => self.style.clone(),
        };
        let result = toonvk::safe_write::check(path, &["toml"])
            .map_err(|e| e.to_string())
            .and_then(|_| toml::to_string(&style).map_err(|e| e.to_string()))
            .and_then(|text| {
                toonvk::safe_write::write_atomic(path, text.as_bytes()).map_err(|e| e.to_string())
            });
        let message = match result {
            Ok(()) => format!(
                "style saved to {}: toonvk render --style {}",
                path.display(),
                path.display()
            ),
            Err(e) => format!("error: {}: {e}", path.display()),
        };
        println!("{message}");
        message
    }

    /// Writes the camera as a file `render --camera-file` reads, and prints it as options
    /// (returned too, for the panel).
    fn save_camera(&mut self) -> Option<String> {
        let live = self.live.as_ref()?;
        let size = live.window.inner_size();
        let aspect = size.width.max(1) as f32 / size.height.max(1) as f32;
        let file =
            toonvk::CameraFile::from_camera(&self.orbit.camera, &live.mesh.bounds, aspect, self.up);
        let path = self.args.save_camera.clone();
        match toonvk::safe_write::write_atomic(&path, file.to_toml().as_bytes()) {
            Ok(()) => {
                let message = format!(
                    "camera saved to {}: toonvk render {} --camera-file {} --size {}x{}\n  or: {}",
                    path.display(),
                    self.mesh_source.name,
                    path.display(),
                    size.width,
                    size.height,
                    file.command_line()
                );
                println!("{message}");
                Some(message)
            }
            Err(e) => {
                self.set_status(format!("error: {e}"));
                None
            }
        }
    }

    fn redraw(&mut self, event_loop: &ActiveEventLoop) -> Result<()> {
        self.check_style_file();
        let Some(live) = &self.live else {
            return Ok(());
        };
        let size = live.window.inner_size();
        let aspect = size.width.max(1) as f32 / size.height.max(1) as f32;
        let distance = self.orbit.camera.distance_for(&live.mesh.bounds, aspect);
        // Made again only when a key, the style or the distance changed: nothing is
        // allocated for a frame that only redraws or orbits.
        if self.frame_style.as_ref().map(|(d, _)| *d) != Some(distance) {
            self.frame_style = Some((distance, self.effective_style(distance)));
        }
        let paint = self.run_panel(distance);
        let Some(live) = &mut self.live else {
            return Ok(());
        };
        let style = &self.frame_style.as_ref().expect("made above").1;
        let last = self.args.frames.is_some_and(|n| self.frames + 1 >= n);
        let shot = if last {
            self.args.screenshot.clone().or(self.screenshot_next.take())
        } else {
            self.screenshot_next.take()
        };
        let scene = Scene {
            mesh: &live.mesh,
            camera: self.orbit.camera,
            style,
        };
        let capture =
            !self.captured && self.renderdoc.active() && (self.args.frames.is_none() || last);
        let drawn = if capture {
            self.captured = true;
            let renderer = &mut live.renderer;
            self.renderdoc.frame(|| {
                renderer.draw(
                    &scene,
                    (size.width, size.height),
                    shot.as_deref(),
                    paint.as_ref(),
                )
            })?
        } else {
            live.renderer.draw(
                &scene,
                (size.width, size.height),
                shot.as_deref(),
                paint.as_ref(),
            )?
        };
        if drawn == Drawn::Presented {
            if self.frames == 0 {
                if let Some(path) = self.args.drop.take() {
                    self.load_model(path);
                }
            }
            if let Some(p) = &shot {
                println!("screenshot: {}", p.display());
            }
            self.frames += 1;
            // --explain-window: one resize after the second frame, so that the log shows a
            // swapchain recreation.
            if self.frames == 2 && self.args.explain_window.is_some() {
                if let Some(live) = &self.live {
                    let s = live.window.inner_size();
                    let _ = live
                        .window
                        .request_inner_size(PhysicalSize::new(s.width * 3 / 4, s.height * 3 / 4));
                }
            }
            self.orbit.camera.yaw_deg += self.args.spin;
            self.stats.presented();
            if let Some(p) = self.panel.as_mut().filter(|p| p.shown) {
                p.state.frames.presented(Instant::now());
            }
            self.fps.1 += 1;
            let dt = self.fps.0.elapsed().as_secs_f32();
            if dt >= 1.0 {
                self.fps = (Instant::now(), 0, self.fps.1 as f32 / dt);
                self.update_title();
            }
            if self.args.frames.is_some_and(|n| self.frames >= n) {
                event_loop.exit();
            }
        } else if let Some(p) = shot {
            // Not drawn (swapchain recreated): take the screenshot on the next frame.
            self.screenshot_next = Some(p);
        }
        Ok(())
    }
}

impl App {
    /// With the panel shown: runs its frame (its actions change the style, the model or
    /// save) and returns what it draws; hidden, nothing runs.
    fn run_panel(&mut self, distance: f32) -> Option<panel::PanelPaint> {
        let (panel, live) = (self.panel.as_mut()?, self.live.as_ref()?);
        if !panel.shown {
            return None;
        }
        let state = &mut panel.state;
        if let Some((_, style)) = &self.frame_style {
            state.show_style(style);
        }
        state.show_model(&self.mesh_source.name);
        state.gpu = live.renderer.gpu.clone();
        state.uploads = panel::ui::Uploads {
            geometry: toonvk::gpu_mesh::geometry::uploads(),
            materials: toonvk::gpu_mesh::materials::uploads(),
            panel: live.renderer.panel_uploads(),
        };
        let window = live.window.clone();
        let (actions, paint) = panel.frame(&window);
        for a in actions {
            self.panel_action(a);
        }
        if self.frame_style.is_none() {
            self.frame_style = Some((distance, self.effective_style(distance)));
        }
        Some(paint)
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.live.is_none() {
            if let Err(e) = self.start(event_loop) {
                self.error = Some(e);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        // The panel sees input first: what it uses (a click on a widget, typing in a field)
        // does not turn the camera or toggle an effect. A button's release always reaches
        // the camera, so a drag that ends over the panel ends.
        if let (Some(panel), Some(live)) = (&mut self.panel, &self.live) {
            let release = matches!(
                event,
                WindowEvent::MouseInput {
                    state: ElementState::Released,
                    ..
                }
            );
            if panel.on_event(&live.window, &event) && !release {
                return;
            }
        }
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                self.minimized = size.width == 0 || size.height == 0;
                if let Some(live) = &mut self.live {
                    live.renderer.resized();
                }
            }
            WindowEvent::Occluded(occluded) => self.minimized = occluded,
            WindowEvent::RedrawRequested => {
                if let Err(e) = self.redraw(event_loop) {
                    self.error = Some(e);
                    event_loop.exit();
                }
            }
            // Synthetic presses (winit sends them for keys already down when the window gains
            // focus) and auto-repeats of toggles are not actions: one press, one action.
            WindowEvent::KeyboardInput {
                event,
                is_synthetic: false,
                ..
            } if event.state == ElementState::Pressed => {
                if let Some(a) = controls::action(&event.logical_key) {
                    if !event.repeat || a.repeats() {
                        self.act(a, event_loop);
                    }
                }
            }
            WindowEvent::MouseInput { state, button, .. } => {
                self.orbit.button(button, state == ElementState::Pressed);
            }
            WindowEvent::CursorMoved { position, .. } => {
                if let Some(live) = &self.live {
                    let size = live.window.inner_size();
                    let aspect = size.width.max(1) as f32 / size.height.max(1) as f32;
                    let d = self.orbit.camera.distance_for(&live.mesh.bounds, aspect);
                    self.orbit.moved(position.x, position.y, d, size.height);
                }
            }
            WindowEvent::MouseWheel { delta, .. } => {
                if let Some(live) = &self.live {
                    let size = live.window.inner_size();
                    let aspect = size.width.max(1) as f32 / size.height.max(1) as f32;
                    let d = self.orbit.camera.distance_for(&live.mesh.bounds, aspect);
                    let steps = match delta {
                        MouseScrollDelta::LineDelta(_, y) => y,
                        // Touchpads scroll in pixels: 50 px is about one notch.
                        MouseScrollDelta::PixelDelta(p) => p.y as f32 / 50.0,
                    };
                    self.orbit.zoom(steps, d);
                }
            }
            WindowEvent::DroppedFile(path) => self.load_model(path),
            _ => {}
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        // A minimised window waits for events instead of drawing (and spinning).
        if self.minimized {
            event_loop.set_control_flow(ControlFlow::Wait);
        } else {
            event_loop.set_control_flow(ControlFlow::Poll);
            if let Some(live) = &self.live {
                live.window.request_redraw();
            }
        }
    }

    fn exiting(&mut self, _event_loop: &ActiveEventLoop) {
        // Wait for the GPU, then destroy in order (see `Live`).
        if let Some(live) = &mut self.live {
            if let (Some(path), Some(log)) = (&self.args.explain_window, live.renderer.window_log())
            {
                let page = log.markdown(&live.device.info().driver);
                if let Err(e) = toonvk::safe_write::write_atomic(path, page.as_bytes()) {
                    self.error = Some(anyhow::anyhow!("{}: {e}", path.display()));
                } else {
                    println!("window explanation: {}", path.display());
                }
            }
            if let Err(e) = live.renderer.finish() {
                log::warn!("the last frame: {e:#}");
            }
            let _ = live.device.wait_idle();
            crate::pipeline_cache::save(&live.device);
        }
        self.live = None;
    }
}
