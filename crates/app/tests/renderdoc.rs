//! RenderDoc (Debian 12's 1.24, which reports lavapipe as Vulkan 1.2): `renderdoccmd
//! capture` of `toonvk render` writes a capture of the picture's frame (bracketed with the
//! in-app API: a headless render never presents), and the capture, read back by RenderDoc's
//! own Python module, shows the frame under its debug labels, pass by pass, in recording
//! order; the viewer's frame likewise. Needs renderdoccmd and python3-renderdoc
//! (scripts/setup-conformance.sh); without them it says so and passes, unless
//! TOONVK_REQUIRE_TRACE_TOOLS=1 (CI sets it).

mod common;
mod display;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::temp_dir;

fn repo() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn tools() -> bool {
    let cmd = Command::new("renderdoccmd").arg("version").output();
    let py = Command::new("/usr/bin/python3")
        .args(["-c", "import renderdoc"])
        .output();
    let have = cmd.is_ok_and(|o| o.status.success()) && py.is_ok_and(|o| o.status.success());
    common::tools_present(have, "renderdoccmd or python3-renderdoc")
}

/// Captures `toonvk ARGS` under renderdoccmd into `dir/NAME_capture.rdc`.
fn capture(dir: &Path, name: &str, display: Option<&str>, args: &[&str]) -> PathBuf {
    let mut c = Command::new("renderdoccmd");
    c.args(["capture", "-w", "-c"])
        .arg(dir.join(name))
        .arg(env!("CARGO_BIN_EXE_toonvk"))
        .args(args)
        .current_dir(dir)
        .env("TOONVK_DEVICE", "driver:lavapipe")
        .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1");
    if let Some(d) = display {
        c.env("DISPLAY", d).env_remove("WAYLAND_DISPLAY");
    }
    let o = c.output().expect("renderdoccmd");
    let text =
        String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "renderdoccmd: {text}");
    assert!(!text.contains("error:"), "toonvk under RenderDoc: {text}");
    let rdc = dir.join(format!("{name}_capture.rdc"));
    assert!(rdc.is_file(), "no capture {}: {text}", rdc.display());
    rdc
}

/// The capture's actions as RenderDoc lists them: (depth, name).
fn actions(rdc: &Path) -> Vec<(usize, String)> {
    let o = Command::new("/usr/bin/python3")
        .arg(repo().join("conformance/renderdoc/actions.py"))
        .arg(rdc)
        .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1")
        .output()
        .expect("python3");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout)
        .lines()
        .filter_map(|l| {
            let (d, n) = l.split_once('\t')?;
            Some((d.parse().ok()?, n.to_owned()))
        })
        .collect()
}

#[test]
fn a_renderdoc_capture_shows_the_labelled_passes() {
    if !tools() {
        return;
    }
    let dir = temp_dir("renderdoc");
    let rdc = capture(
        &dir,
        "render",
        None,
        &["render", "--lines", "contours", "-o", "r.png"],
    );
    let list = actions(&rdc);
    let names: Vec<&str> = list.iter().map(|(_, n)| n.as_str()).collect();
    let frame = names
        .iter()
        .position(|n| n.starts_with("toonvk frame: style report"))
        .unwrap_or_else(|| panic!("no frame label: {names:?}"));
    // The passes, in recording order, each a label directly under the frame's.
    let depth = list[frame].0 + 1;
    let passes: Vec<&str> = list[frame + 1..]
        .iter()
        .take_while(|(d, _)| *d >= depth)
        .filter(|(d, _)| *d == depth)
        .map(|(_, n)| n.as_str())
        .collect();
    assert_eq!(
        passes,
        [
            "frame",
            "model",
            "lines extraction",
            "outline culling",
            "outline",
            "lines",
            "end"
        ],
        "{names:?}"
    );
    // Barriers carry what they order, and the draws are there.
    assert!(names
        .iter()
        .any(|n| n.starts_with("barrier: DEPTH_ATTACHMENT_OPTIMAL -> TRANSFER_SRC_OPTIMAL")));
    assert!(names
        .iter()
        .any(|n| n.starts_with("vkCmdDrawIndexedIndirect")));

    // The viewer presents: its frame is captured on the swapchain path too.
    let Some(d) = display::display(false) else {
        return;
    };
    let rdc = capture(
        &dir,
        "view",
        Some(&d.name),
        &[
            "view",
            "--frames",
            "2",
            "--present-path",
            "swapchain",
            "--size",
            "320x240",
        ],
    );
    let list = actions(&rdc);
    assert!(
        list.iter()
            .any(|(_, n)| n == "toonvk frame: style report, 320x240"),
        "{list:?}"
    );
    assert!(list.iter().any(|(_, n)| n == "outline"), "{list:?}");
}
