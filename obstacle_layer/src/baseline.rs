//! The naive baseline the benchmark compares against: one circle of radius R per return within
//! d_max (what the layer would publish without clustering). Not used by the node.

use crate::geometry::Circle;
use crate::layer::{is_return, LayerSettings, ScanPlacement, ScanView};

/// One circle of radius `safety_radius_m` per return ([`is_return`]) within `d_max_m` of the
/// base, with the laser and the base placed `at`; appended to `out`.
pub fn one_circle_per_point(scan: &ScanView<'_>, at: ScanPlacement, settings: &LayerSettings, out: &mut Vec<Circle>) {
    let (lw, robot) = (at.sensor, at.base);
    let d2 = settings.d_max_m * settings.d_max_m;
    for (k, r) in scan.ranges_m.iter().enumerate() {
        let r = *r as f64;
        if !is_return(r, scan.range_min_m, scan.range_max_m) {
            continue;
        }
        let a = lw.yaw_rad + scan.angle_min_rad + scan.angle_increment_rad * k as f64;
        let (x, y) = (lw.x_m + r * a.cos(), lw.y_m + r * a.sin());
        if (x - robot.x_m).powi(2) + (y - robot.y_m).powi(2) <= d2 {
            out.push(Circle::new(x, y, settings.safety_radius_m));
        }
    }
}
