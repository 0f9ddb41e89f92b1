//! Pipelines specialised to the style, sample counts, view-dependent work that runs only
//! when the view changes, and GPU-filled lists that grow when a view needs more.

mod common;

use common::with_gpu;
use toonvk::gpu_mesh::GpuMesh;
use toonvk::headless::Headless;
use toonvk::passes::model::ModelVariant;
use toonvk::style::{builtin, LineMethod, Style, BUILTIN_STYLES};
use toonvk::{Camera, RgbaImage, Scene};
use vk_core::pipeline::SpecConstant;
use vk_core::vk;

fn constant(constants: &[SpecConstant], name: &str) -> u32 {
    constants
        .iter()
        .find(|c| c.name == name)
        .unwrap_or_else(|| panic!("no constant {name}"))
        .value
}

/// The `constant_id`s a SPIR-V module declares (OpDecorate %x SpecId N).
fn spec_ids(spirv: &[u8]) -> Vec<u32> {
    let words: Vec<u32> = spirv
        .chunks_exact(4)
        .map(|w| u32::from_le_bytes(w.try_into().unwrap()))
        .collect();
    let mut ids = Vec::new();
    let mut i = 5; // after the header
    while i < words.len() {
        let (count, opcode) = ((words[i] >> 16) as usize, words[i] & 0xffff);
        // OpDecorate = 71, Decoration SpecId = 1.
        if opcode == 71 && count == 4 && words[i + 2] == 1 {
            ids.push(words[i + 3]);
        }
        i += count.max(1);
    }
    ids.sort();
    ids
}

#[test]
fn every_constant_the_renderer_sets_is_declared_by_the_shaders() {
    let frag = spec_ids(toonvk::shaders::MODEL_FRAG);
    let vert = spec_ids(toonvk::shaders::MODEL_VERT);
    let mesh = mesh::Mesh::load(mesh::DEFAULT_MODEL).unwrap();
    with_gpu(|gpu| {
        let gpu_mesh = GpuMesh::upload(&gpu.device, &mesh, &Style::report().texture).unwrap();
        let variant = ModelVariant::of(&Style::report(), &gpu_mesh);
        for c in variant.constants() {
            assert!(
                frag.contains(&c.id) || vert.contains(&c.id),
                "constant {} (id {}) is set but no model shader declares it (fragment {frag:?}, vertex {vert:?})",
                c.name,
                c.id
            );
        }
        // The band-line switches reach the vertex stage too (it skips the per-view work).
        assert!(vert.contains(&14) && vert.contains(&15), "{vert:?}");
    });
}

fn scene<'a>(mesh: &'a GpuMesh, style: &'a Style) -> Scene<'a> {
    Scene {
        mesh,
        camera: Camera::default(),
        style,
    }
}

