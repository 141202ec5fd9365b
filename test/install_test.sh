#!/usr/bin/env bash
# Installs the build into a scratch prefix and builds and runs test/outside_project against it
# with find_package(CGAL_ext): the package as a user gets it. Usage: install_test.sh BUILD_DIR
set -euo pipefail
build=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -f "$work/prefix/lib/cmake/CGAL_ext/CGAL_extConfig.cmake"
test -f "$work/prefix/include/CGAL_ext/poisson_segmentation.h"
test -x "$work/prefix/bin/poisson_segment"
# At -O1: this tests the package, not the optimizer, and CGAL's templates compile in less time.
cmake -S "$here/outside_project" -B "$work/outside" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" >/dev/null
cmake --build "$work/outside" >/dev/null
# The installed tool's generated torso with five limbs: six parts.
"$work/prefix/bin/poisson_segment" --ply "$work/torso.ply" >/dev/null
"$work/outside/uses_cgal_ext" "$work/torso.ply" 6
