//! sensor_msgs: LaserScan, JointState, CompressedImage (the latter for Marker's texture field).

use crate::std_msgs::Header;

ros_msg! {
    /// sensor_msgs/LaserScan. Angles in rad, times in s, ranges in m. Ranges outside
    /// [range_min, range_max], NaN and inf mean "no return" as REP 117 defines.
    #[derive(Default)]
    pub struct LaserScan("sensor_msgs", "LaserScan") {
        /// Stamp of the first beam and the laser frame.
        pub header: Header,
        /// Angle of the first beam (rad).
        pub angle_min: f32,
        /// Angle of the last beam (rad).
        pub angle_max: f32,
        /// Angle between beams (rad).
        pub angle_increment: f32,
        /// Time between beams (s).
        pub time_increment: f32,
        /// Time between scans (s).
        pub scan_time: f32,
        /// Minimum valid range (m).
        pub range_min: f32,
        /// Maximum valid range (m).
        pub range_max: f32,
        /// Ranges (m).
        pub ranges: Vec<f32>,
        /// Intensities (device units; may be empty).
        pub intensities: Vec<f32>,
    }
}

ros_msg! {
    /// sensor_msgs/JointState (positions rad or m, velocities rad/s or m/s, efforts N*m or N).
    #[derive(Default)]
    pub struct JointState("sensor_msgs", "JointState") {
        /// Stamp.
        pub header: Header,
        /// Joint names.
        pub name: Vec<String>,
        /// Positions (may be empty).
        pub position: Vec<f64>,
        /// Velocities (may be empty).
        pub velocity: Vec<f64>,
        /// Efforts (may be empty).
        pub effort: Vec<f64>,
    }
}

ros_msg! {
    /// sensor_msgs/CompressedImage.
    #[derive(Default)]
    pub struct CompressedImage("sensor_msgs", "CompressedImage") {
        /// Stamp and camera frame.
        pub header: Header,
        /// e.g. `jpeg`, `png`.
        pub format: String,
        /// The compressed bytes.
        pub data: Vec<u8>,
    }
}
