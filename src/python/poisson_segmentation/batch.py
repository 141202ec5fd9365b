# SPDX-License-Identifier: GPL-3.0-or-later
"""Datasets on a Dask cluster, with the contract of the tool's batch mode.

  python3 -m poisson_segmentation.batch --output-dir DIR [--scheduler ADDRESS | --workers N]
      [--formats seg,ply,signature,hierarchy,obj,parts] [--timeout SECONDS] [--threads N]
      [--resume] [--summary FILE] [--tool PATH] MESH|FOLDER...

One task per mesh, sent to the Dask cluster at ADDRESS (`dask scheduler` and `dask worker`
processes; Debian's python3-distributed) or, without --scheduler, to a cluster of --workers
processes on this machine. Each task runs the package's tool, `poisson_segment`, in batch mode on
its mesh, so the outputs and the summary line are the tool's: DIR/<name>.seg (and .ply, .sig,
.hierarchy.json, .obj, .parts/ with --formats), written all or none, and one JSON object per mesh
and line in DIR/summary.jsonl with "status" "ok", "error", "crashed" or "timeout". The summary is
appended to as tasks finish, so that after a kill --resume skips the meshes done (an "ok" line
with every output there), and rewritten in input order at the end. A mesh whose worker dies more
often than the scheduler allows (distributed.scheduler.allowed-failures) is "crashed"; the other
meshes go on. Every worker needs this package and the tool (the Debian package installs both),
and DIR and the meshes at the same paths (a shared folder when the workers are on other machines). Exit status: 0 if every mesh is ok, 1 if
any is not, 2 on a bad command line, 130 on ^C.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time
import uuid

MESH_SUFFIXES = (".off", ".obj", ".ply", ".stl")
# The tool's output files per --formats entry (poisson_segment's batch mode).
OUTPUT_SUFFIXES = {"seg": ".seg", "ply": ".ply", "signature": ".sig", "hierarchy": ".hierarchy.json", "obj": ".obj"}


def mesh_name(path):
    """The tool's output name of a mesh: its file name without the format (and .gz)."""
    name = os.path.basename(path)
    if name.lower().endswith(".gz"):
        name = name[:-3]
    return os.path.splitext(name)[0]


def is_mesh_file(path):
    name = path.lower()
    if name.endswith(".gz"):
        name = name[:-3]
    return name.endswith(MESH_SUFFIXES)


def expand_inputs(inputs):
    """Files as given, folders as their mesh files, sorted (as the tool lists them)."""
    meshes = []
    for item in inputs:
        if os.path.isdir(item):
            found = [os.path.join(item, f) for f in os.listdir(item)]
            meshes += sorted(f for f in found if os.path.isfile(f) and is_mesh_file(f))
        else:
            meshes.append(item)
    return meshes


def default_tool():
    """$CGAL_EXT_TOOL, poisson_segment on the PATH, or the build tree's build/bin/poisson_segment."""
    if os.environ.get("CGAL_EXT_TOOL"):
        return os.environ["CGAL_EXT_TOOL"]
    found = shutil.which("poisson_segment")
    if found:
        return found
    beside = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bin", "poisson_segment")
    return os.path.normpath(beside)


def outputs_complete(mesh, output_dir, formats):
    base = os.path.join(output_dir, mesh_name(mesh))
    for f in formats:
        if f == "parts":
            if not os.path.isdir(base + ".parts"):
                return False
        elif not (os.path.isfile(base + OUTPUT_SUFFIXES[f]) and os.path.getsize(base + OUTPUT_SUFFIXES[f]) > 0):
            return False
    return True


def finished_lines(summary, output_dir, formats):
    """The summary's "ok" lines whose outputs are all there, by mesh (what --resume keeps)."""
    kept = {}
    try:
        with open(summary) as f:
            for line in f:
                try:
                    entry = json.loads(line)
                except ValueError:
                    continue  # a line cut short by a kill
                if isinstance(entry, dict) and entry.get("status") == "ok" and "mesh" in entry:
                    if outputs_complete(entry["mesh"], output_dir, formats):
                        kept[entry["mesh"]] = line.rstrip("\n")
    except FileNotFoundError:
        pass
    return kept


