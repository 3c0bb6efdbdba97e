#!/usr/bin/env bash
# Set-up command 2: install what is missing, build, run the whole suite through CTest; then the
# same suite built with clang's AddressSanitizer and UndefinedBehaviorSanitizer (any report is
# fatal), with the bounded fuzz run of the scene reader; between the two, two mutants of the
# curated mutation run (scripts/mutants.sh), which the suite must kill, and two generated ones,
# reported (docs/mutants.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure -j "$(nproc)" --timeout 900)

echo "== mutation run: two mutants of tests/mutants/mutants.toml, rotating with each commit =="
bash scripts/mutants.sh --in-place --rotate 2
echo "== generated mutants: two, drawn with the commit count as the seed (reported; the score: docs/mutants.md) =="
bash scripts/mutants.sh --generated --quick --in-place --sample 2 --seed "$(git rev-list --count HEAD 2>/dev/null || echo 1)"

echo "== sanitizer build (clang, ASan + UBSan) =="
CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DVIBROBOX_SANITIZE=ON -DVIBROBOX_SOAK_COUNT=100 -DPython3_EXECUTABLE=/usr/bin/python3
cmake --build build-asan -j "$(nproc)"
# Leaks are reported too, except those of the system libraries listed in tests/lsan.supp.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# llvmpipe without its rasterizer threads: LeakSanitizer stops every thread at exit to look for
# leaks, and its tracer crashed (signal 11) on Mesa's threads ending at that moment, once in a
# movie scene and once in `thumbs`, after all their output was written. Pictures are the same.
export LP_NUM_THREADS=0
# It still did once more (2026-12-18, the movie scene of python.outputs, after every file was
# written), and on 2026-12-22 at every exit of one `thumbs` of python.cli (EGL surfaceless): when
# tests fail, the log holds the tracer's own fatal error and no leak report ("detected memory
# leaks"), the failed tests run once more without the leak check, whose tracer is what failed
# (every other check of ASan and UBSan stays on); any other failure, or one that fails again,
# fails the run.
if ! (cd build-asan && ctest --output-on-failure -j "$(nproc)" --timeout 1200); then
  log=build-asan/Testing/Temporary/LastTest.log
  grep -q "LeakSanitizer has encountered a fatal error" "$log" || exit 1
  if grep -q "detected memory leaks" "$log"; then exit 1; fi
  echo "== LeakSanitizer's tracer crashed at an exit (above): the failed tests once more, without the leak check =="
  (cd build-asan && ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" ctest --rerun-failed --output-on-failure --timeout 1200)
fi
