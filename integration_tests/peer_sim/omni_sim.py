#!/usr/bin/env python3
"""omni_sim: an independent mecanum-base simulator on stock rclpy, to drive a navigation stack.

It plays the robot a user has: a driver that takes `cmd_vel` (TwistStamped, or Twist with
--cmd-vel-type twist), publishes `odom` (nav_msgs/Odometry, odom -> base_footprint, with a
covariance) and `/tf`, one 360-degree `scan` in `lidar_link` (a static transform on
`/tf_static`), a localization's `map -> odom` on `/tf` (an offset, a slow drift and optionally one
relocalization jump) and `/clock`, all stamped with its simulated time, which runs at
--rtf times real time. It checks the footprint circle against the scenario's circles and walls
every physics step and prints a JSON summary on stdout at --max-time or on SIGINT/SIGTERM.

Written from the geometry, deliberately sharing no code with the Rust simulator (world.py holds
the maths). Run with -h for every option; README.md beside this file has examples.
"""
import argparse
import json
import math
import os
import signal
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import world  # noqa: E402  (the pure maths beside this file)


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog='omni_sim.py', description=__doc__.split('\n\n')[0],
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
        epilog='ROS arguments go after --ros-args (e.g. -r __ns:=/robot1 -r cmd_vel:=/cmd). '
               'Topics (relative, so a namespace applies): cmd_vel, odom, scan; /tf, /tf_static, /clock.')
    src = p.add_argument_group('world (one of --scenario / --random-field)')
    src.add_argument('--scenario', help='scenario YAML in the project schema (scenarios/README.md)')
    src.add_argument('--random-field', type=int, metavar='SEED',
                     help='draw a random circle field with this seed (route checked on a grid)')
    src.add_argument('--field-out', metavar='FILE', help='write the drawn field as a scenario file')
    src.add_argument('--generate-only', action='store_true',
                     help='with --random-field: write --field-out and exit without ROS')
    spec = world.FieldSpec()
    src.add_argument('--n-circles', type=int, default=spec.n_circles, help='random field: number of circles')
    src.add_argument('--circle-radius', type=float, nargs=2, default=(spec.r_min, spec.r_max),
                     metavar=('MIN_M', 'MAX_M'), help='random field: radius range')
    src.add_argument('--field-bounds', type=float, nargs=4, default=(spec.xmin, spec.ymin, spec.xmax, spec.ymax),
                     metavar=('XMIN', 'YMIN', 'XMAX', 'YMAX'), help='random field: walled rectangle (m)')
    src.add_argument('--field-start', type=float, nargs=3, default=spec.start, metavar=('X', 'Y', 'YAW'))
    src.add_argument('--field-goal', type=float, nargs=3, default=spec.goal, metavar=('X', 'Y', 'YAW'))
    src.add_argument('--route-margin', type=float, default=spec.route_margin_m, metavar='M',
                     help='random field: the checked route clears the footprint by this much (our stack '
                          'sees surfaces 0.2 m closer and keeps a 0.2 m safety radius)')

    base = p.add_argument_group('base')
    base.add_argument('--cmd-vel-type', choices=('stamped', 'twist'), default='stamped',
                      help='geometry_msgs TwistStamped or plain Twist on cmd_vel')
    base.add_argument('--cmd-timeout', type=float, default=0.5, metavar='S',
                      help='watchdog: the base stops when no command came for this long (sim time)')
    base.add_argument('--wheel-accel', type=float, default=0.0, metavar='RAD_S2',
                      help='wheel acceleration limit; 0 = wheels follow the command at once')
    base.add_argument('--physics-rate', type=float, default=100.0, metavar='HZ')
    base.add_argument('--contact-stop', action='store_true',
                      help='a step that would push further into an obstacle is refused, so the base stops '
                           'at it (backing out works); default: it moves on through, and either way the '
                           'contact is counted')

    pub = p.add_argument_group('publishing')
    pub.add_argument('--rtf', type=float, default=1.0, help='real-time factor (5 = five times faster)')
    pub.add_argument('--odom-rate', type=float, default=50.0, metavar='HZ', help='odom and odom->base tf (20-100)')
    pub.add_argument('--scan-rate', type=float, default=10.0, metavar='HZ')
    pub.add_argument('--clock-rate', type=float, default=100.0, metavar='HZ', help='/clock (sim time)')
    pub.add_argument('--map-rate', type=float, default=20.0, metavar='HZ', help='map->odom on /tf')
    pub.add_argument('--scan-reliability', choices=('best_effort', 'reliable'), default='best_effort',
                     help='scan QoS: best_effort is sensor-data QoS, as most lidar drivers')
    pub.add_argument('--pose-var-xy', type=float, default=1e-4, metavar='M2')
    pub.add_argument('--pose-var-yaw', type=float, default=1e-3, metavar='RAD2')
    pub.add_argument('--twist-var', type=float, default=1e-4)

    fr = p.add_argument_group('frames and sensor')
    fr.add_argument('--map-frame', default='map')
    fr.add_argument('--odom-frame', default='odom')
    fr.add_argument('--base-frame', default='base_footprint')
    fr.add_argument('--lidar-frame', default='lidar_link')
    fr.add_argument('--base-link', action='store_true',
                    help='also publish a static identity base_footprint -> base_link')
    fr.add_argument('--lidar-mount', type=float, nargs=4, default=(0.12, -0.03, 0.18, 0.3),
                    metavar=('X', 'Y', 'Z', 'YAW'), help='base_footprint -> lidar_link (m, rad)')
    fr.add_argument('--beams', type=int, default=360, help='beams over 360 degrees')
    fr.add_argument('--range-min', type=float, default=0.05, metavar='M')
    fr.add_argument('--range-max', type=float, default=8.0, metavar='M')
    fr.add_argument('--range-noise', type=float, default=0.0, metavar='STD_M')
    fr.add_argument('--seed', type=int, default=0, help='seed of the range noise')

    loc = p.add_argument_group('localization (map -> odom)')
    loc.add_argument('--map-offset', type=float, nargs=3, default=(1.5, -0.7, 0.4), metavar=('X', 'Y', 'YAW'),
                     help='map -> odom at t = 0')
    loc.add_argument('--map-drift', type=float, nargs=3, default=(0.002, -0.001, 0.0005),
                     metavar=('X_M_S', 'Y_M_S', 'YAW_RAD_S'), help='map -> odom changes at this rate')
    loc.add_argument('--relocalize-at', type=float, metavar='S',
                     help='sim time of one relocalization: the published map->odom is off by '
                          '--relocalize-error (applied in the map frame) until then, exact after')
    loc.add_argument('--relocalize-error', type=float, nargs=3, default=(0.3, -0.2, 0.1),
                     metavar=('X', 'Y', 'YAW'))

    run = p.add_argument_group('run')
    run.add_argument('--max-time', type=float, metavar='S', help='stop after this much sim time')
    run.add_argument('--summary', metavar='FILE', help='also write the JSON summary to FILE')
    ros_args = []
    if '--ros-args' in argv:
        i = argv.index('--ros-args')
        argv, ros_args = argv[:i], argv[i:]
    a = p.parse_args(argv)

    def bad(msg):
        p.error(msg)
    if (a.scenario is None) == (a.random_field is None):
        bad('give exactly one of --scenario FILE / --random-field SEED')
    if a.generate_only and (a.random_field is None or not a.field_out):
        bad('--generate-only needs --random-field and --field-out')
    for name in ('physics_rate', 'odom_rate', 'scan_rate', 'clock_rate', 'map_rate', 'rtf'):
        v = getattr(a, name)
        if not (math.isfinite(v) and v > 0.0):
            bad(f'--{name.replace("_", "-")} must be finite and > 0 (got {v})')
    if a.physics_rate > 1000.0:
        bad(f'--physics-rate must be <= 1000 Hz (got {a.physics_rate})')
    for name in ('odom_rate', 'scan_rate', 'clock_rate', 'map_rate'):
        if getattr(a, name) > a.physics_rate:
            bad(f'--{name.replace("_", "-")} ({getattr(a, name)} Hz) must be <= --physics-rate ({a.physics_rate} Hz)')
    if not 20.0 <= a.odom_rate <= 100.0:
        bad(f'--odom-rate must be in [20, 100] Hz (got {a.odom_rate})')
    if a.beams < 3 or a.beams > 10000:
        bad(f'--beams must be in [3, 10000] (got {a.beams})')
    if not 0.0 <= a.range_min < a.range_max or not math.isfinite(a.range_max):
        bad(f'want 0 <= --range-min < --range-max < inf (got {a.range_min}, {a.range_max})')
    if not (a.cmd_timeout > 0.0 and math.isfinite(a.cmd_timeout)):
        bad(f'--cmd-timeout must be finite and > 0 (got {a.cmd_timeout})')
    if a.wheel_accel < 0.0 or a.range_noise < 0.0:
        bad('--wheel-accel and --range-noise must be >= 0')
    if a.max_time is not None and not a.max_time > 0.0:
        bad(f'--max-time must be > 0 (got {a.max_time})')
    return a, ros_args


