#!/usr/bin/python3
"""The hard meshes of the corpus through every energy with flips, via the tool.

usage: degenerate_sweep.py --tool build/tools/intrinsic_parameterize
                           [--manifest ../shared/data/MANIFEST.tsv] [--timeout 120]
                           [--max-faces 40000] [--energies harmonic,conformal,...]
                           [--work DIR] [--tool-args "..."]

Selects the manifest's hard cases: minimum angle below 1 degree, aspect
ratio above 1000, zero-area faces (notes), CAD parts, and the meshes the
corpus README names as hard (`HARD` below); disks and closed / higher-genus
meshes alike (the latter are cut into charts by the tool's default
`--cut auto`). Meshes above --max-faces are skipped and listed. Each run
has a wall-clock timeout (the machine is shared: keep the sweep moderate).

Per run it records: exit code and stats.json status; "NaN check": whether
any number in uv.obj, intrinsic.obj, intrinsic_lengths.txt, layout.svg or
stats.json is NaN or
infinite (stats.json writes non-finite doubles as null: a null energy
counts as NaN; the atlas's total energy of a conformal run is null by
design, per-chart energies are checked instead); inverted UV triangles
(stats.json, summed over charts); the mollification delta (0: nothing
changed); wall time. Prints a Markdown table, and exits 1 when a run ended
without a result and without a clear error (crash, timeout, NaN, or an
inverted triangle for symmetric Dirichlet).
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

HARD = {"wildmeshing_adaptive_tess_uv", "optcuts_hand_yaron_f10000",
        "cgal_cylinder_locally_refined", "optcuts_torus_on_plane", "tinyad_armadillo_cut_low",
        "gpparam_camel_head", "bff_face", "cgal_alstom_test4_cc0", "cgal_boeing_ccdisk",
        "trimesh_capsule"}
ENERGIES = ["harmonic", "conformal", "symmetric-dirichlet", "arap"]


def selected(row):
    name = os.path.splitext(os.path.basename(row["file"]))[0]
    notes = row.get("notes", "")
    try:
        angle = float(row["min_angle_deg"])
        aspect = float(row["max_aspect_ratio"])
    except ValueError:
        angle, aspect = 90.0, 1.0
    return (name in HARD or angle < 1.0 or aspect > 1000 or "zero-area" in notes
            or "zero_area" in notes or "CAD" in notes)


NON_FINITE = re.compile(r"(?<![A-Za-z])(nan|inf|infinity)(?![A-Za-z])", re.IGNORECASE)


def bad_numbers(path):
    """Count of NaN / infinite numbers written in a text file (None if absent)."""
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        return len(NON_FINITE.findall(f.read()))


def stats_nan(stats):
    """Non-finite energies in stats.json (null where a number is expected)."""
    bad = 0
    charts = stats.get("charts_detail")
    if charts is not None:
        for c in charts:
            if c.get("status") == "ok" and c.get("energy") is None:
                bad += 1
        return bad
    for k in ("energy", "raw_energy", "uv_obj_energy"):
        if k in stats and stats[k] is None:
            bad += 1
    return bad


def run_one(tool, mesh, energy, out, timeout, extra):
    shutil.rmtree(out, ignore_errors=True)
    cmd = [tool, mesh, "--energy", energy, "--output", out, "--quiet"] + extra
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=timeout)
        code, err = p.returncode, p.stderr.strip()
    except subprocess.TimeoutExpired:
        return {"status": "timeout", "code": None, "seconds": timeout, "message": ""}
    seconds = time.monotonic() - t0
    r = {"code": code, "seconds": seconds, "message": err.splitlines()[-1] if err else ""}
    stats_path = os.path.join(out, "stats.json")
    if not os.path.isfile(stats_path):
        r["status"] = "refused" if code in (1, 2) and err else "crash(%s)" % code
        return r
    with open(stats_path) as f:
        stats = json.load(f)  # strict: the tool writes null for non-finite doubles
    r["status"] = stats.get("status", "?")
    r["inverted"] = stats.get("inverted_triangles", 0)
    nan = stats_nan(stats)
    for name in ("uv.obj", "intrinsic.obj", "intrinsic_lengths.txt", "layout.svg"):
        b = bad_numbers(os.path.join(out, name))
        nan += b or 0
    r["nan"] = nan
    if "charts_detail" in stats:
        r["delta"] = max([c.get("mollification_delta") or 0 for c in stats["charts_detail"]] or [0])
        r["charts"] = stats.get("charts")
    else:
        r["delta"] = (stats.get("mollification") or {}).get("delta") or 0
    r["energy"] = stats.get("energy")
    return r


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--manifest", default=os.path.join(here, "..", "..", "shared", "data",
                                                       "MANIFEST.tsv"))
    ap.add_argument("--timeout", type=float, default=120)
    ap.add_argument("--max-faces", type=int, default=40000)
    ap.add_argument("--energies", default=",".join(ENERGIES))
    ap.add_argument("--work", default="/tmp/ip_degenerate_sweep")
    ap.add_argument("--tool-args", default="")
    ap.add_argument("--only", default="", help="comma-separated mesh names (default: all hard)")
    a = ap.parse_args()
    root = os.path.dirname(os.path.abspath(a.manifest))
    with open(a.manifest) as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    only = set(x for x in a.only.split(",") if x)
    meshes, skipped = [], []
    for row in rows:
        name = os.path.splitext(os.path.basename(row["file"]))[0]
        if only and name not in only:
            continue
        if not only and not selected(row):
            continue
        if int(row["F"]) > a.max_faces:
            skipped.append("%s (%s faces)" % (name, row["F"]))
            continue
        meshes.append(row)
    meshes.sort(key=lambda r: int(r["F"]))
    energies = [e for e in a.energies.split(",") if e]
    extra = a.tool_args.split()
    print("| mesh | faces | min angle (deg) | max aspect | energy | status | charts | "
          "delta | inverted | NaN | time (s) |")
    print("|---|---:|---:|---:|---|---|---:|---:|---:|---|---:|")
    failures = 0
    for row in meshes:
        name = os.path.splitext(os.path.basename(row["file"]))[0]
        path = os.path.join(root, row["file"])
        for e in energies:
            r = run_one(a.tool, path, e, os.path.join(a.work, name + "_" + e), a.timeout, extra)
            st = r["status"]
            nan = r.get("nan")
            inv = r.get("inverted")
            bad = (st == "timeout" or st.startswith("crash") or (nan or 0) > 0
                   or (e == "symmetric-dirichlet" and (inv or 0) > 0))
            failures += 1 if bad else 0
            if st not in ("ok",) and r.get("message"):
                st += ": " + r["message"][:90].replace("|", "/")
            print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.2f |" % (
                name, row["F"], row["min_angle_deg"], row["max_aspect_ratio"], e, st,
                r.get("charts", 1 if "inverted" in r else "-"),
                ("%.3g" % r["delta"]) if "delta" in r else "-",
                inv if inv is not None else "-",
                "-" if nan is None else ("none" if nan == 0 else "%d NaN/inf" % nan),
                r["seconds"]))
            sys.stdout.flush()
    if skipped:
        print("\nskipped (above --max-faces %d): %s" % (a.max_faces, ", ".join(skipped)))
    print("\n%d run(s) without a result or a clear error, with NaN, or with inverted "
          "symmetric Dirichlet triangles" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
