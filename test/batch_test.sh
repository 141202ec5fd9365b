#!/usr/bin/env bash
# Batch mode of poisson_segment (several meshes, a folder, --output-dir, --jobs, the JSON-lines
# summary, going on past a bad mesh) and the README's GNU parallel recipe over a file list.
# Usage: batch_test.sh TOOL
set -u
tool=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
expect() { # expect NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
status() { "$@" >"$work/out" 2>"$work/err"; echo $?; }

mkdir -p "$work/meshes"
"$tool" --ply "$work/meshes/torso5.ply" >/dev/null
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >"$work/meshes/tetra.off"
printf 'OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n' >"$work/meshes/cube.off"
head -c 2000 /dev/urandom >"$work/meshes/broken.off"
echo "not a mesh" >"$work/meshes/notes.txt"

# A folder with a bad mesh: the others are segmented, the bad one reported, exit 1.
expect "folder with a bad mesh exits 1" test "$(status "$tool" --output-dir "$work/batch" --jobs 2 --formats seg,ply "$work/meshes")" -eq 1
for m in torso5 tetra cube; do
  expect "$m.seg written" test -s "$work/batch/$m.seg"
  expect "$m.ply written" test -s "$work/batch/$m.ply"
done
expect "no output for the bad mesh" test ! -e "$work/batch/broken.seg"
expect "no temporary files" test -z "$(find "$work/batch" -name '*.tmp~')"
# Every line one complete JSON object: braces balance and close at its end.
balanced() { awk '{ o = gsub(/{/, "{"); c = gsub(/}/, "}"); if (o != c || $0 !~ /}$/) bad = 1 } END { exit bad }' "$1"; }
expect "summary: well-formed objects" balanced "$work/batch/summary.jsonl"
"$tool" --json "$work/meshes/cube.off" >"$work/single.json" 2>/dev/null
expect "single mesh --json: a well-formed object" balanced "$work/single.json"
expect "summary: one line per mesh" test "$(wc -l <"$work/batch/summary.jsonl")" -eq 4
expect "summary: input order (sorted folder)" test "$(grep -o '"mesh": "[^"]*' "$work/batch/summary.jsonl" | sed 's|.*/||' | tr '\n' ' ')" = "broken.off cube.off tetra.off torso5.ply "
expect "summary: the bad mesh's status and reason" grep -q '"mesh": ".*broken.off", "status": "error", "error": ".*cannot read it as off' "$work/batch/summary.jsonl"
expect "summary: parts and ok status" grep -q '"mesh": ".*torso5.ply".*"parts": 6.*"status": "ok"' "$work/batch/summary.jsonl"
expect "progress: mesh i of n and time left" grep -q '^poisson_segment: \[4/4\] .*elapsed, about .* left$' "$work/err"
expect "progress: the failure at the end" grep -q "^poisson_segment: 1 failed:" "$work/err"
expect "progress: count" grep -q "3 of 4 meshes segmented" "$work/err"

# Good meshes only, one thread, files given one by one: exit 0 and the same labels.
expect "files, one job, exit 0" test "$(status "$tool" --output-dir "$work/one" --json --summary "$work/one.jsonl" \
  "$work/meshes/torso5.ply" "$work/meshes/cube.off" "$work/meshes/tetra.off")" -eq 0
expect "--json prints the summary lines" test "$(grep -c '"status": "ok"' "$work/out")" -eq 3
expect "--summary names the file" test "$(wc -l <"$work/one.jsonl")" -eq 3
for m in torso5 tetra cube; do
  expect "$m: --jobs 1 and 2 agree" cmp -s "$work/one/$m.seg" "$work/batch/$m.seg"
done
"$tool" --seg "$work/single.seg" "$work/meshes/torso5.ply" >/dev/null 2>&1
expect "batch labels equal the single-mesh run's" cmp -s "$work/single.seg" "$work/batch/torso5.seg"

# Usage errors (exit 2).
mkdir -p "$work/other"
cp "$work/meshes/cube.off" "$work/other/cube.off"
expect "two inputs of one name" test "$(status "$tool" --output-dir "$work/x" "$work/meshes/cube.off" "$work/other/cube.off")" -eq 2
expect "--seg with several meshes" test "$(status "$tool" --seg a.seg "$work/meshes/cube.off" "$work/meshes/tetra.off")" -eq 2
expect "several meshes without --output-dir" test "$(status "$tool" "$work/meshes/cube.off" "$work/meshes/tetra.off")" -eq 2
expect "--jobs without batch" test "$(status "$tool" --jobs 2 "$work/meshes/cube.off")" -eq 2
expect "bad --formats" test "$(status "$tool" --output-dir "$work/x" --formats seg,stl "$work/meshes")" -eq 2
expect "a folder without meshes" test "$(status "$tool" --output-dir "$work/x" "$work/batch/..")" -eq 2

# --verbose: each stage with its numbers.
"$tool" --verbose "$work/meshes/torso5.ply" >/dev/null 2>"$work/verbose"
for stage in "voxelize: .* inside voxels" "solve: [0-9]+ iterations, relative residual" "signature: " \
             "dual graph: " "decomposition of component 0 .* cuts, w_diff " "segmentation: 6 parts"; do
  expect "verbose: $stage" grep -Eq "\[CGAL_ext\] $stage" "$work/verbose"
done

# The README's GNU parallel recipe over a file list: the same labels as batch mode.
if command -v parallel >/dev/null; then
  ls "$work"/meshes/*.off "$work"/meshes/*.ply | grep -v broken >"$work/list.txt"
  mkdir -p "$work/par"
  parallel -j 2 --halt never "\"$tool\" --json --seg \"$work/par\"/{/.}.seg {}" <"$work/list.txt" >"$work/par/summary.jsonl" 2>/dev/null
  expect "parallel: exit 0" test $? -eq 0
  expect "parallel: a JSON line per mesh" test "$(wc -l <"$work/par/summary.jsonl")" -eq 3
  for m in torso5 tetra cube; do
    expect "parallel: $m as batch mode" cmp -s "$work/par/$m.seg" "$work/batch/$m.seg"
  done
else
  echo "GNU parallel not installed: recipe not tested (scripts/setup installs it)"
fi
# A compressed mesh in a folder: found, read, its outputs named without .off.gz.
mkdir -p "$work/gz"
gzip -c "$work/meshes/tetra.off" >"$work/gz/tetra.off.gz"
expect "gzip folder exits 0" test "$(status "$tool" --output-dir "$work/gzout" "$work/gz")" -eq 0
expect "gzip: tetra.seg, the plain file's labels" cmp -s "$work/gzout/tetra.seg" "$work/batch/tetra.seg"

# Isolation: a mesh whose process dies (here killed by the test with SIGABRT, as by a failed
# assertion, and SIGKILL, as by the out-of-memory killer) is reported with its signal; the batch
# goes on. (Not SIGSEGV: AddressSanitizer would catch it and exit otherwise.)
ulimit -c 0
mkdir -p "$work/slow"
for m in a b c; do cp "$work/meshes/torso5.ply" "$work/slow/$m.ply"; done
child_of() { # child_of PARENT [EXCEPT]: waits for a child process of PARENT other than EXCEPT
  local k c
  for k in $(seq 1000); do
    c=$(pgrep -P "$1" | grep -vx "${2:-0}" | head -1)
    if [ -n "$c" ]; then echo "$c"; return; fi
    sleep 0.01
  done
}
"$tool" --output-dir "$work/iso" --formats seg,ply --resolution 300 "$work/slow" 2>"$work/iso.err" &
parent=$!
first=$(child_of "$parent")
kill -ABRT "$first"
kill -KILL "$(child_of "$parent" "$first")"
wait "$parent"
expect "isolation: exit 1" test $? -eq 1
expect "isolation: SIGABRT reported" grep -q '"mesh": ".*a.ply", "status": "crashed", "signal": "SIGABRT"' "$work/iso/summary.jsonl"
expect "isolation: SIGKILL reported" grep -q '"mesh": ".*b.ply", "status": "crashed", "signal": "SIGKILL"' "$work/iso/summary.jsonl"
expect "isolation: the next mesh segmented" grep -q '"mesh": ".*c.ply".*"status": "ok"' "$work/iso/summary.jsonl"
expect "isolation: c.seg and c.ply written" test -s "$work/iso/c.seg" -a -s "$work/iso/c.ply"
expect "isolation: no outputs of the killed meshes" test -z "$(ls "$work/iso" | grep -v '^c\.\|summary')"
expect "isolation: the reason on stderr" grep -q "a.ply: crashed: its process was killed by SIGABRT (Aborted)" "$work/iso.err"

# --timeout: the slow mesh is stopped, has no outputs, and the batch goes on.
expect "timeout: exit 1" test "$(status "$tool" --output-dir "$work/late" --timeout 0.05 "$work/slow/a.ply" "$work/meshes/tetra.off")" -eq 1
expect "timeout: status" grep -q '"mesh": ".*a.ply", "status": "timeout", "error": "stopped after 0.05 s (--timeout)"' "$work/late/summary.jsonl"
expect "timeout: the next mesh has its line" grep -q '"mesh": ".*tetra.off"' "$work/late/summary.jsonl"
expect "timeout: no outputs" test ! -e "$work/late/a.seg" -a -z "$(find "$work/late" -name '*.tmp~')"

# SIGTERM and SIGINT stop a batch: the meshes in flight are killed and reported, no partial file
# is left, the summary is written, the exit status is 128 + the signal; --resume then goes on.
for signal in TERM INT; do
  rm -rf "$work/stop"
  "$tool" --output-dir "$work/stop" --jobs 2 --resolution 300 "$work/slow" 2>"$work/stop.err" &
  parent=$!
  first=$(child_of "$parent")
  child_of "$parent" "$first" >/dev/null
  kill -$signal "$parent"
  wait "$parent"
  rc=$?
  expect "SIG$signal: exit 128 + signal" test $rc -eq $((128 + $(kill -l $signal)))
  expect "SIG$signal: in-flight meshes interrupted" test "$(grep -c '"status": "interrupted"' "$work/stop/summary.jsonl")" -eq 2
  expect "SIG$signal: no partial files" test -z "$(ls "$work/stop" | grep -v '^summary.jsonl$')"
  expect "SIG$signal: says so" grep -q "interrupted by SIG$signal: 0 of 3 meshes segmented; .* --resume" "$work/stop.err"
done
expect "resume: exit 0" test "$(status "$tool" --output-dir "$work/stop" --jobs 2 --resume "$work/slow")" -eq 0
expect "resume: nothing was done" grep -q "resuming: 0 of 3 meshes already segmented" "$work/err"
expect "resume: every mesh ok" test "$(grep -c '"status": "ok"' "$work/stop/summary.jsonl")" -eq 3
for m in a b c; do
  expect "resume: $m.seg as a whole run's" cmp -s "$work/stop/$m.seg" "$work/batch/torso5.seg"
done
# An output removed and the summary's last line cut short (as by a killed run): only those redone.
before=$(stat -c %y "$work/stop/a.seg")
rm "$work/stop/b.seg"
head -c -40 "$work/stop/summary.jsonl" >"$work/cut.jsonl" && mv "$work/cut.jsonl" "$work/stop/summary.jsonl"
expect "resume after a kill: exit 0" test "$(status "$tool" --output-dir "$work/stop" --resume "$work/slow")" -eq 0
expect "resume after a kill: a kept" grep -q "resuming: 1 of 3 meshes already segmented" "$work/err"
expect "resume after a kill: [2/2]" grep -q '^poisson_segment: \[2/2\] .*c.ply' "$work/err"
expect "resume after a kill: a.seg untouched" test "$(stat -c %y "$work/stop/a.seg")" = "$before"
expect "resume after a kill: summary complete, in input order" test \
  "$(grep '"status": "ok"' "$work/stop/summary.jsonl" | grep -o '"mesh": "[^"]*' | sed 's|.*/||' | tr '\n' ' ')" = "a.ply b.ply c.ply "
expect "--resume without batch" test "$(status "$tool" --resume "$work/meshes/cube.off")" -eq 2
expect "--timeout without batch" test "$(status "$tool" --timeout 5 "$work/meshes/cube.off")" -eq 2
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
