//! The navigator's parameters (Nav2's names where Nav2 has them; times in ms as Nav2), and
//! where a tree file name is looked up.

use std::path::{Path as FsPath, PathBuf};

use params::{NodeParams, ParamError, ParamSpec};

use crate::trees_dir;

/// A tree file as given, or, for a bare file name that does not exist as given, the shipped tree
/// of that name in [`trees_dir`].
pub fn resolve_tree(requested: &str) -> PathBuf {
    let r = FsPath::new(requested.trim());
    if !r.exists() && r.components().count() == 1 && trees_dir().join(r).exists() {
        trees_dir().join(r)
    } else {
        r.to_path_buf()
    }
}

/// The navigator's parameters (Nav2's names where Nav2 has them). Times in ms as Nav2.
#[derive(Debug, Clone, PartialEq)]
pub struct NavigatorParams {
    /// Tree file for NavigateToPose goals with an empty `behavior_tree` (default: the shipped
    /// `trees/navigate_w_global_route.xml`: the paper's tree with the global-route fallback;
    /// `trees/navigate_paper.xml` is the paper's figure 5 as published).
    pub default_nav_to_pose_bt_xml: String,
    /// Tree file for NavigateThroughPoses goals with an empty `behavior_tree` (default: the
    /// shipped `trees/navigate_through_poses_paper.xml`).
    pub default_nav_through_poses_bt_xml: String,
    /// Folder for one Groot2-replayable `.btlog` (BT.CPP FileLogger2) per navigation run,
    /// named `<tree>_<start ns>.btlog`; empty (the default) writes none.
    pub btlog_dir: String,
    /// File that receives, at start-up, the TreeNodesModel XML of every node we register (what
    /// the `tree_nodes_model` binary prints) for Groot2's node palette; empty (the default): none.
    pub tree_nodes_model_file: String,
    /// Serve Groot2's live monitoring (BT.CPP's Groot2Publisher) of the tree being run (Nav2's name).
    pub enable_groot_monitoring: bool,
    /// Groot2 server port (REP), [1, 65534]; the PUB socket takes the next port (Nav2's name, default 1667).
    pub groot_server_port: i64,
    /// Tick period (ms), [1, 1000]; Nav2's default 10.
    pub bt_loop_duration: i64,
    /// Default `server_timeout` of the action leaves (ms, discovery included), [1, 60000].
    /// Nav2's default is 20 ms; ours 1000 because it also covers DDS discovery (~0.13 s).
    pub default_server_timeout: i64,
    /// `robot_base_frame`: the robot's TF frame; its pose is TF `global_frame` <- this. Default
    /// `base_link` (set `base_footprint` for a driver whose odometry child frame it is).
    pub robot_base_frame: String,
    /// `global_frame`: goals are transformed into it when received (a frame TF cannot
    /// transform ends the goal TF_ERROR), feedback poses are in it. Default `odom`, the frame
    /// nmpc_controller plans in: the tree's goal is then continuous under a localization's
    /// `map -> odom` corrections; set `map` (Nav2's default) with a localization running.
    pub global_frame: String,
    /// `transform_tolerance` (s): how old a transform may be and still be used. Default 0.1.
    pub transform_tolerance_s: f64,
    /// Odometry topic (nav_msgs/Odometry): the speed, and the pose when TF has no chain.
    pub odom_topic: String,
    /// Obstacle circles topic (omninav_msgs/ObstacleArray) read by `PoseIsFeasible`.
    pub obstacles_topic: String,
    /// Velocity topic on which cancel / failure commands zero (geometry_msgs/Twist or TwistStamped).
    pub cmd_vel_topic: String,
    /// `enable_stamped_cmd_vel` (Nav2's name): the zero commands are geometry_msgs/TwistStamped
    /// (frame `robot_base_frame`), to match an nmpc_controller / base_controller set to stamped.
    /// Read-only after start-up. Default false.
    pub enable_stamped_cmd_vel: bool,
    /// Most poses a NavigateThroughPoses goal may carry (the paper: five), [1, 100].
    pub max_poses: i64,
    /// Blackboard keys `<prefix>_error_code` / `<prefix>_error_msg` reset at each goal and read
    /// for the result (Nav2's `error_code_name_prefixes`).
    pub error_code_name_prefixes: Vec<String>,
    /// Blackboard key of the goal pose (Nav2's `goal_blackboard_id`).
    pub goal_blackboard_id: String,
    /// Blackboard key of the goal poses (Nav2's `goals_blackboard_id`).
    pub goals_blackboard_id: String,
    /// Blackboard key of the planned path used for `distance_remaining` (Nav2's `path_blackboard_id`).
    pub path_blackboard_id: String,
}

