//! Planar geometry every crate shares, defined once (no ROS): angle wrapping, the planar pose,
//! the distance from a point to a segment, the yaw of a quaternion.

use std::f64::consts::PI;

/// Wraps an angle (rad) into `[-pi, pi]`: an odd multiple of pi keeps its sign (`pi` stays
/// `pi`, `-pi` stays `-pi`); non-finite input is returned unchanged.
pub fn wrap_angle(a: f64) -> f64 {
    if !a.is_finite() {
        return a;
    }
    let w = (a + PI).rem_euclid(2.0 * PI) - PI;
    // rem_euclid maps +pi to -pi; keep +pi for positive inputs.
    if w == -PI && a > 0.0 {
        PI
    } else {
        w
    }
}

/// Distance (m) from point `p` to the segment `a`-`b` (a point when `a == b`).
pub fn point_segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a[0] + t * dx - p[0]).hypot(a[1] + t * dy - p[1])
}

/// Yaw (rad) of a unit quaternion (x, y, z, w) about +z.
pub fn yaw_from_quaternion(x: f64, y: f64, z: f64, w: f64) -> f64 {
    (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z))
}

/// A planar pose: position (m) and yaw (rad, counter-clockwise).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose2D {
    /// x (m).
    pub x_m: f64,
    /// y (m).
    pub y_m: f64,
    /// Yaw (rad), counter-clockwise.
    pub yaw_rad: f64,
}

impl Pose2D {
    /// Makes a pose.
    pub fn new(x_m: f64, y_m: f64, yaw_rad: f64) -> Self {
        Self { x_m, y_m, yaw_rad }
    }

    /// `self ∘ other`: `other` expressed in the frame of `self`, brought to the parent frame
    /// (yaw wrapped with [`wrap_angle`]).
    pub fn compose(&self, other: &Pose2D) -> Pose2D {
        let (x_m, y_m) = self.transform_point(other.x_m, other.y_m);
        Pose2D {
            x_m,
            y_m,
            yaw_rad: wrap_angle(self.yaw_rad + other.yaw_rad),
        }
    }

    /// A point given in this pose's frame, in the parent frame.
    pub fn transform_point(&self, x_m: f64, y_m: f64) -> (f64, f64) {
        let (s, c) = self.yaw_rad.sin_cos();
        (self.x_m + c * x_m - s * y_m, self.y_m + s * x_m + c * y_m)
    }

    /// True when every field is finite.
    pub fn is_finite(&self) -> bool {
        self.x_m.is_finite() && self.y_m.is_finite() && self.yaw_rad.is_finite()
    }

    /// Yaw of a unit quaternion (x, y, z, w) about +z (see [`yaw_from_quaternion`]).
    pub fn yaw_from_quaternion(x: f64, y: f64, z: f64, w: f64) -> f64 {
        yaw_from_quaternion(x, y, z, w)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_angle_lands_in_minus_pi_to_pi_and_keeps_the_sign_of_odd_multiples() {
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((wrap_angle(-3.0 * PI / 2.0) - PI / 2.0).abs() < 1e-12);
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), -PI);
        assert_eq!(wrap_angle(3.0 * PI), PI);
        assert!((wrap_angle(7.0 * 2.0 * PI + 0.1) - 0.1).abs() < 1e-9);
        assert_eq!(wrap_angle(0.0), 0.0);
        assert!(wrap_angle(f64::NAN).is_nan());
        for k in -20..=20 {
            let a = f64::from(k) * 0.7;
            let w = wrap_angle(a);
            assert!((-PI..=PI).contains(&w), "{a} -> {w}");
            let turns = (a - w) / (2.0 * PI);
            assert!(
                (turns - turns.round()).abs() < 1e-9,
                "{a} -> {w}: not a whole number of turns"
            );
        }
    }

    #[test]
    fn segment_distance_projects_inside_and_clamps_at_the_ends() {
        let (a, b) = ([0.0, 0.0], [2.0, 0.0]);
        assert!((point_segment_distance([1.0, 1.0], a, b) - 1.0).abs() < 1e-12);
        assert!((point_segment_distance([3.0, 0.0], a, b) - 1.0).abs() < 1e-12);
        assert!((point_segment_distance([-3.0, 4.0], a, b) - 5.0).abs() < 1e-12);
        assert!((point_segment_distance([1.0, 1.0], a, a) - 2f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn poses_compose_and_quaternions_give_their_yaw() {
        let robot = Pose2D::new(1.0, 2.0, PI / 2.0);
        let laser = Pose2D::new(0.5, 0.0, PI);
        let w = robot.compose(&laser);
        assert!((w.x_m - 1.0).abs() < 1e-12 && (w.y_m - 2.5).abs() < 1e-12);
        assert!((w.yaw_rad + PI / 2.0).abs() < 1e-12, "wrapped: {}", w.yaw_rad);
        let h = 0.3f64;
        assert!((yaw_from_quaternion(0.0, 0.0, h.sin(), h.cos()) - 2.0 * h).abs() < 1e-12);
        assert!(!Pose2D::new(f64::NAN, 0.0, 0.0).is_finite());
    }
}
