#!/usr/bin/env python3
"""kerf at scale: planner time and peak memory against size, readers' MB/s against peers, and
`kerf plan` end to end. Run by `./scripts/bench --scale` (which builds kerf and kerf_scale).

Every measurement runs in a child process of its own (kerf_scale, kerf, or a peer), so that
the peak resident set (ru_maxrss from os.wait4) belongs to that one measurement.
Writes bench_scale.json in the current folder and, with matplotlib, the log-log plot
docs/img/scale.png (or where --plot says). Prints the tables and the log-log slopes.
"""
import argparse
import json
import math
import os
import platform
import subprocess
import sys
import tempfile
import threading
import time

KINDS = ["smooth", "noisy", "gear", "text", "sheet"]
SIZES = [1000, 10000, 100000, 1000000]
READER_SIZES = [10000, 100000, 1000000]
# Binary STL is 200 bytes a vertex here (four triangles): 10^6 would be 200 MB.
STL_SIZES = [10000, 100000]
# One run that takes longer than this is stopped; the larger sizes of that series are skipped.
TIMEOUT_S = 150


def run(cmd, timeout=TIMEOUT_S):
    """Runs cmd; returns (exit code or "timeout", stdout and stderr text)."""
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout", ""
    return p.returncode, p.stdout + p.stderr


def run_rusage(cmd, timeout=TIMEOUT_S):
    """Runs cmd with its output discarded; returns (wall s, peak RSS MB, exit code), or
    (None, None, "timeout"). os.wait4 gives the rusage of this one child."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    timer = threading.Timer(timeout, p.kill)
    timer.start()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    p.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
    killed = not timer.is_alive()
    timer.cancel()
    if killed:
        return None, None, "timeout"
    run_rusage.cpu = usage.ru_utime + usage.ru_stime  # CPU seconds of the same child
    return wall, usage.ru_maxrss / 1024.0, p.returncode


def json_line(text):
    for line in text.splitlines():
        if line.startswith("{"):
            return json.loads(line)
    raise RuntimeError("no JSON in output: " + text[-500:])


def slope(points):
    """Least-squares slope of log t against log n over points [(n, t)] with n >= 10^4
    (CPU seconds: steadier than wall time on a shared machine)."""
    pts = [(math.log10(n), math.log10(t)) for n, t in points if n >= 10000 and t and t > 0]
    if len(pts) < 2:
        return None
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    return sum((x - mx) * (y - my) for x, y in pts) / sxx if sxx > 0 else None


def planner_scale(scale_exe, sizes, kinds):
    rows = []
    for stage in ["closure", "plan"]:
        for kind in kinds:
            for n in sizes:
                code, out = run([scale_exe, stage, kind, str(n)])
                if code == "timeout":
                    rows.append({"stage": stage, "kind": kind, "requested": n, "status": "timeout",
                                 "seconds": None})
                    print(f"  {stage:8} {kind:7} {n:>8}  timed out after {TIMEOUT_S} s", flush=True)
                    break
                if code != 0:
                    rows.append({"stage": stage, "kind": kind, "requested": n, "status": "error",
                                 "error": out.strip()[-300:], "seconds": None})
                    print(f"  {stage:8} {kind:7} {n:>8}  failed: {out.strip()[-200:]}", flush=True)
                    break
                r = json_line(out)
                r["requested"] = n
                rows.append(r)
                print(f"  {stage:8} {kind:7} {r['vertices']:>8}  {r['seconds'] * 1e3:10.1f} ms "
                      f"(CPU {r['cpu_seconds'] * 1e3:9.1f} ms)  "
                      f"peak {r['peak_mb']:7.1f} MB  sections {r['sections']:5}  {r['status']}"
                      f"  (build_outline {r['outline_seconds'] * 1e3:.0f} ms)", flush=True)
    slopes = {}
    for stage in ["closure", "plan"]:
        for kind in kinds:
            s = slope([(r["vertices"], r["cpu_seconds"]) for r in rows
                       if r["stage"] == stage and r["kind"] == kind and r.get("seconds")])
            slopes[f"{stage}/{kind}"] = s
    return rows, slopes


PEER_DXF = """
import sys, time, ezdxf
t0 = time.perf_counter()
c0 = time.process_time()
doc = ezdxf.readfile(sys.argv[1])
n = len(doc.modelspace().query("LINE"))
print(time.perf_counter() - t0, n, time.process_time() - c0)
"""

PEER_SVG = """
import re, sys, time
import xml.etree.ElementTree as ET
t0 = time.perf_counter()
c0 = time.process_time()
root = ET.parse(sys.argv[1]).getroot()
number = re.compile(r"[-+]?(?:\\d+\\.?\\d*|\\.\\d+)(?:[eE][-+]?\\d+)?")
n = 0
for el in root.iter("{http://www.w3.org/2000/svg}path"):
    n += len([float(v) for v in number.findall(el.get("d", ""))]) // 2