impl Default for NavigatorParams {
    fn default() -> Self {
        NavigatorParams {
            default_nav_to_pose_bt_xml: trees_dir().join("navigate_w_global_route.xml").display().to_string(),
            default_nav_through_poses_bt_xml: trees_dir()
                .join("navigate_through_poses_paper.xml")
                .display()
                .to_string(),
            btlog_dir: String::new(),
            tree_nodes_model_file: String::new(),
            enable_groot_monitoring: false,
            groot_server_port: 1667,
            bt_loop_duration: 10,
            default_server_timeout: 1000,
            robot_base_frame: "base_link".into(),
            global_frame: "odom".into(),
            transform_tolerance_s: 0.1,
            odom_topic: "odom".into(),
            obstacles_topic: "obstacles".into(),
            cmd_vel_topic: "cmd_vel".into(),
            enable_stamped_cmd_vel: false,
            max_poses: 5,
            error_code_name_prefixes: vec!["compute_path".into(), "reach_pose".into()],
            goal_blackboard_id: "goal".into(),
            goals_blackboard_id: "goals".into(),
            path_blackboard_id: "path".into(),
        }
    }
}

impl NodeParams for NavigatorParams {
    fn specs() -> Vec<ParamSpec<Self>> {
        vec![
            Self::param(
                "default_nav_to_pose_bt_xml",
                "tree file for NavigateToPose goals without behavior_tree",
                |p| &p.default_nav_to_pose_bt_xml,
                |p| &mut p.default_nav_to_pose_bt_xml,
            ),
            Self::param(
                "default_nav_through_poses_bt_xml",
                "tree file for NavigateThroughPoses goals without behavior_tree",
                |p| &p.default_nav_through_poses_bt_xml,
                |p| &mut p.default_nav_through_poses_bt_xml,
            ),
            Self::param(
                "btlog_dir",
                "folder for a Groot2-replayable .btlog of each run (empty: none)",
                |p| &p.btlog_dir,
                |p| &mut p.btlog_dir,
            ),
            Self::param(
                "tree_nodes_model_file",
                "file for the TreeNodesModel XML of our nodes, written at start-up (empty: none)",
                |p| &p.tree_nodes_model_file,
                |p| &mut p.tree_nodes_model_file,
            )
            .read_only(),
            Self::param(
                "enable_groot_monitoring",
                "serve Groot2 live monitoring on groot_server_port",
                |p| &p.enable_groot_monitoring,
                |p| &mut p.enable_groot_monitoring,
            )
            .read_only(),
            Self::param(
                "groot_server_port",
                "Groot2 REP port (PUB: port + 1)",
                |p| &p.groot_server_port,
                |p| &mut p.groot_server_port,
            )
            .range(1.0, 65534.0)
            .read_only(),
            Self::param(
                "bt_loop_duration",
                "tick period (ms)",
                |p| &p.bt_loop_duration,
                |p| &mut p.bt_loop_duration,
            )
            .range(1.0, 1000.0),
            Self::param(
                "default_server_timeout",
                "default server_timeout of the action leaves (ms, discovery included)",
                |p| &p.default_server_timeout,
                |p| &mut p.default_server_timeout,
            )
            .range(1.0, 60000.0),
            Self::param(
                "robot_base_frame",
                "robot TF frame (its pose: global_frame <- robot_base_frame)",
                |p| &p.robot_base_frame,
                |p| &mut p.robot_base_frame,
            )
            .read_only(),
            Self::param(
                "global_frame",
                "frame goals are transformed into and feedback poses are in",
                |p| &p.global_frame,
                |p| &mut p.global_frame,
            )
            .read_only(),
            Self::param(
                "transform_tolerance",
                "how old a transform may be and still be used (s)",
                |p| &p.transform_tolerance_s,
                |p| &mut p.transform_tolerance_s,
            )
            .range(0.0, 60.0)
            .read_only(),
            Self::param("odom_topic", "odometry topic", |p| &p.odom_topic, |p| &mut p.odom_topic).read_only(),
            Self::param(
                "obstacles_topic",
                "obstacle circles topic",
                |p| &p.obstacles_topic,
                |p| &mut p.obstacles_topic,
            )
            .read_only(),
            Self::param(
                "cmd_vel_topic",
                "velocity topic for zero commands",
                |p| &p.cmd_vel_topic,
                |p| &mut p.cmd_vel_topic,
            )
            .read_only(),
            Self::param(
                "enable_stamped_cmd_vel",
                "zero commands as TwistStamped instead of Twist",
                |p| &p.enable_stamped_cmd_vel,
                |p| &mut p.enable_stamped_cmd_vel,
            )
            .read_only(),
            Self::param(
                "max_poses",
                "most poses of a NavigateThroughPoses goal",
                |p| &p.max_poses,
                |p| &mut p.max_poses,
            )
            .range(1.0, 100.0),
            Self::param(
                "error_code_name_prefixes",
                "blackboard <prefix>_error_code keys for the result",
                |p| &p.error_code_name_prefixes,
                |p| &mut p.error_code_name_prefixes,
            ),
            Self::param(
                "goal_blackboard_id",
                "blackboard key of the goal",
                |p| &p.goal_blackboard_id,
                |p| &mut p.goal_blackboard_id,
            )
            .read_only(),
            Self::param(
                "goals_blackboard_id",
                "blackboard key of the goals",
                |p| &p.goals_blackboard_id,
                |p| &mut p.goals_blackboard_id,
            )
            .read_only(),
            Self::param(
                "path_blackboard_id",
                "blackboard key of the path",
                |p| &p.path_blackboard_id,
                |p| &mut p.path_blackboard_id,
            )
            .read_only(),
        ]
    }

