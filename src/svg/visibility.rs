//! Hidden-line removal against the depth buffer: a segment is projected with the frame's
//! matrices and sampled every half pixel; a sample is visible where its depth passes the
//! depth test (less or equal) at its pixel or one of the eight around it (the GPU draws
//! the line `width` pixels wide, so a line beside an edge shows where its centre does not).
//! The depth buffer holds the surface pushed back by the model pass's depth bias, as the
//! GPU's line pass saw it.

use glam::{Vec3, Vec4};

use super::chain::Piece;
use crate::passes::lines::SegmentData;

/// Depth slack of the test (the buffer's rounding).
const DEPTH_EPSILON: f32 = 1e-6;

/// A frame's projection and depth buffer.
pub struct Screen<'a> {
    /// Object to clip space.
    pub mvp: glam::Mat4,
    /// Size in pixels.
    pub width: u32,
    /// Size in pixels.
    pub height: u32,
    /// Depth per pixel, top row first.
    pub depth: &'a [f32],
}

impl Screen<'_> {
    /// `p` (object space) in pixels (x right, y down) and depth (0..1), if it is in front
    /// of the eye.
    pub fn project(&self, p: Vec3) -> Option<Vec3> {
        let c: Vec4 = self.mvp * p.extend(1.0);
        if c.w <= 1e-9 {
            return None;
        }
        let n = c.truncate() / c.w;
        Some(Vec3::new(
            (n.x + 1.0) * 0.5 * self.width as f32,
            (1.0 - n.y) * 0.5 * self.height as f32,
            n.z,
        ))
    }

    /// Whether a point at pixel position (x, y) and depth z passes the depth test at its
    /// pixel or a neighbour.
    pub fn visible(&self, x: f32, y: f32, z: f32) -> bool {
        if !(0.0..=1.0).contains(&z) {
            return false;
        }
        let (px, py) = (x.floor() as i64, y.floor() as i64);
        let (w, h) = (self.width as i64, self.height as i64);
        if px < 0 || py < 0 || px >= w || py >= h {
            return false;
        }
        for dy in -1..=1 {
            for dx in -1..=1 {
                let (qx, qy) = (px + dx, py + dy);
                if qx < 0 || qy < 0 || qx >= w || qy >= h {
                    continue;
                }
                if z <= self.depth[(qy * w + qx) as usize] + DEPTH_EPSILON {
                    return true;
                }
            }
        }
        false
    }

    /// The visible parts of `s`, in pixels, with the fade interpolated along the screen
    /// (as the GPU's `noperspective` interpolation does).
    pub fn visible_pieces(&self, s: &SegmentData) -> Vec<Piece> {
        let (Some(a), Some(b)) = (self.project(Vec3::from(s.a)), self.project(Vec3::from(s.b)))
        else {
            return Vec::new();
        };
        let [fa, fb] = s.alphas();
        let len = (b.truncate() - a.truncate()).length();
        let steps = ((len / 0.5).ceil() as usize).clamp(1, 100_000);
        let at = |i: usize| {
            let t = i as f32 / steps as f32;
            (a.lerp(b, t), fa + (fb - fa) * t)
        };
        let mut out = Vec::new();
        let mut start: Option<(Vec3, f32)> = None;
        let mut last: Option<(Vec3, f32)> = None;
        for i in 0..=steps {
            let (p, alpha) = at(i);
            if self.visible(p.x, p.y, p.z) {
                if start.is_none() {
                    start = Some((p, alpha));
                }
                last = Some((p, alpha));
            } else if let (Some(s0), Some(s1)) = (start.take(), last.take()) {
                out.push(Piece::new(s0, s1));
            }
        }
        if let (Some(s0), Some(s1)) = (start, last) {
            out.push(Piece::new(s0, s1));
        }
        out.retain(|p| p.alpha[0].max(p.alpha[1]) > 1.0 / 255.0);
        out
    }
}
