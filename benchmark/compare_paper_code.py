#!/usr/bin/python3
# Copyright (c) 2026 Intrinsic_parameterization contributors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Our tool against the paper authors' own code, per mesh and energy (issue 21).

Runs, pinned to one core (`taskset -c 1`), for each mesh and energy the paper
code's `cli` (GitHub Instyx/intrinsic_parameterization, branch `cleaned`,
built headless outside this repository: a measuring instrument, see
benchmark/README.md "compare_paper_code.py") with flips and its default
Algorithm 1 settings (`cli METHOD MESH OUTDIR`: input start, queue order), and
`intrinsic_parameterize` with flips and its defaults (plus `--uv-scale raw`,
which only changes the scale uv.obj is written in). Several runs each,
interleaved (paper, ours, paper, ours, ...), medians reported.

Times: `phase` is the total of the parameterize phase as each program reports
it (paper: init_time + total_duration_iparam of its results log, i.e. building
the signpost triangulation + every optimization and flip pass, milliseconds;
ours: seconds.setup + seconds.parameterize of stats.json), `cpu` the process
CPU time (user + system, from wait4()'s rusage of the child, whole process:
reading, the optimization, the common subdivision, writing files), which does
not grow when the machine is loaded, and `phase cpu` = phase x cpu / wall of
the same run, an estimate of the phase's CPU seconds (exact when the process
got a steady share of its core). The bar of issue 21 (paper / ours >= 10x for
harmonic, symmetric Dirichlet, ARAP, >= 4x for conformal on meshes above 5k
faces; energy no higher than the paper code's, relative tolerance 1e-6) is
checked on the `phase cpu` ratio.

Energies: both outputs are evaluated by /work/shared/tools/uv_energy.py on the
map each program renders on the input surface (the common subdivision: ours
uv.obj, or the input mesh when the result's triangulation is the input's; the
paper's `MESH.int.ply` converted to OBJ), so both are one energy definition on
one scale:
  harmonic   Dirichlet energy / UV area (both put the boundary on a circle by
             arc length, the paper radius 1, ours 0.5; the ratio removes r^2)
  conformal  uv_energy.py's conformal (E_D - A_uv) / A_uv (scale-free; the
             paper's ASAP number is twice this per unit surface area)
  symmetric-dirichlet, arap: uv_energy.py's energy / surface area (2 resp. 0
             for an isometry; the paper's own numbers are twice these)
Inverted triangles are counted on the intrinsic triangles of each result
(ours: stats.json; paper: the common subdivision faces grouped by IntrID, an
intrinsic triangle is inverted when its signed UV area is negative).
`arap-no-injective` runs our ARAP with `--no-injective` (the paper's
unconstrained problem) against the same paper run as `arap`.

    benchmark/compare_paper_code.py --paper-cli /work/paper-build/build/apps/cli \\
        [--tool build/tools/intrinsic_parameterize] [--meshes NAME ... | all-above N]
        [--energies harmonic,conformal,symmetric-dirichlet,arap,arap-no-injective]
        [--exclude NAMES] [--runs 3] [--paper-runs N] [--timeout 1800] [--core 1|none]
        [--our-args "..."] [--work DIR] [--json FILE] [--markdown FILE]
"""

import argparse
import json
import os
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
DEFAULT_MESHES = ["bff_face", "libigl_face", "optcuts_hencky_f20000", "gpparam_camel_head",
                  "optcuts_lucy_f6032"]
# energy variant -> (paper cli method, our extra arguments)
ENERGIES = {
    "harmonic": ("dirichlet", ["-e", "harmonic"]),
    "conformal": ("asap", ["-e", "conformal"]),
    "symmetric-dirichlet": ("symdirichlet", ["-e", "symmetric-dirichlet"]),
    "arap": ("arap", ["-e", "arap"]),
    "arap-no-injective": ("arap", ["-e", "arap", "--no-injective"]),
}
# speed bar of issue 21 (paper time / ours, meshes above 5k faces)
SPEED_BAR = {"harmonic": 10.0, "conformal": 4.0, "symmetric-dirichlet": 10.0, "arap": 10.0,
             "arap-no-injective": 10.0}
ENERGY_RTOL = 1e-6  # "no higher than the paper code's", up to this relative tolerance


def faces_of(path):
    """Face count from an OFF header (0 if unreadable)."""
    try:
        with open(path) as f:
            words = []
            for line in f:
                line = line.split("#")[0].strip()
                if line:
                    words += line.split()
                if len(words) >= 4:
                    break
        return int(words[2]) if words[0] == "OFF" else int(words[1])
    except (OSError, IndexError, ValueError):
        return 0


def run_timed(cmd, timeout, log_path):
    """Runs cmd, stdout+stderr to log_path. Returns dict(status, rc, wall, cpu)."""
    with open(log_path, "w") as log:
        t0 = time.monotonic()
        try:
            p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT,
                                 stdin=subprocess.DEVNULL, start_new_session=True)
        except OSError as e:
            return {"status": "cannot start: %s" % e}
        out = {}

        def waiter():
            _, status, ru = os.wait4(p.pid, 0)
            out["wall"] = time.monotonic() - t0
            out["status_word"] = status
            out["cpu"] = ru.ru_utime + ru.ru_stime
            out["maxrss_mb"] = ru.ru_maxrss / 1024.0

        th = threading.Thread(target=waiter, daemon=True)
        th.start()
        try:
            th.join(timeout)
        except KeyboardInterrupt:  # the child has its own session: stop it too
            os.killpg(p.pid, signal.SIGKILL)
            raise
        timed_out = th.is_alive()
        if timed_out:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            th.join()
        st = out["status_word"]
        p.returncode = os.waitstatus_to_exitcode(st)  # reaped by wait4 above
    res = {"rc": p.returncode, "wall": out["wall"], "cpu": out["cpu"],
           "maxrss_mb": out["maxrss_mb"]}
    if timed_out:
        res["status"] = "timeout after %g s" % timeout
    elif os.WIFSIGNALED(st):
        res["status"] = "killed by signal %d" % os.WTERMSIG(st)
    elif p.returncode != 0:
        res["status"] = "exit %d" % p.returncode
    else:
        res["status"] = "ok"
    return res


def last_lines(path, n=2):
    try:
        with open(path, errors="replace") as f:
            lines = [l.strip() for l in f if l.strip()]
        return " | ".join(lines[-n:])
    except OSError:
        return ""


def read_paper_log(path):
    """The paper cli's results_METHOD.log: key,value[,value...] lines."""
    d = {}
    with open(path) as f:
        for line in f:
            parts = line.strip().split(",")
            if len(parts) >= 2:
                d[parts[0]] = parts[1:]
    return d


def read_ascii_ply(path):
    """Vertices (x y z u v) and faces (index lists + scalar face properties) of
    the ASCII PLY that geometry-central's RichSurfaceMeshData writes."""
    with open(path) as f:
        if f.readline().strip() != "ply":
            raise ValueError("%s: not a PLY file" % path)
        elements = []  # [name, count, [props]]
        fmt = None
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "format":
                fmt = w[1]
            elif w[0] == "element":
                elements.append([w[1], int(w[2]), []])
            elif w[0] == "property":
                elements[-1][2].append(("list", w[-1]) if w[1] == "list" else ("scalar", w[-1]))
            elif w[0] == "end_header":
                break
        if fmt != "ascii":
            raise ValueError("%s: PLY format %s, expected ascii" % (path, fmt))
        data = {}
        for name, count, props in elements:
            rows = []
            for _ in range(count):
                w = f.readline().split()
                row, i = {}, 0
                for kind, pname in props:
                    if kind == "list":
                        k = int(w[i])
                        row[pname] = [int(x) for x in w[i + 1:i + 1 + k]]
                        i += 1 + k
                    else:
                        row[pname] = float(w[i])
                        i += 1
                rows.append(row)
            data[name] = rows
    return data


def paper_ply_to_obj(ply_path, obj_path):
    """Writes the paper's common subdivision as an OBJ (v, vt, f v/vt) for
    uv_energy.py; returns the number of inverted intrinsic triangles (faces
    grouped by IntrID, signed UV area summed) and of intrinsic triangles."""
    d = read_ascii_ply(ply_path)
    verts, faces = d["vertex"], d["face"]
    uv = [(v["u"], v["v"]) for v in verts]
    signed = {}
    with open(obj_path, "w") as o:
        for v in verts:
            o.write("v %.17g %.17g %.17g\n" % (v["x"], v["y"], v["z"]))
        for u, w in uv:
            o.write("vt %.17g %.17g\n" % (u, w))
        for fc in faces:
            idx = fc.get("vertex_indices") or fc.get("vertex_index")
            a = 0.0
            for j in range(1, len(idx) - 1):  # fan: the subdivision's faces are convex
                p, q, r = uv[idx[0]], uv[idx[j]], uv[idx[j + 1]]
                a += 0.5 * ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]))
                o.write("f %d/%d %d/%d %d/%d\n" % (idx[0] + 1, idx[0] + 1, idx[j] + 1,
                                                   idx[j] + 1, idx[j + 1] + 1, idx[j + 1] + 1))
            key = int(fc.get("IntrID", -1))
            signed[key] = signed.get(key, 0.0) + a
    return sum(1 for a in signed.values() if a < 0), len(signed)


