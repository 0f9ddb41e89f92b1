//! One model written in every format toonvk reads (OBJ, PLY ASCII and binary, STL ASCII and
//! binary, glTF with a `data:` buffer and a node transform, GLB) renders the picture of the
//! OBJ (FLIP mean below 0.01, the issue's bound); a texture reaches the picture the same
//! way from an MTL, a PLY `TextureFile` comment, a glTF image file and an image inside a
//! GLB. A Z-up copy with `--up +Z` renders the Y-up picture. Files made by another program
//! (assimp, when installed) load too.

mod common;

use std::fmt::Write as _;
use std::path::Path;

use base64::Engine;
use common::{assert_similar, ok, temp_dir, toonvk};
use mesh::Mesh;

/// The issue's bound on FLIP mean between formats.
const SAME_PICTURE: f32 = 0.01;

fn model() -> Mesh {
    Mesh::load("builtin:blob:6000").unwrap()
}

fn obj(m: &Mesh, mtl: Option<&str>) -> String {
    let mut s = String::new();
    if let Some(lib) = mtl {
        writeln!(s, "mtllib {lib}\nusemtl skin").unwrap();
    }
    for v in &m.vertices {
        let [x, y, z] = v.position;
        let [a, b, c] = v.normal;
        writeln!(
            s,
            "v {x} {y} {z}\nvn {a} {b} {c}\nvt {} {}",
            v.uvw[0], v.uvw[1]
        )
        .unwrap();
    }
    for t in m.indices.chunks(3) {
        let [a, b, c] = [t[0] + 1, t[1] + 1, t[2] + 1];
        writeln!(s, "f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}").unwrap();
    }
    s
}

fn ply(m: &Mesh, binary: bool, texture: Option<&str>) -> Vec<u8> {
    let mut h = format!(
        "ply\nformat {} 1.0\ncomment written by toonvk's tests\n",
        if binary {
            "binary_little_endian"
        } else {
            "ascii"
        }
    );
    if let Some(t) = texture {
        writeln!(h, "comment TextureFile {t}").unwrap();
    }
    write!(
        h,
        "element vertex {}\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty float u\nproperty float v\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
        m.vertices.len(),
        m.triangle_count()
    )
    .unwrap();
    let mut out = h.into_bytes();
    for v in &m.vertices {
        let f = [
            v.position[0],
            v.position[1],
            v.position[2],
            v.normal[0],
            v.normal[1],
            v.normal[2],
            v.uvw[0],
            v.uvw[1],
        ];
        if binary {
            f.iter().for_each(|x| out.extend(x.to_le_bytes()));
        } else {
            let line: Vec<String> = f.iter().map(|x| x.to_string()).collect();
            out.extend(format!("{}\n", line.join(" ")).bytes());
        }
    }
    for t in m.indices.chunks(3) {
        if binary {
            out.push(3);
            t.iter().for_each(|&i| out.extend((i as i32).to_le_bytes()));
        } else {
            out.extend(format!("3 {} {} {}\n", t[0], t[1], t[2]).bytes());
        }
    }
    out
}

fn stl(m: &Mesh, binary: bool) -> Vec<u8> {
    let p = |i: u32| m.vertices[i as usize].position;
    if binary {
        let mut out = vec![0u8; 80];
        out.extend((m.triangle_count() as u32).to_le_bytes());
        for t in m.indices.chunks(3) {
            // Facet normals left zero, as many exporters do: toonvk computes its own.
            out.extend([0u8; 12]);
            for &i in t {
                p(i).iter().for_each(|x| out.extend(x.to_le_bytes()));
            }
            out.extend([0u8; 2]);
        }
        out
    } else {
        let mut s = String::from("solid blob\n");
        for t in m.indices.chunks(3) {
            s += "facet normal 0 0 0\nouter loop\n";
            for &i in t {
                let [x, y, z] = p(i);
                writeln!(s, "vertex {x} {y} {z}").unwrap();
            }
            s += "endloop\nendfacet\n";
        }
        s += "endsolid blob\n";
        s.into_bytes()
    }
}

