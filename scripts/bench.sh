#!/usr/bin/env bash
# Runs every benchmark program of a Release build (make bench) and prints their tables; each
# program also writes JSON with --json. Numbers are recorded by hand in docs/benchmarks.md.
set -euo pipefail
build_dir=${1:-build/release}
root=$(cd "$(dirname "$0")/.." && pwd)
export SIMOX_PLUGIN_PATH="$build_dir/lib/simox/plugins${SIMOX_PLUGIN_PATH:+:$SIMOX_PLUGIN_PATH}"
shopt -s nullglob
ran=0
for bench in "$build_dir"/bin/bench_*; do
  [[ -x "$bench" ]] || continue
  echo "== $(basename "$bench") =="
  "$bench"
  ran=$((ran + 1))
done
[[ $ran -gt 0 ]] || { echo "no benchmark programs in $build_dir/bin" >&2; exit 1; }
