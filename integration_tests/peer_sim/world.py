"""Pure maths of the independent test simulator: scenarios, random fields, a mecanum base, rays, contacts.

Nothing here touches ROS, so it can be tested with plain `python -m unittest`. Everything is
written from the geometry (no code shared with, or ported from, the Rust simulator): poses are
SE(2) tuples (x, y, yaw) in metres and radians; circles are (x, y, radius); walls are segments
(x1, y1, x2, y2); the world frame of a scenario is the `map` frame.
"""
import math
from dataclasses import dataclass, field

import numpy as np
import yaml


class ScenarioError(ValueError):
    """A scenario that cannot be used; the message names the file and the field."""


# ---------------------------------------------------------------------------------------------
# SE(2)

def wrap_angle(a):
    """Angle in (-pi, pi]."""
    a = math.fmod(a + math.pi, 2.0 * math.pi)
    if a <= 0.0:
        a += 2.0 * math.pi
    return a - math.pi


def compose(a, b):
    """a * b: the pose b given in frame a, expressed in a's parent frame."""
    ca, sa = math.cos(a[2]), math.sin(a[2])
    return (a[0] + ca * b[0] - sa * b[1], a[1] + sa * b[0] + ca * b[1], wrap_angle(a[2] + b[2]))


def inverse(a):
    """The pose whose composition with a is the identity."""
    ca, sa = math.cos(a[2]), math.sin(a[2])
    return (-ca * a[0] - sa * a[1], sa * a[0] - ca * a[1], wrap_angle(-a[2]))


def integrate_twist(pose, vx, vy, wz, dt):
    """Pose after moving for dt at a constant body-frame twist (exact, along the arc)."""
    th = wz * dt
    if abs(th) < 1e-9:
        # Second-order series of sin(th)/th and (1 - cos(th))/th.
        s, c = 1.0 - th * th / 6.0, th / 2.0
    else:
        s, c = math.sin(th) / th, (1.0 - math.cos(th)) / th
    # Displacement in the body frame at the start of the step.
    dx = (s * vx - c * vy) * dt
    dy = (c * vx + s * vy) * dt
    return compose(pose, (dx, dy, th))


# ---------------------------------------------------------------------------------------------
# Scenario

@dataclass
class Robot:
    """Mecanum geometry and wheel-speed limits (the scenario's `robot` block)."""
    r: float = 0.1
    lx: float = 0.3
    ly: float = 0.2
    radius: float = 0.2
    u_min: float = -4.0
    u_max: float = 4.0


@dataclass
class Scenario:
    """What the simulator needs of a scenario file; `raw` keeps the whole file."""
    name: str
    robot: Robot
    start: tuple
    goal: tuple
    circles: list = field(default_factory=list)
    walls: list = field(default_factory=list)
    raw: dict = field(default_factory=dict)


def _numbers(path, key, value, n):
    if not isinstance(value, (list, tuple)) or len(value) != n:
        raise ScenarioError(f'{path}: field `{key}`: want a list of {n} numbers, got {value!r}')
    out = []
    for v in value:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ScenarioError(f'{path}: field `{key}`: {v!r} is not a finite number')
        out.append(float(v))
    return tuple(out)


def load_scenario(path):
    """Reads a scenario in the project's schema (scenarios/README.md) and checks what is used."""
    try:
        with open(path, encoding='utf-8') as f:
            raw = yaml.safe_load(f)
    except OSError as e:
        raise ScenarioError(f'{path}: {e.strerror}') from e
    except yaml.YAMLError as e:
        raise ScenarioError(f'{path}: not YAML: {e}') from e
    return scenario_from_dict(raw, path)


