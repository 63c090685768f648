#!/usr/bin/env bash
# Builds TSID's C++ library (libtsid, from its PyPI source distribution)
# against the Pinocchio and eiquadprog wheels orca uses, for the side-by-side
# benchmark (make bench TSID=1). About 10 minutes on 2 cores; not part of CI.
#   bench/build-tsid.sh [PREFIX]      (default: build/tsid-install)
set -euo pipefail
cd "$(dirname "$0")/.."
VERSION=1.10.0
SHA256=a46221462012e7be9f6eaea23194e098cfee9ae1af53a3a5406d20a4da624f5e
PREFIX=$(realpath -m "${1:-build/tsid-install}")
WORK=build/tsid-source
PYTHON=${PYTHON:-python3}

# TSID's CMake needs jrl-cmakemodules, also a PyPI package.
"$PYTHON" -m pip install --quiet "jrl-cmakemodules>=2,<3"
mkdir -p "$WORK"
ARCHIVE="$WORK/tsid-$VERSION.tar.gz"
if [ ! -f "$ARCHIVE" ]; then
  # pip cannot fetch a source distribution without building it: take the
  # archive's address from PyPI's simple index, and check its digest.
  URL=$(curl -fsSL https://pypi.org/simple/tsid/ | grep -o "https://[^\"#]*tsid-$VERSION.tar.gz" | head -1)
  curl -fsSL -o "$ARCHIVE" "$URL"
fi
echo "$SHA256  $ARCHIVE" | sha256sum -c -
tar xzf "$ARCHIVE" -C "$WORK"
CMEEL_PREFIX=$("$PYTHON" -m cmeel cmake)
cmake -S "$WORK/tsid-$VERSION" -B "$WORK/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$CMEEL_PREFIX" -DCMAKE_INSTALL_PREFIX="$PREFIX" \
  -DBUILD_PYTHON_INTERFACE=OFF -DBUILD_TESTING=OFF -DINSTALL_DOCUMENTATION=OFF \
  -DCMAKE_INSTALL_RPATH="$CMEEL_PREFIX/lib" -DCMAKE_BUILD_WITH_INSTALL_RPATH=ON
cmake --build "$WORK/build" -j "${JOBS:-2}"
cmake --install "$WORK/build"
echo "libtsid installed in $PREFIX"
