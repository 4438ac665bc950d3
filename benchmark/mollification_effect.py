#!/usr/bin/python3
"""How far intrinsic mollification moves the energies, via the tool.

usage: mollification_effect.py --tool build/tools/intrinsic_parameterize
                               --evaluator ../shared/tools/uv_energy.py MESH...

For each mesh and energy, four runs: mollified (the default) and not
(--no-mollify --allow-degenerate: degenerate faces accepted, contributing 0),
each with flips and positions only (--no-flips). Prints a Markdown table:
delta; the reported energies (mollified runs: of the mollified metric);
their relative differences; and uv_energy.py on the mollified positions-only
uv.obj (the input mesh with the mollified run's UVs, measured on the input
geometry: what an evaluator of the exported file sees) relative to the
mollified positions-only energy (same UVs, input vs mollified metric: the
effect of the metric alone) and to the unmollified one. uv_energy.py skips faces of zero 3D area
except for symmetric Dirichlet, where it gives NaN on them (reported as
such). A mesh whose unmollified run fails shows the failure.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

ENERGIES = [("harmonic", "harmonic"), ("conformal", "conformal"),
            ("symmetric-dirichlet", "symmetric_dirichlet"), ("arap", "arap")]


def run(tool, mesh, energy, out, extra):
    shutil.rmtree(out, ignore_errors=True)
    p = subprocess.run([tool, mesh, "--energy", energy, "--output", out, "--quiet"] + extra,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                       timeout=600)
    path = os.path.join(out, "stats.json")
    if p.returncode != 0 or not os.path.isfile(path):
        return None, (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]
    with open(path) as f:
        return json.load(f), ""


def rel(a, b):
    if a is None or b is None or b == 0:
        return "-"
    return "%.2e" % (a / b - 1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--evaluator", required=True)
    ap.add_argument("--work", default="/tmp/ip_mollification_effect")
    ap.add_argument("meshes", nargs="+")
    a = ap.parse_args()
    print("| mesh | energy | delta | flips: mollified | flips: not | rel. diff | "
          "no flips: mollified | no flips: not | rel. diff | uv_energy.py of mollified "
          "no-flips UVs | rel. to mollified | rel. to not |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for mesh in a.meshes:
        name = os.path.splitext(os.path.basename(mesh))[0]
        for cli_name, key in ENERGIES:
            base = os.path.join(a.work, name + "_" + cli_name)
            mf, _ = run(a.tool, mesh, cli_name, base + "_mf", [])
            uf, uerr = run(a.tool, mesh, cli_name, base + "_uf",
                           ["--no-mollify", "--allow-degenerate"])
            mn, _ = run(a.tool, mesh, cli_name, base + "_mn", ["--no-flips"])
            un, _ = run(a.tool, mesh, cli_name, base + "_un",
                        ["--no-flips", "--no-mollify", "--allow-degenerate"])
            ev = None
            if mn:
                p = subprocess.run(["/usr/bin/python3", a.evaluator, "--surface", mesh,
                                    os.path.join(base + "_mn", "uv.obj")],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                   universal_newlines=True)
                if p.returncode == 0:
                    ev = json.loads(p.stdout).get(key)
            e = lambda s: s["energy"] if s else None
            fmt = lambda s, err="": ("%.10g" % s["energy"]) if s else ("failed: " + err[:60])
            delta = mf["mollification"]["delta"] if mf else None
            nan = ev is not None and ev != ev
            print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                name, key, "%.3g" % delta if delta is not None else "-", fmt(mf), fmt(uf, uerr),
                rel(e(mf), e(uf)), fmt(mn), fmt(un), rel(e(mn), e(un)),
                "NaN" if nan else ("%.10g" % ev if ev is not None else "-"),
                "-" if nan else rel(ev, e(mn)), "-" if nan else rel(ev, e(un))))
            sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
