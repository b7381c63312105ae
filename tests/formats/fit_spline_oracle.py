#!/usr/bin/env python3
"""The oracle for kerf's fit-point splines: ezdxf's fit_points_to_cad_cv (written to match
BricsCAD). Writes random fit-point splines, open and closed, with and without end tangents,
to OUTDIR/oracle.json with ezdxf's curve densely sampled, and each closed one as a DXF file
(fit points only, as CAD exports write them) that kerf reads end to end.

usage: fit_spline_oracle.py OUTDIR COUNT SEED
"""
import json
import math
import os
import random
import sys

import ezdxf
from ezdxf.math import fit_points_to_cad_cv

SAMPLES = 20000  # points of ezdxf's curve: chords far below 0.01 mm of sagitta


def open_points(rng):
    n = rng.randint(3, 12)
    x = 0.0
    pts = []
    for _ in range(n):
        x += rng.uniform(10, 80)
        pts.append((x, rng.uniform(-60, 60)))
    return pts


def closed_points(rng):
    # A star-shaped loop about the origin: sorted angles, radius 150 +- 40 mm, no crossing.
    n = rng.randint(5, 14)
    angles = sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
    pts = [(r * math.cos(a), r * math.sin(a))
           for a, r in ((a, rng.uniform(120, 180)) for a in angles)]
    return pts + [pts[0]]


def tangents_for(rng):
    if rng.random() < 0.5:
        return None
    a, b = rng.uniform(0, 2 * math.pi), rng.uniform(0, 2 * math.pi)
    return [(math.cos(a), math.sin(a)), (math.cos(b), math.sin(b))]


def main():
    out, count, seed = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    rng = random.Random(seed)
    cases = []
    for i in range(count):
        closed = i % 2 == 1
        pts = closed_points(rng) if closed else open_points(rng)
        tangents = tangents_for(rng)
        if closed and tangents:
            tangents = [tangents[0], tangents[0]]  # smooth at the seam, as a closed curve is
        curve = fit_points_to_cad_cv(pts, tangents=tangents)
        case = {"fit": pts, "tangents": tangents, "closed": closed,
                "reference": [(p.x, p.y) for p in curve.approximate(SAMPLES)]}
        if closed:
            doc = ezdxf.new("R2010")
            doc.header["$INSUNITS"] = 4
            spline = doc.modelspace().add_spline(pts)
            spline.closed = True
            if tangents:
                spline.dxf.start_tangent = (*tangents[0], 0)
                spline.dxf.end_tangent = (*tangents[1], 0)
            case["dxf"] = os.path.join(out, f"spline_{i}.dxf")
            doc.saveas(case["dxf"])
        cases.append(case)
    with open(os.path.join(out, "oracle.json"), "w") as f:
        json.dump(cases, f)


if __name__ == "__main__":
    main()
