//! The `ros_msg!` macro: declares a wire struct and its `Message`/`RosMessage`/`MsgFields`/`RosType` impls at once.

/// `ros_msg! { #[derive(Default)] pub struct Name("pkg", "RosName") { pub a: f64, ... } }`
///
/// Derives `Debug, Clone, PartialEq, Serialize, Deserialize` (add `Default` yourself, or
/// implement it by hand when ROS's default is not zero, e.g. `Quaternion::w = 1`).
macro_rules! ros_msg {
    (
        $(#[$m:meta])*
        pub struct $name:ident ($pkg:literal, $rosname:literal) {
            $( $(#[$fm:meta])* pub $f:ident : $t:ty ),* $(,)?
        }
    ) => {
        $(#[$m])*
        #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
        pub struct $name {
            $( $(#[$fm])* pub $f: $t, )*
        }
        impl ros2_client::Message for $name {}
        impl $crate::RosMessage for $name {
            const PACKAGE: &'static str = $pkg;
            const NAME: &'static str = $rosname;
        }
        impl $crate::RosType for $name {
            fn ros_type() -> String {
                concat!($pkg, "/", $rosname).to_string()
            }
        }
        impl $crate::MsgFields for $name {
            fn fields() -> Vec<(&'static str, String)> {
                vec![$( (stringify!($f).trim_start_matches("r#"), <$t as $crate::RosType>::ros_type()) ),*]
            }
        }
    };
}

/// `ros_action!(Marker, "pkg", "Name", Goal, Result, Feedback)`: a unit type implementing `RosAction`.
macro_rules! ros_action {
    ($(#[$m:meta])* $name:ident, $pkg:literal, $rosname:literal, $goal:ty, $result:ty, $feedback:ty) => {
        $(#[$m])*
        #[derive(Debug, Clone, Copy, Default)]
        pub struct $name;
        impl $crate::RosAction for $name {
            type Goal = $goal;
            type Result = $result;
            type Feedback = $feedback;
            const PACKAGE: &'static str = $pkg;
            const NAME: &'static str = $rosname;
        }
    };
}
