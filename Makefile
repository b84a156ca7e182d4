# The front door (README): `make demo` and `make test` each install dependencies, configure,
# build, then run the demo job / the whole test suite.
BUILD ?= build
JOBS ?= $(shell nproc)
VGAS := $(BUILD)/app/vgas

.PHONY: all deps configure build demo test test-asan fuzz fuzz-cli-run bench docs-tables clean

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

# The tables of measured numbers in docs/ that a script regenerates, stamped with the commit and the
# machine: docs/accuracy-tables.md (`vgas accuracy` on ten regimes; ~30-60 min on 2 cores).
# REGIMES=... regenerates only those (scripts/accuracy-tables lists them).
docs-tables: build
	VGAS=$(VGAS) sh scripts/accuracy-tables $(REGIMES)

# The fast tests (ctest label `fast`: all but Catch's [slow]) under AddressSanitizer and
# UndefinedBehaviorSanitizer, gcc from Debian, in a build folder of their own (docs/sanitizers.md).
# Not part of `make test`. Open MPI is left out: its own allocations are not ours to check; so is
# the Python module (an ASan-built extension needs the sanitizer preloaded into the interpreter).
ASAN_BUILD ?= build-asan
ASAN_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=1 \
            UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
test-asan: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVGAS_SANITIZE=ON -DVGAS_MPI=OFF -DVGAS_PYTHON=OFF \
	      -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++
	cmake --build $(ASAN_BUILD) -j$(JOBS)
	cd $(ASAN_BUILD) && $(ASAN_ENV) ctest -L fast --output-on-failure -j$(JOBS) --timeout 1500

# libFuzzer on the scene loader, the --set parser and whole command lines under --dry-run (fuzz/,
# docs/sanitizers.md), clang from Debian, FUZZ_SECONDS each. Seeds: the shipped scenes, a few
# overrides and command lines, copied into the build folder; what a fuzzer finds is left there as
# crash-*/timeout-* files. `make fuzz-cli-run FUZZ_RUNS=1000000` (after `make fuzz`) runs the command-line target alone.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_FLAGS = -max_total_time=$(FUZZ_SECONDS) -timeout=10 -max_len=8192 -dict=$(CURDIR)/fuzz/scene.dict -print_final_stats=1
fuzz:
	bash scripts/install-deps --clang
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVGAS_FUZZ=ON -DVGAS_MPI=OFF -DVGAS_PYTHON=OFF -DBUILD_TESTING=OFF \
	      -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
	cmake --build $(FUZZ_BUILD) -j$(JOBS) --target fuzz_scene_text fuzz_set_override fuzz_cli_argv
	mkdir -p $(FUZZ_BUILD)/corpus/scene $(FUZZ_BUILD)/corpus/set $(FUZZ_BUILD)/corpus/argv $(FUZZ_BUILD)/findings
	cp data/scenes/*.toml data/scenes/*/*.toml $(FUZZ_BUILD)/corpus/scene/
	cp fuzz/seeds/set/* $(FUZZ_BUILD)/corpus/set/
	cp fuzz/seeds/argv/* $(FUZZ_BUILD)/corpus/argv/
	cd $(FUZZ_BUILD)/findings && ../fuzz/fuzz_scene_text $(FUZZ_FLAGS) ../corpus/scene
	cd $(FUZZ_BUILD)/findings && ../fuzz/fuzz_set_override $(FUZZ_FLAGS) ../corpus/set
	$(MAKE) fuzz-cli-run

# The command-line fuzzer changes its folder at start: absolute paths for its corpus and findings.
# Its timeout is 60 s, not 10: a legal grid of up to 10^4 points validates every point's scene
# (0.45 s for 5192 points in Release, 11 s under ASan and coverage: a timeout at 10 s that is no hang).
FUZZ_RUNS ?= -1
FUZZ_CLI_FLAGS = -max_total_time=$(FUZZ_SECONDS) -runs=$(FUZZ_RUNS) -timeout=60 -max_len=4096 -close_fd_mask=3 \
                 -dict=$(CURDIR)/fuzz/argv.dict -artifact_prefix=$(CURDIR)/$(FUZZ_BUILD)/findings/ -print_final_stats=1
fuzz-cli-run:
	$(FUZZ_BUILD)/fuzz/fuzz_cli_argv $(FUZZ_CLI_FLAGS) $(CURDIR)/$(FUZZ_BUILD)/corpus/argv < /dev/null

bench: build
	$(VGAS) bench particles --json results/bench/particles.json
	$(VGAS) bench dsmc --json results/bench/dsmc.json
	$(VGAS) bench hydro --json results/bench/hydro.json

clean:
	rm -rf $(BUILD)
