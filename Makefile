# Thin wrapper: installs Debian packages if missing, configures, builds, runs.
BUILD ?= build
JOBS  ?= $(shell nproc)
PKGS  := cmake g++ make libcgal-dev libgmp-dev libmpfr-dev libboost-test-dev \
         libcli11-dev libfmt-dev nlohmann-json3-dev libpng-dev python3 python3-jsonschema python3-yaml \
         chromium-headless-shell libembree-dev python3-shapely nodejs
# CI builds set WERROR=ON: every warning is an error.
WERROR ?= OFF
SUDO  := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

ASAN_BUILD ?= build-asan
TSAN_BUILD ?= build-tsan
COVERAGE_BUILD ?= build-coverage
FUZZ_SECONDS ?= 20
# GCC warns maybe-uninitialized falsely inside <regex> and <functional> under
# ASan (its manual says sanitizers cause such false positives): a warning
# there, not an error; every other warning stays an error.
# The sanitizer builds keep assert() (RelWithDebInfo without -DNDEBUG): our
# internal invariants, and CGAL's preconditions, are checked there.
ASSERTS := -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g"
SANITIZE := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined \
            -Wno-error=maybe-uninitialized

.PHONY: deps configure build audit test test-asan test-tsan coverage fuzz-check fuzz-check-afl bench tidy format-check docs clean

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
	@[ -f $(BUILD)/CMakeCache.txt ] || cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DPOLYAUDIT_WERROR=$(WERROR)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# Exit 1 means "mismatches found", the expected result for the built-ins.
audit: build
	@./$(BUILD)/polyaudit audit --html $(BUILD)/audit.html; rc=$$?; [ $$rc -le 1 ] || exit $$rc

test: build
	cd $(BUILD) && ctest --no-tests=error --output-on-failure -j $(JOBS)

# The whole Boost.Test suite under AddressSanitizer and UBSan, in its own
# build directory. The oracle suite is the long one: it runs beside the
# others, one core each.
test-asan: deps
	@[ -f $(ASAN_BUILD)/CMakeCache.txt ] || cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo $(ASSERTS) -DPOLYAUDIT_WERROR=$(WERROR) \
	  -DCMAKE_CXX_FLAGS="$(SANITIZE)" -DCMAKE_C_FLAGS="$(SANITIZE)" \
	  -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZE)" -DCMAKE_MODULE_LINKER_FLAGS="$(SANITIZE)"
	cmake --build $(ASAN_BUILD) -j $(JOBS) --target polyaudit_tests
	$(call run_suite_in_two,$(ASAN_BUILD),ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1)

# Runs the Boost.Test suite of build $(1) with environment $(2): the oracle
# suite beside the others, one core each. Under the sanitizers and gcov the
# lazy-against-full agreement test runs 40 000 cases per kind instead of 10^6,
# and the meshes' oracle agreement 10 000 double cases instead of 50 000 (ten
# times slower; `make test` runs the full counts).
define run_suite_in_two
	@$(2) POLYAUDIT_AGREEMENT_CASES=40000 POLYAUDIT_MESH_AGREEMENT_CASES=10000 POLYAUDIT_BOX_AGREEMENT_CASES=10000 POLYAUDIT_RAYMESH_AGREEMENT_CASES=1000 $(1)/tests/polyaudit_tests --run_test=oracle > $(1)/oracle.log 2>&1 & oracle=$$!; \
	$(2) POLYAUDIT_AGREEMENT_CASES=40000 $(1)/tests/polyaudit_tests --run_test='!oracle' > $(1)/others.log 2>&1; others=$$?; \
	wait $$oracle; oracle=$$?; cat $(1)/others.log $(1)/oracle.log; \
	echo "$(1): oracle suite exit $$oracle, the other suites exit $$others"; [ $$oracle -eq 0 ] && [ $$others -eq 0 ]
endef

