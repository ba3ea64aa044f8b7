//! The `bt_navigator` node (Nav2's BT navigator, in Rust): action servers `navigate_to_pose` and
//! `navigate_through_poses`, the `goal_pose` topic (RViz's goal tool; each message is sent to our
//! own `navigate_to_pose` as an action goal, as Nav2 does, so it has feedback, status and cancel
//! like any goal), a behavior tree ticked every `bt_loop_duration`, Nav2's feedback (with
//! NavigateThroughPoses' `waypoint_statuses`, followed from the tree's `{waypoint_index}`), cancel
//! (halt, zero `cmd_vel`, CANCELED), preemption in place (the blackboard `goal` is updated,
//! `GoalUpdated` fires), and the failing leaf's error code in the result (the lowest non-zero
//! `<prefix>_error_code`, as Nav2 Jazzy).
//!
//! The parts, as `nmpc_controller::node`: [`params`] (the parameters), [`session`] (the goal
//! session: owns the goal and the trees, returns what to send; no DDS), [`actions`] (one server
//! generic over the action type, Nav2's `BehaviorTreeNavigator<ActionT>`), and this thin server:
//! one loop owns the session; the action servers, topics and the tick only feed it, and results
//! never wait for a client.
//!
//! Start it with `ros_node::main::<Navigator>()` (the `bt_navigator` binary) or in-process with
//! `ros_node::spawn::<Navigator>(config)` (tests, `omninav demo`).

pub mod actions;
pub mod groot;
pub mod params;
pub mod session;
pub mod waypoints;

use std::sync::Arc;
use std::time::Duration;

use ::params::{NoParams, ParamError, Params};
use bt_runtime::loggers::Groot2Error;
use bt_runtime::{Clock, Factory};
use futures::StreamExt;
use interfaces::geometry_msgs::PoseStamped;
use interfaces::nav2_msgs::{NavigateThroughPoses, NavigateToPose, NavigateToPoseGoal};
use interfaces::nav_msgs::Odometry;
use interfaces::omninav_msgs::ObstacleArray;
use ros_node::tf_buffer::TfBufferSettings;
use ros_node::{qos, CmdVelPublisher, GoalClient, Node, NodeRuntime, RuntimeError, TfListener};
use thiserror::Error;

use crate::frames::TfSource;
use crate::{register_nodes, NavContext, NavState, RosLink};
use actions::{Incoming, NavServer};
use groot::GrootMonitor;
pub use params::NavigatorParams;
use session::{GoalSession, Output};

/// Why the navigator could not start.
#[derive(Debug, Error)]
pub enum NavigatorError {
    /// Node runtime (DDS, parameters, names).
    #[error(transparent)]
    Runtime(#[from] RuntimeError),
    /// Parameters.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// Groot2 monitoring (`enable_groot_monitoring`) could not bind `groot_server_port` (or +1).
    #[error("groot_server_port: {0}")]
    Groot2(#[from] Groot2Error),
    /// `tree_nodes_model_file` could not be written.
    #[error("tree_nodes_model_file: cannot write `{path}`: {reason}")]
    TreeNodesModel {
        /// The file as given.
        path: String,
        /// The OS reason.
        reason: String,
    },
}

/// The tree clock following the node's clock (sim time when `use_sim_time`).
struct TreeClock(RosLink);

impl Clock for TreeClock {
    fn now(&self) -> Duration {
        let ns = self.0.clock().map_or(0, |c| c.now_nanos());
        Duration::from_nanos(u64::try_from(ns).unwrap_or(0))
    }
}

/// The `bt_navigator` node. The goal session (trees, the goal being navigated) and the shared
/// state outlive one DDS participant; the endpoints are made in `run`.
pub struct Navigator {
    link: RosLink,
    state: NavState,
    session: GoalSession,
}

impl std::fmt::Debug for Navigator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Navigator").field("session", &self.session).finish()
    }
}

