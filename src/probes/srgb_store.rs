//! The sRGB store: what a fragment shader's linear colour becomes in an `R8G8B8A8_SRGB`
//! attachment, over 4096 values from 0 to 1 (`glsl/probe_ramp.frag`).
//!
//! Vulkan lets the conversion return either of the two 8-bit values nearest the exact
//! encoding (round to nearest is a *should*). lavapipe does not round the exact encoding: it
//! evaluates an estimate, `a·x^0.375 + b·x^0.5 + c` (within about ±0.17 of it), with
//! x^0.5 = x·rsqrt(x) and x^0.375 = rsqrt(rsqrt(x^1.5)), each `rsqrt` the CPU's `rsqrtps`
//! estimate with no Newton step (Mesa's `lp_build_linear_to_srgb`). That estimate's table
//! is the CPU vendor's, so a value whose estimate lands within a few thousandths of a level
//! of k + 0.5 is stored as k on one CPU and k + 1 on another. [`llvmpipe_model`] is that
//! formula on this CPU's own `rsqrtss`: on lavapipe it predicts the stored bytes, which is
//! how the probe shows where the CPU dependence of every picture comes from.

use super::{ProbeResult, Prober, SIZE};
use crate::Result;

/// The values the ramp writes, in pixel order (64 y + x).
pub fn ramp_values() -> impl Iterator<Item = f32> {
    (0..SIZE * SIZE).map(|i| (i as f32 + 0.5) / (SIZE * SIZE) as f32)
}

/// The exact sRGB encoding of `x` (0..1) in 8-bit levels, unrounded.
pub fn exact_levels(x: f32) -> f64 {
    let x = f64::from(x.clamp(0.0, 1.0));
    255.0
        * if x <= 0.0031308 {
            12.92 * x
        } else {
            1.055 * x.powf(1.0 / 2.4) - 0.055
        }
}

/// lavapipe's sRGB store of `x` computed with this CPU's `rsqrtss` (x86-64 only): the
/// byte Mesa 22's llvmpipe writes, from the formula its source documents.
#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)] // `rsqrtss` itself: its result differs between CPU vendors, which is the point
pub fn llvmpipe_model(x: f32) -> u8 {
    use std::arch::x86_64::{_mm_cvtss_f32, _mm_rsqrt_ss, _mm_set_ss};
    // SAFETY: the three intrinsics need SSE, which is part of the x86-64 baseline: every
    // x86-64 CPU has it and the target enables it.
    let rsqrt = |v: f32| unsafe { _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(v))) };
    let x = x.clamp(0.0, 1.0);
    let levels = if x <= 0.0031308 {
        x * (12.92f32 * 255.0)
    } else {
        let a = (f64::from(0.675f32) * 1.0622 * 255.0) as f32;
        let b = (f64::from(0.325f32) * 1.0622 * 255.0) as f32;
        let c = -0.0620f32 * 255.0;
        let x05 = x * rsqrt(x);
        let x0375 = rsqrt(rsqrt(x05 * x));
        a * x0375 + (b * x05 + c)
    };
    // cvtps2dq: round half to even.
    levels.round_ties_even().clamp(0.0, 255.0) as u8
}

/// The probe: every stored byte within one level of the exact encoding (the rounding
/// Vulkan allows), and how many are not the nearest; on lavapipe on x86-64, how many are
/// the llvmpipe estimate on this CPU's rsqrt.
pub fn srgb_store(p: &Prober, lavapipe: bool) -> Result<ProbeResult> {
    let img = p.ramp()?;
    let (mut not_nearest, mut worst, mut model_same) = (0u32, 0f64, 0u32);
    for (i, x) in ramp_values().enumerate() {
        let got = img.pixels[4 * i];
        let exact = exact_levels(x);
        let err = (f64::from(got) - exact).abs();
        worst = worst.max(err);
        not_nearest += u32::from(f64::from(got) != exact.round());
        #[cfg(target_arch = "x86_64")]
        {
            model_same += u32::from(llvmpipe_model(x) == got);
        }
    }
    let n = SIZE * SIZE;
    let mut observed = format!(
        "{not_nearest} of {n} values not stored as the nearest level; the farthest {worst:.3} levels from the exact encoding"
    );
    if lavapipe && cfg!(target_arch = "x86_64") {
        observed += &format!(
            "; {model_same} of {n} are llvmpipe's estimate with this CPU's rsqrtps ({})",
            cpu_model()
        );
    }
    Ok(ProbeResult {
        name: "srgb_store".into(),
        supported: true,
        demanded: format!(
            "a shader's linear value stored in an _SRGB attachment: each of {n} values one of the two levels nearest its exact encoding (less than 1 level off)"
        ),
        observed,
        pass: worst < 1.0,
    })
}

/// The CPU's model name as the kernel reports it (`/proc/cpuinfo`), or "unknown CPU":
/// lavapipe's pictures depend on it.
pub fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find_map(|l| l.strip_prefix("model name"))
                .and_then(|r| r.split_once(':'))
                .map(|(_, n)| n.trim().to_owned())
        })
        .unwrap_or_else(|| "unknown CPU".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_exact_encoding_is_the_transfer_function() {
        assert_eq!(exact_levels(0.0), 0.0);
        assert!((exact_levels(1.0) - 255.0).abs() < 1e-9);
        // 0.5 linear is 0.7354 encoded: 187.52 levels.
        assert!((exact_levels(0.5) - 187.52).abs() < 0.01);
        // The band colour of the conformance scene bands_hard_edges: 213.566.
        assert!((exact_levels(0.669375) - 213.566).abs() < 0.001);
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn the_model_is_within_a_level_and_not_always_the_nearest() {
        let mut off = 0;
        for x in ramp_values() {
            let m = f64::from(llvmpipe_model(x));
            assert!((m - exact_levels(x)).abs() < 1.0, "{x}");
            off += u32::from(m != exact_levels(x).round());
        }
        assert!(off > 0, "the estimate rounds some values the other way");
    }
}
