"""Unit tests of world.py (no ROS): `python -m unittest discover -s integration_tests/peer_sim`."""
import math
import os
import tempfile
import unittest

import numpy as np

import world

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class Se2(unittest.TestCase):
    def test_compose_inverse_is_identity(self):
        a = (1.2, -0.4, 2.9)
        for p in (world.compose(a, world.inverse(a)), world.compose(world.inverse(a), a)):
            self.assertAlmostEqual(p[0], 0.0)
            self.assertAlmostEqual(p[1], 0.0)
            self.assertAlmostEqual(p[2], 0.0)

    def test_wrap(self):
        self.assertAlmostEqual(world.wrap_angle(3 * math.pi), math.pi)
        self.assertAlmostEqual(world.wrap_angle(-0.5), -0.5)

    def test_straight_and_sideways(self):
        p = world.integrate_twist((1.0, 1.0, math.pi / 2), 0.5, 0.2, 0.0, 2.0)
        self.assertAlmostEqual(p[0], 1.0 - 0.4)   # body y is world -x here
        self.assertAlmostEqual(p[1], 1.0 + 1.0)

    def test_full_circle_returns(self):
        pose = (0.0, 0.0, 0.0)
        for _ in range(100):   # 2 pi at 1 rad/s with vx 1 m/s: a circle of radius 1
            pose = world.integrate_twist(pose, 1.0, 0.0, 1.0, 2 * math.pi / 100)
        self.assertAlmostEqual(pose[0], 0.0, places=9)
        self.assertAlmostEqual(pose[1], 0.0, places=9)

    def test_quarter_arc_exact_in_one_step(self):
        p = world.integrate_twist((0.0, 0.0, 0.0), 1.0, 0.0, 1.0, math.pi / 2)
        self.assertAlmostEqual(p[0], 1.0)
        self.assertAlmostEqual(p[1], 1.0)
        self.assertAlmostEqual(p[2], math.pi / 2)


class Kinematics(unittest.TestCase):
    robot = world.Robot()

    def test_forward_inverts_inverse(self):
        for v in ((0.3, -0.1, 0.5), (0.0, 0.2, 0.0), (-0.1, 0.0, -0.7)):
            got = world.body_twist(self.robot, world.wheel_speeds(self.robot, *v))
            np.testing.assert_allclose(got, v, atol=1e-12)

    def test_pure_motions_turn_wheels_as_mecanum(self):
        fwd = world.wheel_speeds(self.robot, 0.1, 0.0, 0.0)
        np.testing.assert_allclose(fwd, [1.0] * 4)
        side = world.wheel_speeds(self.robot, 0.0, 0.1, 0.0)   # left: FL, RR backwards
        np.testing.assert_allclose(side, [-1.0, 1.0, 1.0, -1.0])
        turn = world.wheel_speeds(self.robot, 0.0, 0.0, 0.2)   # CCW: left wheels backwards
        np.testing.assert_allclose(turn, [-1.0, 1.0, -1.0, 1.0])

    def test_clip_keeps_direction_and_limits(self):
        vx, vy, wz, s = world.clip_twist(self.robot, 1.0, 0.5, 0.3)
        self.assertLess(s, 1.0)
        np.testing.assert_allclose([vx / 1.0, vy / 0.5, wz / 0.3], [s] * 3)
        w = world.wheel_speeds(self.robot, vx, vy, wz)
        self.assertAlmostEqual(float(np.max(np.abs(w))), self.robot.u_max)

    def test_clip_leaves_feasible(self):
        self.assertEqual(world.clip_twist(self.robot, 0.1, 0.1, 0.1), (0.1, 0.1, 0.1, 1.0))

    def test_limits(self):
        vx, vy, wz = world.limits(self.robot)
        self.assertAlmostEqual(vx, 0.4)
        self.assertAlmostEqual(wz, 0.8)
        self.assertAlmostEqual(world.clip_twist(self.robot, 0.0, 0.0, 5.0)[2], 0.8)

    def test_asymmetric_wheel_limits(self):
        r = world.Robot(u_min=-2.0, u_max=4.0)
        vx, _, _, s = world.clip_twist(r, -1.0, 0.0, 0.0)
        self.assertAlmostEqual(vx, -0.2)


