#!/usr/bin/python3
"""Atlas sweep: every mesh of the given folders through the command-line tool
with every energy, positions only (--no-flips) and with flips, and one
Markdown row per mesh and energy: charts, the cut (seam length relative to
sqrt(surface area)), energy per unit surface area positions-only and with
flips, the relative energy, inverted triangles, boundary self-intersections,
status and times (CLI wall time; cut / parameterize / pack / export phases
of the flips run).

usage: sweep_atlas.py --tool build/tools/intrinsic_parameterize
                      [--timeout S] [--energies a,b] [DIR_OR_MESH ...]
Defaults to ../shared/data/closed and ../shared/data/genus when they exist.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.normpath(os.path.join(HERE, "..", "..", "shared", "data"))


def run(tool, mesh, energy, flips, out, timeout):
    cmd = [tool, mesh, "--energy", energy, "--output", out, "--quiet"]
    if not flips:
        cmd.append("--no-flips")
    t = time.time()
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "timeout", time.time() - t
    wall = time.time() - t
    try:
        with open(os.path.join(out, "stats.json")) as f:
            stats = json.load(f)
    except (OSError, ValueError):
        return None, "exit %d: %s" % (p.returncode, p.stderr.strip()[:120]), wall
    return stats, "exit %d" % p.returncode, wall


def per_area(stats):
    """Energy per unit surface area: the sum over charts for the additive
    energies, the area-weighted mean of the charts' (UV-area-normalized)
    energies for conformal."""
    charts = [c for c in stats.get("charts_detail", []) if c.get("packed")]
    area = sum(c["surface_area"] for c in charts)
    if not charts or area <= 0:
        # a disk: the single-disk stats
        e, a = stats.get("energy"), stats.get("input", {}).get("surface_area")
        if e is None or not a:
            return None
        return e if stats.get("energy_name") == "conformal" else e / a
    if stats.get("energy_name") == "conformal":
        return sum(c["energy"] * c["surface_area"] for c in charts) / area
    return sum(c["energy"] for c in charts) / area


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--timeout", type=float, default=900)
    ap.add_argument("--energies", default="harmonic,conformal,symmetric-dirichlet,arap")
    ap.add_argument("inputs", nargs="*")
    a = ap.parse_args()
    inputs = a.inputs or [d for d in (os.path.join(SHARED, "closed"), os.path.join(SHARED, "genus"))
                          if os.path.isdir(d)]
    meshes = []
    for i in inputs:
        if os.path.isdir(i):
            meshes += sorted(os.path.join(i, f) for f in os.listdir(i) if f.endswith(".off"))
        else:
            meshes.append(i)
    print("| mesh | faces | components (genus, loops) | energy | charts | seam len / sqrt(A) "
          "| E/A positions only | E/A flips | relative | flips | inverted | boundary overlaps "
          "| status | s no-flips | s flips (cut / param / pack / export) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    tmp = tempfile.mkdtemp(prefix="ip_sweep_")
    for mesh in meshes:
        for energy in a.energies.split(","):
            name = os.path.splitext(os.path.basename(mesh))[0]
            s0, st0, w0 = run(a.tool, mesh, energy, False, os.path.join(tmp, "a"), a.timeout)
            s1, st1, w1 = run(a.tool, mesh, energy, True, os.path.join(tmp, "b"), a.timeout)
            if s1 is None:
                print("| %s | | | %s | | | | | | | | | %s | %.2f | %.2f |"
                      % (name, energy, st1, w0, w1))
                sys.stdout.flush()
                continue
            comps = s1.get("input", {}).get("components") or []
            topo = ", ".join("g%d b%d" % (c["genus"], c["boundary_loops"]) for c in comps) \
                or "disk"
            e0 = per_area(s0) if s0 else None
            e1 = per_area(s1)
            rel = e1 / e0 if e0 and e1 is not None and e0 > 0 else None
            charts = s1.get("charts", 1)
            flips = sum(c.get("flips", 0) for c in s1.get("charts_detail", [])) \
                if "charts_detail" in s1 else s1.get("flips", {}).get("total")
            sec = s1.get("seconds", {})
            phases = "%.2f / %.2f / %.2f / %.2f" % (sec.get("cut", 0),
                                                   sec.get("parameterize", sec.get("total", 0)),
                                                   sec.get("pack", 0), sec.get("export", 0))
            fmt = lambda x: "%.6g" % x if x is not None and math.isfinite(x) else "-"
            print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.2f | %.2f (%s) |"
                  % (name, s1.get("input", {}).get("faces", s1.get("F")), topo, energy, charts,
                     fmt(s1.get("seam_length_relative", 0.0)), fmt(e0), fmt(e1), fmt(rel), flips,
                     s1.get("inverted_triangles"), s1.get("boundary_self_intersections", 0),
                     s1.get("status"), w0, w1, phases))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
