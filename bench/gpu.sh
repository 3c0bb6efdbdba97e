#!/usr/bin/env bash
# The renderer on a GPU node, through EGL's device platform (issue 16): `vibrobox bench render`
# (each backend the node has), then a 4K movie of the densest cell (N = 21 299 in 20x20x60) with
# render.backend = "egl", timed, its peak memory and the backend the log names. Prints lines for
# bench/RESULTS.md. Run from the repository root after scripts/build.sh; writes under $OUT or /tmp.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/vibrobox
out=${OUT:-/tmp}/vibrobox-gpu  # DURATION (seconds of movie, default 10) shortens a trial run
mkdir -p "$out"
command -v nvidia-smi > /dev/null && nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader
echo "== vibrobox bench render"
"$bin" bench render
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
timer=(); [ -x /usr/bin/time ] && timer=(/usr/bin/time -v)
"${timer[@]}" "$bin" run "$out/dense4k.toml" --out "$out/dense4k" --force 2> "$out/dense4k.log" || {
  tail -5 "$out/dense4k.log"; exit 1; }
end=$(date +%s.%N)
grep "rendering with" "$out/dense4k.log"
grep "Maximum resident set size" "$out/dense4k.log" || true
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 \
  "$out/dense4k/dense4k.mp4")
echo "movie.4k_N21299_egl: $frames frames in $(awk "BEGIN { print $end - $start }") s (simulation, rendering, encoding)"
ls -l "$out/dense4k/dense4k.mp4"
