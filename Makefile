# The two commands of the README: `make run` and `make test`.
BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
# ccache (used by CMakeLists.txt where installed) keys on paths relative to the checkout, so
# that another clone of the same commit (a CI run) reuses what was compiled here.
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := true

.PHONY: all run test test-sanitizers test-tsan fuzz deps hooks configure build format clean package docs

all: build

deps:
	@scripts/install-deps

# The repository's hooks (.githooks: commit subjects of at most 72 characters), in a clone.
hooks:
	@if [ -d .git ] && [ "$$(git config core.hooksPath)" != .githooks ]; then \
	  git config core.hooksPath .githooks; fi

configure: deps hooks
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# A Debian package of the program, the library and its CMake package files, the catalogue and
# the examples (CPack; README, "Install from the package"): build/accelcal_VERSION_ARCH.deb.
package: build
	@cd $(BUILD_DIR) && cpack -G DEB

# The API reference of the installed headers (Doxygen, docs/Doxyfile): any warning fails it.
docs: deps
	@mkdir -p $(BUILD_DIR)/docs
	@(cat docs/Doxyfile; echo "OUTPUT_DIRECTORY = $(BUILD_DIR)/docs/api") | doxygen -
	@echo "API reference: $(BUILD_DIR)/docs/api/html/index.html"

run: build
	@$(BUILD_DIR)/apps/accelcal/accelcal demo --force --report $(BUILD_DIR)/yu-xiong-2018-report.html

# The store's tests run on SQLite and on a PostgreSQL server of the suite's own (127.0.0.1,
# started and removed by scripts/with-postgresql).
# The seed's report as headless Chromium rendered it is kept; its paths end the log.
test: build
	@scripts/with-postgresql ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)
	@for f in $(BUILD_DIR)/tests/report/artifacts/report.png \
	  $(BUILD_DIR)/tests/report/artifacts/report.pdf; do \
	  test -f "$$f" && echo "report artifact: $$(realpath "$$f") ($$(stat -c %s "$$f") bytes)"; \
	done; true

# The whole suite again, built with AddressSanitizer and UndefinedBehaviorSanitizer (any report
# fails the test that caused it); the benchmarks are left out. Warnings are not errors here:
# GCC's flow analysis under instrumentation reports false ones in libstdc++ (std::regex); the
# Release build keeps -Werror.
SAN_DIR ?= build-sanitizers
SAN_FLAGS = -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
test-sanitizers: deps
	@cmake -S . -B $(SAN_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DACCELCAL_BUILD_BENCH=OFF \
	  -DACCELCAL_WERROR=OFF \
	  -DCMAKE_CXX_FLAGS="$(SAN_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="$(SAN_FLAGS)" >/dev/null
	@cmake --build $(SAN_DIR) -j $(JOBS)
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  scripts/with-postgresql ctest --test-dir $(SAN_DIR) --output-on-failure -j $(JOBS)

# The station, store and web-view tests again, built with ThreadSanitizer: the sequencer, the
# simulated station's server threads, leases, two stations writing one database at once, and
# serve's connection pool beside a running campaign. A report fails the test (exit code 66).
TSAN_DIR ?= build-tsan
TSAN_FLAGS = -fsanitize=thread -fno-omit-frame-pointer
TSAN_TESTS = StoreTest|StoreLocation|SimServer|SimStation|StationFaults|StationLeases|FaultCampaign|CliStation|CliDb|ServeInChromium|CliServe|ServeOptions|LiveRunView
# Races are looked for in accelcal's own (instrumented) code: the Debian libraries it links, built
# without ThreadSanitizer, synchronise in ways TSan cannot see (cpp-httplib's workers serving
# several connections at once were reported inside the library's memcmp and operator new), so
# their calls into TSan's interceptors are not checked (ignore_noninstrumented_modules).
test-tsan: deps
	@cmake -S . -B $(TSAN_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DACCELCAL_BUILD_BENCH=OFF \
	  -DACCELCAL_WERROR=OFF \
	  -DCMAKE_CXX_FLAGS="$(TSAN_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="$(TSAN_FLAGS)" >/dev/null
	@cmake --build $(TSAN_DIR) -j $(JOBS) --target accelcal unit_store unit_sim_server \
	  cli_station_faults cli_accelcal unit_live
	@TSAN_OPTIONS=halt_on_error=1:exitcode=66:second_deadlock_stack=1:ignore_noninstrumented_modules=1 \
	  scripts/with-postgresql ctest --test-dir $(TSAN_DIR) --output-on-failure -j $(JOBS) \
	  -R '$(TSAN_TESTS)'

# The libFuzzer targets (clang), each run FUZZ_SECONDS on a seed corpus of the project's files.
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_FLAGS = -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g -O1
fuzz: deps
	@CC=clang CXX=clang++ cmake -S . -B $(FUZZ_DIR) -G Ninja -DCMAKE_BUILD_TYPE=None \
	  -DACCELCAL_BUILD_FUZZ=ON -DACCELCAL_BUILD_TESTS=OFF -DACCELCAL_BUILD_BENCH=OFF \
	  -DACCELCAL_WERROR=OFF -DCMAKE_CXX_FLAGS="$(FUZZ_FLAGS)" >/dev/null
	@cmake --build $(FUZZ_DIR) -j $(JOBS) --target fuzz_tumble_csv fuzz_model_file \
	  fuzz_station_files fuzz_scpi fuzz_allan fuzz_dcc
	@scripts/run-fuzz $(FUZZ_DIR) $(FUZZ_SECONDS)

format:
	@scripts/check-format --fix

clean:
	rm -rf $(BUILD_DIR) $(SAN_DIR) $(TSAN_DIR) $(FUZZ_DIR)
