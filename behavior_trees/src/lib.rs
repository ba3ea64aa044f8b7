//! The `bt_navigator` node, our BT node library (action leaves calling ROS 2 action servers) and the shipped XML trees.
//!
//! * [`action_node`]: the generic leaf over any ROS 2 action ([`action_node::RosActionNode`]),
//!   never blocking the tick; [`nodes`]: every node, one per file, named after its XML ID.
//! * [`register_nodes`] adds the library to a `bt_runtime::Factory` given a [`NavContext`]
//!   (the ROS link and the navigator's shared state). Without a ROS link the factory still
//!   knows every ID and port, which is enough to check trees.
//! * [`state::NavState`]: what nodes read of the robot (pose in any frame through
//!   [`frames::TransformSource`], smoothed speed, goals) and the navigator parameters Nav2's
//!   nodes read ([`TreeNodeParams`]).
//! * [`tree_nodes_model_xml`]: the library's TreeNodesModel for Groot2.
//! * [`trees_dir`]: the shipped trees (`navigate_paper.xml`, `navigate_w_global_route.xml`,
//!   `navigate_through_poses_paper.xml`).
//! * `navigator` (feature `node`, default on): the `bt_navigator` node. In-process start:
//!
//! ```no_run
//! # async fn demo() -> Result<(), Box<dyn std::error::Error>> {
//! use params::ParamValue;
//! use ros_node::NodeConfig;
//! let nav = ros_node::spawn::<behavior_trees::Navigator>(
//!     NodeConfig::new("bt_navigator", 42) // own Context, loopback only, domain 42
//!         .param("bt_loop_duration", ParamValue::Integer(10)),
//! )?;
//! // ... send nav2_msgs/NavigateToPose goals to `navigate_to_pose` over DDS ...
//! nav.stop(std::time::Duration::from_secs(5)).await?;
//! # Ok(()) }
//! ```

#![warn(missing_docs)]

pub mod action_node;
pub mod frames;
pub mod leaf_inputs;
#[cfg(feature = "node")]
pub mod navigator;
pub mod nodes;
pub mod odometry;
pub mod ros;
pub mod selector;
pub mod service_call;
pub mod state;
pub mod tick_run;
pub mod topic_reader;
pub mod types;

use std::path::PathBuf;

use bt_runtime::Factory;

pub use frames::{TransformError, TransformSource};
#[cfg(feature = "node")]
pub use navigator::{Navigator, NavigatorError, NavigatorParams};
pub use ros::RosLink;
pub use state::{NavState, TreeNodeParams};
pub use types::{GoalsPort, IntListPort, Millis, PathPort, PosePort, WaypointStatusesPort};

/// What the library's nodes need: the ROS link (absent in check-only factories) and the shared state.
#[derive(Debug, Clone, Default)]
pub struct NavContext {
    /// The navigator's node runtime and tokio handle.
    pub ros: Option<RosLink>,
    /// Robot pose, obstacles, goals, stop hook.
    pub state: NavState,
}

impl NavContext {
    /// A context without ROS (trees can be checked and pure nodes run).
    pub fn offline() -> Self {
        Self::default()
    }
}

/// Registers every node of the library into `factory`.
pub fn register_nodes(factory: &mut Factory, cx: &NavContext) {
    nodes::register_all(factory, cx);
}

/// A factory with the built-in catalogue plus our nodes.
pub fn factory(cx: &NavContext) -> Factory {
    let mut f = Factory::new();
    register_nodes(&mut f, cx);
    f
}

/// The `<TreeNodesModel>` XML of our node library (IDs, kinds, ports with types, defaults and
/// descriptions) for Groot2's palette; `with_builtins` adds the BT.CPP built-ins. What the
/// `tree_nodes_model` binary prints and bt_navigator's `tree_nodes_model_file` receives.
pub fn tree_nodes_model_xml(with_builtins: bool) -> String {
    factory(&NavContext::offline()).tree_nodes_model_xml(with_builtins)
}

/// The folder of the shipped trees, found the way an installed ROS 2 package finds its share
/// files: `share/behavior_trees/trees` under the first `AMENT_PREFIX_PATH` entry that has it,
/// then beside the running executable (`<prefix>/lib/behavior_trees/<exe>` ->
/// `<prefix>/share/behavior_trees/trees`), and last the source tree (`cargo run`, tests).
pub fn trees_dir() -> PathBuf {
    let installed = std::env::var_os("AMENT_PREFIX_PATH")
        .map(|paths| {
            std::env::split_paths(&paths)
                .map(|p| p.join("share/behavior_trees/trees"))
                .collect::<Vec<_>>()
        })
        .unwrap_or_default()
        .into_iter()
        .chain(std::env::current_exe().ok().and_then(|exe| {
            exe.parent()?
                .parent()?
                .parent()
                .map(|prefix| prefix.join("share/behavior_trees/trees"))
        }))
        .find(|dir| dir.is_dir());
    installed.unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("trees"))
}
