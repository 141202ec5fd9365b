#!/usr/bin/env bash
# The command-line tool's contract: exit codes, messages, outputs in the input's face order,
# quads, and no partial output on failure. Usage: tool_test.sh TOOL [SAMPLE_MESH_DIR]
set -u
tool=$1
meshes=${2:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
check() { # check NAME EXPECTED_STATUS command...
  local name=$1 expected=$2
  shift 2
  "$@" >"$work/out" 2>"$work/err"
  local status=$?
  if [ "$status" -eq "$expected" ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL: $name: exit $status, expected $expected"
    cat "$work/err"
  fi
}
expect() { # expect NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}

check "help" 0 "$tool" --help
expect "help text" grep -q -- "--voxelizer" "$work/out"
# The manual's option list is the help text itself.
manual="$(dirname "$0")/../doc/tool.md"
awk '/^## poisson_segment/ { on = 1; next } on && /^```/ { if (inside) exit; inside = 1; next } inside' "$manual" >"$work/manual_help"
expect "doc/tool.md lists the options as --help does" cmp -s "$work/out" "$work/manual_help"
check "unknown option" 2 "$tool" --frobnicate
expect "unknown option message" grep -q "unknown option" "$work/err"
check "bad resolution" 2 "$tool" --resolution abc
check "bad voxelizer" 2 "$tool" --voxelizer magic
check "missing value" 2 "$tool" --ring
check "missing file" 1 "$tool" "$work/none.off"
expect "missing file message" grep -q "no such file" "$work/err"
check "directory" 1 "$tool" "$work"
printf 'this is not a mesh\n\x01\x02\x03' >"$work/garbage.off"
check "garbage" 1 "$tool" "$work/garbage.off"
printf 'OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n' >"$work/truncated.off"
check "truncated" 1 "$tool" "$work/truncated.off"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n' >"$work/range.off"
check "index out of range" 1 "$tool" "$work/range.off"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$work/flat.off"
check "no volume, output asked" 1 "$tool" --signature "$work/flat.sig" "$work/flat.off"
expect "no partial output" test ! -e "$work/flat.sig"

# A cube of six quads: triangulated on reading, one output line per input face.
cat >"$work/cube.off" <<'CUBE'
OFF
8 6 0
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 2 3 7 6
4 1 2 6 5
4 0 4 7 3
CUBE
check "quads" 0 "$tool" --signature "$work/cube.sig" --ply "$work/cube.ply" --json "$work/cube.off"
expect "one line per quad" test "$(wc -l <"$work/cube.sig")" -eq 6
expect "json fields" grep -q '"faces": 6.*"resolution": 64.*"inside_voxels": [1-9].*"seconds": {"total"' "$work/out"
expect "ply faces" grep -q "element face 6" "$work/cube.ply"
check "unwritable output" 1 "$tool" --signature /nonexistent/dir/x.sig "$work/cube.off"

check "bad method" 2 "$tool" --method magic
check "bad strategy" 2 "$tool" --strategy greedy
check "bad exit threshold" 2 "$tool" --exit-threshold 2
check "quads segmented" 0 "$tool" --seg "$work/cube.seg" "$work/cube.off"
# gzip-compressed input: the same labels; a truncated or mislabelled .gz refused with a reason.
if command -v gzip >/dev/null; then
  gzip -c "$work/cube.off" >"$work/cube_gz.off.gz"
  check "gzip input" 0 "$tool" --seg "$work/cube_gz.seg" "$work/cube_gz.off.gz"
  expect "gzip input: the plain file's labels" cmp -s "$work/cube.seg" "$work/cube_gz.seg"
  head -c 40 "$work/cube_gz.off.gz" >"$work/cut.off.gz"
  check "truncated gzip" 1 "$tool" --seg "$work/cut.seg" "$work/cut.off.gz"
  expect "truncated gzip message" grep -q "truncated gzip data" "$work/err"
  expect "truncated gzip: no output" test ! -e "$work/cut.seg"
  cp "$work/cube.off" "$work/plain.off.gz"
  check "not gzip data" 1 "$tool" "$work/plain.off.gz"
  expect "not gzip message" grep -q "not gzip data" "$work/err"
fi
expect "one label per quad" test "$(wc -l <"$work/cube.seg")" -eq 6

check "generated shape" 0 "$tool" --json --seg "$work/gen.seg"
expect "json segmentation fields" grep -q '"parts": 6.*"decomposition": .*"refinement": ' "$work/out"
expect "labels dense from 0" test "$(sort -n "$work/gen.seg" | uniq | tr '\n' ' ')" = "0 1 2 3 4 5 "
for method in gorelick sdf; do
  check "method $method" 0 "$tool" --method "$method" --seg "$work/gen_$method.seg" --json
done
for threads in 1 3; do
  check "threads $threads" 0 "$tool" --threads "$threads" --json --seg "$work/gen_t$threads.seg" --signature "$work/gen_t$threads.sig"
  expect "threads $threads in the json" grep -q "\"threads\": $threads," "$work/out"
done
expect "any thread count: the same labels" cmp -s "$work/gen_t1.seg" "$work/gen_t3.seg"
expect "any thread count: the same signature" cmp -s "$work/gen_t1.sig" "$work/gen_t3.sig"
expect "any thread count: the default's labels" cmp -s "$work/gen.seg" "$work/gen_t1.seg"
expect "the condition at the centres by default" grep -q '"surface_boundary": false' "$work/out"
expect "the grids' spread in the json" grep -q '"consensus_spread": [0-9]' "$work/out"
check "bad thread count" 2 "$tool" --threads -1
check "surface boundary" 0 "$tool" --surface-boundary --json --seg "$work/gen_sb.seg" --signature "$work/gen_sb.sig"
expect "surface boundary in the json" grep -q '"surface_boundary": true' "$work/out"
expect "surface boundary: another signature" test -n "$(cmp "$work/gen_t1.sig" "$work/gen_sb.sig" 2>&1)"
check "paper strategy" 0 "$tool" --strategy paper --no-refine --seg "$work/gen_paper.seg"
check "signature only" 0 "$tool" --signature-only --seg "$work/none.seg" --signature "$work/gen.sig"
expect "no labels in signature-only mode" test ! -e "$work/none.seg"
if [ -n "$meshes" ] && [ -f "$meshes/elephant.off" ]; then
  for v in aabb zbuffer side-of-mesh; do
    check "elephant $v" 0 "$tool" --voxelizer "$v" --signature "$work/e_$v.sig" "$meshes/elephant.off"
  done
  expect "one line per face" test "$(wc -l <"$work/e_aabb.sig")" -eq "$(sed -n 2p "$meshes/elephant.off" | awk '{print $2}')"
  expect "aabb equals side-of-mesh" cmp -s "$work/e_aabb.sig" "$work/e_side-of-mesh.sig"
  check "elephant deterministic" 0 "$tool" --signature "$work/e_again.sig" "$meshes/elephant.off"
  expect "same output twice" cmp -s "$work/e_aabb.sig" "$work/e_again.sig"
  check "elephant segmented" 0 "$tool" --seg "$work/e1.seg" "$meshes/elephant.off"
  check "elephant segmented again" 0 "$tool" --seg "$work/e2.seg" "$meshes/elephant.off"
  expect "same labels twice" cmp -s "$work/e1.seg" "$work/e2.seg"
  # The hierarchy: one JSON line per label, the faces of each as in the .seg file.
  check "elephant hierarchy" 0 "$tool" --hierarchy "$work/e.json" --seg "$work/e3.seg" "$meshes/elephant.off"
  expect "default labels with --hierarchy" cmp -s "$work/e1.seg" "$work/e3.seg"
  expect "two levels" grep -q '^{"levels": 2, "parts": \[$' "$work/e.json"
  expect "one line per label" test "$(grep -c '^{"label": ' "$work/e.json")" -eq "$(($(sort -n "$work/e3.seg" | tail -1) + 1))"
  expect "a part of level 2" grep -q '"level": 2, "w_diff": ' "$work/e.json"
  if command -v python3 >/dev/null; then
    expect "hierarchy faces are the labels" python3 -c '
import json, sys
h = json.load(open(sys.argv[1])); seg = [int(l) for l in open(sys.argv[2])]
for p in h["parts"]:
    assert all(seg[f] == p["label"] for f in p["faces"])
    assert (p["parent"] == -1) == (p["level"] == 1)
    assert p["parent"] < p["label"]
    assert 1 <= p["support"] <= 5
assert h["parts"][0]["support"] == 5
assert sum(len(p["faces"]) for p in h["parts"]) == len(seg)' "$work/e.json" "$work/e3.seg"
  fi
  # Outputs that carry the parts: PLY face properties, OBJ groups, a mesh per part.
  check "elephant ply, obj, parts" 0 "$tool" --seg "$work/e4.seg" --signature "$work/e4.sig" --ply "$work/e4.ply" \
    --obj "$work/e4.obj" --parts-dir "$work/e4.parts" "$meshes/elephant.off"
  expect "ply: part and quality face properties" grep -q -z 'property uchar blue.property int part.property float quality.end_header' "$work/e4.ply"
  if command -v python3 >/dev/null; then
    expect "ply part = .seg, quality = .sig; obj group = .seg; the parts' faces" python3 -c '
import sys, os
ply, obj, seg, sig, parts = sys.argv[1:]
seg = [int(l) for l in open(seg)]; sig = [float(l) for l in open(sig)]
lines = open(ply).read().split("\n")
end = lines.index("end_header"); nv = int(lines[2].split()[2])
faces = [l.split() for l in lines[end + 1 + nv:end + 1 + nv + len(seg)]]
assert [int(f[-2]) for f in faces] == seg
assert all(abs(float(f[-1]) - w) <= 1e-6 * max(1, abs(w)) for f, w in zip(faces, sig))
group, groups = None, []
for l in open(obj):
    if l.startswith("g part_"): group = int(l[7:])
    elif l.startswith("f "): groups.append(group)
assert groups == seg
files = os.listdir(parts)
assert sorted(files) == sorted("part_%d.off" % l for l in set(seg))
for l in set(seg):
    head = open(os.path.join(parts, "part_%d.off" % l)).read().split("\n")[1].split()
    assert int(head[1]) == seg.count(l)' "$work/e4.ply" "$work/e4.obj" "$work/e4.seg" "$work/e4.sig" "$work/e4.parts"
  fi
  check "the tool reads its own PLY and OBJ" 0 "$tool" --seg "$work/e5.seg" "$work/e4.ply"
  expect "PLY: the same labels" cmp -s "$work/e4.seg" "$work/e5.seg"
  check "the tool reads its OBJ" 0 "$tool" --seg "$work/e6.seg" "$work/e4.obj"
  expect "OBJ: the same labels" cmp -s "$work/e4.seg" "$work/e6.seg"
  check "a part is a mesh" 0 "$tool" "$work/e4.parts/part_0.off"
  touch "$work/e4.parts/part_999.off" "$work/e4.parts/notes.txt"
  check "parts again" 0 "$tool" --depth 1 --parts-dir "$work/e4.parts" "$meshes/elephant.off"
  expect "a stale part is removed, other files kept" test ! -e "$work/e4.parts/part_999.off" -a -e "$work/e4.parts/notes.txt"
  check "elephant depth 1" 0 "$tool" --depth 1 --hierarchy "$work/e1.json" "$meshes/elephant.off"
  expect "one level" grep -q '^{"levels": 1, ' "$work/e1.json"
  expect "no part of level 2" sh -c "! grep -q '\"level\": 2' '$work/e1.json'"
fi
check "depth 0" 2 "$tool" --depth 0
check "part exit threshold out of range" 2 "$tool" --part-exit-threshold 2
check "cut window out of range" 2 "$tool" --cut-window 1
check "concave share out of range" 2 "$tool" --concave-share 1.5
check "cut window 0: the peak face's contour" 0 "$tool" --cut-window 0 --grids 1 --seg "$work/w0.seg"
expect "cut window 0: the torso and five limbs" test "$(sort -u "$work/w0.seg" | wc -l)" -eq 6
check "hierarchy in batch mode" 2 "$tool" --hierarchy "$work/h.json" --output-dir "$work/batch" "$work/cube.off"
check "--obj in batch mode" 2 "$tool" --obj "$work/h.obj" --output-dir "$work/batch" "$work/cube.off"
check "batch obj and parts" 0 "$tool" --formats seg,obj,parts --output-dir "$work/batch" "$work/cube.off"
expect "batch: cube.obj and cube.parts/part_0.off" test -s "$work/batch/cube.obj" -a -s "$work/batch/cube.parts/part_0.off"
# psb_evaluate: the metrics tool's contract.
evaluate=$(dirname "$tool")/psb_evaluate
if [ -x "$evaluate" ]; then
  check "evaluate usage" 2 "$evaluate" "$work/cube.off"
  printf '0\n0\n1\n1\n2\n2\n' >"$work/a.seg"
  printf '0\n0\n0\n1\n1\n1\n' >"$work/b.seg"
  check "evaluate" 0 "$evaluate" "$work/cube.off" "$work/a.seg" "$work/b.seg" "$work/a.seg"
  expect "evaluate fields" grep -q '"rand_error": .*"hamming": .*"hamming_rm": .*"hamming_rf": .*"gce": .*"lce": .*"cut_discrepancy": .*"faces": 6, "parts": 3' "$work/out"
  check "evaluate identical" 0 "$evaluate" "$work/cube.off" "$work/a.seg" "$work/a.seg"
  expect "identical scores 0" grep -q '"rand_error": 0, "hamming": 0, .*"cut_discrepancy": 0,' "$work/out"
  printf '0\n1\n' >"$work/short.seg"
  check "evaluate wrong count" 1 "$evaluate" "$work/cube.off" "$work/short.seg" "$work/a.seg"
  expect "evaluate count message" grep -q "2 labels for a mesh of 6 faces" "$work/err"
  check "evaluate missing file" 1 "$evaluate" "$work/cube.off" "$work/none.seg" "$work/a.seg"
  printf 'x\n1\n1\n1\n1\n1\n' >"$work/bad.seg"
  check "evaluate bad label" 1 "$evaluate" "$work/cube.off" "$work/bad.seg" "$work/a.seg"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
