//! nav_msgs: Odometry, Path, Goals.

use crate::geometry_msgs::{PoseStamped, PoseWithCovariance, TwistWithCovariance};
use crate::std_msgs::Header;

ros_msg! {
    /// nav_msgs/Odometry: pose in `header.frame_id`, twist in `child_frame_id`.
    #[derive(Default)]
    pub struct Odometry("nav_msgs", "Odometry") {
        /// Stamp and world frame (e.g. `odom`).
        pub header: Header,
        /// Body frame (e.g. `base_link`).
        pub child_frame_id: String,
        /// Pose of the body in the world frame.
        pub pose: PoseWithCovariance,
        /// Velocity in the body frame.
        pub twist: TwistWithCovariance,
    }
}

ros_msg! {
    /// nav_msgs/Path.
    #[derive(Default)]
    pub struct Path("nav_msgs", "Path") {
        /// Frame and stamp.
        pub header: Header,
        /// The poses, in order.
        pub poses: Vec<PoseStamped>,
    }
}

ros_msg! {
    /// nav_msgs/Goals (new in Kilted; used by Kilted's NavigateThroughPoses).
    #[derive(Default)]
    pub struct Goals("nav_msgs", "Goals") {
        /// Frame and stamp.
        pub header: Header,
        /// The goal poses, in order.
        pub goals: Vec<PoseStamped>,
    }
}
