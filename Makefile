# The two set-up commands of the README:
#   make demo   installs orca and runs the Panda scenario in MuJoCo (orca sim examples/panda_reach.yaml)
#   make test   installs orca with its test dependencies, runs every test and builds the docs site
PYTHON ?= python3
BUILD ?= build
JOBS ?= 2
PREFIX_PATH = $$($(PYTHON) -m orca --cmake-prefix-path)
# Forget packages found by an earlier configure, so that the build dirs always
# use the orca (and dependencies) of the current Python environment.
CONFIGURE = cmake -U "*_DIR" -DCMAKE_PREFIX_PATH="$(PREFIX_PATH)"

.PHONY: system-packages install install-test wheel demo demo-cpp test test-cpp test-python test-sanitizers fuzz bench bench-build bench-python check-modules docs docs-tools docs-build clean

system-packages:
	bash scripts/install-system-packages.sh

install: system-packages
	$(PYTHON) -m pip install .

# The tests also need Debian's chromium (the web view's browser test).
install-test:
	bash scripts/install-system-packages.sh chromium
	$(PYTHON) -m pip install ".[test,docs,viewer]"

# A wheel to keep: another environment installs it in seconds with
#   python -m pip install dist/orca_wbc-*.whl
# (built for this machine's processor: see ORCA_NATIVE_ARITHMETIC in docs/benchmark.md).
wheel: system-packages
	$(PYTHON) -m pip wheel . --no-deps --wheel-dir dist

demo: install
	$(PYTHON) -m orca sim examples/panda_reach.yaml --out $(BUILD)/panda_reach --video $(BUILD)/panda_reach/panda_reach.gif

# The C++ example: a project linking orca::orca, simulated with Pinocchio.
demo-cpp: install
	$(CONFIGURE) -S examples/cpp -B $(BUILD)/examples
	cmake --build $(BUILD)/examples -j $(JOBS)
	$(BUILD)/examples/panda_reach --duration 3

test: check-modules install-test test-cpp test-python docs-build

# The C++ tests (tests/cpp) and the unit tests of the private pieces
# (tests/unit), all built against the installed package.
test-cpp:
	$(CONFIGURE) -S tests -B $(BUILD)/tests
	cmake --build $(BUILD)/tests -j $(JOBS)
	cd $(BUILD)/tests && ctest --output-on-failure -j $(JOBS)

test-python:
	$(PYTHON) -m pytest tests/python -q

# The C++ tests under ASan and UBSan (about 20 minutes on 2 cores).
test-sanitizers:
	BUILD=$(BUILD) bash scripts/test-sanitizers.sh

# The fuzz harnesses for the YAML and URDF loaders, FUZZ_SECONDS each (at once).
FUZZ_SECONDS ?= 600
fuzz:
	bash scripts/fuzz.sh $(FUZZ_SECONDS)

# Benchmarks (Release build, never part of the tests). TSID=1 also runs the
# scenarios with TSID, built once by bench/build-tsid.sh (about 10 minutes).
# One OpenMP thread: Pinocchio's wheel links OpenMP, and TSID's Eigen products
# would otherwise wake threads inside the loop.
TSID ?= 0
TSID_PREFIX ?= $(CURDIR)/$(BUILD)/tsid-install
bench-build: install
	if [ "$(TSID)" = 1 ] && [ ! -d "$(TSID_PREFIX)" ]; then bench/build-tsid.sh "$(TSID_PREFIX)"; fi
	$(CONFIGURE) -DORCA_BENCH_TSID=$(if $(filter 1,$(TSID)),ON,OFF) -Dtsid_DIR="$(TSID_PREFIX)/lib/cmake/tsid" \
	  -S bench -B $(BUILD)/bench
	cmake --build $(BUILD)/bench -j $(JOBS)
bench: bench-build
	# (libtsid's own run path is only $$ORIGIN: its dependencies are found through the wheels' lib directory)
	OMP_NUM_THREADS=1 LD_LIBRARY_PATH="$$($(PYTHON) -m cmeel cmake)/lib" \
	  $(BUILD)/bench/bench_controller --cycles 5000 --warmup 500

# orca's cycle from Python beside PlaCo's (in a virtual environment of its
# own, made once: PlaCo pins Pinocchio 3.8) and beside orca's C++ cycle.
PLACO_VENV ?= $(CURDIR)/$(BUILD)/placo-venv
bench-python: bench-build
	if [ ! -x "$(PLACO_VENV)/bin/python" ]; then bash bench/python/setup-placo.sh "$(PLACO_VENV)"; fi
	OMP_NUM_THREADS=1 $(PYTHON) bench/python/peers.py --placo-python "$(PLACO_VENV)/bin/python" \
	  --bench-controller $(BUILD)/bench/bench_controller

# The documentation site, into $(BUILD)/site (open its index.html): MkDocs
# with the pages of docs/ and the references generated from the registry,
# the bindings and the headers (scripts/docs/). --strict: a warning (a broken
# link or anchor, a page left out of the navigation) fails the build.
docs: system-packages
	$(PYTHON) -m pip install ".[docs]"
	$(MAKE) docs-build
docs-tools:
	command -v npm >/dev/null || bash scripts/install-system-packages.sh nodejs npm
	npm ci --prefix scripts/docs --no-audit --no-fund --silent
docs-build: docs-tools
	NO_MKDOCS_2_WARNING=1 $(PYTHON) -m mkdocs build --strict --site-dir $(CURDIR)/$(BUILD)/site

# Each module includes only the modules before it (the order is in the script).
# Not part of `make test` until the tree follows it.
check-modules:
	$(PYTHON) scripts/check-module-order.py

clean:
	rm -rf $(BUILD)
