#!/usr/bin/python3
"""Runs the intrinsic_parameterize tool once and checks what it did.

usage: check_cli_output.py --tool TOOL --evaluator uv_energy.py --expect-code N
                           [--output DIR] [--expect-stderr REGEX] [--expect-no-worse]
                           -- TOOL_ARGUMENTS...

With --output DIR, DIR is removed first and `--output DIR` is appended to the
tool's arguments. Checks:
  - the exit code is N; a nonzero code comes with a message on stderr
    (matching REGEX if given);
  - on success: stats.json is strict JSON (no NaN/Infinity), status "ok",
    every file it lists exists and is non-empty, the required files are
    there; uv_energy.py on DIR/uv.obj gives stats.json's "uv_obj_energy"
    within 1e-9 relative (its vt mapped back by stats.json's uv_obj_scale and
    uv_obj_origin to the optimizer's scale), and also "energy" when
    "uv_obj_exact" (no flip, or uv.obj is the common subdivision); uv.obj
    imports as a viewer reads it (vt in [0,1] when fitted, one vn per v,
    v/vt/vn faces in range, material and texture resolve); with --surface
    ORIG, uv_energy.py --surface confirms area and on-surface checks; with
    --atlas, the atlas's stats (per chart: its group chart_<c> of uv.obj,
    mapped back by the chart's offset and scale, has the chart's
    uv_obj_energy); V, F, the surface area and the
    inverted-triangle count agree with the evaluator; --no-flips runs made
    no flip; the baseline's relative energy is energy / baseline energy;
    with --expect-no-worse the energy is not above the baseline's;
  - uv.obj and intrinsic_lengths.txt hold no NaN or infinite number;
  - a mollified run (stats.json "mollification" delta > 0, required with
    --expect-mollified): its energies are of the mollified metric, which
    uv_energy.py (the input geometry) does not measure, so the energy
    comparisons are replaced by: energies finite, delta finite and positive.
Prints what it checked; exits 0 when every check passed, 1 otherwise.
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys

REL_TOL = 1e-9
ENERGY_KEYS = {"harmonic": "harmonic", "conformal": "conformal",
               "symmetric_dirichlet": "symmetric_dirichlet", "arap": "arap"}

failures = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)
    return ok


def reject_constant(name):
    raise ValueError("non-standard JSON constant " + name)


def close(a, b, tol=REL_TOL):
    """a, b: floats or None (None, inf: not finite). Equal within tol relative."""
    fa = a is not None and math.isfinite(a)
    fb = b is not None and math.isfinite(b)
    if not fa or not fb:
        return fa == fb
    return abs(a - b) <= tol * max(abs(a), abs(b), 1e-300)


def python3():
    return "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable


def evaluate(evaluator, obj, surface=None):
    """uv_energy.py on obj (with --surface): its JSON, or None."""
    cmd = [python3(), evaluator] + (["--surface", surface] if surface else []) + [obj]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, timeout=600)
    if not check(r.returncode == 0, "uv_energy.py runs on " + os.path.basename(obj)):
        sys.stdout.write(r.stderr)
        return None
    return json.loads(r.stdout)  # may contain Infinity (symmetric Dirichlet)


def mapped_back(src, dst, transforms, group=None):
    """Copy of the OBJ src with vt = (vt_file - offset) / scale, where
    transforms(group name) gives (scale, offset) of the vt of that group's
    faces (vt referenced by faces of several groups: the first wins); with
    `group`, only that group's faces are kept."""
    lines = open(src).read().split("\n")
    vts, faces, current, owner = [], [], None, {}
    for ln in lines:
        t = ln.split()
        if not t:
            continue
        if t[0] == "vt":
            vts.append((float(t[1]), float(t[2])))
        elif t[0] == "g":
            current = t[1] if len(t) > 1 else None
        elif t[0] == "f":
            if group is None or current == group:
                faces.append(ln)
            for c in t[1:]:
                owner.setdefault(int(c.split("/")[1]) - 1, current)
    out = []
    k = 0
    for ln in lines:
        t = ln.split()
        if t and t[0] == "vt":
            scale, off = transforms(owner.get(k))
            out.append("vt %.17g %.17g" % ((vts[k][0] - off[0]) / scale,
                                           (vts[k][1] - off[1]) / scale))
            k += 1
        elif t and t[0] == "f":
            continue
        else:
            out.append(ln)
    open(dst, "w").write("\n".join(out + faces) + "\n")


