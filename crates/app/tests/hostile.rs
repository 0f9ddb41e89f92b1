//! Length: a generated matrix of over 300 hostile cases and the harness that runs them; the
//! cases are data, built by crossing every file toonvk reads with every way a file can be
//! wrong, then the classes of its own (outputs over inputs, unbounded work, malformed glTF,
//! wrong acceptance, exit codes, outputs after an error, scenes of several files).
//!
//! Each case runs the debug `toonvk` binary in a folder of its own, under a 4 GB address
//! limit (`prlimit --as`), with a deadline, validation on, and is judged on: the exit code;
//! one `error:` line (for exit 1) that names the file, line, key or option; no panic;
//! nothing in the folder changed (every file compared byte for byte, a symbolic link still a
//! link) except the outputs a successful run writes; no partial output; no temporary file
//! left. `bad_input.rs` holds the older matrix of broken model files.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use common::{box_obj, run_case};

/// A file in a case's folder.
#[derive(Clone)]
enum F {
    Text(String),
    Bytes(Vec<u8>),
    Fifo,
    Dir,
    Link(String),
}

/// One case.
struct Case {
    name: String,
    files: Vec<(String, F)>,
    args: Vec<String>,
    code: i32,
    /// Texts the error line (exit 1 or 2) or standard error (exit 0) must hold.
    says: Vec<String>,
    /// Files a successful run writes (they may change; nothing else may).
    writes: Vec<String>,
}

const DEADLINE: Duration = Duration::from_secs(90);
/// Address-space limit of each case (the 8 GB aborts came from asking for more).
const ADDRESS_LIMIT: &str = "4294967296";

fn s(v: &[&str]) -> Vec<String> {
    v.iter().map(|x| x.to_string()).collect()
}

fn case(
    name: impl Into<String>,
    files: Vec<(&str, F)>,
    args: &[&str],
    code: i32,
    says: &[&str],
) -> Case {
    Case {
        name: name.into(),
        files: files.into_iter().map(|(n, f)| (n.to_owned(), f)).collect(),
        args: s(args),
        code,
        says: s(says),
        writes: Vec::new(),
    }
}

// ---- good files -------------------------------------------------------------------------

const OBJ: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

fn png(w: u32, h: u32) -> Vec<u8> {
    let img = image::RgbaImage::from_pixel(w, h, image::Rgba([200, 100, 50, 255]));
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)
        .unwrap();
    out
}

/// A 20000×20000 PNG: a few hundred KB that decode to 1.6 GB.
fn huge_png() -> Vec<u8> {
    use std::io::Write;
    let mut out = std::io::Cursor::new(Vec::new());
    let mut e = png::Encoder::new(&mut out, 20_000, 20_000);
    e.set_color(png::ColorType::Grayscale);
    e.set_compression(png::Compression::Fast);
    let mut w = e.write_header().unwrap();
    let mut stream = w.stream_writer().unwrap();
    let row = vec![0u8; 20_000];
    for _ in 0..20_000 {
        stream.write_all(&row).unwrap();
    }
    stream.finish().unwrap();
    w.finish().unwrap();
    out.into_inner()
}

fn ply_ascii(extra_vertex: bool) -> String {
    let mut t = String::from(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n",
    );
    if extra_vertex {
        t += "0 0 1\n";
    }
    t += "3 0 1 2\n";
    t
}

fn stl_binary(header: &[u8]) -> Vec<u8> {
    let mut b = vec![b' '; 80];
    b[..header.len()].copy_from_slice(header);
    b.extend(1u32.to_le_bytes());
    for v in [
        [0f32, 0.0, 1.0],
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
    ] {
        for c in v {
            b.extend(c.to_le_bytes());
        }
    }
    b.extend([0, 0]);
    b
}

const STL_ASCII: &str = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";

/// A glTF with one triangle; `edit` changes its JSON before it is written.
fn gltf(edit: impl Fn(&mut serde_json::Value)) -> String {
    use base64::Engine;
    let mut buf = Vec::new();
    for c in [0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        buf.extend(c.to_le_bytes());
    }
    for i in [0u32, 1, 2] {
        buf.extend(i.to_le_bytes());
    }
    let uri = format!(
        "data:application/octet-stream;base64,{}",
        base64::engine::general_purpose::STANDARD.encode(&buf)
    );
    let mut g = serde_json::json!({
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5125, "count": 3, "type": "SCALAR"}
        ],
        "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 12}],
        "buffers": [{"byteLength": 48, "uri": uri}]
    });
    edit(&mut g);
    g.to_string()
}

/// A scene whose nodes share children `levels` deep: 2^(levels+1) node instances.
fn gltf_dag(levels: usize) -> String {
    gltf(|g| {
        let mut nodes = vec![serde_json::json!({"children": [1, 2]})];
        for l in 0..levels {
            for _ in 0..2 {
                nodes.push(if l + 1 < levels {
                    serde_json::json!({"children": [1 + 2 * (l + 1), 2 + 2 * (l + 1)]})
                } else {
                    serde_json::json!({"mesh": 0})
                });
            }
        }
        g["nodes"] = serde_json::Value::Array(nodes);
    })
}

/// A suite of one scene.
fn suite(scene: &str) -> String {
    format!("name = \"h\"\n\n[[scene]]\nname = \"a\"\n{scene}\n")
}

// ---- the matrix -------------------------------------------------------------------------

/// A way a file can be wrong: its label, the file (none: missing), the other files it needs.
type Kind = (&'static str, Option<F>, Vec<(&'static str, F)>);

