#!/usr/bin/python3
"""Scale benchmark (not a test): midpoint 1-to-4 refinements of one mesh
(default optcuts_hencky_f20000: the same shape at 20k, 80k, 320k, 1.28M
faces), each through the command-line tool with every energy (flips, the
defaults), pinned to one core. Per run: faces, wall seconds, the tool's
parameterize time (positions + flips, from stats.json), outer and position
iterations, peak resident memory and the process's CPU seconds (user +
system, GNU time: what a loaded machine inflates least), KB per face and
the 1-minute load average when the run ended;
per energy the cost exponent fitted over the series (log time on log
faces); and the yardstick, one CHOLMOD analysis + factorization + solve of
the largest mesh's cotan Laplacian (bench_cholmod_yardstick) in the same
run.

usage: bench_scale.py --tool build/tools/intrinsic_parameterize
                      --yardstick build/benchmark/bench_cholmod_yardstick
                      [--mesh M] [--levels 3] [--energies a,b] [--timeout S] [--cpu 0]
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
DEFAULT_MESH = os.path.normpath(os.path.join(HERE, "..", "..", "shared", "data", "meshes",
                                             "optcuts_hencky_f20000.off"))


def read_off(path):
    tok = []
    with open(path) as f:
        for line in f:
            line = line.split("#")[0]
            tok += line.split()
    assert tok[0].endswith("OFF")
    nv, nf = int(tok[1]), int(tok[2])
    p = 4
    V = [tuple(float(x) for x in tok[p + 3 * i:p + 3 * i + 3]) for i in range(nv)]
    p += 3 * nv
    F = []
    for _ in range(nf):
        k = int(tok[p])
        F.append(tuple(int(x) for x in tok[p + 1:p + 1 + k]))
        p += 1 + k
    return V, F


def midpoint_split(V, F):
    """Each triangle into four at its edge midpoints (the shape is unchanged)."""
    V = list(V)
    mid = {}

    def m(a, b):
        key = (min(a, b), max(a, b))
        if key not in mid:
            mid[key] = len(V)
            V.append(tuple(0.5 * (V[a][c] + V[b][c]) for c in range(3)))
        return mid[key]
    G = []
    for a, b, c in F:
        ab, bc, ca = m(a, b), m(b, c), m(c, a)
        G += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return V, G


def write_off(path, V, F):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        f.write("".join("%.17g %.17g %.17g\n" % v for v in V))
        f.write("".join("3 %d %d %d\n" % t for t in F))


def run(cmd, timeout, cpu):
    """wall seconds, peak RSS in KB, exit code, stdout; None on timeout. The
    peak is GNU time's (%M) of the program itself: the rusage of a child
    forked from this (large) Python process would count the parent's pages."""
    cmd = ["/usr/bin/time", "-f", "IP_MAXRSS_KB %M %U %S"] + cmd
    if cpu is not None:
        cmd = ["taskset", "-c", str(cpu)] + cmd
    t = time.time()
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None
    rss, cpu_s = 0, 0.0
    for line in p.stderr.splitlines():
        if line.startswith("IP_MAXRSS_KB "):
            w = line.split()
            rss, cpu_s = int(w[1]), float(w[2]) + float(w[3])
    return time.time() - t, rss, p.returncode, p.stdout, cpu_s


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--yardstick")
    ap.add_argument("--mesh", default=DEFAULT_MESH)
    ap.add_argument("--levels", type=int, default=3)
    ap.add_argument("--energies", default="harmonic,conformal,arap,symmetric-dirichlet")
    ap.add_argument("--timeout", type=float, default=3600)
    ap.add_argument("--cpu", type=int, default=0, help="core to pin to (-1: none)")
    ap.add_argument("--workdir")
    a = ap.parse_args()
    cpu = None if a.cpu < 0 else a.cpu
    work = a.workdir or tempfile.mkdtemp(prefix="ip_scale_")
    os.makedirs(work, exist_ok=True)
    V, F = read_off(a.mesh)
    meshes = []
    for level in range(a.levels + 1):
        path = os.path.join(work, "level%d.off" % level)
        if not os.path.exists(path):
            write_off(path, V, F)
        meshes.append((len(F), path))
        if level < a.levels:
            V, F = midpoint_split(V, F)
    print("| energy | faces | wall s | process CPU s | parameterize s | outer | position its "
          "| peak MB | KB/face | load | status |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    series = {}
    for energy in a.energies.split(","):
        for faces, path in meshes:
            out = os.path.join(work, "out_%s_%d" % (energy, faces))
            r = run([a.tool, path, "--energy", energy, "--output", out, "--quiet"], a.timeout, cpu)
            if r is None:
                print("| %s | %d | > %g | | | | | | | | timeout |" % (energy, faces, a.timeout))
                sys.stdout.flush()
                break
            wall, rss_kb, code, _, cpu_s = r
            try:
                with open(os.path.join(out, "stats.json")) as f:
                    st = json.load(f)
            except (OSError, ValueError):
                st = {}
            sec = st.get("seconds", {})
            param = sec.get("parameterize", 0)
            its = st.get("iterations", {})
            print("| %s | %d | %.2f | %.2f | %.2f | %s | %s | %.0f | %.2f | %.1f | %s |"
                  % (energy, faces, wall, cpu_s, param, its.get("outer"), its.get("positions"),
                     rss_kb / 1024.0, rss_kb / faces, os.getloadavg()[0],
                     st.get("status", "exit %d" % code)))
            sys.stdout.flush()
            series.setdefault(energy, []).append((faces, param if param > 0 else wall))
    print()
    print("| energy | cost exponent (parameterize time vs faces, least squares) |")
    print("|---|---|")
    for energy, pts in series.items():
        if len(pts) >= 2:
            xs = [math.log(f) for f, _ in pts]
            ys = [math.log(max(t, 1e-9)) for _, t in pts]
            mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
            slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / \
                sum((x - mx) ** 2 for x in xs)
            print("| %s | %.2f |" % (energy, slope))
    if a.yardstick:
        r = run([a.yardstick, meshes[-1][1]], a.timeout, cpu)
        if r is not None:
            print()
            print("Yardstick on the largest mesh (%d faces):" % meshes[-1][0])
            for line in r[3].splitlines():
                print("    " + line)


if __name__ == "__main__":
    main()