print(time.perf_counter() - t0, n, time.process_time() - c0)
"""


def python_peer(script, path):
    """(wall s, CPU s) of the peer's read, timed inside it; (None, None) if it failed."""
    code, out = run(["/usr/bin/python3", "-c", script, path])
    if code != 0:
        return None, None
    words = out.split()
    return float(words[0]), float(words[2])


def readers(scale_exe, kerf_exe, tmp):
    rows = []
    plan = [("svg", "sheet", READER_SIZES), ("svg", "smooth", [1000000]), ("dxf", "sheet", READER_SIZES),
            ("stl", "smooth", STL_SIZES)]
    for fmt, kind, sizes in plan:
        for n in sizes:
            path = os.path.join(tmp, f"{kind}_{n}.{fmt}")
            code, out = run([scale_exe, "write", fmt, kind, str(n), path])
            if code != 0:
                print(f"  cannot write {path}: {out}")
                continue
            mb = os.path.getsize(path) / 1e6
            code, out = run([scale_exe, "read", path])
            if code != 0:
                rows.append({"format": fmt, "kind": kind, "vertices": n, "mb": mb, "status": "error",
                             "error": out.strip()[-300:]})
                print(f"  {fmt} {kind} {n}: kerf failed: {out.strip()[-200:]}")
                continue
            r = json_line(out)
            row = {"format": fmt, "kind": kind, "vertices": r["vertices"], "mb": mb,
                   "kerf_s": r["seconds"], "kerf_cpu_s": r["cpu_seconds"], "kerf_mb_s": mb / r["seconds"],
                   "kerf_peak_mb": r["peak_mb"]}
            if fmt == "dxf":
                peer, (t, t_cpu) = "ezdxf.readfile", python_peer(PEER_DXF, path)
            elif fmt == "svg":
                peer, (t, t_cpu) = "python xml.etree + path numbers", python_peer(PEER_SVG, path)
            else:
                # Both as whole processes: assimp's own command line against `kerf info`.
                peer = "assimp info (process)"
                t, _, _ = run_rusage(["assimp", "info", path])
                t_cpu = run_rusage.cpu if t else None
                kw, _, _ = run_rusage([kerf_exe, "info", path])
                row["kerf_info_s"] = kw
                row["kerf_info_cpu_s"] = run_rusage.cpu if kw else None
                row["kerf_info_mb_s"] = mb / kw if kw else None
            row["peer"] = peer
            row["peer_s"] = t
            row["peer_cpu_s"] = t_cpu
            row["peer_mb_s"] = mb / t if t else None
            # On a shared machine CPU time is the fairer ratio: both sides lose the same cores.
            row["kerf_cpu_mb_s"] = mb / r["cpu_seconds"] if r["cpu_seconds"] > 0 else None
            row["peer_cpu_mb_s"] = mb / t_cpu if t_cpu else None
            rows.append(row)
            extra = f"  kerf info {row['kerf_info_mb_s']:.1f} MB/s" if "kerf_info_mb_s" in row else ""
            peer_text = f"{row['peer_mb_s']:.1f} MB/s" if row["peer_mb_s"] else "failed"
            cpu_text = (f"   by CPU time: kerf {row['kerf_cpu_mb_s']:.1f}, peer {row['peer_cpu_mb_s']:.1f} MB/s"
                        if row["kerf_cpu_mb_s"] and row["peer_cpu_mb_s"] else "")
            print(f"  {fmt} {kind:6} {r['vertices']:>8} v {mb:7.1f} MB  kerf {row['kerf_mb_s']:6.1f} MB/s"
                  f"{extra}   {peer}: {peer_text}{cpu_text}", flush=True)
            os.remove(path)
    return rows


