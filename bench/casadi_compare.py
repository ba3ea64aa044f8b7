#!/usr/bin/env python3
"""CasADi solvers on the identical OCP, in closed loop, side by side with `omninav sim --json`.

The paper (Bernardo et al., Robotics 2023, 12, 170) solved its NMPC with CasADi + IPOPT. This
script builds that OCP once per solver (multiple shooting, forward Euler, state [x, y, theta] in
the world frame, input the 4 wheel speeds in rad/s with box limits, stage cost e'Qe + u'Ru with the
yaw error wrapped by atan2(sin, cos), terminal cost e_N'Pe_N, one circle constraint
(x-xo)^2 + (y-yo)^2 >= d^2 per predicted state k = 1..N and per circle, obstacles AND
wall_circles, none dropped, with d = rr + ro grown for continuous-time clearance exactly as
omninav's default `continuous_time_clearance` does: d' = sqrt(d^2 + (v dt / 2)^2) + v^2 dt^2 / (8 k),
v = r max|u|, k = lx + ly, so that the straight segment between two admissible samples and the
arc a turning base drives stay d away), re-solves it every control step with x_0 fixed to the new state
(equal bounds) and the previous solution shifted by one step as the initial guess, and integrates the
same Euler model as the plant. It then runs `omninav sim --json` on the same scenarios and prints
every ratio: median solve time solver / ours and closed-loop cost ours / solver.

Solvers (all shipped in the pinned casadi wheel):
- `ipopt`: nlpsol 'ipopt', its defaults (MUMPS), the paper's set-up;
- `fatrop`: nlpsol 'fatrop' with `structure_detection: auto` (the stage structure of the OCP
  below is detected from the variable and constraint order), `fatrop.tol = 1e-5`;
- `sqp_hpipm`: nlpsol 'sqpmethod' with `qpsol: hpipm` (a structure-exploiting Riccati IPM),
  `inf = 1e4`, exact Hessian made positive definite by eigenvalue clipping (`convexify_strategy:
  eigen-clip`; `regularize` stalls at linear convergence on this OCP).
Variables are ordered stage-wise [x_0, u_0, x_1, u_1, ..., u_{N-1}, x_N] and constraints per
stage [dynamics gap k, path constraints of x_k], the order fatrop's and hpipm's structure
detection require; IPOPT does not care.

Closed-loop rules, identical to `omninav sim` (src/cli/sim.rs):
- at each step with state x_k: stop if reached (|p - p_goal| <= tolerance.xy and |yaw error| <=
  tolerance.yaw); otherwise solve, apply u_k = first input, incur l(x_k, u_k) = e_k'Q e_k +
  u_k'R u_k (closed_loop_cost is the sum of these), x_{k+1} = x_k + dt f(x_k, u_k);
- stalled: d = |p - p_goal| + |yaw error| (m + rad); the best d so far has not dropped by 1 cm
  over the last 5 s of simulated time. The run stops when reached, stalled, or at max_time (the
  scenario's, or the third field of a run spec: `corridor:35:12` = the first 12 s).
min_clearance_m is the closest approach of the footprint to any circle surface over the visited
states (< 0: a constraint violation).

Solve time is the solver's own wall time (`stats()['t_wall_total']`, the nlpsol call: the solver
plus CasADi's function evaluations), the problem being built once, outside the loop.

Usage: bench/run.sh (creates the venv, builds omninav in release, runs this).
       python casadi_compare.py --omninav target/release/omninav [--runs sim1:20 corridor:35:12 ...]
                                [--solvers ipopt fatrop sqp_hpipm]
"""

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import casadi as ca
import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SCENARIOS = {
    "sim1": os.path.join(ROOT, "scenarios", "paper_sim1.yaml"),
    "corridor": os.path.join(ROOT, "scenarios", "paper_corridor.yaml"),
}
SOLVERS = ("ipopt", "fatrop", "sqp_hpipm")
STALL_WINDOW_S = 5.0
STALL_PROGRESS_M = 0.01


def wrap(a):
    """Angle wrapped to [-pi, pi]."""
    return math.atan2(math.sin(a), math.cos(a))


def body_twist(r, k, w):
    """Mecanum forward kinematics, wheel order FL, FR, RL, RR (mecanum_base::kinematics)."""
    vx = r / 4.0 * (w[0] + w[1] + w[2] + w[3])
    vy = r / 4.0 * (-w[0] + w[1] + w[2] - w[3])
    wz = r / (4.0 * k) * (-w[0] + w[1] - w[2] + w[3])
    return vx, vy, wz


