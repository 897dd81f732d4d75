#!/usr/bin/python3
"""A closed, outward-oriented STL of a block of cubes with a straight vertical channel through it,
for the drain-map tests: the boundary faces of the solid cubes, two triangles each, corners on
the integer lattice times the cube's edge (exact in both forms).

  voxel_stl.py PREFIX CUBES CHANNEL EDGE_MM   writes PREFIX.stl (binary), PREFIX_ascii.stl and
                                              PREFIX_open.stl (binary, one triangle short)
"""
import struct
import sys


def faces(n, c):
    lo = (n - c) // 2
    solid = lambda i, j, k: 0 <= i < n and 0 <= j < n and 0 <= k < n and not (lo <= i < lo + c and lo <= j < lo + c)
    # The four corners of each face, counter-clockwise seen from outside.
    quads = {(1, 0, 0): [(1, 0, 0), (1, 1, 0), (1, 1, 1), (1, 0, 1)],
             (-1, 0, 0): [(0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)],
             (0, 1, 0): [(0, 1, 0), (0, 1, 1), (1, 1, 1), (1, 1, 0)],
             (0, -1, 0): [(0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1)],
             (0, 0, 1): [(0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)],
             (0, 0, -1): [(0, 0, 0), (0, 1, 0), (1, 1, 0), (1, 0, 0)]}
    for k in range(n):
        for j in range(n):
            for i in range(n):
                if not solid(i, j, k):
                    continue
                for (di, dj, dk), q in quads.items():
                    if solid(i + di, j + dj, k + dk):
                        continue
                    p = [(i + a, j + b, k + e) for a, b, e in q]
                    yield (p[0], p[1], p[2])
                    yield (p[0], p[2], p[3])


def main(prefix, n, c, edge):
    tris = [[tuple(edge * x for x in v) for v in t] for t in faces(n, c)]
    for name, ts in ((prefix + ".stl", tris), (prefix + "_open.stl", tris[1:])):
        with open(name, "wb") as f:
            f.write(b"voxel block".ljust(80, b" ") + struct.pack("<I", len(ts)))
            for t in ts:
                f.write(struct.pack("<12fH", 0, 0, 0, *[x for v in t for x in v], 0))
    with open(prefix + "_ascii.stl", "w") as f:
        f.write("solid block\n")
        for t in tris:
            f.write(" facet normal 0 0 0\n  outer loop\n")
            for v in t:
                f.write("   vertex %.9g %.9g %.9g\n" % tuple(struct.unpack("<3f", struct.pack("<3f", *v))))
            f.write("  endloop\n endfacet\n")
        f.write("endsolid block\n")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]))