/// The ways a file can be wrong.
fn kinds() -> Vec<Kind> {
    vec![
        ("missing", None, vec![]),
        ("a directory", Some(F::Dir), vec![]),
        (
            "a link to a directory",
            Some(F::Link("x.dir".into())),
            vec![("x.dir", F::Dir)],
        ),
        ("a FIFO", Some(F::Fifo), vec![]),
        (
            "a link to a FIFO",
            Some(F::Link("x.fifo".into())),
            vec![("x.fifo", F::Fifo)],
        ),
        (
            "a character device",
            Some(F::Link("/dev/null".into())),
            vec![],
        ),
        ("a dangling link", Some(F::Link("nowhere".into())), vec![]),
        (
            "a link into a missing folder",
            Some(F::Link("no/such/file".into())),
            vec![],
        ),
        ("a link loop", Some(F::Link("x.loop".into())), vec![]),
        ("empty", Some(F::Bytes(Vec::new())), vec![]),
        (
            "random bytes",
            Some(F::Bytes(
                (0..997u32).map(|i| (i * 131 % 251) as u8).collect(),
            )),
            vec![],
        ),
        (
            "over --max-file-size",
            Some(F::Text("x".repeat(5000))),
            vec![],
        ),
    ]
}

/// Every file toonvk reads, crossed with every way it can be wrong.
fn input_roles() -> Vec<Case> {
    // (role, file name, args with FILE, does --max-file-size apply, exit code for a file
    // that exists but cannot be used: 1, or 0 where toonvk falls back with a warning)
    #[allow(clippy::type_complexity)]
    let roles: Vec<(&str, &str, Vec<&str>, bool, i32, Vec<(&str, F)>)> = vec![
        (
            "OBJ model",
            "m.obj",
            vec!["render", "FILE"],
            true,
            1,
            vec![],
        ),
        (
            "PLY model",
            "m.ply",
            vec!["render", "FILE"],
            true,
            1,
            vec![],
        ),
        (
            "STL model",
            "m.stl",
            vec!["render", "FILE"],
            true,
            1,
            vec![],
        ),
        (
            "glTF model",
            "m.gltf",
            vec!["render", "FILE"],
            true,
            1,
            vec![],
        ),
        (
            "GLB model",
            "m.glb",
            vec!["render", "FILE"],
            true,
            1,
            vec![],
        ),
        (
            "sheet model",
            "m.obj",
            vec!["sheet", "bands", "FILE", "-o", "out.png"],
            true,
            1,
            vec![],
        ),
        (
            "texture",
            "t.png",
            vec!["render", "--texture", "FILE"],
            true,
            1,
            vec![],
        ),
        (
            "style file",
            "s.toml",
            vec!["render", "--style", "FILE"],
            true,
            1,
            vec![],
        ),
        (
            "camera file",
            "c.toml",
            vec!["render", "--camera-file", "FILE"],
            true,
            1,
            vec![],
        ),
        (
            "reference",
            "r.png",
            vec!["render", "--reference", "FILE"],
            true,
            1,
            vec![],
        ),
        (
            "diff reference",
            "a.png",
            vec!["diff", "FILE", "ok.png"],
            false,
            1,
            vec![("ok.png", F::Bytes(png(8, 8)))],
        ),
        (
            "diff test",
            "b.png",
            vec!["diff", "ok.png", "FILE"],
            false,
            1,
            vec![("ok.png", F::Bytes(png(8, 8)))],
        ),
        (
            "conformance suite",
            "suite.toml",
            vec!["conformance", "FILE", "--out", "out"],
            false,
            2,
            vec![],
        ),
        (
            "conformance baseline",
            "fails.txt",
            vec![
                "conformance",
                "ok.toml",
                "--out",
                "out",
                "--baseline",
                "FILE",
            ],
            false,
            2,
            vec![("ok.toml", F::Text(suite("model = \"builtin:cube\"")))],
        ),
        (
            "conformance flakes",
            "flakes.txt",
            vec!["conformance", "ok.toml", "--out", "out", "--flakes", "FILE"],
            false,
            2,
            vec![("ok.toml", F::Text(suite("model = \"builtin:cube\"")))],
        ),
        (
            "conformance skips",
            "skips.txt",
            vec!["conformance", "ok.toml", "--out", "out", "--skips", "FILE"],
            false,
            2,
            vec![("ok.toml", F::Text(suite("model = \"builtin:cube\"")))],
        ),
        (
            "material library",
            "m.mtl",
            vec!["render", "with.obj"],
            true,
            0,
            vec![("with.obj", F::Text(format!("mtllib m.mtl\n{OBJ}")))],
        ),
        (
            "map_Kd texture",
            "t.png",
            vec!["render", "with.obj"],
            true,
            0,
            vec![
                (
                    "with.obj",
                    F::Text(format!("mtllib ok.mtl\nusemtl a\n{OBJ}")),
                ),
                ("ok.mtl", F::Text("newmtl a\nmap_Kd t.png\n".into())),
            ],
        ),
        (
            "glTF buffer file",
            "b.bin",
            vec!["render", "with.gltf"],
            true,
            1,
            vec![(
                "with.gltf",
                F::Text(gltf(|g| g["buffers"][0]["uri"] = "b.bin".into())),
            )],
        ),
        (
            "glTF image file",
            "t.png",
            vec!["render", "with.gltf"],
            true,
            0,
            vec![(
                "with.gltf",
                F::Text(gltf(|g| {
                    g["images"] = serde_json::json!([{"uri": "t.png"}]);
                    g["textures"] = serde_json::json!([{"source": 0}]);
                    g["materials"] = serde_json::json!([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]);
                    g["meshes"][0]["primitives"][0]["material"] = 0.into();
                })),
            )],
        ),
    ];
    let mut out = Vec::new();
    for (role, file, args, sized, soft, extra) in &roles {
        for (kind, content, needs) in kinds() {
            if kind == "over --max-file-size" && !sized {
                continue;
            }
            let mut files: Vec<(&str, F)> = extra.clone();
            files.extend(needs);
            if let Some(c) = &content {
                files.push((file, c.clone()));
            }
            if kind == "a link loop" {
                files.push(("x.loop", F::Link(file.to_string())));
            }
            let mut a: Vec<String> = args.iter().map(|x| x.replace("FILE", file)).collect();
            if kind == "over --max-file-size" {
                a.extend(s(&["--max-file-size", "1K"]));
            }
            // A fallback role (material library, map_Kd, glTF image) warns and renders;
            // the conformance files are setup errors (2); everything else is an input
            // error (1) naming the file.
            let (mut code, mut says) = (*soft, vec![file.to_string()]);
            if kind == "empty" {
                match *role {
                    // Empty TOML is every key at its default; an empty material library
                    // or baseline holds nothing: valid files.
                    "style file" | "material library" => (code, says) = (0, vec![]),
                    // The suite runs; its one scene has no reference: a failing scene.
                    "conformance baseline" | "conformance flakes" | "conformance skips" => {
                        (code, says) = (1, vec![])
                    }
                    _ => {}
                }
            }
            if *role == "glTF buffer file" && kind == "random bytes" {
                // The bytes are read as vertices: the model names the vertex that is wrong.
                says = vec!["with.gltf".into(), "not finite".into()];
            }
            out.push(Case {
                name: format!("{role}: {kind}"),
                files: files.into_iter().map(|(n, f)| (n.to_owned(), f)).collect(),
                args: a,
                code,
                says,
                writes: Vec::new(),
            });
        }
    }
    out
}

