#!/usr/bin/env bash
# .ci/core_deps.sh: the cores build without DDS (ARCHITECTURE.md, "Invariants"). For each core
# crate, the normal dependency tree with --no-default-features must not contain ros2-client,
# rustdds or tokio. Prints each tree's offending lines and exits 1 when any is found.
set -euo pipefail
cd "$(dirname "$0")/.."
status=0
for crate in mecanum_base obstacle_layer nmpc_controller bt_runtime; do
  tree=$(cargo tree -e normal --no-default-features -p "$crate" --prefix none --format '{p}')
  bad=$(printf '%s\n' "$tree" | grep -E '^(ros2-client|rustdds|tokio) ' | sort -u || true)
  if [ -n "$bad" ]; then
    echo "FAIL $crate --no-default-features depends on DDS:"
    printf '  %s\n' "$bad"
    status=1
  else
    echo "ok   $crate --no-default-features: no ros2-client, rustdds or tokio"
  fi
done
exit $status
