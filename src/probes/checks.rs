//! The probes themselves: each draws what isolates its feature and measures it against
//! the specification's rule.

use vk_core::query::TimestampQueries;
use vk_core::vk;

use super::{clip, lit, Bias, Draw, ProbeResult, Prober, SIZE};
use crate::Result;

/// The result of a probe whose feature the device lacks: not a failure.
fn unsupported(
    name: impl Into<String>,
    demanded: impl Into<String>,
    observed: impl Into<String>,
) -> ProbeResult {
    ProbeResult {
        name: name.into(),
        supported: false,
        demanded: demanded.into(),
        observed: observed.into(),
        pass: true,
    }
}

/// Wide lines: each `(requested, expected)` width drawn as a horizontal line, and as a
/// 45° one. The spec: a wide line covers the pixel centres inside a rectangle `width` wide
/// around the segment when `strictLines` (so a 45° line is `width·√2` tall in a column),
/// or a parallelogram `width` tall in the minor direction otherwise.
pub fn wide_lines(p: &Prober, widths: &[(f32, f32)]) -> Result<ProbeResult> {
    let info = p.device().info();
    let strict = info.strict_lines;
    let mut demanded = Vec::new();
    let mut observed = Vec::new();
    let mut pass = true;
    if !p.device().features().wide_lines {
        return Ok(unsupported("wide_lines", "wideLines", "not supported"));
    }
    for &(asked, expected) in widths {
        // Horizontal, its centre off the pixel grid: exactly `width` rows of centres.
        let y = 32.25;
        let img = p.draw(
            &Draw {
                points: [clip(4.0, y), clip(60.0, y), [0.0; 2]],
                count: 2,
                topology: vk::PrimitiveTopology::LINE_LIST,
                line_width: asked,
                ..Default::default()
            },
            None,
        )?;
        let rows = (0..SIZE).filter(|&r| lit(&img, 32, r)).count() as f32;
        // The ends: the segment runs from x = 4 to 60, and a line's rectangle (or
        // parallelogram) ends at its end points: 56 columns, no caps beyond them.
        let columns = (0..SIZE).filter(|&c| lit(&img, c, 32)).count() as f32;
        // 45°: the column through the middle.
        let img = p.draw(
            &Draw {
                points: [clip(8.0, 56.25), clip(56.0, 8.25), [0.0; 2]],
                count: 2,
                topology: vk::PrimitiveTopology::LINE_LIST,
                line_width: asked,
                ..Default::default()
            },
            None,
        )?;
        let diagonal = (0..SIZE).filter(|&r| lit(&img, 32, r)).count() as f32;
        let want_diagonal = if strict {
            expected * std::f32::consts::SQRT_2
        } else {
            expected
        };
        let ok = (rows - expected).abs() < 0.5
            && (diagonal - want_diagonal).abs() <= 1.0
            && (columns - 56.0).abs() <= 1.0;
        pass &= ok;
        demanded.push(format!(
            "{expected}: {expected} rows, 56±1 columns (no caps past the ends), 45° {want_diagonal:.1}±1"
        ));
        observed.push(format!(
            "{asked}: {rows} rows, {columns} columns, 45° {diagonal}"
        ));
    }
    Ok(ProbeResult {
        name: "wide_lines".into(),
        supported: true,
        demanded: format!(
            "strictLines = {strict} ({}); {}",
            if strict {
                "rectangles"
            } else {
                "parallelograms"
            },
            demanded.join("; ")
        ),
        observed: observed.join("; "),
        pass,
    })
}

/// `polygonMode = LINE`: a triangle's edges covered, its inside not (GL:
/// `glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)`). `mode` is what is asked for; the probe
/// expects the outline.
pub fn polygon_line(p: &Prober, mode: vk::PolygonMode) -> Result<ProbeResult> {
    if !p.device().features().fill_mode_non_solid {
        return Ok(unsupported(
            "polygon_mode_line",
            "fillModeNonSolid",
            "not supported",
        ));
    }
    // A right triangle with its legs along pixel rows and columns.
    let img = p.draw(
        &Draw {
            points: [clip(8.5, 56.5), clip(56.5, 56.5), clip(8.5, 8.5)],
            count: 3,
            polygon_mode: mode,
            ..Default::default()
        },
        None,
    )?;
    let inside = lit(&img, 20, 44);
    let bottom = (12..52).filter(|&x| lit(&img, x, 56)).count();
    let left = (12..52).filter(|&y| lit(&img, 8, y)).count();
    let pass = !inside && bottom >= 38 && left >= 38;
    Ok(ProbeResult {
        name: "polygon_mode_line".into(),
        supported: true,
        demanded: "edges covered (40 of 40 pixels along each leg), the inside empty".into(),
        observed: format!(
            "bottom leg {bottom} of 40, left leg {left} of 40, inside {}",
            if inside { "covered" } else { "empty" }
        ),
        pass,
    })
}

