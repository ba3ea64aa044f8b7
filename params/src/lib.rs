//! Node configuration: `--ros-args` parsing, Nav2-style YAML parameter files, typed validated
//! parameters, ROS parameter services and the shared node runtime; also the scenario files.
//!
//! A node in four steps (see [`runtime::NodeRuntime`]):
//! ```no_run
//! # async fn demo() -> Result<(), params::RuntimeError> {
//! use params::{qos, NodeRuntime, NoParams};
//! use interfaces::geometry_msgs::Twist;
//! let (mut rt, params, _args) = NodeRuntime::from_args::<NoParams>("my_node", std::env::args())?;
//! let publisher = rt.publisher::<Twist>("cmd_vel", qos::default())?;
//! let _ = publisher.async_publish(Twist::planar(0.1, 0.0, 0.0)).await;
//! rt.shutdown().wait().await;
//! # let _ = params; Ok(()) }
//! ```

pub mod args;
pub mod clock;
pub mod input;
pub mod names;
pub mod param_client;
pub mod param_server;
pub mod qos;
pub mod runtime;
pub mod scenario;
pub mod shutdown;
pub mod typed;
pub mod yaml;

pub use args::{ArgsError, LogLevel, ParamSource, RosArgs};
pub use clock::{Rate, RosClock};
pub use names::{NameError, NameResolver, RemapRule};
pub use param_client::ParamClient;
pub use ros2_client::ParameterValue;
pub use runtime::{
    call_service, init_tracing, with_timeout, ActionClientOf, ActionServerOf, ClientOf, NodeConfig, NodeRuntime,
    RuntimeError, ServerOf,
};
pub use scenario::Scenario;
pub use shutdown::Shutdown;
pub use typed::{NoParams, NodeParams, ParamError, ParamKind, ParamSpec, Params};
pub use yaml::YamlError;
