#!/usr/bin/env python3
"""Writes a closed UV sphere of about TRIANGLES triangles as an OBJ file, a user mesh for the
speed programs (--mesh-dir):

    python3 perf/tools/sphere_mesh.py TRIANGLES OUT.obj

The sphere has `slices` segments around its axis and `stacks` bands from pole to pole, one
vertex at each pole: 2 * slices * (stacks - 1) triangles, slices = stacks * 5 / 4 rounded."""
import math
import sys


def sphere(triangles):
    # 2 * slices * (stacks - 1) ~ triangles with slices ~ 1.25 stacks
    stacks = max(3, round(math.sqrt(triangles / 2.5)))
    slices = max(3, round(triangles / (2 * (stacks - 1))))
    vertices = [(0.0, 0.0, 1.0)]
    for i in range(1, stacks):
        theta = math.pi * i / stacks
        for j in range(slices):
            phi = 2 * math.pi * j / slices
            vertices.append((math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi),
                             math.cos(theta)))
    vertices.append((0.0, 0.0, -1.0))
    south = len(vertices) - 1
    ring = lambda i, j: 1 + (i - 1) * slices + j % slices  # 0-based, band i in 1..stacks-1
    faces = []
    for j in range(slices):
        faces.append((0, ring(1, j), ring(1, j + 1)))
        faces.append((south, ring(stacks - 1, j + 1), ring(stacks - 1, j)))
    for i in range(1, stacks - 1):
        for j in range(slices):
            a, b = ring(i, j), ring(i, j + 1)
            c, d = ring(i + 1, j), ring(i + 1, j + 1)
            faces.append((a, c, d))
            faces.append((a, d, b))
    return vertices, faces


def main():
    if len(sys.argv) != 3 or not sys.argv[1].isdigit():
        sys.exit("usage: sphere_mesh.py TRIANGLES OUT.obj")
    vertices, faces = sphere(int(sys.argv[1]))
    with open(sys.argv[2], "w") as f:
        f.write(f"# UV sphere, {len(faces)} triangles\n")
        f.writelines(f"v {x:.9f} {y:.9f} {z:.9f}\n" for x, y, z in vertices)
        f.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in faces)


if __name__ == "__main__":
    main()
