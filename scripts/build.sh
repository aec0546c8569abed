#!/usr/bin/env bash
# Configures and builds rotordrop into build/ (RelWithDebInfo; see the top
# CMakeLists.txt for why NDEBUG is never defined).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$(nproc)"
