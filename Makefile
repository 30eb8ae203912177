# Thin wrapper: `make run` (install what is missing, build, run the studio or, with no
# display, the default headless test with its movie: `triax run --movie` composes the 3-D
# view beside the curves, app/cli/render_panels.cpp) and `make test` (same set-up + ctest).
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_ARGS ?=

.PHONY: all deps configure build test run bench reproduce clean test-asan fuzz

all: build

deps:
	@bash .ci/install-deps

configure: deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 900

# The suite under AddressSanitizer + UndefinedBehaviorSanitizer, in its own build (no GUI:
# the studio's ThreadSanitizer test stays in the Release build, as do the long physics
# tests listed in ASAN_EXCLUDE).
ASAN_BUILD ?= build-asan
# The mpirun tests stay in the Release build too: OpenMPI dlcloses its plug-ins, so their
# allocations reach LeakSanitizer as <unknown module> and cannot be suppressed.
ASAN_EXCLUDE ?= ^TriaxialTrends\.|^SharedPacking\.|^cli_series_envelope$$|^cli_sweep_mpi$$|^cli_calibrate_mpi$$
test-asan: deps
	@cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DTRIAX_ASAN=ON \
	  -DTRIAX_BUILD_STUDIO=OFF $(CMAKE_ARGS)
	@cmake --build $(ASAN_BUILD) -j $(JOBS)
	@cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) --timeout 900 -E '$(ASAN_EXCLUDE)'

# libFuzzer targets of the readers (tests/fuzz/README.md), each run FUZZ_SECONDS.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
fuzz: deps
	@cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang \
	  -DCMAKE_CXX_COMPILER=clang++ -DTRIAX_FUZZ=ON $(CMAKE_ARGS)
	@cmake --build $(FUZZ_BUILD) -j $(JOBS)
	@bash tests/fuzz/run_all.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

run: build
	@if [ -n "$$DISPLAY" ] || [ -n "$$WAYLAND_DISPLAY" ]; then \
	  $(BUILD)/bin/triax-studio --config assets/configs/labenne.toml; \
	else \
	  echo "make run: no display found; running the default test headless (assets/configs/labenne.toml) and writing out/movie.mp4 (the 3-D view with its force chains beside the q-eps1 and epsv-eps1 curves)"; \
	  $(BUILD)/bin/triax run --config assets/configs/labenne.toml --out out --movie out/movie.mp4; \
	fi

bench: build
	@bash bench/run_all.sh

reproduce: build
	@bash tests/reproduce_paper.sh

clean:
	@rm -rf $(BUILD)
