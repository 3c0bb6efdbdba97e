#!/usr/bin/env bash
# The renderer on a GPU node, through EGL's device platform (issues 16, 34): `vibrobox bench
# render` (each backend the node has: the GPU's lines end in _egl), then a 4K movie of the densest
# cell (N = 21 299 in 20x20x60) with render.backend = "egl", timed, its peak memory and the GPU
# the log names (vendor, renderer, DRM node), and the GPU's picture held to llvmpipe's
# (tests/render/test_backends.py, GpuAgainstLlvmpipe). Fails unless a GPU drew: render.backend =
# "egl" never falls back to software. Prints lines for bench/RESULTS.md. Run from the repository
# root after scripts/build.sh; writes under $OUT or /tmp. Needs bash 3.2 or later; ffprobe counts
# the frames where it is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/vibrobox
out=${OUT:-/tmp}/vibrobox-gpu  # DURATION (seconds of movie, default 10) shortens a trial run
mkdir -p "$out"
if command -v nvidia-smi > /dev/null; then
  nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader
fi
echo "== vibrobox bench render"
"$bin" bench render | tee "$out/bench-render.txt"
if ! grep -q "^render.egl: .*; GPU$" "$out/bench-render.txt"; then
  echo "gpu.sh: no GPU through EGL (render.egl above says why); these timings are not a GPU's" >&2
  exit 1
fi
cat > "$out/dense4k.toml" << TOML
name = "dense4k"
[gas]
N = 21299
e = 0.9
[run]
collisions = 200000
[data]
trajectory = false
stats = false
[render]
backend = "egl"
[[movie]]
duration = ${DURATION:-10.0}
fps = 30
size = [3840, 2160]
camera = "oblique"
TOML
echo "== 4K movie of the densest cell, EGL"
start=$(date +%s.%N)
status=0
if [ -x /usr/bin/time ]; then
  /usr/bin/time -v "$bin" run "$out/dense4k.toml" --out "$out/dense4k" --force 2> "$out/dense4k.log" || status=$?
else
  "$bin" run "$out/dense4k.toml" --out "$out/dense4k" --force 2> "$out/dense4k.log" || status=$?
fi
end=$(date +%s.%N)
if [ "$status" -ne 0 ]; then
  tail -5 "$out/dense4k.log"
  exit 1
fi
line=$(grep "^vibrobox: rendering with " "$out/dense4k.log" || true)
echo "$line"
case "$line" in
  "vibrobox: rendering with EGL device "*"; GPU") ;;
  *) echo "gpu.sh: the movie was not drawn on a GPU's EGL device" >&2; exit 1 ;;
esac
# The GPU: "EGL device k of n [vendor, renderer, DRM node]".
echo "GPU: $(printf '%s\n' "$line" | sed -e 's/^vibrobox: rendering with EGL device [0-9]* of [0-9]* \[\(.*\)\] (.*/\1/')"
grep "Maximum resident set size" "$out/dense4k.log" || true
if command -v ffprobe > /dev/null; then
  frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 \
    "$out/dense4k/dense4k.mp4")
else
  frames=$(grep -o "wrote .*dense4k.mp4 ([0-9]* frames)" "$out/dense4k.log" | grep -o "[0-9]* frames" | cut -d' ' -f1)
fi
echo "movie.4k_N21299_egl: $frames frames in $(awk "BEGIN { print $end - $start }") s (simulation, rendering, encoding)"
ls -l "$out/dense4k/dense4k.mp4"
echo "== the GPU's picture against llvmpipe's"
(cd build/tests && VIBROBOX="$PWD/../vibrobox" SOURCE="$PWD/../.." /usr/bin/python3 ../../tests/render/test_backends.py -v \
  GpuAgainstLlvmpipe)
