# Thin wrapper: `make run` (install what is missing, build, run the studio or, with no
# display, the default headless test with a movie) and `make test` (same set-up + ctest).
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_ARGS ?=

.PHONY: all deps configure build test run bench reproduce clean

all: build

deps:
	@bash .ci/install-deps

configure: deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 900

run: build
	@if [ -n "$$DISPLAY" ] || [ -n "$$WAYLAND_DISPLAY" ]; then \
	  $(BUILD)/bin/triax-studio --config assets/configs/labenne.toml; \
	else \
	  echo "make run: no display found; running the default test headless (assets/configs/labenne.toml) and writing out/movie.mp4"; \
	  $(BUILD)/bin/triax run --config assets/configs/labenne.toml --out out --movie out/movie.mp4; \
	fi

bench: build
	@bash bench/run_all.sh

reproduce: build
	@bash tests/reproduce_paper.sh

clean:
	@rm -rf $(BUILD)
