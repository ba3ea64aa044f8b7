"""The rclpy side of integration_tests/tests/ros_peer_interop.rs: a stock ROS 2 user (rclpy on
Fast DDS) doing what `ros2 param dump` / `describe`, a driver and a monitor do. One JSON object or
one event per stdout line, for the Rust test to parse.

  dump NODE            list, get of all names, describe of all names (one request) and of each name
                       (one request per name), then one get again; prints one JSON object
  calls NODE N         N back-to-back get_parameters (one in flight at a time); JSON with the
                       latencies
  early NODE           a get_parameters request sent the moment rclpy's client sees the service
                       (its side of discovery done, ours maybe not: our reply writer may not
                       have matched its reply reader yet), no retry; JSON with the latency
  through X,Y,YAW ...  NavigateThroughPoses to those poses; JSON with status and error code
  driver               publishes /odom at 20 Hz, subscribes /cmd_vel; prints `match odom|cmd_vel
                       total=N current=M` on every match event (total only grows: ghosts of exited
                       nodes cannot fake a match)
  probe NODE TOPIC     subscribes TOPIC (nav_msgs/Odometry) and calls NODE's get_parameters every
                       0.3 s; prints `msg N`, `sent K`, `ok K`, `timeout K`
  scan TOPIC BYTES     waits for one sensor_msgs/LaserScan on TOPIC; JSON with its size and whether
                       ranges[i] == i
Run with the peer venv's python and ROS_DOMAIN_ID set (ros_node::testing::Peer::python_command).
"""

import json
import math
import sys
import time

import rclpy
from rclpy.action import ActionClient
from rclpy.executors import ExternalShutdownException
from rclpy.event_handler import PublisherEventCallbacks, SubscriptionEventCallbacks
from rclpy.qos import QoSProfile, ReliabilityPolicy

from rcl_interfaces.srv import DescribeParameters, GetParameters, ListParameters


def out(obj):
    print(obj if isinstance(obj, str) else json.dumps(obj), flush=True)


def wait(node, future, timeout_s):
    rclpy.spin_until_future_complete(node, future, timeout_sec=timeout_s)
    return future.result() if future.done() else None


def param_clients(node, target):
    return (node.create_client(ListParameters, f'{target}/list_parameters'),
            node.create_client(GetParameters, f'{target}/get_parameters'),
            node.create_client(DescribeParameters, f'{target}/describe_parameters'))


def dump(node, target):
    lister, getter, describer = param_clients(node, target)
    for c in (lister, getter, describer):
        if not c.wait_for_service(timeout_sec=20.0):
            out({'error': f'no service {c.srv_name}'})
            return 1
    t0 = time.monotonic()
    listed = wait(node, lister.call_async(ListParameters.Request()), 20.0)
    if listed is None:
        out({'error': 'list_parameters: no answer in 20 s'})
        return 1
    names = list(listed.result.names)
    got = wait(node, getter.call_async(GetParameters.Request(names=names)), 20.0)
    if got is None:
        out({'error': 'get_parameters of all names: no answer in 20 s', 'names': names})
        return 1
    described = wait(node, describer.call_async(DescribeParameters.Request(names=names)), 20.0)
    if described is None:
        out({'error': 'describe_parameters of all names: no answer in 20 s', 'names': names})
        return 1
    one_by_one = []
    for n in names:
        d = wait(node, describer.call_async(DescribeParameters.Request(names=[n])), 20.0)
        if d is None or len(d.descriptors) != 1:
            out({'error': f'describe_parameters [{n}]: no answer in 20 s'})
            return 1
        one_by_one.append(d.descriptors[0])
    dump_s = time.monotonic() - t0
    again = wait(node, getter.call_async(GetParameters.Request(names=names[:1])), 20.0)
    params = {}
    for n, v, d, d1 in zip(names, got.values, described.descriptors, one_by_one):
        params[n] = {'value_type': v.type, 'described_name': d.name, 'type': d.type,
                     'read_only': d.read_only, 'description': d.description,
                     'same_one_by_one': (d1.name, d1.type, d1.description, d1.read_only)
                     == (d.name, d.type, d.description, d.read_only)}
    out({'names': names, 'values': len(got.values), 'descriptors': len(described.descriptors),
         'params': params, 'dump_s': dump_s,
         'get_after': None if again is None else len(again.values)})
    return 0


def calls(node, target, n):
    getter = node.create_client(GetParameters, f'{target}/get_parameters')
    if not getter.wait_for_service(timeout_sec=20.0):
        out({'error': 'no get_parameters service'})
        return 1
    lat, lost = [], 0
    for _ in range(n):
        t = time.monotonic()
        r = wait(node, getter.call_async(GetParameters.Request(names=['use_sim_time'])), 5.0)
        if r is None or len(r.values) != 1:
            lost += 1
        else:
            lat.append(time.monotonic() - t)
    out({'answered': len(lat), 'lost': lost, 'latencies_s': lat})
    return 0