def evaluate(evaluator, obj, mesh, timeout):
    p = subprocess.run(["/usr/bin/python3", evaluator, "--surface", mesh, obj],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       timeout=timeout)
    if p.returncode != 0:
        raise RuntimeError("uv_energy.py failed: %s" % p.stderr.strip()[-300:])
    return json.loads(p.stdout)


def shown_energy(variant, e):
    """The energy on the comparable scale (see the module docstring)."""
    if variant == "harmonic":
        return e["harmonic"] / e["area_uv"] if e["area_uv"] else float("nan")
    if variant == "conformal":
        return e["conformal"] if e["conformal"] is not None else float("nan")
    key = "symmetric_dirichlet" if variant == "symmetric-dirichlet" else "arap"
    return e[key] / e["area_3d"]


def paper_reported(method, e):
    """uv_energy.py's figures on the paper code's own scale: its energies are
    per unit surface area with densities twice uv_energy.py's (|J|^2,
    ASAP also divided by the UV area)."""
    raw = {"dirichlet": e["harmonic"], "asap": e["conformal"],
           "symdirichlet": e["symmetric_dirichlet"], "arap": e["arap"]}[method]
    return 2 * raw / e["area_3d"]


def paper_run(a, mesh, method, out):
    if os.path.isdir(out):
        shutil.rmtree(out)
    os.makedirs(out)  # the paper's cli needs its output folder to exist
    name = os.path.splitext(os.path.basename(mesh))[0]
    r = run_timed(a.pin + [a.paper_cli, method, mesh, out], a.timeout, out + ".log")
    r["out"] = out
    if r["status"] != "ok":
        r["detail"] = last_lines(out + ".log")
        return r
    logp = os.path.join(out, name, "results_%s.log" % method)
    try:
        lg = read_paper_log(logp)
        r["phase"] = (float(lg["init_time"][0]) + float(lg["total_duration_iparam"][0])) / 1000.0
        r["reported_energy"] = float(lg["energies"][-1])
        r["outer"] = len(lg.get("opt_durations", [])) - 1
        r["flips"] = sum(max(int(x), 0) for x in lg.get("flips", [])[1:])
    except (OSError, KeyError, ValueError, IndexError) as e:
        r["status"] = "no results log (%s)" % e
        r["detail"] = last_lines(out + ".log")
        return r
    r["ply"] = os.path.join(out, name, method, name + ".int.ply")
    if not os.path.exists(r["ply"]):
        r["ply"] = None  # store_intrinsic_mesh() failed ("Error in mesh")
    return r