def end_to_end(scale_exe, kerf_exe, samples, tmp):
    rows = []
    inputs, stems = [], set()
    for f in sorted(os.listdir(samples)):
        stem, _, ext = f.rpartition(".")
        # kerf plan refuses two inputs that would write the same S.* (bracket.stl, .3mf)
        if ext in ("svg", "dxf", "stl", "obj", "ply", "3mf") and stem not in stems:
            stems.add(stem)
            inputs.append(os.path.join(samples, f))
    for jobs in (1, 2):
        out = os.path.join(tmp, f"out_j{jobs}")
        wall, peak, code = run_rusage([kerf_exe, "plan", "-q", "-j", str(jobs), "-o", out] + inputs)
        cpu = run_rusage.cpu if wall else None
        rows.append({"what": f"all {len(inputs)} samples", "jobs": jobs, "seconds": wall,
                     "cpu_seconds": cpu, "peak_mb": peak, "exit": code})
        text = f"{wall:.2f} s (CPU {cpu:.2f} s), peak {peak:.0f} MB" if wall else "timed out"
        print(f"  kerf plan -j {jobs} on {len(inputs)} samples: {text}, exit {code}", flush=True)
    # The feature-rich kinds at 10^5 with the default outputs are what the end-to-end target
    # names (docs/performance.md, End to end); traj,json beside them shows what the report,
    # the G-code and the rest cost. The wavy outline is the Performance issue's own example
    # (181 dips 2 to 12 mm deep round a 1.8 m circle), planned at Rmin 20 as there.
    runs = [("smooth", 1000000, "traj,json", []), ("smooth", 1000000, None, [])]
    for kind in ("noisy", "gear", "text", "sheet"):
        runs += [(kind, 100000, "traj,json", []), (kind, 100000, None, [])]
    runs += [("wavy", 100000, "traj,json", ["--rmin", "20"]), ("wavy", 100000, None, ["--rmin", "20"])]
    for kind, n, formats, extra in runs:
        path = os.path.join(tmp, f"{kind}_{n}.svg")
        run([scale_exe, "write", "svg", kind, str(n), path])
        out = os.path.join(tmp, f"out_{kind}_{n}")
        cmd = [kerf_exe, "plan", "-q", "-o", out] + extra + (["--formats", formats] if formats else []) + [path]
        wall, peak, code = run_rusage(cmd)
        what = f"{kind} {n} vertices ({os.path.getsize(path) / 1e6:.0f} MB SVG), formats " + (
            formats or "default") + ("".join(" " + a for a in extra))
        cpu = run_rusage.cpu if wall else None
        rows.append({"what": what, "jobs": 1, "seconds": wall, "cpu_seconds": cpu, "peak_mb": peak,
                     "exit": code})
        text = f"{wall:.2f} s (CPU {cpu:.2f} s), peak {peak:.0f} MB" if wall else "timed out"
        print(f"  kerf plan {what}: {text}, exit {code}", flush=True)
        os.remove(path)
    return rows


