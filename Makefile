# liftoff: the two commands the README shows first.
#   make run   set-up, Release build, the main job on the default case
#   make test  set-up, Release build, the whole suite through CTest
SHELL := /bin/bash
BUILD ?= build
CASE ?= cases/kslv2-case1.yaml
OUT ?= out/case1
JOBS ?= 2
# Extra CMake arguments; CI passes -DLIFTOFF_WERROR=ON (warnings are errors).
CMAKE_ARGS ?=
# Compiler cache (Debian's ccache, in PACKAGES): a rebuild of unchanged sources is a cache hit,
# also from another clone of the tree (paths are hashed relative to the clone: CCACHE_BASEDIR).
# A fresh machine starts with an empty cache and builds everything (docs/reliability.md, "CI").
# CCACHE=off builds without it.
CCACHE ?= $(shell command -v ccache 2>/dev/null)
ifneq ($(CCACHE),off)
ifneq ($(CCACHE),)
LAUNCHER := -DCMAKE_CXX_COMPILER_LAUNCHER=$(CCACHE)
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := 1
export CCACHE_SLOPPINESS := time_macros,include_file_mtime,include_file_ctime
endif
endif

# Debian packages the build and the tests need (dpkg -s decides what is missing; procps: pgrep and ps in tests/cli/sweep_interrupt.sh;
# pandas: to_dataframe(); nbclient/nbformat/ipykernel: the example notebook's test; tqdm: liftoff.sweep(progress=True);
# chromium: the report page's test).
PACKAGES := cmake g++ make pkg-config libeigen3-dev coinor-libipopt-dev libnlopt-cxx-dev \
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev libgtest-dev libgmock-dev \
  libbenchmark-dev libboost-dev pybind11-dev python3-pybind11 python3-dev python3-numpy \
  python3-matplotlib python3-pytest libssl-dev python3-jsonschema python3-setuptools python3-venv \
  python3-pip python3-distributed python3-yaml gcovr ccache procps \
  python3-pandas python3-nbclient python3-nbformat python3-ipykernel python3-tqdm chromium

.PHONY: setup build run test bench sanitize fuzz coverage clean robustness

