#!/bin/sh
# Speed of prismtext against POV-Ray 3.7 on the benchmark scene (2,165 glyphs of DejaVu Sans,
# one point light with shadows, no anti-aliasing, the font's own advances as POV-Ray sets them), at the same
# resolution, in the same run:
#   - prismtext on 1 thread and on all threads,
#   - POV-Ray with its `text` object (the same TrueType font), one thread (+WT1).
# Reports wall time, CPU time and peak memory (max RSS) of each, and rays/s of prismtext.
#
# Usage (from the project root): tests/bench/povray_compare.sh [WIDTH HEIGHT]
# Needs: cargo, povray (apt-get install povray), /usr/bin/time, python3, and fonts/DejaVuSans.ppf
# (or PRISMTEXT_DATA pointing at a directory with fonts/DejaVuSans.ppf).
set -eu
W=${1:-1920}
H=${2:-1080}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
TTF=${DEJAVU_TTF:-/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf}
OUT=${OUT:-$(mktemp -d)}
cd "$ROOT"
python3 tests/bench/gen_benchmark.py >/dev/null
cargo build --release -q -p prismtext
BIN=${CARGO_TARGET_DIR:-target}/release/prismtext
command -v povray >/dev/null || { echo "povray not found (apt-get install povray)"; exit 2; }
[ -f "$TTF" ] || { echo "$TTF not found (set DEJAVU_TTF)"; exit 2; }

echo "benchmark: scenes/benchmark.sff vs tests/bench/benchmark.pov at ${W}x${H}, no AA, shadows on"
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
"$BIN" render scenes/benchmark.sff -o "$OUT/prismtext.png" --width "$W" --height "$H" --aa 0 --font-metrics \
    --threads 1 --quiet --stats 2>&1 | grep '^scene' || true

run() { # label, command...
    label=$1; shift
    /usr/bin/time -f "%e %U %S %M" -o "$OUT/time.txt" "$@" >"$OUT/out.txt" 2>&1 || {
        cat "$OUT/out.txt"; exit 1; }
    read -r wall user sys rss <"$OUT/time.txt"
    cpu=$(echo "$user $sys" | awk '{printf "%.2f", $1 + $2}')
    printf '%-24s wall %6.2f s  cpu %6.2f s  peak RSS %7.1f MiB\n' "$label" "$wall" "$cpu" \
        "$(echo "$rss" | awk '{print $1 / 1024}')"
    echo "$cpu" >"$OUT/cpu_$label"
}

run prismtext-1-thread "$BIN" render scenes/benchmark.sff -o "$OUT/prismtext.png" \
    --width "$W" --height "$H" --aa 0 --threads 1 --font-metrics
grep -o 'in .*thread' "$OUT/out.txt" | sed 's/^/    prismtext (1 thread):  /'
run prismtext-all-threads "$BIN" render scenes/benchmark.sff -o "$OUT/prismtext-mt.png" \
    --width "$W" --height "$H" --aa 0 --font-metrics
grep -o 'in .*threads\?' "$OUT/out.txt" | sed 's/^/    prismtext (all):       /'
cp tests/bench/benchmark.pov "$OUT/benchmark.pov"
run povray-1-thread povray +I"$OUT/benchmark.pov" +O"$OUT/povray.png" +W"$W" +H"$H" -A +WT1 \
    +L"$(dirname "$TTF")" -D -V
grep -E 'Trace Time|CPU-seconds' "$OUT/out.txt" | tail -2 | sed 's/^ */    povray: /'
p=$(cat "$OUT/cpu_prismtext-1-thread"); q=$(cat "$OUT/cpu_povray-1-thread")
echo "per-thread speed-up (process CPU time, POV-Ray / prismtext): $(echo "$q $p" | awk '{printf "%.2f", $1 / $2}')x"
cmp -s "$OUT/prismtext.png" "$OUT/prismtext-mt.png" && echo "1-thread and all-thread images: identical" \
    || echo "1-thread and all-thread images: DIFFER"
# Memory per glyph instance: the same scene with a single glyph, same font, same picture size.
awk '/^AT /{ if (!done) { print "AT 0 0 0 \"a\""; done = 1 }; next } { print }' scenes/benchmark.sff \
    >"$OUT/one_glyph.sff"
run prismtext-one-glyph "$BIN" render "$OUT/one_glyph.sff" -o "$OUT/one.png" --width "$W" --height "$H" \
    --aa 0 --threads 1 --font-metrics
full=$(awk '{print $4}' "$OUT/time.txt")
/usr/bin/time -f "%M" -o "$OUT/rss_full.txt" "$BIN" render scenes/benchmark.sff -o "$OUT/prismtext.png" \
    --width "$W" --height "$H" --aa 0 --threads 1 --quiet --font-metrics
echo "peak RSS per glyph instance (benchmark minus one-glyph scene, / 2164): $(awk -v a="$(cat "$OUT/rss_full.txt")" -v b="$full" 'BEGIN{printf "%.0f", (a - b) * 1024 / 2164}') bytes"
echo "images in $OUT"
