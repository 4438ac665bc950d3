#!/usr/bin/env python3
"""Histograms of the bench_alternation CSV (cf. the paper's Fig. 6).

Usage: plot_alternation.py alternation.csv [-o alternation.png]

One column per energy: the distribution over meshes of the relative energy
(alternating / positions only) on top and of the relative time below; for
harmonic and conformal the run without the Delaunay shortcut is overlaid.
Needs matplotlib (Agg backend, no display).
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ENERGIES = ["harmonic", "conformal", "arap", "symmetric_dirichlet"]


def number(s):
    try:
        x = float(s)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("-o", "--output", default="alternation.png")
    args = ap.parse_args()

    data = {e: {"rel_energy": [], "rel_time": [], "rel_energy_input": [], "rel_time_input": []}
            for e in ENERGIES}
    with open(args.csv, newline="") as f:
        for row in csv.DictReader(f):
            d = data.get(row["energy"])
            if d is None:
                continue
            for k in d:
                x = number(row.get(k))
                if x is not None:
                    d[k].append(x)

    present = [e for e in ENERGIES if data[e]["rel_energy"]]
    if not present:
        raise SystemExit("no rows with a relative energy in " + args.csv)
    fig, axes = plt.subplots(2, len(present), figsize=(4 * len(present), 6), squeeze=False)
    for j, e in enumerate(present):
        d = data[e]
        ax = axes[0][j]
        # relative energies near 1 matter most: clip the far tail into the edge bins
        lo = max(min(d["rel_energy"] + d["rel_energy_input"]), 0.5)
        bins = [lo + (1.01 - lo) * i / 30 for i in range(31)]
        clip = lambda v: [min(max(x, bins[0]), bins[-1]) for x in v]  # noqa: E731
        ax.hist(clip(d["rel_energy"]), bins=bins, alpha=0.7, label="alternating")
        if d["rel_energy_input"]:
            ax.hist(clip(d["rel_energy_input"]), bins=bins, alpha=0.5, label="no shortcut")
            ax.legend(fontsize=8)
        ax.set_title(f"{e} (n={len(d['rel_energy'])})")
        ax.set_xlabel("relative energy (alternating / positions only)")
        ax.set_ylabel("meshes")
        ax = axes[1][j]
        times = d["rel_time"] + d["rel_time_input"]
        hi = min(max(times), 10.0)
        tbins = [hi * i / 30 for i in range(31)]
        tclip = lambda v: [min(x, tbins[-1]) for x in v]  # noqa: E731
        ax.hist(tclip(d["rel_time"]), bins=tbins, alpha=0.7, label="alternating")
        if d["rel_time_input"]:
            ax.hist(tclip(d["rel_time_input"]), bins=tbins, alpha=0.5, label="no shortcut")
            ax.legend(fontsize=8)
        ax.set_xlabel("relative time (clipped at 10)")
        ax.set_ylabel("meshes")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print("wrote", args.output)


if __name__ == "__main__":
    main()
