#!/usr/bin/env bash
# Runs the libFuzzer harnesses of fuzz/ for a bounded time each (default 600 s),
# both at once (one per core), starting from a corpus of the shipped files:
# the example and test configurations and the robot descriptions of
# example-robot-data. Crashes, leaks and timeouts are written to
# build/fuzz/findings/<harness>/; once fixed, keep each such input in
# fuzz/regressions/<harness>/, where tests/cpp/test_fuzz_regressions.cc loads it.
#   scripts/fuzz.sh [seconds per harness]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
bash scripts/install-system-packages.sh clang-14 libclang-rt-14-dev libomp-14-dev
# The library's build requirements (pyproject.toml) and the robot descriptions.
python3 -m pip install -q $(python3 -c "import tomllib; print(' '.join(tomllib.load(open('pyproject.toml', 'rb'))['build-system']['requires']))") example-robot-data
build=build/fuzz
CXX=clang++-14 cmake -S fuzz -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j 2

share="$(python3 -m cmeel cmake)/share/example-robot-data/robots"
for harness in configuration urdf; do
  mkdir -p "$build/corpus/$harness" "$build/findings/$harness"
  cp fuzz/regressions/$harness/* "$build/corpus/$harness/" 2>/dev/null || true
done
cp examples/*.yaml "$build/corpus/configuration/"
find "$share" -name "*.urdf" -size -200k -exec cp {} "$build/corpus/urdf/" \;

run() {
  local harness=$1
  # -rss_limit_mb: Talos' model and data under ASan need room;
  # -timeout: a single input taking this long counts as a hang.
  "$build/fuzz_$harness" "$build/corpus/$harness" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=4096 -artifact_prefix="$build/findings/$harness/" -print_final_stats=1 \
    >"$build/$harness.log" 2>&1 || true
  echo "== $harness"
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb|^#[0-9]+ +DONE" "$build/$harness.log" || tail -20 "$build/$harness.log"
  ls "$build/findings/$harness"
}
export -f run
export build seconds
ASAN_OPTIONS=detect_leaks=1 run configuration &
ASAN_OPTIONS=detect_leaks=1 run urdf &
wait