impl Node for Navigator {
    const NAME: &'static str = "bt_navigator";
    type Params = NavigatorParams;
    type Error = NavigatorError;

    fn configure(params: &Params<NavigatorParams>) -> Result<Self, NavigatorError> {
        write_tree_nodes_model(&params.get())?;
        let handle = tokio::runtime::Handle::try_current().map_err(|_| RuntimeError::NoTokioRuntime)?;
        let link = RosLink::detached(handle);
        let state = NavState::new();
        let cx = NavContext {
            ros: Some(link.clone()),
            state: state.clone(),
        };
        let mut factory = Factory::new();
        register_nodes(&mut factory, &cx);
        factory.set_clock(Arc::new(TreeClock(link.clone())));
        let session = GoalSession::new(params.clone(), factory, None, state.clone());
        Ok(Navigator { link, state, session })
    }

    fn run(
        &mut self,
        rt: NodeRuntime,
        params: Params<NavigatorParams>,
    ) -> impl std::future::Future<Output = Result<(), NavigatorError>> + Send + '_ {
        self.serve(rt, params)
    }
}

impl Navigator {
    async fn serve(&mut self, mut rt: NodeRuntime, params: Params<NavigatorParams>) -> Result<(), NavigatorError> {
        let p = params.get();
        if !self.session.has_groot() {
            self.session
                .set_groot(GrootMonitor::bind(&p, rt.config().localhost_only)?);
        }
        let mut to_pose = NavServer::<NavigateToPose>::new(&mut rt, &params)?;
        let mut through = NavServer::<NavigateThroughPoses>::new(&mut rt, &params)?;
        let goal_sub = rt.subscription::<PoseStamped>("goal_pose", qos::default())?;
        // Nav2's bt_navigator sends itself a NavigateToPose goal for each goal_pose: so do we.
        let goal_pose_client = GoalPoseClient::new(&rt)?;
        let odom_sub = rt.subscription::<Odometry>(&p.odom_topic, qos::sensor_data())?;
        let obstacles_sub = rt.subscription::<ObstacleArray>(&p.obstacles_topic, qos::sensor_data())?;
        let cmd_vel = CmdVelPublisher::new(&mut rt, &p.cmd_vel_topic, p.enable_stamped_cmd_vel, &p.robot_base_frame)?;
        // Goals' frames, the robot pose and TransformAvailable & co. go through TF (Nav2's
        // bt_navigator has a tf2 buffer too); the frames are the navigator's parameters.
        let tf = TfListener::new(&mut rt, TfBufferSettings::default())?;
        self.state.set_transform_source(Arc::new(TfSource {
            handle: tf.handle(),
            transform_tolerance_s: p.transform_tolerance_s,
        }));
        let mut tree_params = self.state.tree_node_params();
        tree_params.global_frame.clone_from(&p.global_frame);
        tree_params.robot_base_frame.clone_from(&p.robot_base_frame);
        if let Err(e) = self.state.set_tree_node_params(tree_params) {
            tracing::error!("bug: validated frames refused by the tree nodes: {e}");
        }
        let clock = rt.clock();
        let shutdown = rt.shutdown();
        {
            let cmd_vel = Arc::new(cmd_vel);
            let stop = Arc::clone(&cmd_vel);
            self.state.set_stop_hook(Arc::new(move || stop.publish_zero()));
            self.link.attach(rt);

            let state = self.state.clone();
            let feeds = async {
                tokio::join!(
                    goal_pose_loop(&goal_pose_client, &goal_sub),
                    odom_loop(&state, &odom_sub, &p.global_frame),
                    obstacles_loop(&state, &obstacles_sub),
                )
            };
            let session = &mut self.session;
            let run = async {
                let period = |params: &Params<NavigatorParams>| {
                    Duration::from_millis(u64::try_from(params.read().bt_loop_duration).unwrap_or(10))
                };
                let mut current = period(&params);
                let mut interval = tokio::time::interval(current);
                interval.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
                let deliver = |outs: Vec<Output>,
                               to_pose: &mut NavServer<NavigateToPose>,
                               through: &mut NavServer<NavigateThroughPoses>| {
                    for o in outs {
                        match o {
                            Output::StopRobot => cmd_vel.publish_zero(),
                            o => {
                                if !to_pose.deliver(&o) && !through.deliver(&o) {
                                    tracing::debug!("no goal for {o:?}");
                                }
                            }
                        }
                    }
                };
                loop {
                    let incoming = tokio::select! {
                        _ = shutdown.wait() => break,
                        Some(i) = to_pose.next() => i,
                        Some(i) = through.next() => i,
                        _ = interval.tick() => {
                            let outs = session.tick(clock.now_nanos());
                            deliver(outs, &mut to_pose, &mut through);
                            // bt_loop_duration is tunable while running.
                            let p = period(&params);
                            if p != current {
                                current = p;
                                interval = tokio::time::interval(p);
                                interval.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
                            }
                            continue;
                        }
                    };
                    let outs = match incoming {
                        Incoming::Goal(req) => session.on_goal(req, clock.now_nanos()),
                        Incoming::Cancel(id) => session.on_cancel(id),
                    };
                    deliver(outs, &mut to_pose, &mut through);
                }
                deliver(session.shutdown(), &mut to_pose, &mut through);
                to_pose.close().await;
                through.close().await;
            };
            tokio::select! {
                _ = run => {}
                _ = feeds => {}
            }
        }
        // Leave the graph; the session and state stay for a later run.
        drop(tf);
        drop(self.link.detach());
        Ok(())
    }
}

