//! One view named four ways gives one picture: orbit angles, an explicit eye/target/up, a
//! standard view, and a camera file. A screen-up of +X turns the picture a quarter turn.

mod common;

use std::path::Path;

use common::{assert_similar, ok, rgba, temp_dir};

/// The torus is centred on the origin, and from most directions it looks different.
const MODEL: &str = "builtin:torus:6000";

fn render(dir: &Path, out: &str, camera: &[&str]) -> image::RgbaImage {
    let mut args = vec!["render", MODEL, "--size", "240x180", "-o", out];
    args.extend(camera);
    ok(dir, &args);
    rgba(&dir.join(out))
}

/// The eye of `--camera YAW,PITCH,DIST` about the origin.
fn eye(yaw: f32, pitch: f32, dist: f32) -> String {
    let (y, p) = (yaw.to_radians(), pitch.to_radians());
    format!(
        "{},{},{}",
        dist * p.cos() * y.sin(),
        dist * p.sin(),
        dist * p.cos() * y.cos()
    )
}

#[test]
fn orbit_position_preset_and_file_give_one_picture() {
    let dir = temp_dir("cameras");
    render(&dir, "orbit.png", &["--camera", "-35,25,5"]);
    let e = eye(-35.0, 25.0, 5.0);
    render(
        &dir,
        "position.png",
        &[
            "--camera-position",
            &e,
            "--camera-target",
            "0,0,0",
            "--camera-up",
            "0,1,0",
        ],
    );
    assert_similar(&dir.join("orbit.png"), &dir.join("position.png"), 1e-3);
    // The camera file holds the same numbers.
    let file = format!("position = [{e}]\ntarget = [0, 0, 0]\nup = [0, 1, 0]\nfov = 40\n");
    std::fs::write(dir.join("cam.toml"), file).unwrap();
    render(&dir, "file.png", &["--camera-file", "cam.toml"]);
    assert_similar(&dir.join("orbit.png"), &dir.join("file.png"), 1e-3);

    // Presets are orbit angles at the fitting distance.
    for (view, angles) in [
        ("right", "90,0"),
        ("top", "0,90"),
        ("iso", "45,35.26439"),
        ("back", "180,0"),
    ] {
        let a = render(&dir, &format!("view-{view}.png"), &["--view", view]);
        let b = render(&dir, &format!("angles-{view}.png"), &["--camera", angles]);
        assert!(
            common::flip_mean(&a, &b) < 1e-3,
            "--view {view} is not --camera {angles}"
        );
    }
    // A positive control: the views differ from each other.
    let (top, right) = (
        rgba(&dir.join("view-top.png")),
        rgba(&dir.join("view-right.png")),
    );
    assert!(common::flip_mean(&top, &right) > 0.05);
}

#[test]
fn screen_up_along_x_turns_the_picture() {
    let dir = temp_dir("camera-up");
    // A head-on light (lights are in view space): the shading turns with the camera.
    let camera = |up: &'static str| {
        vec![
            "--size",
            "200x200",
            "--light",
            "dir:0,0,-1",
            "--camera-position",
            "0,1.5,5",
            "--camera-target",
            "0,0,0",
            "--camera-up",
            up,
        ]
    };
    let y = render_sized(&dir, "up-y.png", &camera("0,1,0"));
    let x = render_sized(&dir, "up-x.png", &camera("1,0,0"));
    // +X up on screen: what was on the right is now at the top, a quarter turn
    // counter-clockwise (`rotate270` turns clockwise by 270 degrees).
    let turned = image::imageops::rotate270(&y);
    let mean = common::flip_mean(&turned, &x);
    if mean > 0.01 {
        turned.save(dir.join("up-y-turned.png")).unwrap();
        panic!("--camera-up 1,0,0 should turn the picture: FLIP {mean}");
    }
    assert!(
        common::flip_mean(&y, &x) > 0.05,
        "and it differs from the upright one"
    );
}

fn render_sized(dir: &Path, out: &str, args: &[&str]) -> image::RgbaImage {
    let mut a = vec!["render", MODEL, "-o", out];
    a.extend(args);
    ok(dir, &a);
    rgba(&dir.join(out))
}
