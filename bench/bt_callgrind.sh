#!/bin/bash
# Instruction counts of bt_runtime per tick and per load on each bench tree, under
# `valgrind --tool=callgrind` (reproducible on a loaded machine, unlike times: use it to decide
# whether a change helps; bench/bt_compare.sh gives the reported ratios).
#
#   bench/bt_callgrind.sh [--ticks N] [--loads N] [--keep DIR] [tree.xml ...]
#
# Runs examples/btperf once per tree with a shrunken protocol (N loads, 1,006 + N ticks) and
# prints the inclusive instructions of `Tree::tick_once` and `Factory::create_tree_from_text`
# divided by their number of calls. --keep DIR leaves the callgrind.<tree>.out files there
# (read them with `callgrind_annotate --inclusive=yes`).
set -euo pipefail
cd "$(dirname "$0")/.."
TICKS=500
LOADS=5
KEEP=""
TREES=()
while [ $# -gt 0 ]; do
  case "$1" in
    --ticks) TICKS="$2"; shift 2 ;;
    --loads) LOADS="$2"; shift 2 ;;
    --keep) KEEP="$2"; shift 2 ;;
    -h|--help) sed -n 2,10p "$0"; exit 0 ;;
    *) TREES+=("$1"); shift ;;
  esac
done
[ ${#TREES[@]} -eq 0 ] && TREES=(bench/bt_trees/wide_mixed.xml bench/bt_trees/deep_decorators.xml \
  bench/bt_trees/scripts.xml bench/bt_trees/nav2_navigate.xml)
command -v valgrind >/dev/null || { echo "valgrind is not installed" >&2; exit 2; }
cargo build --release -q -p bt_runtime --example btperf
TARGET=${CARGO_TARGET_DIR:-target}
OURS="$TARGET/release/examples/btperf"
DIR=${KEEP:-$(mktemp -d)}
mkdir -p "$DIR"
[ -z "$KEEP" ] && trap 'rm -rf "$DIR"' EXIT
printf '| tree | Ir per tick | Ir per load |\n|---|---|---|\n'
for t in "${TREES[@]}"; do
  name=$(basename "$t" .xml)
  out="$DIR/callgrind.$name.out"
  valgrind --tool=callgrind --callgrind-out-file="$out" "$OURS" --loads "$LOADS" --reps 1 \
    --ticks "$TICKS" 0 "$t" > /dev/null 2> "$DIR/valgrind.$name.log"
  # btperf ticks 1 + 5 (visits) + 1,000 (warm-up) + TICKS times and loads 1 (node count) +
  # 3 (warm-up) + LOADS + 2 (visit and tick trees) times.
  callgrind_annotate --inclusive=yes "$out" 2>/dev/null | python3 -c '
import re, sys
ticks, loads = 1006 + int(sys.argv[1]), 6 + int(sys.argv[2])
tick = load = None
for line in sys.stdin:
    m = re.match(r"\s*([\d,]+) \(\s*[\d.]+%\)\s+(\S+)", line)
    if not m:
        continue
    ir, fn = int(m.group(1).replace(",", "")), m.group(2)
    if tick is None and fn.endswith("Tree::tick_once"):
        tick = ir
    if load is None and fn.endswith("Factory::create_tree_from_text"):
        load = ir
fmt = lambda v, n: "-" if v is None else f"{v / n:,.0f}"
print(f"| {sys.argv[3]} | {fmt(tick, ticks)} | {fmt(load, loads)} |")
' "$TICKS" "$LOADS" "$name"
done
