//! The panel's frame timing: fps, a graph of the last seconds' frame times, each pass's GPU
//! time from timestamp queries, the faces the outline kept and the segments extracted —
//! what `toonvk bench` prints, live.

use std::collections::VecDeque;
use std::time::{Duration, Instant};

use egui::{Color32, Pos2, Sense, Stroke, Ui, Vec2};

/// Seconds of frame times the graph shows.
pub const GRAPH_SECONDS: f32 = 5.0;

/// What the window's renderer measured of its frames (the GPU side).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GpuTimes {
    /// The last timed frame's GPU time, start to end, in ms.
    pub frame_ms: Option<f64>,
    /// The last split frame's time per pass (`PASS_NAMES`, then the panel), in ms.
    pub passes: Vec<(&'static str, f64)>,
    /// Faces the outline culling kept, of how many.
    pub kept_faces: Option<(u32, u32)>,
    /// Lines drawn for them when each edge is drawn once.
    pub outline_lines: Option<u32>,
    /// Segments the line extraction found.
    pub segments: Option<u32>,
}

/// Frame times of the last [`GRAPH_SECONDS`], measured on the CPU between presents.
#[derive(Default)]
pub struct FrameTimes {
    times: VecDeque<(Instant, f32)>,
    last: Option<Instant>,
}

impl FrameTimes {
    /// A frame was presented now.
    pub fn presented(&mut self, now: Instant) {
        if let Some(last) = self.last {
            self.times
                .push_back((now, (now - last).as_secs_f32() * 1e3));
        }
        self.last = Some(now);
        let window = Duration::from_secs_f32(GRAPH_SECONDS);
        while self
            .times
            .front()
            .is_some_and(|(t, _)| now.duration_since(*t) > window)
        {
            self.times.pop_front();
        }
    }

    /// Frames per second over the graph's window (None before two frames).
    pub fn fps(&self) -> Option<f32> {
        let total: f32 = self.times.iter().map(|(_, ms)| ms).sum();
        (total > 0.0).then(|| self.times.len() as f32 * 1e3 / total)
    }

    /// The median frame time in ms.
    pub fn median_ms(&self) -> Option<f32> {
        let mut v: Vec<f32> = self.times.iter().map(|(_, ms)| *ms).collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f32::total_cmp);
        Some(v[v.len() / 2])
    }

    /// Draws the graph: one bar per frame, the height its time, lines at 16.7 and 33.3 ms.
    pub fn graph(&self, ui: &mut Ui) {
        let width = ui.available_width().clamp(120.0, 400.0);
        let (rect, _) = ui.allocate_exact_size(Vec2::new(width, 60.0), Sense::hover());
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 2.0, Color32::from_gray(30));
        let top = self.times.iter().map(|(_, ms)| *ms).fold(40.0f32, f32::max);
        let y = |ms: f32| rect.bottom() - rect.height() * (ms / top).min(1.0);
        for (ms, label) in [(1e3 / 60.0, "60 fps"), (1e3 / 30.0, "30 fps")] {
            painter.line_segment(
                [
                    Pos2::new(rect.left(), y(ms)),
                    Pos2::new(rect.right(), y(ms)),
                ],
                Stroke::new(1.0, Color32::from_gray(90)),
            );
            painter.text(
                Pos2::new(rect.left() + 2.0, y(ms)),
                egui::Align2::LEFT_BOTTOM,
                label,
                egui::FontId::proportional(9.0),
                Color32::from_gray(140),
            );
        }
        let Some((now, _)) = self.times.back() else {
            return;
        };
        let span = GRAPH_SECONDS;
        for (t, ms) in &self.times {
            let age = now.duration_since(*t).as_secs_f32();
            let x = rect.right() - rect.width() * age / span;
            painter.line_segment(
                [Pos2::new(x, rect.bottom()), Pos2::new(x, y(*ms))],
                Stroke::new(1.0, Color32::from_rgb(120, 200, 120)),
            );
        }
    }
}

/// The timing section's text rows: (label, value), the same rows from the first frame
/// ("-" until measured), so that nothing below them moves.
pub fn rows(frames: &FrameTimes, gpu: &GpuTimes) -> Vec<(String, String)> {
    let ms = |v: Option<f64>| v.map_or("-".into(), |ms| format!("{ms:.2} ms"));
    let mut out = Vec::new();
    out.push((
        "frame".into(),
        match (frames.fps(), frames.median_ms()) {
            (Some(fps), Some(ms)) => format!("{fps:.1} fps, median {ms:.2} ms"),
            _ => "-".into(),
        },
    ));
    out.push(("GPU frame".into(), ms(gpu.frame_ms)));
    for name in toonvk::renderer::PASS_NAMES
        .iter()
        .copied()
        .chain(["panel"])
    {
        let t = gpu.passes.iter().find(|(n, _)| *n == name).map(|(_, t)| *t);
        out.push((name.into(), ms(t)));
    }
    out.push((
        "outline faces".into(),
        match gpu.kept_faces {
            Some((kept, of)) => format!(
                "{kept} kept of {of} ({:.0} %){}",
                100.0 * kept as f64 / of.max(1) as f64,
                gpu.outline_lines
                    .map_or(String::new(), |e| format!(", {e} lines"))
            ),
            None => "- (not culled)".into(),
        },
    ));
    out.push((
        "segments".into(),
        gpu.segments.map_or("- (no lines extracted)".into(), |n| {
            format!("{n} extracted")
        }),
    ));
    out
}
