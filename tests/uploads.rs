//! What changes together is uploaded together: a sheet uploads its model's geometry once
//! and makes only materials per tile; a style change keeps the geometry. (One test in this
//! binary: the upload counters are per process.)

mod common;

use std::sync::Arc;

use common::with_gpu;
use toonvk::gpu_mesh::{geometry, materials, GpuMesh};
use toonvk::headless::Headless;
use toonvk::sheet::{self, SheetKind};
use toonvk::{Camera, Style};

#[test]
fn geometry_is_uploaded_once_per_model() {
    let mesh = mesh::Mesh::load("builtin:blob:3000").unwrap();
    with_gpu(|gpu| {
        let mut headless = Headless::new(&gpu.device, 96, 72).unwrap();
        let (g0, m0) = (geometry::uploads(), materials::uploads());
        let tiles = sheet::render(
            &mut headless,
            &mesh,
            SheetKind::Bands,
            &Style::report(),
            Camera::default(),
        )
        .unwrap();
        assert_eq!(tiles.len(), 6);
        assert_eq!(
            geometry::uploads() - g0,
            1,
            "one geometry upload for six tiles"
        );
        assert_eq!(
            materials::uploads() - m0,
            1,
            "the tiles share one texture style"
        );
        assert_ne!(tiles[0].1, tiles[5].1, "the tiles differ");

        // Every built-in style: still one geometry upload.
        let g1 = geometry::uploads();
        sheet::render(
            &mut headless,
            &mesh,
            SheetKind::Styles,
            &Style::report(),
            Camera::default(),
        )
        .unwrap();
        assert_eq!(geometry::uploads() - g1, 1);

        // A texture-style change remakes materials on the same geometry.
        let a = GpuMesh::upload(&gpu.device, &mesh, &Style::report().texture).unwrap();
        let mut t = Style::report().texture;
        t.levels = 3;
        let g2 = geometry::uploads();
        let b = a.restyle(&gpu.device, &mesh, &t).unwrap();
        assert!(Arc::ptr_eq(&a.geometry, &b.geometry));
        assert_eq!(geometry::uploads(), g2);
        assert_eq!(b.materials.style.levels, 3);
    });
}