#[test]
fn a_style_builds_only_the_code_it_uses() {
    let mesh = mesh::Mesh::load(mesh::DEFAULT_MODEL).unwrap();
    with_gpu(|gpu| {
        let report = Style::report();
        let gpu_mesh = GpuMesh::upload(&gpu.device, &mesh, &report.texture).unwrap();
        let mut headless = Headless::new(&gpu.device, 64, 48).unwrap();
        let mesh = &gpu_mesh;
        headless.draw(&scene(mesh, &report), None).unwrap();
        let variants = headless.renderer().model_variants();
        assert_eq!(variants.len(), 1, "{variants:?}");
        let c = variants[0].constants();
        // The report: Phong, one directional light, terminator rim, even bands with AA.
        assert_eq!(constant(&c, "SHADING_MODEL"), 0);
        assert_eq!(constant(&c, "LIGHT_COUNT"), 1);
        assert_eq!(constant(&c, "POINT_LIGHTS"), 0);
        assert_eq!(constant(&c, "TERMINATOR"), 1);
        assert_eq!(constant(&c, "BAND_MODE"), 1);
        // None of the rest: no rim, palette, texture, line band, ramp.
        for off in [
            "RIM",
            "RIM_LIGHT_MASK",
            "RIM_UP_BIAS",
            "PALETTE_SIZE",
            "TEXTURE",
            "TEXTURE_LEVELS",
            "BAND_CONTOURS",
            "BAND_SUGGESTIVE",
            "RAMP_STOPS",
            "FLAT",
        ] {
            assert_eq!(constant(&c, off), 0, "{off} in the report's pipeline");
        }
        let features = variants[0].features();
        assert!(!features.contains(&"rim") && !features.contains(&"palette"));

        // Values the shaders read from the uniform block build nothing new.
        let mut s = report.clone();
        s.bands.count = 3;
        s.lighting.ambient = [0.3; 3];
        s.lighting.lights[0].vector = glam::Vec3::new(0.0, 0.0, -1.0);
        s.outline.width = 9.0;
        headless.draw(&scene(mesh, &s), None).unwrap();
        assert_eq!(headless.renderer().model_variants().len(), 1);
        // A switch that adds code builds one more pipeline, once.
        s.rim.enabled = true;
        headless.draw(&scene(mesh, &s), None).unwrap();
        headless.draw(&scene(mesh, &s), None).unwrap();
        assert_eq!(headless.renderer().model_variants().len(), 2);

        // Every built-in style is its own variant (ink: unlit, its lines extracted).
        for name in BUILTIN_STYLES {
            let style = builtin(name).unwrap();
            headless.draw(&scene(mesh, &style), None).unwrap();
        }
        let all = headless.renderer().model_variants();
        assert_eq!(all.len(), 2 + BUILTIN_STYLES.len() - 1, "{all:?}");
        let ink = ModelVariant::of(&builtin("ink").unwrap(), &gpu_mesh);
        let ic = ink.constants();
        assert_eq!(constant(&ic, "SHADING_MODEL"), 4);
        assert_eq!(constant(&ic, "LIGHT_COUNT"), 0);
        assert_eq!(constant(&ic, "BAND_MODE"), 0);
        // Its lines are segments (rtsc's): no band code in the model pass.
        assert_eq!(constant(&ic, "BAND_CONTOURS"), 0);
        assert_eq!(constant(&ic, "BAND_SUGGESTIVE"), 0);
        let mut band = builtin("ink").unwrap();
        band.lines.method = toonvk::style::LineMethod::Band;
        let bc = ModelVariant::of(&band, &gpu_mesh).constants();
        assert_eq!(constant(&bc, "BAND_CONTOURS"), 1);
        assert_eq!(constant(&bc, "BAND_SUGGESTIVE"), 1);
    });
}

#[test]
fn model_stages_carry_only_the_varyings_the_style_reads() {
    use toonvk::passes::model::ModelInterface;
    use toonvk::shaders::{MODEL_FRAG_VARIANTS, MODEL_VERT_VARIANTS};
    use vk_core::reflect::{input_locations, output_locations};
    // Bit k of a variant adds the locations of its k-th switch to both stages.
    let switch_locations: [&[u32]; 4] = [&[0, 1], &[2], &[3], &[4]];
    for bits in 0..16 {
        let expected: Vec<u32> = (0..4)
            .filter(|k| bits >> k & 1 == 1)
            .flat_map(|k| switch_locations[k].iter().copied())
            .collect();
        let frag = input_locations(MODEL_FRAG_VARIANTS[bits]).unwrap();
        let vert = output_locations(MODEL_VERT_VARIANTS[bits]).unwrap();
        assert_eq!(frag, expected, "fragment inputs of variant {bits}");
        assert_eq!(vert, expected, "vertex outputs of variant {bits}");
    }
    let mesh = mesh::Mesh::load(mesh::DEFAULT_MODEL).unwrap();
    with_gpu(|gpu| {
        let gpu_mesh = GpuMesh::upload(&gpu.device, &mesh, &Style::report().texture).unwrap();
        let interface = |style: &Style| ModelInterface::of(&ModelVariant::of(style, &gpu_mesh));
        // ink is unlit: nothing to interpolate, and only the position to fetch.
        let ink = builtin("ink").unwrap();
        assert_eq!(interface(&ink).bits(), 0);
        let mut headless = Headless::new(&gpu.device, 64, 48).unwrap();
        headless.draw(&scene(&gpu_mesh, &ink), None).unwrap();
        let descs = headless.renderer().pipeline_descs();
        let model = descs.iter().find(|d| d.name.starts_with("model")).unwrap();
        assert!(model.name.ends_with("varyings: none)"), "{}", model.name);
        let locations: Vec<u32> = model
            .vertex_input
            .attributes
            .iter()
            .map(|a| a.location)
            .collect();
        assert_eq!(locations, [0], "{}", model.name);
        // The report lights a smooth surface: position and normal only.
        let report = interface(&Style::report());
        assert!(report.surface && !report.flat && !report.uv && !report.lines);
        // The band line method adds the line quantities, flat shading the flat normal.
        let mut band = ink.clone();
        band.lines.method = LineMethod::Band;
        assert!(interface(&band).lines && !interface(&band).surface);
        let mut flat = Style::report();
        flat.shading.interpolation = toonvk::style::Interpolation::Flat;
        assert!(interface(&flat).flat);
    });
}

