#!/usr/bin/env python3
"""Writes the samples of drawings as CAD programs and icon sets write them (docs/formats.md,
"Loops and the filled region" and "Fit-point splines"):

  samples/touching_icons.svg     filled icon shapes that touch at a point and overlap
  samples/overlapping_rects.dxf  a part drawn as a union of overlapping rectangles
  samples/fit_spline.dxf         a closed SPLINE given by fit points only
  samples/open_section.obj       a prism whose mid-height section has a 0.6 mm gap
                                 (one side triangle missing: not watertight)

usage: python3 scripts/samples/make_region_samples.py   (Debian's python3 with python3-ezdxf)
"""
import math
import os

import ezdxf

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SAMPLES = os.path.join(ROOT, "samples")


def write_text(name, text):
    with open(os.path.join(SAMPLES, name), "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


def touching_icons():
    # Black shapes as an icon set stacks them: a plate with a round window (evenodd), a
    # square touching the plate's corner at one point, and a disc overlapping its edge.
    write_text("touching_icons.svg", """<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" width="1200mm" height="900mm" viewBox="0 0 1200 900">
  <path id="plate" fill="#2e3436" fill-rule="evenodd"
        d="M 100 300 H 700 V 800 H 100 Z M 400 450 A 120 120 0 1 0 400.001 450 Z"/>
  <rect id="corner" x="700" y="0" width="300" height="300" fill="#2e3436"/>
  <circle id="disc" cx="700" cy="600" r="200" fill="#2e3436"/>
</svg>
""")


def overlapping_rects():
    # A bracket drawn by stacking three rectangles (closed LWPOLYLINEs) that overlap.
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    msp = doc.modelspace()
    for x0, y0, x1, y1 in [(0, 0, 900, 250), (0, 0, 250, 700), (150, 150, 550, 450)]:
        msp.add_lwpolyline([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], close=True)
    doc.saveas(os.path.join(SAMPLES, "overlapping_rects.dxf"))


def fit_spline():
    # A closed blob through 9 fit points, no control points and no tangents, as ezdxf and
    # many CAD exports write it.
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    pts = []
    for k in range(9):
        a = 2 * math.pi * k / 9
        r = 450 + 120 * math.cos(3 * a)
        pts.append((r * math.cos(a), r * math.sin(a)))
    pts.append(pts[0])
    spline = doc.modelspace().add_spline(pts)
    spline.closed = True
    doc.saveas(os.path.join(SAMPLES, "fit_spline.dxf"))


def open_section():
    # A 300 mm disc prism, 20 mm tall, with 1500 side facets (0.63 mm wide); one side
    # triangle is missing, so the section at z = 10 mm has a 0.6 mm gap.
    n, r, h = 1500, 300.0, 20.0
    lines = ["# kerf sample: a disc prism with one side triangle missing (not watertight)", "o open_disc"]
    for z in (0.0, h):
        for k in range(n):
            a = 2 * math.pi * k / n
            lines.append("v %.6f %.6f %.1f" % (r * math.cos(a), r * math.sin(a), z))
    lines.append("v 0 0 0")
    lines.append("v 0 0 %.1f" % h)
    bottom_c, top_c = 2 * n + 1, 2 * n + 2
    for k in range(n):
        b0, b1 = k + 1, (k + 1) % n + 1
        t0, t1 = b0 + n, b1 + n
        lines.append("f %d %d %d" % (bottom_c, b1, b0))
        lines.append("f %d %d %d" % (top_c, t0, t1))
        lines.append("f %d %d %d" % (b0, b1, t1))
        if k != n // 3:
            lines.append("f %d %d %d" % (b0, t1, t0))
    write_text("open_section.obj", "\n".join(lines) + "\n")


def main():
    touching_icons()
    overlapping_rects()
    fit_spline()
    open_section()


if __name__ == "__main__":
    main()
