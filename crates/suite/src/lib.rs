//! toonvk's conformance suites as data: a suite file (TOML: scenes, each a model, a style
//! with overrides, a camera, lights, a size, samples and tolerances) and a driver's
//! expected results in Mesa CI's files (fails, flakes, skips). Every file goes through
//! the checked reader (`mesh::files`), every error names the file and line. The `toonvk`
//! binary draws and judges the scenes; the fuzzer feeds this crate hostile suites.

#![forbid(unsafe_code)]

pub mod baseline;
pub mod suite;

pub use baseline::{Baseline, Status, Verdict};
pub use suite::{Defaults, Scene, SceneSpec, Suite};