class Rays(unittest.TestCase):
    def test_circle_hit_distance(self):
        d = world.cast_rays((0.0, 0.0), [0.0, math.pi, math.pi / 2], [(3.0, 0.0, 1.0)], [])
        self.assertAlmostEqual(d[0], 2.0)
        self.assertTrue(math.isinf(d[1]))   # behind
        self.assertTrue(math.isinf(d[2]))   # misses

    def test_tangent_and_inside(self):
        d = world.cast_rays((0.0, 1.0), [0.0], [(3.0, 0.0, 1.0)], [])
        self.assertAlmostEqual(d[0], 3.0)
        d = world.cast_rays((3.0, 0.2), [1.0], [(3.0, 0.0, 1.0)], [])
        self.assertEqual(d[0], 0.0)

    def test_walls(self):
        walls = [(2.0, -1.0, 2.0, 1.0), (-1.0, -3.0, 1.0, -3.0)]
        d = world.cast_rays((0.0, 0.0), [0.0, -math.pi / 2, math.pi / 2, math.atan2(1.0, 2.0)], [], walls)
        self.assertAlmostEqual(d[0], 2.0)
        self.assertAlmostEqual(d[1], 3.0)
        self.assertTrue(math.isinf(d[2]))
        self.assertAlmostEqual(d[3], math.hypot(2.0, 1.0))   # the wall's end point

    def test_nearest_of_both(self):
        d = world.cast_rays((0.0, 0.0), [0.0], [(5.0, 0.0, 1.0)], [(3.0, -1.0, 3.0, 1.0)])
        self.assertAlmostEqual(d[0], 3.0)

    def test_parallel_wall_is_missed(self):
        d = world.cast_rays((0.0, 0.0), [0.0], [], [(1.0, 0.0, 3.0, 0.0)])
        self.assertTrue(math.isinf(d[0]))


class Clearance(unittest.TestCase):
    def test_circle_and_wall(self):
        self.assertAlmostEqual(world.clearance(0.0, 0.0, 0.2, [(1.0, 0.0, 0.5)], []), 0.3)
        self.assertAlmostEqual(world.clearance(0.0, 0.0, 0.2, [], [(-1.0, 0.1, 1.0, 0.1)]), -0.1)
        self.assertAlmostEqual(world.clearance(0.0, 0.0, 0.2, [], [(1.0, 0.0, 2.0, 0.0)]), 0.8)
        self.assertTrue(math.isinf(world.clearance(0.0, 0.0, 0.2, [], [])))


