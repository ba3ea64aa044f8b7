#!/usr/bin/env python3
# .ci/ros2_run_check.py: starts each omninav executable of an installed colcon prefix the way
# `ros2 run PKG EXE --ros-args ...` does (ament_index_python.get_package_prefix(PKG) +
# lib/PKG/EXE), under -r __ns:=NS with the installed parameter file, and checks from rclpy that
# every node is up under that namespace with the parameter values of the files. Prints
# `N passed, N failed` and exits 1 on any failure. Run with the ROS 2 peer's environment
# (rclpy, ament_index_python) and the install prefix on AMENT_PREFIX_PATH (source install/setup.sh).
"""ros2-run-style start of the installed omninav nodes, checked from rclpy."""

import argparse
import math
import os
import signal
import subprocess
import sys
import tempfile
import time

import yaml

# (package, executable, node name, one parameter and the value a second file sets for it)
NODES = [
    ('mecanum_base', 'mecanum_sim', 'mecanum_sim', 'scan_rate_hz', 10.0),
    ('mecanum_base', 'base_controller', 'base_controller', 'cmd_timeout_s', 0.25),
    ('obstacle_layer', 'obstacle_layer', 'obstacle_layer', 'decay_s', 3.0),
    ('nmpc_controller', 'nmpc_controller', 'nmpc_controller', 'N', 15),
    ('behavior_trees', 'bt_navigator', 'bt_navigator', 'max_poses', 4),
]
# Topics / actions each node must serve under the namespace (name, kind).
ENDPOINTS = {
    'mecanum_sim': [('odom', 'topic'), ('scan_front', 'topic'), ('scan_rear', 'topic')],
    'base_controller': [('wheel_commands', 'topic')],
    'obstacle_layer': [('obstacles', 'topic'), ('obstacle_markers', 'topic')],
    'nmpc_controller': [('reach_pose', 'action'), ('compute_path_to_pose', 'action')],
    'bt_navigator': [('navigate_to_pose', 'action'), ('navigate_through_poses', 'action')],
}

results = []


def check(ok, what):
    """Record and print one check."""
    results.append(bool(ok))
    print('%s %s' % ('ok  ' if ok else 'FAIL', what), flush=True)
    return ok


def section(doc, node):
    """The ros__parameters of `node` in a Nav2-layout file (keys `/**/node`, `node` or `/**`)."""
    out = {}
    for key in ('/**', node, '/' + node, '/**/' + node):
        out.update((doc.get(key) or {}).get('ros__parameters') or {})
    return out


def same(expected, got):
    """Compare a YAML value with a parameter value from rclpy."""
    if isinstance(expected, list):
        return isinstance(got, (list, tuple)) and len(expected) == len(got) and all(
            same(a, b) for a, b in zip(expected, got))
    if isinstance(expected, bool) or isinstance(got, bool):
        return expected is got
    if isinstance(expected, (int, float)) and isinstance(got, (int, float)):
        return math.isclose(float(expected), float(got), rel_tol=1e-12, abs_tol=1e-12)
    return expected == got


