#!/usr/bin/env bash
# CasADi (IPOPT, fatrop, sqpmethod + hpipm) vs `omninav sim` on the identical OCP: creates
# bench/.venv with pinned packages, builds omninav in release, and prints every ratio (median
# solve time, closed-loop cost).
# Usage: bench/run.sh [casadi_compare.py options, e.g. --runs sim1:20 corridor:35:12 --json out/cmp.json]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
py="${PYTHON:-python3.11}"
venv="$here/.venv"
if [ ! -x "$venv/bin/python" ]; then
    "$py" -m venv "$venv"
fi
# Pinned: the versions the figures in the notes were measured with.
"$venv/bin/pip" install --quiet --disable-pip-version-check casadi==3.8.2 numpy==2.2.6 pyyaml==6.0.2
(cd "$root" && cargo build --release -p omninav --quiet)
target="${CARGO_TARGET_DIR:-$root/target}"
exec "$venv/bin/python" "$here/casadi_compare.py" --omninav "$target/release/omninav" "$@"
