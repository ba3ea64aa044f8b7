//! QoS presets matching rclcpp's: sensor data, reliable depth N, tf, tf_static (transient local),
//! clock, services and actions.

use ros2_client::action::{ActionClientQosPolicies, ActionServerQosPolicies};
use ros2_client::qos::{Durability, History, Reliability, WhenFull};
pub use ros2_client::QosProfile;

/// Best effort, volatile, keep last 5 (rclcpp `SensorDataQoS`): scans.
pub fn sensor_data() -> QosProfile {
    QosProfile::subscription_default()
        .reliability(Reliability::BestEffort)
        .history(History::KeepLast { depth: 5 })
}

/// Reliable, volatile, keep last `depth` (rclcpp's default with depth 10): cmd_vel, odom, wheel commands.
pub fn reliable(depth: usize) -> QosProfile {
    QosProfile::publisher_default()
        .reliability(Reliability::Reliable {
            when_full: WhenFull::DEFAULT,
        })
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth })
}

/// Reliable depth 10, the ROS default.
pub fn default() -> QosProfile {
    reliable(10)
}

/// `/tf`: reliable, volatile, keep last 100.
pub fn tf() -> QosProfile {
    reliable(100)
}

/// `/tf_static`: reliable, transient local, keep last 100 (late joiners get the static frames).
pub fn tf_static() -> QosProfile {
    reliable(100).durability(Durability::TransientLocal)
}

/// Latched topics (like `/map`): reliable, transient local, keep last 1.
pub fn latched() -> QosProfile {
    reliable(1).durability(Durability::TransientLocal)
}

/// `/clock` publisher: reliable, keep last 1 (matches best-effort and reliable subscribers).
pub fn clock_publisher() -> QosProfile {
    reliable(1)
}

/// `/clock` subscription: best effort, keep last 1 (matches any publisher).
pub fn clock_subscription() -> QosProfile {
    sensor_data().history(History::KeepLast { depth: 1 })
}

/// Services: reliable, volatile, keep last 10.
pub fn services() -> QosProfile {
    reliable(10)
}

/// Service responses of our servers: reliable, volatile, keep last 10 (rmw's service default).
/// Not transient local: a history that outlives the request replays every kept reply to every
/// new client, and one reply a reader cannot take is then NACKed by each of them forever (what
/// deafened our servers behind rustdds's malformed fragments, see [`crate::rtps_repair`]). A
/// reply written before the client's reader matched is covered by the client's resend.
pub fn service_responses() -> QosProfile {
    reliable(10)
}

/// Action status topic: reliable, transient local, keep last 1.
pub fn action_status() -> QosProfile {
    reliable(1).durability(Durability::TransientLocal)
}

/// rcl's action server defaults.
pub fn action_server() -> ActionServerQosPolicies {
    ActionServerQosPolicies {
        goal_service: services(),
        result_service: services(),
        cancel_service: services(),
        feedback_publisher: default(),
        status_publisher: action_status(),
    }
}

/// rcl's action client defaults.
pub fn action_client() -> ActionClientQosPolicies {
    ActionClientQosPolicies {
        goal_service: services(),
        result_service: services(),
        cancel_service: services(),
        feedback_subscription: default(),
        status_subscription: action_status(),
    }
}
