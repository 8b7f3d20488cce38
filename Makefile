# The two commands of the README: `make report` and `make test`. Both install the missing
# Debian packages first (.ci/setup), then configure and build a Release build under build/.
BUILD ?= build
JOBS  ?= $(shell nproc)

.PHONY: report test build program setup bench bench-scaling format clean

setup:
	@bash .ci/setup

$(BUILD)/CMakeCache.txt: | setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

# Everything (tests and benchmarks too), for `make test`.
build: setup $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS)

# Only what the report needs: the spacearm program (its libraries), not the tests.
program: setup $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS) --target spacearm

# Remade only when the program, a scenario, a template or the style changed; a failed run
# leaves the old report in place.
REPORT_INPUTS := $(wildcard assets/scenarios/*.toml templates/*.mustache templates/*/*.mustache) \
                 assets/style.css
report: program reports/index.html

reports/index.html: $(BUILD)/spacearm $(REPORT_INPUTS)
	@$(BUILD)/spacearm report --out reports --force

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
