#!/bin/sh
# A lab's CI job: build spacearm, report the lab's case, compare the report with the committed
# baseline. The exit status is compare's: 0 nothing moved, 1 something moved (compare/index.html
# shows what), 2 bad input. docs/ci.md explains each step; a test runs this file as it is.
#
#   SPACEARM         the spacearm program; unset: built from SPACEARM_SOURCE into build/
#   SPACEARM_SOURCE  a checkout of spacearm (default: spacearm, e.g. a git submodule)
#   SCENARIO         the lab's scenario file (default: my-case.toml)
#   BASELINE         the committed baseline report (default: baseline)
#   IMAGE_TOLERANCE  the channel difference a pixel may have (default 0: exact)
set -eu

SCENARIO=${SCENARIO:-my-case.toml}
BASELINE=${BASELINE:-baseline}
IMAGE_TOLERANCE=${IMAGE_TOLERANCE:-0}

if [ -z "${SPACEARM:-}" ]; then
  cmake -S "${SPACEARM_SOURCE:-spacearm}" -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF
  cmake --build build -j "$(nproc)" --target spacearm
  SPACEARM=build/spacearm
fi
"$SPACEARM" --version

# The new report; a run that fails (diverges, hits max_steps) stops the job here with status 1.
"$SPACEARM" report "$SCENARIO" --out new

# Last, so that its status is the job's; keep compare/ as an artifact whatever it is.
"$SPACEARM" compare "$BASELINE" new --out compare --image-tolerance "$IMAGE_TOLERANCE"
