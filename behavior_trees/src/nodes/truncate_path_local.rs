//! `TruncatePathLocal` (Nav2's action, ID, ports and defaults): writes to `output_path` the part
//! of `input_path` around the robot: from the path pose closest to the robot, poses up to
//! `distance_forward` m ahead and `distance_backward` m behind, measured along the path. The
//! robot pose is `pose` when given, else `robot_frame` in the path's frame
//! ([`crate::NavState::robot_pose_in`]); none: FAILURE. Closeness is the planar distance plus
//! `angular_distance_weight` times the heading difference (rad). With a finite
//! `max_robot_pose_search_dist` the search for the closest pose starts at the previous one and
//! looks that far ahead along the path (so a path crossing itself is followed in order) until the
//! input path changes. `transform_tolerance` is accepted for Nav2 trees; the TF source decides
//! how old a transform may be. An empty path is written unchanged. Otherwise SUCCESS.
//!
//! Usage in XML (a local window for the controller):
//! ```xml
//! <TruncatePathLocal input_path="{path}" output_path="{local_path}"
//!                    distance_forward="3.0" distance_backward="1.0" robot_frame="base_link"/>
//! ```

use bt_runtime::ports::{input_port, output_port};
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};
use interfaces::geometry_msgs::PoseStamped;
use interfaces::nav_msgs::Path;

use crate::state::NavState;
use crate::types::{planar_distance, PathPort, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "TruncatePathLocal";

/// Ports (Nav2's).
pub const PORTS: &[PortSpec] = &[
    input_port::<PathPort>("input_path").describe("Original Path"),
    output_port::<PathPort>("output_path").describe("Path truncated to a certain distance around robot"),
    input_port::<f64>("distance_forward")
        .default_value("8.0")
        .describe("Distance in forward direction (m)"),
    input_port::<f64>("distance_backward")
        .default_value("4.0")
        .describe("Distance in backward direction (m)"),
    input_port::<String>("robot_frame")
        .default_value("base_link")
        .describe("Robot base frame id"),
    input_port::<f64>("transform_tolerance")
        .default_value("0.2")
        .describe("Transform lookup tolerance (s)"),
    input_port::<PosePort>("pose").describe("Manually specified pose to be used if overriding current robot pose"),
    input_port::<f64>("angular_distance_weight")
        .default_value("0.0")
        .describe("Weight of angular distance relative to positional distance when finding which path pose is closest to robot"),
    input_port::<f64>("max_robot_pose_search_dist")
        .default_value("inf")
        .describe("Maximum forward integrated distance along the path (starting from the last detected pose) to bound the search for the closest pose to the robot; infinite: the whole path"),
];

/// Nav2's `first_after_integrated_distance` over `poses[from..]` (forward) or
/// `poses[..=from]` (backward): the index of the first pose past `limit` m along the path from
/// `from`, or one past the end (`poses.len()` forward, `-1` as `None` backward).
fn first_past(poses: &[PoseStamped], from: usize, limit: f64, forward: bool) -> Option<usize> {
    let mut along = 0.0;
    if forward {
        for k in from..poses.len().saturating_sub(1) {
            along += planar_distance(&poses[k], &poses[k + 1]);
            if along > limit {
                return Some(k + 1);
            }
        }
        Some(poses.len())
    } else {
        for k in (1..=from).rev() {
            along += planar_distance(&poses[k], &poses[k - 1]);
            if along > limit {
                return Some(k - 1);
            }
        }
        None
    }
}

/// Planar distance plus `w` times the shortest rotation between the orientations (rad).
fn pose_distance(a: &PoseStamped, b: &PoseStamped, w: f64) -> f64 {
    let (qa, qb) = (&a.pose.orientation, &b.pose.orientation);
    let norms = ((qa.x * qa.x + qa.y * qa.y + qa.z * qa.z + qa.w * qa.w)
        * (qb.x * qb.x + qb.y * qb.y + qb.z * qb.z + qb.w * qb.w))
        .sqrt();
    let dot = (qa.x * qb.x + qa.y * qb.y + qa.z * qb.z + qa.w * qb.w).abs();
    let angle = if norms > 0.0 {
        2.0 * (dot / norms).min(1.0).acos()
    } else {
        0.0
    };
    let da = w * angle;
    planar_distance(a, b).hypot(da)
}

/// The node.
#[derive(Debug)]
pub struct TruncatePathLocal {
    state: NavState,
    path: Path,
    /// Where the search for the closest pose starts (pruning on).
    search_from: usize,
}

impl TreeNode for TruncatePathLocal {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let forward: f64 = ctx.get_input("distance_forward")?;
        let backward: f64 = ctx.get_input("distance_backward")?;
        let w: f64 = ctx.get_input("angular_distance_weight")?;
        let max_search: f64 = ctx.get_input("max_robot_pose_search_dist")?;
        for (name, v) in [
            ("distance_forward", forward),
            ("distance_backward", backward),
            ("angular_distance_weight", w),
        ] {
            if !v.is_finite() {
                return Err(ctx.error(format!("{name} must be a finite number, got {v}")));
            }
        }
        if max_search.is_nan() {
            return Err(ctx.error("max_robot_pose_search_dist must be a number (inf: no bound), got NaN"));
        }
        let pruning = max_search.is_finite();
        let new_path = ctx
            .try_input::<PathPort>("input_path")?
            .map(|p| p.0)
            .unwrap_or_default();
        if !pruning || new_path != self.path {
            self.path = new_path;
            self.search_from = 0;
        }
        let robot = match ctx.try_input::<PosePort>("pose")? {
            Some(p) => p.0,
            None => {
                let frame: String = ctx.get_input("robot_frame")?;
                match self.state.robot_pose_in(&self.path.header.frame_id, &frame) {
                    Ok(p) => p,
                    Err(e) => {
                        tracing::warn!("{}: failed to look up the current robot pose: {e}", ctx.path());
                        return Ok(NodeStatus::Failure);
                    }
                }
            }
        };
        let poses = &self.path.poses;
        if poses.is_empty() {
            ctx.set_output("output_path", PathPort(self.path.clone()))?;
            return Ok(NodeStatus::Success);
        }
        let from = self.search_from.min(poses.len() - 1);
        let end = if pruning {
            first_past(poses, from, max_search, true).unwrap_or(poses.len())
        } else {
            poses.len()
        };
        let mut closest = from;
        let mut best = f64::INFINITY;
        for (k, p) in poses.iter().enumerate().take(end.max(from + 1)).skip(from) {
            let d = pose_distance(&robot, p, w);
            if d < best {
                best = d;
                closest = k;
            }
        }
        if pruning {
            self.search_from = closest;
        }
        let last = first_past(poses, closest, forward, true).unwrap_or(poses.len());
        let first = first_past(poses, closest, backward, false).map_or(0, |k| k + 1);
        let out = Path {
            header: self.path.header.clone(),
            poses: poses[first..last].to_vec(),
        };
        ctx.set_output("output_path", PathPort(out))?;
        Ok(NodeStatus::Success)
    }
}

/// Registers `TruncatePathLocal`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    f.register_node(ID, NodeKind::Action, PORTS, move |_| {
        Ok(Box::new(TruncatePathLocal {
            state: state.clone(),
            path: Path::default(),
            search_from: 0,
        }))
    });
}
