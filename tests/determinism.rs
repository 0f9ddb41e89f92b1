//! The same scene rendered twice in one process gives identical bytes (across processes:
//! `crates/app/tests/cli.rs`).

mod common;

use common::{render, with_gpu};
use toonvk::{Camera, Style};

#[test]
fn two_renders_are_identical() {
    let mesh = mesh::Mesh::load("builtin:torus:30000").unwrap();
    let (a, b) = with_gpu(|gpu| {
        let a = render(gpu, &mesh, Camera::default(), &Style::report(), (320, 240));
        let b = render(gpu, &mesh, Camera::default(), &Style::report(), (320, 240));
        (a, b)
    });
    assert_eq!(a.pixels.len(), 320 * 240 * 4);
    assert!(a == b, "two renders of one scene differ");
    // And the picture is not trivially empty: outline, surface and background all appear.
    let classes: std::collections::HashSet<_> = a
        .pixels
        .chunks_exact(4)
        .map(|p| common::classify([p[0], p[1], p[2], p[3]]))
        .collect();
    assert_eq!(classes.len(), 3, "{classes:?}");
}
