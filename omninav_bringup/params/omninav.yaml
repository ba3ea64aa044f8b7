# omninav_bringup/params/omninav.yaml: the default parameters of the whole omninav stack, in
# Nav2's layout (`<node>: ros__parameters: ...`), for `ros2 launch omninav_bringup
# omninav.launch.py` and `ros2 run <pkg> <exe> --ros-args --params-file <this file>`.
#
# Every parameter of every node is listed with its unit, meaning and allowed range; the values
# are the nodes' own defaults (the paper's sim1 set-up). A line `# name: value` is a parameter
# left at its default (an empty list, or a path the launch file fills in); remove the `#` to set it.
# Node keys are `/**/<node>` so the file applies in any namespace (`-r __ns:=/robot1`), as rcl
# and our `params` crate both read that wildcard. Frames follow REP-105: odom -> base_link
# (this stack has no map frame: goals, obstacles and plans are in `odom`).
# Checked by `cargo test --test bringup_params` (every key known, every value valid, no
# parameter missing) and by .ci/colcon.sh (each node started with this file).

# --- mecanum_base: base_controller (cmd_vel -> the four wheel speeds) -------------------------
/**/base_controller:
  ros__parameters:
    # Follow /clock (simulated time) instead of the wall clock (bool).
    use_sim_time: false
    # Wheel radius r (m), [0.001, 10].
    wheel_radius_m: 0.1
    # Half wheel-base lx, robot centre to the wheel axles along x (m), [0.001, 10].
    half_wheelbase_m: 0.3
    # Half track ly, robot centre to the wheel planes along y (m), [0.001, 10].
    half_track_m: 0.2
    # Wheel-speed limit; a larger command is scaled down uniformly, keeping its direction (rad/s), [0.001, 1000].
    max_wheel_speed_rad_s: 4.0
    # Watchdog: command zero wheel speeds when the last cmd_vel is older than this (s), [0.01, 60].
    cmd_timeout_s: 0.5
    # Fixed rate of wheel_commands (Hz), [1, 1000].
    publish_rate_hz: 50.0
    # Also publish wheel_commands at once on every accepted cmd_vel (bool).
    publish_on_command: true
    # Subscribe cmd_vel as geometry_msgs/TwistStamped instead of Twist (bool, read-only after start-up;
    # Nav2's name, formerly use_stamped). Set it alike on every node that publishes or reads cmd_vel.
    enable_stamped_cmd_vel: false
    # Wheel joint names in wheel_commands (sensor_msgs/JointState), order front-left, front-right, rear-left, rear-right.
    joint_names: [wheel_front_left_joint, wheel_front_right_joint, wheel_rear_left_joint, wheel_rear_right_joint]
    # Header frame of wheel_commands (frame id).
    frame_id: base_link

