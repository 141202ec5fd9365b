# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python module against the C++ tool on the same meshes, its errors, and the GIL.

Environment (set by ctest): CGAL_EXT_TOOL, the poisson_segment binary; CGAL_EXT_SAMPLE_MESH_DIR,
CGAL's meshes (tests on them skip without it)."""
import os
import pathlib
import resource
import sys
import subprocess
import threading

import numpy as np
import pytest

import poisson_segmentation as ps

TOOL = os.environ["CGAL_EXT_TOOL"]
SAMPLES = os.environ.get("CGAL_EXT_SAMPLE_MESH_DIR", "")


def tool(tmp_path, *args):
    r = subprocess.run([TOOL, *args], capture_output=True, text=True)
    return r.returncode, r.stderr


@pytest.fixture(scope="module")
def torso(tmp_path_factory):
    """The tool's generated torso with five limbs, as a file, and the tool's labels for it."""
    d = tmp_path_factory.mktemp("torso")
    subprocess.run([TOOL, "--ply", str(d / "torso.ply"), "--seg", str(d / "torso.seg")], check=True, capture_output=True)
    return d / "torso.ply", np.loadtxt(d / "torso.seg", dtype=np.int64)


def elephant():
    path = os.path.join(SAMPLES, "elephant.off")
    if not SAMPLES or not os.path.exists(path):
        pytest.skip("CGAL's sample meshes are not there")
    return path


def test_the_tools_labels_on_the_generated_shape(torso):
    path, expected = torso
    v, f = ps.read(str(path))
    labels = ps.segment(v, f)
    assert labels.dtype == np.int64 and labels.shape == (len(f),)
    assert labels.max() + 1 == 6  # the torso and its five limbs
    np.testing.assert_array_equal(labels, expected)


def test_the_tools_labels_and_signature_on_the_elephant(tmp_path):
    path = elephant()
    assert tool(tmp_path, "--seg", str(tmp_path / "e.seg"), "--signature", str(tmp_path / "e.sig"), path)[0] == 0
    v, f = ps.read(path)
    np.testing.assert_array_equal(ps.segment(v, f), np.loadtxt(tmp_path / "e.seg", dtype=np.int64))
    np.testing.assert_allclose(ps.signature(v, f), np.loadtxt(tmp_path / "e.sig"), rtol=1e-8, atol=1e-15)
    # A parameter by its library name, as the tool's flag sets it.
    assert tool(tmp_path, "--depth", "1", "--seg", str(tmp_path / "d1.seg"), path)[0] == 0
    np.testing.assert_array_equal(ps.segment(v, f, max_depth=1), np.loadtxt(tmp_path / "d1.seg", dtype=np.int64))


def test_any_thread_count_gives_the_same_labels(torso):
    path, expected = torso
    v, f = ps.read(str(path))
    for threads in (1, 2, 5):
        labels, stats = ps.segment(v, f, threads=threads, return_statistics=True)
        assert stats["signature"]["threads"] == threads
        np.testing.assert_array_equal(labels, expected)


def test_defaults_and_part_colours_are_the_tools(torso):
    path, expected = torso
    v, f = ps.read(str(path))
    d = ps.defaults()
    assert set(d) == {"voxel_resolution", "exit_threshold", "max_depth", "consensus_grids", "threads", "refine_boundaries"}
    np.testing.assert_array_equal(ps.segment(v, f, **d), expected)  # the defaults as a front end shows them
    # The tool's PLY (ASCII): each face "3 i j k r g b part quality", coloured as part_colour says.
    lines = path.read_text().split("\n")
    end = lines.index("end_header")
    nv = int(next(l for l in lines if l.startswith("element vertex")).split()[2])
    for line in lines[end + 1 + nv : end + 1 + nv + len(f)]:
        words = line.split()
        assert tuple(int(x) for x in words[-5:-2]) == tuple(ps.part_colour(int(words[-2])))


def test_any_numeric_dtype_and_plain_lists(torso):
    v, f = ps.read(str(torso[0]))
    reference = ps.segment(v, f)
    np.testing.assert_array_equal(ps.segment(v.astype(np.float32).astype(np.float64), f.astype(np.int32)),
                                  ps.segment(v.astype(np.float32), f.astype(np.uint32)))
    np.testing.assert_array_equal(ps.segment(v, f.tolist()), reference)
    np.testing.assert_array_equal(ps.segment(np.asfortranarray(v), np.asfortranarray(f)), reference)