def early(node, target):
    getter = node.create_client(GetParameters, f'{target}/get_parameters')
    t = time.monotonic()
    while not getter.service_is_ready():
        if time.monotonic() - t > 20.0:
            out({'error': 'rclpy never saw the service'})
            return 1
        time.sleep(0.001)
    seen_s = time.monotonic() - t
    t = time.monotonic()
    r = wait(node, getter.call_async(GetParameters.Request(names=['use_sim_time'])), 15.0)
    out({'answered': r is not None and len(r.values) == 1, 'latency_s': time.monotonic() - t,
         'seen_after_s': seen_s})
    return 0


def yaw_quaternion(yaw):
    return math.sin(yaw / 2.0), math.cos(yaw / 2.0)


def through(node, poses):
    from geometry_msgs.msg import PoseStamped
    from nav2_msgs.action import NavigateThroughPoses
    client = ActionClient(node, NavigateThroughPoses, 'navigate_through_poses')
    if not client.wait_for_server(timeout_sec=20.0):
        out({'error': 'no navigate_through_poses server'})
        return 1
    goal = NavigateThroughPoses.Goal()
    goal.poses.header.frame_id = 'odom'
    for text in poses:
        x, y, yaw = (float(v) for v in text.split(','))
        p = PoseStamped()
        p.header.frame_id = 'odom'
        p.pose.position.x, p.pose.position.y = x, y
        p.pose.orientation.z, p.pose.orientation.w = yaw_quaternion(yaw)
        goal.poses.goals.append(p)
    t = time.monotonic()
    handle = wait(node, client.send_goal_async(goal), 20.0)
    if handle is None or not handle.accepted:
        out({'error': 'goal not accepted'})
        return 1
    res = wait(node, handle.get_result_async(), 120.0)
    if res is None:
        out({'error': 'no result in 120 s'})
        return 1
    out({'status': res.status, 'error_code': res.result.error_code, 'error_msg': res.result.error_msg,
         'seconds': time.monotonic() - t})
    return 0


def driver(node):
    from geometry_msgs.msg import Twist
    from nav_msgs.msg import Odometry

    def on_match(topic):
        return lambda info: out(f'match {topic} total={info.total_count} current={info.current_count}')

    odom = node.create_publisher(Odometry, 'odom', 10,
                                 event_callbacks=PublisherEventCallbacks(matched=on_match('odom')))
    node.create_subscription(Twist, 'cmd_vel', lambda m: None, 10,
                             event_callbacks=SubscriptionEventCallbacks(matched=on_match('cmd_vel')))

    def tick():
        m = Odometry()
        m.header.stamp = node.get_clock().now().to_msg()
        m.header.frame_id, m.child_frame_id = 'odom', 'base_link'
        m.pose.pose.orientation.w = 1.0
        odom.publish(m)

    node.create_timer(0.05, tick)
    out('ready')
    rclpy.spin(node)
    return 0


def probe(node, target, topic):
    from nav_msgs.msg import Odometry
    count = [0]

    def on_msg(_):
        count[0] += 1
        out(f'msg {count[0]}')

    qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT)
    node.create_subscription(Odometry, topic, on_msg, qos)
    getter = node.create_client(GetParameters, f'{target}/get_parameters')
    k = 0
    while rclpy.ok():
        k += 1
        out(f'sent {k}')
        r = wait(node, getter.call_async(GetParameters.Request(names=['use_sim_time'])), 2.0)
        out(f'ok {k}' if r is not None else f'timeout {k}')
        end = time.monotonic() + 0.3
        while time.monotonic() < end:
            rclpy.spin_once(node, timeout_sec=0.05)
    return 0


def scan(node, topic, size):
    from sensor_msgs.msg import LaserScan
    got = []
    sub = node.create_subscription(LaserScan, topic, got.append, 10)
    t = time.monotonic()
    out('ready')
    while not got and time.monotonic() - t < 30.0:
        rclpy.spin_once(node, timeout_sec=0.1)
    del sub
    if not got:
        out({'received': False})
        return 0
    r = got[0].ranges
    out({'received': True, 'ranges': len(r), 'bytes': 4 * len(r), 'expected_bytes': size,
         'intact': all(float(v) == float(i) for i, v in enumerate(r)), 'seconds': time.monotonic() - t})
    return 0


def main():
    cmd, args = sys.argv[1], sys.argv[2:]
    rclpy.init()
    node = rclpy.create_node('interop_peer', start_parameter_services=False)
    try:
        if cmd == 'dump':
            return dump(node, args[0])
        if cmd == 'calls':
            return calls(node, args[0], int(args[1]))
        if cmd == 'early':
            return early(node, args[0])
        if cmd == 'through':
            return through(node, args)
        if cmd == 'driver':
            return driver(node)
        if cmd == 'probe':
            return probe(node, args[0], args[1])
        if cmd == 'scan':
            return scan(node, args[0], int(args[1]))
        print(f'unknown command {cmd}', file=sys.stderr)
        return 2
    except (KeyboardInterrupt, ExternalShutdownException):
        # SIGINT / SIGTERM (rclpy's handler shuts the context down): the tests stop us so.
        return 0
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    sys.exit(main())
