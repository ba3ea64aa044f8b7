#!/usr/bin/env python3
"""Prints the table of bench/bt_compare.sh from the JSON lines both harnesses print: per tree,
median thread-CPU time per tick and per load of each engine (over all repetitions of all
processes), allocations per tick / per load, and the ratios BT.CPP / bt_runtime."""

import json
import statistics
import sys
from collections import defaultdict


def main(path):
    data = defaultdict(list)  # (engine, tree, kind) -> values
    trees = []
    for line in open(path):
        line = line.strip()
        if not line.startswith("{"):
            continue
        r = json.loads(line)
        key = (r["engine"], r["tree"], r["kind"])
        v = r["value"]
        data[key].extend(v if isinstance(v, list) else [v])
        if r["tree"] not in trees:
            trees.append(r["tree"])

    def med(engine, tree, kind):
        v = data.get((engine, tree, kind))
        return statistics.median(v) if v else None

    def fmt_us(ns):
        return "-" if ns is None else f"{ns / 1000:.2f} us" if ns < 1e6 else f"{ns / 1e6:.3f} ms"

    def ratio(a, b):
        return "-" if a is None or b is None or b == 0 else f"{a / b:.1f}x"

    def num(x):
        return "-" if x is None else f"{x:.0f}"

    print("| tree | nodes | BT.CPP per tick | bt_runtime | tick ratio | allocs/tick C++ / ours "
          "| load C++ / ours | load ratio | allocs/load C++ / ours |")
    print("|---|---|---|---|---|---|---|---|---|")
    bad = False
    for t in trees:
        ct, rt = med("btcpp", t, "tick_cpu_ns"), med("bt_runtime", t, "tick_cpu_ns")
        cl, rl = med("btcpp", t, "load_cpu_ns"), med("bt_runtime", t, "load_cpu_ns")
        nodes = med("bt_runtime", t, "node_count")
        for e in ("btcpp", "bt_runtime"):
            if (med(e, t, "non_success_ticks") or 0) > 0:
                bad = True
                print(f"warning: {e} had non-SUCCESS ticks on {t}", file=sys.stderr)
        print(f"| {t} | {num(nodes)} | {fmt_us(ct)} | {fmt_us(rt)} | {ratio(ct, rt)} | "
              f"{num(med('btcpp', t, 'allocs_per_tick'))} / {num(med('bt_runtime', t, 'allocs_per_tick'))} | "
              f"{fmt_us(cl)} / {fmt_us(rl)} | {ratio(cl, rl)} | "
              f"{num(med('btcpp', t, 'allocs_per_load'))} / {num(med('bt_runtime', t, 'allocs_per_load'))} |")
    print("\nthread-CPU medians; ratio = BT.CPP / bt_runtime (> 1: bt_runtime faster)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
