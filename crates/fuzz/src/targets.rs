//! The targets: how an input is made and what is run on it (the second round's are in
//! [`crate::graphs`]).

use std::path::Path;
use std::sync::OnceLock;

use arbitrary::Unstructured;

use crate::gen::{MtlStmt, ObjStmt, Setting};
use crate::rng::Rng;

/// One input: the files it consists of (extension, bytes); for `style`, a `sets` file holds
/// the `--set` overrides, one per line.
#[derive(Clone, Debug)]
pub struct Input {
    /// (extension, contents).
    pub files: Vec<(String, Vec<u8>)>,
}

impl Input {
    fn get(&self, ext: &str) -> &[u8] {
        self.files
            .iter()
            .find(|(e, _)| e == ext)
            .map(|(_, b)| b.as_slice())
            .unwrap_or(&[])
    }
}

/// The files of a corpus folder, by name.
pub fn corpus(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_file())
        .filter_map(|e| {
            Some((
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).ok()?,
            ))
        })
        .collect();
    out.sort();
    out
}

/// The fixed files inputs refer to: a texture, garbage, a FIFO, a folder.
pub fn prepare(work: &Path) {
    let png = toonvk::RgbaImage {
        width: 2,
        height: 2,
        pixels: vec![200; 16],
    };
    png.save_png(&work.join("t.png")).expect("texture");
    std::fs::write(work.join("garbage.bin"), [0u8, 159, 146, 150, 1, 2, 3]).expect("garbage");
    let _ = std::fs::create_dir_all(work.join("dir"));
    let fifo = work.join("fifo");
    if !fifo.exists() {
        let _ = std::process::Command::new("mkfifo").arg(&fifo).status();
    }
}

/// Applies one of a few byte-level mutations.
fn mutate(rng: &mut Rng, mut bytes: Vec<u8>, other: &[u8]) -> Vec<u8> {
    for _ in 0..1 + rng.below(4) {
        let n = bytes.len().max(1);
        match rng.below(7) {
            0 if !bytes.is_empty() => {
                let i = rng.below(n);
                bytes[i] ^= 1 << rng.below(8);
            }
            1 if !bytes.is_empty() => {
                let a = rng.below(n);
                let b = (a + rng.below(64)).min(bytes.len());
                bytes.drain(a..b);
            }
            2 => {
                let at = rng.below(n + 1).min(bytes.len());
                let k = rng.below(16);
                let junk = rng.bytes(k);
                bytes.splice(at..at, junk);
            }
            3 if !bytes.is_empty() => {
                // Repeat a slice (long lines, many faces).
                let a = rng.below(n);
                let b = (a + rng.below(256)).min(bytes.len());
                let piece = bytes[a..b].to_vec();
                for _ in 0..rng.below(64) {
                    bytes.splice(a..a, piece.iter().copied());
                }
            }
            4 if !other.is_empty() => {
                // Splice in part of another corpus file.
                let a = rng.below(other.len());
                let b = (a + rng.below(512)).min(other.len());
                let at = rng.below(n + 1).min(bytes.len());
                bytes.splice(at..at, other[a..b].iter().copied());
            }
            5 => bytes.truncate(rng.below(n + 1)),
            _ => {
                let i = rng.below(n + 1).min(bytes.len());
                let special: &[&[u8]] = &[
                    b"nan",
                    b"1e39",
                    b"-1",
                    b"0",
                    b"/",
                    b"\\\n",
                    b"\xef\xbb\xbf",
                    b"\xe9",
                    b"\0",
                    b"\r\n",
                    b"#",
                ];
                let s = special[rng.below(special.len())];
                bytes.splice(i..i, s.iter().copied());
            }
        }
    }
    bytes
}

/// Structured statements from random bytes.
fn statements<T: for<'a> arbitrary::Arbitrary<'a>>(rng: &mut Rng) -> Vec<T> {
    let n = 16 + rng.below(2048);
    let raw = rng.bytes(n);
    Unstructured::new(&raw).arbitrary().unwrap_or_default()
}

/// A valid start that faces can refer to (a unit square), so generated faces reach the
/// later stages (normals, curvature) instead of stopping at an index error.
const PREFIX: &[u8] = b"mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nvt 0 0\nvt 1 1\nvn 0 0 1\n";

fn pick<'a>(rng: &mut Rng, corpus: &'a [(String, Vec<u8>)], ext: &str) -> &'a [u8] {
    let of: Vec<&(String, Vec<u8>)> = corpus.iter().filter(|(n, _)| n.ends_with(ext)).collect();
    if of.is_empty() {
        return &[];
    }
    &of[rng.below(of.len())].1
}

