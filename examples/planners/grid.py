#!/usr/bin/env python3
"""A plain square-grid planner for vigil's external-planner protocol 1 (planners/EXTERNAL.md).

Reads the request on standard input and writes {"guards": [[x, y], ...], "stats": {...}} on
standard output. Python standard library only; the same request gives the same bytes (the seed is
not used: there is nothing random here).

Guards, with r = d cos(pi/k) the radius of the circle inside the range k-gon (k = disk_vertices):
  * every vertex of W. At d = inf that alone covers W exactly: the visibility polygon of a point p
    is either bounded by W's walls only (then p sees every vertex of its part of W) or has a
    window, and a window ends at a reflex vertex that p sees.
  * at finite d, also the points of a square grid of spacing s = r / sqrt(2) that lie inside W (a
    point that sees a corner of its grid cell is within s sqrt(2) = r of it), and points along
    every wall at most s apart (a point near a wall, whose cell corners lie behind the wall, sees
    a wall point within about 1.12 s). A pure grid cannot guarantee coverage in general (a
    passage narrower than s may hold no grid point, a corner may hide a pocket from all of
    them); the wall points and vertices cover the cases on vigil's generated maps and smoke maps,
    which the harness checks exactly like every planner (tests/experiments_external_test.cpp).
    Where they do not suffice, pass a smaller spacing.

params (all optional; the harness passes them unchecked, this script checks them):
  spacing   grid spacing in metres (default r / sqrt(2); at d = inf the default is no grid)
  walls     true/false: add the wall points (default true at finite d)

Try it:  vigil place generated:office:1 --range 5 --command "python3 examples/planners/grid.py" -o s.json
"""
import json
import math
import sys

PROTOCOL = 1


def fail(message):
    sys.stderr.write("grid.py: " + message + "\n")
    sys.exit(2)


def rings_of(workspace):
    rings = []
    for part in workspace["parts"]:
        rings.append(part["outer"])
        rings.extend(part["holes"])
    return rings


def row_crossings(rings, y):
    """x where the horizontal line at y crosses W's boundary, sorted (even-odd: inside between pairs)."""
    xs = []
    for ring in rings:
        n = len(ring)
        for i in range(n):
            (ax, ay), (bx, by) = ring[i], ring[(i + 1) % n]
            if (ay > y) != (by > y):
                xs.append(ax + (y - ay) * (bx - ax) / (by - ay))
    xs.sort()
    return xs


def main():
    try:
        request = json.load(sys.stdin)
    except ValueError as e:
        fail("standard input is not JSON: %s" % e)
    if request.get("protocol") != PROTOCOL:
        fail("expected protocol %d, got %r" % (PROTOCOL, request.get("protocol")))
    params = request.get("params", {})
    for key in params:
        if key not in ("spacing", "walls"):
            fail("unknown parameter %r (known: spacing, walls)" % key)
    rng = request["range"]
    finite = rng != "inf"
    k = request["disk_vertices"]
    if "spacing" in params:
        spacing = params["spacing"]
        if not isinstance(spacing, (int, float)) or isinstance(spacing, bool) or not spacing > 0:
            fail("spacing must be a positive number of metres, got %r" % (spacing,))
    else:
        spacing = rng * math.cos(math.pi / k) / math.sqrt(2) if finite else None
    walls = params.get("walls", finite)
    if not isinstance(walls, bool):
        fail("walls must be true or false, got %r" % (walls,))
    if walls and spacing is None:
        fail("walls needs a spacing at d = inf")

    rings = rings_of(request["workspace"])
    guards, seen = [], set()

    def add(x, y):
        if (x, y) not in seen:
            seen.add((x, y))
            guards.append([x, y])

    for ring in rings:
        for x, y in ring:
            add(x, y)
    vertices = len(guards)

    if walls:
        for ring in rings:
            n = len(ring)
            for i in range(n):
                (ax, ay), (bx, by) = ring[i], ring[(i + 1) % n]
                pieces = max(1, math.ceil(math.hypot(bx - ax, by - ay) / spacing))
                for j in range(1, pieces):
                    t = j / pieces
                    add(ax + t * (bx - ax), ay + t * (by - ay))
    wall_points = len(guards) - vertices

    if spacing is not None:
        xs = [p[0] for ring in rings for p in ring]
        ys = [p[1] for ring in rings for p in ring]
        x0, y0 = min(xs) + spacing / 2, min(ys) + spacing / 2
        rows = int((max(ys) - y0) / spacing) + 1
        for j in range(rows):
            y = y0 + j * spacing
            crossings = row_crossings(rings, y)
            for a, b in zip(crossings[0::2], crossings[1::2]):
                i = math.ceil((a - x0) / spacing)
                while x0 + i * spacing < b:
                    x = x0 + i * spacing
                    if x > a:
                        add(x, y)
                    i += 1
    grid_points = len(guards) - vertices - wall_points

    json.dump({"guards": guards,
               "stats": {"vertices": vertices, "wall_points": wall_points, "grid_points": grid_points,
                         "spacing": spacing}}, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