/// Writes [`crate::tree_nodes_model_xml`] (no built-ins, as the `tree_nodes_model` binary) to
/// `tree_nodes_model_file` when it is set.
pub fn write_tree_nodes_model(p: &NavigatorParams) -> Result<(), NavigatorError> {
    let path = &p.tree_nodes_model_file;
    if path.is_empty() {
        return Ok(());
    }
    std::fs::write(path, crate::tree_nodes_model_xml(false)).map_err(|e| NavigatorError::TreeNodesModel {
        path: path.clone(),
        reason: e.to_string(),
    })?;
    tracing::info!("TreeNodesModel of our nodes written to {path}");
    Ok(())
}

/// How long a `goal_pose` message waits for our own `navigate_to_pose` to accept it.
const GOAL_POSE_SEND_TIMEOUT: Duration = Duration::from_secs(5);

/// The navigator's own NavigateToPose client for `goal_pose` messages, on a node of its own,
/// `<name>_goal_pose_client` in the navigator's namespace and domain (as Nav2's navigator has a
/// client node): two nodes on one DDS participant do not reach each other on loopback.
struct GoalPoseClient {
    rt: NodeRuntime,
    client: GoalClient<NavigateToPose>,
}

impl GoalPoseClient {
    fn new(nav: &NodeRuntime) -> Result<Self, NavigatorError> {
        let action = nav.resolve("navigate_to_pose")?;
        let mut config = nav.config().clone();
        config.name = format!("{}_goal_pose_client", nav.name());
        // The parameters are the navigator's, and the action name is already resolved.
        config.param_sources.clear();
        config.params.clear();
        config.remaps.clear();
        let (mut rt, _) = NodeRuntime::new::<NoParams>(config)?;
        let client = GoalClient::new(&mut rt, &action)?;
        Ok(GoalPoseClient { rt, client })
    }