def test_polygon_faces_keep_one_label_per_face():
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)
    quads = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [2, 3, 7, 6], [1, 2, 6, 5], [0, 4, 7, 3]]
    labels = ps.segment(v, quads)
    assert labels.shape == (6,)
    np.testing.assert_array_equal(ps.segment(v, np.array(quads)), labels)
    assert ps.signature(v, quads).shape == (6,)


def test_hierarchy_and_statistics(torso):
    v, f = ps.read(str(torso[0]))
    labels, parts, stats = ps.segment(v, f, return_hierarchy=True, return_statistics=True)
    assert [p["label"] for p in parts] == list(range(labels.max() + 1))
    assert sum(len(p["faces"]) for p in parts) == len(f)
    for p in parts:
        assert np.all(labels[p["faces"]] == p["label"])
        assert (p["parent"] == -1) == (p["level"] == 1)
        assert 1 <= p["support"] <= stats["consensus_grids"]
    assert 0 <= stats["consensus_spread"] < 0.5
    assert stats["parts"] == labels.max() + 1 and stats["components"] == 1
    assert stats["signature"]["inside_voxels"] > 0
    only_stats = ps.segment(v, f, return_statistics=True)
    assert len(only_stats) == 2 and isinstance(only_stats[1], dict)


def test_a_large_mesh_is_decomposed_on_a_copy(torso):
    """The generated torso's 56,024 faces are above twice a copy of 10,000: the limbs are
    those of the mesh itself, and the statistics name the copy."""
    v, f = ps.read(str(torso[0]))
    labels, stats = ps.segment(v, f, coarse_faces=10000, consensus_grids=1, return_statistics=True)
    assert 0 < stats["simplified_faces"] <= 10001
    assert labels.max() == torso[1].max()
    # Each part of the copy's labels lies in one of the tool's (the numbering may differ).
    same = sum(np.bincount(torso[1][labels == l]).max() for l in range(labels.max() + 1))
    assert same > 0.95 * len(f)
    assert ps.segment(v, f, return_statistics=True)[1]["simplified_faces"] == 0
    with pytest.raises(ValueError, match=r"\[keyword coarse_faces\]"):
        ps.segment(v, f, coarse_faces=10)


def test_read_keeps_polygons(tmp_path):
    (tmp_path / "q.off").write_text("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")
    v, f = ps.read(str(tmp_path / "q.off"))
    assert v.shape == (4, 3) and isinstance(f, list) and f[0].tolist() == [0, 1, 2, 3]


@pytest.mark.parametrize("vertices, faces, message", [
    (np.zeros((4, 2)), [[0, 1, 2]], "vertices must be an array of shape"),
    ("abc", [[0, 1, 2]], "vertices must be an array of shape"),
    (np.eye(3), np.array([[0.0, 1.0, 2.0]]), "faces must be integers"),
    (np.eye(3), [[0, 1, 7]], "face 0 refers to vertex 7 of 3"),
    (np.eye(3), [[0, 1, -2]], "negative vertex index"),
    (np.eye(3), [["a", 1, 2]], "is not a sequence of integers"),
    (np.eye(3), 5, "faces must be an integer array"),
    (np.zeros((0, 3)), np.zeros((0, 3), int), "no faces"),
    (np.array([[0, 0, 0], [1, 0, 0], [np.nan, 1, 0]]), [[0, 1, 2]], "non-finite coordinate"),
])
def test_bad_input_is_a_value_error(vertices, faces, message):
    with pytest.raises(ValueError, match=message):
        ps.segment(vertices, faces)


def test_the_librarys_error_is_a_value_error_with_its_message(torso, tmp_path):
    # The generated torso (no file: reading a file is held to the limit too, and refused first).
    status, stderr = tool(tmp_path, "--memory-limit", "0.00001")
    assert status == 1
    v, f = ps.read(str(torso[0]))
    with pytest.raises(ValueError) as error:
        ps.segment(v, f, memory_limit=1e4)
    # The same message as the tool's, each naming its own way to change it (the table's).
    message, keyword = str(error.value).rsplit(" [", 1)
    assert keyword == "keyword memory_limit]"
    assert message + " [option --memory-limit]" in stderr
    with pytest.raises(ValueError, match="a flat surface: all 3 points lie in one plane"):
        ps.segment(np.eye(3), [[0, 1, 2]])


