#!/usr/bin/env python3
"""send_twist.py VX VY WZ: publish cmd_vel (TwistStamped, or Twist with --twist) for a while.

Like `ros2 topic pub -r RATE cmd_vel geometry_msgs/msg/TwistStamped ...` on stock rclpy, to
drive omni_sim.py (or any base) by hand or from a test. It waits for a subscriber first, then
publishes at --rate for --duration wall seconds and ends with one zero command unless
--no-stop. Exit 0, or 5 when no subscriber appeared within --wait.
"""
import argparse
import math
import sys
import time


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    p.add_argument('vx', type=float, help='m/s, body x')
    p.add_argument('vy', type=float, help='m/s, body y')
    p.add_argument('wz', type=float, help='rad/s, about z')
    p.add_argument('--duration', type=float, default=1.0, help='wall seconds of publishing')
    p.add_argument('--rate', type=float, default=20.0, help='Hz')
    p.add_argument('--twist', action='store_true', help='plain geometry_msgs/Twist')
    p.add_argument('--frame', default='base_footprint', help='TwistStamped header.frame_id')
    p.add_argument('--topic', default='cmd_vel')
    p.add_argument('--wait', type=float, default=10.0, help='seconds to wait for a subscriber')
    p.add_argument('--no-stop', action='store_true', help='do not send a final zero command')
    a = p.parse_args()
    if not (a.rate > 0.0 and math.isfinite(a.rate)) or a.duration < 0.0:
        p.error('--rate must be > 0 and --duration >= 0')

    import rclpy
    from geometry_msgs.msg import Twist, TwistStamped
    rclpy.init()
    node = rclpy.create_node('send_twist_peer')
    pub = node.create_publisher(Twist if a.twist else TwistStamped, a.topic, 10)

    def msg(vx, vy, wz):
        t = Twist()
        t.linear.x, t.linear.y, t.angular.z = vx, vy, wz
        if a.twist:
            return t
        m = TwistStamped()
        m.header.stamp = node.get_clock().now().to_msg()
        m.header.frame_id = a.frame
        m.twist = t
        return m

    deadline = time.monotonic() + a.wait
    while pub.get_subscription_count() == 0:
        if time.monotonic() > deadline:
            print(f'send_twist: no subscriber on {pub.topic_name} within {a.wait} s', file=sys.stderr)
            return 5
        rclpy.spin_once(node, timeout_sec=0.05)
    end = time.monotonic() + a.duration
    n = 0
    while time.monotonic() < end:
        pub.publish(msg(a.vx, a.vy, a.wz))
        n += 1
        time.sleep(1.0 / a.rate)
    if not a.no_stop:
        pub.publish(msg(0.0, 0.0, 0.0))
    print(f'send_twist: {n} commands ({a.vx}, {a.vy}, {a.wz}) on {pub.topic_name}', file=sys.stderr)
    time.sleep(0.2)   # let the last ones go out before the participant leaves
    node.destroy_node()
    rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
