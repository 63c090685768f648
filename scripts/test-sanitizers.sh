#!/usr/bin/env bash
# The C++ tests under AddressSanitizer and UndefinedBehaviorSanitizer: the
# library built with -DORCA_SANITIZE=ON into build/asan-install, the tests
# against it. The allocation count (the sanitizers own malloc) and the
# closed-loop example (too slow instrumented) are left out.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath -m "${BUILD:-build}") # (absolute: the install prefix below is)
bash scripts/install-system-packages.sh
# The library's build requirements (pyproject.toml) and the robot descriptions.
python3 -m pip install -q $(python3 -c "import tomllib; print(' '.join(tomllib.load(open('pyproject.toml', 'rb'))['build-system']['requires']))") example-robot-data
prefix="$(python3 -m cmeel cmake)"
cmake -S . -B "$build/asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DORCA_SANITIZE=ON \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_INSTALL_PREFIX="$build/asan-install" >/dev/null
cmake --build "$build/asan" -j 2
cmake --install "$build/asan" >/dev/null
cmake -U "*_DIR" -S tests -B "$build/asan-tests" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_PREFIX_PATH="$build/asan-install;$prefix" >/dev/null
cmake --build "$build/asan-tests" -j 2
cd "$build/asan-tests"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --output-on-failure -j 2 -E "panda_reach|Allocation"