fn segments_style() -> Style {
    let mut s = builtin("ink").unwrap();
    s.lines.method = LineMethod::Segments;
    s
}

#[test]
fn lines_are_extracted_only_when_the_view_changes() {
    let mesh = mesh::Mesh::load("builtin:torus:20000").unwrap();
    with_gpu(|gpu| {
        let style = segments_style();
        let gpu_mesh = GpuMesh::upload(&gpu.device, &mesh, &style.texture).unwrap();
        let mut headless = Headless::new(&gpu.device, 96, 64).unwrap();
        let extent = headless.extent();
        let mut scene = Scene {
            mesh: &gpu_mesh,
            camera: Camera::default(),
            style: &style,
        };
        let r = headless.renderer_mut();
        let extracts = |r: &mut toonvk::Renderer, scene: &Scene<'_>| {
            r.prepare(0, scene, extent)
                .unwrap()
                .plan()
                .lines
                .unwrap()
                .extract
        };
        assert!(extracts(r, &scene), "the first frame extracts");
        assert!(!extracts(r, &scene), "the same view again does not");
        // The light is not part of the view.
        let mut lit = style.clone();
        lit.lighting.lights[0].vector = glam::Vec3::new(0.2, 0.1, -1.0);
        assert!(!extracts(
            r,
            &Scene {
                style: &lit,
                ..scene
            }
        ));
        scene.camera.yaw_deg += 5.0;
        assert!(extracts(r, &scene), "a new view extracts");
        let mut fewer = style.clone();
        fewer.lines.suggestive = false;
        assert!(
            extracts(
                r,
                &Scene {
                    style: &fewer,
                    ..scene
                }
            ),
            "other lines extract"
        );
        // The buffers are sized from the mesh, not for two segments per face.
        let capacity = r.line_capacity();
        assert!(
            capacity < mesh.triangle_count() as u32,
            "{capacity} segments for {} faces",
            mesh.triangle_count()
        );
    });
}

fn dark(img: &RgbaImage) -> Vec<bool> {
    img.pixels
        .chunks_exact(4)
        .map(|p| p[0] < 128 && p[1] < 128 && p[2] < 128)
        .collect()
}

#[test]
fn full_lists_grow_and_the_frame_is_drawn_whole() {
    let mesh = mesh::Mesh::load("builtin:torus:20000").unwrap();
    with_gpu(|gpu| {
        let style = segments_style();
        let gpu_mesh = GpuMesh::upload(&gpu.device, &mesh, &style.texture).unwrap();
        let scene = Scene {
            mesh: &gpu_mesh,
            camera: Camera::parse("30,40").unwrap(),
            style: &style,
        };
        let s1 = vk::SampleCountFlags::TYPE_1;
        let roomy = Headless::with_samples(&gpu.device, 200, 150, s1)
            .unwrap()
            .render(&scene)
            .unwrap();
        let mut tight = Headless::with_samples(&gpu.device, 200, 150, s1).unwrap();
        tight.renderer_mut().set_first_list_capacity(Some(16));
        let grown = tight.render(&scene).unwrap();
        let lines = tight.renderer().line_capacity();
        println!("grown from 16 to {lines} segments");
        assert!(lines > 16);
        assert_eq!(grown, roomy, "the grown lists draw the same picture");
        assert!(dark(&grown).iter().filter(|&&d| d).count() > 500);
    });
}

#[test]
fn sample_counts_are_checked_against_the_device() {
    with_gpu(|gpu| {
        let counts = gpu.device.info().sample_counts;
        for n in [1u32, 2, 4, 8] {
            let flag = vk::SampleCountFlags::from_raw(n);
            let made = Headless::with_samples(&gpu.device, 32, 32, flag);
            assert_eq!(made.is_ok(), counts.contains(flag), "{n} samples");
            if let Err(e) = made {
                assert!(e.to_string().contains("supports"), "{e}");
            }
        }
        assert!(toonvk::headless::samples_flag(3).is_err());
        // lavapipe, a CPU device, renders with one sample by default.
        assert_eq!(
            toonvk::headless::sample_count(&gpu.device, 0).unwrap(),
            vk::SampleCountFlags::TYPE_1
        );
    });
}