def segment_one(tool, mesh, output_dir, formats, timeout, threads, cwd):
    """A task, on a worker: the tool's batch mode on one mesh; its summary line (a str)."""
    scratch = os.path.join(output_dir, f".task-{uuid.uuid4().hex}.jsonl")
    command = [tool, "--output-dir", output_dir, "--formats", ",".join(formats), "--summary", scratch]
    if timeout > 0:
        command += ["--timeout", str(timeout)]
    if threads > 0:
        command += ["--threads", str(threads)]
    command.append(mesh)
    # Dask's nanny gives its workers MALLOC_TRIM_THRESHOLD_=65536, which made the tool a third
    # slower (malloc handing memory back to the kernel after every free): the tool's own malloc.
    environment = {k: v for k, v in os.environ.items() if k != "MALLOC_TRIM_THRESHOLD_"}
    try:
        run = subprocess.run(command, cwd=cwd, capture_output=True, text=True, env=environment)
        lines = []
        if os.path.exists(scratch):
            with open(scratch) as f:
                lines = [l.rstrip("\n") for l in f if l.strip()]
    except OSError as e:
        return json.dumps({"mesh": mesh, "status": "error", "error": f"cannot run {tool}: {e}"})
    finally:
        if os.path.exists(scratch):
            os.remove(scratch)
    if lines:
        return lines[-1]
    reason = run.stderr.strip().splitlines()[-1] if run.stderr.strip() else f"{tool} exited with status {run.returncode}"
    return json.dumps({"mesh": mesh, "status": "error", "error": reason})


