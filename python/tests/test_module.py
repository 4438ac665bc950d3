# Tests of the Python module intrinsic_parameterization (run by CTest as
# python_tests, with PYTHONPATH at the built module and IP_CLI at the
# command-line tool).
#
# Reference for bit-identity: the command-line tool intrinsic_parameterize,
# which calls the C++ parameterize(Intrinsic_triangulation&, ...) on the mesh
# read_disk_mesh() reads. Its intrinsic.obj (uv.obj when nothing was
# flipped) holds the UVs and its stats.json the energy, both in the shortest
# form that reads back to the same double, so float() of the text is the C++
# double exactly. Refusals: the tool's "error: PATH: CODE: message" line.

import json
import os
import re
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import intrinsic_parameterization as ip

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.environ.get("IP_SOURCE_DIR", os.path.join(HERE, "..", ".."))
DATA = os.path.join(SOURCE_DIR, "test", "Intrinsic_parameterization", "data")
MESH = os.path.join(DATA, "meshes", "optcuts_cat.off")
CLI = os.environ.get("IP_CLI", "")
ENERGIES = ["harmonic", "conformal", "symmetric_dirichlet", "arap"]

needs_cli = pytest.mark.skipif(not os.path.isfile(CLI), reason="IP_CLI (the C++ tool) not given")


def run_cli(mesh, out, args):
    return subprocess.run([CLI, mesh, "--output", str(out), "--quiet"] + args,
                          capture_output=True, text=True)


def read_vt(path):
    with open(path) as f:
        return np.array([[float(x) for x in line.split()[1:3]] for line in f
                         if line.startswith("vt ")])


def write_off(path, V, F):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        for p in V:
            f.write(" ".join(repr(float(x)) for x in p) + "\n")
        for t in F:
            f.write("3 " + " ".join(str(int(i)) for i in t) + "\n")


def write_ply(path, V, F):
    # binary: a NaN coordinate reaches the soup check (OFF text 'nan' does not parse)
    with open(path, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty double x\n"
                 "property double y\nproperty double z\nelement face %d\n"
                 "property list uchar int vertex_indices\nend_header\n"
                 % (len(V), len(F))).encode())
        f.write(np.ascontiguousarray(V, dtype="<f8").tobytes())
        for t in F:
            f.write(np.uint8(3).tobytes() + np.asarray(t, dtype="<i4").tobytes())


def cli_error(mesh, tmp_path, args=()):
    # (parameterize() takes disks: the tool's disk-only mode refuses the same meshes)
    r = run_cli(mesh, tmp_path / "out", list(args) + ["--cut", "none"])
    assert r.returncode == 1, r.stderr
    line = r.stderr.strip().splitlines()[-1]
    assert line.startswith("error: "), line
    line = line[len("error: "):]
    if line.startswith(mesh + ": "):  # (not repeated when the message names the file)
        line = line[len(mesh) + 2:]
    return line.split(": ", 1)[1]  # drop CODE


# ------------------------------------------------------------ same result as C++

CASES = [(e, []) for e in ENERGIES] + [
    ("symmetric_dirichlet", ["--no-flips"]),
    ("arap", ["--order", "random", "--seed", "7", "--flip-every", "5"]),
    ("harmonic", ["--init", "input", "--order", "greedy"]),
    ("conformal", ["--compare-baseline"]),
    ("arap", ["--no-injective"]),
]


def py_options(args):
    o, i = {}, 0
    while i < len(args):
        name = args[i][2:].replace("-", "_")
        if name in ("no_flips", "compare_baseline", "injective", "no_injective"):
            key = name[3:] if name.startswith("no_") else name
            o[key] = not name.startswith("no_")
            i += 1
            continue
        v = args[i + 1]
        o[name] = int(v) if name in ("seed", "flip_every") else v
        i += 2
    return o


