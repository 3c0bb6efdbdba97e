#!/usr/bin/env bash
# A long seeded soak: N scenes drawn at the edges of every key's range from SEED, each run and its
# outputs checked (tests/soak/soak.py), after the regression corpus of tests/data/soak/.
#   bash scripts/soak.sh N SEED [--timeout S]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:?usage: scripts/soak.sh N SEED}
seed=${2:?usage: scripts/soak.sh N SEED}
shift 2
[ -x build/vibrobox ] || bash scripts/build.sh
exec /usr/bin/python3 tests/soak/soak.py run --vibrobox build/vibrobox --count "$n" --seed "$seed" \
  --corpus tests/data/soak "$@"
