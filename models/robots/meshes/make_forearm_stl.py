"""Writes forearm.stl for desk6.urdf: a hexagonal prism along +x, 0.20 m long, 20 mm from axis to corner.

Binary STL, written with the standard library only: python3 models/robots/meshes/make_forearm_stl.py
"""
import math
import os
import struct

LENGTH, RADIUS, SIDES = 0.20, 0.02, 6


def main():
    ring = [(RADIUS * math.cos(2 * math.pi * k / SIDES), RADIUS * math.sin(2 * math.pi * k / SIDES))
            for k in range(SIDES)]
    tris = []
    for k in range(SIDES):
        (y0, z0), (y1, z1) = ring[k], ring[(k + 1) % SIDES]
        a, b, c, d = (0, y0, z0), (0, y1, z1), (LENGTH, y1, z1), (LENGTH, y0, z0)
        tris += [(a, b, c), (a, c, d)]                           # side
        tris += [((0, 0, 0), b, a), ((LENGTH, 0, 0), d, c)]      # end caps
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "forearm.stl")
    with open(path, "wb") as f:
        f.write(b"c2g desk6 forearm".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", 0, 0, 0))
            for v in t:
                f.write(struct.pack("<3f", *v))
            f.write(struct.pack("<H", 0))
    print(f"wrote {path}: {len(tris)} triangles")


if __name__ == "__main__":
    main()