def plot(rows, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("  (no matplotlib: python3-matplotlib, see scripts/deps --bench; no plot)")
        return
    fig, (ax_t, ax_m) = plt.subplots(1, 2, figsize=(11, 4.5))
    for i, kind in enumerate(KINDS):
        colour = f"C{i}"
        for stage, style in (("plan", "-o"), ("closure", "--s")):
            pts = sorted((r["vertices"], r["cpu_seconds"], r["peak_mb"]) for r in rows
                         if r["kind"] == kind and r["stage"] == stage and r.get("seconds"))
            if not pts:
                continue
            ax_t.loglog([p[0] for p in pts], [p[1] for p in pts], style, color=colour,
                        label=f"{kind} {stage}")
            if stage == "plan":
                ax_m.loglog([p[0] for p in pts], [p[2] for p in pts], style, color=colour, label=kind)
    ns = [1e3, 1e6]
    ax_t.loglog(ns, [1e-3 * n / 1e3 for n in ns], ":", color="grey", label="slope 1")
    ax_t.set_xlabel("vertices")
    ax_t.set_ylabel("CPU seconds (fastest run)")
    ax_t.set_title("Time: whole planner (solid), closure (dashed)")
    ax_t.legend(fontsize=7, ncol=2)
    ax_m.set_xlabel("vertices")
    ax_m.set_ylabel("peak resident MB (whole process)")
    ax_m.set_title("Peak memory, whole planner")
    ax_m.legend(fontsize=7)
    for ax in (ax_t, ax_m):
        ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=90)
    print(f"  plot: {path}")


def machine():
    try:
        lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    except OSError:
        lscpu = ""
    keep = ("Model name", "CPU(s):", "Thread(s) per core", "CPU max MHz", "L2 cache", "L3 cache")
    return {"platform": platform.platform(), "lscpu": [l.strip() for l in lscpu.splitlines()
                                                     if l.strip().startswith(keep)],
            "load_average": os.getloadavg()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", required=True, help="the build folder (kerf_scale, kerf)")
    ap.add_argument("--source", required=True, help="the source folder (samples/)")
    ap.add_argument("--plot", help="where to write the PNG (default SOURCE/docs/img/scale.png)")
    ap.add_argument("--sizes", default=",".join(map(str, SIZES)), help="planner sizes, comma-separated")
    ap.add_argument("--kinds", default=",".join(KINDS))
    ap.add_argument("--only", default="planner,readers,e2e", help="parts to run, comma-separated")
    a = ap.parse_args()
    scale_exe = os.path.join(a.build, "tests/bench/kerf_scale")
    kerf_exe = os.path.join(a.build, "src/cli/kerf")
    parts = a.only.split(",")
    result = {"machine": machine()}
    print("machine:", "; ".join(result["machine"]["lscpu"]), "; load", result["machine"]["load_average"])
    with tempfile.TemporaryDirectory(prefix="kerf_scale_") as tmp:
        if "planner" in parts:
            print("\nPlanner scale (time: fastest run in the process; peak: ru_maxrss of the process)")
            rows, slopes = planner_scale(scale_exe, [int(s) for s in a.sizes.split(",")], a.kinds.split(","))
            result["planner"] = rows
            result["slopes"] = slopes
            print("\nLog-log slopes, 10^4 .. largest size (1 = linear):")
            for k, s in slopes.items():
                print(f"  {k:16} {s:.2f}" if s is not None else f"  {k:16} -")
            plot(rows, a.plot or os.path.join(a.source, "docs/img/scale.png"))
        if "readers" in parts:
            print("\nReaders (MB/s: file size / fastest in-process read; peers timed on the same file)")
            result["readers"] = readers(scale_exe, kerf_exe, tmp)
        if "e2e" in parts:
            print("\nEnd to end (kerf plan as a process; peak = its ru_maxrss)")
            result["end_to_end"] = end_to_end(scale_exe, kerf_exe, os.path.join(a.source, "samples"), tmp)
    with open("bench_scale.json", "w") as f:
        json.dump(result, f, indent=1)
    print("\nwrote bench_scale.json")


if __name__ == "__main__":
    sys.exit(main())