def scenario_from_dict(raw, path='<scenario>'):
    """Validates a parsed scenario; errors name the file and the dotted field."""
    if not isinstance(raw, dict):
        raise ScenarioError(f'{path}: want a mapping at the top level')
    for key in ('robot', 'start', 'goal'):
        if key not in raw:
            raise ScenarioError(f'{path}: missing field `{key}`')
    rob = raw['robot']
    if not isinstance(rob, dict):
        raise ScenarioError(f'{path}: field `robot`: want a mapping')
    vals = {}
    for key in ('r', 'lx', 'ly', 'radius', 'u_min', 'u_max'):
        if key not in rob:
            raise ScenarioError(f'{path}: missing field `robot.{key}`')
        vals[key] = _numbers(path, f'robot.{key}', [rob[key]], 1)[0]
    for key in ('r', 'lx', 'ly'):
        if vals[key] <= 0.0:
            raise ScenarioError(f'{path}: field `robot.{key}`: must be > 0 (got {vals[key]})')
    if vals['radius'] < 0.0:
        raise ScenarioError(f'{path}: field `robot.radius`: must be >= 0 (got {vals["radius"]})')
    if not vals['u_min'] <= 0.0 < vals['u_max']:
        raise ScenarioError(f'{path}: field `robot.u_min`/`robot.u_max`: want u_min <= 0 < u_max '
                            f'(got {vals["u_min"]}, {vals["u_max"]})')
    circles = []
    for i, c in enumerate(raw.get('obstacles') or []):
        c = _numbers(path, f'obstacles[{i}]', c, 3)
        if c[2] <= 0.0:
            raise ScenarioError(f'{path}: field `obstacles[{i}]`: radius must be > 0 (got {c[2]})')
        circles.append(c)
    walls = []
    for i, w in enumerate(raw.get('walls') or []):
        w = _numbers(path, f'walls[{i}]', w, 4)
        if w[0] == w[2] and w[1] == w[3]:
            raise ScenarioError(f'{path}: field `walls[{i}]`: the two ends are the same point')
        walls.append(w)
    return Scenario(name=str(raw.get('name', path)), robot=Robot(**vals),
                    start=_numbers(path, 'start', raw['start'], 3),
                    goal=_numbers(path, 'goal', raw['goal'], 3),
                    circles=circles, walls=walls, raw=raw)


# ---------------------------------------------------------------------------------------------
# Mecanum base: four wheels, 45-degree rollers, wheels at (+-lx, +-ly).

# Rows: front-left, front-right, rear-left, rear-right. Wheel i turns at
# (vx + s_y,i * vy + s_w,i * (lx + ly) * wz) / r, where the signs come from the roller axis of
# each wheel (rollers of diagonal wheels are parallel, so FL and RR share a pattern).
_WHEEL_SIGNS = np.array([[1.0, -1.0, -1.0],
                         [1.0, 1.0, 1.0],
                         [1.0, 1.0, -1.0],
                         [1.0, -1.0, 1.0]])


def wheel_speeds(robot, vx, vy, wz):
    """Inverse kinematics: body twist (m/s, m/s, rad/s) -> wheel speeds FL, FR, RL, RR (rad/s)."""
    k = robot.lx + robot.ly
    return _WHEEL_SIGNS @ np.array([vx, vy, k * wz]) / robot.r


# Left inverse of the sign matrix (its columns are orthogonal, each of squared norm 4).
_WHEEL_SIGNS_PINV = _WHEEL_SIGNS.T / 4.0


def body_twist(robot, w):
    """Forward kinematics (least squares of the four wheels): wheel speeds -> (vx, vy, wz)."""
    v = _WHEEL_SIGNS_PINV @ (np.asarray(w, dtype=float) * robot.r)
    return float(v[0]), float(v[1]), float(v[2] / (robot.lx + robot.ly))


def clip_twist(robot, vx, vy, wz):
    """The commanded twist scaled down (direction kept) until every wheel is within its limits.

    Returns (vx, vy, wz, scale) where scale <= 1 is the factor applied. The set of twists a
    mecanum base can follow is the polytope u_min <= w_i(v) <= u_max; scaling the whole twist
    keeps the direction of motion, which clipping each axis would not.
    """
    w = wheel_speeds(robot, vx, vy, wz)
    worst = 0.0
    for wi in w:
        if wi > 0.0:
            worst = max(worst, wi / robot.u_max)
        elif wi < 0.0:
            worst = max(worst, wi / robot.u_min) if robot.u_min < 0.0 else math.inf
    if worst <= 1.0:
        return vx, vy, wz, 1.0
    if math.isinf(worst):
        return 0.0, 0.0, 0.0, 0.0
    s = 1.0 / worst
    return vx * s, vy * s, wz * s, s


