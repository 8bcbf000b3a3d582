# scadform: `make demo` and `make test` on a fresh Debian 12 machine.
# Both install the Debian packages that are missing, configure a Release build in build/
# and build it with -j2.

PACKAGES := cmake g++ make pkg-config ccache flex bison \
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libeigen3-dev libtet1.5-dev \
  libpolyclipping-dev libdouble-conversion-dev libsuitesparse-dev \
  libglfw3-dev libimgui-dev libgl-dev libgl1-mesa-dri libstb-dev \
  libgtest-dev libbenchmark-dev xvfb xauth openscad time

BUILD_DIR ?= build
JOBS ?= 2
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: all deps configure build demo test bench clean

all: build

deps:
	@missing=""; \
	for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "Installing missing packages:$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	fi

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

demo: build
	$(BUILD_DIR)/cli/scadform examples/demo.scad -o $(BUILD_DIR)/demo.echo
	@cat $(BUILD_DIR)/demo.echo

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)

bench: build
	@if [ -x bench/run ]; then bench/run $(BUILD_DIR); else echo "no bench/run yet"; fi

clean:
	rm -rf $(BUILD_DIR)
