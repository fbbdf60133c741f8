# rampart: `make demo` and `make test` set up everything they need on a
# Debian 12 machine (apt packages, as root or through sudo), build, and run.

BUILD_DIR ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
DEMO_CASE ?= cases/compare.toml
DEMO_OUT ?= out/demo

# Debian 12 packages the demo needs: the compiler, CMake and the libraries
# the rampart binary links.
DEMO_PACKAGES := g++ cmake make pkg-config \
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev \
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev \
  libsuitesparse-dev libglpk-dev libopenblas-dev libbox2d-dev libcairo2-dev
# What only the tests and checks add: GoogleTest, the format and function
# length checks, the report renderer (Chromium), MPI and Slurm for the
# parameter studies, clang for the fuzz targets, VTK to read the ParaView
# files back, Ipopt for the third LP backend (Debian's package brings Open
# MPI with it, through MUMPS). With them installed, the build also makes
# the tests, `--solver ipopt` and `rampart sweep --mpi`.
TEST_PACKAGES := libgtest-dev clang-format universal-ctags chromium coinor-libipopt-dev \
  libopenmpi-dev openmpi-bin slurmctld slurmd slurm-client munge \
  clang-14 libclang-rt-14-dev python3-vtk9

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: deps deps-demo configure build test test-sanitize fuzz demo bench format format-check clean

# Installs only what is missing of the packages given, so a second run does
# no reinstall.
define install_missing
	@missing=""; \
	for p in $(1); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get update -q && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $$missing; \
	else \
	  echo "dependencies present"; \
	fi
endef

deps-demo:
	$(call install_missing,$(DEMO_PACKAGES))

deps:
	$(call install_missing,$(DEMO_PACKAGES) $(TEST_PACKAGES))

# Configured on every build (a second configure takes a few seconds), so
# that a build folder made by `make demo` finds the test packages `make
# test` installed after it.
configure:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release

build: deps configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The sanitizer suite: libraries, tests and the rampart binary built with
# ASan + UBSan by gcc in their own folder, then every test but the labels
# in SANITIZE_SKIP_LABELS (see docs/benchmarks.md for why and how long).
# The tests matching SANITIZE_NO_LEAK_CHECK (the sweep under mpirun) run
# with every check but the leak check: Open MPI's components leak at
# MPI_Finalize and are unloaded before LeakSanitizer looks, so their
# stacks name no module a suppression could match.
SANITIZE_DIR ?= build-asan
SANITIZE_SKIP_LABELS ?= tradeoff
SANITIZE_NO_LEAK_CHECK ?= ^Sweep\.Mpi
SANITIZE_ASAN := abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
SANITIZE_ENV := LSAN_OPTIONS=suppressions=$(CURDIR)/.ci/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
SANITIZE_CTEST := ctest --output-on-failure -j $(JOBS) \
  $(if $(SANITIZE_SKIP_LABELS),-LE '$(subst $(eval) ,|,$(SANITIZE_SKIP_LABELS))')

$(SANITIZE_DIR)/CMakeCache.txt:
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Release \
	  -DRAMPART_SANITIZE=address,undefined

test-sanitize: deps $(SANITIZE_DIR)/CMakeCache.txt
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && $(SANITIZE_ENV) ASAN_OPTIONS=detect_leaks=1:$(SANITIZE_ASAN) \
	  $(SANITIZE_CTEST) -E '$(SANITIZE_NO_LEAK_CHECK)'
	cd $(SANITIZE_DIR) && $(SANITIZE_ENV) ASAN_OPTIONS=detect_leaks=0:$(SANITIZE_ASAN) \
	  $(SANITIZE_CTEST) -R '$(SANITIZE_NO_LEAK_CHECK)'

fuzz: deps
	fuzz/run_campaign.sh $(FUZZ_RUNS)

demo: deps-demo configure
	cmake --build $(BUILD_DIR) -j $(JOBS) --target rampart
	$(BUILD_DIR)/rampart run $(DEMO_CASE) --out $(DEMO_OUT)
	@echo "demo report: $(DEMO_OUT)/report.html (and summary.json, comparison.csv, K_vs_dH.png/pdf/svg)"

bench: build
	$(BUILD_DIR)/bench_packing
	$(BUILD_DIR)/bench_dem
	$(BUILD_DIR)/bench_dlo
	$(BUILD_DIR)/bench_biaxial
	$(BUILD_DIR)/bench_blocks

FORMAT_FILES = $(shell git ls-files '*.cpp' '*.hpp' '*.hpp.in' 2>/dev/null)

format:
	clang-format -i $(FORMAT_FILES)

format-check:
	@clang-format --dry-run --Werror $(FORMAT_FILES)

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) build-fuzz
