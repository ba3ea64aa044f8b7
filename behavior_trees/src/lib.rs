//! The `bt_navigator` node, our BT node library (action leaves calling ROS 2 action servers) and the shipped XML trees.