def our_run(a, mesh, args, out):
    if os.path.isdir(out):
        shutil.rmtree(out)
    cmd = a.pin + [a.tool, mesh, "-o", out, "-q", "--uv-scale", "raw"] + args + a.our_args
    r = run_timed(cmd, a.timeout, out + ".log")
    r["out"] = out
    if r["status"] != "ok":
        r["detail"] = last_lines(out + ".log")
        return r
    try:
        with open(os.path.join(out, "stats.json")) as f:
            s = json.load(f)
        r["phase"] = s["seconds"]["setup"] + s["seconds"]["parameterize"]
        r["reported_energy"] = s["energy"]
        r["inverted"] = s["inverted_triangles"]
        r["outer"] = s["iterations"]["outer"]
        r["flips"] = s["flips"]["total"]
        r["injective"] = s["options"].get("injective")
        if s.get("uv_obj_scale", 1) != 1:
            r["status"] = "uv.obj not at the optimizer's scale (%s)" % s["uv_obj_scale"]
        # uv.obj is the common subdivision, or the input triangulation when the result's
        # triangulation is the input's: exact either way, unless mollified or a fallback
        r["uv_obj_exact"] = s.get("uv_obj_exact", True)
    except (OSError, KeyError, ValueError) as e:
        r["status"] = "no stats.json (%s)" % e
    return r


