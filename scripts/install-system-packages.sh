#!/usr/bin/env bash
# Debian packages the build, the tests and the offscreen renderer need, installed
# where missing (everything else comes from PyPI through pyproject.toml);
# arguments name more (scripts/fuzz.sh asks for clang).
set -euo pipefail
packages=(cmake g++ libgtest-dev libosmesa6 "$@")
missing=()
for pkg in "${packages[@]}"; do
  dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" -ne 0 ]; then
  echo "missing Debian packages: ${missing[*]} (run: sudo apt-get install ${missing[*]})" >&2
  exit 1
fi
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