# --- mecanum_base: mecanum_sim (kinematic simulator; started with use_simulator:=true) --------
/**/mecanum_sim:
  ros__parameters:
    # Follow /clock (bool); the launch file sets it with publish_clock from use_sim_time.
    use_sim_time: false
    # Scenario file (start pose, robot, obstacles, walls; see scenarios/README.md); empty = empty world (path, read-only).
    # The launch file passes share/omninav_bringup/scenarios/paper_sim1.yaml unless scenario:=... is given.
    scenario: ""
    # Start pose [x (m), y (m), yaw (rad)] in odom; unset = the scenario's start or the origin (read-only), each in [-1e6, 1e6].
    # start_pose: [0.0, 0.0, 0.0]
    # Wheel radius when no scenario is loaded (m), [0.001, 10], read-only.
    wheel_radius_m: 0.1
    # Half wheel-base lx when no scenario is loaded (m), [0.001, 10], read-only.
    half_wheelbase_m: 0.3
    # Half track ly when no scenario is loaded (m), [0.001, 10], read-only.
    half_track_m: 0.2
    # Physical wheel-speed limit when no scenario is loaded (rad/s), [0.001, 1000], read-only.
    max_wheel_speed_rad_s: 4.0
    # Integration and odom / tf rate (Hz of simulated time), [1, 1000].
    rate_hz: 50.0
    # Laser scan rate of scan_front and scan_rear (Hz of simulated time), [0.1, 200].
    scan_rate_hz: 20.0
    # Beams per laser (count), [2, 100000], read-only.
    beams: 1080
    # Field of view of each laser (rad; 4.712 = 270 deg), [0.01, 2 pi], read-only.
    fov_rad: 4.71238898038469
    # Laser minimum range (m), [0, 1000], read-only; must be below range_max_m.
    range_min_m: 0.05
    # Laser maximum range (m), [0.01, 1000], read-only.
    range_max_m: 10.0
    # Gaussian range noise, standard deviation (m), [0, 10], read-only.
    noise_std_m: 0.0
    # Noise seed (integer; the rear laser uses seed + 1), read-only.
    seed: 1
    # Frame id of the front laser (read-only).
    front_laser_frame: laser_front
    # Mount base_link -> front laser [x (m), y (m), yaw (rad)], each in [-100, 100], read-only.
    front_laser_pose: [0.35, 0.0, 0.0]
    # Frame id of the rear laser, different from the front one (read-only).
    rear_laser_frame: laser_rear
    # Mount base_link -> rear laser [x (m), y (m), yaw (rad)], each in [-100, 100], read-only.
    rear_laser_pose: [-0.35, 0.0, 3.141592653589793]
    # Frame of the ground truth and of the scenario's coordinates, REP-105 `map` (read-only).
    map_frame: map
    # Publish map_frame -> odom_frame on /tf; set false when a localizer (AMCL, slam_toolbox) publishes it (bool, read-only).
    publish_map_to_odom: true
    # Where odom_frame starts in map_frame [x (m), y (m), yaw (rad)], each in [-1e6, 1e6], read-only.
    # Identity by default: nmpc_controller and bt_navigator still plan in odom (issue 10).
    map_to_odom: [0.0, 0.0, 0.0]
    # Drift of odom_frame in map_frame [x (m/s), y (m/s), yaw (rad/s)], each in [-100, 100], read-only.
    map_to_odom_drift: [0.0, 0.0, 0.0]
    # Odometry frame id, REP-105 `odom` (read-only).
    odom_frame: odom
    # Robot base frame id, REP-105 `base_link` (read-only).
    base_frame: base_link
    # Wheel joint names expected in wheel_commands, order FL, FR, RL, RR.
    joint_names: [wheel_front_left_joint, wheel_front_right_joint, wheel_rear_left_joint, wheel_rear_right_joint]
    # Stop the wheels when no wheel command came for this long (s of simulated time), [0.01, 60].
    wheel_cmd_timeout_s: 0.5
    # Run in simulated time and publish /clock (bool, read-only); the launch file sets it from use_sim_time.
    publish_clock: false
    # Simulated seconds per wall second when publish_clock is true (ratio), [0.01, 100].
    real_time_factor: 1.0
    # Extra circles added at run time, flat [x (m), y (m), r (m), ...] in odom; settable while running.
    # obstacles: [1.5, 0.5, 0.2]

# --- obstacle_layer (scans -> obstacle circles, the paper's section 3.1) ----------------------
/**/obstacle_layer:
  ros__parameters:
    # Follow /clock (bool).
    use_sim_time: false
    # Scan points farther than this from the robot are ignored, d_max (m), [0.1, 100].
    d_max_m: 3.0
    # Radius R of each obstacle circle made from scan points (m), [0.01, 10].
    safety_radius_m: 0.2
    # At most this many scan circles are published, nearest first (count), [1, 10000].
    max_circles: 64
    # Detections not renewed by a scan for this long are forgotten (s), [0.01, 3600].
    decay_s: 2.0
    # Clusters with fewer scan points are dropped as noise (count), [1, 1000].
    min_points_per_circle: 1
    # A cluster within this distance of a known circle is merged into it (m), [0, 10].
    merge_tolerance_m: 0.05
    # Detections kept in memory at most (count), [1, 1000000], at least max_circles.
    max_memory: 512
    # Previously known circles, flat [x (m), y (m), r (m), ...] in global_frame, each in [-1e6, 1e6].
    # known_obstacles: [1.0, 0.0, 1.0]
    # Rate of obstacles and obstacle_markers (Hz), [0.5, 200].
    publish_rate_hz: 20.0
    # A scan stamped this much before the newest of its laser is dropped (s), [0, 3600].
    reorder_tolerance_s: 0.5
    # A scan with more beams is refused (count), [1, 1000000].
    max_beams: 20000
    # Lasers (frames) tracked at most (count), [1, 1024].
    max_lasers: 16
    # sensor_msgs/LaserScan topics; each scan is placed by TF from its header.frame_id at its stamp
    # (no transform: dropped with a warning, never integrated) (topic names, read-only).
    scan_topics: [scan_front, scan_rear]
    # Frame the scans are placed in and the circles published in (frame id, read-only).
    global_frame: odom
    # The robot's frame in TF; d_max_m and the footprint are around it (frame id, read-only).
    robot_base_frame: base_link
    # TF data up to this old is used for a scan or the robot pose, Nav2's transform_tolerance (s), [0, 10].
    transform_tolerance: 0.3
    # Publish obstacle_markers (visualization_msgs/MarkerArray for RViz) (bool).
    publish_markers: true
    # Radius of the robot footprint published on ~/published_footprint: 16 vertices on the circle,
    # geometry_msgs/PolygonStamped in global_frame, as Nav2's robot_radius (m), [0, 10].
    robot_radius: 0.2
    # Footprint polygon instead of the circle, flat [x (m), y (m), ...] in base_frame, >= 3 vertices, each in [-100, 100].
    # footprint_points: [0.4, 0.3, -0.4, 0.3, -0.4, -0.3, 0.4, -0.3]

