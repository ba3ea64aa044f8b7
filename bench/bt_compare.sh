#!/bin/bash
# Side-by-side BT speed comparison (issue 13): bt_runtime's examples/btperf.rs against
# BehaviorTree.CPP's harness (shared/bt-bench/btperf.cpp), same XML, same protocol (fresh
# factory per load, 3 + 50 loads; 1,000 warm-up ticks then 20 x 10,000 tickOnce, interleaved
# across trees; thread-CPU medians), processes alternating, and prints the ratios.
#
#   bench/bt_compare.sh [--btcpp DIR] [--procs N] [--out FILE.jsonl] [tree.xml ...]
#
# DIR holds the C++ harness binaries btperf_time and btperf_allocs (built by
# shared/bt-bench/build_cpp.sh); without it only bt_runtime is measured. Trees default to
# bench/bt_trees/*.xml (see make_trees.py there). N (default 3) processes of each engine.
set -euo pipefail
cd "$(dirname "$0")/.."
BTCPP=""
PROCS=3
OUT=""
TREES=()
while [ $# -gt 0 ]; do
  case "$1" in
    --btcpp) BTCPP="$2"; shift 2 ;;
    --procs) PROCS="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    -h|--help) sed -n 2,11p "$0"; exit 0 ;;
    *) TREES+=("$1"); shift ;;
  esac
done
[ ${#TREES[@]} -eq 0 ] && TREES=(bench/bt_trees/wide_mixed.xml bench/bt_trees/deep_decorators.xml \
  bench/bt_trees/scripts.xml bench/bt_trees/nav2_navigate.xml)
if [ -n "$BTCPP" ]; then
  for b in btperf_time btperf_allocs; do
    [ -x "$BTCPP/$b" ] || { echo "no executable $BTCPP/$b (build it with shared/bt-bench/build_cpp.sh)" >&2; exit 2; }
  done
fi
cargo build --release -q -p bt_runtime --example btperf
TARGET=${CARGO_TARGET_DIR:-target}
OURS="$TARGET/release/examples/btperf"
RAW=$(mktemp)
trap 'rm -f "$RAW"' EXIT
for p in $(seq 0 $((PROCS - 1))); do
  echo "process $((p + 1))/$PROCS ..." >&2
  if [ -n "$BTCPP" ]; then "$BTCPP/btperf_time" "$p" "${TREES[@]}" >> "$RAW"; fi
  "$OURS" "$p" "${TREES[@]}" >> "$RAW"
done
if [ -n "$BTCPP" ]; then "$BTCPP/btperf_allocs" 0 "${TREES[@]}" >> "$RAW"; fi
"$OURS" --allocs 0 "${TREES[@]}" >> "$RAW"
[ -n "$OUT" ] && cp "$RAW" "$OUT"
python3 bench/bt_compare_report.py "$RAW"
