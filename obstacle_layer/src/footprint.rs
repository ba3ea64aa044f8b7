//! The robot footprint (no ROS): a polygon in the robot frame, made from a radius or given
//! vertices, and its vertices in the global frame at a robot pose (what Nav2's costmaps publish
//! as `published_footprint`).
//!
//! A circular footprint of radius r is, as Nav2's `makeFootprintFromRadius` makes it, the regular
//! polygon of [`CIRCLE_VERTICES`] vertices on the circle, the first one on the robot's +x axis and
//! the others counter-clockwise: every vertex is exactly r from the base origin, every edge midpoint
//! `r cos(pi / n)` from it (0.981 r for 16 vertices).

use crate::geometry::Pose2D;
use crate::layer::LayerError;

/// Vertices of the polygon approximating a circular footprint (16, as Nav2's).
pub const CIRCLE_VERTICES: usize = 16;

/// A footprint polygon in the robot (base) frame, vertices in order (m).
#[derive(Debug, Clone, PartialEq)]
pub struct Footprint {
    vertices_m: Vec<[f64; 2]>,
}

impl Footprint {
    /// The regular `vertices`-gon on the circle of `radius_m` around the base origin, the first
    /// vertex at (radius_m, 0). `radius_m` must be finite and >= 0 (0 gives every vertex at the
    /// origin) and `vertices` >= 3; the error names `robot_radius`.
    pub fn circle(radius_m: f64, vertices: usize) -> Result<Self, LayerError> {
        if !(radius_m.is_finite() && radius_m >= 0.0) {
            return Err(LayerError::Invalid {
                field: "robot_radius",
                message: format!("must be finite and >= 0 (got {radius_m})"),
            });
        }
        if vertices < 3 {
            return Err(LayerError::Invalid {
                field: "robot_radius",
                message: format!("a footprint polygon needs >= 3 vertices (got {vertices})"),
            });
        }
        let step = std::f64::consts::TAU / vertices as f64;
        let vertices_m = (0..vertices)
            .map(|i| {
                let (s, c) = (step * i as f64).sin_cos();
                [radius_m * c, radius_m * s]
            })
            .collect();
        Ok(Self { vertices_m })
    }

    /// A polygon from flat `[x, y, x, y, ...]` (m, base frame): at least 3 vertices, every value
    /// finite; the error names `footprint_points`.
    pub fn from_flat(points_m: &[f64]) -> Result<Self, LayerError> {
        let bad = |message: String| LayerError::Invalid {
            field: "footprint_points",
            message,
        };
        if !points_m.len().is_multiple_of(2) || points_m.len() < 6 {
            return Err(bad(format!(
                "must be flat [x, y, ...] with >= 3 vertices (got {} values)",
                points_m.len()
            )));
        }
        if let Some(i) = points_m.iter().position(|v| !v.is_finite()) {
            return Err(bad(format!("value {i} is not finite ({})", points_m[i])));
        }
        Ok(Self {
            vertices_m: points_m.chunks_exact(2).map(|c| [c[0], c[1]]).collect(),
        })
    }

    /// The vertices in the robot frame (m).
    pub fn vertices(&self) -> &[[f64; 2]] {
        &self.vertices_m
    }

    /// The vertices in the global frame with the robot at `robot` (m): `robot ∘ vertex`.
    pub fn at(&self, robot: Pose2D) -> Vec<[f64; 2]> {
        self.vertices_m
            .iter()
            .map(|v| {
                let p = robot.compose(&Pose2D::new(v[0], v[1], 0.0));
                [p.x_m, p.y_m]
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn a_circle_has_the_vertex_count_and_every_vertex_on_the_radius() {
        let f = Footprint::circle(0.3, CIRCLE_VERTICES).expect("valid");
        assert_eq!(f.vertices().len(), 16);
        for v in f.vertices() {
            assert!((v[0].hypot(v[1]) - 0.3).abs() < 1e-12, "{v:?}");
        }
        assert_eq!(f.vertices()[0], [0.3, 0.0]);
        // counter-clockwise, evenly spaced: vertex 4 of 16 is on +y
        assert!((f.vertices()[4][0]).abs() < 1e-12 && (f.vertices()[4][1] - 0.3).abs() < 1e-12);
        assert_eq!(Footprint::circle(1.0, 5).expect("valid").vertices().len(), 5);
    }

    #[test]
    fn at_a_pose_the_vertices_are_rotated_and_translated() {
        let f = Footprint::circle(0.5, 4).expect("valid");
        let w = f.at(Pose2D::new(1.0, -2.0, FRAC_PI_2));
        // robot +x points along world +y
        let want = [[1.0, -1.5], [0.5, -2.0], [1.0, -2.5], [1.5, -2.0]];
        for (got, want) in w.iter().zip(want) {
            assert!(
                (got[0] - want[0]).abs() < 1e-12 && (got[1] - want[1]).abs() < 1e-12,
                "{got:?} vs {want:?}"
            );
        }
        for v in f.at(Pose2D::new(3.0, 4.0, 2.0)) {
            assert!(((v[0] - 3.0).hypot(v[1] - 4.0) - 0.5).abs() < 1e-12);
        }
        let rect = Footprint::from_flat(&[0.4, 0.3, -0.4, 0.3, -0.4, -0.3, 0.4, -0.3]).expect("valid");
        let w = rect.at(Pose2D::new(0.0, 0.0, PI));
        assert!(
            (w[0][0] + 0.4).abs() < 1e-12 && (w[0][1] + 0.3).abs() < 1e-12,
            "{:?}",
            w[0]
        );
    }

    #[test]
    fn bad_footprints_name_their_parameter() {
        for r in [-0.1, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                Footprint::circle(r, 16),
                Err(LayerError::Invalid {
                    field: "robot_radius",
                    ..
                })
            ));
        }
        assert!(Footprint::circle(0.2, 2).is_err());
        for flat in [
            &[0.0, 0.0, 1.0, 0.0][..],
            &[0.0, 0.0, 1.0, 0.0, 1.0],
            &[0.0, 0.0, 1.0, 0.0, f64::NAN, 1.0],
        ] {
            assert!(matches!(
                Footprint::from_flat(flat),
                Err(LayerError::Invalid {
                    field: "footprint_points",
                    ..
                })
            ));
        }
        let zero = Footprint::circle(0.0, 16).expect("a point footprint is allowed");
        assert!(zero.vertices().iter().all(|v| v[0] == 0.0 && v[1] == 0.0));
    }
}
