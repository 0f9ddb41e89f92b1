//! Keep freed heap memory in the process instead of handing it back to the kernel after
//! every frame.
//!
//! lavapipe (and llvmpipe under it) allocates its per-frame scene bins with `malloc` on its
//! rasterizer and queue threads. glibc trims a thread arena's top as soon as 128 KiB are free
//! (`madvise(MADV_DONTNEED)`), so each frame the same pages were returned and then faulted
//! back in, zeroed, by the kernel: 15 % of the cat's viewer frame went to page faults
//! (`perf record`, `strace -c`: one `madvise` per frame). A trim threshold of 512 MiB keeps
//! them; the peak resident size does not change (`/usr/bin/time -v` on a 4M-triangle
//! sphere: 853 MB either way), as the memory was in use at the peak anyway.

/// Raise glibc's trim threshold and fix its mmap threshold (setting one turns off glibc's
/// dynamic adjustment of both, so the mmap threshold is set to the largest value glibc
/// adjusts it to by itself). Does nothing on other C libraries.
pub fn keep_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        const TRIM_THRESHOLD: libc::c_int = 512 << 20;
        const MMAP_THRESHOLD: libc::c_int = 32 << 20;
        // SAFETY: mallopt only changes two tuning parameters of glibc's allocator; it is
        // called once, before any other thread exists, and accepts any positive value.
        unsafe {
            libc::mallopt(libc::M_TRIM_THRESHOLD, TRIM_THRESHOLD);
            libc::mallopt(libc::M_MMAP_THRESHOLD, MMAP_THRESHOLD);
        }
    }
}
