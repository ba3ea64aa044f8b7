//! The navigator's shared state that tree nodes read without DDS calls: the latest robot pose,
//! the latest obstacle circles, a zero-velocity command hook, the odometry velocity history, an
//! optional TF source and the navigator parameters Nav2's nodes read ([`TreeNodeParams`]). The
//! navigator (or a test) writes it from its subscriptions; nodes read it on every tick.
//! [`NavState::robot_pose_in`] is the one place a node gets the robot pose. (The goal is not
//! here: the navigator's goal session owns it and writes it to the blackboard.)

use std::sync::{Arc, Mutex, MutexGuard};

use interfaces::builtin_interfaces::Time;
use interfaces::geometry_msgs::{PoseStamped, Twist};
use interfaces::omninav_msgs::ObstacleArray;

use crate::frames::{pose_of_transform, PoseUnavailable, TransformSource};
use crate::odometry::{OdomHistory, VelocitySample};

/// The bt_navigator parameters that Nav2's tree nodes read from their ROS node (Nav2's names),
/// copied here by the navigator. Defaults: Nav2's, frames as our navigator's.
#[derive(Debug, Clone, PartialEq)]
pub struct TreeNodeParams {
    /// `global_frame`: used by nodes whose `global_frame` port is empty or absent. Default `odom`.
    pub global_frame: String,
    /// `robot_base_frame`: used by nodes whose `robot_base_frame` port is empty. Default `base_link`.
    pub robot_base_frame: String,
    /// `goal_reached_tol` (m) of `GoalReached`, > 0. Default 0.25.
    pub goal_reached_tol_m: f64,
    /// `filter_duration` (s) of the odometry smoother read by `SpeedController`, > 0. Default 0.3.
    pub filter_duration_s: f64,
    /// `goal_updater_topic` (geometry_msgs/PoseStamped) of `GoalUpdater`. Default `goal_update`.
    pub goal_updater_topic: String,
    /// `goals_updater_topic` (nav_msgs/Goals) of `GoalUpdater`. Default `goals_update`.
    pub goals_updater_topic: String,
}

impl Default for TreeNodeParams {
    fn default() -> Self {
        TreeNodeParams {
            global_frame: "odom".into(),
            robot_base_frame: "base_link".into(),
            goal_reached_tol_m: 0.25,
            filter_duration_s: 0.3,
            goal_updater_topic: "goal_update".into(),
            goals_updater_topic: "goals_update".into(),
        }
    }
}

/// A [`TreeNodeParams`] value out of range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("parameter `{key}`: {message}")]
pub struct InvalidTreeNodeParam {
    /// Parameter name.
    pub key: &'static str,
    /// What is wrong and the allowed range.
    pub message: String,
}

impl TreeNodeParams {
    /// Checks every value: frames and topics non-empty, tolerances finite and > 0.
    pub fn validate(&self) -> Result<(), InvalidTreeNodeParam> {
        for (key, v) in [
            ("global_frame", &self.global_frame),
            ("robot_base_frame", &self.robot_base_frame),
            ("goal_updater_topic", &self.goal_updater_topic),
            ("goals_updater_topic", &self.goals_updater_topic),
        ] {
            if v.trim().is_empty() {
                return Err(InvalidTreeNodeParam {
                    key,
                    message: "must not be empty".into(),
                });
            }
        }
        for (key, v) in [
            ("goal_reached_tol", self.goal_reached_tol_m),
            ("filter_duration", self.filter_duration_s),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(InvalidTreeNodeParam {
                    key,
                    message: format!("must be a finite number > 0, got {v}"),
                });
            }
        }
        Ok(())
    }
}

/// A hook that commands zero velocity (the navigator publishes a zero `cmd_vel`).
pub type StopHook = Arc<dyn Fn() + Send + Sync>;

/// What the state holds.
#[derive(Default, Clone)]
pub struct NavStateData {
    /// Latest robot pose in the global frame (from odometry).
    pub robot_pose: Option<PoseStamped>,
    /// Planar speed of the robot from the latest odometry (m/s).
    pub robot_speed_m_s: f64,
    /// Latest obstacle circles (`radius` includes the safety radius).
    pub obstacles: Option<ObstacleArray>,
    /// Odometry velocity history (see [`NavState::record_velocity`]).
    pub odom_history: OdomHistory,
    /// Navigator parameters read by Nav2's nodes.
    pub params: TreeNodeParams,
    /// The TF buffer, when the navigator has one.
    pub tf: Option<Arc<dyn TransformSource>>,
}

impl std::fmt::Debug for NavStateData {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NavStateData")
            .field("robot_pose", &self.robot_pose.as_ref().map(|p| p.pose.xy_yaw()))
            .field("obstacles", &self.obstacles.as_ref().map(|o| o.obstacles.len()))
            .field("params", &self.params)
            .field("tf", &self.tf.is_some())
            .finish()
    }
}

/// Shared, cloneable handle on the navigator's state.
#[derive(Clone, Default)]
pub struct NavState {
    data: Arc<Mutex<NavStateData>>,
    stop: Arc<Mutex<Option<StopHook>>>,
}

