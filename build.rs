//! Compiles every shader in `glsl/` to SPIR-V with shaderc.
//!
//! `*.vert`, `*.frag` and `*.comp` are compiled (Vulkan 1.3 target); `*.glsl` files are
//! only included (`#include "common.glsl"`). A GLSL error fails the build with the
//! compiler's message, which names the file and line.

// Linked for its build script: the static glslang and SPIRV-Tools libraries shaderc needs.
extern crate toonvk_shaderc_link;

use std::path::{Path, PathBuf};

fn main() {
    let glsl = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap()).join("glsl");
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    println!("cargo:rerun-if-changed=glsl");

    let compiler = shaderc::Compiler::new().expect("shaderc: cannot create a compiler");
    let mut failed = false;
    let mut entries: Vec<_> = std::fs::read_dir(&glsl)
        .expect("glsl/ folder")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    entries.sort();
    for path in entries {
        println!("cargo:rerun-if-changed={}", path.display());
        let kind = match path.extension().and_then(|e| e.to_str()) {
            Some("vert") => shaderc::ShaderKind::Vertex,
            Some("frag") => shaderc::ShaderKind::Fragment,
            Some("comp") => shaderc::ShaderKind::Compute,
            _ => continue,
        };
        let source = std::fs::read_to_string(&path).expect("readable shader");
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let mut options = shaderc::CompileOptions::new().expect("shaderc options");
        options.set_target_env(
            shaderc::TargetEnv::Vulkan,
            shaderc::EnvVersion::Vulkan1_3 as u32,
        );
        options.set_optimization_level(shaderc::OptimizationLevel::Performance);
        options.set_generate_debug_info();
        options.set_warnings_as_errors();
        let dir = glsl.clone();
        options
            .set_include_callback(move |requested, _kind, _from, _depth| include(&dir, requested));
        match compiler.compile_into_spirv(&source, kind, &name, "main", Some(&options)) {
            Ok(artifact) => {
                std::fs::write(out.join(format!("{name}.spv")), artifact.as_binary_u8())
                    .expect("write SPIR-V");
            }
            Err(e) => {
                eprintln!("shader compilation failed: glsl/{e}");
                failed = true;
            }
        }
    }
    if failed {
        std::process::exit(1);
    }
}

fn include(dir: &Path, requested: &str) -> shaderc::IncludeCallbackResult {
    let path = dir.join(requested);
    let content = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot include {}: {e}", path.display()))?;
    Ok(shaderc::ResolvedInclude {
        resolved_name: requested.to_owned(),
        content,
    })
}
