//! ROS 2 message, service and action types on the wire: serde structs that match the `.msg` files field by field.