EXPECT_VN = None


def check_viewer_import(out, fitted):
    """uv.obj as a viewer imports it."""
    v = vt = vn = 0
    lo, hi = float("inf"), -float("inf")
    mtllib = usemtl = None
    corners_ok = True
    corners_ok_vn = [True]
    face_corners = []
    for ln in open(os.path.join(out, "uv.obj")):
        t = ln.split()
        if not t:
            continue
        if t[0] == "v":
            v += 1
        elif t[0] == "vt":
            vt += 1
            lo = min(lo, float(t[1]), float(t[2]))
            hi = max(hi, float(t[1]), float(t[2]))
        elif t[0] == "vn":
            vn += 1
            if EXPECT_VN is not None and [float(x) for x in t[1:4]] != EXPECT_VN:
                corners_ok_vn[0] = False
        elif t[0] == "f":
            face_corners.append(t[1:])
        elif t[0] == "mtllib":
            mtllib = t[1]
        elif t[0] == "usemtl":
            usemtl = t[1]
    for corners in face_corners:
        for c in corners:
            idx = c.split("/")
            corners_ok = corners_ok and len(idx) == 3 and \
                1 <= int(idx[0]) <= v and 1 <= int(idx[1]) <= vt and 1 <= int(idx[2]) <= vn
    check(vn == v, "viewer: one vn per vertex (%d vn, %d v)" % (vn, v))
    if EXPECT_VN is not None:
        check(corners_ok_vn[0], "every vn is the input's own %r" % EXPECT_VN)
    check(corners_ok, "viewer: every face corner is v/vt/vn in range")
    if fitted:
        check(lo >= 0 and hi <= 1, "viewer: every vt in [0,1] (%r .. %r)" % (lo, hi))
    if not check(mtllib is not None and os.path.isfile(os.path.join(out, mtllib)),
                 "viewer: mtllib %r resolves" % mtllib):
        return
    material, texture, current = False, None, None
    for ln in open(os.path.join(out, mtllib)):
        t = ln.split()
        if len(t) >= 2 and t[0] == "newmtl":
            current = t[1]
            material = material or current == usemtl
        if len(t) >= 2 and t[0] == "map_Kd" and current == usemtl:
            texture = t[1]
    check(material, "viewer: usemtl %r is defined in %s" % (usemtl, mtllib))
    check(texture is not None and os.path.isfile(os.path.join(out, texture)),
          "viewer: map_Kd %r resolves" % texture)


def check_atlas(a, out, stats):
    """The atlas's stats.json against uv.obj, chart by chart."""
    check(stats.get("status") == "ok", "status is ok (%r)" % stats.get("status"))
    charts = stats.get("charts_detail", [])
    check(len(charts) == stats.get("charts") and len(charts) >= 1, "%d charts" % len(charts))
    fitted = stats.get("uv_obj_scale") != 1
    check_viewer_import(out, fitted)
    key = ENERGY_KEYS.get(stats.get("energy_name"))
    by_group = {"chart_%d" % c["chart"]: c for c in charts}

    def transform(group):
        c = by_group.get(group)
        return (c["scale"], c["offset"]) if c else (1.0, (0.0, 0.0))

    inverted = 0
    for c in charts:
        if not c["packed"]:
            continue
        tmp = os.path.join(out, ".check_chart_%d.obj" % c["chart"])
        mapped_back(os.path.join(out, "uv.obj"), tmp, transform, "chart_%d" % c["chart"])
        ev = evaluate(a.evaluator, tmp)
        os.remove(tmp)
        if ev is None:
            continue
        check(close(c.get("uv_obj_energy"), ev.get(key)),
              "chart %d: uv_obj_energy %r == uv_energy.py %r on its group mapped back"
              % (c["chart"], c.get("uv_obj_energy"), ev.get(key)))
        check(close(c["surface_area"], ev["area_3d"]),
              "chart %d: surface area %r == evaluator's %r" % (c["chart"], c["surface_area"],
                                                            ev["area_3d"]))
        inverted += ev["inverted"]
    check_uv_obj_as_written(a, os.path.join(out, "uv.obj"), stats)
    return finish()