/// Outputs that are (through a name, a link, or a model's own files) an input of the run:
/// refused, naming both, the input untouched.
fn outputs_over_inputs() -> Vec<Case> {
    let model_png = {
        // An OBJ saved under a .png name: the format is read from the content.
        F::Text(OBJ.into())
    };
    vec![
        case("-o is the model (an OBJ named x.png)", vec![("x.png", model_png.clone())], &["render", "x.png", "-o", "x.png"], 2, &["x.png", "model"]),
        case("-o is the model through ./", vec![("x.png", model_png.clone())], &["render", "x.png", "-o", "./x.png"], 2, &["model"]),
        case("-o is the model through a folder's ..", vec![("x.png", model_png.clone()), ("sub", F::Dir)], &["render", "x.png", "-o", "sub/../x.png"], 2, &["model"]),
        case("-o is a link to the model", vec![("m.obj", F::Text(OBJ.into())), ("out.png", F::Link("m.obj".into()))], &["render", "m.obj", "-o", "out.png"], 2, &["m.obj", "model"]),
        case("-o is the texture", vec![("t.png", F::Bytes(png(8, 8)))], &["render", "--texture", "t.png", "-o", "t.png"], 2, &["t.png", "texture"]),
        case("-o is the style file", vec![("s.png", F::Text("name = \"mine\"\n".into()))], &["render", "--style", "s.png", "-o", "s.png"], 2, &["s.png", "style"]),
        case("-o is the camera file", vec![("c.png", F::Text("position = [0, 0, 3]\ntarget = [0, 0, 0]\nup = [0, 1, 0]\nfov = 40.0\nmodel_up = \"+Y\"\n".into()))], &["render", "--camera-file", "c.png", "-o", "c.png"], 2, &["c.png", "camera"]),
        case("-o is the reference", vec![("r.png", F::Bytes(png(16, 16)))], &["render", "--reference", "r.png", "-o", "r.png", "--size", "16x16"], 2, &["r.png", "reference"]),
        case("the heat map is the reference", vec![("r.diff.png", F::Bytes(png(16, 16)))], &["render", "--reference", "r.diff.png", "-o", "r.png", "--size", "16x16"], 2, &["r.diff.png", "reference"]),
        case("--svg is the model", vec![("m.svg", model_png.clone())], &["render", "m.svg", "--svg", "m.svg", "-o", "p.png"], 2, &["m.svg", "model"]),
        case("-o SVG is the model", vec![("m.svg", model_png.clone())], &["render", "m.svg", "-o", "m.svg"], 2, &["m.svg", "model"]),
        case("-o is the model's map_Kd", vec![("m.obj", F::Text(format!("mtllib m.mtl\nusemtl a\n{OBJ}"))), ("m.mtl", F::Text("newmtl a\nmap_Kd t.png\n".into())), ("t.png", F::Bytes(png(8, 8)))], &["render", "m.obj", "-o", "t.png"], 2, &["t.png", "texture"]),
        case("-o is the model's material library", vec![("m.obj", F::Text(format!("mtllib m.png\nusemtl a\n{OBJ}"))), ("m.png", F::Text("newmtl a\nKd 1 0 0\n".into()))], &["render", "m.obj", "-o", "m.png"], 2, &["m.png", "material library"]),
        case("-o is a glTF buffer", vec![("m.gltf", F::Text(gltf(|g| g["buffers"][0]["uri"] = "b.png".into()))), ("b.png", F::Bytes({
            let mut b = Vec::new();
            for c in [0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] { b.extend(c.to_le_bytes()); }
            for i in [0u32, 1, 2] { b.extend(i.to_le_bytes()); }
            b
        }))], &["render", "m.gltf", "-o", "b.png"], 2, &["b.png", "glTF buffer"]),
        case("turntable frame is the model", vec![("t-1.png", model_png.clone())], &["render", "t-1.png", "--turntable", "2", "-o", "t-{frame}.png"], 2, &["t-1.png", "model"]),
        case("{name} output is the model", vec![("a.png", model_png.clone())], &["render", "a.png", "builtin:cube", "-o", "{name}.png"], 2, &["a.png", "model"]),
        case("diff -o is the reference", vec![("a.png", F::Bytes(png(8, 8))), ("b.png", F::Bytes(png(8, 8)))], &["diff", "a.png", "b.png", "-o", "a.png"], 2, &["a.png"]),
        case("diff -o is the test picture", vec![("a.png", F::Bytes(png(8, 8))), ("b.png", F::Bytes(png(8, 8)))], &["diff", "a.png", "b.png", "-o", "b.png"], 2, &["b.png"]),
        case("diff -o is a link to the reference", vec![("a.png", F::Bytes(png(8, 8))), ("b.png", F::Bytes(png(8, 8))), ("h.png", F::Link("a.png".into()))], &["diff", "a.png", "b.png", "-o", "h.png"], 2, &["a.png"]),
        case("conformance --out is a file", vec![("s.toml", F::Text(suite("model = \"builtin:cube\""))), ("out", F::Text("precious".into()))], &["conformance", "s.toml", "--out", "out"], 2, &["--out out", "not a folder"]),
    ]
}