def world_rate(th, vx, vy, wz, cos=math.cos, sin=math.sin):
    return cos(th) * vx - sin(th) * vy, sin(th) * vx + cos(th) * vy, wz


def circles_of(sc):
    return list(sc.get("obstacles") or []) + list(sc.get("wall_circles") or [])


def solver_options(solver, equality):
    """nlpsol plugin name and options of each compared solver."""
    if solver == "ipopt":
        return "ipopt", {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "record_time": True}
    if solver == "fatrop":
        return "fatrop", {
            "structure_detection": "auto",
            "equality": equality,
            "fatrop": {"tol": 1e-5, "print_level": 0},
            "print_time": False,
            "record_time": True,
        }
    if solver == "sqp_hpipm":
        return "sqpmethod", {
            "qpsol": "hpipm",
            "qpsol_options": {"inf": 1e4, "error_on_fail": False, "hpipm": {"warm_start": 0}},
            "convexify_strategy": "eigen-clip",
            "print_header": False,
            "print_iteration": False,
            "print_status": False,
            "print_time": False,
            "record_time": True,
            "error_on_fail": False,
        }
    raise SystemExit(f"unknown solver {solver!r} (allowed: {', '.join(SOLVERS)})")


class CasadiNmpc:
    """The OCP as an nlpsol built once; `solve(x0)` re-solves with a shifted warm start."""

    def __init__(self, sc, n, solver):
        rb, ct = sc["robot"], sc["controller"]
        self.n = n
        self.dt = float(ct["dt"])
        self.q = np.array(ct["Q"], dtype=float)
        self.r = np.array(ct["R"], dtype=float)
        self.p = np.array(ct["P"], dtype=float)
        self.goal = np.array(sc["goal"], dtype=float)
        wr, k = float(rb["r"]), float(rb["lx"]) + float(rb["ly"])
        circles = circles_of(sc)
        rr = float(rb["radius"])
        umin, umax = float(rb["u_min"]), float(rb["u_max"])
        v = wr * max(abs(umin), abs(umax))
        step, arc = v * self.dt, 0.5 * v * v / (4.0 * k) * self.dt**2

        def keep_out(cr):
            d = rr + float(cr)
            return math.sqrt(d * d + 0.25 * step * step) + arc

        # x_0 = the measured state: a constraint row for hpipm (equal bounds slow its IPM down),
        # equal bounds for fatrop (its structure detection takes an identity row on x_0 for a
        # dynamics gap) and IPOPT.
        self.x0_constraint = solver == "sqp_hpipm"
        x0 = ca.SX.sym("x0", 3)
        X = [ca.SX.sym(f"x{i}", 3) for i in range(n + 1)]
        U = [ca.SX.sym(f"u{i}", 4) for i in range(n)]
        goal = ca.DM(self.goal)

        def err(xk):
            d = xk - goal
            return ca.vertcat(d[0], d[1], ca.atan2(ca.sin(d[2]), ca.cos(d[2])))

        g, lbg, ubg, eq = [], [], [], []

        def add(expr, lo, hi):
            g.append(expr)
            size = expr.shape[0]
            lbg.extend([lo] * size)
            ubg.extend([hi] * size)
            eq.extend([lo == hi] * size)

        def obstacle_rows(xk):
            for cx, cy, cr in circles:
                add((xk[0] - cx) ** 2 + (xk[1] - cy) ** 2, keep_out(cr) ** 2, ca.inf)

        cost = 0
        w = []
        for i in range(n):
            xk, uk = X[i], U[i]
            w += [xk, uk]
            e = err(xk)
            cost += ca.dot(self.q * e, e) + ca.dot(self.r * uk, uk)
            vx, vy, wz = body_twist(wr, k, [uk[j] for j in range(4)])
            f = ca.vertcat(*world_rate(xk[2], vx, vy, wz, cos=ca.cos, sin=ca.sin))
            add(X[i + 1] - (xk + self.dt * f), 0.0, 0.0)
            if i == 0 and self.x0_constraint:
                add(xk - x0, 0.0, 0.0)
            if i > 0:
                obstacle_rows(xk)
        w.append(X[n])
        obstacle_rows(X[n])
        e = err(X[n])
        cost += ca.dot(self.p * e, e)
        # Bounds: x_0 fixed to the measured state (set per solve), inputs boxed, states free.
        self.lbw = np.array(([-np.inf] * 3 + [umin] * 4) * n + [-np.inf] * 3)
        self.ubw = np.array(([np.inf] * 3 + [umax] * 4) * n + [np.inf] * 3)

        nlp = {"x": ca.vertcat(*w), "p": x0, "f": cost, "g": ca.vertcat(*g)}
        plugin, opts = solver_options(solver, eq)
        self.solver = ca.nlpsol("nmpc", plugin, nlp, opts)
        self.lbg, self.ubg = lbg, ubg
        self.guess = None
        self.n_circles = len(circles)

    def solve(self, x0):
        n = self.n
        if self.guess is None:
            self.guess = np.concatenate([np.concatenate([x0, np.zeros(4)])] * n + [np.asarray(x0, float)])
        if not self.x0_constraint:
            self.lbw[:3] = x0
            self.ubw[:3] = x0
        sol = self.solver(x0=self.guess, p=x0, lbx=self.lbw, ubx=self.ubw, lbg=self.lbg, ubg=self.ubg)
        st = self.solver.stats()
        z = np.asarray(sol["x"]).ravel()
        stages = z[: 7 * n].reshape(n, 7)
        us = stages[:, 3:]
        xs = np.vstack([stages[:, :3], z[7 * n :].reshape(1, 3)])
        # Shift by one step, repeating the last state and input.
        xs_s = np.vstack([xs[1:], xs[-1:]])
        us_s = np.vstack([us[1:], us[-1:]])
        self.guess = np.concatenate([np.hstack([xs_s[:-1], us_s]).ravel(), xs_s[-1]])
        return us[0].copy(), st["t_wall_total"] * 1e3, st["return_status"]


