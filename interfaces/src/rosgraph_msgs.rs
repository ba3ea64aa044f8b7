//! rosgraph_msgs: Clock (the `/clock` topic of simulated time).

use crate::builtin_interfaces::Time;

ros_msg! {
    /// rosgraph_msgs/Clock.
    #[derive(Default, Copy)]
    pub struct Clock("rosgraph_msgs", "Clock") {
        /// The simulated time.
        pub clock: Time,
    }
}