/// A link as the output: the link's target is written, the link stays a link.
fn output_through_link() -> Vec<Case> {
    let mut c = case(
        "-o through a link writes the link's target",
        vec![
            ("real.png", F::Bytes(b"old".to_vec())),
            ("out.png", F::Link("real.png".into())),
        ],
        &["render", "builtin:cube", "-o", "out.png", "--size", "16x16"],
        0,
        &[],
    );
    c.writes = s(&["real.png"]);
    vec![c]
}

/// Inputs whose work or memory has no bound unless toonvk sets one.
fn unbounded_work() -> Vec<Case> {
    let huge = huge_png();
    vec![
        case(
            "glTF nodes sharing children 40 deep",
            vec![("dag.gltf", F::Text(gltf_dag(40)))],
            &["render", "dag.gltf"],
            1,
            &["dag.gltf", "node instances", "--max-instances"],
        ),
        case(
            "glTF nodes sharing children 18 deep (under the limit)",
            vec![("dag.gltf", F::Text(gltf_dag(18)))],
            &["render", "dag.gltf", "--size", "16x16"],
            0,
            &[],
        ),
        case(
            "glTF node that is its own child",
            vec![(
                "c.gltf",
                F::Text(gltf(
                    |g| {
                        g["nodes"] =
                            serde_json::json!([{"children": [1]}, {"children": [0], "mesh": 0}])
                    },
                )),
            )],
            &["render", "c.gltf"],
            1,
            &["c.gltf"],
        ),
        case(
            "20000x20000 PNG as --texture",
            vec![("h.png", F::Bytes(huge.clone()))],
            &["render", "--texture", "h.png"],
            1,
            &["h.png", "20000x20000", "--max-image-pixels"],
        ),
        case(
            "20000x20000 PNG as map_Kd",
            vec![
                ("m.obj", F::Text(format!("mtllib m.mtl\nusemtl a\n{OBJ}"))),
                ("m.mtl", F::Text("newmtl a\nmap_Kd h.png\n".into())),
                ("h.png", F::Bytes(huge.clone())),
            ],
            &["render", "m.obj"],
            0,
            &["h.png", "--max-image-pixels"],
        ),
        case(
            "20000x20000 PNG as a glTF image",
            vec![
                ("h.png", F::Bytes(huge.clone())),
                (
                    "m.gltf",
                    F::Text(gltf(|g| {
                        g["images"] = serde_json::json!([{"uri": "h.png"}]);
                        g["textures"] = serde_json::json!([{"source": 0}]);
                        g["materials"] = serde_json::json!([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]);
                        g["meshes"][0]["primitives"][0]["material"] = 0.into();
                    })),
                ),
            ],
            &["render", "m.gltf"],
            0,
            &["h.png", "--max-image-pixels"],
        ),
        case(
            "20000x20000 PNG to diff",
            vec![("h.png", F::Bytes(huge.clone()))],
            &["diff", "h.png", "h.png"],
            1,
            &["h.png", "--max-image-pixels"],
        ),
        case(
            "20000x20000 PNG as --reference",
            vec![("h.png", F::Bytes(huge.clone()))],
            &["render", "--reference", "h.png"],
            1,
            &["h.png", "--max-image-pixels"],
        ),
        case(
            "an image over a lowered --max-image-pixels",
            vec![("s.png", F::Bytes(png(8, 8)))],
            &["diff", "s.png", "s.png", "--max-image-pixels", "63"],
            1,
            &["s.png", "8x8"],
        ),
        case(
            "an image at --max-image-pixels is decoded",
            vec![("s.png", F::Bytes(png(8, 8)))],
            &["diff", "s.png", "s.png", "--max-image-pixels", "64"],
            0,
            &[],
        ),
        case(
            "a texture over a lowered --max-image-pixels",
            vec![("s.png", F::Bytes(png(8, 8)))],
            &["render", "--texture", "s.png", "--max-image-pixels", "10"],
            1,
            &["s.png", "--max-image-pixels"],
        ),
        {
            let mut c = case(
                "a long GIF turntable is written frame by frame",
                vec![],
                &[
                    "render",
                    "builtin:cube",
                    "--turntable",
                    "60",
                    "--size",
                    "256x256",
                    "-o",
                    "t.gif",
                ],
                0,
                &[],
            );
            c.writes = s(&["t.gif"]);
            c
        },
    ]
}

