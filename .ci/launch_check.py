#!/usr/bin/env python3
# .ci/launch_check.py: checks the installed omninav.launch.py without `ros2 launch` (launch and
# launch_ros are not on PyPI): the file is loaded with small stand-ins for the launch API that
# record what it asks for, then every node action it would start is checked against the ament
# index (package prefix + lib/PKG/EXE executable, as launch_ros resolves it), its parameter files
# must exist, and the arguments must behave (namespace, use_sim_time, use_simulator, params_file).
# Prints `N passed, N failed`; exit 1 on failure. Needs ament_index_python and the install prefix
# on AMENT_PREFIX_PATH.
"""Load omninav.launch.py with stand-in launch modules and check the nodes it would start."""

import os
import sys
import types

results = []


def check(ok, what):
    """Record and print one check."""
    results.append(bool(ok))
    print('%s %s' % ('ok  ' if ok else 'FAIL', what), flush=True)
    return ok


class Recorded:
    """A stand-in action: keeps its arguments."""

    def __init__(self, *args, **kwargs):
        self.args, self.kwargs = args, kwargs


class LaunchConfiguration:
    """Stand-in substitution: performs to the value in the context."""

    def __init__(self, name):
        self.name = name

    def perform(self, context):
        return context[self.name]


def install_stubs():
    """Put stand-ins for launch, launch.actions, ... into sys.modules."""
    mods = {}
    for name in ('launch', 'launch.actions', 'launch.substitutions', 'launch.conditions', 'launch_ros',
                 'launch_ros.actions'):
        mods[name] = sys.modules[name] = types.ModuleType(name)
    mods['launch'].LaunchDescription = lambda actions: list(actions)
    for n in ('DeclareLaunchArgument', 'OpaqueFunction', 'IncludeLaunchDescription', 'GroupAction'):
        setattr(mods['launch.actions'], n, type(n, (Recorded,), {}))
    mods['launch.substitutions'].LaunchConfiguration = LaunchConfiguration
    mods['launch.conditions'].IfCondition = type('IfCondition', (Recorded,), {})
    mods['launch_ros.actions'].Node = type('Node', (Recorded,), {})


def run(desc, **overrides):
    """Evaluate the description with argument values (defaults, then overrides): the Node actions."""
    context = {}
    for a in desc:
        if type(a).__name__ == 'DeclareLaunchArgument':
            context[a.args[0]] = a.kwargs.get('default_value', '')
    unknown = set(overrides) - set(context)
    if unknown:
        raise KeyError('no launch argument %s' % sorted(unknown))
    context.update(overrides)
    out = []
    for a in desc:
        if type(a).__name__ == 'OpaqueFunction':
            out += a.kwargs['function'](context)
        elif type(a).__name__ == 'Node':
            out.append(a)
    return out


def main():
    from ament_index_python.packages import get_package_prefix, get_package_share_directory
    install_stubs()
    path = os.path.join(get_package_share_directory('omninav_bringup'), 'launch', 'omninav.launch.py')
    if not check(os.path.isfile(path), 'installed %s' % path):
        return 1
    scope = {'__file__': path, '__name__': 'omninav_launch'}
    with open(path) as f:
        exec(compile(f.read(), path, 'exec'), scope)
    desc = scope['generate_launch_description']()
    declared = {a.args[0] for a in desc if type(a).__name__ == 'DeclareLaunchArgument'}
    for arg in ('namespace', 'use_sim_time', 'params_file', 'use_simulator'):
        check(arg in declared, 'launch argument %s' % arg)

    nodes = run(desc)
    started = sorted((n.kwargs['package'], n.kwargs['executable']) for n in nodes)
    check(started == sorted([('mecanum_base', 'mecanum_sim'), ('mecanum_base', 'base_controller'),
                             ('obstacle_layer', 'obstacle_layer'), ('nmpc_controller', 'nmpc_controller'),
                             ('behavior_trees', 'bt_navigator')]), 'default launch starts the five nodes: %s' % started)
    for n in nodes:
        pkg, exe = n.kwargs['package'], n.kwargs['executable']
        try:
            exe_path = os.path.join(get_package_prefix(pkg), 'lib', pkg, exe)
        except Exception as e:
            check(False, '%s/%s: %s' % (pkg, exe, e))
            continue
        check(os.access(exe_path, os.X_OK), '%s/%s resolves to %s' % (pkg, exe, exe_path))
        files = [p for p in n.kwargs['parameters'] if isinstance(p, str)]
        dicts = [p for p in n.kwargs['parameters'] if isinstance(p, dict)]
        check(files and all(os.path.isfile(p) for p in files), '%s: parameter file %s exists' % (exe, files))
        check(any(d.get('use_sim_time') is False for d in dicts), '%s: use_sim_time false by default' % exe)
        for d in dicts:
            for k, v in d.items():
                if k in ('scenario',) or k.endswith('_bt_xml'):
                    check(os.path.isfile(v), '%s: %s = %s exists' % (exe, k, v))

    layer = [n for n in nodes if n.kwargs['executable'] == 'obstacle_layer']
    known = [p['known_obstacles'] for p in layer[0].kwargs['parameters'] if isinstance(p, dict) and 'known_obstacles' in p]
    check(known == [[1.0, 0.0, 1.0]] and isinstance(layer[0].kwargs['parameters'][0], dict),
          "obstacle_layer knows the scenario's circles before params_file (%s)" % known)

    ns_nodes = run(desc, namespace='/robot1', use_sim_time='true', use_simulator='false')
    check(all(n.kwargs['namespace'] == '/robot1' for n in ns_nodes), 'namespace:=/robot1 applies to every node')
    check('mecanum_sim' not in [n.kwargs['executable'] for n in ns_nodes], 'use_simulator:=false leaves out mecanum_sim')
    check(all(any(isinstance(p, dict) and p.get('use_sim_time') is True for p in n.kwargs['parameters'])
              for n in ns_nodes), 'use_sim_time:=true reaches every node')
    sim = [n for n in run(desc, use_sim_time='true') if n.kwargs['executable'] == 'mecanum_sim']
    check(sim and any(isinstance(p, dict) and p.get('publish_clock') is True for p in sim[0].kwargs['parameters']),
          'use_sim_time:=true makes the simulator publish /clock')
    try:
        run(desc, params_file='/nonexistent/omninav.yaml')
        check(False, 'a missing params_file is refused')
    except RuntimeError as e:
        check('/nonexistent/omninav.yaml' in str(e), 'a missing params_file is refused naming it (%s)' % e)
    rviz = [n for n in run(desc, use_rviz='true', namespace='/robot1') if n.kwargs['executable'] == 'rviz2']
    if check(len(rviz) == 1, 'use_rviz:=true adds rviz2'):
        cfg = rviz[0].kwargs['arguments'][1]
        with open(cfg) as f:
            text = f.read()
        check('Value: /robot1/scan_front' in text and 'Value: /robot1/local_plan' in text
              and 'Fixed Frame: odom' in text, 'the RViz config topics move under /robot1')

    passed = sum(results)
    print('%d passed, %d failed' % (passed, len(results) - passed))
    return 0 if passed == len(results) else 1


if __name__ == '__main__':
    sys.exit(main())