def limits(robot):
    """The largest speed along each axis alone: (vx_max m/s, vy_max m/s, wz_max rad/s)."""
    u = min(robot.u_max, -robot.u_min) if robot.u_min < 0.0 else 0.0
    return robot.r * u, robot.r * u, robot.r * u / (robot.lx + robot.ly)


# ---------------------------------------------------------------------------------------------
# Geometry: rays and clearances

def _as_array(items, width):
    return np.asarray(items, dtype=float).reshape(-1, width)


def cast_rays(origin, angles, circles, walls):
    """Distance along each ray (world-frame angles) to the first circle or wall; inf = no hit.

    A ray that starts inside a circle hits it at distance 0.
    """
    angles = np.asarray(angles, dtype=float)
    dx, dy = np.cos(angles), np.sin(angles)
    best = np.full(angles.shape, np.inf)
    ox, oy = origin
    c = _as_array(circles, 3)
    if len(c):
        # |o + t d - c|^2 = R^2  ->  t^2 + 2 b t + q = 0 with b = d.(o - c), q = |o - c|^2 - R^2.
        fx, fy = ox - c[:, 0], oy - c[:, 1]                       # (M,)
        q = fx * fx + fy * fy - c[:, 2] ** 2                      # (M,)
        b = dx[:, None] * fx[None, :] + dy[:, None] * fy[None, :]  # (K, M)
        disc = b * b - q[None, :]
        with np.errstate(invalid='ignore'):
            t = -b - np.sqrt(disc)
        inside = np.broadcast_to(q[None, :] <= 0.0, t.shape)
        t = np.where(inside, 0.0, t)
        t = np.where((disc >= 0.0) & (t >= 0.0), t, np.inf)
        best = np.minimum(best, t.min(axis=1))
    w = _as_array(walls, 4)
    if len(w):
        # o + t d = a + u s, with s = b - a: by 2D cross products (x means cross).
        ax, ay = w[:, 0], w[:, 1]
        sx, sy = w[:, 2] - ax, w[:, 3] - ay
        wx, wy = ax - ox, ay - oy
        denom = dx[:, None] * sy[None, :] - dy[:, None] * sx[None, :]   # d x s
        num_t = (wx * sy - wy * sx)[None, :]                            # w x s
        num_u = wx[None, :] * dy[:, None] - wy[None, :] * dx[:, None]   # w x d
        with np.errstate(divide='ignore', invalid='ignore'):
            t = num_t / denom
            u = num_u / denom
        ok = (np.abs(denom) > 1e-12) & (t >= 0.0) & (u >= 0.0) & (u <= 1.0)
        best = np.minimum(best, np.where(ok, t, np.inf).min(axis=1))
    return best


def segment_distance(px, py, wall):
    """Distance from a point to a segment."""
    ax, ay, bx, by = wall
    sx, sy = bx - ax, by - ay
    u = ((px - ax) * sx + (py - ay) * sy) / (sx * sx + sy * sy)
    u = min(1.0, max(0.0, u))
    return math.hypot(px - (ax + u * sx), py - (ay + u * sy))


def clearance(px, py, radius, circles, walls):
    """Signed gap (m) between a footprint circle at (px, py) and the nearest obstacle.

    Negative = overlap (a contact); inf when there is nothing.
    """
    gap = math.inf
    for cx, cy, cr in circles:
        gap = min(gap, math.hypot(px - cx, py - cy) - cr - radius)
    for wall in walls:
        gap = min(gap, segment_distance(px, py, wall) - radius)
    return gap