/// glTF files the reader would misread, assert on or read past the end of.
fn malformed_gltf() -> Vec<Case> {
    let g = |name: &str, edit: &dyn Fn(&mut serde_json::Value), says: &[&str]| {
        case(
            format!("glTF: {name}"),
            vec![("m.gltf", F::Text(gltf(edit)))],
            &["render", "m.gltf"],
            1,
            says,
        )
    };
    vec![
        g(
            "accessor past its buffer view",
            &|j| j["accessors"][0]["byteOffset"] = 24.into(),
            &["m.gltf", "POSITION", "buffer view 0"],
        ),
        g(
            "buffer view longer than its buffer",
            &|j| j["bufferViews"][1]["byteLength"] = 400.into(),
            &["m.gltf", "buffer view 1", "past the end"],
        ),
        g(
            "a count of 4 billion",
            &|j| j["accessors"][0]["count"] = 4_000_000_000u64.into(),
            &["m.gltf", "4000000000 elements"],
        ),
        g(
            "POINTS only",
            &|j| j["meshes"][0]["primitives"][0]["mode"] = 0.into(),
            &["m.gltf", "no faces", "points"],
        ),
        g(
            "FLOAT indices",
            &|j| j["accessors"][1]["componentType"] = 5126.into(),
            &["m.gltf", "indices", "F32"],
        ),
        g(
            "byteStride shorter than an element",
            &|j| j["bufferViews"][0]["byteStride"] = 4.into(),
            &["m.gltf", "byteStride 4"],
        ),
        g(
            "POSITION of unsigned bytes",
            &|j| j["accessors"][0]["componentType"] = 5121.into(),
            &["m.gltf", "POSITION", "U8"],
        ),
        g(
            "POSITION of VEC2",
            &|j| j["accessors"][0]["type"] = "VEC2".into(),
            &["m.gltf", "POSITION"],
        ),
        g(
            "index past the vertices",
            &|j| {
                j["buffers"][0]["uri"] = {
                    use base64::Engine;
                    let mut b = Vec::new();
                    for c in [0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
                        b.extend(c.to_le_bytes());
                    }
                    for i in [0u32, 1, 7] {
                        b.extend(i.to_le_bytes());
                    }
                    format!(
                        "data:application/octet-stream;base64,{}",
                        base64::engine::general_purpose::STANDARD.encode(&b)
                    )
                    .into()
                }
            },
            &["m.gltf", "index 7"],
        ),
        g(
            "a buffer outside the folder, and no faces",
            &|j| {
                j["buffers"][0]["uri"] = "../../../../etc/hostname".into();
                j["buffers"][0]["byteLength"] = 1.into();
            },
            &["m.gltf", "outside the model's folder"],
        ),
        g(
            "NORMAL of the wrong type",
            &|j| {
                j["accessors"].as_array_mut().unwrap().push(serde_json::json!({"bufferView": 1, "componentType": 5125, "count": 3, "type": "SCALAR"}));
                j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2.into();
            },
            &["m.gltf", "NORMAL"],
        ),
        g(
            "an accessor with no view",
            &|j| {
                j["accessors"][1]
                    .as_object_mut()
                    .unwrap()
                    .remove("bufferView");
            },
            &["m.gltf", "accessors[1].bufferView"],
        ),
    ]
}

/// Files that used to be accepted wrongly or refused wrongly.
fn acceptance() -> Vec<Case> {
    vec![
        case("binary STL whose header begins with solid", vec![("m.stl", F::Bytes(stl_binary(b"solid exported by a CAD tool")))], &["render", "m.stl", "--size", "16x16"], 0, &[]),
        case("binary STL with a plain header", vec![("m.stl", F::Bytes(stl_binary(b"binary")))], &["render", "m.stl", "--size", "16x16"], 0, &[]),
        case("ASCII STL", vec![("m.stl", F::Text(STL_ASCII.into()))], &["render", "m.stl", "--size", "16x16"], 0, &[]),
        case("ASCII PLY with one vertex line too many", vec![("m.ply", F::Text(ply_ascii(true)))], &["render", "m.ply"], 1, &["m.ply:14", "one too many"]),
        case("ASCII PLY as declared", vec![("m.ply", F::Text(ply_ascii(false)))], &["render", "m.ply", "--size", "16x16"], 0, &[]),
        case("camera file: position on the target", vec![("c.toml", F::Text("position = [0, 0, 1]\ntarget = [0, 0, 1]\nup = [0, 1, 0]\nfov = 40.0\nmodel_up = \"+Y\"\n".into()))], &["render", "--camera-file", "c.toml"], 1, &["c.toml", "position", "target"]),
        case("camera file: zero up", vec![("c.toml", F::Text("position = [0, 0, 3]\ntarget = [0, 0, 0]\nup = [0, 0, 0]\nfov = 40.0\nmodel_up = \"+Y\"\n".into()))], &["render", "--camera-file", "c.toml"], 1, &["c.toml", "up must not be zero"]),
        case("camera file: up along the sight line", vec![("c.toml", F::Text("position = [0, 0, 3]\ntarget = [0, 0, 0]\nup = [0, 0, 1]\nfov = 40.0\nmodel_up = \"+Y\"\n".into()))], &["render", "--camera-file", "c.toml"], 1, &["c.toml", "up", "line of sight"]),
        case("camera file: a string for a vector", vec![("c.toml", F::Text("position = [0, 0, 3]\ntarget = \"x\"\nup = [0, 1, 0]\nfov = 40.0\nmodel_up = \"+Y\"\n".into()))], &["render", "--camera-file", "c.toml"], 1, &["c.toml:2", "key `target`"]),
        case("camera file: fov a string", vec![("c.toml", F::Text("position = [0, 0, 3]\ntarget = [0, 0, 0]\nup = [0, 1, 0]\nfov = \"wide\"\nmodel_up = \"+Y\"\n".into()))], &["render", "--camera-file", "c.toml"], 1, &["c.toml:4", "key `fov`"]),
    ]
}