/// glTF JSON and its one buffer: positions, normals, texture coordinates (v flipped: glTF's
/// origin is the top of the image), indices. `transform` puts the mesh under a node that
/// scales by 3 and moves it (the fitted camera frames the same picture). `image` is the
/// base colour texture: a URI, or the bytes (placed in the buffer: GLB).
fn gltf(m: &Mesh, transform: bool, image: Option<Result<&str, &[u8]>>) -> (String, Vec<u8>) {
    let mut buf = Vec::new();
    for v in &m.vertices {
        v.position.iter().for_each(|x| buf.extend(x.to_le_bytes()));
    }
    let normals = buf.len();
    for v in &m.vertices {
        v.normal.iter().for_each(|x| buf.extend(x.to_le_bytes()));
    }
    let uvs = buf.len();
    for v in &m.vertices {
        buf.extend(v.uvw[0].to_le_bytes());
        buf.extend((1.0 - v.uvw[1]).to_le_bytes());
    }
    let indices = buf.len();
    m.indices.iter().for_each(|i| buf.extend(i.to_le_bytes()));
    let image_at = buf.len();
    let n = m.vertices.len();
    let (lo, hi) = (m.bounds.min, m.bounds.max);
    let mut views = vec![
        format!(r#"{{"buffer":0,"byteOffset":0,"byteLength":{normals}}}"#),
        format!(
            r#"{{"buffer":0,"byteOffset":{normals},"byteLength":{}}}"#,
            uvs - normals
        ),
        format!(
            r#"{{"buffer":0,"byteOffset":{uvs},"byteLength":{}}}"#,
            indices - uvs
        ),
        format!(
            r#"{{"buffer":0,"byteOffset":{indices},"byteLength":{}}}"#,
            image_at - indices
        ),
    ];
    let (material, extra) = match image {
        None => (String::new(), String::new()),
        Some(src) => {
            let source = match src {
                Ok(uri) => format!(r#"{{"uri":"{uri}"}}"#),
                Err(bytes) => {
                    views.push(format!(
                        r#"{{"buffer":0,"byteOffset":{image_at},"byteLength":{}}}"#,
                        bytes.len()
                    ));
                    buf.extend(bytes);
                    while !buf.len().is_multiple_of(4) {
                        buf.push(0);
                    }
                    r#"{"bufferView":4,"mimeType":"image/png"}"#.to_owned()
                }
            };
            (
                r#","material":0"#.to_owned(),
                format!(
                    r#","materials":[{{"name":"skin","pbrMetallicRoughness":{{"baseColorTexture":{{"index":0}}}}}}],"textures":[{{"source":0}}],"images":[{source}]"#
                ),
            )
        }
    };
    let node = if transform {
        r#"{"mesh":0,"scale":[3,3,3],"translation":[10,-4,2]}"#
    } else {
        r#"{"mesh":0}"#
    };
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{node}],
"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2}},"indices":3{material}}}]}}],
"accessors":[
{{"bufferView":0,"componentType":5126,"count":{n},"type":"VEC3","min":[{},{},{}],"max":[{},{},{}]}},
{{"bufferView":1,"componentType":5126,"count":{n},"type":"VEC3"}},
{{"bufferView":2,"componentType":5126,"count":{n},"type":"VEC2"}},
{{"bufferView":3,"componentType":5125,"count":{},"type":"SCALAR"}}],
"bufferViews":[{}],
"buffers":[{{"byteLength":{}BUFFER_URI}}]{extra}}}"#,
        lo[0],
        lo[1],
        lo[2],
        hi[0],
        hi[1],
        hi[2],
        m.indices.len(),
        views.join(","),
        buf.len()
    );
    (json, buf)
}

