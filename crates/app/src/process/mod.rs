//! What the binary asks of the process, and the only `unsafe` outside vk-core and the GL
//! twin (`unsafe_code` is denied everywhere else by `[workspace.lints]`; `main.rs` allows
//! it for this module alone):
//! - [`heap`]: the global allocator, `System` forwarded and counted (`unsafe impl
//!   GlobalAlloc`: every call forwarded with the caller's arguments);
//! - [`malloc_trim`]: glibc's `mallopt` (two tuning values, set once before any thread).

pub mod heap;
pub mod malloc_trim;