# ---------------------------------------------------------------------------------------------
# Random circle fields with a route checked on a grid

def free_grid(bounds, res, inflate, circles, walls):
    """Boolean grid (rows = y, cols = x) of cells whose centres are >= inflate from everything."""
    xmin, ymin, xmax, ymax = bounds
    xs = np.arange(xmin + res / 2.0, xmax, res)
    ys = np.arange(ymin + res / 2.0, ymax, res)
    gx, gy = np.meshgrid(xs, ys)
    free = np.ones(gx.shape, dtype=bool)
    for cx, cy, cr in circles:
        free &= np.hypot(gx - cx, gy - cy) >= cr + inflate
    for ax, ay, bx, by in walls:
        sx, sy = bx - ax, by - ay
        u = np.clip(((gx - ax) * sx + (gy - ay) * sy) / (sx * sx + sy * sy), 0.0, 1.0)
        free &= np.hypot(gx - (ax + u * sx), gy - (ay + u * sy)) >= inflate
    return free, xs, ys


def route_exists(bounds, res, inflate, circles, walls, start, goal):
    """True when the inflated free space connects start and goal (8-connected grid search,
    a diagonal step only between two free side cells, so no corner is cut)."""
    free, xs, ys = free_grid(bounds, res, inflate, circles, walls)

    def cell(p):
        i, j = int((p[1] - bounds[1]) / res), int((p[0] - bounds[0]) / res)
        return (i, j) if 0 <= i < len(ys) and 0 <= j < len(xs) else None

    a, b = cell(start), cell(goal)
    if a is None or b is None or not free[a] or not free[b]:
        return False
    seen = np.zeros(free.shape, dtype=bool)
    seen[a] = True
    stack = [a]
    rows, cols = free.shape
    while stack:
        i, j = stack.pop()
        if (i, j) == b:
            return True
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                if di == 0 and dj == 0:
                    continue
                ni, nj = i + di, j + dj
                if not (0 <= ni < rows and 0 <= nj < cols) or seen[ni, nj] or not free[ni, nj]:
                    continue
                if di and dj and not (free[i, nj] and free[ni, j]):
                    continue
                seen[ni, nj] = True
                stack.append((ni, nj))
    return False


@dataclass
class FieldSpec:
    """How to draw a random circle field in a walled rectangle."""
    seed: int = 1
    n_circles: int = 6
    r_min: float = 0.15
    r_max: float = 0.4
    xmin: float = -1.0
    ymin: float = -2.0
    xmax: float = 6.0
    ymax: float = 2.0
    start: tuple = (0.0, 0.0, 0.0)
    goal: tuple = (5.0, 0.0, 0.0)
    keep_out_m: float = 0.35      # extra free space around start and goal, beyond the footprint
    # The checked route keeps this much beyond the footprint radius: our stack sees a surface as
    # 0.2 m scan circles centred on the hits and keeps a 0.2 m safety radius from them.
    route_margin_m: float = 0.45
    grid_res_m: float = 0.05
    attempts: int = 200