    fn validate(&self) -> Result<(), ParamError> {
        for (name, v) in [
            ("default_nav_to_pose_bt_xml", &self.default_nav_to_pose_bt_xml),
            (
                "default_nav_through_poses_bt_xml",
                &self.default_nav_through_poses_bt_xml,
            ),
            ("goal_blackboard_id", &self.goal_blackboard_id),
            ("goals_blackboard_id", &self.goals_blackboard_id),
            ("path_blackboard_id", &self.path_blackboard_id),
            ("odom_topic", &self.odom_topic),
            ("obstacles_topic", &self.obstacles_topic),
            ("cmd_vel_topic", &self.cmd_vel_topic),
        ] {
            if v.trim().is_empty() {
                return Err(ParamError::invalid(name, "must not be empty"));
            }
        }
        if !self.btlog_dir.is_empty() && !FsPath::new(&self.btlog_dir).is_dir() {
            return Err(ParamError::invalid(
                "btlog_dir",
                format!("`{}` is not an existing folder (empty: no .btlog)", self.btlog_dir),
            ));
        }
        // A default tree that does not exist is a start-up error (and a refused set), not a
        // failure of the first goal.
        for (name, v) in [
            ("default_nav_to_pose_bt_xml", &self.default_nav_to_pose_bt_xml),
            (
                "default_nav_through_poses_bt_xml",
                &self.default_nav_through_poses_bt_xml,
            ),
        ] {
            if !resolve_tree(v).is_file() {
                return Err(ParamError::invalid(
                    name,
                    format!("tree file `{v}` does not exist (nor in {})", trees_dir().display()),
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use params::{ParamValue, Params};

    #[test]
    fn defaults_validate_and_point_at_shipped_trees() {
        let p = Params::<NavigatorParams>::defaults().unwrap().get();
        assert!(FsPath::new(&p.default_nav_to_pose_bt_xml).exists());
        assert!(FsPath::new(&p.default_nav_through_poses_bt_xml).exists());
        assert_eq!(p.bt_loop_duration, 10);
    }

    #[test]
    fn a_missing_default_tree_is_a_start_up_error_naming_it() {
        let e = Params::<NavigatorParams>::with_overrides(&[(
            "default_nav_to_pose_bt_xml".into(),
            ParamValue::String("/nonexistent/tree.xml".into()),
            "test".into(),
        )])
        .unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("default_nav_to_pose_bt_xml") && text.contains("/nonexistent/tree.xml"),
            "{text}"
        );
        // A bare name of a shipped tree resolves against trees_dir().
        let ok = Params::<NavigatorParams>::with_overrides(&[(
            "default_nav_to_pose_bt_xml".into(),
            ParamValue::String("navigate_w_global_route.xml".into()),
            "test".into(),
        )]);
        assert!(ok.is_ok());
    }

    #[test]
    fn bad_parameters_name_the_key_and_range() {
        let e = Params::<NavigatorParams>::with_overrides(&[(
            "bt_loop_duration".into(),
            ParamValue::Integer(0),
            "test".into(),
        )])
        .unwrap_err();
        assert!(
            e.to_string().contains("bt_loop_duration") && e.to_string().contains("[1, 1000]"),
            "{e}"
        );
    }
}
