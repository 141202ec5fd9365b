#!/usr/bin/env bash
# The tool on a corpus of bad and awkward meshes, generated here: the exact exit status, the
# one-line reason, the repairs reported, and never an output file left after a failure.
# Usage: bad_input_test.sh TOOL [SHARED_DATA_DIR] [FUZZ_DIR]
set -u
tool=$1
data=${2:-}
fuzz=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
run() { # run NAME EXPECTED_STATUS MESSAGE_REGEX command...: status, and stderr matching MESSAGE
  local name=$1 expected=$2 message=$3
  shift 3
  timeout 60 "$@" >"$work/out" 2>"$work/err"
  local status=$?
  if [ "$status" -ne "$expected" ]; then
    failed=$((failed + 1)); echo "FAIL: $name: exit $status, expected $expected"; cat "$work/err"; return
  fi
  if [ -n "$message" ] && ! grep -Eq -- "$message" "$work/err"; then
    failed=$((failed + 1)); echo "FAIL: $name: stderr does not match '$message':"; cat "$work/err"; return
  fi
  if [ "$expected" -eq 1 ] && [ "$(grep -c . "$work/err")" -ne 1 ]; then
    failed=$((failed + 1)); echo "FAIL: $name: the reason is not one line:"; cat "$work/err"; return
  fi
  passed=$((passed + 1))
}
expect() { # expect NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
json() { # json FIELD: the value of a top-level or repairs field of the last --json output
  grep -o "\"$1\": [^,}]*" "$work/out" | head -1 | sed 's/.*: //'
}
off() { printf '%b' "$2" >"$work/$1"; } # off NAME CONTENT

cube_points='8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n'
cube_faces='3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 2 3 7\n3 2 7 6\n3 1 2 6\n3 1 6 5\n3 0 4 7\n3 0 7 3\n'

# Unreadable input: exit 1, one line, nothing written.
out="--seg $work/x.seg --signature $work/x.sig --ply $work/x.ply"
run "missing file" 1 "no such file" "$tool" $out "$work/none.off"
run "a directory" 1 "not a regular file" "$tool" $out "$work"
off empty.off ''
run "empty file" 1 "the file is empty" "$tool" $out "$work/empty.off"
head -c 4096 /dev/urandom >"$work/garbage.off"
run "binary garbage off" 1 "cannot read it as off \(not an OFF file" "$tool" $out "$work/garbage.off"
cp "$work/garbage.off" "$work/garbage.ply"
run "binary garbage ply" 1 "cannot read it as ply" "$tool" $out "$work/garbage.ply"
cp "$work/garbage.off" "$work/garbage.stl"
run "binary garbage stl" 1 "" "$tool" $out "$work/garbage.stl"
off mesh.txt "OFF\n$cube_points$cube_faces"
run "wrong extension" 1 "unknown extension '.txt'" "$tool" $out "$work/mesh.txt"
off truncated.off "OFF\n$cube_points$(printf '%b' "$cube_faces" | head -5 | sed 's/$/\\n/' | tr -d '\n')"
run "truncated off" 1 "cannot read it as off \(truncated: 5 of 12 faces\)" "$tool" $out "$work/truncated.off"
off truncated_points.off "OFF\n8 12 0\n0 0 0\n1 0"
run "truncated in the points" 1 "cannot read it as off" "$tool" $out "$work/truncated_points.off"
off huge_counts.off "OFF\n4000000000 1 0\n0 0 0\n"
run "header announcing 4e9 vertices" 1 "the header announces 4000000001 elements, more than a file of 25 bytes" "$tool" $out "$work/huge_counts.off"
off huge_counts.ply "ply\nformat ascii 1.0\nelement vertex 3000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n"
run "PLY announcing 3e9 vertices" 1 "the header announces 3000000000 elements" "$tool" $out "$work/huge_counts.ply"
off property_first.ply "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n"
run "PLY property before any element" 1 "a PLY property before any element" "$tool" $out "$work/property_first.ply"
off uchar_coordinates.ply "ply\nformat ascii 1.0\nelement vertex 3\nproperty uchar x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
run "PLY coordinates of type uchar" 1 "vertex coordinate x of type uchar" "$tool" $out "$work/uchar_coordinates.ply"
off negative_face_size.off "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-2 0 1\n"
run "negative face size" 1 "face 0 announces -2 vertices" "$tool" $out "$work/negative_face_size.off"
expect "no output after unreadable input" test ! -e "$work/x.seg" -a ! -e "$work/x.sig" -a ! -e "$work/x.ply"

# Invalid geometry.
off nan.off "OFF\n$(printf '%b' "$cube_points" | sed '3s/.*/nan 0 0/' | sed 's/$/\\n/' | tr -d '\n')$cube_faces"
run "NaN coordinate" 1 "a vertex has a non-finite coordinate" "$tool" $out "$work/nan.off"
printf 'v 0 0 0\nv 1 0 0\nv nan 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n' >"$work/nan.obj"
run "NaN coordinate (obj)" 1 "non-finite coordinate|not one" "$tool" $out "$work/nan.obj"
off inf.off "OFF\n$(printf '%b' "$cube_points" | sed '4s/.*/1 inf 0/' | sed 's/$/\\n/' | tr -d '\n')$cube_faces"
run "infinite coordinate" 1 "a vertex has a non-finite coordinate" "$tool" $out "$work/inf.off"
off range.off "OFF\n$cube_points${cube_faces/3 0 2 1/3 0 2 9}"
run "index out of range" 1 "face 0 refers to vertex 9 of 8" "$tool" $out "$work/range.off"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 9\n' >"$work/range.obj"
run "index out of range (obj)" 1 "refers to vertex 8 of 4|out of range" "$tool" $out "$work/range.obj"
off negative.off "OFF\n$cube_points${cube_faces/3 0 2 1/3 0 2 -1}"
run "negative index" 1 "line 11: '-1' is not a vertex index" "$tool" $out "$work/negative.off"
off nofaces.off "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"
run "zero faces" 1 "a point cloud of 3 points: this tool needs a surface mesh" "$tool" $out "$work/nofaces.off"
printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n' >"$work/cloud.ply"
run "a PLY point cloud" 1 "a point cloud of 4 points: this tool needs a surface mesh" "$tool" $out "$work/cloud.ply"
off flat.off "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"
run "coplanar: no volume" 1 "a flat surface: all 4 points lie in one plane, so it encloses no volume" "$tool" $out "$work/flat.off"
off line.off "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n"
run "collinear: no volume" 1 "all 3 points lie on one line" "$tool" $out "$work/line.off"
off point.off "OFF\n3 1 0\n1 1 1\n1 1 1\n1 1 1\n3 0 1 2\n"
run "coincident points" 1 "no face has three distinct vertices" "$tool" $out "$work/point.off"
off degenerate_only.off "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n3 1 1 2\n"
run "only degenerate faces" 1 "no face has three distinct vertices" "$tool" $out "$work/degenerate_only.off"
expect "no output after invalid geometry" test ! -e "$work/x.seg" -a ! -e "$work/x.sig" -a ! -e "$work/x.ply"

# Awkward but usable: repaired, one output line per input face.
lines() { test "$(wc -l <"$1")" -eq "$2"; }
off cube.off "OFF\n$cube_points$cube_faces"
run "clean cube" 0 "" "$tool" --json --seg "$work/cube.seg" "$work/cube.off"
expect "clean cube: nothing repaired" test "$(json merged_points)$(json holes_closed)$(json reoriented)" = "00false"
off degenerate.off "OFF\n8 15 0\n$(printf '%b' "$cube_points" | tail -n +2 | sed 's/$/\\n/' | tr -d '\n')${cube_faces}3 0 0 1\n3 0 2 1\n4 1 2 2 1\n"
run "degenerate and duplicate faces" 0 "2 faces with fewer than 3 distinct vertices dropped" "$tool" --json --seg "$work/deg.seg" "$work/degenerate.off"
expect "degenerate: counts" test "$(json degenerate_faces) $(json duplicate_faces)" = "2 1"
expect "degenerate: one label per input face" lines "$work/deg.seg" 15
expect "degenerate: duplicate labelled as its twin" test "$(sed -n 1p "$work/deg.seg")" = "$(sed -n 14p "$work/deg.seg")"
# The same cube with every vertex repeated per face, as exports with split normals write it.
{
  printf 'OFF\n36 12 0\n'
  printf '%b' "$cube_faces" | while read -r _ a b c; do
    for v in $a $b $c; do printf '%b' "$cube_points" | sed -n "$((v + 2))p"; done
  done
  for f in $(seq 0 11); do echo "3 $((3 * f)) $((3 * f + 1)) $((3 * f + 2))"; done
} >"$work/split.off"
run "duplicate vertices merged" 0 "28 vertices at the position of another merged" "$tool" --json --seg "$work/split.seg" "$work/split.off"
expect "duplicate vertices: one component, no holes" test "$(json components) $(json holes_closed)" = "1 0"
expect "duplicate vertices: labels as the clean cube's" cmp -s "$work/split.seg" "$work/cube.seg"
off quads.off "OFF\n8 6 0\n$(printf '%b' "$cube_points" | tail -n +2 | sed 's/$/\\n/' | tr -d '\n')4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n"
run "quads" 0 "" "$tool" --json --seg "$work/quads.seg" "$work/quads.off"
expect "quads: triangulated, labels per quad" test "$(json polygons_triangulated) $(json triangles)" = "6 12"
expect "quads: 6 labels" lines "$work/quads.seg" 6
# Two cubes apart: two components, labels disjoint.
two_points=$(printf '%b' "$cube_points" | tail -n +2; printf '%b' "$cube_points" | tail -n +2 | awk '{print $1 + 3, $2, $3}')
two_faces=$(printf '%b' "$cube_faces"; printf '%b' "$cube_faces" | awk '{print 3, $2 + 8, $3 + 8, $4 + 8}')
printf 'OFF\n16 24 0\n%s\n%s\n' "$two_points" "$two_faces" >"$work/two.off"
run "two components" 0 "" "$tool" --json --seg "$work/two.seg" "$work/two.off"
expect "two components: 2 parts, one label each" test "$(json components) $(json parts) $(sort -u "$work/two.seg" | wc -l)" = "2 2 2"
expect "two components: labels disjoint" test "$(head -12 "$work/two.seg" | sort -u)" != "$(tail -12 "$work/two.seg" | sort -u)"
# Open: the cube without its top; closed for the inside test, or refused on request.
printf 'OFF\n%b%b' "${cube_points/8 12 0/8 10 0}" "$(printf '%b' "$cube_faces" | sed '3,4d' | sed 's/$/\\n/' | tr -d '\n')" >"$work/open.off"
run "open mesh" 0 "1 holes closed for the inside test" "$tool" --json --seg "$work/open.seg" "$work/open.off"
expect "open mesh: one hole of 4 edges, as many inside voxels as the cube" \
  test "$(json holes_closed) $(json border_edges) $(json inside_voxels)" = "1 4 $("$tool" --json "$work/cube.off" 2>/dev/null | grep -o '"inside_voxels": [0-9]*' | sed 's/.*: //')"
run "open mesh refused" 1 "the mesh is open: 1 holes, 4 border edges" "$tool" --refuse-open --seg "$work/refused.seg" "$work/open.off"
expect "refused: no output" test ! -e "$work/refused.seg"
# Inverted orientation: the same inside, the same labels.
printf 'OFF\n%b%b' "$cube_points" "$(printf '%b' "$cube_faces" | awk '{print 3, $2, $4, $3}' | sed 's/$/\\n/' | tr -d '\n')" >"$work/inverted.off"
run "inverted orientation" 0 "" "$tool" --json --seg "$work/inverted.seg" "$work/inverted.off"
expect "inverted: labels as the cube's" cmp -s "$work/inverted.seg" "$work/cube.seg"
# Non-manifold: two cubes sharing an edge (a non-manifold edge: four faces on it), and two
# sharing only a vertex.
edge_points=$(printf '%b' "$cube_points" | tail -n +2; printf '%b' "$cube_points" | tail -n +2 | awk '{print $1 + 1, $2 + 1, $3}')
printf 'OFF\n16 24 0\n%s\n%s\n' "$edge_points" "$two_faces" >"$work/nm_edge.off"
run "non-manifold edge" 0 "vertices split where the surface is not manifold" "$tool" --json --seg "$work/nm_edge.seg" "$work/nm_edge.off"
expect "non-manifold edge: two components" test "$(json components) $(json reoriented)" = "2 true"
vertex_points=$(printf '%b' "$cube_points" | tail -n +2; printf '%b' "$cube_points" | tail -n +2 | awk '{print $1 + 1, $2 + 1, $3 + 1}')
printf 'OFF\n16 24 0\n%s\n%s\n' "$vertex_points" "$two_faces" >"$work/nm_vertex.off"
run "non-manifold vertex" 0 "1 vertices split" "$tool" --json --seg "$work/nm_vertex.seg" "$work/nm_vertex.off"
expect "non-manifold vertex: two components" test "$(json components)" = "2"
# Overlapping shells (one cube through another): the union is inside; --check counts the pairs.
overlap_points=$(printf '%b' "$cube_points" | tail -n +2; printf '%b' "$cube_points" | tail -n +2 | awk '{print $1 + 0.5, $2 + 0.25, $3 + 0.25}')
printf 'OFF\n16 24 0\n%s\n%s\n' "$overlap_points" "$two_faces" >"$work/overlap.off"
run "overlapping shells" 0 "pairs of faces intersect" "$tool" --check --json "$work/overlap.off"
expect "overlapping shells: self-intersections counted" test "$(json self_intersections)" -gt 0
# Extreme aspect ratio: a rod 1000 times longer than thick is one voxel thick at 64.
printf 'OFF\n%b%b' "$(printf '%b' "$cube_points" | awk 'NR == 1 {print; next} {print $1 * 1000, $2, $3}' | sed 's/$/\\n/' | tr -d '\n')" "$cube_faces" >"$work/rod.off"
run "rod: one voxel thick" 0 "warning: .* at most 3 voxels across at its thickest.*raise --resolution" "$tool" "$work/rod.off"
printf 'OFF\n%b%b' "$(printf '%b' "$cube_points" | awk 'NR == 1 {print; next} {print $1 * 50, $2, $3}' | sed 's/$/\\n/' | tr -d '\n')" "$cube_faces" >"$work/rod50.off"
run "rod 50:1 at 64" 0 "warning: .* voxels across" "$tool" "$work/rod50.off"
run "rod 50:1 at 1024" 0 "" "$tool" --resolution 1024 "$work/rod50.off"
expect "rod 50:1 at 1024: no warning" test ! -s "$work/err"
# Huge and tiny coordinates: the labels of the unscaled shape.
"$tool" --ply "$work/gen.ply" --seg "$work/gen.seg" >/dev/null 2>&1
for scale in 1e-6 1e6; do
  awk -v s="$scale" 'p && NF == 3 && n < nv {printf "%.17g %.17g %.17g\n", $1 * s, $2 * s, $3 * s; n++; next}
                     /^element vertex/ {nv = $3} /^end_header/ {p = 1} {print}' "$work/gen.ply" >"$work/gen_$scale.ply"
  run "scale $scale" 0 "" "$tool" --seg "$work/gen_$scale.seg" "$work/gen_$scale.ply"
  expect "scale $scale: labels as unscaled" cmp -s "$work/gen_$scale.seg" "$work/gen.seg"
done

# Outputs.
run "unwritable output" 1 "cannot write here" "$tool" --seg /nonexistent/dir/x.seg "$work/cube.off"
run "output is a directory" 1 "is a directory" "$tool" --seg "$work" "$work/cube.off"
run "second output unwritable" 1 "cannot write here" "$tool" --seg "$work/first.seg" --ply /nonexistent/x.ply "$work/cube.off"
expect "first output not left behind" test ! -e "$work/first.seg"
expect "no temporary files left" test -z "$(find "$work" -name '*.tmp~')"
run "memory limit" 1 "would need about .* GB, over the memory limit of 0.00 GB.*--memory-limit" \
  "$tool" --memory-limit 0.001 --seg "$work/mem.seg" "$work/cube.off"
expect "memory limit: no output" test ! -e "$work/mem.seg"
run "memory limit checked before allocating" 1 "a grid of 2048x2048x2048 voxels would need about 1[0-9][0-9].[0-9]* GB" \
  "$tool" --resolution 2048 --memory-limit 100 "$work/cube.off"

# Real open meshes: the teapot (npm), CGAL's mushroom.
if [ -n "$data" ] && [ -f "$data/npm-meshes/teapot.off" ]; then
  run "teapot" 0 "6 holes closed" "$tool" --json --seg "$work/teapot.seg" "$data/npm-meshes/teapot.off"
  expect "teapot: labels per face" lines "$work/teapot.seg" 992
  expect "teapot: parts" test "$(json parts)" -ge 2
fi
# Hostile files (test/make_hostile_files.py), each under a time cap and a cap on the address
# space (but under ASan, which reserves terabytes of it): a reader that allocates without bound,
# or a message that is not the true reason, fails here. The tool alone maps about 200 MB.
capped() { # $(capped MEGABYTES) before a command: the prefix that caps its address space
  [ -n "${ASAN_OPTIONS:-}" ] || echo "prlimit --as=$(($1 << 20)) --"
}
if python3 "$(dirname "$0")/make_hostile_files.py" "$work/hostile" 2e8; then
  h=$work/hostile
  for limit in 0.5 1 4; do
    run "3 MB gzip bomb, --memory-limit $limit" 1 "more than the memory limit|decompression bomb" \
        $(capped 900) "$tool" --memory-limit "$limit" $out "$h/bomb.off.gz"
  done
  run "gzip bomb declaring 100 bytes" 1 "decompression bomb" $(capped 900) "$tool" $out "$h/bomb_lying.off.gz"
  $(capped 900) "$tool" --memory-limit 1 --output-dir "$work/bomb_out" "$h/bomb.off.gz" >/dev/null 2>&1
  expect "gzip bomb in batch mode: exit 1" test $? -eq 1
  expect "gzip bomb in batch mode: reported as an error" grep -q '"status": "error"' "$work/bomb_out/summary.jsonl"
  # 200 MB read in one buffer of its size, not three.
  run "200 MB of spaces and a tetrahedron" 0 "" $(capped 700) "$tool" --grids 1 "$h/spaces.off"
  run "200 MB, --memory-limit 0.1" 1 "more than the memory limit" "$tool" --memory-limit 0.1 "$h/spaces.off"
  # Coordinates far from 1 are computed with at the shape's size: a tetrahedron is one part.
  for scale in 1e-300 1e-200 1e100 1e160 1e200 1e300; do
    run "tetrahedron scaled by $scale" 0 "" "$tool" --seg "$work/t.seg" "$h/tetra_$scale.off"
    expect "tetrahedron scaled by $scale: one part" test "$(sort -u "$work/t.seg" | wc -l)" -eq 1
  done
  rm -rf "$h"
else
  failed=$((failed + 1)); echo "FAIL: make_hostile_files.py"
fi

# The fuzzer's seed corpus and the inputs it found crashing (fixed since): exit 0 or 1, never a
# signal, a hang or a sanitizer abort, within 1 GB of address space.
if [ -n "$fuzz" ]; then
  for f in "$fuzz"/corpus/* "$fuzz"/regressions/*; do
    [ -f "$f" ] || continue
    case "$f" in *.off|*.obj|*.ply|*.stl) input=$f ;; *)
      # Regressions are saved without an extension: read them as the fuzzer did.
      ext=obj
      head -c 3 "$f" | grep -q ply && ext=ply
      head -c 8 "$f" | grep -q OFF && ext=off
      head -c 5 "$f" | grep -q solid && ext=stl
      [ "$(head -c 1 "$f" | tr -d '\0' | wc -c)" -eq 0 ] && ext=stl # binary STL, as the fuzzer tells it
      input="$work/regression.$ext"
      cp "$f" "$input" ;;
    esac
    timeout 60 $(capped 1024) "$tool" --resolution 16 "$input" >/dev/null 2>"$work/err"
    status=$?
    if [ "$status" -le 1 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: fuzz input $f: exit $status"; head -3 "$work/err"; fi
  done
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
