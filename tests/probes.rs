//! The driver probes on lavapipe, each with a positive control (what the specification
//! demands passes) and a negative one (a wrong expectation fails: the probe can see it).

mod common;

use common::with_gpu;
use toonvk::probes::{self, Prober};
use vk_core::vk;

#[test]
fn probes_pass_and_their_negative_controls_fail() {
    with_gpu(|gpu| {
        let p = Prober::new(&gpu.device).unwrap();
        for (name, r) in probes::all(&p) {
            let r = r.unwrap_or_else(|e| panic!("{name}: {e}"));
            println!("{name}: {} | {}", r.demanded, r.observed);
            assert!(
                r.pass,
                "{name}: demanded {} but observed {}",
                r.demanded, r.observed
            );
        }
        // A line drawn 1 px narrower than expected.
        let r = probes::wide_lines(&p, &[(4.0, 5.0)]).unwrap();
        assert!(r.supported && !r.pass, "{r:?}");
        // A filled triangle where the outline is expected.
        let r = probes::polygon_line(&p, vk::PolygonMode::FILL).unwrap();
        assert!(!r.pass, "{r:?}");
        // The linear values expected from an sRGB target.
        let r = probes::srgb(&p, &|v| v).unwrap();
        assert!(!r.pass, "{r:?}");
        // Four samples expected from a one-sample target.
        let r = probes::msaa_resolve(&p, vk::SampleCountFlags::TYPE_1, 4).unwrap();
        assert!(!r.pass, "{r:?}");
        // Depth bias with the expected thresholds moved (in front where the formula says
        // behind, and the other way round).
        let r = probes::depth_bias(&p, 1.0).unwrap();
        assert!(!r.supported || !r.pass, "{r:?}");
        // A frame that would have to take no time at all.
        let r = probes::timestamps(&p, 0.0).unwrap();
        assert!(!r.supported || !r.pass, "{r:?}");
    });
}

/// Where lavapipe's pictures depend on the CPU: its sRGB store is llvmpipe's estimate
/// built on the CPU's own `rsqrtps`, byte for byte, over 4096 values (so another CPU's
/// estimate moves values near k + 0.5 by one level), and within Vulkan's rounding rule.
#[cfg(target_arch = "x86_64")]
#[test]
fn lavapipe_stores_srgb_as_llvmpipes_estimate_on_this_cpus_rsqrt() {
    with_gpu(|gpu| {
        let p = Prober::new(&gpu.device).unwrap();
        let img = p.ramp().unwrap();
        let mut model = 0;
        let mut nearest = 0;
        for (i, x) in probes::ramp_values().enumerate() {
            let got = img.pixels[4 * i];
            model += u32::from(probes::llvmpipe_model(x) == got);
            nearest += u32::from(f64::from(got) == probes::exact_levels(x).round());
            assert!(
                (f64::from(got) - probes::exact_levels(x)).abs() < 1.0,
                "{x}: {got}"
            );
        }
        assert_eq!(model, 4096, "stored bytes the estimate does not predict");
        assert!(
            nearest < 4096,
            "some values are not stored as the nearest level"
        );
        let r = probes::srgb_store(&p, true).unwrap();
        assert!(r.pass && r.observed.contains("4096 of 4096"), "{r:?}");
    });
}