def add_phase_cpu(r):
    if r.get("status") == "ok" and r.get("phase") is not None and r.get("wall"):
        r["phase_cpu"] = r["phase"] * r["cpu"] / r["wall"]
    return r


def median_of(runs, key):
    xs = [r[key] for r in runs if r.get("status") == "ok" and key in r]
    return statistics.median(xs) if xs else None


def fmt(x, spec):
    return "-" if x is None else format(x, spec)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="\n".join(__doc__.splitlines()[1:]))
    ap.add_argument("--paper-cli", required=True, help="the paper code's built `cli`")
    ap.add_argument("--tool", default=os.path.join(REPO, "build", "tools",
                                                   "intrinsic_parameterize"))
    ap.add_argument("--mesh-dir", default=os.path.join(REPO, "..", "shared", "data", "meshes"))
    ap.add_argument("--meshes", nargs="+", default=DEFAULT_MESHES,
                    help="names (with or without .off) or paths, or `all-above N` "
                         "(every mesh of --mesh-dir with more than N faces)")
    ap.add_argument("--exclude", default="", help="comma-separated mesh names to leave out")
    ap.add_argument("--energies", default="harmonic,conformal,symmetric-dirichlet,arap,"
                                          "arap-no-injective")
    ap.add_argument("--runs", type=int, default=3, help="runs per program (median)")
    ap.add_argument("--paper-runs", type=int,
                    help="runs of the paper code (default: --runs; its runs are long)")
    ap.add_argument("--timeout", type=float, default=1800, help="seconds per run")
    ap.add_argument("--core", default="1", help="CPU for taskset -c, or `none`")
    ap.add_argument("--evaluator", default=os.path.join(REPO, "..", "shared", "tools",
                                                        "uv_energy.py"))
    ap.add_argument("--our-args", default="", help="extra arguments for our tool")
    ap.add_argument("--work", help="scratch folder (default: a temporary one, removed)")
    ap.add_argument("--json", help="write every run's record here")
    ap.add_argument("--markdown", help="also write the table as Markdown here")
    a = ap.parse_args()
    a.our_args = a.our_args.split()

    for path, what in ((a.paper_cli, "--paper-cli"), (a.tool, "--tool")):
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            sys.exit("error: %s %s is not an executable file" % (what, path))
    if not os.path.isfile(a.evaluator):
        sys.exit("error: --evaluator %s does not exist" % a.evaluator)
    variants = [e for e in a.energies.split(",") if e]
    for e in variants:
        if e not in ENERGIES:
            sys.exit("error: unknown energy '%s' (choose from %s)" % (e, ", ".join(ENERGIES)))
    if a.paper_runs is None:
        a.paper_runs = a.runs
    if a.runs < 1 or a.paper_runs < 1:
        sys.exit("error: --runs and --paper-runs must be >= 1")
    a.pin = [] if a.core == "none" else ["taskset", "-c", a.core]
    a.paper_cli, a.tool = os.path.abspath(a.paper_cli), os.path.abspath(a.tool)
    a.mesh_dir = os.path.abspath(a.mesh_dir)

    if a.meshes[0] == "all-above":
        if len(a.meshes) != 2:
            sys.exit("error: --meshes all-above takes one face count")
        n = int(a.meshes[1])
        meshes = [os.path.join(a.mesh_dir, m) for m in os.listdir(a.mesh_dir)
                  if m.endswith(".off")]
        meshes = [m for m in meshes if faces_of(m) > n]
    else:
        meshes = []
        for m in a.meshes:
            p = m if os.path.exists(m) else os.path.join(a.mesh_dir, m if m.endswith(".off")
                                                         else m + ".off")
            if not os.path.exists(p):
                sys.exit("error: mesh %s not found (looked for %s)" % (m, p))
            meshes.append(os.path.abspath(p))
    excluded = {e[:-4] if e.endswith(".off") else e for e in a.exclude.split(",") if e}
    meshes = [m for m in meshes if os.path.splitext(os.path.basename(m))[0] not in excluded]
    meshes.sort(key=faces_of)

    work = a.work or tempfile.mkdtemp(prefix="compare_paper_")
    os.makedirs(work, exist_ok=True)
    print("# paper cli: %s\n# our tool:  %s\n# pinned: %s, runs: %d, timeout: %g s, work: %s"
          % (a.paper_cli, a.tool, " ".join(a.pin) or "no", a.runs, a.timeout, work))
    print("# load: %s" % open("/proc/loadavg").read().strip())
    sys.stdout.flush()
    try:
        compare(a, meshes, variants, work)
    except KeyboardInterrupt:
        sys.exit("interrupted")
    finally:
        if not a.work:
            shutil.rmtree(work, ignore_errors=True)


