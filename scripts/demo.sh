#!/usr/bin/env bash
# The main job, run by `make demo` after the build: the demo scene and what the toolkit computes
# on it. BUILD_DIR is the CMake build folder (build/dev by default).
set -euo pipefail
build_dir=${1:-build/dev}
root=$(cd "$(dirname "$0")/.." && pwd)
simox="$build_dir/bin/simox"
export SIMOX_PLUGIN_PATH="$build_dir/lib/simox/plugins${SIMOX_PLUGIN_PATH:+:$SIMOX_PLUGIN_PATH}"

echo "== the demo robot =="
"$simox" info "$root/data/robots/demo_arm/demo_arm.xml"
echo
echo "== plugins =="
"$simox" plugins
echo
echo "== the pipeline: the demo scene, grasps for the cup, IK, a motion, files and pictures =="
mkdir -p "$root/out"
"$simox" demo --scene "$root/data/scenes/demo_scene.xml" --out "$root/out"
if [[ -d "$root/../shared/data/simox/robots/ArmarIII" ]]; then
  echo
  echo "== the same pipeline on ArmarIII in the kitchen (shared data) =="
  "$simox" demo --armar --data-path "$root/../shared/data/simox" --out "$root/out/armar" 2>&1 |
    grep -v "Coin read error\|Occurred at line\|simage library" || true
fi
