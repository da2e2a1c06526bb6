# Thin wrapper over CMake presets: make demo | make test | make bench.
# Each target installs missing Debian packages first (scripts/install-deps.sh).
JOBS ?= $(shell nproc)
CMAKE_ARGS ?=

.PHONY: deps configure build demo test bench asan clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	cmake --preset release $(CMAKE_ARGS)

build: configure
	cmake --build --preset release -j $(JOBS)

demo: build
	./build/c2f demo

test: build
	ctest --preset release -j $(JOBS)

bench: build
	@for b in build/bench/*_bench; do echo "== $$b"; $$b; done

asan: deps
	cmake --preset asan $(CMAKE_ARGS)
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS)

clean:
	rm -rf build build-debug build-asan
