//! tf2_msgs: TFMessage (the `/tf` and `/tf_static` topics).

use crate::geometry_msgs::TransformStamped;

ros_msg! {
    /// tf2_msgs/TFMessage.
    #[derive(Default)]
    pub struct TFMessage("tf2_msgs", "TFMessage") {
        /// The transforms.
        pub transforms: Vec<TransformStamped>,
    }
}