def load_world(a):
    """(Scenario, note) from --scenario or a drawn --random-field (written to --field-out)."""
    if a.scenario:
        return world.load_scenario(a.scenario), f'scenario {a.scenario}'
    robot = world.Robot()
    xmin, ymin, xmax, ymax = a.field_bounds
    spec = world.FieldSpec(seed=a.random_field, n_circles=a.n_circles, r_min=a.circle_radius[0],
                           r_max=a.circle_radius[1], xmin=xmin, ymin=ymin, xmax=xmax, ymax=ymax,
                           start=tuple(a.field_start), goal=tuple(a.field_goal),
                           route_margin_m=a.route_margin)
    circles, walls, attempt = world.random_field(spec, robot)
    raw = world.field_scenario(spec, robot, circles, walls, attempt)
    if a.field_out:
        world.write_scenario(a.field_out, raw, (
            f'Random circle field drawn by integration_tests/peer_sim/omni_sim.py --random-field {a.random_field}\n'
            f'({a.n_circles} circles, r in [{spec.r_min}, {spec.r_max}] m, draw {attempt}); a route from start\n'
            f'to goal clearing the footprint by {spec.route_margin_m} m was checked on a '
            f'{spec.grid_res_m} m grid.'))
    return world.scenario_from_dict(raw, f'random field {a.random_field}'), \
        f'random field seed {a.random_field} (draw {attempt}, {len(circles)} circles)'


