#!/usr/bin/env bash
# Builds tf2_msgs/msg/TFMessage (./tf2_msgs) into a ros-peer venv, which has no tf2_msgs wheel:
#   build_tf2_msgs.sh VENV
# Idempotent: skipped when VENV already imports it and the sources have not changed (~15 s else).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# The PyPI wheels export include paths of the machine that built them: the project's fix for that.
FIX="$HERE/../../ros_node/tests/ros_peer/pypi_wheel_includes.cmake"
VENV="$(realpath -m "${1:?usage: build_tf2_msgs.sh VENV}")"
[ -x "$VENV/bin/python" ] || { echo "build_tf2_msgs.sh: $VENV is not a venv (run ros-peer/setup.sh first)" >&2; exit 2; }
export AMENT_PREFIX_PATH="$VENV" CMAKE_PREFIX_PATH="$VENV" PATH="$VENV/bin:$PATH"
STAMP="$VENV/.tf2_msgs.stamp"
WANT="$( (cd "$HERE/tf2_msgs" && find . -type f | LC_ALL=C sort | xargs sha256sum; sha256sum < "$FIX") | sha256sum | cut -c1-16)"
if [ "$(cat "$STAMP" 2>/dev/null)" = "$WANT" ] && "$VENV/bin/python" -c 'from tf2_msgs.msg import TFMessage' 2>/dev/null; then
  echo "tf2_msgs already built in $VENV"
  exit 0
fi
BUILD="$VENV/build/tf2_msgs"
rm -rf "$BUILD"
mkdir -p "$BUILD"
if ! { cmake -S "$HERE/tf2_msgs" -B "$BUILD" -DCMAKE_INSTALL_PREFIX="$VENV" -DCMAKE_BUILD_TYPE=Release \
         -DBUILD_TESTING=OFF -DPython3_EXECUTABLE="$VENV/bin/python3" -DCMAKE_PROJECT_INCLUDE="$FIX" \
       && cmake --build "$BUILD" -j"$(nproc)" && cmake --install "$BUILD"; } > "$BUILD.log" 2>&1; then
  tail -40 "$BUILD.log" >&2
  echo "build_tf2_msgs.sh: build failed; full log: $BUILD.log" >&2
  exit 1
fi
"$VENV/bin/python" -c 'from tf2_msgs.msg import TFMessage'
echo "$WANT" > "$STAMP"
echo "tf2_msgs built into $VENV"
