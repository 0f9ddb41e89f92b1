//! The targets of the second robustness round: glTF node graphs (shared children, cycles,
//! deep chains, accessors of every type, count, offset and stride), PNG headers (the
//! dimensions, bit depth and colour type a decoder allocates from, with correct CRCs), and
//! conformance suites with their baselines (every key with hostile values, regular
//! expressions). Each is generated from the random stream or mutated from the corpus.

mod gltf;
mod png;
mod suite;

pub use gltf::{gltf_document, gltf_graph};
pub use png::{png_file, png_header};
pub use suite::{suite, suite_files};

use crate::rng::Rng;

/// One of `v`, at random.
fn pick_of<'a, T>(rng: &mut Rng, v: &'a [T]) -> &'a T {
    &v[rng.below(v.len())]
}