impl std::fmt::Debug for NavState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.lock().fmt(f)
    }
}

impl NavState {
    /// An empty state.
    pub fn new() -> Self {
        Self::default()
    }

    /// Locks the data (held only for short copies; never across an await or a tick).
    pub fn lock(&self) -> MutexGuard<'_, NavStateData> {
        self.data.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Latest robot pose.
    pub fn robot_pose(&self) -> Option<PoseStamped> {
        self.lock().robot_pose.clone()
    }

    /// Sets the robot pose.
    pub fn set_robot_pose(&self, p: PoseStamped) {
        self.lock().robot_pose = Some(p);
    }

    /// Sets the obstacles.
    pub fn set_obstacles(&self, o: ObstacleArray) {
        self.lock().obstacles = Some(o);
    }

    /// Installs the zero-velocity hook.
    pub fn set_stop_hook(&self, hook: StopHook) {
        *self.stop.lock().unwrap_or_else(|e| e.into_inner()) = Some(hook);
    }

    /// Commands zero velocity through the hook; false when none is installed.
    pub fn stop_robot(&self) -> bool {
        let hook = self.stop.lock().unwrap_or_else(|e| e.into_inner()).clone();
        match hook {
            Some(h) => {
                h();
                true
            }
            None => false,
        }
    }

    /// Records one odometry velocity (body frame) for the smoother and the stuck detector: the
    /// navigator calls it for every accepted odometry message.
    pub fn record_velocity(&self, stamp: Time, twist: &Twist) {
        let mut d = self.lock();
        let filter = d.params.filter_duration_s;
        d.odom_history.push(
            VelocitySample {
                stamp_s: stamp.to_secs_f64(),
                vx_m_s: twist.linear.x,
                vy_m_s: twist.linear.y,
                wz_rad_s: twist.angular.z,
            },
            filter,
        );
    }

    /// Planar speed (m/s) of the mean twist over `filter_duration` (Nav2's OdomSmoother); the
    /// latest odometry speed while no velocity was recorded.
    pub fn smoothed_speed_m_s(&self) -> f64 {
        let d = self.lock();
        d.odom_history
            .smoothed_twist()
            .map_or(d.robot_speed_m_s, |(vx, vy, _)| vx.hypot(vy))
    }

    /// Forward acceleration between the two latest recorded velocities (m/s^2).
    pub fn accel_x_m_s2(&self) -> Option<f64> {
        self.lock().odom_history.accel_x_m_s2()
    }

    /// The navigator parameters Nav2's nodes read.
    pub fn tree_node_params(&self) -> TreeNodeParams {
        self.lock().params.clone()
    }

    /// Replaces them after [`TreeNodeParams::validate`]; on error the old values stay.
    pub fn set_tree_node_params(&self, p: TreeNodeParams) -> Result<(), InvalidTreeNodeParam> {
        p.validate()?;
        self.lock().params = p;
        Ok(())
    }

    /// Installs the TF source robot poses and `TransformAvailable` use.
    pub fn set_transform_source(&self, tf: Arc<dyn TransformSource>) {
        self.lock().tf = Some(tf);
    }

    /// The TF source, if installed.
    pub fn transform_source(&self) -> Option<Arc<dyn TransformSource>> {
        self.lock().tf.clone()
    }

    /// The robot pose in `global_frame` (Nav2's `getCurrentPose(global_frame, robot_base_frame)`);
    /// an empty frame means the navigator's parameter. With a TF source installed the pose is
    /// looked up there; without one, or when it has no such chain, it is the odometry pose, if
    /// that is in `global_frame`.
    pub fn robot_pose_in(&self, global_frame: &str, robot_base_frame: &str) -> Result<PoseStamped, PoseUnavailable> {
        let (odom, tf, params) = {
            let d = self.lock();
            (d.robot_pose.clone(), d.tf.clone(), d.params.clone())
        };
        let global = if global_frame.is_empty() {
            params.global_frame.as_str()
        } else {
            global_frame
        };
        let base = if robot_base_frame.is_empty() {
            params.robot_base_frame.as_str()
        } else {
            robot_base_frame
        };
        // TF first; without the chain (a driver publishing no odom -> base TF yet), the
        // odometry pose when it is in the asked frame.
        let tf_error = match tf.map(|tf| tf.lookup_latest(global, base)) {
            Some(Ok(t)) => return Ok(pose_of_transform(&t)),
            Some(Err(e)) => Some(e),
            None => None,
        };
        let odom = match (odom, tf_error) {
            (Some(o), _) if o.header.frame_id == global => return Ok(o),
            (_, Some(e)) => return Err(e.into()),
            (o, None) => o.ok_or(PoseUnavailable::NoOdometry)?,
        };
        if odom.header.frame_id == global {
            Ok(odom)
        } else {
            Err(PoseUnavailable::NoTransformSource {
                asked: global.to_string(),
                odometry_frame: odom.header.frame_id,
            })
        }
    }
}
