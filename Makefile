# Entry points. `make demo` and `make test` install missing Debian packages, configure, build
# and run; `make` alone builds. PRESET picks the CMake preset (dev by default, ci under CI).
PRESET ?= $(if $(CI),ci,dev)
BUILD_DIR := build/$(PRESET)
JOBS ?= $(shell nproc)

.PHONY: all deps configure build test demo bench asan clean

all: build

deps:
	@scripts/install-deps.sh

$(BUILD_DIR)/build.ninja: | deps
	cmake --preset $(PRESET)

configure: deps
	cmake --preset $(PRESET)

build: deps $(BUILD_DIR)/build.ninja
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS) --timeout 900

demo: build
	@scripts/demo.sh $(BUILD_DIR)

bench: deps
	cmake --preset release
	cmake --build build/release -j $(JOBS)
	@scripts/bench.sh build/release

asan:
	$(MAKE) test PRESET=asan

clean:
	rm -rf build out