/// The documented exit codes: usage 2, input 1, unexpected results 1, validation 3.
fn exit_codes() -> Vec<Case> {
    let ok = ("s.toml", F::Text(suite("model = \"builtin:cube\"")));
    vec![
        case(
            "-o x.bmp",
            vec![],
            &["render", "-o", "x.bmp"],
            2,
            &["x.bmp", ".bmp"],
        ),
        case(
            "-o into a missing folder",
            vec![],
            &["render", "-o", "no/x.png"],
            2,
            &["no/x.png"],
        ),
        case(
            "diff -o heat.jpg",
            vec![("a.png", F::Bytes(png(8, 8)))],
            &["diff", "a.png", "a.png", "-o", "heat.jpg"],
            2,
            &["heat.jpg"],
        ),
        case(
            "--outline-width -1",
            vec![],
            &["render", "--outline-width", "-1"],
            2,
            &["--outline-width", "-1", "0 to 255"],
        ),
        case(
            "--line-width -3",
            vec![],
            &["render", "--line-width", "-3"],
            2,
            &["--line-width", "-3"],
        ),
        case(
            "--bands -2",
            vec![],
            &["render", "--bands", "-2"],
            2,
            &["--bands"],
        ),
        case(
            "--fov -10",
            vec![],
            &["render", "--fov", "-10"],
            2,
            &["--fov"],
        ),
        case(
            "--turntable 0",
            vec![],
            &["render", "--turntable", "0", "-o", "t.gif"],
            2,
            &["--turntable"],
        ),
        case(
            "conformance: a bad baseline line",
            vec![ok.clone(), ("f.txt", F::Text("h.a Fail\n".into()))],
            &[
                "conformance",
                "s.toml",
                "--out",
                "out",
                "--baseline",
                "f.txt",
            ],
            2,
            &["f.txt:1"],
        ),
        case(
            "conformance: an unknown baseline status",
            vec![ok.clone(), ("f.txt", F::Text("h.a,Broken\n".into()))],
            &[
                "conformance",
                "s.toml",
                "--out",
                "out",
                "--baseline",
                "f.txt",
            ],
            2,
            &["f.txt:1", "Broken"],
        ),
        case(
            "conformance: an invalid flakes regex",
            vec![ok.clone(), ("fl.txt", F::Text("h.(a\n".into()))],
            &[
                "conformance",
                "s.toml",
                "--out",
                "out",
                "--flakes",
                "fl.txt",
            ],
            2,
            &["fl.txt:1", "regular expression"],
        ),
        case(
            "conformance: an invalid skips regex",
            vec![ok.clone(), ("sk.txt", F::Text("# skip\n[z-a]\n".into()))],
            &["conformance", "s.toml", "--out", "out", "--skips", "sk.txt"],
            2,
            &["sk.txt:2"],
        ),
        case(
            "conformance: a missing --baseline file",
            vec![ok.clone()],
            &[
                "conformance",
                "s.toml",
                "--out",
                "out",
                "--baseline",
                "none.txt",
            ],
            2,
            &["none.txt"],
        ),
        case(
            "conformance: a FIFO as baseline",
            vec![ok.clone(), ("f.txt", F::Fifo)],
            &[
                "conformance",
                "s.toml",
                "--out",
                "out",
                "--baseline",
                "f.txt",
            ],
            2,
            &["f.txt", "FIFO"],
        ),
        case(
            "conformance: a missing model",
            vec![("s.toml", F::Text(suite("model = \"gone.obj\"")))],
            &["conformance", "s.toml", "--out", "out"],
            2,
            &["gone.obj"],
        ),
        case(
            "conformance: size 0",
            vec![(
                "s.toml",
                F::Text(suite("model = \"builtin:cube\"\nsize = [0, 10]")),
            )],
            &["conformance", "s.toml", "--out", "out"],
            2,
            &["size 0x10"],
        ),
        case(
            "conformance: flip_mean nan",
            vec![(
                "s.toml",
                F::Text(suite("model = \"builtin:cube\"\nflip_mean = nan")),
            )],
            &["conformance", "s.toml", "--out", "out"],
            2,
            &["flip_mean"],
        ),
        case(
            "conformance: flip_p99 above 1",
            vec![(
                "s.toml",
                F::Text(suite("model = \"builtin:cube\"\nflip_p99 = 2.0")),
            )],
            &["conformance", "s.toml", "--out", "out"],
            2,
            &["flip_p99"],
        ),
        case(
            "conformance: an unknown key",
            vec![(
                "s.toml",
                F::Text(suite("model = \"builtin:cube\"\nlevel = 1")),
            )],
            &["conformance", "s.toml", "--out", "out"],
            2,
            &["s.toml:6", "level"],
        ),
        case(
            "conformance: a scene without references fails (exit 1)",
            vec![ok.clone()],
            &["conformance", "s.toml", "--out", "out"],
            1,
            &[],
        ),
        case(
            "conformance: --set of an unknown key",
            vec![ok],
            &[
                "conformance",
                "s.toml",
                "--out",
                "out",
                "--set",
                "bands.cout=3",
            ],
            2,
            &["bands.cout"],
        ),
    ]
}

