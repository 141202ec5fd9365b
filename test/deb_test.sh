#!/usr/bin/env bash
# The Debian package: `cpack -G DEB` from the build, its declared dependencies, and its content
# unpacked into a scratch root (`dpkg -x`) used as a user would: find_package(CGAL_ext) from an
# outside project, poisson_segment, and `import poisson_segmentation`. Usage: deb_test.sh BUILD_DIR
set -euo pipefail
build=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$build" && cpack -G DEB -B "$work/package" >/dev/null)
deb=$(ls "$work"/package/cgal-ext-poisson_*.deb)
echo "package: $(basename "$deb")"
depends=$(dpkg-deb -f "$deb" Depends)
for needed in libcgal-dev libeigen3-dev libboost-graph-dev libgmp-dev libmpfr-dev libstdc++6 zlib1g; do
  case "$depends" in *"$needed"*) ;; *) echo "FAIL: Depends lacks $needed: $depends"; exit 1 ;; esac
done
dpkg -x "$deb" "$work/root"
root="$work/root/usr"
test -f "$root/include/CGAL_ext/poisson_segmentation.h"
test -f "$root/lib/cmake/CGAL_ext/CGAL_extConfig.cmake"
test -x "$root/bin/poisson_segment"
# At -O1: this tests the package, not the optimizer, and CGAL's templates compile in less time.
cmake -S "$here/outside_project" -B "$work/outside" -DCMAKE_PREFIX_PATH="$root" -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" >/dev/null
cmake --build "$work/outside" >/dev/null
"$root/bin/poisson_segment" --ply "$work/torso.ply" >/dev/null
"$work/outside/uses_cgal_ext" "$work/torso.ply" 6
python=$(ls -d "$root"/lib/python3/dist-packages 2>/dev/null || true)
if dpkg-deb -c "$deb" | grep -q "poisson_segmentation.*\.so"; then
  case "$depends" in *python3-numpy*) ;; *) echo "FAIL: Depends lacks python3-numpy"; exit 1 ;; esac
  PYTHONPATH="$python" /usr/bin/python3 -c '
import sys, poisson_segmentation as ps
v, f = ps.read(sys.argv[1])
print("python from the package:", len(f), "faces,", ps.segment(v, f).max() + 1, "parts")' "$work/torso.ply"
else
  echo "the package has no Python module (built without pybind11)"
fi