class Sim:
    """The simulation state and its ROS adapter (publishers, one subscription)."""

    def __init__(self, a, scen, node):
        import numpy as np
        from builtin_interfaces.msg import Time
        from geometry_msgs.msg import TransformStamped, Twist, TwistStamped
        from nav_msgs.msg import Odometry
        from rclpy.qos import (DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy)
        from rosgraph_msgs.msg import Clock
        from sensor_msgs.msg import LaserScan
        try:
            from tf2_msgs.msg import TFMessage
        except ImportError as e:
            raise SystemExit('omni_sim: tf2_msgs is not importable; build it once with '
                             'integration_tests/peer_sim/build_tf2_msgs.sh (see README.md)') from e
        self.np, self.Time, self.TransformStamped = np, Time, TransformStamped
        self.Odometry, self.LaserScan, self.Clock, self.TFMessage = Odometry, LaserScan, Clock, TFMessage
        self.a, self.scen, self.node, self.robot = a, scen, node, scen.robot
        self.log = node.get_logger()
        self.dt_ns = int(round(1e9 / a.physics_rate))
        self.t_ns = 0
        self.pose = tuple(scen.start)          # true pose in map
        self.wheels = np.zeros(4)              # wheel speeds now (rad/s)
        self.twist = (0.0, 0.0, 0.0)           # body twist of the last step
        self.cmd_in = None                     # (twist, sim time) of the last accepted command
        self.cmd_active = False                # the last command is still being followed
        self.stats = {'commands': 0, 'commands_rejected': 0, 'commands_clipped': 0,
                      'watchdog_stops': 0, 'contacts': 0, 'contact_steps': 0,
                      'first_contact_s': None, 'min_clearance_m': math.inf,
                      'distance_m': 0.0, 'scans': 0, 'odoms': 0}
        self.in_contact = False
        self.warned = set()
        self.rng = np.random.default_rng(a.seed)
        inc = 2.0 * math.pi / a.beams
        self.beam_angles = -math.pi + inc * np.arange(a.beams)
        self.inc = inc
        self.mount = (a.lidar_mount[0], a.lidar_mount[1], a.lidar_mount[3])
        self.next_ns = {k: 0 for k in ('odom', 'scan', 'clock', 'map')}
        self.period_ns = {'odom': 1e9 / a.odom_rate, 'scan': 1e9 / a.scan_rate,
                          'clock': 1e9 / a.clock_rate, 'map': 1e9 / a.map_rate}

        reliable = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10,
                              reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
        self.pub_odom = node.create_publisher(Odometry, 'odom', reliable)
        self.pub_tf = node.create_publisher(TFMessage, '/tf', QoSProfile(
            history=HistoryPolicy.KEEP_LAST, depth=100, reliability=ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.VOLATILE))
        self.pub_static = node.create_publisher(TFMessage, '/tf_static', QoSProfile(
            history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.TRANSIENT_LOCAL))
        self.pub_clock = node.create_publisher(Clock, '/clock', reliable)
        scan_rel = (ReliabilityPolicy.BEST_EFFORT if a.scan_reliability == 'best_effort'
                    else ReliabilityPolicy.RELIABLE)
        self.pub_scan = node.create_publisher(LaserScan, 'scan', QoSProfile(
            history=HistoryPolicy.KEEP_LAST, depth=5, reliability=scan_rel,
            durability=DurabilityPolicy.VOLATILE))
        if a.cmd_vel_type == 'stamped':
            node.create_subscription(TwistStamped, 'cmd_vel', self.on_cmd_stamped, reliable)
        else:
            node.create_subscription(Twist, 'cmd_vel', self.on_cmd_twist, reliable)
        self.publish_static()

    # -- time and messages -------------------------------------------------------------------

    def stamp(self, t_ns=None):
        t = self.t_ns if t_ns is None else t_ns
        return self.Time(sec=int(t // 1_000_000_000), nanosec=int(t % 1_000_000_000))

    def tf(self, parent, child, pose, z=0.0):
        m = self.TransformStamped()
        m.header.stamp = self.stamp()
        m.header.frame_id = parent
        m.child_frame_id = child
        m.transform.translation.x, m.transform.translation.y, m.transform.translation.z = \
            float(pose[0]), float(pose[1]), float(z)
        m.transform.rotation.z, m.transform.rotation.w = math.sin(pose[2] / 2.0), math.cos(pose[2] / 2.0)
        return m

    def warn_once(self, key, text):
        if key not in self.warned:
            self.warned.add(key)
            self.log.warning(text)

    # -- localization ------------------------------------------------------------------------

    def map_to_odom_true(self, t_s):
        """map -> odom as the odometry has drifted by time t_s (offset + drift * t)."""
        o, d = self.a.map_offset, self.a.map_drift
        return (o[0] + d[0] * t_s, o[1] + d[1] * t_s, world.wrap_angle(o[2] + d[2] * t_s))

    def map_to_odom_published(self, t_s):
        m = self.map_to_odom_true(t_s)
        if self.a.relocalize_at is not None and t_s < self.a.relocalize_at:
            return world.compose(tuple(self.a.relocalize_error), m)
        return m

    def odom_pose(self):
        """Pose of the base in odom: continuous, since map -> odom (true) is."""
        return world.compose(world.inverse(self.map_to_odom_true(self.t_ns * 1e-9)), self.pose)

    # -- commands ----------------------------------------------------------------------------

    def on_cmd_stamped(self, msg):
        if msg.header.frame_id not in ('', self.a.base_frame, 'base_link'):
            self.warn_once(('frame', msg.header.frame_id),
                           f'cmd_vel in frame `{msg.header.frame_id}`: taken as {self.a.base_frame}')
        self.take_cmd(msg.twist)

    def on_cmd_twist(self, msg):
        self.take_cmd(msg)

    def take_cmd(self, tw):
        v = (tw.linear.x, tw.linear.y, tw.angular.z)
        if not all(math.isfinite(x) for x in v + (tw.linear.z, tw.angular.x, tw.angular.y)):
            self.stats['commands_rejected'] += 1
            self.warn_once('nan', f'cmd_vel with a non-finite value rejected: {v}')
            return
        vx, vy, wz, s = world.clip_twist(self.robot, *v)
        if s < 1.0:
            self.stats['commands_clipped'] += 1
        self.cmd_in = ((vx, vy, wz), self.t_ns)   # one assignment: read whole by the physics thread
        self.stats['commands'] += 1

    # -- physics -----------------------------------------------------------------------------

    def step(self):
        np, a = self.np, self.a
        dt = self.dt_ns * 1e-9
        cmd, cmd_t_ns = self.cmd_in or ((0.0, 0.0, 0.0), None)
        if cmd_t_ns is not None and (self.t_ns - cmd_t_ns) * 1e-9 > a.cmd_timeout:
            if self.cmd_active and cmd != (0.0, 0.0, 0.0):
                self.stats['watchdog_stops'] += 1
            self.cmd_active = False
            cmd = (0.0, 0.0, 0.0)
        else:
            self.cmd_active = cmd_t_ns is not None
        if a.wheel_accel > 0.0:   # wheels reach the commanded speeds at a bounded rate
            target = world.wheel_speeds(self.robot, *cmd)
            step = a.wheel_accel * dt
            self.wheels = self.wheels + np.clip(target - self.wheels, -step, step)
            vx, vy, wz = world.body_twist(self.robot, self.wheels)
        else:                     # the (already clipped) command is followed at once
            vx, vy, wz = cmd
        new = world.integrate_twist(self.pose, vx, vy, wz, dt)
        # The gap of the pose the motion would reach: counted even when the step is refused.
        gap = world.clearance(new[0], new[1], self.robot.radius, self.scen.circles, self.scen.walls)
        if gap < 0.0 and a.contact_stop:
            old_gap = world.clearance(self.pose[0], self.pose[1], self.robot.radius,
                                      self.scen.circles, self.scen.walls)
            if gap < old_gap:   # pushing further in is refused (the base stops); backing out is not
                new = self.pose
                self.wheels[:] = 0.0
                vx = vy = wz = 0.0
        self.stats['distance_m'] += math.hypot(new[0] - self.pose[0], new[1] - self.pose[1])
        self.pose = new
        self.twist = (vx, vy, wz)
        self.t_ns += self.dt_ns
        st = self.stats
        st['min_clearance_m'] = min(st['min_clearance_m'], gap)
        if gap < 0.0:
            st['contact_steps'] += 1
            if not self.in_contact:
                st['contacts'] += 1
                if st['first_contact_s'] is None:
                    st['first_contact_s'] = self.t_ns * 1e-9
                self.log.warning(f'contact at t={self.t_ns * 1e-9:.2f} s, pose '
                                 f'({new[0]:.3f}, {new[1]:.3f}, {new[2]:.3f}), clearance {gap:.3f} m')
        self.in_contact = gap < 0.0
        self.publish_due()

    # -- publishing --------------------------------------------------------------------------

    def due(self, key):
        if self.t_ns + 1 >= self.next_ns[key]:
            self.next_ns[key] += self.period_ns[key]
            if self.next_ns[key] <= self.t_ns:        # never queue a burst
                self.next_ns[key] = self.t_ns + self.period_ns[key]
            return True
        return False

    def publish_due(self):
        if self.due('clock'):
            self.pub_clock.publish(self.Clock(clock=self.stamp()))
        tfs = []
        if self.due('odom'):
            tfs.append(self.publish_odom())
        if self.due('map'):
            tfs.append(self.tf(self.a.map_frame, self.a.odom_frame,
                               self.map_to_odom_published(self.t_ns * 1e-9)))
        if tfs:
            self.pub_tf.publish(self.TFMessage(transforms=tfs))
        if self.due('scan'):
            self.publish_scan()

    def publish_static(self):
        a = self.a
        m = a.lidar_mount
        tfs = [self.tf(a.base_frame, a.lidar_frame, (m[0], m[1], m[3]), z=m[2])]
        if a.base_link:
            tfs.append(self.tf(a.base_frame, 'base_link', (0.0, 0.0, 0.0)))
        self.pub_static.publish(self.TFMessage(transforms=tfs))

    def publish_odom(self):
        a = self.a
        pose = self.odom_pose()
        m = self.Odometry()
        m.header.stamp = self.stamp()
        m.header.frame_id = a.odom_frame
        m.child_frame_id = a.base_frame
        m.pose.pose.position.x, m.pose.pose.position.y = pose[0], pose[1]
        m.pose.pose.orientation.z, m.pose.pose.orientation.w = math.sin(pose[2] / 2), math.cos(pose[2] / 2)
        vx, vy, wz = self.twist
        m.twist.twist.linear.x, m.twist.twist.linear.y, m.twist.twist.angular.z = vx, vy, wz
        big = 1e6   # z, roll, pitch: not estimated by a planar base
        m.pose.covariance = [0.0] * 36
        m.twist.covariance = [0.0] * 36
        for i, v in enumerate((a.pose_var_xy, a.pose_var_xy, big, big, big, a.pose_var_yaw)):
            m.pose.covariance[7 * i] = v
        for i, v in enumerate((a.twist_var, a.twist_var, big, big, big, a.twist_var)):
            m.twist.covariance[7 * i] = v
        self.pub_odom.publish(m)
        self.stats['odoms'] += 1
        return self.tf(a.odom_frame, a.base_frame, pose)

    def publish_scan(self):
        np, a = self.np, self.a
        sensor = world.compose(self.pose, self.mount)
        ranges = world.cast_rays(sensor[:2], self.beam_angles + sensor[2], self.scen.circles, self.scen.walls)
        if a.range_noise > 0.0:
            ranges = ranges + self.rng.normal(0.0, a.range_noise, ranges.shape)
        # REP-117: +inf = nothing within range_max, -inf = closer than range_min.
        ranges = np.where(ranges > a.range_max, np.inf, ranges)
        ranges = np.where(ranges < a.range_min, -np.inf, ranges)
        m = self.LaserScan()
        m.header.stamp = self.stamp()
        m.header.frame_id = a.lidar_frame
        m.angle_min = float(self.beam_angles[0])
        m.angle_max = float(self.beam_angles[-1])
        m.angle_increment = self.inc
        m.time_increment = 0.0
        m.scan_time = 1.0 / a.scan_rate
        m.range_min, m.range_max = a.range_min, a.range_max
        m.ranges = ranges.astype(np.float32).tolist()
        self.pub_scan.publish(m)
        self.stats['scans'] += 1

    # -- report ------------------------------------------------------------------------------

    def summary(self, wall_s, cpu_s, reason):
        st = dict(self.stats)
        t_s = self.t_ns * 1e-9
        est = world.compose(self.map_to_odom_published(t_s), self.odom_pose())
        g = self.scen.goal
        st.update({
            'scenario': self.scen.name, 'stopped_by': reason,
            'sim_time_s': round(t_s, 4), 'wall_time_s': round(wall_s, 3),
            'cpu_time_s': round(cpu_s, 3), 'cpu_per_wall': round(cpu_s / wall_s, 3) if wall_s > 0 else None,
            'real_time_factor': round(t_s / wall_s, 3) if wall_s > 0 else None,
            'final_pose_map': [round(v, 4) for v in self.pose],
            'final_pose_map_published': [round(v, 4) for v in est],
            'final_pose_odom': [round(v, 4) for v in self.odom_pose()],
            'goal': list(g),
            'goal_distance_m': round(math.hypot(self.pose[0] - g[0], self.pose[1] - g[1]), 4),
            'goal_yaw_error_rad': round(abs(world.wrap_angle(self.pose[2] - g[2])), 4),
            'distance_m': round(st['distance_m'], 4),
            'min_clearance_m': None if math.isinf(st['min_clearance_m']) else st['min_clearance_m'],
        })
        return st


def spin_until_shutdown(ex):
    """Serves callbacks until the executor or the context is shut down."""
    from rclpy.executors import ExternalShutdownException
    try:
        ex.spin()
    except ExternalShutdownException:
        pass


def main(argv=None):
    a, ros_args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        scen, note = load_world(a)
    except (world.ScenarioError, ValueError) as e:
        print(f'omni_sim: {e}', file=sys.stderr)
        return 2
    if a.generate_only:
        print(f'omni_sim: wrote {a.field_out} ({note})', file=sys.stderr)
        return 0
    start_gap = world.clearance(scen.start[0], scen.start[1], scen.robot.radius, scen.circles, scen.walls)
    if start_gap < 0.0:
        print(f'omni_sim: the start pose {scen.start} overlaps an obstacle (clearance {start_gap:.3f} m)',
              file=sys.stderr)
        return 2

    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions
    rclpy.init(args=['omni_sim'] + ros_args, signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node('omni_sim')
    stop = {'reason': None}

    def on_signal(signum, _frame):
        stop['reason'] = signal.Signals(signum).name
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)

    sim = Sim(a, scen, node)
    vx, vy, wz = world.limits(scen.robot)
    node.get_logger().info(
        f'{note}; start {scen.start}; {len(scen.circles)} circles, {len(scen.walls)} walls; '
        f'limits vx,vy {vx:.3f} m/s, wz {wz:.3f} rad/s (wheels {scen.robot.u_min}..{scen.robot.u_max} rad/s); '
        f'physics {a.physics_rate} Hz at x{a.rtf}; cmd_vel {a.cmd_vel_type}')
    # Subscriptions are served by a spinning thread (it blocks in the wait set, so it costs
    # nothing while no message comes); the physics steps run here, paced by the wall clock.
    ex = SingleThreadedExecutor()
    ex.add_node(node)
    spinner = threading.Thread(target=spin_until_shutdown, args=(ex,), name='omni_sim_spin', daemon=True)
    spinner.start()
    wall0, cpu0 = time.monotonic(), time.process_time()
    max_ns = None if a.max_time is None else int(round(a.max_time * 1e9))
    sim.publish_due()   # t = 0: first clock, odom, tf and scan
    try:
        while stop['reason'] is None:
            if max_ns is not None and sim.t_ns >= max_ns:
                stop['reason'] = 'max_time'
                break
            left = wall0 + (sim.t_ns + sim.dt_ns) * 1e-9 / a.rtf - time.monotonic()
            if left > 0.0:
                time.sleep(left)
            sim.step()
    finally:
        report = sim.summary(time.monotonic() - wall0, time.process_time() - cpu0, stop['reason'] or 'error')
        text = json.dumps(report, sort_keys=True)
        print(text, flush=True)
        if a.summary:
            with open(a.summary, 'w', encoding='utf-8') as f:
                f.write(text + '\n')
        ex.shutdown(timeout_sec=2.0)
        spinner.join(timeout=2.0)
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
