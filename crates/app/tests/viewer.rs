//! The window viewer under X (Xvfb), on lavapipe with validation on: its screenshot matches
//! the headless render, it survives a resize storm, unmap/map, key presses and mouse drags,
//! and a broken dropped model keeps the previous one. Uses `$DISPLAY` when set (CI starts
//! Xvfb) or its own Xvfb (always, for the tests that type keys), else skips with a printed
//! reason.

mod display;

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

use display::{display, Display};

fn toonvk(display: &Display, dir: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_toonvk"));
    c.current_dir(dir)
        .env("DISPLAY", &display.name)
        .env_remove("WAYLAND_DISPLAY")
        .env("TOONVK_VALIDATE", "1")
        .env("TOONVK_DEVICE", "driver:lavapipe")
        .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1");
    c
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("toonvk-viewer-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn check(o: &Output) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("panicked"), "panicked: {err}");
    assert!(o.status.success(), "exit {:?}: {err}", o.status.code());
}

fn rgb(path: &Path) -> (u32, u32, Vec<u8>) {
    let img = image::open(path).unwrap().to_rgb8();
    (img.width(), img.height(), img.into_raw())
}

/// Mean FLIP error of `test` against `reference` (same size required).
fn flip_mean(reference: &Path, test: &Path) -> f32 {
    let (w, h, a) = rgb(reference);
    let (w2, h2, b) = rgb(test);
    assert_eq!(
        (w, h),
        (w2, h2),
        "{} and {} differ in size",
        reference.display(),
        test.display()
    );
    let fa = nv_flip::FlipImageRgb8::with_data(w, h, &a);
    let fb = nv_flip::FlipImageRgb8::with_data(w, h, &b);
    let err = nv_flip::flip(fa, fb, nv_flip::DEFAULT_PIXELS_PER_DEGREE);
    nv_flip::FlipPool::from_image(&err).mean()
}

#[test]
fn screenshot_matches_the_headless_render() {
    let Some(d) = display(false) else { return };
    let dir = temp_dir("screenshot");
    let o = toonvk(&d, &dir)
        .args([
            "view",
            "--size",
            "480x320",
            "--frames",
            "10",
            "--screenshot",
            "window.png",
        ])
        .output()
        .unwrap();
    check(&o);
    // The frame statistics at exit: frames, median and p95 frame time, frame rate.
    let out = String::from_utf8_lossy(&o.stdout);
    let line = out
        .lines()
        .find(|l| l.starts_with("frames: 10, frame time median "))
        .unwrap_or_else(|| panic!("no frame statistics in {out}"));
    let after = |key: &str| -> f64 {
        let rest = &line[line.find(key).unwrap_or_else(|| panic!("{key} in {line}")) + key.len()..];
        rest.split_whitespace().next().unwrap().parse().unwrap()
    };
    let fps: f64 = line
        .split(", ")
        .nth(3)
        .and_then(|f| f.split(' ').next())
        .unwrap()
        .parse()
        .unwrap();
    let (median, p95) = (after("median "), after("p95 "));
    assert!(median > 0.0 && p95 >= median, "{line}");
    assert!((fps - 1000.0 / median).abs() < 0.1, "{line}");
    let o = toonvk(&d, &dir)
        .args(["render", "--size", "480x320", "-o", "headless.png"])
        .output()
        .unwrap();
    check(&o);
    // The window's swapchain is BGRA sRGB, the offscreen target RGBA sRGB: a few pixels may
    // round differently, nothing more.
    let mean = flip_mean(&dir.join("headless.png"), &dir.join("window.png"));
    println!("viewer vs headless: FLIP mean {mean:.6} (limit 0.001)");
    assert!(mean <= 0.001, "FLIP mean {mean}");
}

/// `--spin DEG` turns the camera DEG degrees after each frame: the fourth frame of
/// `--spin 15` is the headless render from 45 degrees further round.
#[test]
fn spin_turns_the_camera_each_frame() {
    let Some(d) = display(false) else { return };
    let dir = temp_dir("spin");
    let o = toonvk(&d, &dir)
        .args(["view", "--size", "320x240", "--frames", "4", "--spin", "15"])
        .args(["--screenshot", "spun.png"])
        .output()
        .unwrap();
    check(&o);
    for (yaw, name) in [(25 + 45, "turned.png"), (25, "still.png")] {
        let o = toonvk(&d, &dir)
            .args(["render", "--size", "320x240", "-o", name])
            .args(["--camera", &format!("{yaw},15")])
            .output()
            .unwrap();
        check(&o);
    }
    let turned = flip_mean(&dir.join("turned.png"), &dir.join("spun.png"));
    let still = flip_mean(&dir.join("still.png"), &dir.join("spun.png"));
    println!("spun vs turned 45 degrees: FLIP mean {turned:.6}; vs not turned {still:.6}");
    assert!(
        turned <= 0.001,
        "FLIP mean {turned} against the camera 45 degrees round"
    );
    assert!(still > 0.01, "FLIP mean {still}: the camera did not turn");
}

#[test]
fn five_frames_print_their_statistics() {
    let Some(d) = display(false) else { return };
    let dir = temp_dir("stats");
    let o = toonvk(&d, &dir)
        .args(["view", "--size", "160x120", "--frames", "5", "--msaa", "4"])
        .output()
        .unwrap();
    check(&o);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.lines()
            .any(|l| l.starts_with("frames: 5, frame time median ")
                && l.contains(" ms, p95 ")
                && l.contains(" fps (wall clock between presents")),
        "{out}"
    );
}

