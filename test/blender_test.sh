#!/usr/bin/env bash
# The Blender add-on in Debian's Blender, headless: blender_test.py installs the add-on's zip,
# segments CGAL's elephant (imported as OBJ) and compares the face attribute `part` with the
# tool's labels. Skips (exit 77) without Blender or the sample meshes.
# Usage: blender_test.sh TOOL ADDON_ZIP MESH_DIR [PICTURE.png]
set -u
tool=$1 addon=$2 meshes=$3 picture=${4:-}
if ! command -v blender >/dev/null; then
  echo "blender is not installed (Debian package blender; scripts/setup installs it): skipped"
  exit 77
fi
if [ ! -f "$meshes/elephant.off" ]; then
  echo "CGAL's elephant.off is not in '$meshes': skipped"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
[ -n "$picture" ] || picture=$work/parts.png
# The elephant as OBJ, vertices and faces in the OFF's order.
awk 'NF == 0 || $1 ~ /^#/ { next } !header { header = 1; next } !counts { counts = 1; nv = $1; next }
     nv > 0 { print "v", $1, $2, $3; nv--; next }
     { line = "f"; for(i = 2; i <= $1 + 1; i++) line = line " " $i + 1; print line }' \
    "$meshes/elephant.off" > "$work/elephant.obj"
"$tool" --seg "$work/tool.seg" "$work/elephant.obj" >/dev/null || exit 1
# Workbench renders through OpenGL: a virtual display where there is none.
run=()
[ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null && run=(xvfb-run -a)
BLENDER_USER_SCRIPTS=$work/scripts timeout 600 "${run[@]}" blender -b --factory-startup \
    --python "$(dirname "$0")/blender_test.py" -- "$addon" "$work/elephant.obj" "$work/tool.seg" "$picture" \
    >"$work/log" 2>&1
status=$?
grep "^blender_test\|Error\|Traceback\|AssertionError" "$work/log"
if [ $status -ne 0 ]; then
  echo "FAIL: blender exited with $status"
  tail -40 "$work/log"
  exit 1
fi
[ -s "$picture" ] || { echo "FAIL: no picture"; exit 1; }
echo "blender add-on: ok"
