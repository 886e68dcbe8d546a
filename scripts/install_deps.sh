#!/usr/bin/env bash
# Installs keel's build and test dependencies from Debian 12 packages (run as root).
# --bench also installs what bench/vs_pysph.py needs (PySPH, python3-pysph); CI does not.
# --viewer also installs what the `viewer` test needs (ParaView's pvpython and Xvfb); CI does.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
bench=0
viewer=0
for a in "$@"; do
  case "$a" in
    --bench) bench=1 ;;
    --viewer) viewer=1 ;;
    *) echo "usage: $0 [--bench] [--viewer]" >&2; exit 2 ;;
  esac
done
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake pkg-config git \
  libeigen3-dev libhdf5-dev libcli11-dev libgtest-dev libtomlplusplus-dev libbullet-dev libbenchmark-dev \
  libopenmpi-dev openmpi-bin \
  python3 python3-numpy python3-matplotlib python3-h5py >/dev/null
if [ "$bench" -eq 1 ]; then
  $SUDO apt-get install -y -qq --no-install-recommends python3-pysph >/dev/null
  echo "keel: bench dependencies installed (python3-pysph)"
fi
if [ "$viewer" -eq 1 ]; then
  $SUDO apt-get install -y -qq --no-install-recommends paraview python3-paraview xvfb >/dev/null
  echo "keel: viewer test dependencies installed (paraview, python3-paraview, xvfb)"
fi
echo "keel: dependencies installed"