/// A display of our own for a test that types keys with xdotool; None (skipped, with the
/// reason printed) without Xvfb or xdotool.
fn keyboard_display() -> Option<Display> {
    let d = display(true)?;
    if Command::new("xdotool").arg("version").output().is_err() {
        println!("skipped: no xdotool (scripts/setup.sh installs it)");
        return None;
    }
    Some(d)
}

fn xdotool(display: &Display, args: &[&str]) -> Output {
    Command::new("xdotool")
        .args(args)
        .env("DISPLAY", &display.name)
        .output()
        .expect("xdotool")
}

/// Starts `toonvk view ARGS` in the background with its output captured.
fn spawn_view(display: &Display, dir: &Path, args: &[&str]) -> std::process::Child {
    toonvk(display, dir)
        .arg("view")
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// The id of the (only) toonvk window on the display, waiting for it to appear.
fn window_id(display: &Display) -> String {
    let o = xdotool(display, &["search", "--sync", "--name", "^toonvk"]);
    String::from_utf8_lossy(&o.stdout)
        .lines()
        .next()
        .unwrap_or("")
        .trim()
        .to_owned()
}

/// Waits up to `limit` for `child` to exit; kills it and panics with `what` otherwise.
fn wait_exit(
    child: &mut std::process::Child,
    limit: Duration,
    what: &str,
) -> std::process::ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(s) = child.try_wait().unwrap() {
            return s;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("{what}");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// Focuses the window and types `keys` as real (XTEST) key events; synthetic events sent
/// to a window are ignored by X clients.
fn keys(display: &Display, wid: &str, keys: &[&str]) {
    xdotool(display, &["windowfocus", "--sync", wid]);
    for k in keys {
        xdotool(display, &["key", k]);
    }
}

#[test]
fn resize_storm_keys_and_drags() {
    let Some(d) = keyboard_display() else { return };
    let dir = temp_dir("storm");
    let mut child = spawn_view(&d, &dir, &["builtin:torus:20000", "--size", "400x300"]);
    // No frame budget to race against: the viewer runs until the test has seen its keys
    // take effect, saves a screenshot on S and quits on Q.
    let live = LiveOutput::new(&mut child);
    let wid = window_id(&d);
    assert!(!wid.is_empty(), "no toonvk window appeared");
    for i in 0..60u32 {
        let (w, h) = (100 + (i * 37) % 420, 80 + (i * 53) % 320);
        xdotool(&d, &["windowsize", &wid, &w.to_string(), &h.to_string()]);
        // Pacing the storm (resizes arrive between frames), not waiting for a result.
        std::thread::sleep(Duration::from_millis(15));
    }
    // Unmap and map again (what minimising does without a window manager).
    xdotool(&d, &["windowunmap", "--sync", &wid]);
    xdotool(&d, &["windowmap", "--sync", &wid]);
    xdotool(&d, &["windowsize", &wid, "500", "380"]);
    // Every toggle, the band count, the light, the style cycle.
    keys(
        &d,
        &wid,
        &[
            "Tab", "Tab", "o", "i", "v", "p", "b", "b", "plus", "minus", "a", "x", "m", "c", "g",
            "Left", "Up", "l", "h", "f", "r", "1", "6", "7",
        ],
    );
    // Drags with each button, and the wheel.
    for button in ["1", "3", "2"] {
        xdotool(
            &d,
            &[
                "mousemove",
                "--window",
                &wid,
                "100",
                "100",
                "mousedown",
                button,
            ],
        );
        xdotool(
            &d,
            &[
                "mousemove",
                "--window",
                &wid,
                "220",
                "160",
                "mouseup",
                button,
            ],
        );
    }
    xdotool(
        &d,
        &[
            "mousemove",
            "--window",
            &wid,
            "200",
            "150",
            "click",
            "4",
            "click",
            "4",
            "click",
            "5",
        ],
    );
    // The viewer handles the keys between frames: wait (up to 60 s) for the title to show them.
    let start = Instant::now();
    let title = loop {
        let t = String::from_utf8_lossy(&xdotool(&d, &["getwindowname", &wid]).stdout).into_owned();
        if (t.contains("flat") && t.contains("tf2") && t.contains("boundaries"))
            || start.elapsed() > Duration::from_secs(60)
        {
            break t;
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    keys(&d, &wid, &["s"]);
    let shot = live.wait_for("screenshot: ", false, Duration::from_secs(60));
    keys(&d, &wid, &["q"]);
    let status = wait_exit(
        &mut child,
        Duration::from_secs(60),
        "the viewer did not quit on q",
    );
    let out = Output {
        status,
        stdout: live.out.lock().unwrap().clone().into_bytes(),
        stderr: live.err.lock().unwrap().clone().into_bytes(),
    };
    check(&out);
    assert!(
        title.contains("toonvk") && title.contains("torus"),
        "title: {title}"
    );
    // The keys arrived: Tab twice moved from report to tf2, O turned the outline off, M flat.
    assert!(
        title.contains("tf2") && title.contains("flat") && !title.contains("outline"),
        "title: {title}"
    );
    // 1, 6, 7: ridges, creases and boundaries on.
    assert!(
        title.contains("ridges") && title.contains("creases") && title.contains("boundaries"),
        "title: {title}"
    );
    let out = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.contains("toonvk view keys:"),
        "H printed the key map: {out}"
    );
    // Two style switches, the texture toggle and every other key: the model's geometry
    // (buffers, curvature) was uploaded once.
    assert!(
        out.contains("uploads: geometry 1,"),
        "a style change must not upload the geometry again: {out}"
    );
    let shot = shot
        .lines()
        .find_map(|l| l.strip_prefix("screenshot: "))
        .expect("a screenshot path");
    assert!(image::open(dir.join(shot.trim())).is_ok(), "{shot}");
}

#[test]
fn a_broken_dropped_model_keeps_the_previous_one() {
    let Some(d) = display(false) else { return };
    let dir = temp_dir("drop");
    std::fs::write(dir.join("broken.obj"), "v 0 0 0\nv 1 x 0\nf 1 2 3\n").unwrap();
    let o = toonvk(&d, &dir)
        .args([
            "view",
            "--size",
            "320x240",
            "--frames",
            "8",
            "--drop",
            "broken.obj",
            "--screenshot",
            "after.png",
        ])
        .output()
        .unwrap();
    check(&o);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("broken.obj:2") && err.contains("kept the previous model"),
        "{err}"
    );
    let o = toonvk(&d, &dir)
        .args(["render", "--size", "320x240", "-o", "default.png"])
        .output()
        .unwrap();
    check(&o);
    let mean = flip_mean(&dir.join("default.png"), &dir.join("after.png"));
    assert!(
        mean <= 0.001,
        "the default model should still be shown (FLIP mean {mean})"
    );
}

/// A child's stdout and stderr, read as they come by two threads, for waiting on lines.
struct LiveOutput {
    out: std::sync::Arc<std::sync::Mutex<String>>,
    err: std::sync::Arc<std::sync::Mutex<String>>,
}

impl LiveOutput {
    fn new(child: &mut Child) -> Self {
        fn pump(
            from: impl std::io::Read + Send + 'static,
        ) -> std::sync::Arc<std::sync::Mutex<String>> {
            use std::io::BufRead;
            let buf = std::sync::Arc::new(std::sync::Mutex::new(String::new()));
            let to = buf.clone();
            std::thread::spawn(move || {
                for line in std::io::BufReader::new(from).lines().map_while(Result::ok) {
                    let mut b = to.lock().unwrap();
                    b.push_str(&line);
                    b.push('\n');
                }
            });
            buf
        }
        Self {
            out: pump(child.stdout.take().unwrap()),
            err: pump(child.stderr.take().unwrap()),
        }
    }

    /// Waits up to `limit` for `needle` on stdout (or stderr with `on_err`).
    fn wait_for(&self, needle: &str, on_err: bool, limit: Duration) -> String {
        let start = Instant::now();
        loop {
            let text = if on_err { &self.err } else { &self.out }
                .lock()
                .unwrap()
                .clone();
            if text.contains(needle) {
                return text;
            }
            assert!(
                start.elapsed() < limit,
                "no '{needle}' within {limit:?}; stdout: {}; stderr: {}",
                self.out.lock().unwrap(),
                self.err.lock().unwrap()
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }
}

#[test]
fn a_style_file_is_reloaded_when_it_changes() {
    let Some(d) = keyboard_display() else { return };
    let dir = temp_dir("reload");
    let style = dir.join("live.toml");
    std::fs::write(&style, "background = [1.0, 1.0, 1.0]\n").unwrap();
    let mut child = spawn_view(
        &d,
        &dir,
        &[
            "builtin:sphere:2000",
            "--size",
            "200x150",
            "--style",
            "live.toml",
        ],
    );
    let live = LiveOutput::new(&mut child);
    let wid = window_id(&d);
    // Each step waits for the viewer to report the previous one (deadlines, no sleeps):
    // a broken edit is reported and the previous style stays; a good edit is picked up.
    let limit = Duration::from_secs(60);
    std::fs::write(&style, "background = \"blue\"\n").unwrap();
    let err = live.wait_for("kept the previous style", true, limit);
    assert!(err.contains("live.toml"), "{err}");
    std::fs::write(&style, "background = [0.0, 0.0, 1.0]\n").unwrap();
    live.wait_for("reloaded", false, limit);
    keys(&d, &wid, &["s"]);
    let out = live.wait_for("screenshot: ", false, limit);
    keys(&d, &wid, &["q"]);
    let status = wait_exit(&mut child, limit, "the viewer did not quit on q");
    let o = Output {
        status,
        stdout: live.out.lock().unwrap().clone().into_bytes(),
        stderr: live.err.lock().unwrap().clone().into_bytes(),
    };
    check(&o);
    let shot = out
        .lines()
        .find_map(|l| l.strip_prefix("screenshot: "))
        .expect("a screenshot path");
    let img = image::open(dir.join(shot.trim())).unwrap().to_rgb8();
    assert_eq!(
        img.get_pixel(0, 0).0,
        [0, 0, 255],
        "the reloaded background"
    );
}

#[test]
fn a_camera_saved_on_k_renders_the_same_picture() {
    let Some(d) = keyboard_display() else { return };
    let dir = temp_dir("save-camera");
    let view = [
        "builtin:torus:6000",
        "--size",
        "320x240",
        "--camera",
        "-30,20",
        "--up",
        "+Z",
        "--save-camera",
        "cam.toml",
    ];
    let mut child = spawn_view(&d, &dir, &view);
    let live = LiveOutput::new(&mut child);
    let wid = window_id(&d);
    keys(&d, &wid, &["k"]);
    let text = live.wait_for("camera saved to cam.toml", false, Duration::from_secs(60));
    keys(&d, &wid, &["q"]);
    wait_exit(
        &mut child,
        Duration::from_secs(60),
        "the viewer did not quit on q",
    );
    let size = text
        .split("--size ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .expect("the saved line names the size")
        .to_owned();
    let options = text
        .lines()
        .find_map(|l| l.trim().strip_prefix("or: "))
        .expect("the camera as options")
        .to_owned();
    let render = |out: &str, extra: &[&str]| {
        let o = toonvk(&d, &dir)
            .args(["render", "builtin:torus:6000", "--size", &size, "-o", out])
            .args(extra)
            .output()
            .unwrap();
        check(&o);
        image::open(dir.join(out)).unwrap().to_rgb8()
    };
    let orbit = render("orbit.png", &["--camera", "-30,20", "--up", "+Z"]);
    let file = render("file.png", &["--camera-file", "cam.toml"]);
    let words: Vec<&str> = options.split_whitespace().collect();
    let printed = render("printed.png", &words);
    for (name, img) in [("--camera-file", &file), ("the printed options", &printed)] {
        let fa = nv_flip::FlipImageRgb8::with_data(orbit.width(), orbit.height(), &orbit);
        let fb = nv_flip::FlipImageRgb8::with_data(img.width(), img.height(), img);
        let err = nv_flip::flip(fa, fb, nv_flip::DEFAULT_PIXELS_PER_DEGREE);
        let mean = nv_flip::FlipPool::from_image(&err).mean();
        assert!(
            mean < 1e-3,
            "{name} gives another picture: FLIP {mean} ({options})"
        );
    }
}

#[test]
fn a_style_switch_keeps_the_geometry() {
    let Some(d) = keyboard_display() else { return };
    let dir = temp_dir("restyle");
    let mut child = spawn_view(&d, &dir, &["builtin:torus:4000", "--size", "240x180"]);
    let live = LiveOutput::new(&mut child);
    let wid = window_id(&d);
    // report → gooch → tf2 → mtoon → ink: ink turns textures off, so its materials are
    // made again; the geometry is not.
    keys(&d, &wid, &["Tab", "Tab", "Tab", "Tab", "q"]);
    let status = wait_exit(
        &mut child,
        Duration::from_secs(60),
        "the viewer did not quit on q",
    );
    assert!(status.success());
    let out = live.wait_for("uploads: ", false, Duration::from_secs(10));
    let line = out.lines().find(|l| l.starts_with("uploads: ")).unwrap();
    let materials: u32 = line
        .rsplit(' ')
        .next()
        .and_then(|n| n.parse().ok())
        .expect("a material count");
    assert!(
        line.starts_with("uploads: geometry 1,") && materials >= 2,
        "four style switches: one geometry upload, new materials for ink: {line}"
    );
}

/// What the X server shows in window `wid` (`w`×`h`), as RGB bytes: a depth-24 window's
/// Z-pixmap is B, G, R, pad per pixel.
fn window_pixels(display: &Display, wid: &str, w: u16, h: u16) -> Vec<u8> {
    use x11rb::connection::Connection;
    use x11rb::protocol::xproto::{ConnectionExt, ImageFormat};
    let (conn, _) = x11rb::connect(Some(&display.name)).expect("connecting to the X server");
    let id: u32 = wid.parse().expect("a window id");
    let reply = conn
        .get_image(ImageFormat::Z_PIXMAP, id, 0, 0, w, h, !0)
        .expect("GetImage")
        .reply()
        .expect("GetImage reply");
    conn.flush().ok();
    assert_eq!(
        reply.data.len(),
        w as usize * h as usize * 4,
        "depth {}: 32 bits a pixel expected",
        reply.depth
    );
    reply
        .data
        .chunks_exact(4)
        .flat_map(|p| [p[2], p[1], p[0]])
        .collect()
}

/// Both ways to the window (`--present-path software`, lavapipe's default, and the Vulkan
/// swapchain) put the frame in the window: what the X server holds in it is the frame's
/// screenshot.
#[test]
fn the_window_shows_the_frame_on_both_present_paths() {
    let Some(d) = keyboard_display() else { return };
    for (path, named) in [
        ("software", "software present"),
        ("swapchain", "swapchain"),
        ("auto", "software present"),
    ] {
        let dir = temp_dir(&format!("present-{path}"));
        let mut child = spawn_view(
            &d,
            &dir,
            &[
                "builtin:torus:4000",
                "--size",
                "320x240",
                "--present-path",
                path,
            ],
        );
        let live = LiveOutput::new(&mut child);
        let wid = window_id(&d);
        assert!(!wid.is_empty(), "no toonvk window appeared");
        keys(&d, &wid, &["s"]);
        let out = live.wait_for("screenshot: ", false, Duration::from_secs(60));
        // The camera stands still: every frame since the screenshot's is the same picture.
        let shown = window_pixels(&d, &wid, 320, 240);
        keys(&d, &wid, &["q"]);
        let status = wait_exit(
            &mut child,
            Duration::from_secs(60),
            "the viewer did not quit on q",
        );
        check(&Output {
            status,
            stdout: live.out.lock().unwrap().clone().into_bytes(),
            stderr: live.err.lock().unwrap().clone().into_bytes(),
        });
        let start = out
            .lines()
            .find(|l| l.starts_with("toonvk view: "))
            .unwrap_or("");
        assert!(start.contains(named), "--present-path {path}: {start}");
        let shot = out
            .lines()
            .find_map(|l| l.strip_prefix("screenshot: "))
            .expect("a screenshot path");
        let (w, h, frame) = rgb(&dir.join(shot.trim()));
        assert_eq!((w, h), (320, 240));
        let differing = frame
            .chunks_exact(3)
            .zip(shown.chunks_exact(3))
            .filter(|(a, b)| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > 1))
            .count();
        println!(
            "--present-path {path}: {differing} of {} pixels differ",
            w * h
        );
        assert!(
            differing == 0,
            "--present-path {path}: the window shows another picture than the frame ({differing} pixels differ)"
        );
    }
}

/// `docs/window.md` is what `toonvk view --explain-window` writes now: the swapchain's
/// creation, two frames through the frame slots, the recreation after a resize.
#[test]
fn the_window_explanation_is_current() {
    let Some(display) = display(false) else {
        return;
    };
    let dir = temp_dir("explain-window");
    let o = toonvk(&display, &dir)
        .args(["view", "--frames", "6", "--explain-window", "window.md"])
        .output()
        .unwrap();
    check(&o);
    let now = std::fs::read_to_string(dir.join("window.md")).unwrap();
    for step in [
        "vkCreateSwapchainKHR",
        "vkAcquireNextImageKHR",
        "vkQueueSubmit2",
        "vkQueuePresentKHR",
        "vkWaitForFences",
        "**resize to",
        "oldSwapchain = the previous one",
        "glfwSwapBuffers",
    ] {
        assert!(now.contains(step), "no {step} in:\n{now}");
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let committed = std::fs::read_to_string(root.join("docs/window.md")).unwrap();
    if now != committed {
        let out = std::env::temp_dir().join("window.md.actual");
        std::fs::write(&out, &now).unwrap();
        panic!(
            "docs/window.md is stale: run scripts/gen-window-doc.sh (the output now is in {})",
            out.display()
        );
    }
}

/// The position egui laid widget `key` out at, from the panel's debug log
/// (`widget KEY at X,Y`, window pixels), waiting for it.
fn panel_widget(live: &LiveOutput, key: &str) -> (i32, i32) {
    let needle = format!("widget {key} at ");
    live.wait_for("panel: 10 frames laid out", true, Duration::from_secs(60));
    let text = live.wait_for(&needle, true, Duration::from_secs(60));
    let line = text.lines().rfind(|l| l.contains(&needle)).expect("found");
    let at = line.split(&needle).nth(1).expect("a position");
    let (x, y) = at.trim().split_once(',').expect("X,Y");
    (x.parse().expect("x"), y.parse().expect("y"))
}

/// The control panel end to end, under Xvfb with validation on: xdotool clicks the
/// contours checkbox and the picture changes; the panel's "save style" and "save camera"
/// then give files that `toonvk render` turns into the window's picture (the panel hidden
/// with F1 for the screenshot).
#[test]
fn the_panel_s_line_checkbox_changes_the_picture_and_its_saves_reproduce_it() {
    let Some(d) = keyboard_display() else { return };
    let dir = temp_dir("panel");
    let (w, h) = (900u16, 600u16);
    let mut child = toonvk(&d, &dir)
        .env("RUST_LOG", "toonvk::panel=debug")
        .args([
            "view",
            "builtin:torus:6000",
            "--size",
            "900x600",
            "--panel",
            "--set",
            "outline.enabled=false",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let live = LiveOutput::new(&mut child);
    let wid = window_id(&d);
    assert!(!wid.is_empty(), "no toonvk window appeared");
    let (x, y) = panel_widget(&live, "lines.contours");
    // The model's side of the window (the panel is about 330 px wide on the left).
    let model_side = |pixels: &[u8]| -> Vec<u8> {
        pixels
            .chunks_exact(w as usize * 3)
            .flat_map(|row| row[400 * 3..].to_vec())
            .collect()
    };
    let before = model_side(&window_pixels(&d, &wid, w, h));
    let click = |x: i32, y: i32| {
        xdotool(
            &d,
            &[
                "mousemove",
                "--window",
                &wid,
                &x.to_string(),
                &y.to_string(),
                "click",
                "1",
            ],
        );
    };
    click(x, y);
    live.wait_for("set lines.contours = true", true, Duration::from_secs(60));
    // The next frames show the contours.
    let start = Instant::now();
    let changed = loop {
        let now = model_side(&window_pixels(&d, &wid, w, h));
        let differ = now.iter().zip(&before).filter(|(a, b)| a != b).count();
        if differ > 500 {
            break differ;
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "the contours did not appear in the window ({differ} values changed)"
        );
        std::thread::sleep(Duration::from_millis(100));
    };
    println!("contours on: {changed} pixel values changed");
    let (sx, sy) = panel_widget(&live, "button:save style");
    click(sx, sy);
    live.wait_for(
        "style saved to toonvk-style.toml",
        false,
        Duration::from_secs(60),
    );
    let (cx, cy) = panel_widget(&live, "button:save camera");
    click(cx, cy);
    live.wait_for(
        "camera saved to toonvk-camera.toml",
        false,
        Duration::from_secs(60),
    );
    // F1 hides the panel (the pointer off it, so the keys reach the viewer), then S.
    xdotool(&d, &["mousemove", "--window", &wid, "700", "300"]);
    keys(&d, &wid, &["F1", "s"]);
    let out = live.wait_for("screenshot: ", false, Duration::from_secs(60));
    keys(&d, &wid, &["q"]);
    let status = wait_exit(
        &mut child,
        Duration::from_secs(60),
        "the viewer did not quit on q",
    );
    let err = live.err.lock().unwrap().clone();
    assert!(status.success(), "exit {status:?}: {err}");
    assert!(!err.contains("VUID") && !err.contains("panicked"), "{err}");
    let shot = out
        .lines()
        .find_map(|l| l.strip_prefix("screenshot: "))
        .expect("the screenshot's path")
        .trim()
        .to_owned();
    let saved = std::fs::read_to_string(dir.join("toonvk-style.toml")).unwrap();
    assert!(saved.contains("contours = true"), "{saved}");
    // A line type re-uploads nothing: the model's geometry and materials went up once.
    let printed = live.wait_for("uploads: ", false, Duration::from_secs(60));
    assert!(
        printed.contains("uploads: geometry 1, materials 1"),
        "the panel's change re-uploaded the model: {printed}"
    );
    let o = toonvk(&d, &dir)
        .args([
            "render",
            "builtin:torus:6000",
            "--style",
            "toonvk-style.toml",
            "--camera-file",
            "toonvk-camera.toml",
            "--size",
            "900x600",
            "-o",
            "saved.png",
        ])
        .output()
        .unwrap();
    check(&o);
    let mean = flip_mean(&dir.join("saved.png"), &dir.join(&shot));
    println!("window vs the saved style and camera rendered: FLIP mean {mean:.6} (limit 0.001)");
    assert!(mean <= 0.001, "FLIP mean {mean}");
}