def run_casadi(sc, n, solver, label, max_time):
    rb, ct = sc["robot"], sc["controller"]
    dt = float(ct["dt"])
    wr, k = float(rb["r"]), float(rb["lx"]) + float(rb["ly"])
    q, r = np.array(ct["Q"], float), np.array(ct["R"], float)
    goal = np.array(sc["goal"], float)
    tol = sc["tolerance"]
    max_steps = int(math.floor(max_time / dt + 1e-9))
    window = int(round(STALL_WINDOW_S / dt))
    circles = circles_of(sc)
    rr = float(rb["radius"])
    t_build = time.perf_counter()
    mpc = CasadiNmpc(sc, n, solver)
    t_build = time.perf_counter() - t_build
    x = np.array(sc["start"], float)
    solve_ms, statuses, cost = [], {}, 0.0
    best, best_hist = math.inf, []
    reached = stalled = False
    steps = 0

    def clearance(x):
        return min((math.hypot(x[0] - c[0], x[1] - c[1]) - rr - c[2] for c in circles), default=math.inf)

    min_clear = clearance(x)
    while True:
        e = x - goal
        e[2] = wrap(e[2])
        dpos = math.hypot(e[0], e[1])
        if dpos <= tol["xy"] and abs(e[2]) <= tol["yaw"]:
            reached = True
            break
        best = min(best, dpos + abs(e[2]))
        best_hist.append(best)
        if len(best_hist) > window and best_hist[-1 - window] - best_hist[-1] < STALL_PROGRESS_M:
            stalled = True
            break
        if steps >= max_steps:
            break
        u, ms, status = mpc.solve(x)
        solve_ms.append(ms)
        statuses[status] = statuses.get(status, 0) + 1
        cost += float(np.dot(q * e, e) + np.dot(r * u, u))
        vx, vy, wz = body_twist(wr, k, u)
        x = x + dt * np.array(world_rate(x[2], vx, vy, wz))
        min_clear = min(min_clear, clearance(x))
        steps += 1
        if steps % 25 == 0:
            print(f"  [{label} {solver}] step {steps} t={steps * dt:.1f}s  median {statistics.median(solve_ms):.2f} ms",
                  file=sys.stderr, flush=True)
    e = x - goal
    e[2] = wrap(e[2])
    return {
        "reached": reached,
        "stalled": stalled,
        "steps": steps,
        "time_to_goal_s": steps * dt if reached else None,
        "final_position_error_m": math.hypot(e[0], e[1]),
        "min_clearance_m": min_clear if circles else None,
        "closed_loop_cost": cost,
        "solve_ms": quantiles(solve_ms),
        "status": statuses,
        "build_s": t_build,
        "circles": mpc.n_circles,
    }


