# Thin wrapper: installs Debian packages if missing, configures, builds, runs.
BUILD ?= build
JOBS  ?= $(shell nproc)
PKGS  := cmake g++ make libcgal-dev libgmp-dev libmpfr-dev libboost-test-dev \
         libcli11-dev libfmt-dev nlohmann-json3-dev libpng-dev
SUDO  := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: deps configure build audit test clean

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

audit: build
	./$(BUILD)/polyaudit audit

test: build
	cd $(BUILD) && ctest --no-tests=error --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD)
