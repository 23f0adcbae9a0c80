#!/usr/bin/env python3
"""The loose start of the LIGGGHTS test state (in.make_state): 300 glass beads, 70 % of them
r = 0.3 mm and 30 % r = 0.4 mm by number, placed at random without overlap in a periodic
4 mm x 7.5 mm x 4 mm box (packing fraction about 0.35), as a LAMMPS data file (atom_style
granular: id type diameter density x y z). Also writes the two wall meshes bottom.stl (y = 0)
and top.stl (y = 7.5 mm), two triangles each, covering the periodic cell.
Usage: make_loose.py OUT_DIR (standard library only; the seed fixes the result)."""
import math
import random
import sys

out = sys.argv[1]
lx = lz = 4e-3
height = 7.5e-3
count = 300
random.seed(5)
beads = []
while len(beads) < count:
    r = 3e-4 if random.random() < 0.7 else 4e-4
    x, z = random.uniform(0, lx), random.uniform(0, lz)
    y = random.uniform(1.01 * r, height - 1.01 * r)
    free = True
    for bx, by, bz, br in beads:
        dx = x - bx
        dx -= lx * round(dx / lx)
        dz = z - bz
        dz -= lz * round(dz / lz)
        if dx * dx + (y - by) ** 2 + dz * dz < 1.0001 * (r + br) ** 2:
            free = False
            break
    if free:
        beads.append((x, y, z, r))
with open(f"{out}/loose.data", "w") as f:
    f.write(f"loose packing for the LIGGGHTS interop test state\n\n{count} atoms\n1 atom types\n\n")
    f.write(f"0 {lx!r} xlo xhi\n0 {height!r} ylo yhi\n0 {lz!r} zlo zhi\n\nAtoms\n\n")
    for k, (x, y, z, r) in enumerate(beads):
        f.write(f"{k + 1} 1 {2 * r!r} 2500 {x!r} {y!r} {z!r}\n")
for name, y, ny in (("bottom", 0.0, 1), ("top", height, -1)):
    with open(f"{out}/{name}.stl", "w") as f:
        f.write(f"solid {name}\n")
        for tri in (((0, 0), (lx, 0), (lx, lz)), ((0, 0), (lx, lz), (0, lz))):
            f.write(f" facet normal 0 {ny} 0\n  outer loop\n")
            for x, z in tri:
                f.write(f"   vertex {x!r} {y!r} {z!r}\n")
            f.write("  endloop\n endfacet\n")
        f.write(f"endsolid {name}\n")
solid = sum(4 / 3 * math.pi * b[3] ** 3 for b in beads)
print(f"packing fraction {solid / (lx * lz * height):.4f}")