@needs_cli
@pytest.mark.parametrize("energy,args", CASES)
def test_bit_identical_to_cli(energy, args, tmp_path):
    # (--uv-scale raw: the files hold the optimizer's UVs, not the layout fitted into [0,1]^2)
    r = run_cli(MESH, tmp_path, ["--energy", energy, "--uv-scale", "raw"] + args)
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "stats.json") as f:
        cli = json.load(f)
    assert cli["uv_obj_scale"] == 1.0
    V, F = ip.read_mesh(MESH)
    res = ip.parameterize(V, F, energy=energy, **py_options(args))
    intrinsic = tmp_path / "intrinsic.obj"
    uv = read_vt(intrinsic if intrinsic.exists() else tmp_path / "uv.obj")
    assert res.uv.shape == uv.shape == (len(V), 2)
    assert np.array_equal(res.uv.view(np.uint64), uv.view(np.uint64))
    assert res.energy == cli["energy"]
    assert res.inverted_triangles == cli["inverted_triangles"]
    stats = res.stats
    for key in ("options", "iterations", "flips", "raw_energy", "outer_iterations",
                "intrinsic_triangulation", "baseline"):
        if key in cli:
            want = dict(cli[key]) if isinstance(cli[key], dict) else cli[key]
            if isinstance(want, dict):
                want.pop("differs_from_input", None)
                want.pop("strict", None)  # arrays are always read strictly
                # the tool mollifies degenerate input by default, the library does not
                want.pop("mollify", None)
                want.pop("mollification_margin", None)
                for k in [k for k in want if k.startswith("seconds") or k == "relative_time"]:
                    want.pop(k)
                got = {k: v for k, v in stats[key].items() if k in want}
            else:
                got = stats[key]
            if key == "outer_iterations":
                strip = lambda l: [{k: v for k, v in d.items() if "seconds" not in k} for d in l]
                want, got = strip(want), strip(got)
            assert got == want, key
    if "--compare-baseline" in args:
        assert res.baseline_energy == cli["baseline"]["energy"]
    else:
        assert res.baseline_energy is None


def test_views_and_dtypes_give_the_same_result():
    V, F = ip.read_mesh(MESH)
    ref = ip.parameterize(V, F, energy="arap")
    wide = np.zeros((len(V), 6))
    wide[:, ::2] = V
    Vf = np.asfortranarray(V)
    F32 = np.asfortranarray(F.astype(np.int32))
    for v, f in [(wide[:, ::2], F32), (Vf, F.astype(np.uint16)), (V.tolist(), F.astype(float))]:
        res = ip.parameterize(v, f, energy="arap")
        assert np.array_equal(res.uv, ref.uv) and res.energy == ref.energy


# ------------------------------------------------------------ the subdivision

