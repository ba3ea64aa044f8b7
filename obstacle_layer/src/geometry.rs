//! Planar geometry of the obstacle layer: poses and circles (m, rad), no ROS.

/// A planar pose: position (m) and yaw (rad, counter-clockwise).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose2D {
    /// x (m).
    pub x_m: f64,
    /// y (m).
    pub y_m: f64,
    /// Yaw (rad).
    pub yaw_rad: f64,
}

impl Pose2D {
    /// Makes a pose.
    pub fn new(x_m: f64, y_m: f64, yaw_rad: f64) -> Self {
        Self { x_m, y_m, yaw_rad }
    }

    /// `self ∘ other`: a pose given in this pose's frame, in the parent frame.
    pub fn compose(&self, other: &Pose2D) -> Pose2D {
        let (s, c) = self.yaw_rad.sin_cos();
        Pose2D {
            x_m: self.x_m + c * other.x_m - s * other.y_m,
            y_m: self.y_m + s * other.x_m + c * other.y_m,
            yaw_rad: self.yaw_rad + other.yaw_rad,
        }
    }

    /// True when every field is finite.
    pub fn is_finite(&self) -> bool {
        self.x_m.is_finite() && self.y_m.is_finite() && self.yaw_rad.is_finite()
    }

    /// Yaw of a unit quaternion (x, y, z, w) about +z.
    pub fn yaw_from_quaternion(x: f64, y: f64, z: f64, w: f64) -> f64 {
        (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z))
    }
}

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