# --- nmpc_controller (compute_path_to_pose + reach_pose action servers) -----------------------
/**/nmpc_controller:
  ros__parameters:
    # Follow /clock (bool).
    use_sim_time: false
    # Diagonal state weight Q on [x, y, yaw] (3 numbers, each in [0, 1e9]).
    Q: [200.0, 200.0, 1000.0]
    # Diagonal wheel-speed weight R on [FL, FR, RL, RR] (4 numbers, each in (0, 1e9]).
    R: [10.0, 10.0, 10.0, 10.0]
    # Diagonal terminal weight P on [x, y, yaw] (3 numbers, each in [0, 1e9]).
    P: [200.0, 200.0, 1000.0]
    # Prediction horizon N (steps), [1, 500].
    N: 20
    # Sampling time of the prediction and of the control loop (s), [0.001, 10].
    dt: 0.2
    # Lower wheel-speed limit (rad/s), [-1000, 0].
    u_min: -4.0
    # Upper wheel-speed limit (rad/s), [0, 1000].
    u_max: 4.0
    # Wheel radius (m), [1e-4, 10].
    wheel_radius: 0.1
    # Half wheel-base lx (m), [1e-4, 10].
    lx: 0.3
    # Half track ly (m), [1e-4, 10].
    ly: 0.2
    # Robot footprint radius (m), [0, 10].
    robot_radius: 0.2
    # Footprint radius kept from sensed (scan) obstacles (m), [0, 10]: the robot centre stays
    # safety_radius + r from a scan circle of radius r, so >= safety_radius from its laser points.
    safety_radius: 0.2
    # SQP mode, `converged` (iterate SQP each step) or `rti` (one QP per step, real-time iteration).
    sqp_mode: converged
    # SQP iterations per control step in converged mode (count), [1, 1000].
    max_sqp_iterations: 20
    # Goal position tolerance (m), [1e-4, 10].
    xy_goal_tolerance: 0.05
    # Goal yaw tolerance (rad), [1e-4, 3.15].
    yaw_goal_tolerance: 0.05
    # Abort ReachPose with STALLED after no progress for this long (s), [0.01, 3600].
    stall_time: 5.0
    # Progress that resets the stall timer (m, and the same number in rad for the yaw), [0, 10].
    stall_min_progress: 0.02
    # Abort ReachPose with ODOM_STALE when odometry is older than this (s), [0.001, 3600].
    odom_timeout: 0.5
    # Failed solves in a row before aborting (count), [1, 10000].
    max_consecutive_failures: 5
    # Along a ReachPose reference path, track the pose this far ahead (m), [0.001, 100].
    path_lookahead: 0.6
    # Circles known beforehand, flat [x (m), y (m), radius (m), ...] in global_frame.
    # known_obstacles: [1.0, 0.0, 1.0]
    # Ignore an obstacles message older than this (s), [0.001, 3600].
    obstacle_timeout: 2.0
    # Frame the NMPC plans and tracks in; goals and obstacles are transformed into it by TF
    # (frame id, read-only; odom by default: continuous, a relocalization never jumps the state).
    global_frame: odom
    # Publish cmd_vel as geometry_msgs/TwistStamped (header frame robot_base_frame, node clock stamp)
    # instead of Twist, Nav2 Kilted's controller_server parameter (bool, read-only after start-up).
    # Set it alike on every node that publishes or reads cmd_vel.
    enable_stamped_cmd_vel: false
    # The robot's frame in TF (the robot pose is TF global_frame <- robot_base_frame, re-read every
    # control step) and the header frame of stamped cmd_vel (frame id, read-only).
    robot_base_frame: base_link
    # Odometry topic (nav_msgs/Odometry): freshness and velocity; the pose when TF has no
    # global_frame <- robot_base_frame chain (topic, read-only).
    odom_topic: odom
    # TF data up to this old is used for goals, obstacles and the robot pose, Nav2's
    # transform_tolerance (s), [0, 60].
    transform_tolerance: 0.1
    # Wall-time budget of one compute_path_to_pose (s), [0.001, 600].
    planner_time_budget: 5.0
    # Simulated time a planning rollout may take to reach the goal (s), [0.01, 3600].
    planner_max_sim_time: 60.0
    # Margin of the route planner beyond the footprint (m), [0, 10].
    route_margin: 0.1
    # The route planner plans on every obstacle circle seen within this long (s), [0.01, 3600].
    obstacle_memory_time: 10.0
    # At most this many poses in a compute_path_to_pose result, evenly decimated (count, 0 = all; the plan topic has all), [0, 1e6].
    # 12 here (the node's own default is 0): rustdds 0.15.1 loses action replies above ~1.4 KB
    # (~15 poses) to Fast DDS clients, so rclpy / ros2 action clients would never get the result.
    result_max_poses: 12

