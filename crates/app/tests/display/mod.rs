//! An X display for the tests that open windows: `$DISPLAY` when set (CI starts Xvfb), or an
//! Xvfb of their own, started with -displayfd (no number collision, no start-up race).

#![allow(dead_code)]

use std::process::{Child, Command, Stdio};

/// An X display for the tests: the given one, or an Xvfb we started (killed on drop).
pub struct Display {
    /// The `DISPLAY` value.
    pub name: String,
    xvfb: Option<Child>,
}

impl Drop for Display {
    fn drop(&mut self) {
        if let Some(mut c) = self.xvfb.take() {
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}

/// A display: `$DISPLAY` if set (unless `own`), else an Xvfb of our own. Tests that type
/// keys and search windows by name take their own display (`own`), so that tests running
/// in parallel cannot steal each other's focus or windows.
pub fn display(own: bool) -> Option<Display> {
    if let Ok(d) = std::env::var("DISPLAY") {
        let have_xvfb = Command::new("Xvfb")
            .arg("-help")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok();
        let take_own = own && have_xvfb;
        if !d.is_empty() && !take_own {
            return Some(Display {
                name: d,
                xvfb: None,
            });
        }
    }
    // -displayfd: Xvfb picks a free display number and writes it to our pipe once it
    // accepts connections, so there is neither a collision nor a start-up race.
    match Command::new("Xvfb")
        .args([
            "-displayfd",
            "1",
            "-screen",
            "0",
            "1600x1200x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
    {
        Ok(mut child) => {
            use std::io::BufRead;
            let mut line = String::new();
            let stdout = child.stdout.take().expect("piped");
            std::io::BufReader::new(stdout).read_line(&mut line).ok()?;
            let number = line.trim();
            if number.is_empty() {
                let _ = child.kill();
                println!("skipped: Xvfb did not start");
                return None;
            }
            Some(Display {
                name: format!(":{number}"),
                xvfb: Some(child),
            })
        }
        Err(_) => {
            println!("skipped: no DISPLAY and no Xvfb (scripts/setup.sh installs it)");
            None
        }
    }
}
