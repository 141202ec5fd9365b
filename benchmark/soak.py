#!/usr/bin/env python3
"""A long batch of poisson_segment, watched: every mesh's outcome, the sanitizer reports on its
stderr, and resident memory over time (the batch's own process, and the sum of its children).
Meant for the sanitized build (scripts/sanitize builds build-sanitize/bin/poisson_segment), where a
report aborts the mesh's process (ASan, UBSan: status "crashed") or fails its exit (LeakSanitizer:
"exit_status" 23). Usage:

  benchmark/soak.py TOOL OUT_DIR MESH|FOLDER... [--jobs N] [--tool-args="..."]

Writes OUT_DIR/summary.jsonl, OUT_DIR/stderr.log, OUT_DIR/memory.csv (seconds, meshes done,
batch RSS MB, children RSS MB) and prints the report: outcomes, reports, and the memory curve at
every tenth of the meshes."""
import argparse, collections, json, os, re, shlex, subprocess, sys, time


def rss_mb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return 0.0


def children(pid):
    try:
        with open(f"/proc/{pid}/task/{pid}/children") as f:
            return [int(c) for c in f.read().split()]
    except OSError:
        return []


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tool")
    ap.add_argument("out")
    ap.add_argument("inputs", nargs="+")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--tool-args", default="")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    env = dict(os.environ)
    env.setdefault("ASAN_OPTIONS", "detect_leaks=1:abort_on_error=1")
    suppressions = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "test", "ubsan_suppressions.txt")
    env.setdefault("UBSAN_OPTIONS", "print_stacktrace=1:halt_on_error=1:suppressions=" + suppressions)
    summary = os.path.join(a.out, "summary.jsonl")
    command = [a.tool, "--output-dir", a.out, "--jobs", str(a.jobs), *shlex.split(a.tool_args), *a.inputs]
    start = time.time()
    samples = []
    with open(os.path.join(a.out, "stderr.log"), "w") as err:
        p = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=err, env=env)
        while p.poll() is None:
            done = 0
            try:
                with open(summary) as f:
                    done = sum(1 for _ in f)
            except OSError:
                pass
            samples.append((time.time() - start, done, rss_mb(p.pid), sum(rss_mb(c) for c in children(p.pid))))
            time.sleep(0.5)
    with open(os.path.join(a.out, "memory.csv"), "w") as f:
        f.write("seconds,meshes_done,batch_rss_mb,children_rss_mb\n")
        for s in samples:
            f.write("%.1f,%d,%.1f,%.1f\n" % s)

    lines = [json.loads(l) for l in open(summary)]
    statuses = collections.Counter(l["status"] for l in lines)
    log = open(os.path.join(a.out, "stderr.log"), errors="replace").read()
    reports = collections.Counter(m.group(0) for m in re.finditer(
        r"ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:", log))
    print(f"{len(lines)} meshes in {time.time() - start:.0f} s, exit status {p.returncode}: " +
          ", ".join(f"{n} {s}" for s, n in sorted(statuses.items())))
    print("sanitizer reports:", dict(reports) if reports else "none")
    for l in lines:
        if l["status"] not in ("ok", "error"):
            print("  ", l["mesh"], l["status"], l.get("signal", l.get("exit_status", "")))
    peaks = [l.get("peak_memory_mb", 0) for l in lines]
    print(f"peak memory of one mesh's process: max {max(peaks):.0f} MB, median {sorted(peaks)[len(peaks) // 2]:.0f} MB")
    print("| meshes done | seconds | batch process RSS (MB) | its children's RSS (MB) |")
    print("|---:|---:|---:|---:|")
    n = len(lines)
    for k in range(0, 11):
        target = round(k * n / 10)
        s = next((s for s in samples if s[1] >= target), samples[-1] if samples else (0, 0, 0, 0))
        print(f"| {s[1]} | {s[0]:.0f} | {s[2]:.1f} | {s[3]:.0f} |")
    batch = [s[2] for s in samples if s[2] > 0]
    if batch:
        print(f"batch process RSS: first {batch[0]:.1f} MB, last {batch[-1]:.1f} MB, max {max(batch):.1f} MB")
    sys.exit(0 if not reports and statuses.keys() <= {"ok", "error"} else 1)


if __name__ == "__main__":
    main()
