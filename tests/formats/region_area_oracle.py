#!/usr/bin/env python3
"""The filled region's area, kerf against shapely's unary_union (an independent computation).

Random drawings of overlapping filled polygons (SVG elements: rectangles, triangles, stars)
and the same polygons as line art (DXF closed LWPOLYLINEs) are read by `kerf info --json`; the
region's area (outer loops minus holes) must match shapely's within 0.01 %. Polygons only, so
no curve is flattened on either side. Exit 0 on success, 1 on a mismatch, 77 when shapely or
ezdxf is missing (reported as skipped).

usage: region_area_oracle.py KERF OUTDIR
"""
import json
import math
import os
import random
import subprocess
import sys

try:
    import ezdxf
    from shapely.geometry import Polygon
    from shapely.ops import unary_union
except ImportError as e:
    print("skipped:", e)
    sys.exit(77)

RELATIVE = 1e-4  # the 0.01 %
DRAWINGS = 12


def random_polygon(rng):
    cx, cy = rng.uniform(100, 500), rng.uniform(100, 500)
    kind = rng.choice(["rect", "triangle", "star"])
    if kind == "rect":
        w, h, a = rng.uniform(40, 250), rng.uniform(40, 250), rng.uniform(0, math.pi)
        corners = [(-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, h / 2), (-w / 2, h / 2)]
        return [(cx + x * math.cos(a) - y * math.sin(a), cy + x * math.sin(a) + y * math.cos(a))
                for x, y in corners]
    if kind == "triangle":
        return [(cx + rng.uniform(-150, 150), cy + rng.uniform(-150, 150)) for _ in range(3)]
    r = rng.uniform(60, 160)
    return [(cx + (r if k % 2 == 0 else 0.45 * r) * math.cos(math.pi * k / 5),
             cy + (r if k % 2 == 0 else 0.45 * r) * math.sin(math.pi * k / 5)) for k in range(10)]


def filled_area(polygons):
    """SVG: every filled element paints its polygon; the region is their union."""
    return unary_union([Polygon(p).buffer(0) for p in polygons]).area


def line_art_area(polygons):
    """DXF: loops whose boundaries cross or touch are united; the united groups then nest by
    depth (even-odd), as docs/formats.md says."""
    shapes = [Polygon(p).buffer(0) for p in polygons]
    group = list(range(len(shapes)))

    def find(i):
        while group[i] != i:
            i = group[i]
        return i

    for i in range(len(shapes)):
        for j in range(i + 1, len(shapes)):
            if shapes[i].boundary.intersects(shapes[j].boundary):
                group[find(i)] = find(j)
    region = None
    for root in {find(i) for i in range(len(shapes))}:
        united = unary_union([s for k, s in enumerate(shapes) if find(k) == root])
        region = united if region is None else region.symmetric_difference(united)
    return region.area


def kerf_area(kerf, path):
    r = subprocess.run([kerf, "info", "--json", path], capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(r.stdout + r.stderr)
    loops = json.loads(r.stdout)["files"][0]["loops"]
    return sum(-l["area"] if l["hole"] else l["area"] for l in loops)


def write_svg(path, polygons):
    with open(path, "w") as f:
        f.write('<svg xmlns="http://www.w3.org/2000/svg" width="700mm" height="700mm" viewBox="0 0 700 700">\n')
        for p in polygons:
            pts = " ".join("%.6f,%.6f" % q for q in p)
            f.write('  <polygon fill="black" points="%s"/>\n' % pts)
        f.write("</svg>\n")


def write_dxf(path, polygons):
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    for p in polygons:
        doc.modelspace().add_lwpolyline(p, close=True)
    doc.saveas(path)


def main():
    kerf, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    rng = random.Random(2026)
    worst, failures = 0.0, 0
    for i in range(DRAWINGS):
        polygons = [random_polygon(rng) for _ in range(rng.randint(2, 7))]
        for ext, writer, oracle in ((".svg", write_svg, filled_area), (".dxf", write_dxf, line_art_area)):
            want = oracle(polygons)
            path = os.path.join(out, "region_%d%s" % (i, ext))
            writer(path, polygons)
            try:
                got = kerf_area(kerf, path)
            except RuntimeError as e:
                print("%s: not read: %s" % (path, e))
                failures += 1
                continue
            rel = abs(got - want) / want
            worst = max(worst, rel)
            if rel > RELATIVE:
                print("%s: kerf %.6f mm^2, shapely %.6f mm^2 (%.2e)" % (path, got, want, rel))
                failures += 1
    print("worst relative area difference %.2e over %d drawings" % (worst, 2 * DRAWINGS))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
