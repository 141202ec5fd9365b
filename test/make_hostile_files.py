#!/usr/bin/env python3
"""Writes the hostile inputs of the tests into a folder, generated rather than committed:

  bomb.off.gz        an OFF header, 3.2e9 spaces and a tetrahedron, gzip-compressed to about 3 MB
  bomb_lying.off.gz  the same, its trailer declaring 100 bytes
  spaces.off         the same uncompressed content, with SPACES spaces (default 2e8)
  tetra_SCALE.off    a unit tetrahedron scaled by 1e-300, 1e-200, 1e100, 1e160, 1e200, 1e300

Usage: make_hostile_files.py DIR [SPACES]"""
import os, struct, sys, zlib

HEADER = b"OFF\n4 4 0\n"
TETRA = b"\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"


def write_bomb(path, spaces, declared=None):
    """A gzip member of HEADER, `spaces` spaces, TETRA: one chunk of spaces is deflated once,
    after a full flush (which resets the compressor), and its blocks repeated."""
    chunk = b" " * (1 << 24)
    repeats, rest = divmod(spaces, len(chunk))
    z = zlib.compressobj(9, zlib.DEFLATED, -15)
    head = z.compress(HEADER) + z.flush(zlib.Z_FULL_FLUSH)
    block = z.compress(chunk) + z.flush(zlib.Z_FULL_FLUSH)
    tail = z.compress(b" " * rest + TETRA) + z.flush()
    crc = zlib.crc32(HEADER)
    for _ in range(repeats):
        crc = zlib.crc32(chunk, crc)
    crc = zlib.crc32(b" " * rest + TETRA, crc)
    size = len(HEADER) + spaces + len(TETRA)
    with open(path, "wb") as f:
        f.write(b"\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03" + head)
        for _ in range(repeats):
            f.write(block)
        f.write(tail + struct.pack("<II", crc, (size if declared is None else declared) & 0xFFFFFFFF))


def main():
    out = sys.argv[1]
    spaces = int(float(sys.argv[2])) if len(sys.argv) > 2 else 200_000_000
    os.makedirs(out, exist_ok=True)
    write_bomb(os.path.join(out, "bomb.off.gz"), 3_200_000_000)
    write_bomb(os.path.join(out, "bomb_lying.off.gz"), 3_200_000_000, declared=100)
    with open(os.path.join(out, "spaces.off"), "wb") as f:
        f.write(HEADER)
        block = b" " * (1 << 24)
        for _ in range(spaces // len(block)):
            f.write(block)
        f.write(b" " * (spaces % len(block)) + TETRA)
    for scale in ("1e-300", "1e-200", "1e100", "1e160", "1e200", "1e300"):
        s = float(scale)
        points = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
        with open(os.path.join(out, f"tetra_{scale}.off"), "w") as f:
            f.write("OFF\n4 4 0\n")
            for p in points:
                f.write(" ".join(repr(c * s) for c in p) + "\n")
            f.write("3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")


if __name__ == "__main__":
    main()
