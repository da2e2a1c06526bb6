# Thin wrapper over CMake presets: make demo | make test | make bench.
# Each target installs missing Debian packages first (scripts/install-deps.sh). `make demo` builds
# only the c2f executable it runs; `make test` and `make bench` build everything.
JOBS ?= $(shell nproc)
CMAKE_ARGS ?=

.PHONY: deps configure build build-c2f demo test bench asan clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	cmake --preset release $(CMAKE_ARGS)

build: configure
	cmake --build --preset release -j $(JOBS)

build-c2f: configure
	cmake --build --preset release -j $(JOBS) --target c2f

demo: build-c2f
	./build/c2f demo

test: build
	ctest --preset release -j $(JOBS)

bench: build
	@for b in build/bench/*_bench; do echo "== $$b"; $$b; done

# The sanitizer pass covers the modules that parse untrusted input or own memory-heavy data
# structures (engine, scripts, geometry, control, database). Each suite links only its module, so
# this pass compiles only those libraries; the simulator, perception, skills and command-line
# suites (the `c2f db` commands included: tests/app) run in the Release pass only, to keep CI on
# a 2-core machine well under 30 minutes.
ASAN_TESTS ?= tests/bt/bt_test tests/bt_script/bt_script_test tests/geometry/geometry_test \
	tests/control/control_test tests/db/db_test tests/stats/stats_test tests/viz/viz_test

asan: deps
	cmake --preset asan $(CMAKE_ARGS)
	cmake --build --preset asan -j $(JOBS) --target $(notdir $(ASAN_TESTS))
	@set -e; for t in $(ASAN_TESTS); do echo "== asan: $$t"; (cd build-asan/$$(dirname $$t) && ./$$(basename $$t) --gtest_brief=1); done

clean:
	rm -rf build build-debug build-asan
