//! Planar geometry of the obstacle layer: circles (m), and the shared planar pose of
//! [`mecanum_base::geometry`]; no ROS.

pub use mecanum_base::geometry::Pose2D;

/// A circle in the world frame (m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Circle {
    /// Centre x (m).
    pub x_m: f64,
    /// Centre y (m).
    pub y_m: f64,
    /// Radius (m).
    pub radius_m: f64,
}

impl Circle {
    /// Makes a circle.
    pub fn new(x_m: f64, y_m: f64, radius_m: f64) -> Self {
        Self { x_m, y_m, radius_m }
    }

    /// Distance (m) from the centre to a point.
    pub fn distance_to(&self, x_m: f64, y_m: f64) -> f64 {
        (self.x_m - x_m).hypot(self.y_m - y_m)
    }
}
