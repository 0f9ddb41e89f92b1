//! The probes themselves: each draws what isolates its feature and measures it against
//! the specification's rule.

use vk_core::query::TimestampQueries;
use vk_core::vk;

use super::{clip, lit, Draw, ProbeResult, Prober, SIZE};
use crate::Result;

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
        return Ok(ProbeResult {
            name: "wide_lines".into(),
            supported: false,
            demanded: "wideLines".into(),
            observed: "not supported".into(),
            pass: true,
        });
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
        let ok = (rows - expected).abs() < 0.5 && (diagonal - want_diagonal).abs() <= 1.0;
        pass &= ok;
        demanded.push(format!(
            "{expected}: {expected} rows, 45° {want_diagonal:.1}±1"
        ));
        observed.push(format!("{asked}: {rows} rows, 45° {diagonal}"));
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
        return Ok(ProbeResult {
            name: "polygon_mode_line".into(),
            supported: false,
            demanded: "fillModeNonSolid".into(),
            observed: "not supported".into(),
            pass: true,
        });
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
        return Ok(ProbeResult {
            name,
            supported: false,
            demanded: format!("{} samples", samples.as_raw()),
            observed: "not supported".into(),
            pass: true,
        });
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
        return Ok(ProbeResult {
            name: "timestamps".into(),
            supported: false,
            demanded: "timestampComputeAndGraphics".into(),
            observed: "not supported".into(),
            pass: true,
        });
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
