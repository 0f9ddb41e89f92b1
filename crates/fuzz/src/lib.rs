//! toonvk's fuzzing harness as a library: the grammars ([`gen`]), the generator
//! ([`rng`]) and the targets ([`targets`]); the `toonvk-fuzz` binary drives them and the
//! tests replay the corpus.

#![forbid(unsafe_code)]

pub mod gen;
pub mod graphs;
pub mod rng;
pub mod targets;
