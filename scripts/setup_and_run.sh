#!/usr/bin/env bash
# Fresh machine → results: installs dependencies, builds Release, runs the default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
./build/keel run --out out/dam_break --overwrite
