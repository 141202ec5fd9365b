#!/usr/bin/env bash
# A real client reads the PLY: MeshLab's meshlabserver loads poisson_segment's PLY and saves it
# again with the face colours and the face quality; both must be ours, face by face. Skips
# (exit 77) when meshlabserver or xvfb-run is missing. Usage: meshlab_test.sh TOOL [MESH]
set -u
tool=$1
mesh=${2:-}
if ! command -v meshlabserver >/dev/null || ! command -v xvfb-run >/dev/null; then
  echo "meshlabserver or xvfb-run is not installed (Debian packages meshlab, xvfb): skipped"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$tool" --ply "$work/ours.ply" --seg "$work/ours.seg" $mesh >/dev/null || exit 1
# meshlabserver needs a display even without a window; -m fc fq: save face colour and quality.
timeout 300 xvfb-run -a meshlabserver -i "$work/ours.ply" -o "$work/meshlab.ply" -m fc fq >"$work/log" 2>&1
if [ ! -s "$work/meshlab.ply" ]; then
  echo "FAIL: meshlabserver wrote nothing"
  cat "$work/log"
  exit 1
fi
python3 - "$work/ours.ply" "$work/meshlab.ply" <<'PY'
import struct, sys

def header(data):
    end = data.index(b"end_header\n") + len(b"end_header\n")
    return data[:end].decode().split("\n"), end

def ours(path):  # ASCII: x y z / n i... r g b part quality
    lines = open(path).read().split("\n")
    end = lines.index("end_header")
    nv = int(next(l for l in lines if l.startswith("element vertex")).split()[2])
    nf = int(next(l for l in lines if l.startswith("element face")).split()[2])
    faces = [l.split() for l in lines[end + 1 + nv:end + 1 + nv + nf]]
    return [(tuple(int(x) for x in f[-5:-2]), float(f[-1])) for f in faces]

def meshlab(path):  # what MeshLab wrote: binary little endian, face properties in its order
    data = open(path, "rb").read()
    head, at = header(data)
    assert "format binary_little_endian 1.0" in head, head[:3]
    vertex_at = next(i for i, l in enumerate(head) if l.startswith("element vertex"))
    face_at = next(i for i, l in enumerate(head) if l.startswith("element face"))
    nv, nf = int(head[vertex_at].split()[2]), int(head[face_at].split()[2])
    sizes = {"float": 4, "uchar": 1, "int": 4, "double": 8}
    at += nv * sum(sizes[l.split()[1]] for l in head[vertex_at + 1:face_at])
    props = [l.split()[-1] for l in head[face_at + 1:] if l.startswith("property")]
    assert props == ["vertex_indices", "red", "green", "blue", "alpha", "quality"], props
    faces = []
    for _ in range(nf):
        n = data[at]
        at += 1 + 4 * n
        r, g, b, a, q = struct.unpack_from("<4Bf", data, at)
        at += 8
        faces.append(((r, g, b), q))
    return faces

a, b = ours(sys.argv[1]), meshlab(sys.argv[2])
assert len(a) == len(b), (len(a), len(b))
assert all(x[0] == y[0] for x, y in zip(a, b)), "colours differ"
assert all(abs(x[1] - y[1]) <= 1e-6 * max(1.0, abs(x[1])) for x, y in zip(a, b)), "quality differs"
assert max(x[1] for x in a) > 0
print(f"MeshLab read {len(b)} faces with our colours and quality")
PY