def value_of(pv):
    """rcl_interfaces/ParameterValue -> Python."""
    return {
        1: lambda: pv.bool_value, 2: lambda: pv.integer_value, 3: lambda: pv.double_value,
        4: lambda: pv.string_value, 6: lambda: list(pv.bool_array_value),
        7: lambda: list(pv.integer_array_value), 8: lambda: list(pv.double_array_value),
        9: lambda: list(pv.string_array_value),
    }.get(pv.type, lambda: None)()


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--namespace', default='/robot1')
    ap.add_argument('--timeout', type=float, default=30.0, help='seconds for the nodes to appear')
    ap.add_argument('--log-dir', default=tempfile.mkdtemp(prefix='omninav_ros2_run_'))
    args = ap.parse_args()
    ns = '/' + args.namespace.strip('/')

    from ament_index_python.packages import get_package_prefix, get_package_share_directory
    share = get_package_share_directory('omninav_bringup')
    params_file = os.path.join(share, 'params', 'omninav.yaml')
    scenario = os.path.join(share, 'scenarios', 'paper_sim1.yaml')
    trees = os.path.join(get_package_share_directory('behavior_trees'), 'trees')
    if not os.path.isdir(trees):  # until behavior_trees installs its trees (see the bringup CMakeLists)
        trees = os.path.join(share, 'trees')
    check(os.path.isfile(params_file), 'installed parameter file %s' % params_file)
    check(os.path.isfile(scenario), 'installed scenario %s' % scenario)
    check(os.path.isfile(os.path.join(trees, 'navigate_paper.xml')), 'installed trees in %s' % trees)
    with open(params_file) as f:
        installed = yaml.safe_load(f)

    # A second parameter file, as users layer one on the installed defaults: one changed value
    # per node shows that the files are read (the installed values equal the built-in defaults).
    overlay = {'/**/' + name: {'ros__parameters': {key: value}} for _, _, name, key, value in NODES}
    overlay['/**/mecanum_sim']['ros__parameters']['scenario'] = scenario
    overlay['/**/bt_navigator']['ros__parameters'].update({
        'default_nav_to_pose_bt_xml': os.path.join(trees, 'navigate_w_global_route.xml'),
        'default_nav_through_poses_bt_xml': os.path.join(trees, 'navigate_through_poses_paper.xml'),
    })
    overlay_file = os.path.join(args.log_dir, 'overlay.yaml')
    with open(overlay_file, 'w') as f:
        yaml.safe_dump(overlay, f)

    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    env.pop('CARGO_MANIFEST_DIR', None)
    procs = {}
    for pkg, exe, name, _, _ in NODES:
        # What `ros2 run PKG EXE` does: the package's prefix from the ament index, lib/PKG/EXE.
        try:
            path = os.path.join(get_package_prefix(pkg), 'lib', pkg, exe)
        except Exception as e:  # PackageNotFoundError
            check(False, 'ros2 run %s %s: %s' % (pkg, exe, e))
            continue
        if not check(os.access(path, os.X_OK), 'ros2 run %s %s -> %s' % (pkg, exe, path)):
            continue
        cmd = [path, '--ros-args', '-r', '__ns:=' + ns, '--params-file', params_file, '--params-file', overlay_file]
        log = open(os.path.join(args.log_dir, exe + '.log'), 'w')
        # cwd outside the source tree: nothing may be read relative to it.
        procs[name] = (subprocess.Popen(cmd, env=env, cwd=args.log_dir, stdout=log, stderr=subprocess.STDOUT), log)

    import rclpy
    from rcl_interfaces.srv import GetParameters
    rclpy.init()
    node = rclpy.create_node('_omninav_ros2_run_check')
    try:
        deadline = time.monotonic() + args.timeout
        wanted = {(ns, name) for name in procs}
        seen = set()
        while time.monotonic() < deadline and not wanted <= seen:
            rclpy.spin_once(node, timeout_sec=0.2)
            seen = set((n_ns, n) for n, n_ns in node.get_node_names_and_namespaces())
        topics = {t for t, _ in node.get_topic_names_and_types()}
        services = {s for s, _ in node.get_service_names_and_types()}
        for pkg, exe, name, key, value in NODES:
            if name not in procs:
                continue
            proc, _ = procs[name]
            fqn = ns + '/' + name
            if not check(proc.poll() is None, '%s still running' % fqn):
                continue
            check((ns, name) in seen, 'node %s in the graph' % fqn)
            for ep, kind in ENDPOINTS[name]:
                full = ns + '/' + ep
                present = (full in topics) if kind == 'topic' else (full + '/_action/send_goal' in services)
                check(present, '%s %s of %s' % (kind, full, name))
            from_installed = section(installed, name)
            expected = dict(from_installed)
            expected.update(section(overlay, name))
            client = node.create_client(GetParameters, fqn + '/get_parameters')
            if not check(client.wait_for_service(timeout_sec=10.0), 'service %s/get_parameters' % fqn):
                continue
            names = sorted(expected)
            # A few names per request: rustdds 0.15.1 service replies above ~1.4 KB do not reach
            # Fast DDS clients (see nmpc_controller's result_max_poses).
            values = []
            for i in range(0, len(names), 3):
                future = client.call_async(GetParameters.Request(names=names[i:i + 3]))
                rclpy.spin_until_future_complete(node, future, timeout_sec=10.0)
                res = future.result()
                if res is None or len(res.values) != len(names[i:i + 3]):
                    break
                values += list(res.values)
            if not check(len(values) == len(names), '%s answers get_parameters for %d names' % (fqn, len(names))):
                continue
            bad = [(n, expected[n], value_of(v)) for n, v in zip(names, values) if not same(expected[n], value_of(v))]
            check(not bad, '%s has the %d parameter values of the files%s' % (
                fqn, len(names), '' if not bad else ': differ ' + repr(bad[:5])))
            check(key in from_installed and not same(from_installed[key], value),
                  '%s: %s (second file) differs from the installed value, so both files were read' % (fqn, key))
    finally:
        node.destroy_node()
        rclpy.shutdown()
        for name, (proc, log) in procs.items():
            if proc.poll() is None:
                proc.send_signal(signal.SIGINT)
            try:
                code = proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
                code = 'killed'
            log.close()
            ok = check(code == 0, '%s/%s exits 0 on SIGINT (got %s)' % (ns, name, code))
            if not ok or not all(results):
                with open(os.path.join(args.log_dir, name + '.log')) as f:
                    print('--- %s log (last lines):\n%s' % (name, ''.join(f.readlines()[-15:])))
    passed = sum(results)
    failed = len(results) - passed
    print('%d passed, %d failed' % (passed, failed))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
