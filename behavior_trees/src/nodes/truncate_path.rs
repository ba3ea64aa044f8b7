//! `TruncatePath` (Nav2's action, ID, ports and default): writes to `output_path` the
//! `input_path` without its poses within `distance` m (planar, straight line) of its last pose,
//! keeping at least two poses, and turns the new last pose to face the removed end point (so a
//! robot stopping there faces the goal, e.g. a person to follow). An empty or unset path is
//! written unchanged. Always SUCCESS.
//!
//! Usage in XML (stop 1 m before the goal):
//! ```xml
//! <TruncatePath distance="1.0" input_path="{path}" output_path="{truncated_path}"/>
//! ```

use bt_runtime::ports::{input_port, output_port};
use bt_runtime::{Factory, NodeStatus, PortSpec, TickContext, TickError};
use interfaces::nav_msgs::Path;

use crate::types::{planar_distance, PathPort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "TruncatePath";

/// Ports (Nav2's).
pub const PORTS: &[PortSpec] = &[
    input_port::<PathPort>("input_path").describe("Original Path"),
    output_port::<PathPort>("output_path").describe("Path truncated to a certain distance"),
    input_port::<f64>("distance")
        .default_value("1.0")
        .describe("distance (m)"),
];

/// Nav2's truncation of `path` by `distance` m before its end.
pub fn truncate(mut path: Path, distance: f64) -> Path {
    let Some(last) = path.poses.last().cloned() else {
        return path;
    };
    while path.poses.len() > 2 && path.poses.last().is_some_and(|p| planar_distance(p, &last) < distance) {
        path.poses.pop();
    }
    if let Some(end) = path.poses.last_mut() {
        let dx = last.pose.position.x - end.pose.position.x;
        let dy = last.pose.position.y - end.pose.position.y;
        // atan2(0, 0) = 0: a path of one pose, or nothing removed, faces +x as Nav2's.
        end.pose.orientation = interfaces::yaw_to_quaternion(dy.atan2(dx));
    }
    path
}

/// Registers `TruncatePath`.
pub fn register(f: &mut Factory, _cx: &NavContext) {
    f.register_sync_action(
        ID,
        PORTS,
        |ctx: &mut TickContext<'_>| -> Result<NodeStatus, TickError> {
            let distance: f64 = ctx.get_input("distance")?;
            if !distance.is_finite() {
                return Err(ctx.error(format!("distance must be a finite number of metres, got {distance}")));
            }
            let path = ctx
                .try_input::<PathPort>("input_path")?
                .map(|p| p.0)
                .unwrap_or_default();
            ctx.set_output("output_path", PathPort(truncate(path, distance)))?;
            Ok(NodeStatus::Success)
        },
    );
}
