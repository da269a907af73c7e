# flange — quick start:
#   make demo   install what is missing, build, run the demo on shipped data
#   make test   install what is missing, build, run the whole test suite
#   make install PREFIX=...   install the demo build's commands and data
BUILD ?= build
RELEASE ?= build-release
JOBS ?= 2
OUT ?= out/demo
WERROR ?= OFF
SANITIZE_BUILD ?= build-sanitize
DEMO_BUILD ?= build-demo
FLANGE = $(DEMO_BUILD)/tools/flange

.PHONY: deps configure build programs demo install test test-sanitize bench clean

deps:
	./scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFLANGE_WERROR=$(WERROR)

build: configure
	cmake --build $(BUILD) -j$(JOBS)

# the demo builds the programs (flange, flange-run, flange-scan; not the
# tests and benchmarks), optimised but without debug information, which is a
# quarter of the compile time (its own build folder: `make test` keeps
# RelWithDebInfo); `make install` installs that build
programs: deps
	cmake -S . -B $(DEMO_BUILD) -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" \
	  "-DCMAKE_C_FLAGS_RELEASE=-O2 -DNDEBUG" -DFLANGE_BUILD_TESTS=OFF -DFLANGE_BUILD_BENCH=OFF -DFLANGE_WERROR=$(WERROR)
	cmake --build $(DEMO_BUILD) -j$(JOBS) --target flange flange-run flange-scan

demo: programs
	./scripts/demo.sh $(FLANGE) $(OUT)

# make install PREFIX=$HOME/.local: the commands in PREFIX/bin, the shipped
# profiles, vehicles, scenarios, tracks, scan examples and the docs in
# PREFIX/share/flange
PREFIX ?= /usr/local
install: programs
	cmake --install $(DEMO_BUILD) --prefix "$(PREFIX)"

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

# the suite under AddressSanitizer and UndefinedBehaviorSanitizer: -O1 with
# assertions on, Eigen asserting on any allocation in the measured stretches
# (warnings are not errors here: GCC 12's -Wmaybe-uninitialized misfires in
# CGAL's headers under the sanitizers; `make test WERROR=ON` holds the line)
test-sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" \
	  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g" -DFLANGE_SANITIZE=ON -DFLANGE_EIGEN_NO_MALLOC=ON -DFLANGE_BUILD_BENCH=OFF \
	  -DFLANGE_WERROR=OFF
	cmake --build $(SANITIZE_BUILD) -j$(JOBS)
	cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j$(JOBS)

bench: deps
	cmake -S . -B $(RELEASE) -DCMAKE_BUILD_TYPE=Release -DFLANGE_BUILD_TESTS=OFF
	cmake --build $(RELEASE) -j$(JOBS) --target profiles_bench contact_bench tracks_bench runtime_bench render_bench creep_bench analysis_bench stability_bench scan_bench
	$(RELEASE)/bench/profiles_bench
	$(RELEASE)/bench/contact_bench
	$(RELEASE)/bench/tracks_bench
	$(RELEASE)/bench/runtime_bench
	$(RELEASE)/bench/render_bench
	$(RELEASE)/bench/creep_bench
	$(RELEASE)/bench/analysis_bench
	$(RELEASE)/bench/stability_bench
	$(RELEASE)/bench/scan_bench

clean:
	rm -rf $(BUILD) $(RELEASE) $(SANITIZE_BUILD) $(DEMO_BUILD) out
