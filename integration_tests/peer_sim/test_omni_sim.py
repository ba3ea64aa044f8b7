"""omni_sim.py over real DDS (stock rclpy on Fast DDS): what it publishes, how its base moves.

Run with the peer venv (tf2_msgs built by build_tf2_msgs.sh):
    python -m unittest discover -s integration_tests/peer_sim -v
Each test starts the simulator as a separate process in a private domain (PEER_SIM_DOMAIN, else
one drawn from 140-159) and talks to it from this process. Without rclpy or tf2_msgs the tests
are skipped, unless OMNINAV_REQUIRE_PEER is set, then they fail.
"""
import json
import math
import os
import random
import signal
import subprocess
import sys
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
SIM = os.path.join(HERE, 'omni_sim.py')
SIM1 = os.path.join(REPO, 'scenarios', 'paper_sim1.yaml')
CORRIDOR = os.path.join(REPO, 'scenarios', 'paper_corridor.yaml')

os.environ.setdefault('ROS_DOMAIN_ID', os.environ.get('PEER_SIM_DOMAIN', str(random.randint(140, 159))))
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')

try:
    import rclpy
    from geometry_msgs.msg import Twist, TwistStamped
    from nav_msgs.msg import Odometry
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import LaserScan
    from tf2_msgs.msg import TFMessage
    PEER = None
except ImportError as e:   # no peer venv, or tf2_msgs not built into it
    PEER = f'ROS 2 peer not importable: {e}'
    if os.environ.get('OMNINAV_REQUIRE_PEER'):
        raise

sys.path.insert(0, HERE)
import world  # noqa: E402


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def pose_of_tf(t):
    return (t.transform.translation.x, t.transform.translation.y, yaw_of(t.transform.rotation))


def stamp_s(h):
    """Seconds of a header's stamp, or of a builtin_interfaces/Time."""
    t = getattr(h, 'stamp', h)
    return t.sec + t.nanosec * 1e-9


class SimProcess:
    """omni_sim.py as a child process; stop() sends SIGINT and returns its JSON summary."""

    def __init__(self, *args):
        self.proc = subprocess.Popen([sys.executable, SIM, *args], stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True)

    def stop(self, sig=signal.SIGINT):
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
        out, err = self.proc.communicate(timeout=20)
        self.stderr = err
        lines = [ln for ln in out.splitlines() if ln.startswith('{')]
        if self.proc.returncode != 0 or not lines:
            raise AssertionError(f'omni_sim exited {self.proc.returncode}; stdout {out!r}; stderr {err}')
        return json.loads(lines[-1])

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.communicate()


