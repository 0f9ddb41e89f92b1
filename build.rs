//! Compiles every shader in `glsl/` to SPIR-V with shaderc.
//!
//! `*.vert`, `*.frag` and `*.comp` are compiled (Vulkan 1.2 target: SPIR-V 1.5); `*.glsl` files are
//! only included (`#include "common.glsl"`). A GLSL error fails the build with the
//! compiler's message, which names the file and line.
//!
//! The model pass's two stages are compiled once per interface variant ([`VARIANTS`]):
//! `model.frag.N.spv` has `HAS_X` defined to bit k of N for the k-th switch, and
//! `model.frag.spv` is the variant with every switch on. The files are compiled on every
//! core.

// Linked for its build script: the static glslang and SPIRV-Tools libraries shaderc needs.
extern crate toonvk_shaderc_link;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// Shaders compiled once per combination of switches (`src/passes/model/interface.rs`
/// names them in the same order).
const VARIANTS: &[(&str, &[&str])] = &[
    ("model.vert", MODEL_INTERFACE),
    ("model.frag", MODEL_INTERFACE),
];
const MODEL_INTERFACE: &[&str] = &["HAS_SURFACE", "HAS_FLAT", "HAS_UV", "HAS_LINES"];

/// One compilation: the source file, the output name and the macros defined.
struct Job {
    path: PathBuf,
    kind: shaderc::ShaderKind,
    output: String,
    defines: Vec<(&'static str, bool)>,
}

fn main() {
    let glsl = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap()).join("glsl");
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    println!("cargo:rerun-if-changed=glsl");

    let mut entries: Vec<_> = std::fs::read_dir(&glsl)
        .expect("glsl/ folder")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    entries.sort();
    // Every source as text too (the GL twin compiles them as GLSL 330).
    let mut sources = String::from("/// Every file of `glsl/` by name, as text.\npub const GLSL_SOURCES: &[(&str, &str)] = &[\n");
    for path in &entries {
        let name = path.file_name().unwrap().to_string_lossy();
        sources.push_str(&format!(
            "    ({name:?}, include_str!({:?})),\n",
            path.display().to_string()
        ));
    }
    sources.push_str("];\n");
    std::fs::write(out.join("glsl_sources.rs"), sources).expect("write glsl_sources.rs");
    let mut jobs = Vec::new();
    for path in entries {
        println!("cargo:rerun-if-changed={}", path.display());
        let kind = match path.extension().and_then(|e| e.to_str()) {
            Some("vert") => shaderc::ShaderKind::Vertex,
            Some("frag") => shaderc::ShaderKind::Fragment,
            Some("comp") => shaderc::ShaderKind::Compute,
            _ => continue,
        };
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let switches = VARIANTS
            .iter()
            .find(|(file, _)| *file == name)
            .map_or(&[][..], |(_, s)| *s);
        let all = (1usize << switches.len()) - 1;
        for n in 0..=all {
            let defines = switches
                .iter()
                .enumerate()
                .map(|(k, s)| (*s, n >> k & 1 == 1))
                .collect();
            let output = if n == all {
                format!("{name}.spv")
            } else {
                format!("{name}.{n}.spv")
            };
            jobs.push(Job {
                path: path.clone(),
                kind,
                output,
                defines,
            });
        }
    }
    let failed = AtomicBool::new(false);
    let next = AtomicUsize::new(0);
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get());
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| {
                let compiler = shaderc::Compiler::new().expect("shaderc: cannot create a compiler");
                while let Some(job) = jobs.get(next.fetch_add(1, Ordering::Relaxed)) {
                    if !compile(&compiler, &glsl, &out, job) {
                        failed.store(true, Ordering::Relaxed);
                    }
                }
            });
        }
    });
    if failed.load(Ordering::Relaxed) {
        std::process::exit(1);
    }
}

/// Compiles `job` into `out`; false (with the message printed) on a GLSL error.
fn compile(compiler: &shaderc::Compiler, glsl: &Path, out: &Path, job: &Job) -> bool {
    let source = std::fs::read_to_string(&job.path).expect("readable shader");
    let name = job.path.file_name().unwrap().to_string_lossy().into_owned();
    let kind = job.kind;
    let mut options = shaderc::CompileOptions::new().expect("shaderc options");
    for (define, on) in &job.defines {
        options.add_macro_definition(define, Some(if *on { "1" } else { "0" }));
    }
    // Vulkan 1.2's SPIR-V (1.5): it runs on 1.3 devices and on 1.2 ones with the
    // extensions (RenderDoc 1.24 reports lavapipe as 1.2); 1.6 would need maintenance4 for
    // its LocalSizeId and is not valid on 1.2.
    options.set_target_env(
        shaderc::TargetEnv::Vulkan,
        shaderc::EnvVersion::Vulkan1_2 as u32,
    );
    options.set_optimization_level(shaderc::OptimizationLevel::Performance);
    options.set_generate_debug_info();
    options.set_warnings_as_errors();
    let dir = glsl.to_path_buf();
    options.set_include_callback(move |requested, _kind, _from, _depth| include(&dir, requested));
    match compiler.compile_into_spirv(&source, kind, &name, "main", Some(&options)) {
        Ok(artifact) => {
            std::fs::write(out.join(&job.output), artifact.as_binary_u8()).expect("write SPIR-V");
            true
        }
        Err(e) => {
            let defines: Vec<String> = job
                .defines
                .iter()
                .map(|(d, on)| format!("{d}={}", *on as u8))
                .collect();
            eprintln!(
                "shader compilation failed: glsl/{e}{}",
                if defines.is_empty() {
                    String::new()
                } else {
                    format!(" (with {})", defines.join(", "))
                }
            );
            false
        }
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
