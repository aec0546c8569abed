#!/usr/bin/env bash
# Installs what rotordrop needs on Debian 12, only if something is missing.
# Runs as root (or through sudo when available). Arguments name further
# packages a script needs (scripts/run_fuzz.sh: clang and libFuzzer).
set -euo pipefail
packages=(build-essential cmake libsimbody-dev liblapack-dev libeigen3-dev libtinyxml2-dev
          libgtest-dev libbenchmark-dev gnuplot-nox libxml2-utils nlohmann-json3-dev
          libcli11-dev xvfb xauth libopenmpi-dev openmpi-bin "$@")
missing=()
for package in "${packages[@]}"; do
  # Any gnuplot on PATH (e.g. the package with X) does for gnuplot-nox.
  [[ $package == gnuplot-nox ]] && command -v gnuplot >/dev/null && continue
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  as_root=()
  [[ $(id -u) -eq 0 ]] || as_root=(sudo)
  "${as_root[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi
