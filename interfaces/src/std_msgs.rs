//! std_msgs: Header, ColorRGBA, Empty, String (as [`StringMsg`]).

use crate::builtin_interfaces::Time;

ros_msg! {
    /// std_msgs/Header.
    #[derive(Default)]
    pub struct Header("std_msgs", "Header") {
        /// Acquisition time.
        pub stamp: Time,
        /// Coordinate frame.
        pub frame_id: String,
    }
}

impl Header {
    /// A header with this stamp and frame.
    pub fn new(stamp: Time, frame_id: impl Into<String>) -> Self {
        Header {
            stamp,
            frame_id: frame_id.into(),
        }
    }
}

ros_msg! {
    /// std_msgs/ColorRGBA (components in [0, 1]).
    #[derive(Default, Copy)]
    pub struct ColorRGBA("std_msgs", "ColorRGBA") {
        /// Red.
        pub r: f32,
        /// Green.
        pub g: f32,
        /// Blue.
        pub b: f32,
        /// Alpha.
        pub a: f32,
    }
}

ros_msg! {
    /// std_msgs/Empty: no fields in the `.msg`, but rosidl adds one `uint8` so the struct is not empty on the wire.
    #[derive(Default, Copy)]
    pub struct Empty("std_msgs", "Empty") {
        /// rosidl's placeholder member.
        pub structure_needs_at_least_one_member: u8,
    }
}

ros_msg! {
    /// std_msgs/String (named `StringMsg` here so it does not shadow Rust's `String`): what
    /// Nav2's selector topics (`planner_selector`, `controller_selector`, ...) carry.
    #[derive(Default)]
    pub struct StringMsg("std_msgs", "String") {
        /// The text.
        pub data: String,
    }
}
