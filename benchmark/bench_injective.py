#!/usr/bin/env python3
# Copyright (c) 2026 Intrinsic_parameterization contributors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Injective ARAP against unconstrained ARAP over a mesh corpus.

Runs the command-line tool twice per mesh, `--energy arap --no-injective`
and `--energy arap --injective` (with flips unless --no-flips is given,
otherwise the tool's defaults), one process at a time with a per-run
timeout, and prints per mesh: faces, the unconstrained energy and inverted
triangle count, the injective energy and inverted count, their ratio, and
both `parameterize` times (from stats.json). The closing `summary` lines give
the median and maximum ratio and how many meshes are within 1%.

    benchmark/bench_injective.py --tool build/tools/intrinsic_parameterize \\
        [--meshes DIR] [--max-faces N] [--timeout S] [--no-flips] [--csv FILE]
"""

import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile


def faces_of(path):
    """Face count from an OFF header (0 if unreadable)."""
    with open(path) as f:
        words = []
        for line in f:
            line = line.split("#")[0].strip()
            if line:
                words += line.split()
            if len(words) >= 4:
                break
    try:
        return int(words[2]) if words[0] == "OFF" else int(words[1])
    except (IndexError, ValueError):
        return 0


def run(tool, mesh, injective, flips, timeout, out):
    args = [tool, mesh, "-o", out, "--energy", "arap", "-q",
            "--injective" if injective else "--no-injective"]
    if not flips:
        args.append("--no-flips")
    try:
        p = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           timeout=timeout, text=True)
    except subprocess.TimeoutExpired:
        return {"status": "timeout"}
    if p.returncode != 0:
        return {"status": "exit %d: %s" % (p.returncode, p.stderr.strip().splitlines()[-1:]) }
    with open(os.path.join(out, "stats.json")) as f:
        s = json.load(f)
    return {"status": "ok", "energy": s["energy"], "inverted": s["inverted_triangles"],
            "seconds": s["seconds"]["parameterize"]}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tool", default=os.path.join(here, "..", "build", "tools",
                                                   "intrinsic_parameterize"))
    ap.add_argument("--meshes", default=os.path.join(here, "..", "..", "shared", "data",
                                                     "meshes"))
    ap.add_argument("--max-faces", type=int, default=100000)
    ap.add_argument("--timeout", type=float, default=300)
    ap.add_argument("--no-flips", action="store_true")
    ap.add_argument("--filter", default="", help="comma-separated name substrings")
    ap.add_argument("--csv")
    a = ap.parse_args()
    meshes = sorted((faces_of(os.path.join(a.meshes, m)), m)
                    for m in os.listdir(a.meshes) if m.endswith(".off"))
    keys = [k for k in a.filter.split(",") if k]
    rows = []
    print("%-40s %7s %14s %6s %14s %6s %9s %8s %8s" %
          ("mesh", "faces", "E_unconstr", "inv", "E_injective", "inv", "ratio", "t_unc", "t_inj"))
    sys.stdout.flush()
    with tempfile.TemporaryDirectory() as tmp:
        for nf, m in meshes:
            name = m[:-4]
            if keys and not any(k in name for k in keys):
                continue
            if nf > a.max_faces:
                print("skip %s: %d faces > --max-faces %d" % (name, nf, a.max_faces))
                continue
            path = os.path.join(a.meshes, m)
            r = [run(a.tool, path, inj, not a.no_flips, a.timeout, os.path.join(tmp, str(inj)))
                 for inj in (False, True)]
            if any(x["status"] != "ok" for x in r):
                print("skip %s: %s / %s" % (name, r[0]["status"], r[1]["status"]))
                continue
            ratio = r[1]["energy"] / r[0]["energy"] if r[0]["energy"] > 0 else float("nan")
            rows.append({"mesh": name, "faces": nf, "energy": r[0]["energy"],
                         "inverted": r[0]["inverted"], "seconds": r[0]["seconds"],
                         "injective_energy": r[1]["energy"],
                         "injective_inverted": r[1]["inverted"],
                         "injective_seconds": r[1]["seconds"], "ratio": ratio})
            print("%-40s %7d %14.8g %6d %14.8g %6d %9.5f %8.3f %8.3f" %
                  (name, nf, r[0]["energy"], r[0]["inverted"], r[1]["energy"], r[1]["inverted"],
                   ratio, r[0]["seconds"], r[1]["seconds"]))
            sys.stdout.flush()
    if a.csv and rows:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
    ratios = [x["ratio"] for x in rows if x["ratio"] == x["ratio"]]
    if ratios:
        within = sum(1 for q in ratios if q <= 1.01)
        print("summary: %d meshes, median ratio %.5f, max %.5f, within 1%%: %d (%.0f%%)" %
              (len(ratios), statistics.median(ratios), max(ratios), within,
               100.0 * within / len(ratios)))
        print("summary: unconstrained runs with inverted triangles: %d; injective: %d" %
              (sum(1 for x in rows if x["inverted"] > 0),
               sum(1 for x in rows if x["injective_inverted"] > 0)))
        print("summary: time ratio injective / unconstrained, median %.3f" %
              statistics.median(x["injective_seconds"] / max(x["seconds"], 1e-9) for x in rows))


if __name__ == "__main__":
    main()
