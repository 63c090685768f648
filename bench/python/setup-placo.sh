#!/usr/bin/env bash
# Creates the virtual environment the PlaCo worker of bench/python/peers.py
# runs in. PlaCo pins its own Pinocchio (3.8), which cannot share a process
# with orca's Pinocchio 4, so it gets an environment of its own:
#
#   bash bench/python/setup-placo.sh build/placo-venv
#
# PYTHON chooses the interpreter the environment is made from (python3 by
# default; PlaCo's wheels need Python >= 3.10).
set -euo pipefail

# The PlaCo release the figures of bench/python/README.md were measured with.
PLACO_VERSION=0.10.2

venv="${1:?usage: setup-placo.sh VENV}"
"${PYTHON:-python3}" -m venv "$venv"
"$venv/bin/python" -m pip install --quiet "placo==${PLACO_VERSION}"
"$venv/bin/python" -c "import placo, pinocchio; print('placo ${PLACO_VERSION} on Pinocchio', pinocchio.__version__, 'in $venv')"