def quantiles(v):
    if not v:
        return {"median": float("nan"), "p95": float("nan"), "max": float("nan")}
    s = sorted(v)
    return {"median": statistics.median(s), "p95": s[min(len(s) - 1, math.ceil(0.95 * len(s)) - 1)], "max": s[-1]}


def run_ours(omninav, path, n, max_time):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "sim.json")
        cmd = [omninav, "sim", "--scenario", path, "--horizon", str(n), "--json", out]
        if max_time is not None:
            cmd += ["--max-time", str(max_time)]
        proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if proc.returncode not in (0, 1):
            raise SystemExit(f"omninav sim failed ({proc.returncode}): {proc.stderr}")
        with open(out) as f:
            return json.load(f)["summary"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--omninav", default=os.path.join(ROOT, "target", "release", "omninav"))
    ap.add_argument("--runs", nargs="+", default=["sim1:20", "corridor:35:12"],
                    help="scenario:horizon[:max_time_s] (scenario in %s)" % sorted(SCENARIOS))
    ap.add_argument("--solvers", nargs="+", default=list(SOLVERS), choices=SOLVERS)
    ap.add_argument("--json", help="write all results to this file")
    ap.add_argument("--casadi-only", action="store_true", help="skip omninav (no ratios)")
    args = ap.parse_args()
    print(f"casadi {ca.__version__}, numpy {np.__version__}, python {sys.version.split()[0]}")
    rows = []
    for spec in args.runs:
        parts = spec.split(":")
        name, n = parts[0], int(parts[1])
        with open(SCENARIOS[name]) as f:
            sc = yaml.safe_load(f)
        max_time = float(parts[2]) if len(parts) > 2 else None
        horizon_s = max_time if max_time is not None else float(sc["max_time"])
        label = f"{name} N={n}" + (f" first {parts[2]} s" if max_time is not None else "")
        row = {"run": label, "solvers": {}}
        for solver in args.solvers:
            row["solvers"][solver] = run_casadi(sc, n, solver, label, horizon_s)
        row["ours"] = None if args.casadi_only else run_ours(args.omninav, SCENARIOS[name], n, max_time)
        rows.append(row)

    print()
    hdr = (f"{'run':<24} {'solver':<10} {'reached':>7} {'stalled':>7} {'steps':>5} {'t_goal_s':>8} "
           f"{'cost':>10} {'min_clear':>9} {'med_ms':>8} {'p95_ms':>8} {'max_ms':>8}")
    print(hdr)
    print("-" * len(hdr))
    for row in rows:
        entries = list(row["solvers"].items()) + ([("omninav", row["ours"])] if row["ours"] else [])
        for who, s in entries:
            tg = "-" if s["time_to_goal_s"] is None else f"{s['time_to_goal_s']:.1f}"
            mc = "-" if s["min_clearance_m"] is None else f"{s['min_clearance_m']:.4f}"
            print(f"{row['run']:<24} {who:<10} {str(s['reached']):>7} {str(s['stalled']):>7} {s['steps']:>5} "
                  f"{tg:>8} {s['closed_loop_cost']:>10.1f} {mc:>9} {s['solve_ms']['median']:>8.3f} "
                  f"{s['solve_ms']['p95']:>8.3f} {s['solve_ms']['max']:>8.3f}")
        for who, s in row["solvers"].items():
            print(f"{'':<24} {who} statuses: {s['status']}, {s['circles']} circles")
    print()
    for row in rows:
        us = row["ours"]
        if us is None:
            continue
        row["ratios"] = {}
        for who, s in row["solvers"].items():
            speed = s["solve_ms"]["median"] / us["solve_ms"]["median"]
            cost = us["closed_loop_cost"] / s["closed_loop_cost"] if s["closed_loop_cost"] > 0 else float("nan")
            row["ratios"][who] = {"median_time_solver_over_ours": speed, "cost_ours_over_solver": cost}
            print(f"{row['run']:<24} median solve time {who:<9} / ours = {speed:7.1f}x   "
                  f"closed-loop cost ours / {who:<9} = {cost:.5f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)


if __name__ == "__main__":
    main()
