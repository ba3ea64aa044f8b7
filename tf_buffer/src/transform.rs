//! Rigid transforms: the unchecked input form (as on the wire), its validation into an
//! `Isometry3`, interpolation (linear translation, SLERP rotation) and the planar helpers the
//! mecanum stack uses (x, y, yaw).

use crate::error::InvalidArgument;
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};

/// Quaternions shorter than this are refused as zero (no rotation can be made of them); longer
/// ones are normalised.
pub const MIN_QUATERNION_NORM: f64 = 1e-6;

/// A transform as received (geometry_msgs/Transform): translation (m) and a rotation quaternion
/// that need not be of unit length. `set_transform` validates it (finite, non-zero quaternion)
/// and normalises the rotation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RawTransform {
    /// Translation of the child's origin in the parent frame (m).
    pub translation: Vector3<f64>,
    /// Rotation of the child frame in the parent frame (any length; normalised when stored).
    pub rotation: Quaternion<f64>,
}

impl RawTransform {
    /// From a translation `[x, y, z]` (m) and a quaternion in the wire's order `[x, y, z, w]`.
    pub fn new(translation_m: [f64; 3], rotation_xyzw: [f64; 4]) -> Self {
        let [x, y, z, w] = rotation_xyzw;
        Self {
            translation: Vector3::from(translation_m),
            rotation: Quaternion::new(w, x, y, z),
        }
    }

    /// A planar transform: translation (x, y, 0) and a rotation of `yaw_rad` about +z.
    pub fn planar(x_m: f64, y_m: f64, yaw_rad: f64) -> Self {
        planar(x_m, y_m, yaw_rad).into()
    }

    /// The validated rigid transform: NaN/inf anywhere or a quaternion shorter than
    /// [`MIN_QUATERNION_NORM`] is refused, naming the edge; a finite non-unit quaternion is
    /// normalised.
    pub fn to_isometry(&self, parent: &str, child: &str) -> Result<Isometry3<f64>, InvalidArgument> {
        let finite =
            self.translation.iter().all(|v| v.is_finite()) && self.rotation.coords.iter().all(|v| v.is_finite());
        if !finite {
            return Err(InvalidArgument::NonFiniteTransform {
                parent: parent.to_string(),
                child: child.to_string(),
            });
        }
        let norm = self.rotation.norm();
        if norm < MIN_QUATERNION_NORM {
            return Err(InvalidArgument::ZeroQuaternion {
                parent: parent.to_string(),
                child: child.to_string(),
                norm,
            });
        }
        let rotation = UnitQuaternion::new_unchecked(self.rotation / norm);
        Ok(Isometry3::from_parts(Translation3::from(self.translation), rotation))
    }
}

impl From<Isometry3<f64>> for RawTransform {
    fn from(iso: Isometry3<f64>) -> Self {
        Self {
            translation: iso.translation.vector,
            rotation: iso.rotation.into_inner(),
        }
    }
}

/// Spherical linear interpolation from `a` (`t = 0`) to `b` (`t = 1`) along the shorter arc
/// (`q` and `-q` are one rotation); nearly equal rotations are interpolated linearly and
/// renormalised, where SLERP's formula loses precision.
pub fn slerp(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>, t: f64) -> UnitQuaternion<f64> {
    let (qa, mut qb) = (a.coords, b.coords);
    let mut cos = qa.dot(&qb);
    if cos < 0.0 {
        qb = -qb;
        cos = -cos;
    }
    let coords = if cos > 1.0 - 1e-9 {
        qa * (1.0 - t) + qb * t
    } else {
        let angle = cos.min(1.0).acos();
        let sin = angle.sin();
        qa * (((1.0 - t) * angle).sin() / sin) + qb * ((t * angle).sin() / sin)
    };
    UnitQuaternion::new_normalize(Quaternion::from(coords))
}

/// Interpolates between two rigid transforms: translation linearly, rotation by [`slerp`]; `t`
/// in `[0, 1]` (0 gives `a`, 1 gives `b`).
pub fn interpolate(a: &Isometry3<f64>, b: &Isometry3<f64>, t: f64) -> Isometry3<f64> {
    let translation = a.translation.vector.lerp(&b.translation.vector, t);
    Isometry3::from_parts(Translation3::from(translation), slerp(&a.rotation, &b.rotation, t))
}

