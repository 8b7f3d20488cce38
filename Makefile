# The two commands of the README: `make report` and `make test`. Both install the missing
# Debian packages first (.ci/setup), then configure and build a Release build under build/.
BUILD ?= build
JOBS  ?= $(shell nproc)

.PHONY: report test build setup bench format clean

setup:
	@bash .ci/setup

$(BUILD)/CMakeCache.txt: | setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: setup $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS)

# Remade only when the program or a scenario changed; a failed run leaves the old output.
SCENARIOS := $(wildcard assets/scenarios/*.toml)
report: build reports/.made

reports/.made: $(BUILD)/spacearm $(SCENARIOS)
	@$(BUILD)/spacearm run --out reports
	@touch $@

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	@$(BUILD)/bench/spacearm_bench

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf $(BUILD)
