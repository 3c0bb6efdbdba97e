#!/usr/bin/env bash
# Set-up command 1: install what is missing, build, run the default scene into out/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/vibrobox run scenes/default.toml --force
