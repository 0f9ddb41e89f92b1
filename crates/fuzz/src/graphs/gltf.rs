//! `gltf-graph`: glTF documents with random node graphs and accessors.

use std::path::Path;

use crate::rng::Rng;
use crate::targets::Input;

use super::pick_of;

/// A number of the kinds that break readers: small, zero, negative, huge, just past a
/// power of two.
fn hostile_number(rng: &mut Rng) -> String {
    let n = [
        "0",
        "1",
        "2",
        "3",
        "-1",
        "7",
        "255",
        "256",
        "65535",
        "65536",
        "4294967295",
        "4000000000",
        "18446744073709551615",
        "1e300",
        "-0",
        "0.5",
        "NaN",
    ];
    if rng.below(3) == 0 {
        (rng.below(100)).to_string()
    } else {
        pick_of(rng, &n).to_string()
    }
}

/// A glTF document with a random node graph over a small random buffer.
pub fn gltf_document(rng: &mut Rng) -> Vec<u8> {
    let nodes = 1 + rng.below(40);
    let meshes = 1 + rng.below(3);
    let accessors = 1 + rng.below(5);
    let views = 1 + rng.below(3);
    let mut node_text = Vec::new();
    for i in 0..nodes {
        let mut parts = Vec::new();
        match rng.below(6) {
            // Shared pairs, level by level: the graph that multiplies.
            0 if i + 2 < nodes => parts.push(format!("\"children\": [{}, {}]", i + 1, i + 2)),
            1 => {
                let k = rng.below(4);
                let c: Vec<String> = (0..k).map(|_| rng.below(nodes + 2).to_string()).collect();
                parts.push(format!("\"children\": [{}]", c.join(", ")));
            }
            2 => parts.push(format!("\"children\": [{}]", i)),
            _ => {}
        }
        if rng.below(2) == 0 {
            parts.push(format!("\"mesh\": {}", rng.below(meshes + 1)));
        }
        if rng.below(5) == 0 {
            let m: Vec<String> = (0..16)
                .map(|k| {
                    if rng.below(6) == 0 {
                        hostile_number(rng)
                    } else if k % 5 == 0 {
                        "1".into()
                    } else {
                        "0".into()
                    }
                })
                .collect();
            parts.push(format!("\"matrix\": [{}]", m.join(", ")));
        }
        node_text.push(format!("{{{}}}", parts.join(", ")));
    }
    let modes = ["0", "1", "3", "4", "5", "6", "7", "9"];
    let mut mesh_text = Vec::new();
    for _ in 0..meshes {
        let prims: Vec<String> = (0..1 + rng.below(3))
            .map(|_| {
                let mut p = format!(
                    "\"attributes\": {{\"POSITION\": {}",
                    rng.below(accessors + 1)
                );
                if rng.below(3) == 0 {
                    p += &format!(", \"NORMAL\": {}", rng.below(accessors));
                }
                if rng.below(3) == 0 {
                    p += &format!(", \"TEXCOORD_0\": {}", rng.below(accessors));
                }
                p += "}";
                if rng.below(2) == 0 {
                    p += &format!(", \"indices\": {}", rng.below(accessors + 1));
                }
                if rng.below(3) == 0 {
                    p += &format!(", \"mode\": {}", pick_of(rng, &modes));
                }
                format!("{{{p}}}")
            })
            .collect();
        mesh_text.push(format!("{{\"primitives\": [{}]}}", prims.join(", ")));
    }
    let types = ["SCALAR", "VEC2", "VEC3", "VEC4", "MAT4", "VEC9"];
    let components = ["5120", "5121", "5122", "5123", "5125", "5126", "5124", "0"];
    let acc: Vec<String> = (0..accessors)
        .map(|_| {
            let mut a = format!(
                "\"componentType\": {}, \"count\": {}, \"type\": \"{}\"",
                pick_of(rng, &components),
                if rng.below(2) == 0 {
                    (1 + rng.below(12)).to_string()
                } else {
                    hostile_number(rng)
                },
                pick_of(rng, &types)
            );
            if rng.below(6) != 0 {
                a += &format!(", \"bufferView\": {}", rng.below(views + 1));
            }
            if rng.below(3) == 0 {
                a += &format!(", \"byteOffset\": {}", hostile_number(rng));
            }
            if rng.below(4) == 0 {
                a += ", \"min\": [0, 0, 0], \"max\": [1, 1, 1]";
            }
            format!("{{{a}}}")
        })
        .collect();
    let len = rng.below(200);
    let data = rng.bytes(len);
    let vw: Vec<String> = (0..views)
        .map(|_| {
            let mut v = format!(
                "\"buffer\": {}, \"byteLength\": {}",
                rng.below(2),
                if rng.below(2) == 0 {
                    rng.below(data.len() + 8).to_string()
                } else {
                    hostile_number(rng)
                }
            );
            if rng.below(2) == 0 {
                v += &format!(", \"byteOffset\": {}", rng.below(data.len() + 8));
            }
            if rng.below(3) == 0 {
                v += &format!(", \"byteStride\": {}", hostile_number(rng));
            }
            format!("{{{v}}}")
        })
        .collect();
    use std::fmt::Write as _;
    let mut b64 = String::new();
    for chunk in data.chunks(3) {
        // base64 by hand (the fuzzer's dependencies are few): 3 bytes to 4 characters.
        const T: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                let _ = b64.write_char(T[((n >> (18 - 6 * k)) & 63) as usize] as char);
            } else {
                b64.push('=');
            }
        }
    }
    let buffer_length = if rng.below(3) == 0 {
        hostile_number(rng)
    } else {
        data.len().to_string()
    };
    let roots: Vec<String> = (0..1 + rng.below(3))
        .map(|_| rng.below(nodes + 1).to_string())
        .collect();
    format!(
        "{{\"asset\": {{\"version\": \"2.0\"}}, \"scene\": 0, \"scenes\": [{{\"nodes\": [{}]}}], \"nodes\": [{}], \"meshes\": [{}], \"accessors\": [{}], \"bufferViews\": [{}], \"buffers\": [{{\"byteLength\": {buffer_length}, \"uri\": \"data:application/octet-stream;base64,{b64}\"}}]}}",
        roots.join(", "),
        node_text.join(", "),
        mesh_text.join(", "),
        acc.join(", "),
        vw.join(", ")
    )
    .into_bytes()
}

/// `gltf-graph`: a glTF read with limits low enough that an input finishes in well under
/// the harness's 10 s: no panic, no hang, no allocation the limits did not allow.
pub fn gltf_graph(input: &Input, work: &Path) {
    let path = work.join("graph.gltf");
    std::fs::write(&path, &input.files[0].1).expect("write");
    let options = mesh::LoadOptions {
        limits: mesh::Limits {
            triangles: 200_000,
            node_instances: 100_000,
            ..Default::default()
        },
        ..Default::default()
    };
    let _ = mesh::Mesh::load_with(&path.to_string_lossy(), &options);
}
