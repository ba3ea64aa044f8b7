#!/usr/bin/env python3
"""Publish geometry_msgs/Twist on a topic at a fixed rate with stock rclpy (interop tests of
omninav's base_controller): cmd_vel_pub.py --vx 0.2 --vy -0.1 --wz 0.3 --rate 20 --duration 3

Prints 'matched N' once a subscriber is matched and 'published N' at the end. Exit 1 when no
subscriber matched within --duration."""
import argparse
import sys
import time

import rclpy
from geometry_msgs.msg import Twist


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--topic', default='/cmd_vel')
    ap.add_argument('--vx', type=float, default=0.0)
    ap.add_argument('--vy', type=float, default=0.0)
    ap.add_argument('--wz', type=float, default=0.0)
    ap.add_argument('--rate', type=float, default=20.0)
    ap.add_argument('--duration', type=float, default=3.0)
    a = ap.parse_args()
    rclpy.init()
    node = rclpy.create_node('cmd_vel_peer')
    pub = node.create_publisher(Twist, a.topic, 10)
    msg = Twist()
    msg.linear.x, msg.linear.y, msg.angular.z = a.vx, a.vy, a.wz
    n = 0
    matched = False
    t_end = time.monotonic() + a.duration
    try:
        while time.monotonic() < t_end:
            if not matched and pub.get_subscription_count() > 0:
                matched = True
                print(f'matched {pub.get_subscription_count()}', flush=True)
            pub.publish(msg)
            n += 1
            rclpy.spin_once(node, timeout_sec=1.0 / a.rate)
    finally:
        print(f'published {n}', flush=True)
        node.destroy_node()
        rclpy.try_shutdown()
    return 0 if matched else 1


if __name__ == '__main__':
    sys.exit(main())
