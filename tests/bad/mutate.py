#!/usr/bin/env python3
"""Mutation test: damages every sample drawing in four ways and reads each mutant with kerf.

Mutations: random bit flips, a truncation, a duplicated chunk, and mangled numbers (a number
replaced by NaN, an infinity, a value beyond float range, a huge count, a sign flip). Each
mutant is read with `kerf info` (or another command with --command); the run passes when
every mutant ends with exit status 0, 1 or 3 within the time limit. Mutants that crash,
hang or end otherwise are kept in the findings folder to be turned into tests/bad/ files.

Seeded, so a failure reproduces: `tests/bad/mutate.py --kerf build/src/cli/kerf --seed 7
--per-file 50`.
"""
import argparse
import os
import pathlib
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile

# Extensions kerf reads as drawings; other files under samples/ (profiles) are skipped.
DRAWING_EXTENSIONS = {".dxf", ".svg", ".stl", ".obj", ".ply", ".3mf", ".off"}
# Statuses kerf may end with on any input: success, bad input, incomplete plan.
ALLOWED_STATUSES = {0, 1, 3}
NUMBER = re.compile(rb"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")
MANGLED = [b"nan", b"NaN", b"inf", b"-inf", b"1e400", b"-1e400", b"4294967296",
           b"99999999999", b"-0", b"1e-320", b"18446744073709551617", b"-2147483649"]


def flip_bits(data, rng):
    out = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        i = rng.randrange(len(out))
        out[i] ^= 1 << rng.randrange(8)
    return bytes(out)


def truncate(data, rng):
    return data[:rng.randrange(len(data))]


def duplicate_chunk(data, rng):
    a = rng.randrange(len(data))
    b = min(len(data), a + rng.randint(1, 4096))
    at = rng.randrange(len(data) + 1)
    return data[:at] + data[a:b] * rng.randint(1, 4) + data[at:]


def mangle_numbers(data, rng):
    spans = [m.span() for m in NUMBER.finditer(data[:1 << 20])]
    if not spans:
        return flip_bits(data, rng)
    out = data
    for a, b in sorted(rng.sample(spans, min(len(spans), rng.randint(1, 5))), reverse=True):
        out = out[:a] + rng.choice(MANGLED) + out[b:]
    return out


MUTATIONS = [flip_bits, truncate, duplicate_chunk, mangle_numbers]


def inputs(root):
    files = []
    for folder in ("samples", "tests/data"):
        for p in sorted((root / folder).rglob("*")):
            if p.is_file() and p.suffix.lower() in DRAWING_EXTENSIONS:
                files.append(p)
    return files


def run_one(kerf, command, path, timeout):
    """(kind, why, what ended the run: an exit status, a signal name or "hang")."""
    args = [kerf] + command + [str(path)]
    try:
        r = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return "hang", f"still running after {timeout} s", "hang"
    if r.returncode < 0:
        name = signal.Signals(-r.returncode).name
        return "crash", f"killed by {name}", name
    if r.returncode not in ALLOWED_STATUSES:
        return "status", f"exit status {r.returncode}: {r.stderr.decode(errors='replace')[-300:]}", r.returncode
    return "ok", "", r.returncode


def main():
    root = pathlib.Path(__file__).resolve().parents[2]
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kerf", required=True, help="the kerf program")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--per-file", type=int, default=40, help="mutants per input file")
    ap.add_argument("--timeout", type=float, default=20.0, help="seconds before a run is a hang")
    ap.add_argument("--findings", default=str(root / "build-findings" / "mutants"),
                    help="folder that keeps failing mutants")
    ap.add_argument("--only", default="", help="only inputs whose name contains this")
    ap.add_argument("--command", default="info", help="kerf subcommand and flags, e.g. 'info'")
    a = ap.parse_args()

    rng = random.Random(a.seed)
    command = a.command.split()
    counts = {}
    endings = {}  # (format, exit status or signal) -> mutants
    failures = []
    with tempfile.TemporaryDirectory(prefix="kerf-mutants-") as tmp:
        for src in inputs(root):
            if a.only and a.only not in src.name:
                continue
            data = src.read_bytes()
            if not data:
                continue
            for k in range(a.per_file):
                mutation = MUTATIONS[k % len(MUTATIONS)]
                mutant = pathlib.Path(tmp) / f"{src.stem}.{mutation.__name__}.{k}{src.suffix}"
                mutant.write_bytes(mutation(data, rng))
                kind, why, ending = run_one(a.kerf, command, mutant, a.timeout)
                counts[kind] = counts.get(kind, 0) + 1
                key = (src.suffix.lower().lstrip("."), str(ending))
                endings[key] = endings.get(key, 0) + 1
                if kind != "ok":
                    os.makedirs(a.findings, exist_ok=True)
                    kept = pathlib.Path(a.findings) / mutant.name
                    shutil.copy(mutant, kept)
                    failures.append(f"{kept}: {kind}: {why} (from {src.relative_to(root)})")
                mutant.unlink()
    total = sum(counts.values())
    print(f"mutate: {total} mutants, " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))
    for fmt in sorted({f for f, _ in endings}):
        seen = ", ".join(f"{e}: {n}" for (f, e), n in sorted(endings.items()) if f == fmt)
        print(f"  {fmt}: {sum(n for (f, _), n in endings.items() if f == fmt)} mutants, ended by {seen}")
    for f in failures:
        print("  " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