/// sRGB encoding: a clear to linear `value` read back from an `_SRGB` target is the
/// specification's encoding of it (to within one step of 8-bit rounding).
/// `expected(value)` is what the probe compares with.
pub fn srgb(p: &Prober, expected: &dyn Fn(f32) -> f32) -> Result<ProbeResult> {
    let mut pass = true;
    let mut demanded = Vec::new();
    let mut observed = Vec::new();
    for value in [0.0, 0.0031308, 0.05, 0.2158605, 0.5, 0.8, 1.0] {
        let img = p.draw(
            &Draw {
                clear: [value, value, value, 1.0],
                ..Default::default()
            },
            None,
        )?;
        let got = img.pixel(10, 10)[0] as f32;
        let want = (expected(value) * 255.0).round();
        pass &= (got - want).abs() <= 1.0;
        demanded.push(format!("{value} → {want}"));
        observed.push(format!("{got}"));
    }
    Ok(ProbeResult {
        name: "srgb_encoding".into(),
        supported: true,
        demanded: format!("the sRGB transfer function, ±1: {}", demanded.join(", ")),
        observed: observed.join(", "),
        pass,
    })
}

/// MSAA and the resolve: a triangle edge across pixels at `samples` per pixel; every
/// resolved edge pixel is a multiple of 1/`expected_samples` of white (in linear light),
/// and partly covered pixels exist when there is more than one sample.
pub fn msaa_resolve(
    p: &Prober,
    samples: vk::SampleCountFlags,
    expected_samples: u32,
) -> Result<ProbeResult> {
    let name = format!("msaa_resolve_{}", expected_samples);
    if !p.device().supports_samples(samples) {
        return Ok(unsupported(
            name,
            format!("{} samples", samples.as_raw()),
            "not supported",
        ));
    }
    let img = p.draw(
        &Draw {
            points: [clip(0.0, 0.0), clip(64.0, 0.0), clip(0.0, 61.3)],
            count: 3,
            samples,
            ..Default::default()
        },
        None,
    )?;
    let n = expected_samples as f32;
    let (mut partial, mut off_grid) = (0, 0);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let v = img.pixel(x, y)[0];
            if v > 0 && v < 255 {
                partial += 1;
                let coverage = crate::style::srgb_to_linear(v as f32 / 255.0) * n;
                if (coverage - coverage.round()).abs() > 0.15 {
                    off_grid += 1;
                }
            }
        }
    }
    let pass = off_grid == 0 && (expected_samples == 1) == (partial == 0);
    Ok(ProbeResult {
        name,
        supported: true,
        demanded: format!(
            "edge pixels at k/{expected_samples} coverage{}",
            if expected_samples > 1 {
                ", some partly covered"
            } else {
                ": none partly covered"
            }
        ),
        observed: format!("{partial} partly covered, {off_grid} off the k/{expected_samples} grid"),
        pass,
    })
}

/// Timestamps: a positive period, and two timestamps around a frame in order and less
/// than `limit_ns` apart.
pub fn timestamps(p: &Prober, limit_ns: f64) -> Result<ProbeResult> {
    let info = p.device().info();
    if !info.timestamps {
        return Ok(unsupported(
            "timestamps",
            "timestampComputeAndGraphics",
            "not supported",
        ));
    }
    let q = TimestampQueries::new(p.device(), 2)?;
    p.draw(
        &Draw {
            points: [clip(0.0, 0.0), clip(64.0, 0.0), clip(0.0, 64.0)],
            count: 3,
            ..Default::default()
        },
        Some(&q),
    )?;
    let t = q.results_ns()?;
    let dt = t[1] - t[0];
    let pass = info.timestamp_period > 0.0 && dt >= 0.0 && dt < limit_ns;
    Ok(ProbeResult {
        name: "timestamps".into(),
        supported: true,
        demanded: format!("timestampPeriod > 0; 0 <= t1 - t0 < {limit_ns} ns"),
        observed: format!(
            "timestampPeriod {} ns, t1 - t0 = {dt:.0} ns",
            info.timestamp_period
        ),
        pass,
    })
}

