//! `GetPoseFromPath` (Nav2's action, ID, ports and default): writes pose `index` of `path` to
//! `pose` (a negative index counts from the end: -1 is the last pose), its frame the path's when
//! the pose has none. FAILURE for an empty path or an index out of range.
//!
//! Usage in XML:
//! ```xml
//! <GetPoseFromPath path="{path}" index="-1" pose="{path_end}"/>
//! ```

use bt_runtime::ports::{input_port, output_port};
use bt_runtime::{Factory, NodeStatus, PortSpec, TickContext, TickError};

use crate::types::{PathPort, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "GetPoseFromPath";

/// Ports (Nav2's).
pub const PORTS: &[PortSpec] = &[
    input_port::<PathPort>("path").describe("Path to extract pose from"),
    output_port::<PosePort>("pose").describe("Stamped Extracted Pose"),
    input_port::<i32>("index")
        .default_value("0")
        .describe("Index of pose to extract from. -1 is end of list"),
];

/// Registers `GetPoseFromPath`.
pub fn register(f: &mut Factory, _cx: &NavContext) {
    f.register_sync_action(
        ID,
        PORTS,
        |ctx: &mut TickContext<'_>| -> Result<NodeStatus, TickError> {
            let Some(path) = ctx.try_input::<PathPort>("path")?.map(|p| p.0) else {
                return Ok(NodeStatus::Failure);
            };
            let index: i32 = ctx.get_input("index")?;
            let n = i64::try_from(path.poses.len()).unwrap_or(i64::MAX);
            let i = if index < 0 {
                n + i64::from(index)
            } else {
                i64::from(index)
            };
            let Some(mut pose) = usize::try_from(i).ok().and_then(|i| path.poses.get(i)).cloned() else {
                return Ok(NodeStatus::Failure);
            };
            if pose.header.frame_id.is_empty() {
                pose.header.frame_id = path.header.frame_id.clone();
            }
            ctx.set_output("pose", PosePort(pose))?;
            Ok(NodeStatus::Success)
        },
    );
}