@unittest.skipIf(PEER, PEER)
class OmniSimOverDds(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rclpy.init()
        cls.node = rclpy.create_node('omni_sim_test')

    @classmethod
    def tearDownClass(cls):
        cls.node.destroy_node()
        rclpy.try_shutdown()

    def setUp(self):
        self.got = {'odom': [], 'scan': [], 'tf': [], 'static': [], 'clock': []}
        n = self.node
        best_effort = QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT)
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.subs = [
            n.create_subscription(Odometry, 'odom', self.got['odom'].append, 50),
            n.create_subscription(LaserScan, 'scan', self.got['scan'].append, best_effort),
            n.create_subscription(TFMessage, '/tf', self.got['tf'].append, 100),
            n.create_subscription(TFMessage, '/tf_static', self.got['static'].append, latched),
            n.create_subscription(Clock, '/clock', self.got['clock'].append, best_effort),
        ]
        self.pubs = []
        self.sim = None

    def tearDown(self):
        if self.sim:
            self.sim.kill()
        for e in self.subs:
            self.node.destroy_subscription(e)
        for e in self.pubs:
            self.node.destroy_publisher(e)

    def start(self, *args):
        self.sim = SimProcess('--rtf', '5', *args)
        self.spin_until(lambda: self.got['odom'] and self.got['scan'] and self.got['static'], 20,
                        'odom, scan and /tf_static from omni_sim')

    def spin_until(self, cond, timeout, what):
        end = time.monotonic() + timeout
        while not cond():
            if time.monotonic() > end:
                raise AssertionError(f'no {what} within {timeout} s (domain {os.environ["ROS_DOMAIN_ID"]})')
            rclpy.spin_once(self.node, timeout_sec=0.05)

    def spin_for(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            rclpy.spin_once(self.node, timeout_sec=0.02)

    def drive(self, vx, vy, wz, seconds, stamped=True, rate=50.0, stop=True):
        """Publishes a command at `rate` Hz (wall) for `seconds`, then a zero one if `stop`."""
        pub = self.node.create_publisher(TwistStamped if stamped else Twist, 'cmd_vel', 10)
        self.pubs.append(pub)
        self.spin_until(lambda: pub.get_subscription_count() > 0, 10, 'cmd_vel subscriber')

        def msg(x, y, w):
            t = Twist()
            t.linear.x, t.linear.y, t.angular.z = float(x), float(y), float(w)
            if not stamped:
                return t
            m = TwistStamped()
            m.header.frame_id = 'base_footprint'
            m.twist = t
            return m
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            pub.publish(msg(vx, vy, wz))
            self.spin_for(1.0 / rate)
        if stop:
            pub.publish(msg(0, 0, 0))
            self.spin_for(0.3)

    def tf_latest(self, parent, child):
        for m in reversed(self.got['tf']):
            for t in m.transforms:
                if t.header.frame_id == parent and t.child_frame_id == child:
                    return t
        raise AssertionError(f'no {parent} -> {child} on /tf')

    # -- tests -------------------------------------------------------------------------------

    def test_publishes_driver_topics_frames_and_a_consistent_tree(self):
        self.start('--scenario', SIM1)
        self.spin_until(lambda: len(self.got['clock']) > 20 and len(self.got['scan']) > 3, 10, 'clock and scans')
        odom = self.got['odom'][-1]
        self.assertEqual((odom.header.frame_id, odom.child_frame_id), ('odom', 'base_footprint'))
        self.assertEqual(odom.pose.covariance[0], 1e-4)
        self.assertEqual(odom.pose.covariance[35], 1e-3)
        scan = self.got['scan'][-1]
        self.assertEqual(scan.header.frame_id, 'lidar_link')
        self.assertEqual(len(scan.ranges), 360)
        self.assertAlmostEqual(scan.angle_min, -math.pi, places=5)
        self.assertAlmostEqual(scan.angle_increment, 2 * math.pi / 360, places=6)
        self.assertTrue(any(math.isinf(r) and r > 0 for r in scan.ranges), 'REP-117: no return is +inf')
        finite = [r for r in scan.ranges if math.isfinite(r)]
        self.assertTrue(finite and all(scan.range_min <= r <= scan.range_max for r in finite))
        st = self.got['static'][-1].transforms
        self.assertEqual([(t.header.frame_id, t.child_frame_id) for t in st], [('base_footprint', 'lidar_link')])
        mount = pose_of_tf(st[0])
        for got, want in zip(mount + (st[0].transform.translation.z,), (0.12, -0.03, 0.3, 0.18)):
            self.assertAlmostEqual(got, want, places=6)
        # The sim1 circle (1, 0, r = 1) seen from the start (0.23, -1.37): the nearest return is
        # about the lidar's distance to its centre minus the radius (beams are 1 degree apart).
        lidar = world.compose((0.23, -1.37, 0.0), mount)
        self.assertAlmostEqual(min(finite), math.hypot(lidar[0] - 1.0, lidar[1]) - 1.0, places=2)
        # map -> odom -> base_footprint is the scenario's start pose (the robot has not moved).
        m2o = self.tf_latest('map', 'odom')
        o2b = self.tf_latest('odom', 'base_footprint')
        self.assertGreater(abs(pose_of_tf(m2o)[0]), 1.0, 'map -> odom has the 1.5 m offset')
        p = world.compose(pose_of_tf(m2o), pose_of_tf(o2b))
        self.assertAlmostEqual(p[0], 0.23, delta=0.01)   # drift between the two stamps is < 1 cm
        self.assertAlmostEqual(p[1], -1.37, delta=0.01)
        self.assertAlmostEqual(p[2], 0.0, delta=0.01)
        # Sim time runs at about 5 x wall time, and every stamp is sim time.
        def clock():
            return stamp_s(self.got['clock'][-1].clock)
        c0, w0 = clock(), time.monotonic()
        self.spin_for(1.0)
        rate = (clock() - c0) / (time.monotonic() - w0)
        self.assertGreater(rate, 2.5)
        self.assertLess(rate, 6.0)
        # Stamps are sim time (which began at 0), not wall time; this process drains its queues
        # more slowly than the x5 simulator fills them, hence the loose bound.
        for m in (self.got['odom'][-1], self.got['scan'][-1], self.got['tf'][-1].transforms[0]):
            self.assertLess(abs(stamp_s(m.header) - clock()), 3.0)
        s = self.sim.stop()
        self.assertEqual(s['stopped_by'], 'SIGINT')
        self.assertEqual(s['contacts'], 0)
        self.assertEqual(s['distance_m'], 0.0)

    def test_twist_stamped_moves_it_clipped_to_the_wheel_limit(self):
        self.start('--scenario', SIM1)
        o0 = self.got['odom'][-1].pose.pose.position
        self.drive(2.0, 0.0, 0.0, 0.6, stop=False)   # 2 m/s asked: clipped to r * u_max = 0.4 m/s
        self.assertAlmostEqual(self.got['odom'][-1].twist.twist.linear.x, 0.4, places=6)
        # The watchdog (0.5 s sim = 0.1 s wall at x5) stops the base without a zero command.
        self.spin_for(0.6)
        self.assertEqual(self.got['odom'][-1].twist.twist.linear.x, 0.0)
        o1 = self.got['odom'][-1].pose.pose.position
        s = self.sim.stop()
        self.assertGreater(math.hypot(o1.x - o0.x, o1.y - o0.y), 0.5)
        self.assertGreater(s['commands_clipped'], 0)
        self.assertEqual(s['watchdog_stops'], 1)
        self.assertEqual(s['contacts'], 0)
        # Straight ahead along +x in map (start yaw 0).
        self.assertAlmostEqual(s['final_pose_map'][1], -1.37, places=6)
        self.assertAlmostEqual(s['final_pose_map'][2], 0.0, places=6)

    def test_plain_twist_flag_and_nan_rejected(self):
        self.start('--scenario', SIM1, '--cmd-vel-type', 'twist')
        self.drive(float('nan'), 0.0, 0.0, 0.2, stamped=False, stop=False)
        self.drive(0.0, 0.0, 0.5, 0.4, stamped=False)
        s = self.sim.stop()
        self.assertGreater(s['commands_rejected'], 0)
        self.assertGreater(s['final_pose_map'][2], 0.5, 'turned left in place')
        self.assertAlmostEqual(s['final_pose_map'][0], 0.23, places=6)

    def test_wall_contact_is_counted_and_with_contact_stop_the_base_stops_there(self):
        # Corridor start (0, 0.5) facing +y; reversing meets the wall y = -0.5 after 0.8 m.
        self.start('--scenario', CORRIDOR, '--contact-stop')
        self.drive(-0.4, 0.0, 0.0, 1.5)
        s = self.sim.stop()
        self.assertEqual(s['contacts'], 1)
        self.assertGreater(s['contact_steps'], 10)
        self.assertLess(s['min_clearance_m'], 0.0)
        self.assertGreater(s['min_clearance_m'], -0.01)
        self.assertAlmostEqual(s['final_pose_map'][1], -0.3, delta=0.01)

    def test_by_default_the_base_goes_through_and_the_depth_is_reported(self):
        self.start('--scenario', CORRIDOR)
        self.drive(-0.4, 0.0, 0.0, 1.5)   # >= 1.5 m back even at half the rtf: through the wall
        s = self.sim.stop()
        self.assertEqual(s['contacts'], 1)
        self.assertAlmostEqual(s['min_clearance_m'], -0.2, places=2)   # the centre crossed the wall
        self.assertLess(s['final_pose_map'][1], -0.7)

    def test_relocalization_jump_and_drift(self):
        # Real time here, so that discovery (up to a few seconds) ends before the jump at 6 s.
        self.sim = SimProcess('--rtf', '1', '--scenario', SIM1, '--relocalize-at', '6.0',
                              '--relocalize-error', '0.3', '-0.2', '0.1', '--map-drift', '0.01', '0.0', '0.0')

        def samples():
            return [(stamp_s(t.header), pose_of_tf(t)) for m in self.got['tf'] for t in m.transforms
                    if (t.header.frame_id, t.child_frame_id) == ('map', 'odom')]
        self.spin_until(lambda: samples() and samples()[-1][0] > 6.5, 20, 'map->odom after 6.5 s')
        (t0, before), = [s for s in samples() if s[0] < 6.0][-1:]
        (t1, after), = [s for s in samples() if s[0] >= 6.0][:1]
        self.assertLess(t1 - t0, 0.1, 'published at 20 Hz')
        # Before: the error (0.3, -0.2, 0.1) composed on the map side of the true map -> odom,
        # which drifts by 0.01 m/s in x.
        true_before = (after[0] - 0.01 * (t1 - t0), after[1], after[2])
        for g, w in zip(before, world.compose((0.3, -0.2, 0.1), true_before)):
            self.assertAlmostEqual(g, w, places=4)
        self.assertAlmostEqual(after[0], 1.5 + 0.01 * t1, places=4)   # offset + drift * t
        self.assertAlmostEqual(after[2], 0.4, places=6)
        s = self.sim.stop()
        self.assertAlmostEqual(s['final_pose_map_published'][0], 0.23, places=3)   # exact after the jump


if __name__ == '__main__':
    unittest.main()