/// glTF JSON with its buffer inline as a `data:` URI.
fn gltf_file(json: &str, buf: &[u8]) -> String {
    let b64 = base64::engine::general_purpose::STANDARD.encode(buf);
    json.replace(
        "BUFFER_URI",
        &format!(r#","uri":"data:application/octet-stream;base64,{b64}""#),
    )
}

/// A GLB: header, JSON chunk, BIN chunk (each padded to 4 bytes).
fn glb(json: &str, buf: &[u8]) -> Vec<u8> {
    let mut j = json.replace("BUFFER_URI", "").into_bytes();
    while !j.len().is_multiple_of(4) {
        j.push(b' ');
    }
    let mut b = buf.to_vec();
    while !b.len().is_multiple_of(4) {
        b.push(0);
    }
    let total = 12 + 8 + j.len() + 8 + b.len();
    let mut out = Vec::new();
    out.extend(b"glTF");
    out.extend(2u32.to_le_bytes());
    out.extend((total as u32).to_le_bytes());
    out.extend((j.len() as u32).to_le_bytes());
    out.extend(b"JSON");
    out.extend(j);
    out.extend((b.len() as u32).to_le_bytes());
    out.extend(b"BIN\0");
    out.extend(b);
    out
}

fn render(dir: &Path, model: &str, out: &str, extra: &[&str]) {
    let mut args = vec!["render", model, "--size", "200x150", "-o", out];
    args.extend(extra);
    ok(dir, &args);
}

#[test]
fn every_format_renders_the_obj_picture() {
    let dir = temp_dir("formats");
    let m = model();
    std::fs::write(dir.join("blob.obj"), obj(&m, None)).unwrap();
    std::fs::write(dir.join("ascii.ply"), ply(&m, false, None)).unwrap();
    std::fs::write(dir.join("binary.ply"), ply(&m, true, None)).unwrap();
    std::fs::write(dir.join("ascii.stl"), stl(&m, false)).unwrap();
    std::fs::write(dir.join("binary.stl"), stl(&m, true)).unwrap();
    let (json, buf) = gltf(&m, true, None);
    std::fs::write(dir.join("moved.gltf"), gltf_file(&json, &buf)).unwrap();
    let (json, buf) = gltf(&m, false, None);
    std::fs::write(dir.join("blob.glb"), glb(&json, &buf)).unwrap();
    // The format comes from the content: a GLB without its extension still loads.
    std::fs::write(dir.join("no-extension"), glb(&json, &buf)).unwrap();
    render(&dir, "blob.obj", "obj.png", &[]);
    for model in [
        "ascii.ply",
        "binary.ply",
        "ascii.stl",
        "binary.stl",
        "moved.gltf",
        "blob.glb",
        "no-extension",
    ] {
        let out = format!("{model}.png");
        render(&dir, model, &out, &[]);
        assert_similar(&dir.join("obj.png"), &dir.join(&out), SAME_PICTURE);
    }
    // A positive control: a different model is not "the same picture".
    render(&dir, "builtin:torus:6000", "torus.png", &[]);
    let torus = common::flip_mean(
        &common::rgba(&dir.join("obj.png")),
        &common::rgba(&dir.join("torus.png")),
    );
    assert!(
        torus > 5.0 * SAME_PICTURE,
        "the metric must see a different model: {torus}"
    );
}

#[test]
fn textures_arrive_from_every_format() {
    let dir = temp_dir("format-textures");
    let m = model();
    // A coarse checker: wrong texture coordinates (an unflipped v) would move its squares.
    let tex = image::RgbImage::from_fn(64, 64, |x, y| {
        if (x / 16 + y / 8) % 2 == 0 {
            image::Rgb([230, 60, 40])
        } else {
            image::Rgb([40, 90, 220])
        }
    });
    tex.save(dir.join("checker.png")).unwrap();
    let png = std::fs::read(dir.join("checker.png")).unwrap();
    std::fs::write(dir.join("blob.obj"), obj(&m, Some("blob.mtl"))).unwrap();
    std::fs::write(
        dir.join("blob.mtl"),
        "newmtl skin\nKd 1 1 1\nmap_Kd checker.png\n",
    )
    .unwrap();
    std::fs::write(dir.join("blob.ply"), ply(&m, true, Some("checker.png"))).unwrap();
    let (json, buf) = gltf(&m, false, Some(Ok("checker.png")));
    std::fs::write(dir.join("file.gltf"), gltf_file(&json, &buf)).unwrap();
    let (json, buf) = gltf(&m, false, Some(Err(&png)));
    std::fs::write(dir.join("embedded.glb"), glb(&json, &buf)).unwrap();
    let style = ["--style", "report", "--set", "texture.enabled=true"];
    render(&dir, "blob.obj", "obj.png", &style);
    render(
        &dir,
        "blob.obj",
        "plain.png",
        &["--set", "texture.enabled=false"],
    );
    for model in ["blob.ply", "file.gltf", "embedded.glb"] {
        let out = format!("{model}.png");
        render(&dir, model, &out, &style);
        assert_similar(&dir.join("obj.png"), &dir.join(&out), SAME_PICTURE);
    }
    // The texture is in the picture: without it the OBJ looks different.
    let untextured = common::flip_mean(
        &common::rgba(&dir.join("obj.png")),
        &common::rgba(&dir.join("plain.png")),
    );
    assert!(
        untextured > 5.0 * SAME_PICTURE,
        "the texture must show: {untextured}"
    );
}

#[test]
fn up_z_turns_a_z_up_model_upright() {
    let dir = temp_dir("up-axis");
    let mut m = model();
    std::fs::write(dir.join("y-up.obj"), obj(&m, None)).unwrap();
    // The same model made Z-up: (x, y, z) -> (x, -z, y).
    for v in &mut m.vertices {
        let [x, y, z] = v.position;
        v.position = [x, -z, y];
        let [a, b, c] = v.normal;
        v.normal = [a, -c, b];
    }
    std::fs::write(dir.join("z-up.obj"), obj(&m, None)).unwrap();
    render(&dir, "y-up.obj", "y.png", &[]);
    render(&dir, "z-up.obj", "z-turned.png", &["--up", "+Z"]);
    render(&dir, "z-up.obj", "z-side.png", &[]);
    assert_similar(&dir.join("y.png"), &dir.join("z-turned.png"), 1e-3);
    let side = common::flip_mean(
        &common::rgba(&dir.join("y.png")),
        &common::rgba(&dir.join("z-side.png")),
    );
    assert!(
        side > 5.0 * SAME_PICTURE,
        "without --up the model lies on its side: {side}"
    );
}

#[test]
fn files_written_by_assimp_load() {
    if std::process::Command::new("assimp")
        .arg("version")
        .output()
        .is_err()
    {
        println!("skipped: no assimp (apt install assimp-utils)");
        return;
    }
    let dir = temp_dir("assimp");
    // A material of its own: without one assimp writes its default grey (0.6) into glTF.
    std::fs::write(dir.join("blob.obj"), obj(&model(), Some("blob.mtl"))).unwrap();
    std::fs::write(dir.join("blob.mtl"), "newmtl skin\nKd 0.8 0.8 0.8\n").unwrap();
    render(&dir, "blob.obj", "obj.png", &[]);
    for (file, format) in [
        ("a.ply", "ply"),
        ("b.ply", "plyb"),
        ("a.stl", "stl"),
        ("b.stl", "stlb"),
        ("a.gltf", "gltf2"),
        ("b.glb", "glb2"),
    ] {
        let o = std::process::Command::new("assimp")
            .args(["export", "blob.obj", file, &format!("-f{format}")])
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(o.status.success(), "assimp export {file}: {o:?}");
        let out = format!("{file}.png");
        let o = toonvk(&dir, &["render", file, "--size", "200x150", "-o", &out]);
        assert!(o.status.success(), "{file}: {}", common::stderr(&o));
        assert_similar(&dir.join("obj.png"), &dir.join(&out), SAME_PICTURE);
    }
}
