//! Empty on purpose: this crate exists for its build script, which tells the linker where
//! Debian's static shader-compiler libraries are. See `build.rs`.

#![forbid(unsafe_code)]