def random_field(spec, robot):
    """Draws circles until the grid shows a route from start to goal; returns (circles, walls, n).

    n is the attempt that succeeded (1-based); the draws are a pure function of spec.seed.
    """
    if spec.r_min <= 0.0 or spec.r_max < spec.r_min:
        raise ValueError(f'radius range [{spec.r_min}, {spec.r_max}]: want 0 < r_min <= r_max')
    if spec.xmax <= spec.xmin or spec.ymax <= spec.ymin:
        raise ValueError('field bounds: want xmin < xmax and ymin < ymax')
    walls = [(spec.xmin, spec.ymin, spec.xmax, spec.ymin), (spec.xmax, spec.ymin, spec.xmax, spec.ymax),
             (spec.xmax, spec.ymax, spec.xmin, spec.ymax), (spec.xmin, spec.ymax, spec.xmin, spec.ymin)]
    rng = np.random.default_rng(spec.seed)
    bounds = (spec.xmin, spec.ymin, spec.xmax, spec.ymax)
    inflate = robot.radius + spec.route_margin_m
    for attempt in range(1, spec.attempts + 1):
        circles = []
        tries = 0
        while len(circles) < spec.n_circles and tries < 50 * spec.n_circles:
            tries += 1
            r = float(rng.uniform(spec.r_min, spec.r_max))
            x = float(rng.uniform(spec.xmin + r, spec.xmax - r))
            y = float(rng.uniform(spec.ymin + r, spec.ymax - r))
            near = robot.radius + r + spec.keep_out_m
            if math.hypot(x - spec.start[0], y - spec.start[1]) < near:
                continue
            if math.hypot(x - spec.goal[0], y - spec.goal[1]) < near:
                continue
            circles.append((round(x, 3), round(y, 3), round(r, 3)))
        if len(circles) == spec.n_circles and route_exists(
                bounds, spec.grid_res_m, inflate, circles, walls, spec.start, spec.goal):
            return circles, walls, attempt
    raise ValueError(f'no field with a free route in {spec.attempts} attempts '
                     f'(seed {spec.seed}, {spec.n_circles} circles): use fewer or smaller circles')


def wall_circles(walls, radius=0.2, spacing=0.5):
    """Circles along each wall, at most `spacing` apart, for runs of a controller alone."""
    out = []
    for ax, ay, bx, by in walls:
        n = max(1, math.ceil(math.hypot(bx - ax, by - ay) / spacing))
        for k in range(n):  # the end point is the next wall's start
            u = k / n
            out.append((round(ax + u * (bx - ax), 4), round(ay + u * (by - ay), 4), radius))
    return out


def field_scenario(spec, robot, circles, walls, attempt, max_time=90.0):
    """A scenario dict in the project's schema (deny-unknown-fields on the Rust side)."""
    return {
        'name': f'peer_random_field_seed{spec.seed}',
        'robot': {'r': robot.r, 'lx': robot.lx, 'ly': robot.ly, 'radius': robot.radius,
                  'u_min': robot.u_min, 'u_max': robot.u_max},
        'controller': {'dt': 0.2, 'N': 20, 'Q': [200.0, 200.0, 1000.0],
                       'R': [10.0, 10.0, 10.0, 10.0], 'P': [200.0, 200.0, 1000.0]},
        'start': [float(v) for v in spec.start],
        'goal': [float(v) for v in spec.goal],
        'obstacles': [list(c) for c in circles],
        'walls': [list(w) for w in walls],
        'wall_circles': [list(c) for c in wall_circles(walls)],
        'tolerance': {'xy': 0.05, 'yaw': 0.05},
        'max_time': float(max_time),
    }


def write_scenario(path, scenario, comment):
    """Writes a scenario dict as YAML with a leading comment (flow style for the number lists)."""
    def flow(v):
        return '[' + ', '.join(repr(float(x)) if not isinstance(x, int) else str(x) for x in v) + ']'
    lines = [f'# {line}' for line in comment.splitlines()]
    lines.append(f'name: {scenario["name"]}')
    lines.append('robot:')
    lines += [f'  {k}: {float(v)!r}' for k, v in scenario['robot'].items()]
    lines.append('controller:')
    for k, v in scenario['controller'].items():
        lines.append(f'  {k}: {flow(v) if isinstance(v, list) else v}')
    lines.append(f'start: {flow(scenario["start"])}')
    lines.append(f'goal: {flow(scenario["goal"])}')
    for key in ('obstacles', 'walls', 'wall_circles'):
        items = scenario[key]
        if not items:
            lines.append(f'{key}: []')
            continue
        lines.append(f'{key}:')
        lines += [f'  - {flow(item)}' for item in items]
    lines.append('tolerance:')
    lines += [f'  {k}: {float(v)!r}' for k, v in scenario['tolerance'].items()]
    lines.append(f'max_time: {float(scenario["max_time"])!r}')
    with open(path, 'w', encoding='utf-8') as f:
        f.write('\n'.join(lines) + '\n')