/// A run that fails writes nothing: no picture of an earlier model, no picture before a
/// missing reference, no blank SVG without a word.
fn outputs_after_errors() -> Vec<Case> {
    vec![
        case(
            "a missing --reference writes no picture",
            vec![],
            &["render", "--reference", "missing.png", "-o", "out.png"],
            1,
            &["missing.png"],
        ),
        case(
            "a bad second model leaves no first picture",
            vec![("bad.obj", F::Text("v 0 0 0\nf 1 2 3\n".into()))],
            &["render", "builtin:cube", "bad.obj", "-o", "{name}.png"],
            1,
            &["bad.obj"],
        ),
        case(
            "a bad last turntable frame's model",
            vec![("bad.obj", F::Text("v nan 0 0\n".into()))],
            &[
                "render",
                "bad.obj",
                "--turntable",
                "3",
                "-o",
                "t-{frame}.png",
            ],
            1,
            &["bad.obj"],
        ),
        case(
            "an SVG with nothing to draw says so",
            vec![],
            &[
                "render",
                "builtin:cube",
                "--no-outline",
                "-o",
                "e.svg",
                "--size",
                "16x16",
            ],
            0,
            &["no lines"],
        ),
        {
            let mut c = case(
                "a reference above the threshold still writes the picture and its heat map",
                vec![("r.png", F::Bytes(png(16, 16)))],
                &[
                    "render",
                    "--reference",
                    "r.png",
                    "-o",
                    "out.png",
                    "--size",
                    "16x16",
                ],
                1,
                &["FLIP mean", "above the threshold"],
            );
            c.writes = s(&["out.png", "out.diff.png"]);
            c
        },
    ]
}

/// Several files as one scene.
fn scenes() -> Vec<Case> {
    let mut files = Vec::new();
    let parts = [
        ("body", [0.0, 0.6, 0.0], [2.0, 0.5, 1.0]),
        ("wheel0", [-1.3, 0.2, 1.05], [0.35, 0.35, 0.1]),
        ("wheel1", [1.3, 0.2, 1.05], [0.35, 0.35, 0.1]),
        ("wheel2", [-1.3, 0.2, -1.05], [0.35, 0.35, 0.1]),
        ("wheel3", [1.3, 0.2, -1.05], [0.35, 0.35, 0.1]),
    ];
    let mut names = Vec::new();
    for (n, c, h) in parts {
        let obj = format!("mtllib {n}.mtl\n{}", box_obj(n, c, h, 0));
        let mtl = format!("newmtl {n}\nKd 0.8 0.2 0.1\n");
        files.push((format!("{n}.obj"), F::Text(obj)));
        files.push((format!("{n}.mtl"), F::Text(mtl)));
        names.push(format!("{n}.obj"));
    }
    let mut args = vec!["render".to_owned()];
    args.extend(names.iter().cloned());
    args.extend(s(&["--scene", "-o", "car.png", "--size", "64x48"]));
    let mut one = Case {
        name: "five parts as one scene".into(),
        files: files.clone(),
        args,
        code: 0,
        says: Vec::new(),
        writes: s(&["car.png"]),
    };
    one.says.clear();
    let mut bad = Case {
        name: "a scene with a broken part writes nothing".into(),
        files,
        args: s(&[
            "render",
            "body.obj",
            "wheel0.obj",
            "broken.obj",
            "--scene",
            "-o",
            "car.png",
        ]),
        code: 1,
        says: s(&["broken.obj"]),
        writes: Vec::new(),
    };
    bad.files
        .push(("broken.obj".into(), F::Text("f 1 2 3\n".into())));
    vec![one, bad]
}

fn cases() -> Vec<Case> {
    let mut v = input_roles();
    v.extend(outputs_over_inputs());
    v.extend(output_through_link());
    v.extend(unbounded_work());
    v.extend(malformed_gltf());
    v.extend(acceptance());
    v.extend(exit_codes());
    v.extend(outputs_after_errors());
    v.extend(scenes());
    v
}

// ---- the harness ------------------------------------------------------------------------

fn make(dir: &Path, name: &str, f: &F) {
    let p = dir.join(name);
    match f {
        F::Text(t) => std::fs::write(&p, t).unwrap(),
        F::Bytes(b) => std::fs::write(&p, b).unwrap(),
        F::Dir => std::fs::create_dir_all(&p).unwrap(),
        F::Fifo => {
            assert!(Command::new("mkfifo").arg(&p).status().unwrap().success());
        }
        F::Link(to) => std::os::unix::fs::symlink(to, &p).unwrap(),
    }
}

