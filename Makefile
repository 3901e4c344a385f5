# Thin wrapper: installs Debian packages if missing, configures, builds, runs.
BUILD ?= build
JOBS  ?= $(shell nproc)
PKGS  := cmake g++ make libcgal-dev libgmp-dev libmpfr-dev libboost-test-dev \
         libcli11-dev libfmt-dev nlohmann-json3-dev libpng-dev
SUDO  := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

ASAN_BUILD ?= build-asan
FUZZ_SECONDS ?= 20
SANITIZE := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined

.PHONY: deps configure build audit test test-asan fuzz-check fuzz-check-afl bench clean

# Installs the Debian packages of $(1) that are missing (apt-get update first).
define install_missing
	@missing=$$(for p in $(1); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing: $$missing"; \
	  $(SUDO) apt-get update && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y --no-install-recommends $$missing; \
	fi
endef

deps:
	$(call install_missing,$(PKGS))

configure: deps
	@[ -f $(BUILD)/CMakeCache.txt ] || cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# Exit 1 means "mismatches found", the expected result for the built-ins.
audit: build
	@./$(BUILD)/polyaudit audit; rc=$$?; [ $$rc -le 1 ] || exit $$rc

test: build
	cd $(BUILD) && ctest --no-tests=error --output-on-failure -j $(JOBS)

# The whole Boost.Test suite under AddressSanitizer and UBSan, in its own build directory.
test-asan: deps
	@[ -f $(ASAN_BUILD)/CMakeCache.txt ] || cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS="$(SANITIZE)" -DCMAKE_C_FLAGS="$(SANITIZE)" \
	  -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZE)" -DCMAKE_MODULE_LINKER_FLAGS="$(SANITIZE)"
	cmake --build $(ASAN_BUILD) -j $(JOBS) --target polyaudit_tests
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  $(ASAN_BUILD)/tests/polyaudit_tests

# Builds the fuzz targets through .clusterfuzzlite/build.sh and runs each for
# FUZZ_SECONDS (default 20): with clang's libFuzzer (needs clang and
# libclang-rt-14-dev), or with AFL++ (Debian's afl++).
FUZZ_TOOLS = clang libclang-rt-14-dev zip unzip
fuzz-check: deps
	$(call install_missing,$(FUZZ_TOOLS))
	FUZZ_SECONDS=$(FUZZ_SECONDS) ./fuzz/check_build_sh.sh libfuzzer

fuzz-check-afl: deps
	$(call install_missing,$(FUZZ_TOOLS) afl++)
	FUZZ_SECONDS=$(FUZZ_SECONDS) ./fuzz/check_build_sh.sh afl

# The benchmark (Google Benchmark, libbenchmark-dev): prints the ratios and
# writes $(BUILD)/bench.json. Figures are ratios within one run.
bench: deps
	$(call install_missing,libbenchmark-dev)
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS) --target polyaudit_bench
	./$(BUILD)/polyaudit_bench --json $(BUILD)/bench.json

clean:
	rm -rf $(BUILD)