setup:
	@missing=""; for p in $(PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	fi
	@# From the npm registry into third_party_data/ (git-ignored; optional: without them the maps
	@# draw without coastlines and say so, and liftoff report refuses with a clear message):
	@#   world-atlas       Natural Earth land polygons (TopoJSON land-50m.json)
	@#   topojson-client   its topo2geo, which converts them once to third_party_data/land-50m.geojson,
	@#                     the one file the C++ core (keep_out: {land: true}) and the maps read
	@#   plotly.js-basic-dist-min  the charts of report.html (inlined: the page needs no network)
	@[ -f third_party_data/node_modules/world-atlas/land-50m.json ] && \
	  [ -f third_party_data/node_modules/topojson-client/bin/topo2geo ] && \
	  [ -f third_party_data/node_modules/plotly.js-basic-dist-min/plotly-basic.min.js ] || \
	  (command -v npm >/dev/null && npm install --silent --no-audit --no-fund --prefix third_party_data \
	    world-atlas@2 topojson-client@3 plotly.js-basic-dist-min@3) || \
	  echo "warning: npm packages not installed; maps will have no coastlines and liftoff report will not run"
	@[ -s third_party_data/land-50m.geojson ] || [ ! -f third_party_data/node_modules/topojson-client/bin/topo2geo ] || \
	  (node third_party_data/node_modules/topojson-client/bin/topo2geo land=third_party_data/land-50m.geojson.tmp \
	    < third_party_data/node_modules/world-atlas/land-50m.json && \
	   mv third_party_data/land-50m.geojson.tmp third_party_data/land-50m.geojson)

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 $(LAUNCHER) $(CMAKE_ARGS) > /dev/null
	cmake --build $(BUILD) -j$(JOBS)

run: build
	./$(BUILD)/apps/liftoff optimize $(CASE) --out $(OUT)
	./$(BUILD)/apps/liftoff plot $(OUT)
	./$(BUILD)/apps/liftoff kml $(OUT)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

bench: build
	./$(BUILD)/bench/liftoff_bench

# Unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer), built at
# -O1 -g1 (line tables for the reports; cheaper to compile than -O2 -g) and run as
# JOBS parallel gtest shards. Left out (to keep CI short; the Release run has them all): the
# repeated full solves. Kept: one solve per solver and transcription (Continuation.*: IPOPT
# single shooting on Case I, Solvers.SlsqpSolvesCase1, MultipleShootingTest.ConvergesFromAGuess*,
# RangeSafetySolve.DropZone*), the loader, bad-input and writer tests. Figures: docs/reliability.md.
# SANITIZE_COVERAGE=1: the same tree also instrumented for line coverage (--coverage, atomic counters
# for the multi-threaded tests), and after the shards the coverage of src/liftoff per module (gcovr,
# .ci/coverage_by_module.py) is printed and written to build-asan/coverage.txt. Not in CI: coverage
# objects are cache misses in every new clone (their .gcda paths are absolute), so CI would compile
# this tree in full each time (docs/reliability.md, "Coverage").
SANITIZE_FLAGS ?= -O1 -g1 -DNDEBUG
SANITIZE_COVERAGE ?= 0
SANITIZE_FILTER ?= -Cases*:*PhrasingLauncher.*:Phrasing.Case1*:Paper*:Sequential.Case1*:MultipleShootingTest.CasesOneToThree*:MultipleShootingTest.TwentyNodes*:RangeSafetySolve.Antimeridian*:TradeSweep.SameResults*:*LauncherSolve.*:SphereEarth.*:EngineeringChecks.PaperCase*
ifeq ($(SANITIZE_COVERAGE),1)
# Without the compiler cache: it would miss anyway, and its relative paths leave gcovr without the sources.
SANITIZE_CMAKE := -DCMAKE_CXX_FLAGS_SANITIZE="$(SANITIZE_FLAGS) --coverage -fprofile-update=atomic" \
  -DCMAKE_EXE_LINKER_FLAGS=--coverage \
  -DCMAKE_CXX_COMPILER_LAUNCHER=
else
SANITIZE_CMAKE := -DCMAKE_CXX_FLAGS_SANITIZE="$(SANITIZE_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS= $(LAUNCHER)
endif
sanitize: setup
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Sanitize $(SANITIZE_CMAKE) \
	  -DLIFTOFF_SANITIZE=ON -DPython3_EXECUTABLE=/usr/bin/python3 > /dev/null
	cmake --build build-asan -j$(JOBS) --target liftoff_unit_tests
	find build-asan -name '*.gcda' -delete
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  bash .ci/gtest_shards.sh ./build-asan/tests/liftoff_unit_tests $(JOBS) '$(SANITIZE_FILTER)'
ifeq ($(SANITIZE_COVERAGE),1)
	gcovr -r . --object-directory build-asan --filter 'src/liftoff/' -j $(JOBS) --gcov-ignore-parse-errors --json-summary build-asan/coverage.json \
	  --txt build-asan/coverage-files.txt
	/usr/bin/python3 .ci/coverage_by_module.py build-asan/coverage.json | tee build-asan/coverage.txt
endif

# Fuzz the mission-file loader with libFuzzer (clang), FUZZ_SECONDS long.
FUZZ_SECONDS ?= 60
fuzz: setup
	@dpkg -s clang libclang-rt-14-dev >/dev/null 2>&1 || (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq clang libclang-rt-14-dev)
	bash fuzz/build_and_run.sh $(FUZZ_SECONDS)

# Line coverage of src/liftoff per module (gcovr), from the unit and command-line tests;
# the figures are in docs/reliability.md.
coverage: setup
	cmake -S . -B build-coverage -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS="--coverage -O1" \
	  -DCMAKE_EXE_LINKER_FLAGS=--coverage -DCMAKE_SHARED_LINKER_FLAGS=--coverage \
	  -DPython3_EXECUTABLE=/usr/bin/python3 > /dev/null
	cmake --build build-coverage -j$(JOBS) --target liftoff_unit_tests liftoff_cli
	find build-coverage -name '*.gcda' -delete
	cd build-coverage && ctest -j$(JOBS) -R '^(cli\.|[A-Z])' -E '^Python' --output-on-failure || true
	gcovr -r . --object-directory build-coverage --filter 'src/liftoff/' --json-summary build-coverage/coverage.json \
	  --txt build-coverage/coverage.txt
	/usr/bin/python3 .ci/coverage_by_module.py build-coverage/coverage.json

clean:
	rm -rf $(BUILD) build-asan build-coverage out

# 200 random launchers (issue 23), each with an explicit flight list and with flight: auto (400 solves,
# ROBUST_JOBS at a time, 180 s each at most); the table goes to docs/validation.md ("Random launchers").
# Not run by CI.
ROBUST_SEED ?= 20261222
ROBUST_COUNT ?= 200
ROBUST_JOBS ?= $(JOBS)
robustness: build
	/usr/bin/python3 tests/robust/run_random.py --liftoff $(BUILD)/apps/liftoff --seed $(ROBUST_SEED) \
	  --count $(ROBUST_COUNT) --timeout 180 --jobs $(ROBUST_JOBS) --min-pass 0 --work out/robustness
