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
echo "== the demo scene =="
"$simox" demo --scene "$root/data/scenes/demo_scene.xml"
echo
echo "== plugins =="
"$simox" plugins
echo
echo "== the demo scene, rendered offscreen (osg; no X server needed) =="
mkdir -p "$root/out"
"$simox" render "$root/data/scenes/demo_scene.xml" --width 800 --height 600 -o "$root/out/demo.png"