# Line coverage of src/ (and the headers of include/) by the Boost.Test
# suite (gcov, read by Debian's gcovr), in its own build directory with
# assert() kept, at -O2 as the corpus was recorded (the FMA lane's answers
# depend on which products the optimizer fuses: at -O1 some differ). The
# summary is printed and kept in $(COVERAGE_BUILD)/coverage.txt (per file)
# and coverage-summary.json. Not run by CI, whose time it would push past
# its budget.
coverage: deps
	$(call install_missing,gcovr)
	@[ -f $(COVERAGE_BUILD)/CMakeCache.txt ] || cmake -S . -B $(COVERAGE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  $(ASSERTS) -DPOLYAUDIT_WERROR=$(WERROR) \
	  -DCMAKE_CXX_FLAGS=--coverage -DCMAKE_C_FLAGS=--coverage -DCMAKE_EXE_LINKER_FLAGS=--coverage -DCMAKE_MODULE_LINKER_FLAGS=--coverage
	cmake --build $(COVERAGE_BUILD) -j $(JOBS) --target polyaudit_tests
	@find $(COVERAGE_BUILD) -name '*.gcda' -delete
	$(call run_suite_in_two,$(COVERAGE_BUILD),)
	gcovr --root . --object-directory $(COVERAGE_BUILD) $(COVERAGE_BUILD) --filter 'src/' --filter 'include/' --gcov-ignore-parse-errors \
	  --txt $(COVERAGE_BUILD)/coverage.txt --json-summary $(COVERAGE_BUILD)/coverage-summary.json --print-summary

# The threaded parts under ThreadSanitizer, in their own build directory: the
# campaign and minimizer suites, and the plugin and durability end-to-end
# tests (their campaigns run over threads, with plugin children).
TSAN := -fsanitize=thread -fno-omit-frame-pointer
TSAN_TARGETS := polyaudit polyaudit_thread_tests test_misbehaving test_contracts custom_audit example_custom_audit_mine \
                example_point_crossing example_ray_moller example_bary_cramer example_multipolygon example_mine
test-tsan: deps
	@[ -f $(TSAN_BUILD)/CMakeCache.txt ] || cmake -S . -B $(TSAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo $(ASSERTS) -DPOLYAUDIT_WERROR=$(WERROR) \
	  -DCMAKE_CXX_FLAGS="$(TSAN)" -DCMAKE_C_FLAGS="$(TSAN)" \
	  -DCMAKE_EXE_LINKER_FLAGS="$(TSAN)" -DCMAKE_MODULE_LINKER_FLAGS="$(TSAN)"
	cmake --build $(TSAN_BUILD) -j $(JOBS) --target $(TSAN_TARGETS)
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 $(TSAN_BUILD)/tests/polyaudit_thread_tests --run_test=campaign,minimizer
	TSAN_OPTIONS=halt_on_error=1 CRASH_REASON='exited with status 66' SANITIZED=1 tests/cli/plugin_test.sh \
	  $(TSAN_BUILD)/polyaudit $(TSAN_BUILD)/examples $(TSAN_BUILD)/tests/libtest_misbehaving.so \
	  $(TSAN_BUILD)/examples/custom_audit $(TSAN_BUILD)/tests/libtest_contracts.so
	TSAN_OPTIONS=halt_on_error=1 DURABILITY_CASES=3000 tests/cli/durability_test.sh $(TSAN_BUILD)/polyaudit

# Static analysis of src/, tests/ and the benchmark with the project's
# .clang-tidy (any finding fails). The benchmark's library is installed so
# that its sources are in the compile database.
tidy: configure
	$(call install_missing,clang-tidy-14 libbenchmark-dev)
	@grep -q 'tests/bench/bench.cc' $(BUILD)/compile_commands.json || cmake -S . -B $(BUILD) > /dev/null
	run-clang-tidy-14 -p $(BUILD) -quiet -j $(JOBS) "$(CURDIR)/(src|tests)/.*\.cc"

# The house format: fails on any file clang-format would change.
FORMAT_FILES = $(shell git ls-files '*.cc' '*.h' '*.c')
format-check:
	$(call install_missing,clang-format-14)
	clang-format-14 --dry-run --Werror $(FORMAT_FILES)

# Regenerates docs/witnesses/, docs/maps/ and the README's measured figures
# from one script. Not run by CI: the figures depend on the machine.
docs: build
	./docs/regenerate.sh $(BUILD)

# Builds the fuzz targets through .clusterfuzzlite/build.sh and runs each for
# FUZZ_SECONDS (default 20): with clang's libFuzzer (needs clang and
# libclang-rt-14-dev), or with AFL++ (Debian's afl++).
FUZZ_TOOLS = clang libclang-rt-14-dev zip unzip
# The seed corpora come from this tree's own polyaudit (POLYAUDIT_SEEDER), so
# the fuzz builds need not build the command line twice more.
fuzz-check: build
	$(call install_missing,$(FUZZ_TOOLS))
	FUZZ_SECONDS=$(FUZZ_SECONDS) POLYAUDIT_SEEDER=$(CURDIR)/$(BUILD)/polyaudit ./fuzz/check_build_sh.sh libfuzzer

fuzz-check-afl: build
	$(call install_missing,$(FUZZ_TOOLS) afl++)
	FUZZ_SECONDS=$(FUZZ_SECONDS) POLYAUDIT_SEEDER=$(CURDIR)/$(BUILD)/polyaudit ./fuzz/check_build_sh.sh afl

# The benchmark (Google Benchmark, libbenchmark-dev): prints the ratios and
# writes $(BUILD)/bench.json. Figures are ratios within one run.
bench: deps
	$(call install_missing,libbenchmark-dev)
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS) --target polyaudit_bench
	[ -d examples/node/node_modules ] || (cd examples/node && npm ci --no-audit --no-fund)
	./$(BUILD)/polyaudit_bench --json $(BUILD)/bench.json

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(TSAN_BUILD) $(COVERAGE_BUILD)
