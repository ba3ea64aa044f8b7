#!/usr/bin/env bash
# .ci/colcon.sh: builds omninav the ROS 2 way and checks the result as a ROS 2 user would use it.
#  1. installs the pinned colcon tools (colcon-ros-cargo, cargo-ament-build, ...) into a venv;
#  2. colcon-builds omninav_msgs, the four ament_cargo node packages and omninav_bringup in a
#     scratch workspace whose src/ symlinks to this checkout; Cargo reuses this checkout's
#     target dir (debug profile, as `cargo test` builds it), so nothing is compiled twice;
#  3. checks the install space (executables under lib/<pkg>/, share/ files, ament index markers,
#     the omninav_msgs Python types) and the launch file (.ci/launch_check.py);
#  4. with the ROS 2 peer's environment, starts each executable as `ros2 run` resolves it, with
#     `--ros-args -r __ns:=/robot1 --params-file <installed params>`, on a private domain, and
#     checks from rclpy that it is up under that namespace with those parameters
#     (.ci/ros2_run_check.py), with this checkout hidden (a private mount namespace) so nothing
#     may be read from the source tree.
# Ends with `N passed, N failed`; exit 1 on failure. Env: OMNINAV_PEER_DIR, OMNINAV_PEER_VENV
# (as .ci/run sets them), OMNINAV_COLCON_VENV (tools venv, default .venv-colcon), CARGO_TARGET_DIR.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
start=$(date +%s)
peer_dir=${OMNINAV_PEER_DIR:-$root/../shared/ros-peer}
peer_venv=${OMNINAV_PEER_VENV:-$root/.venv-ros}
tools=${OMNINAV_COLCON_VENV:-$root/.venv-colcon}
target=${CARGO_TARGET_DIR:-$root/target}
passed=0
failed=0
ok() { echo "ok   $*"; passed=$((passed + 1)); }
fail() { echo "FAIL $*"; failed=$((failed + 1)); }
finish() {
  echo "colcon step: $(( $(date +%s) - start )) s"
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
  exit
}

if [ ! -x "$peer_venv/bin/python" ] || [ ! -f "$peer_dir/env.sh" ]; then
  if [ -z "${OMNINAV_REQUIRE_PEER:-}" ]; then
    echo "skipped: no ROS 2 peer (venv $peer_venv, dir $peer_dir); OMNINAV_REQUIRE_PEER is not set"
    exit 0
  fi
  fail "no ROS 2 peer (venv $peer_venv, dir $peer_dir): run $peer_dir/setup.sh $peer_venv"
  finish
fi

echo "== colcon tools ($tools)"
if [ ! -x "$tools/bin/python" ]; then
  python3 -m venv "$tools" 2>/dev/null || "$peer_venv/bin/python" -m venv "$tools"
fi
"$tools/bin/pip" install -q --disable-pip-version-check -r "$root/.ci/colcon-requirements.txt"
export PATH="$tools/bin:$PATH"
if ! cargo ament-build --help >/dev/null 2>&1; then
  cargo install --locked cargo-ament-build --version 0.1.11
fi

ws=$(mktemp -d "${TMPDIR:-/tmp}/omninav_colcon.XXXXXX")
trap 'rm -rf "$ws"' EXIT
pkgs="omninav_msgs mecanum_base obstacle_layer nmpc_controller behavior_trees omninav_bringup"
mkdir -p "$ws/src" "$ws/build"
mkdir -p "$target"
for p in $pkgs; do
  ln -s "$root/$p" "$ws/src/$p"
  # colcon-ros-cargo gives each package --target-dir build/<pkg>: point them all at one target dir.
  case $p in omninav_msgs|omninav_bringup) ;; *) ln -s "$target" "$ws/build/$p" ;; esac
done

echo "== colcon build (scratch workspace $ws)"
(
  set +u
  # shellcheck disable=SC1091
  source "$peer_dir/env.sh" "$peer_venv" >/dev/null
  cd "$ws"
  # --features node: cargo-ament-build installs a binary with required-features only when the
  # features are named on its command line (it does not know the crates' default features).
  # The cmake args are for the PyPI ROS wheels only (their exported include paths are those of
  # the machine they were built on; see ros_node/tests/ros_peer/pypi_wheel_includes.cmake).
  colcon --log-base "$ws/log" build --base-paths src --executor sequential \
    --event-handlers console_cohesion+ \
    --cargo-args --features node \
    --cmake-args -DBUILD_TESTING=OFF -DPython3_EXECUTABLE="$peer_venv/bin/python3" \
    -DCMAKE_PROJECT_INCLUDE="$root/ros_node/tests/ros_peer/pypi_wheel_includes.cmake" \
    > "$ws/colcon_build.log" 2>&1
) && ok "colcon build of $pkgs ($(( $(date +%s) - start )) s so far)" || {
  tail -60 "$ws/colcon_build.log"
  fail "colcon build"
  finish
}
grep -E "^(Finished <<<|Summary)" "$ws/colcon_build.log" || true

echo "== install space"
inst=$ws/install
for p in $pkgs; do
  [ -f "$inst/$p/share/ament_index/resource_index/packages/$p" ] && ok "ament index marker of $p" || fail "no ament index marker of $p"
  [ -f "$inst/$p/share/$p/package.xml" ] && ok "share/$p/package.xml" || fail "no share/$p/package.xml"
done
for e in mecanum_base/base_controller mecanum_base/mecanum_sim obstacle_layer/obstacle_layer \
  nmpc_controller/nmpc_controller behavior_trees/bt_navigator behavior_trees/tree_nodes_model; do
  [ -x "$inst/${e%%/*}/lib/$e" ] && ok "lib/$e" || fail "no executable lib/$e"
