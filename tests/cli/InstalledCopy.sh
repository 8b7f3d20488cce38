#!/bin/sh
# The installed program, run from another folder with the build tree out of reach: it makes the
# same report of a short case as the build's own copy (figures, frames and pages byte for byte).
# Usage: InstalledCopy.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -eu
build=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work/run"
cmake --install "$build" --prefix "$work/prefix" --component Unspecified >/dev/null
cp "$source/tests/cli/short-case.toml" "$work/run/"
# The copy under test, moved once more: nothing may depend on where it was installed either.
mv "$work/prefix/bin/spacearm" "$work/run/spacearm"
cd "$work/run"
./spacearm --version
./spacearm report short-case.toml --out installed --jobs 2
"$build/spacearm" report short-case.toml --out built --jobs 2
for f in index.html short-case/index.html; do test -s "installed/$f"; done
# The two reports, compared whole.
diff -r installed built
echo "installed copy: same report as the build's"
