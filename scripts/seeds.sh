#!/usr/bin/env bash
# Runs the statistical physics tests (those seeded through tests/test_seed.h) over seeds 1..N
# (default 20) and prints, per test, how many seeds passed; exits 1 if any seed failed.
#   bash scripts/seeds.sh [N] [GTEST_FILTER]
set -uo pipefail
cd "$(dirname "$0")/.."
n=${1:-20}
filter=${2:-'StatsPhysics.*:ThermalGas.*:WallLaws.Thermal*:WallLaws.UpperThermal*'}
[ -x build/tests/vibrobox_tests ] || bash scripts/build.sh
declare -A passed failed
for ((k = 1; k <= n; ++k)); do
  out=$(VIBROBOX_TEST_SEED=$k build/tests/vibrobox_tests --gtest_filter="$filter" 2>&1)
  while read -r name; do passed[$name]=$((${passed[$name]:-0} + 1)); done < <(grep -oP '^\[       OK \] \K\S+' <<< "$out")
  while read -r name; do
    failed[$name]=$((${failed[$name]:-0} + 1))
    echo "seed $k: $name failed" >&2
  done < <(grep -oP '^\[  FAILED  \] \K\S+(?= \()' <<< "$out")
done
bad=0
for name in $(printf '%s\n' "${!passed[@]}" "${!failed[@]}" | sort -u); do
  echo "$name: ${passed[$name]:-0} of $n seeds passed"
  [ "${failed[$name]:-0}" -gt 0 ] && bad=1
done
exit $bad
