# omninav_bringup/launch/omninav.launch.py: starts the omninav stack the ROS 2 way,
#   ros2 launch omninav_bringup omninav.launch.py [namespace:=/robot1] [use_sim_time:=true]
#       [params_file:=my.yaml] [use_simulator:=false] [scenario:=file.yaml] [use_rviz:=true]
#       [log_level:=info]
# Nodes: mecanum_sim (only with use_simulator:=true), base_controller, obstacle_layer,
# nmpc_controller, bt_navigator, each with the parameter file (Nav2 layout, default
# share/omninav_bringup/params/omninav.yaml) and use_sim_time. `omninav launch` is the
# colcon-free equivalent (one process, no ROS install needed).
"""Launch description of the omninav stack (sim, base, obstacle layer, NMPC, BT navigator)."""

import os
import re
import tempfile

from ament_index_python.packages import get_package_share_directory
from ament_index_python.packages import PackageNotFoundError
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.actions import OpaqueFunction
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

BRINGUP = 'omninav_bringup'
TREES = ('navigate_w_global_route.xml', 'navigate_through_poses_paper.xml')


def trees_dir():
    """Return the folder of the shipped trees: share/behavior_trees/trees (as Nav2 resolves
    default_nav_to_pose_bt_xml through its package's share directory), else the copy in
    share/omninav_bringup/trees."""
    candidates = []
    for pkg in ('behavior_trees', BRINGUP):
        try:
            candidates.append(os.path.join(get_package_share_directory(pkg), 'trees'))
        except PackageNotFoundError:
            pass
    for c in candidates:
        if all(os.path.isfile(os.path.join(c, t)) for t in TREES):
            return c
    raise RuntimeError('no shipped behavior trees found in ' + ', '.join(candidates or ['the ament index']))


def is_true(text):
    """Read a launch argument as a bool the way launch's conditions do."""
    value = text.strip().lower()
    if value not in ('true', 'false', '1', '0'):
        raise RuntimeError("expected true or false, got '%s'" % text)
    return value in ('true', '1')


def scenario_circles(path):
    """The scenario's obstacle circles, flat [x, y, r, ...] (m)."""
    import yaml
    with open(path) as f:
        doc = yaml.safe_load(f) or {}
    flat = []
    for c in doc.get('obstacles') or []:
        if len(c) != 3:
            raise RuntimeError('scenario %s: obstacle %r is not [x, y, r]' % (path, c))
        flat += [float(v) for v in c]
    return flat


def nodes(context):
    """The node actions, once the arguments are known."""
    namespace = LaunchConfiguration('namespace').perform(context)
    params_file = LaunchConfiguration('params_file').perform(context)
    use_sim_time = is_true(LaunchConfiguration('use_sim_time').perform(context))
    use_simulator = is_true(LaunchConfiguration('use_simulator').perform(context))
    scenario = LaunchConfiguration('scenario').perform(context)
    log_level = LaunchConfiguration('log_level').perform(context)
    if not os.path.isfile(params_file):
        raise RuntimeError('params_file %s: no such file' % params_file)
    if use_simulator and scenario and not os.path.isfile(scenario):
        raise RuntimeError('scenario %s: no such file' % scenario)
    common = {'use_sim_time': use_sim_time}
    trees = trees_dir()
    # As `omninav launch`: the simulated world's circles are known to the obstacle layer (merged
    # with what the scans see); a known_obstacles in params_file still wins (it comes later).
    known = scenario_circles(scenario) if use_simulator and scenario else []

    def node(package, executable, extra=None, remappings=None, before=None):
        return Node(
            package=package,
            executable=executable,
            name=executable,
            namespace=namespace,
            output='screen',
            parameters=([before] if before else []) + [params_file, dict(common, **(extra or {}))],
            remappings=remappings or [],
            arguments=['--ros-args', '--log-level', log_level],
        )

    actions = []
    if use_simulator:
        # The simulator is the clock when use_sim_time is true.
        actions.append(node('mecanum_base', 'mecanum_sim', {'scenario': scenario, 'publish_clock': use_sim_time}))
    actions += [
        node('mecanum_base', 'base_controller'),
        node('obstacle_layer', 'obstacle_layer', before={'known_obstacles': known} if known else None),
        node('nmpc_controller', 'nmpc_controller'),
        node(
            'behavior_trees',
            'bt_navigator',
            {
                'default_nav_to_pose_bt_xml': os.path.join(trees, TREES[0]),
                'default_nav_through_poses_bt_xml': os.path.join(trees, TREES[1]),
            },
        ),
    ]
    if is_true(LaunchConfiguration('use_rviz').perform(context)):
        actions.append(Node(
            package='rviz2',
            executable='rviz2',
            name='rviz2',
            namespace=namespace,
            arguments=['-d', rviz_config(namespace)],
            parameters=[common],
            # RViz's goal tool publishes /goal_pose; the navigator listens in its namespace.
            remappings=[('/goal_pose', 'goal_pose')],
            output='screen',
        ))
    return actions


def rviz_config(namespace):
    """Return the RViz config, its topics moved under `namespace` (as Nav2's rviz launch does);
    /tf, /tf_static and /clock stay global (the simulator publishes them there)."""
    path = os.path.join(get_package_share_directory(BRINGUP), 'rviz', 'omninav.rviz')
    ns = namespace.strip('/')
    if not ns:
        return path
    with open(path) as f:
        text = f.read()
    text = re.sub(r'(Value: )/(?!tf\b|tf_static\b|clock\b)([A-Za-z_][\w/]*)', r'\1/%s/\2' % ns, text)
    out = tempfile.NamedTemporaryFile('w', prefix='omninav_', suffix='.rviz', delete=False)
    with out:
        out.write(text)
    return out.name


def generate_launch_description():
    """Arguments, the nodes and (optionally) RViz."""
    share = get_package_share_directory(BRINGUP)
    return LaunchDescription([
        DeclareLaunchArgument('namespace', default_value='', description='namespace of every node (e.g. /robot1)'),
        DeclareLaunchArgument('use_sim_time', default_value='false',
                              description='follow /clock; with use_simulator the simulator publishes it'),
        DeclareLaunchArgument('params_file', default_value=os.path.join(share, 'params', 'omninav.yaml'),
                              description='parameter file (Nav2 layout) for all nodes'),
        DeclareLaunchArgument('use_simulator', default_value='true',
                              description='start mecanum_sim (kinematic simulator with two lasers)'),
        DeclareLaunchArgument('scenario', default_value=os.path.join(share, 'scenarios', 'paper_sim1.yaml'),
                              description='scenario file of the simulator (start, obstacles, walls)'),
        DeclareLaunchArgument('use_rviz', default_value='false', description='start RViz with omninav.rviz'),
        DeclareLaunchArgument('log_level', default_value='info', description='debug, info, warn or error'),
        OpaqueFunction(function=nodes),
    ])
