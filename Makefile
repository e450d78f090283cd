# Entry points. `make demo` and `make test` install missing Debian packages, configure, build
# and run; `make` alone builds. PRESET picks the CMake preset (dev by default, ci under CI).
PRESET ?= $(if $(CI),ci,dev)
BUILD_DIR := build/$(PRESET)
JOBS ?= $(shell nproc)

.PHONY: all deps configure build test demo bench asan tsan fuzz clean

all: build

deps:
	@scripts/install-deps.sh

$(BUILD_DIR)/build.ninja: | deps
	cmake --preset $(PRESET)

configure: deps
	cmake --preset $(PRESET)

build: deps $(BUILD_DIR)/build.ninja
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The suite includes fuzz_replay.* (every regression input and the seed corpus through each fuzz
# harness, compiled with the build's compiler; docs/fuzzing.md). Where the fuzz preset has been
# configured (by `make fuzz`), or with FUZZ_IN_TEST=1, it also runs each libFuzzer harness for
# FUZZ_TEST_SECONDS.
FUZZ_IN_TEST ?= $(if $(wildcard build/fuzz/build.ninja),1,0)
FUZZ_TEST_SECONDS ?= 3
test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS) --timeout 900
	@if [ "$(FUZZ_IN_TEST)" = 1 ]; then scripts/fuzz.sh $(FUZZ_TEST_SECONDS); fi

demo: build
	@scripts/demo.sh $(BUILD_DIR)

bench: deps
	cmake --preset release
	cmake --build build/release -j $(JOBS)
	@scripts/bench.sh build/release

asan:
	$(MAKE) test PRESET=asan

# ThreadSanitizer over the tests where many threads share one object (collision world, validity
# checker, backends, the grasp planner's evaluation, the workspace fill): only their targets are
# built, and only their tests whose names say Thread, Parallel or Validity run.
TSAN_TESTS := test_collision_world test_collision_backends test_grasp_threads test_workspace
tsan: deps
	cmake --preset tsan
	cmake --build build/tsan -j $(JOBS) --target $(TSAN_TESTS)
	TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" ctest --test-dir build/tsan --output-on-failure -j 1 -R "Thread|Parallel|Validity" --timeout 1800

# libFuzzer (clang-14, build/fuzz): each harness for FUZZ_SECONDS; new crashes in build/fuzz/crashes.
FUZZ_SECONDS ?= 60
fuzz: deps
	@scripts/fuzz.sh $(FUZZ_SECONDS)

clean:
	rm -rf build out