/// The planar transform (x, y, 0) with a rotation of `yaw_rad` about +z.
pub fn planar(x_m: f64, y_m: f64, yaw_rad: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(x_m, y_m, 0.0),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw_rad),
    )
}

/// Yaw (rad, in (-pi, pi]) of a rotation: the z angle of its z-y-x (yaw-pitch-roll)
/// decomposition, which for a rotation about z alone is that rotation's angle.
pub fn yaw_rad(rotation: &UnitQuaternion<f64>) -> f64 {
    let q = rotation.quaternion();
    (2.0 * (q.w * q.k + q.i * q.j)).atan2(1.0 - 2.0 * (q.j * q.j + q.k * q.k))
}

/// The planar part of a transform: `(x_m, y_m, yaw_rad)`; z and any tilt are dropped (see
/// [`tilt_rad`] to check they are negligible).
pub fn xy_yaw(iso: &Isometry3<f64>) -> (f64, f64, f64) {
    let t = &iso.translation.vector;
    (t.x, t.y, yaw_rad(&iso.rotation))
}

/// How far (rad) a transform tilts the z axis: 0 for a rotation about z alone. A laser mounted
/// with a tilt of more than a few degrees does not scan the plane the planar stack assumes.
pub fn tilt_rad(iso: &Isometry3<f64>) -> f64 {
    let z = iso.rotation * Vector3::z();
    z.z.clamp(-1.0, 1.0).acos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn non_unit_quaternions_are_normalised_and_zero_or_nan_refused() {
        let iso = RawTransform::new([1.0, 2.0, 3.0], [0.0, 0.0, 2.0, 2.0])
            .to_isometry("p", "c")
            .unwrap();
        assert!((iso.rotation.norm() - 1.0).abs() < 1e-12);
        assert!((yaw_rad(&iso.rotation) - FRAC_PI_2).abs() < 1e-12);
        assert!(matches!(
            RawTransform::new([0.0; 3], [0.0; 4]).to_isometry("p", "c"),
            Err(InvalidArgument::ZeroQuaternion { .. })
        ));
        for bad in [
            RawTransform::new([f64::NAN, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]),
            RawTransform::new([0.0; 3], [0.0, 0.0, f64::INFINITY, 1.0]),
        ] {
            let e = bad.to_isometry("odom", "base_link").unwrap_err();
            assert_eq!(
                e.to_string(),
                "transform `odom` -> `base_link` refused: NaN or infinity in its translation or rotation"
            );
        }
    }

    #[test]
    fn slerp_takes_the_short_way_and_hits_its_endpoints() {
        let a = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.9 * PI);
        let b = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), -0.9 * PI);
        // 0.9 pi to -0.9 pi the short way passes through pi, not through 0
        let mid = slerp(&a, &b, 0.5);
        assert!((yaw_rad(&mid).abs() - PI).abs() < 1e-9, "{}", yaw_rad(&mid));
        assert!(slerp(&a, &b, 0.0).angle_to(&a) < 1e-9);
        assert!(slerp(&a, &b, 1.0).angle_to(&b) < 1e-9);
        // -q is the same rotation as q
        let neg = UnitQuaternion::new_unchecked(-a.into_inner());
        assert!(slerp(&a, &neg, 0.5).angle_to(&a) < 1e-9);
        // nearly equal rotations: the linear branch
        let c = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.9 * PI + 1e-7);
        assert!((yaw_rad(&slerp(&a, &c, 0.5)) - (0.9 * PI + 0.5e-7)).abs() < 1e-12);
    }

    #[test]
    fn planar_helpers_round_trip_and_measure_tilt() {
        let iso = planar(1.5, -2.0, 3.0);
        let (x, y, yaw) = xy_yaw(&iso);
        assert_eq!((x, y), (1.5, -2.0));
        assert!((yaw - 3.0).abs() < 1e-12);
        assert!(tilt_rad(&iso) < 1e-12);
        let tilted = Isometry3::from_parts(
            Translation3::identity(),
            UnitQuaternion::from_euler_angles(0.1, 0.0, 0.5),
        );
        assert!((tilt_rad(&tilted) - 0.1).abs() < 1e-12);
        assert!((yaw_rad(&tilted.rotation) - 0.5).abs() < 1e-12);
    }
}