class Progress:
    """A bar on a terminal, a line per mesh otherwise, on stderr."""

    def __init__(self, total, stream=sys.stderr):
        self.total, self.done, self.stream, self.start = total, 0, stream, time.monotonic()
        self.tty = stream.isatty()

    def step(self, mesh, entry):
        self.done += 1
        elapsed = time.monotonic() - self.start
        left = elapsed / self.done * (self.total - self.done)
        status = entry.get("status", "?")
        what = f"{entry.get('parts')} parts" if status == "ok" else f"{status}: {entry.get('error', '')}"
        if self.tty:
            width = 30
            bar = "#" * (width * self.done // self.total)
            self.stream.write(f"\r[{bar:<{width}}] {self.done}/{self.total}, about {left:.0f} s left ")
            if self.done == self.total:
                self.stream.write("\n")
        else:
            self.stream.write(f"[{self.done}/{self.total}] {mesh}: {what}; elapsed {elapsed:.1f} s, about {left:.0f} s left\n")
        self.stream.flush()


def append_line(summary, line):
    with open(summary, "a") as f:
        f.write(line + "\n")
        f.flush()
        os.fsync(f.fileno())


def write_in_order(summary, meshes, lines):
    scratch = summary + ".tmp~"
    with open(scratch, "w") as f:
        for m in meshes:
            if m in lines:
                f.write(lines[m] + "\n")
    os.replace(scratch, summary)


def run(meshes, output_dir, *, scheduler=None, workers=2, formats=("seg",), timeout=0.0, threads=0, resume=False,
        summary=None, tool=None, client=None, progress=True):
    """Segments `meshes` (files or folders) into `output_dir`, one Dask task per mesh; returns the
    exit status (0: every mesh ok). `client`, a distributed.Client, is used as it is; otherwise
    one is made for `scheduler` (an address) or for a local cluster of `workers` processes."""
    from distributed import Client, LocalCluster, as_completed

    meshes = expand_inputs(meshes)
    if not meshes:
        raise ValueError("no mesh files (.off, .obj, .ply, .stl) in the inputs")
    names = {}
    for m in meshes:
        if mesh_name(m) in names:
            raise ValueError(f"'{names[mesh_name(m)]}' and '{m}' would both write {mesh_name(m)}.*")
        names[mesh_name(m)] = m
    unknown = [f for f in formats if f != "parts" and f not in OUTPUT_SUFFIXES]
    if unknown:
        raise ValueError(f"unknown format {unknown[0]}: the formats are seg, ply, signature, hierarchy, obj, parts")
    tool = os.path.abspath(tool or default_tool())
    if not os.access(tool, os.X_OK):
        raise ValueError(f"the tool {tool} is not there (--tool, or $CGAL_EXT_TOOL)")
    os.makedirs(output_dir, exist_ok=True)
    summary = summary or os.path.join(output_dir, "summary.jsonl")
    lines = finished_lines(summary, output_dir, formats) if resume else {}
    lines = {m: l for m, l in lines.items() if m in names.values()}
    todo = [m for m in meshes if m not in lines]
    if resume:
        print(f"poisson_segmentation.batch: resuming: {len(meshes) - len(todo)} of {len(meshes)} meshes done",
              file=sys.stderr)
    write_in_order(summary, meshes, lines)

    own = client is None
    cluster = None
    if own:
        if scheduler:
            client = Client(scheduler)
        else:
            # A task only waits for its tool: the workers' statistical profiler, sampling every
            # 10 ms, would take CPU from the tools.
            import dask

            with dask.config.set({"distributed.worker.profile.enabled": False}):
                cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
            client = Client(cluster)
            # The machine's cores shared by the local workers, as the tool's --jobs shares them.
            threads = threads or max(1, (os.cpu_count() or 1) // workers)
    bar = Progress(len(todo)) if progress and todo else None
    cwd = os.getcwd()
    try:
        futures = {client.submit(segment_one, tool, m, output_dir, list(formats), timeout, threads, cwd, pure=False,
                                 key=f"poisson-segment-{uuid.uuid4().hex}"): m for m in todo}
        for future in as_completed(futures):
            mesh = futures[future]
            try:
                line = future.result()
            except Exception as e:  # distributed's KilledWorker: the mesh killed its workers
                kind = type(e).__name__
                line = json.dumps({"mesh": mesh, "status": "crashed",
                                   "error": f"crashed: its Dask worker died while segmenting it ({kind})"})
            lines[mesh] = line
            append_line(summary, line)
            if bar:
                bar.step(mesh, json.loads(line))
    except KeyboardInterrupt:
        write_in_order(summary, meshes, lines)
        return 130
    finally:
        if own:
            client.close()
            if cluster:
                cluster.close()
    write_in_order(summary, meshes, lines)
    failed = [m for m in meshes if json.loads(lines[m]).get("status") != "ok"]
    for m in failed:
        print(f"poisson_segmentation.batch: {m}: {json.loads(lines[m]).get('error', '')}", file=sys.stderr)
    return 1 if failed else 0


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m poisson_segmentation.batch",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("inputs", nargs="+", metavar="MESH|FOLDER")
    parser.add_argument("--output-dir", required=True)
    parser.add_argument("--scheduler", help="a Dask scheduler's address, e.g. tcp://HOST:8786 (default: a local cluster)")
    parser.add_argument("--workers", type=int, default=2, help="worker processes of the local cluster (default 2)")
    parser.add_argument("--formats", default="seg", help="comma-separated: seg, ply, signature, hierarchy, obj, parts")
    parser.add_argument("--timeout", type=float, default=0, help="seconds per mesh (default: none)")
    parser.add_argument("--threads", type=int, default=0,
                        help="threads per mesh (default: the local cores shared by the workers; a worker's all)")
    parser.add_argument("--resume", action="store_true", help="skip the meshes the summary says are done")
    parser.add_argument("--summary", help="the summary's path (default DIR/summary.jsonl)")
    parser.add_argument("--tool", help="poisson_segment (default: $CGAL_EXT_TOOL, the PATH's, the build tree's)")
    a = parser.parse_args(argv)
    if a.workers < 1 or a.timeout < 0 or a.threads < 0:
        parser.error("--workers must be at least 1, --timeout and --threads at least 0")
    try:
        return run(a.inputs, a.output_dir, scheduler=a.scheduler, workers=a.workers, formats=a.formats.split(","),
                   timeout=a.timeout, threads=a.threads, resume=a.resume, summary=a.summary, tool=a.tool)
    except ValueError as e:
        parser.error(str(e))


if __name__ == "__main__":
    sys.exit(main())
