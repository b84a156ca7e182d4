# The front door (README): `make demo` and `make test` each install dependencies, configure,
# build, then run the demo job / the whole test suite.
BUILD ?= build
JOBS ?= $(shell nproc)
VGAS := $(BUILD)/app/vgas

.PHONY: all deps configure build demo test bench clean

all: build

deps:
	bash scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD) -j$(JOBS)

# The main job on the embedded default scene, then the paper's figures at quick resolution.
demo: build
	$(VGAS) check
	$(VGAS) run --level particles --out results/demo/default_particles.h5 --json results/demo/default_particles.json
	$(VGAS) plot results/demo/default_particles.h5 --out results/demo/default_particles.png
	$(VGAS) paper --quick --out results/paper
	@echo "demo: results in results/demo and results/paper (REPORT.md)"

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) --timeout 1500

bench: build
	$(VGAS) bench particles --json results/bench/particles.json
	$(VGAS) bench dsmc --json results/bench/dsmc.json
	$(VGAS) bench hydro --json results/bench/hydro.json

clean:
	rm -rf $(BUILD)