/// Every entry of the folder: regular files by content, links by target, others by kind.
fn snapshot(dir: &Path) -> BTreeMap<String, String> {
    let mut m = BTreeMap::new();
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let meta = std::fs::symlink_metadata(e.path()).unwrap();
        let what = if meta.file_type().is_symlink() {
            format!(
                "link to {}",
                std::fs::read_link(e.path()).unwrap().display()
            )
        } else if meta.is_file() {
            let bytes = std::fs::read(e.path()).unwrap();
            format!("{} bytes, {:x}", bytes.len(), fnv(&bytes))
        } else {
            format!("{:?}", meta.file_type())
        };
        m.insert(name, what);
    }
    m
}

fn fnv(b: &[u8]) -> u64 {
    b.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &x| {
        (h ^ x as u64).wrapping_mul(0x100_0000_01b3)
    })
}

/// The output a render writes by default, kept precious in every case that does not
/// expect it to be written.
const PRECIOUS: &str = "toon.png";

fn run(root: &Path, k: usize, c: &Case) -> Result<(), String> {
    let dir = root.join(format!("{k:03}"));
    std::fs::create_dir_all(&dir).unwrap();
    for (n, f) in &c.files {
        make(&dir, n, f);
    }
    // An existing default output: a failed run must leave it alone.
    let default_out = c.args[0] == "render" && !c.args.iter().any(|a| a == "-o");
    if default_out && c.code != 0 {
        std::fs::write(dir.join(PRECIOUS), "an earlier picture").unwrap();
    }
    let before = snapshot(&dir);
    let log = dir.join("..").join(format!("{k:03}.stderr"));
    let mut cmd = Command::new("prlimit");
    cmd.arg(format!("--as={ADDRESS_LIMIT}"))
        .arg(env!("CARGO_BIN_EXE_toonvk"))
        .args(&c.args)
        .args(
            if c.args[0] == "render" && !c.args.iter().any(|a| a == "--size") {
                vec!["--size", "32x32"]
            } else {
                vec![]
            },
        )
        .current_dir(&dir);
    let status = run_case(cmd, &log, DEADLINE)?;
    let err = std::fs::read_to_string(&log).unwrap_or_default();
    let fail = |why: String| {
        Err(format!(
            "{why}\n    args: {:?}\n    stderr: {}",
            c.args,
            err.trim()
        ))
    };
    if err.contains("panicked") || status.code() == Some(101) {
        return fail("panicked".into());
    }
    if status.code() != Some(c.code) {
        return fail(format!("exit {:?}, expected {}", status.code(), c.code));
    }
    let errors: Vec<&str> = err.lines().filter(|l| l.starts_with("error:")).collect();
    if c.code != 0
        && errors.len() != 1
        && !(c.code == 1 && c.args[0] == "conformance" && errors.is_empty())
    {
        return fail(format!("{} error lines, expected one", errors.len()));
    }
    let text = if c.code != 0 && !errors.is_empty() {
        errors[0].to_owned()
    } else {
        err.clone()
    };
    for needle in &c.says {
        if !text.contains(needle.as_str()) {
            return fail(format!("the message does not say '{needle}'"));
        }
    }
    // Nothing changed but what a successful run writes.
    let after = snapshot(&dir);
    for (name, was) in &before {
        let now = after.get(name);
        if now != Some(was) && !c.writes.contains(name) {
            return fail(format!("{name} changed: {was} -> {now:?}"));
        }
    }
    for (name, what) in &after {
        if before.contains_key(name) {
            continue;
        }
        if name.ends_with(".tmp") {
            return fail(format!("left the temporary file {name}"));
        }
        let expected = c.writes.contains(name)
            || (c.code == 0 && c.args[0] == "render")
            || c.args[0] == "conformance" && name == "out";
        if !expected {
            return fail(format!("a failed run left {name} ({what})"));
        }
    }
    for w in &c.writes {
        let p = dir.join(w);
        let bytes = std::fs::read(&p).map_err(|e| format!("{w}: {e}"))?;
        if (w.ends_with(".png") || w.ends_with(".gif")) && image::load_from_memory(&bytes).is_err()
        {
            return fail(format!("{w} is not a whole picture"));
        }
    }
    Ok(())
}

#[test]
fn three_hundred_hostile_cases_destroy_nothing_and_say_what_is_wrong() {
    let root = std::env::temp_dir().join(format!("toonvk-hostile-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(&root).unwrap();
    let cases = cases();
    assert!(cases.len() >= 300, "{} cases", cases.len());
    // Two at a time (the machines have two cores).
    let next = std::sync::atomic::AtomicUsize::new(0);
    let failures = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(c) = cases.get(k) else { break };
                if let Err(e) = run(&root, k, c) {
                    failures
                        .lock()
                        .unwrap()
                        .push(format!("case {k:03} '{}': {e}", c.name));
                }
            });
        }
    });
    let mut failures = failures.into_inner().unwrap();
    failures.sort();
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn the_matrix_counts_what_it_covers() {
    let cases = cases();
    let prefixes: std::collections::BTreeSet<&str> = cases
        .iter()
        .map(|c| c.name.split(':').next().unwrap())
        .collect();
    // Every input role is crossed with every way a file can be wrong.
    assert!(prefixes.len() >= 20 + 40, "{prefixes:?}");
    let _ = PathBuf::new();
}