# --- behavior_trees: bt_navigator (navigate_to_pose, navigate_through_poses, goal_pose) ------
/**/bt_navigator:
  ros__parameters:
    # Follow /clock (bool).
    use_sim_time: false
    # Tree files (paths) for goals with an empty behavior_tree. Left out here as in Nav2's own
    # nav2_params.yaml: the launch file sets them to share/behavior_trees/trees/... (found through
    # the ament index); the built-in default is share/behavior_trees/trees of the install (or the crate's trees/ folder).
    # default_nav_to_pose_bt_xml: <prefix>/share/behavior_trees/trees/navigate_w_global_route.xml
    # default_nav_through_poses_bt_xml: <prefix>/share/behavior_trees/trees/navigate_through_poses_paper.xml
    # Folder for one Groot2-replayable .btlog per navigation run (path; empty: none; must exist).
    btlog_dir: ""
    # File written at start-up with the TreeNodesModel XML of all our BT nodes, for Groot2's palette (path; empty: none; read-only).
    tree_nodes_model_file: ""
    # Serve Groot2's live monitoring of the tree being run, as BT.CPP's Groot2Publisher (bool; read-only).
    enable_groot_monitoring: false
    # Groot2 server port: ZeroMQ REP on it, PUB on the next one (port, [1, 65534]; read-only).
    groot_server_port: 1667
    # Tick period of the tree (ms, as Nav2), [1, 1000].
    bt_loop_duration: 10
    # Default server_timeout of the action leaves, DDS discovery included (ms), [1, 60000].
    default_server_timeout: 1000
    # Robot frame (frame id, REP-105 base_link; read-only).
    robot_base_frame: base_link
    # Frame goals are transformed into by TF when received, and of feedback poses and obstacles
    # (frame id, read-only; odom by default, map with a localization).
    global_frame: odom
    # TF data up to this old is used for goals and the robot pose, Nav2's transform_tolerance
    # (s), [0, 60]; read-only.
    transform_tolerance: 0.1
    # Odometry topic (nav_msgs/Odometry) giving the robot pose in global_frame (topic, read-only).
    odom_topic: odom
    # Obstacle circles topic (omninav_msgs/ObstacleArray) read by PoseIsFeasible (topic, read-only).
    obstacles_topic: obstacles
    # Velocity topic on which cancel and failure command zero (geometry_msgs/Twist) (topic, read-only).
    cmd_vel_topic: cmd_vel
    # The zero commands as geometry_msgs/TwistStamped (frame robot_base_frame) instead of Twist (bool,
    # read-only). Set it alike on every node that publishes or reads cmd_vel.
    enable_stamped_cmd_vel: false
    # Most poses one NavigateThroughPoses goal may carry (count; the paper: five), [1, 100].
    max_poses: 5
    # Blackboard keys <prefix>_error_code / <prefix>_error_msg reset at each goal and read for the result (names).
    error_code_name_prefixes: [compute_path, reach_pose]
    # Blackboard key of the goal pose (name, read-only).
    goal_blackboard_id: goal
    # Blackboard key of the goal poses (name, read-only).
    goals_blackboard_id: goals
    # Blackboard key of the planned path used for distance_remaining (name, read-only).
    path_blackboard_id: path
