#!/usr/bin/env bash
# Installs dependencies, builds the command-line tool in Release and runs the
# main job on the bundled default mesh for every energy.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$here/build}
mesh=${1:-$here/examples/Intrinsic_parameterization/data/nefertiti.off}
out=${OUT_DIR:-$here/out}
bash "$here/scripts/install_deps.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" --target intrinsic_parameterize -j"$(nproc)"
for energy in harmonic conformal symmetric-dirichlet arap; do
  "$build/tools/intrinsic_parameterize" "$mesh" --energy "$energy" --output "$out/$energy"
done
echo "Results: $out/<energy>/{uv.obj,stats.json}"