def test_read_is_held_to_the_memory_limit(torso, tmp_path):
    with pytest.raises(ValueError, match="more than the memory limit"):
        ps.read(str(torso[0]), memory_limit=1e4)
    # A 3 MB gzip bomb (3.2 GB of spaces) in a process whose address space is capped at 1.5 GB:
    # refused by its declared size, and by its expansion when the declared size lies.
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
    import make_hostile_files
    for name, declared in (("bomb.off.gz", None), ("lying.off.gz", 100)):
        bomb = tmp_path / name
        make_hostile_files.write_bomb(str(bomb), 3_200_000_000, declared)
        code = f"import poisson_segmentation as ps\ntry:\n ps.read({str(bomb)!r}, memory_limit=1e9)\nexcept ValueError as e: print(e)"
        cap = lambda: resource.setrlimit(resource.RLIMIT_AS, (1536 << 20, 1536 << 20))
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, preexec_fn=cap, timeout=120)
        assert r.returncode == 0, r.stderr
        assert "more than the memory limit" in r.stdout or "decompression bomb" in r.stdout, r.stdout
    # A tetrahedron of 1e-200 and one of 1e200 units under the same cap: one part each.
    code = ("import numpy as np, poisson_segmentation as ps\n"
            "v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)\n"
            "f = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]\n"
            "print([int(ps.segment(v * s, f).max()) + 1 for s in (1e-200, 1.0, 1e200)])")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, preexec_fn=cap, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[1, 1, 1]", r.stdout


def test_bad_parameters(torso):
    v, f = ps.read(str(torso[0]))
    with pytest.raises(TypeError, match="unexpected keyword argument 'resolution'"):
        ps.segment(v, f, resolution=64)
    with pytest.raises(TypeError, match="wrong type"):
        ps.segment(v, f, voxel_resolution="high")
    with pytest.raises(ValueError, match="poisson_solver takes 'multigrid', 'cg', 'cholesky'"):
        ps.segment(v, f, poisson_solver="magic")
    with pytest.raises(ValueError, match=r"the cut window must be in \[0, 0.9\] \[keyword cut_window\]"):
        ps.segment(v, f, cut_window=0.95)
    with pytest.raises(ValueError, match="the concave share of a cut must be in"):
        ps.segment(v, f, concave_cut_share=1.5)
    # The tool's spellings, an underscore read as a hyphen: both give the default's labels.
    assert (ps.segment(v, f, decomposition_strategy="all_branches", consensus_grids=1)
            == ps.segment(v, f, decomposition_strategy="all-branches", consensus_grids=1)).all()
    with pytest.raises(ValueError, match="decomposition_strategy takes 'paper', 'all-branches', got 'every'"):
        ps.segment(v, f, decomposition_strategy="every")
    with pytest.raises(TypeError, match="unexpected keyword argument 'max_depth'"):
        ps.signature(v, f, max_depth=1)  # a segmentation parameter
    with pytest.raises(ValueError):
        ps.read(str(torso[0]) + ".missing")


def test_the_gil_is_released_while_it_computes(torso):
    v, f = ps.read(str(torso[0]))
    started, result = threading.Event(), []

    def work():
        started.set()
        result.append(ps.segment(v, f, voxel_resolution=128))

    t = threading.Thread(target=work)
    t.start()
    started.wait()
    python_steps = 0
    while t.is_alive():  # runs only if the computation does not hold the GIL
        python_steps += 1
    t.join()
    assert len(result) == 1 and python_steps > 10000


def test_a_thread_pool_gives_the_serial_labels(torso):
    """Eight calls on four threads at once, the GIL released in each: the serial labels."""
    from concurrent.futures import ThreadPoolExecutor

    meshes = [ps.read(str(torso[0]))]
    for name in ("elephant.off", "dino.off", "camel.off"):
        path = os.path.join(SAMPLES, name)
        if SAMPLES and os.path.exists(path):
            meshes.append(ps.read(path))
    serial = [ps.segment(v, f, threads=1) for v, f in meshes]
    calls = [i % len(meshes) for i in range(8)]
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda i: ps.segment(*meshes[i], threads=2), calls))
    for i, labels in zip(calls, results):
        np.testing.assert_array_equal(labels, serial[i])