def check_uv_obj_as_written(a, obj, stats):
    """uv.obj as written: its inverted triangles are stats.json's count, and
    with --surface it has the input's area and lies on the input surface.
    False when the evaluator does not run."""
    ev = evaluate(a.evaluator, obj, a.surface)
    if ev is None:
        return False
    check(stats.get("uv_obj_inverted_triangles") == ev["inverted"],
          "uv_obj_inverted_triangles %r == evaluator's %r on uv.obj as written"
          % (stats.get("uv_obj_inverted_triangles"), ev["inverted"]))
    if a.surface:
        check(ev.get("area_rel_err", 1) <= 1e-9,
              "uv.obj has the input's area (relative error %r)" % ev.get("area_rel_err"))
        check(ev.get("max_dist_to_surface_rel", 1) <= 1e-9,
              "uv.obj lies on the input surface (%r of the bounding box)"
              % ev.get("max_dist_to_surface_rel"))
    return True


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--evaluator", required=True)
    ap.add_argument("--expect-code", type=int, required=True)
    ap.add_argument("--output")
    ap.add_argument("--expect-stderr")
    ap.add_argument("--expect-no-worse", action="store_true")
    ap.add_argument("--surface", help="the input mesh (OFF) for uv_energy.py --surface")
    ap.add_argument("--atlas", action="store_true", help="the output is an atlas")
    ap.add_argument("--expect-vn", help="'x y z': every vn of uv.obj is this (the input's own)")
    ap.add_argument("--expect-mollified", action="store_true")
    ap.add_argument("args", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    global EXPECT_VN
    if a.expect_vn:
        EXPECT_VN = [float(x) for x in a.expect_vn.split()]
    args = a.args[1:] if a.args and a.args[0] == "--" else a.args
    if a.output:
        shutil.rmtree(a.output, ignore_errors=True)
        args = args + ["--output", a.output]

    cmd = [a.tool] + args
    print("run: " + " ".join(cmd))
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, timeout=600)
    sys.stdout.write(p.stdout)
    sys.stdout.write(p.stderr)
    check(p.returncode == a.expect_code,
          "exit code %d (expected %d)" % (p.returncode, a.expect_code))
    if a.expect_code != 0:
        check(p.stderr.strip() != "", "a message on stderr")
        if a.expect_stderr:
            check(re.search(a.expect_stderr, p.stderr) is not None,
                  "stderr matches /%s/" % a.expect_stderr)
        return finish()
    if p.returncode != 0 or not a.output:
        return finish()

    out = a.output
    stats_path = os.path.join(out, "stats.json")
    if not check(os.path.isfile(stats_path), "stats.json exists"):
        return finish()
    try:
        with open(stats_path) as f:
            stats = json.load(f, parse_constant=reject_constant)
    except ValueError as e:
        check(False, "stats.json is valid strict JSON (%s)" % e)
        return finish()
    check(True, "stats.json is valid strict JSON")
    if not a.atlas:
        check(stats.get("status") == "ok", "status is ok (%r)" % stats.get("status"))

    files = stats.get("files", [])
    required = ["uv.obj", "uv.mtl", "layout.svg", "stats.json"]
    if stats.get("intrinsic_triangulation", {}).get("differs_from_input"):
        required += ["intrinsic.obj", "intrinsic_lengths.txt"]
    for name in required:
        check(name in files, "stats.json lists " + name)
    for name in files:
        path = os.path.join(out, name)
        check(os.path.isfile(path) and os.path.getsize(path) > 0, name + " exists, non-empty")
    if a.atlas:
        return check_atlas(a, out, stats)

    for name in ["uv.obj", "intrinsic_lengths.txt"]:
        path = os.path.join(out, name)
        if name in files and os.path.isfile(path):
            with open(path) as f:
                bad = [w for line in f for w in line.split()
                       if w.lower().lstrip("+-") in ("nan", "inf", "infinity")]
            check(not bad, "%s holds no NaN or infinite number" % name)
    moll = stats.get("mollification", {})
    delta = moll.get("delta") or 0
    mollified = delta > 0
    if a.expect_mollified:
        check(mollified and math.isfinite(delta), "mollified: delta %r > 0" % moll.get("delta"))
    if mollified:
        print("note: mollified (delta %r): energies are of the mollified metric; uv_energy.py "
              "measures the input geometry, energy comparisons skipped" % delta)
        for k in ["energy", "raw_energy", "uv_obj_energy"]:
            check(stats.get(k) is not None and math.isfinite(stats[k]), k + " is finite")

    scale = stats.get("uv_obj_scale", 1.0)
    origin = stats.get("uv_obj_origin", [0.0, 0.0])
    check(isinstance(scale, (int, float)) and scale > 0, "uv_obj_scale %r > 0" % scale)
    check_viewer_import(out, scale != 1)
    obj = os.path.join(out, "uv.obj")
    if scale != 1 or origin != [0.0, 0.0]:
        # vt = scale * (uv - origin): back to the optimizer's scale
        back = os.path.join(out, ".check_uv_raw.obj")
        mapped_back(obj, back, lambda g: (scale, (-scale * origin[0], -scale * origin[1])))
        ev = evaluate(a.evaluator, back)
        os.remove(back)
    else:
        ev = evaluate(a.evaluator, obj)
    if ev is None:
        return finish()
    if not check_uv_obj_as_written(a, obj, stats):
        return finish()
    key = ENERGY_KEYS.get(stats.get("energy_name"))
    if not check(key is not None, "known energy name %r" % stats.get("energy_name")):
        return finish()
    e_file = ev.get(key)
    if not mollified:
        check(close(stats.get("uv_obj_energy"), e_file),
              "uv_obj_energy %r == uv_energy.py %s %r (1e-9 rel)"
              % (stats.get("uv_obj_energy"), key, e_file))
    if mollified:
        # (uv_obj_exact is false: the energies are not those of the input geometry; UV
        # orientations are, when uv.obj is the exact map)
        if (stats.get("uv_obj_is_common_subdivision")
                or not stats.get("intrinsic_triangulation", {}).get("differs_from_input")):
            inv = stats.get("inverted_triangles", -1) + stats.get("degenerate_uv_triangles", 0)
            check(inv == ev["inverted"] + ev["degenerate_uv"],
                  "inverted+degenerate UV triangles %d == evaluator's %d"
                  % (inv, ev["inverted"] + ev["degenerate_uv"]))
    elif stats.get("uv_obj_exact"):
        check(close(stats.get("energy"), e_file),
              "energy %r == uv_energy.py %s %r (1e-9 rel)" % (stats.get("energy"), key, e_file))
        inv = stats.get("inverted_triangles", -1) + stats.get("degenerate_uv_triangles", 0)
        check(inv == ev["inverted"] + ev["degenerate_uv"],
              "inverted+degenerate UV triangles %d == evaluator's %d"
              % (inv, ev["inverted"] + ev["degenerate_uv"]))
    else:
        print("note: uv.obj is the input triangulation with the intrinsic UVs; the "
              "intrinsic energy %r is checked once uv.obj is the common subdivision"
              % stats.get("energy"))
        e = stats.get("energy")
        check(e is not None and math.isfinite(e), "energy is finite")
    if stats.get("uv_obj_is_common_subdivision"):
        # the common subdivision: V + one vertex per crossing, stated in stats.json
        check(stats.get("subdivision_vertices") == ev["vertices"],
              "subdivision vertices %r == evaluator's %r"
              % (stats.get("subdivision_vertices"), ev["vertices"]))
        check(ev["vertices"] >= stats.get("V", 0), "subdivision has at least the input vertices")
    else:
        check(stats.get("V") == ev["vertices"], "V %r == evaluator's %r" % (stats.get("V"),
                                                                           ev["vertices"]))
    if not stats.get("uv_obj_is_common_subdivision"):
        check(stats.get("F") == ev["faces"], "F %r == evaluator's %r" % (stats.get("F"),
                                                                        ev["faces"]))
    check(close(stats["input"]["surface_area"], ev["area_3d"]),
          "surface area %r == evaluator's %r" % (stats["input"]["surface_area"], ev["area_3d"]))

    sec = stats.get("seconds", {})
    for k in ["load", "validation", "positions", "flips", "export", "total"]:
        v = sec.get(k)
        check(isinstance(v, (int, float)) and math.isfinite(v) and v >= 0,
              "seconds.%s = %r is a time" % (k, v))
    records = stats.get("outer_iterations", [])
    check(len(records) == stats["iterations"]["outer"] and len(records) >= 1,
          "%d outer-iteration records" % len(records))
    check(sum(r["flips"] for r in records) == stats["flips"]["total"],
          "flips per record sum to the total")
    raw = [x for r in records for x in (r["raw_energy_after_positions"],
                                        r["raw_energy_after_flips"])]
    if stats["options"]["initial_triangulation"] == "input" and None not in raw:
        mono = all(raw[i + 1] <= raw[i] * (1 + 1e-12) + 1e-300 for i in range(len(raw) - 1))
        check(mono or key == "conformal", "raw energy non-increasing along the records")
    if not stats["options"]["flips"]:
        check(stats["flips"]["total"] == 0 and len(records) == 1, "--no-flips: no flip")
    if stats["options"].get("injective"):
        check(stats["inverted_triangles"] == 0 and stats["degenerate_uv_triangles"] == 0,
              "injective: no inverted or degenerate UV triangle")
        # (the common subdivision's pieces of a positive triangle may be
        # slivers that round to zero UV area, never to a negative one)
        check(ev["inverted"] == 0, "injective: the evaluator finds no inverted triangle in uv.obj")
    its = stats["iterations"]
    if its.get("stopped_by_flip_gain"):
        check(stats["options"]["min_flip_gain"] > 0, "stopped by a positive --min-flip-gain")
        check(records[-1]["positions_converged"] and records[-1]["candidates"] == 0,
              "stopped by the flip gain: the last record is a converged step without a pass")
    elif stats["options"]["flips"] and not its["hit_max_outer"]:
        check(records[-1]["flips"] == 0, "the last flip pass flipped nothing")

    if "baseline" in stats:
        b = stats["baseline"]
        check(b.get("status") == "ok", "baseline status ok")
        check(close(stats.get("relative_energy"), stats["energy"] / b["energy"], 1e-12),
              "relative_energy %r == energy / baseline energy" % stats.get("relative_energy"))
        rt = stats.get("relative_time")
        check(rt is not None and rt > 0, "relative_time %r > 0" % rt)
        if a.expect_no_worse:
            check(stats["energy"] <= b["energy"] * (1 + 1e-9),
                  "energy %r <= baseline %r" % (stats["energy"], b["energy"]))
        if not stats["options"]["flips"] and stats["options"]["initial_triangulation"] == "input":
            check(close(stats["energy"], b["energy"]), "--no-flips equals the baseline")
    return finish()


def finish():
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
