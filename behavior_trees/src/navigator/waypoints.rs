//! Per-waypoint outcome of a NavigateThroughPoses goal (nav2_msgs/WaypointStatus, Kilted), as
//! the tree's `{waypoint_index}` moves on.

use interfaces::geometry_msgs::PoseStamped;
use interfaces::nav2_msgs::WaypointStatus;

use super::session::End;

/// Root blackboard key to which the NavigateThroughPoses trees bind LoopPoses' `index`: the
/// position in the goal's list of the pose being navigated to (-1 before the first).
pub const WAYPOINT_INDEX: &str = "waypoint_index";

/// Per-waypoint outcome of a NavigateThroughPoses goal (nav2_msgs/WaypointStatus, Kilted): every
/// pose PENDING at the start; when the tree's [`WAYPOINT_INDEX`] moves to a later pose, the one it
/// left is COMPLETED (LoopPoses moves on only when its child succeeded) and the pending ones before
/// the new pose are SKIPPED (within `skip_within` of the robot); the end in [`Waypoints::finish`].
#[derive(Debug, Clone, PartialEq)]
pub struct Waypoints {
    /// Each pose's status, in the goal's order.
    pub statuses: Vec<WaypointStatus>,
    /// The pose being navigated to.
    pub current: Option<usize>,
}

impl Waypoints {
    /// Every pose PENDING.
    pub fn new(poses: &[PoseStamped]) -> Self {
        let statuses = poses
            .iter()
            .enumerate()
            .map(|(i, p)| WaypointStatus {
                waypoint_status: WaypointStatus::PENDING,
                waypoint_index: u32::try_from(i).unwrap_or(u32::MAX),
                waypoint_pose: p.clone(),
                ..Default::default()
            })
            .collect();
        Waypoints {
            statuses,
            current: None,
        }
    }

    /// The tree navigates to pose `index` now (as read from [`WAYPOINT_INDEX`]; out of range or
    /// none yet: no change).
    pub fn advance(&mut self, index: Option<usize>) {
        let Some(new) = index.filter(|i| *i < self.statuses.len()) else {
            return;
        };
        if let Some(left) = self.current.filter(|c| *c < new) {
            self.statuses[left].waypoint_status = WaypointStatus::COMPLETED;
        }
        for s in &mut self.statuses[..new] {
            if s.waypoint_status == WaypointStatus::PENDING {
                s.waypoint_status = WaypointStatus::SKIPPED;
            }
        }
        self.current = Some(new);
    }

    /// The statuses for the result: on success every pose not SKIPPED is COMPLETED; on a failure
    /// (non-zero code) the pose being navigated to (none yet: the first pending one) is FAILED with
    /// the code and message, the poses passed stay COMPLETED and the rest PENDING, as on cancel.
    pub fn finish(&self, end: &End) -> Vec<WaypointStatus> {
        let mut out = self.statuses.clone();
        match end {
            End::Succeeded => {
                for s in out.iter_mut().filter(|s| s.waypoint_status != WaypointStatus::SKIPPED) {
                    s.waypoint_status = WaypointStatus::COMPLETED;
                }
            }
            End::Aborted(code, msg) if *code != 0 => {
                let failed = self
                    .current
                    .or_else(|| out.iter().position(|s| s.waypoint_status == WaypointStatus::PENDING));
                if let Some(s) = failed.and_then(|i| out.get_mut(i)) {
                    s.waypoint_status = WaypointStatus::FAILED;
                    s.error_code = *code;
                    s.error_msg = msg.clone();
                }
            }
            End::Aborted(..) | End::Canceled => {}
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pose(x: f64, y: f64) -> PoseStamped {
        PoseStamped::from_xy_yaw("odom", Default::default(), x, y, 0.0)
    }

    #[test]
    fn waypoints_passed_are_completed_jumped_skipped_and_the_failing_one_failed() {
        let poses: Vec<_> = (0..5).map(|i| pose(f64::from(i), 0.0)).collect();
        let status = |w: &[WaypointStatus]| w.iter().map(|s| s.waypoint_status).collect::<Vec<_>>();
        let (p, c, s, f) = (
            WaypointStatus::PENDING,
            WaypointStatus::COMPLETED,
            WaypointStatus::SKIPPED,
            WaypointStatus::FAILED,
        );
        let mut w = Waypoints::new(&poses);
        assert_eq!(status(&w.statuses), [p; 5]);
        assert_eq!(w.statuses[3].waypoint_index, 3);
        assert_eq!(w.statuses[3].waypoint_pose, poses[3]);
        w.advance(None); // the tree has not handed out a pose yet
        w.advance(Some(1)); // pose 0 was within skip_within
        w.advance(Some(1));
        w.advance(Some(3)); // 1 reached, 2 jumped over
        assert_eq!(status(&w.statuses), [s, c, s, p, p]);
        w.advance(Some(9)); // out of range: ignored
        assert_eq!(w.current, Some(3));

        let failed = w.finish(&End::Aborted(9202, "stalled".into()));
        assert_eq!(status(&failed), [s, c, s, f, p]);
        assert_eq!((failed[3].error_code, failed[3].error_msg.as_str()), (9202, "stalled"));
        assert!(failed
            .iter()
            .filter(|x| x.waypoint_index != 3)
            .all(|x| x.error_code == 0));
        assert_eq!(status(&w.finish(&End::Canceled)), [s, c, s, p, p]);
        assert_eq!(status(&w.finish(&End::Aborted(0, "preempted".into()))), [s, c, s, p, p]);
        assert_eq!(status(&w.finish(&End::Succeeded)), [s, c, s, c, c]);
        // A global recovery restarts the loop at an earlier pose: what was passed stays passed.
        w.advance(Some(0));
        w.advance(Some(4));
        assert_eq!(status(&w.statuses), [c, c, s, s, p]);
        // A tree failing before any pose: the first pending pose is the one that failed.
        let early = Waypoints::new(&poses).finish(&End::Aborted(9101, "load".into()));
        assert_eq!(status(&early), [f, p, p, p, p]);
    }
}