done
for f in launch/omninav.launch.py params/omninav.yaml rviz/omninav.rviz scenarios/paper_sim1.yaml trees/navigate_paper.xml; do
  [ -f "$inst/omninav_bringup/share/omninav_bringup/$f" ] && ok "share/omninav_bringup/$f" || fail "no share/omninav_bringup/$f"
done
if [ -d "$inst/behavior_trees/share/behavior_trees/trees" ]; then
  ok "share/behavior_trees/trees"
else
  echo "note share/behavior_trees/trees is not installed (behavior_trees/Cargo.toml has no [package.metadata.ros] install_to_share); the launch file uses share/omninav_bringup/trees"
fi

model=$("$inst/behavior_trees/lib/behavior_trees/tree_nodes_model" 2>&1) || true
if grep -q '<TreeNodesModel>' <<<"$model" && grep -q 'ID="ReachPose"' <<<"$model" && grep -q 'ID="PoseIsFeasible"' <<<"$model"; then
  ok "tree_nodes_model writes the TreeNodesModel of our nodes for Groot2 ($(grep -c ' ID=' <<<"$model") nodes)"
else
  fail "tree_nodes_model: $(head -3 <<<"$model")"
fi

# The peer's environment, then the install space on top (what a user's shell has).
set +u
# shellcheck disable=SC1091
source "$peer_dir/env.sh" "$peer_venv" >/dev/null
# shellcheck disable=SC1091
COLCON_TRACE='' source "$inst/setup.sh"
set -u
python - <<'EOF' && ok "omninav_msgs Python types import (ObstacleArray, ReachPose)" || fail "omninav_msgs Python types"
from omninav_msgs.msg import ObstacleArray
from omninav_msgs.action import ReachPose
assert ObstacleArray().obstacles == [] and hasattr(ReachPose, 'Goal')
EOF

echo "== launch file"
out=$(python "$root/.ci/launch_check.py" 2>&1) || true
echo "$out"
line=$(echo "$out" | tail -1)
if [[ $line =~ ^([0-9]+)\ passed,\ ([0-9]+)\ failed$ ]]; then
  passed=$((passed + BASH_REMATCH[1])); failed=$((failed + BASH_REMATCH[2]))
else
  fail "launch_check.py did not finish"
fi

echo "== ros2 run from the install space (namespace /robot1, source tree hidden)"
domain=$((140 + $$ % 21))
export ROS_DOMAIN_ID=$domain ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
unset ROS_LOCALHOST_ONLY CARGO_MANIFEST_DIR
check=(python "$root/.ci/ros2_run_check.py" --namespace /robot1 --log-dir "$ws")
# Copy the checker and view the peer venv from outside the checkout, then cover the checkout
# with an empty tmpfs in a private mount namespace: the nodes run with no source tree.
cp "$root/.ci/ros2_run_check.py" "$ws/"
hidden=0
if [ "$(id -u)" = 0 ] && command -v unshare >/dev/null; then
  # The peer venv may live inside the checkout (.ci/run puts it at $root/.venv-ros): keep a
  # handle on it, cover the checkout, and bind the venv back at its own path, so every path in
  # the environment (AMENT_PREFIX_PATH, PATH, the venv's own files) stays valid and the rest of
  # the checkout is gone. (Rewriting the paths instead, with ${AMENT_PREFIX_PATH//$peer_venv/..}
  # expanded into the script, broke on the slashes of the pattern: ament found no prefixes.)
  script="set -e; mount --make-rprivate / ; "
  expect=""
  case $peer_venv in
    "$root"/*)
      mkdir -p "$ws/venv"
      expect=${peer_venv#"$root"/}
      expect=${expect%%/*}
      script+="mount --bind '$peer_venv' '$ws/venv'; mount -t tmpfs omninav-hidden '$root'; "
      script+="mkdir -p '$peer_venv'; mount --bind '$ws/venv' '$peer_venv'; "
      ;;
    *) script+="mount -t tmpfs omninav-hidden '$root'; " ;;
  esac
  script+="test \"\$(ls -A '$root')\" = '$expect'; "
  script+="echo omninav-source-hidden; "
  script+="exec '$peer_venv/bin/python' '$ws/ros2_run_check.py' --namespace /robot1 --log-dir '$ws'"
  if unshare -m true 2>/dev/null; then
    hidden=1
    out=$(unshare -m bash -c "$script" 2>&1) || true
  fi
fi
if [ $hidden = 1 ] && ! grep -qx omninav-source-hidden <<<"$out"; then
  # The namespace exists but the mounts were refused (a restricted container): say so.
  echo "$out" | tail -5
  echo "note: could not hide the source tree here (mounts refused)"
  hidden=0
elif [ $hidden = 1 ] && ! [[ $(echo "$out" | tail -1) =~ ^[0-9]+\ passed,\ [0-9]+\ failed$ ]]; then
  # The source tree was hidden: the installed nodes must run without it.
  echo "$out" | tail -20
  fail "ros2_run_check.py with the source tree hidden did not finish"
  finish
fi
if [ $hidden = 0 ]; then
  echo "note: the source tree stays visible for this check (no private mount namespace usable here)"
  out=$("${check[@]}" 2>&1) || true
fi
echo "$out"
line=$(echo "$out" | tail -1)
if [[ $line =~ ^([0-9]+)\ passed,\ ([0-9]+)\ failed$ ]]; then
  passed=$((passed + BASH_REMATCH[1])); failed=$((failed + BASH_REMATCH[2]))
  [ $hidden = 1 ] && ok "the nodes ran with $root hidden (empty tmpfs; only the peer venv bound back)"
else
  fail "ros2_run_check.py did not finish"
fi
finish
