# flange — quick start:
#   make demo   install what is missing, build, run the demo on shipped data
#   make test   install what is missing, build, run the whole test suite
BUILD ?= build
RELEASE ?= build-release
JOBS ?= 2
OUT ?= out/demo
FLANGE = $(BUILD)/tools/flange

.PHONY: deps configure build demo test bench clean

deps:
	./scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo

build: configure
	cmake --build $(BUILD) -j$(JOBS)

demo: build
	./scripts/demo.sh $(FLANGE) $(OUT)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

bench: deps
	cmake -S . -B $(RELEASE) -DCMAKE_BUILD_TYPE=Release -DFLANGE_BUILD_TESTS=OFF
	cmake --build $(RELEASE) -j$(JOBS) --target profiles_bench contact_bench tracks_bench runtime_bench render_bench
	$(RELEASE)/bench/profiles_bench
	$(RELEASE)/bench/contact_bench
	$(RELEASE)/bench/tracks_bench
	$(RELEASE)/bench/runtime_bench
	$(RELEASE)/bench/render_bench

clean:
	rm -rf $(BUILD) $(RELEASE) out
