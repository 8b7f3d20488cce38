# The two commands of the README: `make report` and `make test`. Each installs the missing
# Debian packages it needs first (.ci/setup: the program's for the report, the tests' too for
# the tests), then configures and builds a Release build under build/.
BUILD ?= build
JOBS  ?= $(shell nproc)
# More CMake options, e.g. CMAKE_ARGS=-DSPACEARM_WERROR=ON (CI's).
CMAKE_ARGS ?=

.PHONY: report test build program setup setup-program readme-picture bench bench-scaling format clean

setup-program:
	@bash .ci/setup program

setup:
	@bash .ci/setup program test

# A first configure is for the program alone (no GoogleTest, Benchmark or fontconfig needed);
# `make build` turns the tests on in the same folder.
$(BUILD)/CMakeCache.txt: | setup-program
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF $(CMAKE_ARGS)

# Everything (tests and benchmarks too), for `make test`.
build: setup $(BUILD)/CMakeCache.txt
	@cmake -S . -B $(BUILD) -DBUILD_TESTING=ON $(CMAKE_ARGS) > /dev/null
	@cmake --build $(BUILD) -j $(JOBS)

# Only what the report needs: the spacearm program (its libraries), not the tests.
program: setup-program $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS) --target spacearm

# Remade only when the program, a scenario, a template or the style changed; a failed run
# leaves the old report in place.
REPORT_INPUTS := $(wildcard assets/scenarios/*.toml templates/*.mustache templates/*/*.mustache) \
                 assets/style.css
# The report is made by a second make once the program is built, so that `make -j report`
# never compares against (or runs) a program that is still being linked.
report: program
	@$(MAKE) --no-print-directory reports/index.html

reports/index.html: $(BUILD)/spacearm $(REPORT_INPUTS)
	@$(BUILD)/spacearm report --out reports --force

# The README's picture: the spatial arm's filmstrip from the default report's frames.
readme-picture: report
	@cp reports/spatial-arm-step/frames/fsmpid-filmstrip.png docs/images/spatial-arm-filmstrip.png

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Google Benchmark, then the report timings of bench/peer-compare.sh: the default report (wall,
# CPU, peak memory), the six paper cases, and the paper-only report beside the Python peer's job.
# The peer's folder: PEER_DIR=... (default ../shared/peers/python); NO_PEER=1 leaves it out.
bench: build
	@$(BUILD)/bench/spacearm_bench
	@SPACEARM=$(BUILD)/spacearm bash bench/peer-compare.sh

# The scaling table of the README (duration, joints, cases, --jobs): a few minutes.
bench-scaling: program
	@SPACEARM=$(BUILD)/spacearm bash bench/scaling.sh

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf $(BUILD)
