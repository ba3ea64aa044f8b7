#!/usr/bin/env python3
"""CasADi + IPOPT on the identical OCP, in closed loop, side by side with `omninav sim --json`.

The paper (Bernardo et al., Robotics 2023, 12, 170) solved its NMPC with CasADi + IPOPT. This
script builds that OCP once (multiple shooting, forward Euler, state [x, y, theta] in the world
frame, input the 4 wheel speeds in rad/s with box limits, stage cost e'Qe + u'Ru with the yaw
error wrapped by atan2(sin, cos), terminal cost e_N'Pe_N, one circle constraint
(x-xo)^2 + (y-yo)^2 >= (rr+ro)^2 per predicted state k = 1..N and per circle, obstacles AND
wall_circles, none dropped), re-solves it every control step with the new initial state as a
parameter and the previous solution shifted by one step as the initial guess, and integrates the
same Euler model as the plant. It then runs `omninav sim --json` on the same scenarios and prints
the ratios: median solve time IPOPT / ours and closed-loop cost ours / IPOPT.

Closed-loop rules, identical to `omninav sim` (src/cli/sim.rs):
- at each step with state x_k: stop if reached (|p - p_goal| <= tolerance.xy and |yaw error| <=
  tolerance.yaw); otherwise solve, apply u_k = first input, incur l(x_k, u_k) = e_k'Q e_k +
  u_k'R u_k (closed_loop_cost is the sum of these), x_{k+1} = x_k + dt f(x_k, u_k);
- stalled: d = |p - p_goal| + |yaw error| (m + rad); the best d so far has not dropped by 1 cm
  over the last 5 s of simulated time. The run stops when reached, stalled, or at max_time.

Solve time is IPOPT's own wall time (`stats()['t_wall_total']`, the nlpsol call: IPOPT plus
CasADi's function evaluations), the problem being built once, outside the loop.

Usage: bench/run.sh (creates the venv, builds omninav in release, runs this).
       python casadi_compare.py --omninav target/release/omninav [--runs sim1:20 corridor:35 ...]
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


class IpoptNmpc:
    """The OCP as an nlpsol built once; `solve(x0)` re-solves with a shifted warm start."""

    def __init__(self, sc, n):
        rb, ct = sc["robot"], sc["controller"]
        self.n = n
        self.dt = float(ct["dt"])
        self.q = np.array(ct["Q"], dtype=float)
        self.r = np.array(ct["R"], dtype=float)
        self.p = np.array(ct["P"], dtype=float)
        self.goal = np.array(sc["goal"], dtype=float)
        wr, k = float(rb["r"]), float(rb["lx"]) + float(rb["ly"])
        circles = list(sc.get("obstacles") or []) + list(sc.get("wall_circles") or [])
        rr = float(rb["radius"])

        X = ca.SX.sym("X", 3, n + 1)
        U = ca.SX.sym("U", 4, n)
        x0 = ca.SX.sym("x0", 3)
        g, lbg, ubg = [], [], []
        cost = 0
        goal = ca.DM(self.goal)

        def err(xk):
            d = xk - goal
            return ca.vertcat(d[0], d[1], ca.atan2(ca.sin(d[2]), ca.cos(d[2])))

        g.append(X[:, 0] - x0)
        lbg += [0.0] * 3
        ubg += [0.0] * 3
        for i in range(n):
            xk, uk = X[:, i], U[:, i]
            e = err(xk)
            cost += ca.dot(self.q * e, e) + ca.dot(self.r * uk, uk)
            vx, vy, wz = body_twist(wr, k, [uk[j] for j in range(4)])
            f = ca.vertcat(*world_rate(xk[2], vx, vy, wz, cos=ca.cos, sin=ca.sin))
            g.append(X[:, i + 1] - (xk + self.dt * f))
            lbg += [0.0] * 3
            ubg += [0.0] * 3
        e = err(X[:, n])
        cost += ca.dot(self.p * e, e)
        for i in range(1, n + 1):
            for cx, cy, cr in circles:
                g.append((X[0, i] - cx) ** 2 + (X[1, i] - cy) ** 2)
                lbg.append((rr + float(cr)) ** 2)
                ubg.append(ca.inf)

        self.nx = 3 * (n + 1)
        w = ca.vertcat(ca.reshape(X, -1, 1), ca.reshape(U, -1, 1))
        nlp = {"x": w, "p": x0, "f": cost, "g": ca.vertcat(*g)}
        opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "record_time": True}
        self.solver = ca.nlpsol("nmpc", "ipopt", nlp, opts)
        self.lbg, self.ubg = lbg, ubg
        self.lbx = [-ca.inf] * self.nx + [float(rb["u_min"])] * (4 * n)
        self.ubx = [ca.inf] * self.nx + [float(rb["u_max"])] * (4 * n)
        self.guess = None
        self.n_circles = len(circles)

    def solve(self, x0):
        n = self.n
        if self.guess is None:
            xs = np.tile(np.asarray(x0, dtype=float), n + 1)
            self.guess = np.concatenate([xs, np.zeros(4 * n)])
        sol = self.solver(x0=self.guess, p=x0, lbx=self.lbx, ubx=self.ubx, lbg=self.lbg, ubg=self.ubg)
        st = self.solver.stats()
        w = np.asarray(sol["x"]).ravel()
        xs = w[: self.nx].reshape(n + 1, 3)  # column-major reshape of X (3 x n+1) = rows are states
        us = w[self.nx :].reshape(n, 4)
        # Shift by one step, repeating the last state and input.
        xs_s = np.vstack([xs[1:], xs[-1:]])
        us_s = np.vstack([us[1:], us[-1:]])
        self.guess = np.concatenate([xs_s.ravel(), us_s.ravel()])
        return us[0].copy(), st["t_wall_total"] * 1e3, st["return_status"], st.get("iter_count", -1)


def run_ipopt(sc, n, label):
    rb, ct = sc["robot"], sc["controller"]
    dt = float(ct["dt"])
    wr, k = float(rb["r"]), float(rb["lx"]) + float(rb["ly"])
    q, r = np.array(ct["Q"], float), np.array(ct["R"], float)
    goal = np.array(sc["goal"], float)
    tol = sc["tolerance"]
    max_steps = int(math.floor(float(sc["max_time"]) / dt + 1e-9))
    window = int(round(STALL_WINDOW_S / dt))
    t_build = time.perf_counter()
    mpc = IpoptNmpc(sc, n)
    t_build = time.perf_counter() - t_build
    x = np.array(sc["start"], float)
    solve_ms, statuses, cost = [], {}, 0.0
    best, best_hist = math.inf, []
    reached = stalled = False
    steps = 0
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
        u, ms, status, _iters = mpc.solve(x)
        solve_ms.append(ms)
        statuses[status] = statuses.get(status, 0) + 1
        cost += float(np.dot(q * e, e) + np.dot(r * u, u))
        vx, vy, wz = body_twist(wr, k, u)
        x = x + dt * np.array(world_rate(x[2], vx, vy, wz))
        steps += 1
        if steps % 25 == 0:
            print(f"  [{label} ipopt] step {steps} t={steps * dt:.1f}s  median {statistics.median(solve_ms):.2f} ms",
                  file=sys.stderr, flush=True)
    e = x - goal
    e[2] = wrap(e[2])
    return {
        "reached": reached,
        "stalled": stalled,
        "steps": steps,
        "time_to_goal_s": steps * dt if reached else None,
        "final_position_error_m": math.hypot(e[0], e[1]),
        "closed_loop_cost": cost,
        "solve_ms": quantiles(solve_ms),
        "ipopt_status": statuses,
        "build_s": t_build,
        "circles": mpc.n_circles,
    }


def quantiles(v):
    if not v:
        return {"median": float("nan"), "p95": float("nan"), "max": float("nan")}
    s = sorted(v)
    return {"median": statistics.median(s), "p95": s[min(len(s) - 1, math.ceil(0.95 * len(s)) - 1)], "max": s[-1]}


def run_ours(omninav, path, n):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "sim.json")
        proc = subprocess.run([omninav, "sim", "--scenario", path, "--horizon", str(n), "--json", out],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if proc.returncode not in (0, 1):
            raise SystemExit(f"omninav sim failed ({proc.returncode}): {proc.stderr}")
        with open(out) as f:
            return json.load(f)["summary"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--omninav", default=os.path.join(ROOT, "target", "release", "omninav"))
    ap.add_argument("--runs", nargs="+", default=["sim1:20", "corridor:35"],
                    help="scenario:horizon pairs (scenario in %s)" % sorted(SCENARIOS))
    ap.add_argument("--json", help="write all results to this file")
    ap.add_argument("--ipopt-only", action="store_true", help="skip omninav (no ratios)")
    args = ap.parse_args()
    print(f"casadi {ca.__version__}, numpy {np.__version__}, python {sys.version.split()[0]}")
    rows = []
    for spec in args.runs:
        name, n = spec.split(":")
        n = int(n)
        with open(SCENARIOS[name]) as f:
            sc = yaml.safe_load(f)
        ip = run_ipopt(sc, n, f"{name} N={n}")
        ours = None if args.ipopt_only else run_ours(args.omninav, SCENARIOS[name], n)
        rows.append({"run": f"{name} N={n}", "ipopt": ip, "ours": ours})

    print()
    hdr = (f"{'run':<16} {'solver':<7} {'reached':>7} {'stalled':>7} {'steps':>5} {'t_goal_s':>8} "
           f"{'cost':>10} {'med_ms':>8} {'p95_ms':>8} {'max_ms':>8}")
    print(hdr)
    print("-" * len(hdr))
    for row in rows:
        for who in ("ipopt", "ours"):
            s = row[who]
            if s is None:
                continue
            tg = "-" if s["time_to_goal_s"] is None else f"{s['time_to_goal_s']:.1f}"
            print(f"{row['run']:<16} {who:<7} {str(s['reached']):>7} {str(s['stalled']):>7} {s['steps']:>5} "
                  f"{tg:>8} {s['closed_loop_cost']:>10.1f} {s['solve_ms']['median']:>8.3f} "
                  f"{s['solve_ms']['p95']:>8.3f} {s['solve_ms']['max']:>8.3f}")
        print(f"{'':<16} IPOPT statuses: {row['ipopt']['ipopt_status']}, {row['ipopt']['circles']} circles")
    print()
    for row in rows:
        ip, us = row["ipopt"], row["ours"]
        if us is None:
            continue
        speed = ip["solve_ms"]["median"] / us["solve_ms"]["median"]
        cost = us["closed_loop_cost"] / ip["closed_loop_cost"] if ip["closed_loop_cost"] > 0 else float("nan")
        row["speedup_median"] = speed
        row["cost_ratio_ours_over_ipopt"] = cost
        print(f"{row['run']:<16} median solve time IPOPT / ours = {speed:6.1f}x   "
              f"closed-loop cost ours / IPOPT = {cost:.5f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)


if __name__ == "__main__":
    main()
