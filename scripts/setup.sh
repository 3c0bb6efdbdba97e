#!/usr/bin/env bash
# Installs every Debian 12 package vibrobox needs to build, run and test. Idempotent; run as root.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git clang libclang-rt-14-dev
  libeigen3-dev libhdf5-dev libtomlplusplus-dev libcli11-dev libgtest-dev
  python3 python3-h5py python3-numpy python3-mdanalysis python3-pil python3-clang-14 python3-matplotlib
  libgl-dev libosmesa6 libegl1 libegl-mesa0 libpng-dev libcairo2-dev libavcodec-dev libavformat-dev libswscale-dev libavutil-dev
  ffmpeg poppler-utils fonts-dejavu-core chromium
  slurm-wlm munge
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
