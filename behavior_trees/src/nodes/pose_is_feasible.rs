//! `PoseIsFeasible` (the paper's Figure 5 condition): SUCCESS while the goal and the rest of the
//! planned path are clear of the current obstacle circles (the navigator's latest
//! ObstacleArray), FAILURE as soon as a circle covers the goal or cuts the path ahead of the
//! robot — ticked beside ReachPose in a ReactiveSequence, a new obstacle interrupts the motion.
//!
//! Rules (pure geometry in [`check`]): the goal is blocked when it lies within `radius +
//! clearance - 1 cm` of a centre; the path is checked from its pose nearest to the robot
//! onwards, segment by segment, with the same distance. Circles that contain the robot itself
//! are ignored (they cannot be avoided by replanning; the NMPC handles them). No obstacles
//! received yet = nothing known = feasible.

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeStatus, PortSpec, TickContext, TickError};

use crate::types::{PathPort, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "PoseIsFeasible";

/// Tolerance (m) so a path planned exactly on a circle's boundary still counts as clear.
pub const BOUNDARY_TOLERANCE_M: f64 = 0.01;

/// Ports.
pub const PORTS: &[PortSpec] = &[
    input_port::<PosePort>("goal")
        .default_value("{goal}")
        .describe("Pose that must stay clear"),
    input_port::<PathPort>("path").describe("Planned path that must stay clear ahead of the robot"),
    input_port::<f64>("clearance")
        .default_value("0.0")
        .describe("Extra margin added to every circle's radius (m)"),
];

/// A circle `(x_m, y_m, radius_m)`.
pub type Circle = (f64, f64, f64);

/// Why a pose is not feasible.
#[derive(Debug, Clone, PartialEq)]
pub enum Blocked {
    /// Circle `index` covers the goal.
    Goal {
        /// The circle's place in the obstacle list.
        index: usize,
    },
    /// Circle `index` cuts path segment `segment` (from pose `segment` to `segment + 1`).
    Path {
        /// The circle's place in the obstacle list.
        index: usize,
        /// The segment's first pose.
        segment: usize,
    },
}

fn point_segment_distance(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    mecanum_base::point_segment_distance([p.0, p.1], [a.0, a.1], [b.0, b.1])
}

/// Checks `goal` and `path` (points, m) against `circles` seen from `robot`.
pub fn check(
    goal: (f64, f64),
    path: &[(f64, f64)],
    robot: Option<(f64, f64)>,
    circles: &[Circle],
    clearance_m: f64,
) -> Result<(), Blocked> {
    let blocks = |c: &Circle, d: f64| d < c.2 + clearance_m - BOUNDARY_TOLERANCE_M;
    let relevant = |c: &Circle| robot.is_none_or(|r| !blocks(c, (r.0 - c.0).hypot(r.1 - c.1)));
    for (index, c) in circles.iter().enumerate() {
        if relevant(c) && blocks(c, (goal.0 - c.0).hypot(goal.1 - c.1)) {
            return Err(Blocked::Goal { index });
        }
    }
    if path.len() < 2 {
        return Ok(());
    }
    let first = match robot {
        None => 0,
        Some(r) => path
            .iter()
            .enumerate()
            .min_by(|a, b| {
                let da = (a.1 .0 - r.0).hypot(a.1 .1 - r.1);
                let db = (b.1 .0 - r.0).hypot(b.1 .1 - r.1);
                da.total_cmp(&db)
            })
            .map_or(0, |(i, _)| i),
    };
    for segment in first..path.len() - 1 {
        for (index, c) in circles.iter().enumerate() {
            if relevant(c) && blocks(c, point_segment_distance((c.0, c.1), path[segment], path[segment + 1])) {
                return Err(Blocked::Path { index, segment });
            }
        }
    }
    Ok(())
}

/// Registers `PoseIsFeasible` (a condition).
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    f.register_condition(
        ID,
        PORTS,
        move |ctx: &mut TickContext<'_>| -> Result<NodeStatus, TickError> {
            let goal = ctx.get_input::<PosePort>("goal")?.0;
            let path = ctx.try_input::<PathPort>("path")?;
            let clearance = ctx.try_input::<f64>("clearance")?.unwrap_or(0.0);
            let (robot, circles) = {
                let d = state.lock();
                let circles: Vec<Circle> = d
                    .obstacles
                    .as_ref()
                    .map(|o| o.obstacles.iter().map(|c| (c.x, c.y, c.radius)).collect())
                    .unwrap_or_default();
                (
                    d.robot_pose.as_ref().map(|p| (p.pose.position.x, p.pose.position.y)),
                    circles,
                )
            };
            let pts: Vec<(f64, f64)> = path
                .map(|p| {
                    p.0.poses
                        .iter()
                        .map(|q| (q.pose.position.x, q.pose.position.y))
                        .collect()
                })
                .unwrap_or_default();
            match check(
                (goal.pose.position.x, goal.pose.position.y),
                &pts,
                robot,
                &circles,
                clearance,
            ) {
                Ok(()) => Ok(NodeStatus::Success),
                Err(b) => {
                    tracing::info!("{}: not feasible any more: {b:?}", ctx.path());
                    Ok(NodeStatus::Failure)
                }
            }
        },
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    const PATH: &[(f64, f64)] = &[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (3.0, 0.0)];

    #[test]
    fn clear_goal_and_path_are_feasible() {
        assert_eq!(
            check((3.0, 0.0), PATH, Some((0.0, 0.0)), &[(1.5, 2.0, 0.5)], 0.0),
            Ok(())
        );
        assert_eq!(check((3.0, 0.0), PATH, None, &[], 0.0), Ok(()));
    }

    #[test]
    fn a_circle_on_the_goal_or_ahead_on_the_path_blocks() {
        assert_eq!(
            check((3.0, 0.0), PATH, Some((0.0, 0.0)), &[(3.1, 0.0, 0.3)], 0.0),
            Err(Blocked::Goal { index: 0 })
        );
        assert_eq!(
            check(
                (3.0, 0.0),
                PATH,
                Some((0.0, 0.0)),
                &[(9.0, 9.0, 0.1), (1.5, 0.2, 0.3)],
                0.0
            ),
            Err(Blocked::Path { index: 1, segment: 1 })
        );
        // clearance widens the circles
        assert_eq!(
            check((3.0, 0.0), PATH, Some((0.0, 0.0)), &[(1.5, 0.5, 0.3)], 0.0),
            Ok(())
        );
        assert!(check((3.0, 0.0), PATH, Some((0.0, 0.0)), &[(1.5, 0.5, 0.3)], 0.3).is_err());
    }

    #[test]
    fn passed_path_and_circles_around_the_robot_are_ignored() {
        // the robot is at x=2: the circle at x=0.5 is behind it
        assert_eq!(
            check((3.0, 0.0), PATH, Some((2.0, 0.0)), &[(0.5, 0.0, 0.3)], 0.0),
            Ok(())
        );
        // a circle containing the robot cannot be replanned around
        assert_eq!(
            check((3.0, 0.0), PATH, Some((1.0, 0.0)), &[(1.0, 0.1, 0.4)], 0.0),
            Ok(())
        );
        // a path planned on the boundary is clear
        assert_eq!(
            check((3.0, 0.0), PATH, Some((0.0, 0.0)), &[(1.5, 0.5, 0.5)], 0.0),
            Ok(())
        );
    }
}
