#!/usr/bin/env bash
# Installs dependencies, builds everything in Release, runs the whole test
# suite with CTest, then installs the package into a scratch prefix and builds
# a small consumer project against it with find_package().
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$here/build}
bash "$here/scripts/install_deps.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)"
(cd "$build" && ctest --output-on-failure --timeout 900)
# Installed-package check: find_package(Intrinsic_parameterization) from another project.
prefix=$build/install-check
rm -rf "$prefix" "$build/consumer"
cmake --install "$build" --prefix "$prefix" > /dev/null
cmake -S "$here/test/consumer" -B "$build/consumer" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" > /dev/null
cmake --build "$build/consumer" -j"$(nproc)" > /dev/null
"$build/consumer/consumer" "$here/examples/Intrinsic_parameterization/data/nefertiti.off"
