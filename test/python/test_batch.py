# SPDX-License-Identifier: GPL-3.0-or-later
"""poisson_segmentation.batch on Dask: the tool's batch contract on a local cluster and on a cluster
started from the command line with a worker killed mid-batch, --resume, and a mesh that kills its
workers. Skipped without Debian's python3-distributed or CGAL's sample meshes."""
import json
import os
import signal
import subprocess
import sys
import time

import pytest

distributed = pytest.importorskip("distributed")

import poisson_segmentation.batch as batch

TOOL = os.environ["CGAL_EXT_TOOL"]
SAMPLES = os.environ.get("CGAL_EXT_SAMPLE_MESH_DIR", "")
VARYING = ("seconds", "peak_memory_mb")  # what differs between two runs of the same mesh


@pytest.fixture(scope="module")
def meshes(tmp_path_factory):
    """CGAL's 10 sample meshes, the tool's generated torso and a file that is no mesh: 12."""
    if not SAMPLES or not os.path.isdir(SAMPLES):
        pytest.skip("CGAL's sample meshes are not there")
    d = tmp_path_factory.mktemp("meshes")
    files = sorted(os.path.join(SAMPLES, f) for f in os.listdir(SAMPLES) if f.endswith(".off"))
    subprocess.run([TOOL, "--ply", str(d / "torso.ply")], check=True, capture_output=True)
    (d / "broken.off").write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    files += [str(d / "torso.ply"), str(d / "broken.off")]
    assert len(files) == 12
    return files


@pytest.fixture(scope="module")
def tool_batch(meshes, tmp_path_factory):
    """The tool's own batch on the 12 meshes: the outputs and summary to match."""
    out = tmp_path_factory.mktemp("tool")
    r = subprocess.run([TOOL, "--output-dir", str(out), "--formats", "seg,hierarchy", "--jobs", "2", "--threads", "1",
                        *meshes], capture_output=True, text=True)
    assert r.returncode == 1  # broken.off
    return out


def summary_of(path):
    entries = [json.loads(l) for l in open(path)]
    for e in entries:
        for k in VARYING:
            e.pop(k, None)
    return entries


def test_a_local_cluster_gives_the_tools_batch(meshes, tool_batch, tmp_path):
    status = batch.main(["--output-dir", str(tmp_path / "dask"), "--workers", "2", "--threads", "1",
                         "--formats", "seg,hierarchy", *meshes])
    assert status == 1
    ours, theirs = summary_of(tmp_path / "dask" / "summary.jsonl"), summary_of(tool_batch / "summary.jsonl")
    assert [e["mesh"] for e in ours] == meshes
    assert ours == theirs
    assert [e["status"] for e in ours].count("ok") == 11 and ours[-1]["status"] == "error"
    for e in ours[:-1]:
        name = batch.mesh_name(e["mesh"])
        for suffix in (".seg", ".hierarchy.json"):
            assert (tmp_path / "dask" / (name + suffix)).read_bytes() == (tool_batch / (name + suffix)).read_bytes()
    assert not (tmp_path / "dask" / "broken.seg").exists()
    assert not [f for f in os.listdir(tmp_path / "dask") if f.startswith(".task-")]


def start(*command, **kw):
    return subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True, **kw)


def lines_in(path):
    return path.read_text().count("\n") if path.exists() else 0


def wait_for_lines(path, count, process):
    for _ in range(2400):
        if lines_in(path) >= count or process.poll() is not None:
            return
        time.sleep(0.025)


def test_a_cluster_from_the_command_line_survives_a_killed_worker_and_resumes(meshes, tool_batch, tmp_path):
    scheduler_file = tmp_path / "scheduler.json"
    processes = [start("dask", "scheduler", "--scheduler-file", str(scheduler_file), "--port", "0",
                       "--dashboard-address", ":0", "--host", "127.0.0.1")]
    try:
        for _ in range(600):
            if scheduler_file.exists() and scheduler_file.stat().st_size > 0:
                break
            time.sleep(0.1)
        address = json.loads(scheduler_file.read_text())["address"]
        for _ in range(2):  # without a nanny: a killed worker stays dead
            processes.append(start("dask", "worker", address, "--nthreads", "1", "--no-nanny", "--host", "127.0.0.1"))
        client = distributed.Client(address)
        client.wait_for_workers(2, timeout=120)
        client.close()
        good = meshes[:-1]
        command = [sys.executable, "-m", "poisson_segmentation.batch", "--scheduler", address, "--threads", "1"]

        def check_all_done(out):
            entries = summary_of(out / "summary.jsonl")
            assert [e["mesh"] for e in entries] == good  # each once, in input order
            assert all(e["status"] == "ok" for e in entries)
            for m in good:
                name = batch.mesh_name(m) + ".seg"
                assert (out / name).read_bytes() == (tool_batch / name).read_bytes(), name

        # A worker killed once the first mesh is done, with meshes in flight: the other finishes.
        out = tmp_path / "out"
        run = subprocess.Popen(command + ["--output-dir", str(out), *good], stderr=subprocess.PIPE, text=True)
        wait_for_lines(out / "summary.jsonl", 1, run)
        os.killpg(processes[1].pid, signal.SIGKILL)
        _, stderr = run.communicate(timeout=600)
        assert run.returncode == 0, stderr
        check_all_done(out)
        again = subprocess.run(command + ["--output-dir", str(out), "--resume", *good], capture_output=True, text=True)
        assert again.returncode == 0 and "resuming: 11 of 11 meshes done" in again.stderr
        check_all_done(out)

        # The client killed mid-batch: --resume does the rest and leaves the done meshes alone.
        out = tmp_path / "resumed"
        run = subprocess.Popen(command + ["--output-dir", str(out), *good], stderr=subprocess.DEVNULL)
        wait_for_lines(out / "summary.jsonl", 3, run)
        run.kill()
        run.wait()
        done = {e["mesh"]: os.stat(out / (batch.mesh_name(e["mesh"]) + ".seg")).st_mtime_ns
                for e in summary_of(out / "summary.jsonl")}
        assert 3 <= len(done) < len(good)
        again = subprocess.run(command + ["--output-dir", str(out), "--resume", *good], capture_output=True, text=True)
        assert again.returncode == 0, again.stderr
        assert f"resuming: {len(done)} of 11 meshes done" in again.stderr
        check_all_done(out)
        for m, mtime in done.items():
            assert os.stat(out / (batch.mesh_name(m) + ".seg")).st_mtime_ns == mtime, m
    finally:
        for p in processes:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass


def test_a_mesh_that_kills_its_workers_is_crashed_and_the_others_go_on(meshes, tmp_path):
    # A tool that kills the worker running it on killer.off (as a mesh that takes its worker's
    # memory would), and is the tool on the others.
    fake = tmp_path / "tool.sh"
    fake.write_text(f'#!/bin/sh\ncase "$*" in *killer.off*) kill -9 $PPID; sleep 10;; esac\nexec "{TOOL}" "$@"\n')
    fake.chmod(0o755)
    killer = tmp_path / "killer.off"
    killer.write_bytes(open(meshes[0], "rb").read())
    import dask

    with dask.config.set({"distributed.scheduler.allowed-failures": 1}):
        status = batch.run([meshes[0], str(killer), meshes[1]], str(tmp_path / "out"), workers=2, tool=str(fake),
                           progress=False)
    assert status == 1
    entries = summary_of(tmp_path / "out" / "summary.jsonl")
    assert [e["status"] for e in entries] == ["ok", "crashed", "ok"]
    assert "Dask worker died" in entries[1]["error"]
