//! Our BT node library, one node per file named after its XML ID, ports declared beside it.
//!
//! | ID | kind | what |
//! | --- | --- | --- |
//! | `ComputePathToPose` | action | Nav2's: path (or global route, `planner_id="route"`) from the planner server |
//! | `ReachPose` | action | ours: drive to `goal` with the NMPC (`reach_pose` server) |

pub mod compute_path_to_pose;
pub mod reach_pose;

use bt_runtime::{Factory, Stateful};

use crate::action_node::{ports_of, ActionLeaf, RosActionNode};
use crate::NavContext;

/// Registers one action leaf type.
pub fn register_action_leaf<L: ActionLeaf>(f: &mut Factory, cx: &NavContext) {
    let ros = cx.ros.clone();
    f.register_stateful_action(L::ID, ports_of::<L>(), move || RosActionNode::<L>::new(ros.clone()));
}

/// Registers every node of the library.
pub fn register_all(f: &mut Factory, cx: &NavContext) {
    register_action_leaf::<compute_path_to_pose::ComputePathToPose>(f, cx);
    register_action_leaf::<reach_pose::ReachPose>(f, cx);
}

/// Lets `Stateful` appear in docs of builders.
#[doc(hidden)]
pub type StatefulNode<A> = Stateful<A>;
