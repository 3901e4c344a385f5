# Thin wrapper: installs Debian packages if missing, configures, builds, runs.
BUILD ?= build
JOBS  ?= $(shell nproc)
PKGS  := cmake g++ make libcgal-dev libgmp-dev libmpfr-dev libboost-test-dev \
         libcli11-dev libfmt-dev nlohmann-json3-dev libpng-dev
SUDO  := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: deps configure build audit test fuzz-check clean

deps:
	@missing=$$(for p in $(PKGS); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing: $$missing"; \
	  $(SUDO) apt-get update && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y --no-install-recommends $$missing; \
	fi

configure: deps
	@[ -f $(BUILD)/CMakeCache.txt ] || cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# Exit 1 means "mismatches found", the expected result for the built-ins.
audit: build
	@./$(BUILD)/polyaudit audit; rc=$$?; [ $$rc -le 1 ] || exit $$rc

test: build
	cd $(BUILD) && ctest --no-tests=error --output-on-failure -j $(JOBS)

# Builds the libFuzzer targets through .clusterfuzzlite/build.sh with clang and
# runs each for a few seconds (needs clang and libclang-rt-14-dev).
fuzz-check: deps
	@missing=$$(for p in clang libclang-rt-14-dev zip unzip; do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then $(SUDO) apt-get update && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y --no-install-recommends $$missing; fi
	./fuzz/check_build_sh.sh

clean:
	rm -rf $(BUILD)