/// Makes one input for `target`.
pub fn make(target: &str, rng: &mut Rng, corpus: &[(String, Vec<u8>)]) -> Input {
    let generated = corpus.is_empty() || rng.below(2) == 0;
    let files = match target {
        "obj" => {
            let (obj, mtl) = if generated {
                let mut obj = if rng.below(4) > 0 {
                    PREFIX.to_vec()
                } else {
                    Vec::new()
                };
                for s in statements::<ObjStmt>(rng) {
                    s.write(&mut obj);
                }
                let mut mtl = Vec::new();
                for s in statements::<MtlStmt>(rng) {
                    s.write(&mut mtl);
                }
                (obj, mtl)
            } else {
                let other = pick(rng, corpus, ".obj").to_vec();
                let obj = {
                    let seed = pick(rng, corpus, ".obj").to_vec();
                    mutate(rng, seed, &other)
                };
                let mtl = {
                    let seed = pick(rng, corpus, ".mtl").to_vec();
                    mutate(rng, seed, &other)
                };
                (obj, mtl)
            };
            vec![("obj".into(), obj), ("mtl".into(), mtl)]
        }
        "style" => {
            let keys = style_keys();
            let words = words();
            let mut toml = Vec::new();
            let mut sets = Vec::new();
            if generated {
                for s in statements::<Setting>(rng) {
                    let key = keys
                        .get(s.key as usize)
                        .map(String::as_str)
                        .unwrap_or("shading.nonsense");
                    let line = format!("{key} = {}", s.value.text(&words, 0));
                    if s.as_set {
                        sets.extend_from_slice(
                            format!("{}\n", line.replacen(" = ", "=", 1)).as_bytes(),
                        );
                    } else {
                        toml.extend_from_slice(format!("{line}\n").as_bytes());
                    }
                }
            } else {
                let other = pick(rng, corpus, ".toml").to_vec();
                toml = {
                    let seed = pick(rng, corpus, ".toml").to_vec();
                    mutate(rng, seed, &other)
                };
            }
            vec![("toml".into(), toml), ("sets".into(), sets)]
        }
        "model" => {
            // A corpus file of one format (PLY, STL, glTF, GLB) mutated, sometimes spliced
            // with another format's bytes; or a format's header with random bytes after it.
            let (name, seed) = &corpus[rng.below(corpus.len())];
            let ext = name.rsplit('.').next().unwrap_or("ply").to_owned();
            let bytes = if generated {
                let heads: &[&[u8]] = &[
                    b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n",
                    b"ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\nelement face 1\nproperty list uint uint vertex_index\nend_header\n",
                    b"solid x\nfacet normal 0 0 1\nouter loop\n",
                    b"glTF\x02\0\0\0",
                ];
                let mut b = heads[rng.below(heads.len())].to_vec();
                let n = rng.below(200);
                b.extend(rng.bytes(n));
                b
            } else {
                let other = &corpus[rng.below(corpus.len())].1;
                mutate(rng, seed.clone(), other)
            };
            vec![(ext, bytes)]
        }
        "gltf-graph" => {
            let bytes = if generated {
                crate::graphs::gltf_document(rng)
            } else {
                let other = pick(rng, corpus, ".gltf").to_vec();
                let seed = pick(rng, corpus, ".gltf").to_vec();
                mutate(rng, seed, &other)
            };
            vec![("gltf".into(), bytes)]
        }
        "png-header" => vec![("png".into(), crate::graphs::png_file(rng, corpus))],
        "suite" => crate::graphs::suite_files(rng, corpus),
        _ => {
            let bytes = if generated {
                // A PNG signature and chunks with random lengths, types and data.
                let mut b = b"\x89PNG\r\n\x1a\n".to_vec();
                for _ in 0..rng.below(6) {
                    let len = rng.below(64);
                    b.extend_from_slice(&(len as u32).to_be_bytes());
                    let types: &[&[u8]] = &[
                        b"IHDR", b"IDAT", b"PLTE", b"tRNS", b"IEND", b"acTL", b"fcTL",
                    ];
                    b.extend_from_slice(types[rng.below(types.len())]);
                    b.extend(rng.bytes(len + 4));
                }
                b
            } else {
                let other = pick(rng, corpus, ".png").to_vec();
                {
                    let seed = pick(rng, corpus, ".png").to_vec();
                    mutate(rng, seed, &other)
                }
            };
            vec![("png".into(), bytes)]
        }
    };
    Input { files }
}