def compare(a, meshes, variants, work):
    """Runs both programs on every mesh and energy variant and prints the table."""
    records = []
    paper_cache = {}  # (mesh, paper method) -> (runs, evaluation): arap variants share one
    for mesh in meshes:
        name = os.path.splitext(os.path.basename(mesh))[0]
        nf = faces_of(mesh)
        for variant in variants:
            method, args = ENERGIES[variant]
            rec = {"mesh": name, "faces": nf, "energy": variant}
            cached = paper_cache.get((mesh, method))
            paper_runs, ours_runs = ([] if cached is None else cached[0]), []
            for i in range(max(a.runs, a.paper_runs)):
                if cached is None and i < a.paper_runs:
                    paper_runs.append(add_phase_cpu(paper_run(
                        a, mesh, method, os.path.join(work, "paper_%s_%s_%d" % (name, method, i)))))
                if i < a.runs:
                    ours_runs.append(add_phase_cpu(our_run(
                        a, mesh, args, os.path.join(work, "ours_%s_%s_%d" % (name, variant, i)))))
            rec["paper_runs"], rec["ours_runs"] = paper_runs, ours_runs
            # energies of the first successful run of each (both programs are deterministic;
            # a differing reported energy between runs is flagged)
            for who, runs in (("paper", paper_runs), ("ours", ours_runs)):
                ok = [r for r in runs if r["status"] == "ok"]
                rec[who + "_status"] = "ok" if ok else (runs[0]["status"] + ": " +
                                                        runs[0].get("detail", ""))
                rec[who + "_phase"] = median_of(runs, "phase")
                rec[who + "_cpu"] = median_of(runs, "cpu")
                rec[who + "_phase_cpu"] = median_of(runs, "phase_cpu")
                rec[who + "_maxrss_mb"] = median_of(runs, "maxrss_mb")
                if ok:
                    es = [r["reported_energy"] for r in ok]
                    if max(es) - min(es) > 1e-9 * max(abs(max(es)), 1e-300):
                        rec[who + "_nondeterministic"] = es
            if cached is not None:
                rec["paper_eval"] = cached[1]
            else:
                ok = [r for r in paper_runs if r["status"] == "ok"]
                ev = None
                if ok and ok[0]["ply"]:
                    try:
                        obj = ok[0]["ply"][:-len(".int.ply")] + "_cs.obj"
                        inv, nint = paper_ply_to_obj(ok[0]["ply"], obj)
                        ev = evaluate(a.evaluator, obj, mesh, a.timeout)
                        ev["inverted_intrinsic"], ev["intrinsic_faces"] = inv, nint
                        # the paper's own number is 2 / surface area x uv_energy.py's
                        # (see paper_reported()): a check of the conversion
                        ev["paper_reported"] = ok[0]["reported_energy"]
                        ev["paper_reported_rel_diff"] = abs(
                            paper_reported(method, ev) / ok[0]["reported_energy"] - 1)
                    except (ValueError, KeyError, RuntimeError, OSError,
                            subprocess.TimeoutExpired) as e:
                        ev = {"error": str(e)}
                elif ok:
                    ev = {"error": "no common subdivision written (store_intrinsic_mesh failed)"}
                rec["paper_eval"] = ev
                paper_cache[(mesh, method)] = (paper_runs, ev)
            ok = [r for r in ours_runs if r["status"] == "ok"]
            rec["ours_eval"] = None
            if ok:
                try:
                    ev = evaluate(a.evaluator, os.path.join(work, "ours_%s_%s_%d" %
                                                            (name, variant, ours_runs.index(ok[0])),
                                                            "uv.obj"), mesh, a.timeout)
                    ev["inverted_intrinsic"] = ok[0]["inverted"]
                    rec["ours_eval"] = ev
                except (RuntimeError, OSError, ValueError, subprocess.TimeoutExpired) as e:
                    rec["ours_eval"] = {"error": str(e)}
            if not a.work:  # evaluated: free the scratch space of this row's runs
                for r in paper_runs + ours_runs:
                    shutil.rmtree(r.get("out", ""), ignore_errors=True)
            for who in ("paper", "ours"):
                ev = rec[who + "_eval"]
                good = ev and "error" not in ev
                rec[who + "_energy"] = shown_energy(variant, ev) if good else None
                rec[who + "_inverted"] = ev.get("inverted_intrinsic") if good else None
            rec["ratio_phase"] = (rec["paper_phase"] / rec["ours_phase"]
                                  if rec["paper_phase"] and rec["ours_phase"] else None)
            rec["ratio_cpu"] = (rec["paper_cpu"] / rec["ours_cpu"]
                                if rec["paper_cpu"] and rec["ours_cpu"] else None)
            rec["ratio_phase_cpu"] = (rec["paper_phase_cpu"] / rec["ours_phase_cpu"]
                                      if rec["paper_phase_cpu"] and rec["ours_phase_cpu"] else None)
            verdict = []
            if rec["ratio_phase_cpu"] is None:
                verdict.append("no time")
            elif nf > 5000 and rec["ratio_phase_cpu"] < SPEED_BAR[variant]:
                verdict.append("slow")
            if rec["paper_energy"] is None or rec["ours_energy"] is None:
                verdict.append("no energy")
            elif rec["ours_energy"] > rec["paper_energy"] * (1 + ENERGY_RTOL) + 1e-12:
                verdict.append("E higher")
            rec["verdict"] = "met" if not verdict else ",".join(verdict)
            records.append(rec)
            print("done %s %s: paper %s %s s, ours %s %s s, ratio %s (cpu %s, phase cpu %s), "
                  "E %s / %s, %s"
                  % (name, variant, rec["paper_status"], fmt(rec["paper_phase"], ".3f"),
                     rec["ours_status"], fmt(rec["ours_phase"], ".3f"),
                     fmt(rec["ratio_phase"], ".2f"), fmt(rec["ratio_cpu"], ".2f"),
                     fmt(rec["ratio_phase_cpu"], ".2f"),
                     fmt(rec["paper_energy"], ".8g"), fmt(rec["ours_energy"], ".8g"),
                     rec["verdict"]))
            sys.stdout.flush()
            if a.json:
                with open(a.json, "w") as f:
                    json.dump(records, f, indent=1, default=str)

    head = ["mesh", "faces", "energy", "paper s", "ours s", "paper/ours", "paper cpu s",
            "ours cpu s", "cpu paper/ours", "phase cpu paper/ours", "E paper", "E ours",
            "E ours/paper", "inv paper", "inv ours", "bar"]
    rows = []
    for r in records:
        erel = (r["ours_energy"] / r["paper_energy"]
                if r["ours_energy"] is not None and r["paper_energy"] else None)
        rows.append([r["mesh"], str(r["faces"]), r["energy"], fmt(r["paper_phase"], ".3f"),
                     fmt(r["ours_phase"], ".3f"), fmt(r["ratio_phase"], ".1f"),
                     fmt(r["paper_cpu"], ".3f"), fmt(r["ours_cpu"], ".3f"),
                     fmt(r["ratio_cpu"], ".1f"), fmt(r["ratio_phase_cpu"], ".1f"),
                     fmt(r["paper_energy"], ".7g"),
                     fmt(r["ours_energy"], ".7g"), fmt(erel, ".6f"),
                     fmt(r["paper_inverted"], "d"), fmt(r["ours_inverted"], "d"),
                     r["verdict"]])
        for who in ("paper", "ours"):
            if r[who + "_status"] != "ok":
                print("failed: %s %s %s: %s" % (who, r["mesh"], r["energy"], r[who + "_status"]))
            ev = r.get(who + "_eval") or {}
            if who == "ours" and any(x.get("uv_obj_exact") is False for x in r["ours_runs"]):
                print("note: ours %s %s: uv.obj is not the exact map (mollified or a fallback; "
                      "stats.json uv_obj_exact)" % (r["mesh"], r["energy"]))
            if ev.get("paper_reported_rel_diff", 0) > 1e-6:
                print("note: paper %s %s: its own final energy %.10g differs from uv_energy.py's "
                      "on its output (converted) by %.2g" % (r["mesh"], r["energy"],
                      ev["paper_reported"], ev["paper_reported_rel_diff"]))
            if r.get(who + "_nondeterministic"):
                print("note: %s %s %s: reported energy differs between runs: %s"
                      % (who, r["mesh"], r["energy"], r[who + "_nondeterministic"]))
    w = [max(len(h), *(len(row[i]) for row in rows)) if rows else len(h)
         for i, h in enumerate(head)]
    print()
    print("  ".join(h.rjust(w[i]) for i, h in enumerate(head)))
    for row in rows:
        print("  ".join(c.rjust(w[i]) for i, c in enumerate(row)))
    print()
    for variant in variants:
        rs = [r for r in records if r["energy"] == variant]
        big = [r for r in rs if r["faces"] > 5000]

        def med_min(key):
            xs = [r[key] for r in rs if r[key] is not None]
            return "median %s min %s" % (fmt(statistics.median(xs) if xs else None, ".2f"),
                                         fmt(min(xs) if xs else None, ".2f"))

        if rs:
            print("summary %s: paper/ours phase %s; process cpu %s; phase cpu %s; above 5k "
                  "faces %d/%d meet the %.0fx bar and the energy bar"
                  % (variant, med_min("ratio_phase"), med_min("ratio_cpu"),
                     med_min("ratio_phase_cpu"), sum(1 for r in big if r["verdict"] == "met"),
                     len(big), SPEED_BAR[variant]))
    print("# load: %s" % open("/proc/loadavg").read().strip())
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write("| " + " | ".join(head) + " |\n|" + "---|" * len(head) + "\n")
            for row in rows:
                f.write("| " + " | ".join(row) + " |\n")


if __name__ == "__main__":
    main()
