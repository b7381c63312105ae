#!/usr/bin/env python3
"""Reads Google Benchmark's JSON (bench.json) and prints the side-by-side ratios: kerf's
Dubins solver against OMPL's DubinsStateSpace on the same queries in the same run.
Medians of CPU time per query (the machine is shared; wall time includes waiting)."""
import json
import sys

PAIRS = [  # (what, kerf benchmark, peer benchmark)
    ("Dubins length, near (all six words)", "BM_Dubins_KerfShortestLength/0", "BM_Dubins_OmplDistance/0"),
    ("Dubins length, far (CSC only)", "BM_Dubins_KerfShortestLength/1", "BM_Dubins_OmplDistance/1"),
    ("Dubins path with geometry, near", "BM_Dubins_KerfShortestPath/0", "BM_Dubins_OmplDistance/0"),
    ("Dubins path with geometry, far", "BM_Dubins_KerfShortestPath/1", "BM_Dubins_OmplDistance/1"),
]


def medians(doc):
    out = {}
    for b in doc.get("benchmarks", []):
        if b.get("aggregate_name") == "median":
            out[b["run_name"]] = b["cpu_time"]
        elif b.get("run_type") == "iteration" and b["run_name"] not in out:
            out[b["run_name"]] = b["cpu_time"]
    return out


def main(path):
    with open(path) as f:
        doc = json.load(f)
    m = medians(doc)
    lines = []
    for what, ours, peer in PAIRS:
        if ours in m and peer in m:
            lines.append(f"{what}: kerf {m[ours]:.0f} ns, OMPL {m[peer]:.0f} ns per query: "
                         f"{m[peer] / m[ours]:.2f}x OMPL's throughput")
    if lines:
        print("\nSide by side (medians of CPU time):")
        print("\n".join("  " + l for l in lines))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "bench.json")
