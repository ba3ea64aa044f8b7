//! The naive baseline the benchmark compares against: one circle of radius R per valid point
//! within d_max (what the layer would publish without clustering). Not used by the node.

use crate::geometry::{Circle, Pose2D};
use crate::layer::{LayerSettings, ScanView};

/// One circle of radius `safety_radius_m` per valid beam within `d_max_m` of the robot, with
/// the laser at `mount` on a robot at `robot`; appended to `out`.
pub fn one_circle_per_point(
    scan: &ScanView<'_>,
    mount: Pose2D,
    robot: Pose2D,
    settings: &LayerSettings,
    out: &mut Vec<Circle>,
) {
    let lw = robot.compose(&mount);
    let d2 = settings.d_max_m * settings.d_max_m;
    for (k, r) in scan.ranges_m.iter().enumerate() {
        let r = *r as f64;
        if !(r.is_finite() && r >= scan.range_min_m && r <= scan.range_max_m) {
            continue;
        }
        let a = lw.yaw_rad + scan.angle_min_rad + scan.angle_increment_rad * k as f64;
        let (x, y) = (lw.x_m + r * a.cos(), lw.y_m + r * a.sin());
        if (x - robot.x_m).powi(2) + (y - robot.y_m).powi(2) <= d2 {
            out.push(Circle::new(x, y, settings.safety_radius_m));
        }
    }
}
