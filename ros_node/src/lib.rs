//! The one home of DDS in omninav: every node talks to ros2-client / rustdds through this crate,
//! and nothing else does.
//!
//! * [`NodeRuntime`]: one DDS participant per node (loopback-only when asked), the spinner, our
//!   clock following `/clock` ([`RosClock`]), SIGINT/SIGTERM [`Shutdown`], QoS presets
//!   ([`qos`]), name resolution with remaps, and the node's typed parameters served through the
//!   ROS parameter services (a client for them: [`ParamClient`]).
//! * [`Node`]: how every node starts ([`main`] for binaries, [`spawn`] in-process).
//! * [`action_server`]: the action server of every node (accepted goals, cancels, feedback,
//!   results that never block); [`GoalClient`]: goals resent until acknowledged, results,
//!   cancels, all with deadlines.
//! * [`ServiceServer`] / [`ServiceClient`]: replies that never block, calls with timeouts.
//! * [`CmdVelPublisher`] / [`CmdVelSubscription`]: `cmd_vel` as Twist or TwistStamped
//!   (`enable_stamped_cmd_vel`).
//! * [`graph`]: graph waits that do not hang; [`domain`]: private domain ids.
//! * `testing` (feature `testing`): the ROS 2 peer, a navigation client.
//!
//! A node in four steps:
//! ```no_run
//! # async fn demo() -> Result<(), ros_node::RuntimeError> {
//! use interfaces::geometry_msgs::Twist;
//! use params::NoParams;
//! use ros_node::{qos, NodeRuntime};
//! let (mut rt, params, _args) = NodeRuntime::from_args::<NoParams>("my_node", std::env::args())?;
//! let publisher = rt.publisher::<Twist>("cmd_vel", qos::default())?;
//! let _ = publisher.async_publish(Twist::planar(0.1, 0.0, 0.0)).await;
//! rt.shutdown().wait().await;
//! # let _ = params; Ok(()) }
//! ```

#![warn(missing_docs)]

pub mod action_client;
pub mod action_server;
pub mod clock;
pub mod cmd_vel;
pub mod domain;
pub mod eintr_guard;
pub mod graph;
pub mod node;
pub mod param_client;
pub mod param_server;
pub mod param_value;
pub mod qos;
mod readiness;
pub mod reply;
pub mod rtps_repair;
pub mod runtime;
pub mod service;
pub mod shutdown;
#[cfg(feature = "testing")]
pub mod testing;
pub mod tf;

pub use action_client::{ActionError, GoalClient};
pub use action_server::{ActionServer, GoalEnd, GoalHandle, ServerEvent};
pub use clock::{Rate, RosClock};
pub use cmd_vel::{CmdVelPublisher, CmdVelSubscription, ENABLE_STAMPED_CMD_VEL};
pub use domain::pick_domain_id;
pub use node::{main, run_from_args, spawn, spawn_on, Node, NodeFailure, NodeHandle};
pub use param_client::ParamClient;
pub use runtime::{init_tracing, with_timeout, ActionClientOf, NodeConfig, NodeRuntime, RuntimeError};
pub use service::{RequestId, ServiceClient, ServiceServer};
pub use shutdown::Shutdown;
pub use tf::{checked_goal_pose, GoalPoseError, TfHandle, TfListener};
pub use tf_buffer;

/// ros2-client's types the nodes hold or read (endpoints, message info, action answers).
pub use ros2_client::action::CancelGoalResponse;
pub use ros2_client::action_msgs::{CancelGoalResponseEnum, GoalStatus, GoalStatusArray};
pub use ros2_client::{MessageInfo, Publisher, ReadError, Subscription};
