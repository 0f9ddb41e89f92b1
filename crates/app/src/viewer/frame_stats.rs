//! Frame times of the viewer: wall clock between successive presents (so present and
//! everything else in the loop are included), kept in a fixed ring so that recording a
//! frame never allocates; summarised when the viewer exits.

use std::time::Instant;

/// Frame intervals kept (the latest ones).
const KEEP: usize = 4096;

/// The intervals between presents.
pub struct FrameStats {
    last: Option<Instant>,
    times_ms: Vec<f64>,
    next: usize,
    frames: u64,
}

impl Default for FrameStats {
    fn default() -> Self {
        Self {
            last: None,
            times_ms: Vec::with_capacity(KEEP),
            next: 0,
            frames: 0,
        }
    }
}

impl FrameStats {
    /// A frame was presented now. The first frame only starts the clock (it includes
    /// start-up and building the pipelines).
    pub fn presented(&mut self) {
        let now = Instant::now();
        self.frames += 1;
        if let Some(last) = self.last.replace(now) {
            let ms = (now - last).as_secs_f64() * 1e3;
            if self.times_ms.len() < KEEP {
                self.times_ms.push(ms);
            } else {
                self.times_ms[self.next] = ms;
                self.next = (self.next + 1) % KEEP;
            }
        }
    }

    /// Frames presented, median and 95th-percentile interval (ms), frames per second
    /// (from the median); None before two frames.
    pub fn summary(&self) -> Option<(u64, f64, f64, f64)> {
        if self.times_ms.is_empty() {
            return None;
        }
        let mut t = self.times_ms.clone();
        t.sort_by(f64::total_cmp);
        let at = |q: f64| t[((q * t.len() as f64).ceil() as usize).clamp(1, t.len()) - 1];
        let median = at(0.5);
        Some((self.frames, median, at(0.95), 1000.0 / median))
    }

    /// The line printed at exit.
    pub fn line(&self) -> String {
        match self.summary() {
            Some((frames, median, p95, fps)) => format!(
                "frames: {frames}, frame time median {median:.2} ms, p95 {p95:.2} ms, {fps:.1} fps (wall clock between presents, first frame excluded)"
            ),
            None => format!(
                "frames: {}, too few to time (wall clock between presents)",
                self.frames
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ring_keeps_the_latest_intervals_without_growing() {
        let mut s = FrameStats::default();
        for _ in 0..KEEP + 10 {
            s.presented();
        }
        assert_eq!(s.times_ms.len(), KEEP);
        assert_eq!(s.times_ms.capacity(), KEEP);
        let (frames, median, p95, fps) = s.summary().unwrap();
        assert_eq!(frames, KEEP as u64 + 10);
        assert!(median <= p95 && fps > 0.0);
    }
}
