//! ROS 2 message, service and action types on the wire: serde structs that match the `.msg` files field by field.
//!
//! CDR is positional, so every struct lists its fields in the order and with the types of the
//! `.msg` file it stands for. The wire layout is pinned to **ROS 2 Kilted** (identical to Jazzy
//! for every type here except `nav2_msgs/NavigateThroughPoses`, whose Kilted goal carries
//! `nav_msgs/Goals` and whose result/feedback carry `WaypointStatus[]`).
//!
//! Every message implements [`ros2_client::Message`], [`RosMessage`] (its type name, for
//! `create_topic`) and [`MsgFields`] (its field list as ROS types, computed from the Rust field
//! types, so tests can compare it with the `.msg` text). Actions implement [`RosAction`],
//! services [`RosService`].
//!
//! ```
//! use interfaces::{geometry_msgs::Twist, RosMessage};
//! let t = Twist::default();
//! assert_eq!(Twist::type_name().type_name(), "Twist");
//! # let _ = t;
//! ```

#![warn(missing_docs)]

use ros2_client::{ActionTypeName, Message, MessageTypeName, ServiceTypeName};

#[macro_use]
mod macros;

pub mod builtin_interfaces;
pub mod geometry_msgs;
pub mod nav2_msgs;
pub mod nav_msgs;
pub mod omninav_msgs;
pub mod rosgraph_msgs;
pub mod sensor_msgs;
pub mod std_msgs;
pub mod tf2_msgs;
pub mod visualization_msgs;

mod ros_type;
pub use ros_type::{Covariance36, RosType};

/// Re-exported so users need not depend on ros2-client for the action plumbing types.
pub use ros2_client::action::{FeedbackMessage, GoalId, GoalInfo, GoalStatusEnum};

/// A message type with a ROS type name (`package/msg/Name`).
pub trait RosMessage: Message + Clone + Send + 'static {
    /// ROS package, e.g. `geometry_msgs`.
    const PACKAGE: &'static str;
    /// Type name inside the package, e.g. `Twist`.
    const NAME: &'static str;
    /// The name ros2-client wants for `create_topic`.
    fn type_name() -> MessageTypeName {
        MessageTypeName::new(Self::PACKAGE, Self::NAME)
    }
}

/// Field list of a message as ROS types (`("linear", "geometry_msgs/Vector3")`, `("ranges", "float32[]")`).
pub trait MsgFields {
    /// Field names and ROS types, in wire order.
    fn fields() -> Vec<(&'static str, String)>;
}

/// A service type: request and response messages plus the service type name.
pub trait RosService {
    /// The request message.
    type Request: Message + Clone + Send + 'static;
    /// The response message.
    type Response: Message + Send + 'static;
    /// ROS package.
    const PACKAGE: &'static str;
    /// Service name inside the package.
    const NAME: &'static str;
    /// The name ros2-client wants for `create_server` / `create_client`.
    fn type_name() -> ServiceTypeName {
        ServiceTypeName::new(Self::PACKAGE, Self::NAME)
    }
}

/// An action type: goal, result and feedback messages plus the action type name
/// (ros2-client 0.12 has no such trait; this is ours).
pub trait RosAction {
    /// The goal (`Name_Goal`).
    type Goal: Message + Clone + Send + Sync + 'static;
    /// The result (`Name_Result`).
    type Result: Message + Clone + Send + Sync + 'static;
    /// The feedback (`Name_Feedback`).
    type Feedback: Message + Clone + Send + Sync + 'static;
    /// ROS package.
    const PACKAGE: &'static str;
    /// Action name inside the package.
    const NAME: &'static str;
    /// The name ros2-client wants for `create_action_server` / `create_action_client`.
    fn type_name() -> ActionTypeName {
        ActionTypeName::new(Self::PACKAGE, Self::NAME)
    }
}

/// Yaw (rad, about +Z) -> unit quaternion.
pub fn yaw_to_quaternion(yaw_rad: f64) -> geometry_msgs::Quaternion {
    let h = 0.5 * yaw_rad;
    geometry_msgs::Quaternion {
        x: 0.0,
        y: 0.0,
        z: h.sin(),
        w: h.cos(),
    }
}

/// Quaternion -> yaw (rad, in (-pi, pi]); the quaternion need not be normalised.
pub fn quaternion_to_yaw(q: &geometry_msgs::Quaternion) -> f64 {
    (2.0 * (q.w * q.z + q.x * q.y)).atan2(1.0 - 2.0 * (q.y * q.y + q.z * q.z))
}