/// Every dotted key of the default style (`shading.model`, `lighting.lights` …).
fn style_keys() -> &'static Vec<String> {
    static KEYS: OnceLock<Vec<String>> = OnceLock::new();
    KEYS.get_or_init(|| {
        let text = toml::to_string(&toonvk::Style::default()).expect("style serialises");
        let mut section = String::new();
        let mut out = Vec::new();
        for line in text.lines() {
            let line = line.trim();
            if let Some(s) = line.strip_prefix("[[").and_then(|s| s.strip_suffix("]]")) {
                out.push(s.to_owned());
                section = format!("{s}[0]");
            } else if let Some(s) = line.strip_prefix('[').and_then(|s| s.strip_suffix(']')) {
                section = s.to_owned();
            } else if let Some((k, _)) = line.split_once('=') {
                let k = k.trim();
                out.push(if section.is_empty() {
                    k.to_owned()
                } else {
                    format!("{section}.{k}")
                });
            }
        }
        out.retain(|k| !k.contains("[0]"));
        out.sort();
        out.dedup();
        out
    })
}

/// Words style values use: enum variants, style names.
fn words() -> Vec<&'static str> {
    let mut w = vec![
        "phong",
        "gooch",
        "tf2",
        "mtoon",
        "unlit",
        "smooth",
        "flat",
        "kmeans",
        "median-cut",
        "list",
        "none",
        "lines",
        "hull",
        "px",
        "world",
        "band",
        "segments",
        "report",
        "quantized",
        "",
    ];
    w.extend_from_slice(toonvk::style::BUILTIN_STYLES);
    w
}

/// `obj`: the OBJ and MTL through the loader, then normals, curvature and adjacency.
pub fn obj(input: &Input, work: &Path) {
    let model = work.join("model.obj");
    std::fs::write(&model, input.get("obj")).expect("write");
    std::fs::write(work.join("m.mtl"), input.get("mtl")).expect("write");
    let options = fuzz_options();
    if let Ok(loaded) = mesh::obj::load(&model, &options) {
        accepted(&loaded.mesh);
    }
}

/// The limits the model targets load with: small enough that an input cannot take long.
fn fuzz_options() -> mesh::LoadOptions {
    mesh::LoadOptions {
        limits: mesh::Limits {
            file_bytes: 4 << 20,
            polygon_vertices: 4096,
            triangles: 1_000_000,
            node_instances: 100_000,
        },
        ..Default::default()
    }
}

/// What a mesh that loaded must be: finite, indices in range; then the processing the
/// renderer does on it (curvature, adjacency) must not panic.
fn accepted(m: &mesh::Mesh) {
    assert!(
        m.vertices
            .iter()
            .all(|v| v.position.iter().chain(&v.normal).all(|x| x.is_finite())),
        "non-finite vertex accepted"
    );
    assert!(
        m.indices.iter().all(|&i| (i as usize) < m.vertices.len()),
        "index past the vertices"
    );
    let _ = toonvk::gpu_mesh::surface_stream(m);
    let _ = toonvk::gpu_mesh::face_adjacency(m);
}

/// `model`: a PLY, STL, glTF or GLB file through format detection and its reader, then
/// normals, curvature and adjacency: the third-party readers must not panic or hang.
pub fn model(input: &Input, work: &Path) {
    let (ext, bytes) = &input.files[0];
    let model = work.join(format!("model.{ext}"));
    std::fs::write(&model, bytes).expect("write");
    let options = fuzz_options();
    if let Ok(loaded) = mesh::load_file(&model, &options) {
        accepted(&loaded.mesh);
    }
}

/// `style`: the TOML file, then each `--set`, the files it names, and validation.
pub fn style(input: &Input, work: &Path) {
    let path = work.join("s.toml");
    std::fs::write(&path, input.get("toml")).expect("write");
    let Ok(mut style) = toonvk::load_style(&path.to_string_lossy()) else {
        return;
    };
    for set in String::from_utf8_lossy(input.get("sets")).lines() {
        if let Ok(s) = toonvk::style::apply_set(&style, set) {
            style = s;
        }
    }
    if toonvk::style_files::resolve_files(&mut style).is_ok() && style.validate().is_ok() {
        for l in &style.lighting.lights {
            assert!(
                l.as_vec4().iter().all(|x| x.is_finite()),
                "a valid style gave a non-finite light"
            );
        }
    }
}

/// `image`: the file as a texture, and scaled down as an oversized one would be.
pub fn image(input: &Input, work: &Path) {
    let path = work.join("i.png");
    std::fs::write(&path, input.get("png")).expect("write");
    if let Ok(img) = toonvk::images::load_image(&path) {
        assert_eq!(img.pixels.len(), (img.width * img.height * 4) as usize);
        if img.width * img.height <= 1 << 20 {
            let small = img.fit((img.width.max(img.height) / 3).max(1));
            assert_eq!(
                small.pixels.len(),
                (small.width * small.height * 4) as usize
            );
        }
    }
}