class Fields(unittest.TestCase):
    robot = world.Robot()

    def test_route_check_sees_a_closed_wall(self):
        b = (0.0, -1.0, 4.0, 1.0)
        self.assertTrue(world.route_exists(b, 0.05, 0.25, [], [], (0.5, 0.0), (3.5, 0.0)))
        wall = [(2.0, -1.0, 2.0, 1.0)]
        self.assertFalse(world.route_exists(b, 0.05, 0.25, [], wall, (0.5, 0.0), (3.5, 0.0)))
        gap = [(2.0, -1.0, 2.0, 0.3), (0.0, 1.0, 4.0, 1.0)]   # a 0.7 m gap: wide enough for 2 x 0.25, not 2 x 0.4
        self.assertTrue(world.route_exists(b, 0.05, 0.25, [], gap, (0.5, 0.0), (3.5, 0.0)))
        self.assertFalse(world.route_exists(b, 0.05, 0.4, [], gap, (0.5, 0.0), (3.5, 0.0)))

    def test_field_is_reproducible_and_passable(self):
        spec = world.FieldSpec(seed=7, n_circles=10)
        c1, w1, _ = world.random_field(spec, self.robot)
        c2, _, _ = world.random_field(spec, self.robot)
        self.assertEqual(c1, c2)
        self.assertEqual(len(c1), 10)
        self.assertNotEqual(c1, world.random_field(world.FieldSpec(seed=8, n_circles=10), self.robot)[0])
        self.assertTrue(world.route_exists((spec.xmin, spec.ymin, spec.xmax, spec.ymax), 0.05,
                                           self.robot.radius + spec.route_margin_m, c1, w1,
                                           spec.start, spec.goal))
        for p in (spec.start, spec.goal):   # circles keep out of start and goal
            self.assertGreaterEqual(world.clearance(p[0], p[1], self.robot.radius, c1, []), spec.keep_out_m)

    def test_impossible_field_is_an_error(self):
        spec = world.FieldSpec(seed=1, n_circles=60, r_min=0.4, r_max=0.5, attempts=3)
        with self.assertRaisesRegex(ValueError, 'no field with a free route in 3 attempts'):
            world.random_field(spec, self.robot)

    def test_written_field_loads_back(self):
        spec = world.FieldSpec(seed=3)
        c, w, n = world.random_field(spec, self.robot)
        raw = world.field_scenario(spec, self.robot, c, w, n)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, 'f.yaml')
            world.write_scenario(path, raw, 'test field\nsecond line')
            s = world.load_scenario(path)
            with open(path, encoding='utf-8') as f:
                self.assertTrue(f.read().startswith('# test field\n# second line\nname: '))
        self.assertEqual(s.circles, [tuple(x) for x in c])
        self.assertEqual(s.walls, [tuple(x) for x in w])
        self.assertEqual(set(s.raw), {'name', 'robot', 'controller', 'start', 'goal', 'obstacles',
                                      'walls', 'wall_circles', 'tolerance', 'max_time'})


class Scenarios(unittest.TestCase):
    def test_repo_scenarios_load(self):
        s = world.load_scenario(os.path.join(REPO, 'scenarios', 'paper_corridor.yaml'))
        self.assertEqual(len(s.circles), 3)
        self.assertEqual(len(s.walls), 4)
        self.assertEqual(s.robot.radius, 0.2)
        s = world.load_scenario(os.path.join(REPO, 'scenarios', 'paper_sim1.yaml'))
        self.assertEqual(s.circles, [(1.0, 0.0, 1.0)])
        self.assertEqual(s.start, (0.23, -1.37, 0.0))

    def test_errors_name_file_and_field(self):
        cases = [
            ({'robot': {}, 'start': [0, 0, 0], 'goal': [0, 0, 0]}, 'missing field `robot.r`'),
            ({'robot': dict(vars(world.Robot()), r=-1.0), 'start': [0, 0, 0], 'goal': [0, 0, 0]},
             'field `robot.r`: must be > 0'),
            ({'robot': vars(world.Robot()), 'start': [0, 0], 'goal': [0, 0, 0]},
             'field `start`: want a list of 3 numbers'),
            ({'robot': vars(world.Robot()), 'start': [0, 0, 0], 'goal': [0, 0, 0],
              'obstacles': [[1, 1, float('nan')]]}, r'field `obstacles\[0\]`: nan is not a finite'),
            ({'robot': vars(world.Robot()), 'start': [0, 0, 0], 'goal': [0, 0, 0],
              'walls': [[1, 1, 1, 1]]}, r'field `walls\[0\]`: the two ends'),
        ]
        for raw, msg in cases:
            with self.assertRaisesRegex(world.ScenarioError, '^x.yaml: ' + msg):
                world.scenario_from_dict(raw, 'x.yaml')
        with self.assertRaisesRegex(world.ScenarioError, 'nope.yaml: No such file'):
            world.load_scenario('nope.yaml')


if __name__ == '__main__':
    unittest.main()