/// Depth bias against the specification's formula for the depth format in use: the bias is
/// `m·slope + r·constant`, clamped, with `r = 2^(e − 23)` for a 32-bit float depth (`e` the
/// exponent of the primitive's largest depth) and `m` the primitive's depth slope. Triangle B
/// lies a known depth behind triangle A and is pulled forward by the bias: it must show
/// exactly when the bias exceeds that gap. `error` is added to every expectation (0 for the
/// probe; a negative control moves the expected threshold).
pub fn depth_bias(p: &Prober, error: f32) -> Result<ProbeResult> {
    let format = p
        .device()
        .find_depth_format(&vk_core::target::DEPTH_FORMATS)?;
    if format != vk::Format::D32_SFLOAT {
        return Ok(unsupported(
            "depth_bias",
            "a D32_SFLOAT depth target",
            format!("{format:?}"),
        ));
    }
    let full = |z: [f32; 3]| -> [[f32; 3]; 3] {
        [[-1.0, -1.0, z[0]], [3.0, -1.0, z[1]], [-1.0, 3.0, z[2]]]
    };
    // Constant: flat triangles at 0.5 (r = 2^-24), B 8 r behind A.
    let r = (2.0f32).powi(-24);
    let z = 0.5f32;
    let a = full([z; 3]);
    let b = full([z + 8.0 * r; 3]);
    let mut checks = Vec::new();
    for (constant, clamp, front) in [(-7.0, 0.0, false), (-9.0, 0.0, true), (-12.0, 0.0, true)] {
        let seen = p.biased_in_front(
            a,
            b,
            Bias {
                constant,
                clamp,
                slope: 0.0,
            },
        )?;
        checks.push((
            format!(
                "constant {constant}: {}",
                if front { "in front" } else { "behind" }
            ),
            seen == (front ^ (error != 0.0)),
        ));
    }
    // Clamp: -9 r clamped to -4 r stays behind (needs depthBiasClamp).
    if p.device().features().depth_bias_clamp {
        let seen = p.biased_in_front(
            a,
            b,
            Bias {
                constant: -9.0,
                clamp: -4.0 * r,
                slope: 0.0,
            },
        )?;
        checks.push((
            "constant -9 clamped at -4 r: behind".into(),
            seen == (error != 0.0),
        ));
    }
    // Slope: both tilted along x by k per pixel (m = k), B 3 m behind A.
    let k = (2.0f32).powi(-10);
    let span = SIZE as f32 * k; // depth change across the target
    let tilt = |z0: f32| full([z0, z0 + 2.0 * span, z0]);
    let a = tilt(0.25);
    let b = tilt(0.25 + 3.0 * k);
    for (slope, front) in [(-2.0, false), (-4.0, true)] {
        let seen = p.biased_in_front(
            a,
            b,
            Bias {
                constant: 0.0,
                clamp: 0.0,
                slope,
            },
        )?;
        checks.push((
            format!(
                "slope {slope}: {}",
                if front { "in front" } else { "behind" }
            ),
            seen == (front ^ (error != 0.0)),
        ));
    }
    let failed: Vec<&String> = checks
        .iter()
        .filter(|(_, ok)| !ok)
        .map(|(n, _)| n)
        .collect();
    Ok(ProbeResult {
        name: "depth_bias".into(),
        supported: true,
        demanded: format!(
            "B 8 r behind A at depth 0.5 (r = 2^-24): {}",
            checks
                .iter()
                .map(|(n, _)| n.as_str())
                .collect::<Vec<_>>()
                .join("; ")
        ),
        observed: if failed.is_empty() {
            "as demanded".into()
        } else {
            format!(
                "not as demanded: {}",
                failed
                    .iter()
                    .map(|s| s.as_str())
                    .collect::<Vec<_>>()
                    .join("; ")
            )
        },
        pass: failed.is_empty(),
    })
}
