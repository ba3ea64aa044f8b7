//! The navigator's shared state that tree nodes read without DDS calls: the latest robot pose,
//! the latest obstacle circles and a zero-velocity command hook. The navigator (or a test) writes
//! it from its subscriptions; nodes read it on every tick. (The goal is not here: the navigator's
//! goal session owns it and writes it to the blackboard.)

use std::sync::{Arc, Mutex, MutexGuard};

use interfaces::geometry_msgs::PoseStamped;
use interfaces::omninav_msgs::ObstacleArray;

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
}

impl std::fmt::Debug for NavStateData {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NavStateData")
            .field("robot_pose", &self.robot_pose.as_ref().map(|p| p.pose.xy_yaw()))
            .field("obstacles", &self.obstacles.as_ref().map(|o| o.obstacles.len()))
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
}
