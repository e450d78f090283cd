#!/usr/bin/env bash
# Runs the libFuzzer harnesses (tests/fuzz, docs/fuzzing.md), each for a bounded time.
#
#   scripts/fuzz.sh [SECONDS] [HARNESS...]      (make fuzz, FUZZ_SECONDS=60 by default)
#
# Configures and builds the fuzz preset (clang-14, build/fuzz) when needed, then runs every
# harness (or the ones named) for SECONDS each on: the inputs it found before (build/fuzz/corpus/
# NAME, kept between runs), the regression inputs (tests/fuzz/regressions/NAME) and the seed files
# that the replay driver chooses (the same rule as the fuzz_replay.NAME tests). A crash, a
# sanitizer report, a leak, a timeout (> 10 s for one input) or an out-of-memory (> 2 GB) ends
# that harness with its input saved under build/fuzz/crashes/NAME/; the script goes on with the
# others and exits 1 when any failed, naming each input and how to keep it as a regression.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-60}
[[ $# -gt 0 ]] && shift
build=build/fuzz

if ! command -v clang++-14 >/dev/null; then
  echo "fuzz: clang++-14 not found (Debian: apt-get install clang-14 libclang-rt-14-dev)" >&2
  exit 1
fi
# One build at a time, when several runs of this script (on different harnesses) start together.
mkdir -p $build
exec 9> $build/.fuzz-build.lock
flock 9
[[ -f $build/build.ninja ]] || cmake --preset fuzz >/dev/null
cmake --build $build --target simox-fuzzers -j "${JOBS:-$(nproc)}"
flock -u 9

if [[ $# -gt 0 ]]; then
  harnesses=("$@")
else
  harnesses=()
  for f in $build/fuzz/*.seeds; do harnesses+=("$(basename "$f" .seeds)"); done
fi

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

failed=()
for h in "${harnesses[@]}"; do
  [[ -f $build/fuzz/$h.seeds ]] || { echo "fuzz: no harness named $h (see tests/fuzz/CMakeLists.txt)" >&2; exit 2; }
  corpus=$build/corpus/$h
  crashes=$build/crashes/$h
  mkdir -p "$corpus" "$crashes"
  mapfile -t seed_args < "$build/fuzz/$h.seeds"
  regressions=$(cat "$build/fuzz/$h.regressions")
  # libFuzzer reads extra seed files from a comma-separated list (-seed_inputs=@FILE).
  "$build/bin/fuzz_replay_$h" --list "${seed_args[@]}" | grep -v '^fuzz replay:' | paste -sd, > "$build/fuzz/$h.seedlist"
  echo "== fuzz_$h: ${seconds} s, $(tr ',' '\n' < "$build/fuzz/$h.seedlist" | grep -c .) seed files, $(find "$corpus" -type f | wc -l) corpus inputs"
  if "$build/bin/fuzz_$h" "$corpus" "$regressions" -seed_inputs=@"$build/fuzz/$h.seedlist" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=262144 \
      -artifact_prefix="$crashes/" -print_final_stats=1 > "$build/fuzz/$h.log" 2>&1; then
    grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$build/fuzz/$h.log" | tr '\n' ' '; echo
  else
    failed+=("$h")
    grep -E 'ERROR|invariant violated|==ABORTING|Test unit written|SUMMARY' "$build/fuzz/$h.log" | head -20
    echo "   full log: $build/fuzz/$h.log"
  fi
done

if [[ ${#failed[@]} -gt 0 ]]; then
  cat >&2 <<EOF
fuzz: failed: ${failed[*]}
Each failing input is in $build/crashes/NAME/. To keep one as a regression input, minimise it
  $build/bin/fuzz_NAME -minimize_crash=1 -max_total_time=60 FILE
and copy the smallest result to tests/fuzz/regressions/NAME/ under a name that says what it is;
the fuzz_replay.NAME test then replays it in every build.
EOF
  exit 1
fi
echo "fuzz: no failure in ${harnesses[*]}"