    /// Sends `pose` with the default tree to `navigate_to_pose` (resent until accepted, at most
    /// [`GOAL_POSE_SEND_TIMEOUT`]): from there it is a goal like any client's (feedback, status,
    /// cancel, preemption in place). Requests no result: nobody reads it.
    async fn send(&self, pose: PoseStamped) {
        let (x, y, _) = pose.pose.xy_yaw();
        let goal = NavigateToPoseGoal {
            pose,
            behavior_tree: String::new(),
        };
        let start = std::time::Instant::now();
        if let Err(e) = self.client.wait_for_server(&self.rt, GOAL_POSE_SEND_TIMEOUT).await {
            tracing::warn!("goal_pose ({x:.2}, {y:.2}) dropped: {e}");
            return;
        }
        let left = GOAL_POSE_SEND_TIMEOUT.saturating_sub(start.elapsed());
        match self.client.send_goal(goal, left).await {
            Ok(id) => tracing::info!("goal_pose ({x:.2}, {y:.2}) sent as navigate_to_pose goal {id:?}"),
            Err(e) => tracing::warn!("goal_pose ({x:.2}, {y:.2}) dropped: {e}"),
        }
    }
}

async fn goal_pose_loop(client: &GoalPoseClient, sub: &ros_node::Subscription<PoseStamped>) {
    let mut stream = std::pin::pin!(sub.async_stream());
    while let Some(m) = stream.next().await {
        match m {
            Ok((pose, _)) => client.send(pose).await,
            Err(e) => tracing::warn!("goal_pose: {e}"),
        }
    }
}

async fn odom_loop(state: &NavState, sub: &ros_node::Subscription<Odometry>, frame: &str) {
    let mut stream = std::pin::pin!(sub.async_stream());
    while let Some(m) = stream.next().await {
        let Ok((odom, _)) = m else { continue };
        let pose = odom.pose.pose;
        let v = odom.twist.twist.linear;
        let finite = [
            pose.position.x,
            pose.position.y,
            pose.orientation.z,
            pose.orientation.w,
            v.x,
            v.y,
        ]
        .iter()
        .all(|x| x.is_finite());
        if !finite {
            tracing::warn!("odometry with NaN/inf dropped");
            continue;
        }
        let frame_id = if odom.header.frame_id.is_empty() {
            frame.to_string()
        } else {
            odom.header.frame_id
        };
        let mut d = state.lock();
        d.robot_pose = Some(PoseStamped {
            header: interfaces::std_msgs::Header::new(odom.header.stamp, frame_id),
            pose,
        });
        d.robot_speed_m_s = v.x.hypot(v.y);
    }
}

async fn obstacles_loop(state: &NavState, sub: &ros_node::Subscription<ObstacleArray>) {
    let mut stream = std::pin::pin!(sub.async_stream());
    while let Some(m) = stream.next().await {
        if let Ok((o, _)) = m {
            state.set_obstacles(o);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tree_nodes_model_file_gets_the_binarys_model_or_an_error_naming_it() {
        let none = NavigatorParams::default();
        assert!(none.tree_nodes_model_file.is_empty());
        write_tree_nodes_model(&none).unwrap();
        let file = std::env::temp_dir().join(format!("omninav_tree_nodes_model_{}.xml", std::process::id()));
        let p = NavigatorParams {
            tree_nodes_model_file: file.display().to_string(),
            ..NavigatorParams::default()
        };
        write_tree_nodes_model(&p).unwrap();
        let xml = std::fs::read_to_string(&file).unwrap();
        std::fs::remove_file(&file).unwrap();
        assert_eq!(xml, crate::tree_nodes_model_xml(false));
        for id in ["ComputePathToPose", "ReachPose", "LoopPoses", "PoseIsFeasible"] {
            assert!(xml.contains(&format!("ID=\"{id}\"")), "{id} missing:\n{xml}");
        }
        let bad = NavigatorParams {
            tree_nodes_model_file: "/nonexistent/dir/nodes.xml".into(),
            ..NavigatorParams::default()
        };
        let e = write_tree_nodes_model(&bad).unwrap_err().to_string();
        assert!(
            e.contains("tree_nodes_model_file") && e.contains("/nonexistent/dir/nodes.xml"),
            "{e}"
        );
    }
}
