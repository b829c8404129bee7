# terraplan: the two commands of the README, from a fresh Debian 12 machine.
#   make demo   installs what is missing, builds, benchmarks every planner on the bundled demo maps
#               (roads, terrain, and the car on the vehicle map, with a point and a car picture)
#   make test   installs what is missing, builds, runs the tests (plain and ASan+UBSan builds)
#   make fuzz   builds the libFuzzer targets with clang and runs each for FUZZ_TIME seconds
#   make format applies .clang-format to the tracked C++ files; make format-check only checks
JOBS ?= $(shell nproc)
BUILD ?= build
ASAN_BUILD ?= build-asan
DEMO_OUT ?= results/demo
FUZZ_BUILD ?= build-fuzz
FUZZ_TIME ?= 30

.PHONY: setup build demo test test-plain test-asan fuzz bench paper format format-check clean

setup:
	bash scripts/setup.sh

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j$(JOBS)

demo: build
	$(BUILD)/apps/terraplan bench maps/demo.cfg --output $(DEMO_OUT)/roads --overwrite
	$(BUILD)/apps/terraplan bench maps/demo_terrain.cfg --output $(DEMO_OUT)/terrain --overwrite
	$(BUILD)/apps/terraplan bench maps/demo_vehicle.cfg --output $(DEMO_OUT)/vehicle --overwrite
	mkdir -p $(DEMO_OUT)/plans  # not in a bench's results folder: bench --overwrite refuses files it did not write
	$(BUILD)/apps/terraplan plan --map maps/data/demo_vehicle.tif --start 40,26 --goal 280,145 \
	  --image $(DEMO_OUT)/plans/point.png --path $(DEMO_OUT)/plans/point.csv
	$(BUILD)/apps/terraplan plan --map maps/data/demo_vehicle.tif --vehicle car --start 40,26,180 \
	  --goal 280,145,0 --planner BITstar --time 10 --seed 1 \
	  --image $(DEMO_OUT)/plans/car.png --path $(DEMO_OUT)/plans/car.csv

test: test-plain test-asan

test-plain: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

# The same tests built with AddressSanitizer and UndefinedBehaviorSanitizer (no benchmarks,
# no install test: the sanitizer runtime is not for installed libraries).
test-asan: setup
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTERRAPLAN_SANITIZE=ON -DTERRAPLAN_BUILD_BENCH=OFF
	cmake --build $(ASAN_BUILD) -j$(JOBS)
	cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j$(JOBS) -E '^install\.'

# libFuzzer (clang, ASan + UBSan) on every input reader, FUZZ_TIME seconds each, starting from the
# seeds and regressions in tests/fuzz/<target>/ (copied: the checked-in corpus is not changed).
# Fails if any target finds a crash; the crashing input is left in $(FUZZ_BUILD)/artifacts/.
fuzz: setup
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DTERRAPLAN_FUZZ=ON -DBUILD_TESTING=OFF -DTERRAPLAN_BUILD_BENCH=OFF -DTERRAPLAN_WERROR=OFF
	cmake --build $(FUZZ_BUILD) -j$(JOBS) --target terraplan_fuzz_targets
	bash scripts/run-fuzz.sh $(FUZZ_BUILD) $(FUZZ_TIME)

# clang-format (.clang-format) over every tracked C++ file: format rewrites them in place,
# format-check lists the files that differ and fails (CI runs it before the tests).
CXX_FILES = git ls-files -z '*.h' '*.cpp'
format: setup
	$(CXX_FILES) | xargs -0 clang-format -i

format-check: setup
	$(CXX_FILES) | xargs -0 clang-format --dry-run -Werror

bench: build
	$(BUILD)/bench/grid_bench ../shared/paper 25

# The paper's Tables I and II (needs ../shared/paper).
paper: build
	$(BUILD)/apps/terraplan bench configs/paper_2d.cfg --overwrite
	$(BUILD)/apps/terraplan bench configs/paper_3d.cfg --overwrite

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD) results
