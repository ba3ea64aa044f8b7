<?xml version="1.0"?>
<!-- Our own Groot2-style model of the Nav2 BT nodes used by the trees in this folder: enough to
     validate Nav2-style trees without their plugins. Written for bt_runtime's tests. -->
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="ComputePathToPose">
      <input_port name="goal" type="geometry_msgs::msg::PoseStamped">Destination to plan to</input_port>
      <input_port name="start" type="geometry_msgs::msg::PoseStamped">Start pose (current pose if not set)</input_port>
      <input_port name="planner_id" type="std::string">Planner plugin to use</input_port>
      <input_port name="server_name" type="std::string">Action server name</input_port>
      <input_port name="server_timeout" type="std::chrono::milliseconds">Server timeout</input_port>
      <output_port name="path" type="nav_msgs::msg::Path">Planned path</output_port>
      <output_port name="error_code_id" type="uint16_t">Error code</output_port>
      <output_port name="error_msg" type="std::string">Error message</output_port>
    </Action>
    <Action ID="ComputePathThroughPoses">
      <input_port name="goals" type="nav_msgs::msg::Goals">Destinations to plan through</input_port>
      <input_port name="start" type="geometry_msgs::msg::PoseStamped">Start pose</input_port>
      <input_port name="planner_id" type="std::string">Planner plugin to use</input_port>
      <input_port name="server_name" type="std::string">Action server name</input_port>
      <input_port name="server_timeout" type="std::chrono::milliseconds">Server timeout</input_port>
      <output_port name="path" type="nav_msgs::msg::Path">Planned path</output_port>
      <output_port name="error_code_id" type="uint16_t">Error code</output_port>
      <output_port name="error_msg" type="std::string">Error message</output_port>
    </Action>
    <Action ID="FollowPath">
      <input_port name="path" type="nav_msgs::msg::Path">Path to follow</input_port>
      <input_port name="controller_id" type="std::string">Controller plugin</input_port>
      <input_port name="goal_checker_id" type="std::string">Goal checker plugin</input_port>
      <input_port name="progress_checker_id" type="std::string">Progress checker plugin</input_port>
      <input_port name="server_name" type="std::string">Action server name</input_port>
      <input_port name="server_timeout" type="std::chrono::milliseconds">Server timeout</input_port>
      <output_port name="error_code_id" type="uint16_t">Error code</output_port>
      <output_port name="error_msg" type="std::string">Error message</output_port>
    </Action>
    <Action ID="ClearEntireCostmap">
      <input_port name="service_name" type="std::string">Service to call</input_port>
      <input_port name="server_timeout" type="std::chrono::milliseconds">Server timeout</input_port>
    </Action>
    <Action ID="Spin">
      <input_port name="spin_dist" type="double" default="1.57">Angle to spin, rad</input_port>
      <input_port name="time_allowance" type="double" default="10.0">Time allowed, s</input_port>
      <input_port name="is_recovery" type="bool" default="true">Whether this is a recovery</input_port>
      <input_port name="server_name" type="std::string">Action server name</input_port>
      <input_port name="server_timeout" type="std::chrono::milliseconds">Server timeout</input_port>
      <output_port name="error_code_id" type="uint16_t">Error code</output_port>
      <output_port name="error_msg" type="std::string">Error message</output_port>
    </Action>
    <Action ID="Wait">
      <input_port name="wait_duration" type="double" default="1.0">Time to wait, s</input_port>
      <input_port name="server_name" type="std::string">Action server name</input_port>
      <input_port name="server_timeout" type="std::chrono::milliseconds">Server timeout</input_port>
      <output_port name="error_code_id" type="uint16_t">Error code</output_port>
      <output_port name="error_msg" type="std::string">Error message</output_port>
    </Action>
    <Action ID="BackUp">
      <input_port name="backup_dist" type="double" default="0.15">Distance to back up, m</input_port>
      <input_port name="backup_speed" type="double" default="0.025">Speed, m/s</input_port>
      <input_port name="time_allowance" type="double" default="10.0">Time allowed, s</input_port>
      <input_port name="server_name" type="std::string">Action server name</input_port>
      <input_port name="server_timeout" type="std::chrono::milliseconds">Server timeout</input_port>
      <output_port name="error_code_id" type="uint16_t">Error code</output_port>
      <output_port name="error_msg" type="std::string">Error message</output_port>
    </Action>
    <Action ID="RemovePassedGoals">
      <input_port name="input_goals" type="nav_msgs::msg::Goals">Goals before pruning</input_port>
      <input_port name="radius" type="double" default="0.5">Radius to a goal to consider it passed, m</input_port>
      <input_port name="global_frame" type="std::string">Global frame</input_port>
      <input_port name="robot_base_frame" type="std::string">Robot base frame</input_port>
      <output_port name="output_goals" type="nav_msgs::msg::Goals">Goals after pruning</output_port>
    </Action>
    <Action ID="TruncatePath">
      <input_port name="input_path" type="nav_msgs::msg::Path">Path to truncate</input_port>
      <input_port name="distance" type="double" default="1.0">Distance to cut from the end, m</input_port>
      <output_port name="output_path" type="nav_msgs::msg::Path">Truncated path</output_port>
    </Action>
    <Action ID="PlannerSelector">
      <input_port name="topic_name" type="std::string" default="planner_selector">Topic to listen on</input_port>
      <input_port name="default_planner" type="std::string">Planner when nothing was selected</input_port>
      <output_port name="selected_planner" type="std::string">Chosen planner</output_port>
    </Action>
    <Action ID="ControllerSelector">
      <input_port name="topic_name" type="std::string" default="controller_selector">Topic to listen on</input_port>
      <input_port name="default_controller" type="std::string">Controller when nothing was selected</input_port>
      <output_port name="selected_controller" type="std::string">Chosen controller</output_port>
    </Action>
    <Action ID="CancelControl">
      <input_port name="service_name" type="std::string">Action to cancel</input_port>
      <input_port name="server_timeout" type="std::chrono::milliseconds">Server timeout</input_port>
    </Action>
    <Condition ID="GoalUpdated"/>
    <Condition ID="GlobalUpdatedGoal"/>
    <Condition ID="GoalReached">
      <input_port name="goal" type="geometry_msgs::msg::PoseStamped">Goal to check</input_port>
      <input_port name="global_frame" type="std::string">Global frame</input_port>
      <input_port name="robot_base_frame" type="std::string">Robot base frame</input_port>
    </Condition>
    <Condition ID="IsPathValid">
      <input_port name="path" type="nav_msgs::msg::Path">Path to check</input_port>
      <input_port name="server_timeout" type="std::chrono::milliseconds">Server timeout</input_port>
    </Condition>
    <Condition ID="IsStuck"/>
    <Decorator ID="GoalUpdatedController"/>
    <Decorator ID="PathLongerOnApproach">
      <input_port name="path" type="nav_msgs::msg::Path">Current path</input_port>
      <input_port name="prox_len" type="double" default="3.0">Proximity length, m</input_port>
      <input_port name="length_factor" type="double" default="2.0">How much longer the new path may be</input_port>
    </Decorator>
    <Decorator ID="DistanceController">
      <input_port name="distance" type="double" default="1.0">Distance between ticks, m</input_port>
      <input_port name="global_frame" type="std::string">Global frame</input_port>
      <input_port name="robot_base_frame" type="std::string">Robot base frame</input_port>
    </Decorator>
    <Decorator ID="GoalUpdater">
      <input_port name="input_goal" type="geometry_msgs::msg::PoseStamped">Original goal</input_port>
      <output_port name="output_goal" type="geometry_msgs::msg::PoseStamped">Updated goal</output_port>
    </Decorator>
    <Control ID="PipelineSequence"/>
    <Control ID="RecoveryNode">
      <input_port name="number_of_retries" type="int" default="1">Number of retries</input_port>
    </Control>
    <Control ID="RoundRobin"/>
  </TreeNodesModel>
</root>
