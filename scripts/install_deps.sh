#!/usr/bin/env bash
# Installs the Debian packages this project needs (only the missing ones).
# Run as root on Debian 12. Safe to run repeatedly.
set -euo pipefail
pkgs=(build-essential cmake libcgal-dev libeigen3-dev libboost-dev libboost-test-dev
      libboost-graph-dev libboost-program-options-dev libsuitesparse-dev libpng-dev
      doxygen python3-numpy python3-scipy python3-matplotlib
      pybind11-dev python3-pybind11 python3-dev python3-venv python3-setuptools python3-pytest
      libtbb-dev libopenblas0)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}"
fi
