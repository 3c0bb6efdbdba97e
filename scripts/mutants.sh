#!/usr/bin/env bash
# The mutation run (scripts/mutants.py): every mutant of tests/mutants/mutants.toml, or a few.
set -euo pipefail
cd "$(dirname "$0")/.."
exec /usr/bin/python3 scripts/mutants.py "$@"
