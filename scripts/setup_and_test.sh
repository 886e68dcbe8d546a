#!/usr/bin/env bash
# Fresh machine → tested build: installs dependencies, builds Release, runs the whole suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh -DKEEL_WERROR=ON
cd build && ctest --output-on-failure -j"$(nproc)"
