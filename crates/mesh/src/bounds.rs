//! Axis-aligned bounds and the bounding sphere that the camera frames.

use glam::Vec3;

/// Axis-aligned bounding box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Minimum corner.
    pub min: [f32; 3],
    /// Maximum corner.
    pub max: [f32; 3],
    /// Distance from [`Bounds::center`] to the farthest point (the bounding sphere).
    pub sphere_radius: f32,
}

impl Bounds {
    /// Bounds of a set of points (a unit box around the origin if there are none).
    pub fn of(points: impl IntoIterator<Item = [f32; 3]>) -> Self {
        let points: Vec<Vec3> = points.into_iter().map(Vec3::from).collect();
        let mut min = Vec3::splat(f32::INFINITY);
        let mut max = Vec3::splat(f32::NEG_INFINITY);
        for &p in &points {
            min = min.min(p);
            max = max.max(p);
        }
        if min.x > max.x {
            return Self {
                min: [-1.0; 3],
                max: [1.0; 3],
                sphere_radius: 3f32.sqrt(),
            };
        }
        let center = (min + max) * 0.5;
        let sphere_radius = points
            .iter()
            .map(|p| p.distance(center))
            .fold(0.0f32, f32::max);
        Self {
            min: min.into(),
            max: max.into(),
            sphere_radius,
        }
    }

    /// Centre of the box.
    pub fn center(&self) -> Vec3 {
        (Vec3::from(self.min) + Vec3::from(self.max)) * 0.5
    }

    /// Radius of the sphere about [`Bounds::center`] that holds every point (never 0; a
    /// model of any size the loader accepts keeps its own).
    pub fn radius(&self) -> f32 {
        self.sphere_radius.max(1e-30)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_of_points() {
        let b = Bounds::of([[0.0, 0.0, 0.0], [2.0, -2.0, 1.0]]);
        assert_eq!(b.min, [0.0, -2.0, 0.0]);
        assert_eq!(b.max, [2.0, 0.0, 1.0]);
        assert_eq!(b.center(), Vec3::new(1.0, -1.0, 0.5));
        assert!((b.radius() - 1.5).abs() < 1e-6);
        let b = Bounds::of([
            [-1.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
        ]);
        assert!(
            (b.radius() - 1.0).abs() < 1e-6,
            "the sphere, not the box's corner"
        );
    }
}
