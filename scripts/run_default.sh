#!/usr/bin/env bash
# Installs dependencies, builds the command-line tool in Release and runs the
# main job on the bundled default mesh (or on MESH) for every energy, with
# the positions-only baseline run alongside, then prints both energies side
# by side. Results: out/<energy>/{uv.obj,uv.mtl,checker.png,intrinsic.obj,
# intrinsic_lengths.txt,layout.svg,stats.json}.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$here/build}
mesh=${1:-$here/examples/Intrinsic_parameterization/data/nefertiti.off}
out=${OUT_DIR:-$here/out}
bash "$here/scripts/install_deps.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" --target intrinsic_parameterize -j"$(nproc)"
for energy in harmonic conformal symmetric-dirichlet arap; do
  "$build/tools/intrinsic_parameterize" "$mesh" --energy "$energy" --output "$out/$energy" \
    --compare-baseline --quiet
done
/usr/bin/python3 - "$out" <<'PY'
import json, sys, os
out = sys.argv[1]
print(f"\n{'energy':<22}{'positions only':>16}{'with flips':>16}{'relative':>10}{'flips':>7}{'rel. time':>10}  uv.obj")
for e in ["harmonic", "conformal", "symmetric-dirichlet", "arap"]:
    s = json.load(open(os.path.join(out, e, "stats.json")))
    b = s["baseline"]["energy"]
    kind = "common subdivision" if s.get("uv_obj_is_common_subdivision") else "input mesh"
    print(f"{e:<22}{b:>16.8g}{s['energy']:>16.8g}{s['relative_energy']:>10.6f}"
          f"{s['flips']['total'] + s['flips']['initial_delaunay']:>7}{s['relative_time']:>10.3f}  {kind}")
print(f"\nResults in {out}/<energy>/ (open uv.obj in MeshLab or Blender: it is textured with checker.png)")
PY