def triangle_areas(P, F):
    a, b, c = P[F[:, 0]], P[F[:, 1]], P[F[:, 2]]
    if P.shape[1] == 2:
        return 0.5 * ((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def symmetric_dirichlet(P, UV, F):
    # per triangle: J maps a local 2D frame of the 3D triangle to UV
    a, b, c = P[F[:, 0]], P[F[:, 1]], P[F[:, 2]]
    e1, e2 = b - a, c - a
    x = e1 / np.linalg.norm(e1, axis=1)[:, None]
    n = np.cross(e1, e2)
    y = np.cross(n / np.linalg.norm(n, axis=1)[:, None], x)
    X = np.stack([np.stack([(e1 * x).sum(1), (e1 * y).sum(1)], 1),
                  np.stack([(e2 * x).sum(1), (e2 * y).sum(1)], 1)], 2)  # columns e1, e2
    U = np.stack([UV[F[:, 1]] - UV[F[:, 0]], UV[F[:, 2]] - UV[F[:, 0]]], 2)
    J = U @ np.linalg.inv(X)
    det = np.linalg.det(J)
    density = 0.5 * (J ** 2).sum((1, 2)) * (1 + 1 / det ** 2)
    return (triangle_areas(P, F) * density).sum()


@pytest.mark.parametrize("energy", ENERGIES)
def test_subdivision_renders_the_map(energy):
    V, F = ip.read_mesh(MESH)
    res = ip.parameterize(V, F, energy=energy)
    s = res.subdivision
    assert s["is_common_subdivision"] == res.triangulation_changed
    P, T, UV = s["V"], s["F"], s["UV"]
    assert P.shape[1] == 3 and UV.shape == (len(P), 2) and T.shape[1] == 3
    assert np.array_equal(P[:len(V)], V) and np.array_equal(UV[:len(V)], res.uv)
    # the same surface: equal area, every vertex on its input face
    assert triangle_areas(P, T).sum() == pytest.approx(triangle_areas(V, F).sum(), rel=1e-12)
    bary = s["barycentric"]
    assert np.allclose(bary.sum(1), 1) and (bary >= 0).all()
    corners = V[F[s["input_face"]]]
    assert np.allclose((bary[:, :, None] * corners).sum(1), P, atol=1e-12)
    uv_area = triangle_areas(UV, T)
    if energy == "symmetric_dirichlet":
        assert (uv_area > 0).all() and res.inverted_triangles == 0
        assert symmetric_dirichlet(P, UV, T) == pytest.approx(res.energy, rel=1e-6)
    assert uv_area.sum() == pytest.approx(res.uv_area, rel=1e-9)
    # the intrinsic triangulation: same vertices, Euler characteristic of a disk
    tr = res.triangulation
    assert tr["faces"].shape[0] == len(F) and len(tr["edges"]) == len(tr["edge_lengths"])
    assert len(V) - len(tr["edges"]) + len(tr["faces"]) == 1 and (tr["edge_lengths"] > 0).all()


def test_records_timings_and_files(tmp_path):
    V, F = ip.read_mesh(MESH)
    res = ip.parameterize(V, F, compare_baseline=True)
    assert res.iterations and res.iterations[-1]["energy_after_flips"] == pytest.approx(
        res.raw_energy)
    assert res.baseline_energy > res.energy and res.baseline_seconds > 0
    t = res.timings
    assert t["call"] >= t["parameterize"] > 0 and t["total"] >= t["call"]
    assert res.stats["energy"] == res.energy and res.stats["status"] == "ok"
    rep = ip.write_parameterization(res, str(tmp_path / "out"))
    assert {"uv.obj", "uv.mtl", "layout.svg", "stats.json", "intrinsic.obj"} <= set(rep["files"])
    with open(tmp_path / "out" / "stats.json") as f:
        assert json.load(f)["energy"] == res.energy
    assert rep["uv_obj_energy"] == pytest.approx(res.energy, rel=1e-9)
    with pytest.raises(ValueError, match="cannot create the output directory"):
        ip.write_parameterization(res, "/proc/no/such/dir")
    plain = ip.parameterize(V, F, energy="harmonic", flips=False)
    s = plain.subdivision
    assert not s["is_common_subdivision"] and np.array_equal(s["F"], F)
    assert np.array_equal(s["UV"], plain.uv) and np.array_equal(s["barycentric"].max(1), np.ones(len(V)))
    assert ip.parameterize(V, F, common_subdivision=False).subdivision is None


def test_read_mesh_index_and_repairs():
    V, F, index = ip.read_mesh(os.path.join(DATA, "good", "ok_isolated_vertex.obj"),
                               return_index=True)
    assert V.dtype == np.float64 and F.dtype == np.int64 and len(index) == len(V)
    assert (np.diff(index) > 0).all() and index[-1] >= len(V)  # one file vertex dropped
    V, F = ip.read_mesh(os.path.join(DATA, "good", "ok_quad_disk.off"))
    assert F.shape[1] == 3
    with pytest.raises(ValueError, match="isolated"):
        ip.read_mesh(os.path.join(DATA, "good", "ok_isolated_vertex.obj"), strict=True)


# ------------------------------------------------------------ refusals

def bad_meshes():
    V, F = ip.read_mesh(MESH)
    V, F = V.tolist(), F.tolist()
    tet_V = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
    tet_F = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
    a, b = F[0][0], F[0][1]
    yield "out_of_range_index", V, F[:-1] + [[0, 1, len(V) + 5]], []
    yield "non_manifold_edge", V + [[9, 9, 9], [8, 9, 9]], F + [[a, b, len(V)],
                                                             [b, a, len(V) + 1]], []
    yield "inconsistent_orientation", V, [F[0][::-1]] + F[1:], []
    yield "two_components", V + [[x + 100 for x in p] for p in V], F + [
        [i + len(V) for i in t] for t in F], []
    yield "closed", tet_V, tet_F, []
    # (the tool mollifies degenerate faces by default, the library does not)
    yield "degenerate_face", [[0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1, 2]], ["--no-mollify"]
    yield "isolated_vertex", V + [[5, 5, 5]], F, ["--strict"]
    yield "repeated_vertex", V, F[:-1] + [[0, 0, 1]], []
    yield "non_finite", [[float("nan"), 0, 0]] + V[1:], F, []


@needs_cli
@pytest.mark.parametrize("case", list(bad_meshes()), ids=lambda c: c[0])
def test_refusals_match_cli(case, tmp_path):
    name, V, F, args = case
    path = str(tmp_path / (name + (".ply" if name == "non_finite" else ".off")))
    (write_ply if name == "non_finite" else write_off)(path, np.array(V, float), F)
    want = cli_error(path, tmp_path, args)
    # (the tool's hint about what it would do without --no-mollify)
    want = re.sub(r" \(without --no-mollify it would be parameterized on the intrinsically "
                  r"mollified metric\)$", "", want)
    with pytest.raises(ValueError) as e:
        ip.parameterize(np.array(V), np.array(F))
    assert str(e.value) == want


@pytest.mark.parametrize("V,F,match", [
    (np.zeros((4, 2)), [[0, 1, 2]], r"V must have shape \(n, 3\), got \(4, 2\)"),
    (np.zeros((4, 3)), [0, 1, 2], r"F must have shape \(m, 3\), got \(3,\)"),
    (np.eye(3), [[0, 1, -1]], "face 0 of F .* negative index -1"),
    (np.eye(3), [[0, 1, 2.5]], "non-integer index 2.5"),
    (np.eye(3), np.zeros((0, 3), int), "0 faces"),
])
def test_bad_arrays(V, F, match):
    with pytest.raises(ValueError, match=match):
        ip.parameterize(V, F)


def test_bad_options():
    V, F = ip.read_mesh(MESH)
    for kw, match in [({"energy": "foo"}, "unknown energy 'foo'"),
                      ({"order": "best"}, "order expects"),
                      ({"init": "tutte"}, "init expects"),
                      ({"max_outer": 0}, r"max_outer expects an integer in \[1, "),
                      ({"seed": -1}, "seed expects"),
                      ({"tolerance": -1.0}, "relative_energy_tolerance"),
                      ({"min_flip_gain": float("nan")}, "min_relative_flip_gain")]:
        with pytest.raises(ValueError, match=match):
            ip.parameterize(V, F, **kw)


# ------------------------------------------------------------ threads, progress, Ctrl-C

def large_grid(n=130):
    # a bumpy square: n*n vertices, 2(n-1)^2 faces
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    V = np.stack([x.ravel(), y.ravel(), 0.2 * np.sin(6 * x.ravel()) * np.cos(5 * y.ravel())], 1)
    i = np.arange(n * n).reshape(n, n)[:-1, :-1].ravel()
    F = np.concatenate([np.stack([i, i + 1, i + n + 1], 1), np.stack([i, i + n + 1, i + n], 1)])
    return V, F


def test_gil_is_released():
    V, F = large_grid()
    stamps, done = [], threading.Event()

    def spin():
        k = 0
        while not done.is_set():
            k += 1
            if k % 1000 == 0:
                stamps.append(time.perf_counter())

    t = threading.Thread(target=spin)
    t.start()
    t0 = time.perf_counter()
    calls = []
    res = ip.parameterize(V, F, progress=calls.append)
    t1 = time.perf_counter()
    done.set()
    t.join()
    assert t1 - t0 > 0.5 and res.status == "ok"
    inside = [s for s in stamps if t0 + 0.1 < s < t1 - 0.1]
    # the other thread ran all along the computation, not only at its ends
    assert len(inside) > 100 and max(np.diff([t0] + inside + [t1])) < 0.5
    assert calls and calls[-1]["position_iterations"] > 0 and "seconds" in calls[-1]


def test_ctrl_c_raises_keyboard_interrupt():
    V, F = large_grid(160)
    sent = []

    def interrupt():
        time.sleep(0.5)
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=interrupt).start()
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        ip.parameterize(V, F, energy="symmetric_dirichlet", tolerance=0.0, max_iterations=100000)
    assert sent and time.perf_counter() - sent[0] < 1.2 and time.perf_counter() - t0 < 5


def test_progress_exception_stops_the_run():
    V, F = large_grid(100)

    def progress(info):
        raise RuntimeError("enough after %d iterations" % info["position_iterations"])

    with pytest.raises(RuntimeError, match="enough after"):
        ip.parameterize(V, F, energy="arap", progress=progress)


def test_time_limit_returns_the_best_result_so_far():
    V, F = large_grid(100)
    res = ip.parameterize(V, F, energy="symmetric_dirichlet", time_limit=1e-9)
    assert res.status == "stopped"
    s = res.stats
    assert s["iterations"]["stopped"] and s["raw_energy"] <= s["start_raw_energy"]
    assert res.inverted_triangles == 0 and np.all(np.isfinite(res.uv))
    assert res.subdivision is not None
    for bad in (-1.0, float("nan")):
        with pytest.raises(ValueError, match="time_limit"):
            ip.parameterize(V, F, time_limit=bad)
    a = ip.parameterize_atlas(V, F, time_limit=1e-9)
    assert a.charts and all(c["status"] == "stopped" for c in a.charts)


def test_threads_give_bit_identical_results():
    # (20k faces: the parallel loops split into 1024-face blocks)
    V, F = large_grid(100)
    for energy in ("symmetric_dirichlet", "arap"):
        a = ip.parameterize(V, F, energy=energy, threads=1)
        b = ip.parameterize(V, F, energy=energy, threads=2)
        assert a.energy == b.energy
        assert np.array_equal(a.uv, b.uv)
        assert np.array_equal(a.subdivision["UV"], b.subdivision["UV"])
    for bad in ({"threads": -1}, {"blas_threads": -1}):
        with pytest.raises(ValueError, match="threads"):
            ip.parameterize(V, F, **bad)
        with pytest.raises(ValueError, match="threads"):
            ip.parameterize_atlas(V, F, **bad)


def test_progress_reports_phase_energy_and_flips():
    # (the size of test_gil_is_released: long enough for the 0.1 s polling)
    V, F = large_grid()
    calls = []
    res = ip.parameterize(V, F, progress=calls.append)
    assert res.status == "ok" and calls
    for c in calls:
        assert c["phase"] in ("initialization", "optimization", "flips", "common subdivision")
        assert c["charts"] == 1 and c["chart"] == 0 and c["flips"] >= 0
    assert calls[-1]["flips"] <= res.stats["flips"]["total"]


def test_docstrings():
    for f in (ip.read_mesh, ip.parameterize, ip.write_parameterization, ip.Result,
              ip.parameterize_atlas, ip.write_atlas, ip.Atlas):
        assert f.__doc__ and len(f.__doc__) > 200
    assert "Ctrl-C" in ip.parameterize.__doc__ and "interruptible" in ip.parameterize.__doc__


# ------------------------------------------------------------ atlas

def torus(n=16, m=8):
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    a, b = 2 * np.pi * i / n, 2 * np.pi * j / m
    V = np.stack([(2 + 0.7 * np.cos(b)) * np.cos(a), (2 + 0.7 * np.cos(b)) * np.sin(a),
                  0.7 * np.sin(b)], -1).reshape(-1, 3)
    idx = lambda p, q: (p % n) * m + (q % m)
    F = []
    for p in range(n):
        for q in range(m):
            F += [[idx(p, q), idx(p + 1, q), idx(p + 1, q + 1)], [idx(p, q), idx(p + 1, q + 1),
                                                                   idx(p, q + 1)]]
    return V, np.array(F)


@pytest.mark.parametrize("energy", ENERGIES)
def test_atlas_of_a_torus_and_a_disk(energy, tmp_path):
    Vt, Ft = torus()
    Vd, Fd = ip.read_mesh(MESH)
    V = np.vstack([Vt, Vd + [10, 0, 0]])
    F = np.vstack([Ft, Fd + len(Vt)])
    a = ip.parameterize_atlas(V, F, energy=energy)
    assert a.ok, a.message
    assert [c["genus"] for c in a.components] == [1, 0]
    assert [c["boundary_loops"] for c in a.components] == [0, 1]
    assert len(a.charts) == 2 and a.seam_edges > 0
    t = a.textured
    assert t["UV"].min() >= 0 and t["UV"].max() <= 1
    # the textured mesh covers the surface: its area is the input's
    def area(V, F):
        return 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]),
                                    axis=1).sum()
    assert abs(area(t["V"], t["F"]) - area(V, F)) <= 1e-9 * area(V, F)
    for c in a.charts:
        # each chart covers its input faces, and its vertices map to input vertices
        assert np.allclose(V[c["input_vertex"]][c["F"]], V[F[c["input_face"]]])
        if energy == "symmetric_dirichlet":
            assert c["inverted_triangles"] == 0
    assert a.stats["charts"] == 2
    files = ip.write_atlas(a, str(tmp_path / "atlas"))["files"]
    for f in ("uv.obj", "uv.mtl", "layout.svg", "stats.json"):
        assert f in files and (tmp_path / "atlas" / f).stat().st_size > 0


def test_atlas_refusals():
    Vt, Ft = torus(8, 6)
    with pytest.raises(ValueError, match="not joined by an edge"):
        ip.parameterize_atlas(Vt, Ft, seams=[[0, 20]])
    with pytest.raises(ValueError, match="chart 0 .*closed, genus 1.*not a disk"):
        ip.parameterize_atlas(Vt, Ft, seams=np.zeros((0, 2), int))
    with pytest.raises(ValueError, match="closed"):
        ip.read_mesh(os.path.join(DATA, "bad", "no_boundary.off"))
    V, F = ip.read_mesh(os.path.join(DATA, "bad", "no_boundary.off"), require_disk=False)
    assert len(F) == 4
