#!/usr/bin/env bash
# Side-by-side comparison of prismtext with RTrace 8.4.2 on the corpus of tests/rtrace/corpus.txt.
#
# Usage (from anywhere): tests/rtrace/compare.sh [options]
#   --size WxH    picture size (default 320x240)
#   --only NAME   run one corpus entry
#   --list        list the corpus and exit
#   --corpus FILE another corpus file (default tests/rtrace/corpus.txt)
#   --keep DIR    write both pictures, a difference image (PPM) and both logs per entry into DIR
#   --png         with --keep: also write PNG copies of the three pictures
#   --require     fail (exit 1) when the comparison cannot run or an entry fails to render
#                 (CI passes it when ../shared exists)
#   --strict      also exit 1 when an entry misses the goal (or could not be compared)
#
# Needs: RTrace's source at ../shared/rtrace/src beside the repository (or
# $PRISMTEXT_SHARED/rtrace/src), python3, and a C compiler and make to build RTrace. Without them it prints
# `SKIPPED: <why>` and exits 0 (1 with --require). RTrace is built once in target/rtrace/src
# (rebuilt when its sources are newer). prismtext is $PRISMTEXT_BIN, by default
# target/release/prismtext (or $CARGO_TARGET_DIR/release/prismtext), built when missing.
set -u

ROOT=$(cd "$(dirname "$0")/../.." && pwd)
HERE=$ROOT/tests/rtrace
CORPUS=$HERE/corpus.txt
PY=$HERE/compare.py
TIMEOUT=${PRISMTEXT_COMPARE_TIMEOUT:-120}

SIZE=320x240
ONLY=
KEEP=
PNG=
LIST=0
REQUIRE=0
STRICT=0
while [ $# -gt 0 ]; do
    case $1 in
        --size) SIZE=${2:?--size needs WxH}; shift 2 ;;
        --only) ONLY=${2:?--only needs a name}; shift 2 ;;
        --keep) KEEP=${2:?--keep needs a folder}; shift 2 ;;
        --png) PNG=--png; shift ;;
        --list) LIST=1; shift ;;
        --corpus) CORPUS=${2:?--corpus needs a file}; shift 2 ;;
        --require) REQUIRE=1; shift ;;
        --strict) STRICT=1; shift ;;
        -h|--help) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) echo "compare.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    esac
done
[[ $SIZE =~ ^[0-9]+x[0-9]+$ ]] || { echo "compare.sh: bad --size '$SIZE' (want WxH)" >&2; exit 2; }
W=${SIZE%x*}
H=${SIZE#*x}
[ -n "$KEEP" ] && { mkdir -p "$KEEP" && KEEP=$(cd "$KEEP" && pwd) || exit 2; }

SHARED=${PRISMTEXT_SHARED:-$ROOT/../shared}
RT_SRC=$SHARED/rtrace/src
RT_FONTS=$SHARED/rtrace/fonts

# ---------------------------------------------------------------------------------------------
# The corpus: `name | scene | RTrace options | mode | deviations`, see corpus.txt.
NAMES=() SCENES=() OPTS=() MODES=() DEVS=()
trim() { local s=$1; s=${s#"${s%%[![:space:]]*}"}; s=${s%"${s##*[![:space:]]}"}; printf '%s' "$s"; }
while IFS= read -r line || [ -n "$line" ]; do
    line=${line%$'\r'}
    case $(trim "$line") in ''|'#'*) continue ;; esac
    line=${line%%#*}
    IFS='|' read -r f1 f2 f3 f4 f5 <<<"$line"
    name=$(trim "${f1:-}") scene=$(trim "${f2:-}") opts=$(trim "${f3:-}")
    mode=$(trim "${f4:-}") devs=$(trim "${f5:-}")
    [ "$opts" = - ] && opts=
    [ -n "$name" ] && [ -n "$scene" ] && [ -n "$mode" ] || {
        echo "compare.sh: corpus.txt: bad line: $line" >&2; exit 2; }
    if [ -n "$ONLY" ] && [ "$name" != "$ONLY" ]; then continue; fi
    NAMES+=("$name") SCENES+=("$scene") OPTS+=("$opts") MODES+=("$mode") DEVS+=("$devs")
done <"$CORPUS"
if [ -n "$ONLY" ] && [ ${#NAMES[@]} -eq 0 ]; then
    echo "compare.sh: no corpus entry named '$ONLY' (see --list)" >&2
    exit 2
fi

if [ $LIST = 1 ]; then
    printf '%-22s %-40s %-16s %-7s %s\n' name scene "RTrace options" mode deviations
    for i in "${!NAMES[@]}"; do
        d=$(wc -w <<<"${DEVS[$i]}")
        printf '%-22s %-40s %-16s %-7s %s\n' "${NAMES[$i]}" "${SCENES[$i]}" \
            "${OPTS[$i]:--}" "${MODES[$i]}" "$([ "$d" -gt 0 ] && echo "$d rectangle(s)" || echo -)"
    done
    exit 0
fi

skip() {
    echo "SKIPPED: $*"
    [ $REQUIRE = 1 ] && exit 1
    exit 0
}

# RTrace's option letters -> prismtext's long flags (the one table). Prints the flags, one per
# line; fails with a message for a letter without a prismtext equivalent.
prismtext_flags() {
    local tok letter value
    for tok in $1; do
        letter=${tok:0:1} value=${tok:1}
        case $letter$value in
            m0) echo --shading-model; echo phong ;;
            m1) echo --shading-model; echo strauss ;;
            t0) echo --no-textures ;;
            t1|t2) ;;  # prismtext applies textures (inline or in a Textures list) by default
            a0) echo --aa-mode; echo adaptive ;;
            a1) echo --aa-mode; echo semi ;;
            a2) echo --aa-mode; echo full ;;
            j0) ;;
            j1) echo --jitter ;;
            z0) ;;
            z1) echo --texture-normals ;;
            v0) ;;
            v1) echo --stereo; echo left ;;
            v2) echo --stereo; echo right ;;
            *)
                [ -n "$value" ] || { echo "RTrace option '$tok' has no value" >&2; return 1; }
                case $letter in
                    p) echo --aa; echo "$value" ;;
                    A) echo --aa-threshold; echo "$value" ;;
                    s) echo --shading-levels; echo "$value" ;;
                    S) echo --shading-threshold; echo "$value" ;;
                    l) echo --light-mode; echo "$value" ;;
                    n) echo --normal-mode; echo "$value" ;;
                    b) echo --back-faces; echo "$value" ;;
                    P) echo --aperture; echo "$value" ;;
                    F) echo --focal-distance; echo "$value" ;;
                    d) echo --ambient-levels; echo "$value" ;;
                    D) echo --ambient-rays; echo "$value" ;;
                    E) echo --eye-separation; echo "$value" ;;
                    *) echo "no prismtext flag for RTrace option '$tok'" >&2; return 1 ;;
                esac ;;
        esac
    done
}

# ---------------------------------------------------------------------------------------------
# Tools and RTrace.
command -v python3 >/dev/null || skip "python3 not found"
[ -d "$RT_SRC" ] || skip "no RTrace source at $RT_SRC (set PRISMTEXT_SHARED to the shared folder)"
RT_DIR=$ROOT/target/rtrace/src
RT_BIN=$RT_DIR/rtrace
if [ ! -x "$RT_BIN" ] || [ -n "$(find "$RT_SRC" -type f -newer "$RT_BIN" -print -quit)" ]; then
    command -v make >/dev/null || skip "make not found (needed to build RTrace)"
    MAKE_CC=()
    if command -v gcc >/dev/null; then :
    elif command -v cc >/dev/null; then MAKE_CC=(CC=cc LINK=cc)
    else skip "no C compiler (gcc or cc) to build RTrace"
    fi
    echo "building RTrace in ${RT_DIR#"$ROOT"/} ..."
    rm -rf "$RT_DIR" && mkdir -p "$RT_DIR" && cp -R "$RT_SRC"/. "$RT_DIR"/ && chmod -R u+w "$RT_DIR" ||
        skip "could not copy $RT_SRC to $RT_DIR"
    if ! (cd "$RT_DIR" && make -f Makefile.ALL ${MAKE_CC[@]+"${MAKE_CC[@]}"} CFLAGS="-O2 -std=gnu89 -w -fcommon" \
            CFLAGS2="-O -std=gnu89 -w -fcommon" LDFLAGS="") >"$ROOT/target/rtrace/build.log" 2>&1 ||
        [ ! -x "$RT_BIN" ]; then
        tail -5 "$ROOT/target/rtrace/build.log"
        skip "RTrace did not build (log: target/rtrace/build.log)"
    fi
fi

# prismtext.
TARGET=${CARGO_TARGET_DIR:-$ROOT/target}
case $TARGET in /*) ;; *) TARGET=$ROOT/$TARGET ;; esac
PT_BIN=${PRISMTEXT_BIN:-$TARGET/release/prismtext}
PT_PROBLEM=
if [ ! -x "$PT_BIN" ]; then
    if [ -n "${PRISMTEXT_BIN:-}" ]; then
        PT_PROBLEM="PRISMTEXT_BIN=$PT_BIN is not an executable"
    elif ! command -v cargo >/dev/null; then
        PT_PROBLEM="no prismtext binary at $PT_BIN and no cargo to build it"
    else
        echo "building prismtext (cargo build --release -p prismtext) ..."
        (cd "$ROOT" && cargo build --release -q -p prismtext) ||
            PT_PROBLEM="cargo build --release -p prismtext failed"
        [ -z "$PT_PROBLEM" ] && [ ! -x "$PT_BIN" ] && PT_PROBLEM="cargo built no binary at $PT_BIN"
    fi
fi

WORK=$(mktemp -d "${TMPDIR:-/tmp}/prismtext-rtrace.XXXXXX") || exit 2
trap 'rm -rf "$WORK"' EXIT

# Links into $2 every font/encoding a scene may name and the files its scene names.
link_inputs() {
    local scene=$1 dir=$2 sdir f tok
    sdir=$(dirname "$scene")
    # Lowest precedence first: later links replace earlier ones of the same name.
    for f in "$RT_FONTS"/*.ppf "$RT_FONTS"/*.ppe "$ROOT"/fonts/*.ppf "$ROOT"/encodings/*.ppe \
        "$sdir"/*.ppf "$sdir"/*.ppe; do
        [ -f "$f" ] && ln -sf "$f" "$dir/"
    done
    # Colour maps, image maps, polygon/patch/triangle files: any word of the scene naming a
    # file beside it.
    while IFS= read -r tok; do
        case $tok in */*|.|..|-) continue ;; esac
        [ -f "$sdir/$tok" ] && [ "$sdir/$tok" != "$scene" ] && ln -sf "$sdir/$tok" "$dir/$tok"
    done < <(grep -oE '[A-Za-z0-9_.+-]*[A-Za-z_][A-Za-z0-9_.+-]*' "$scene" | sort -u)
    ln -sf "$scene" "$dir/$(basename "$scene")"
}

# The first lines of a log, on one line.
brief() { grep -v '^[[:space:]]*$' "$1" 2>/dev/null | head -4 | tr '\n' ' '; }

# ---------------------------------------------------------------------------------------------
echo "RTrace 8.4.2 ($RT_BIN) against prismtext ($PT_BIN) at ${W}x${H}"
[ -n "$PT_PROBLEM" ] && echo "prismtext unavailable: $PT_PROBLEM"
python3 "$PY" header
ERRORS=0 FAILS=0 PASSES=0
START=$SECONDS
for i in "${!NAMES[@]}"; do
    name=${NAMES[$i]} scene=${SCENES[$i]} opts=${OPTS[$i]} mode=${MODES[$i]} devs=${DEVS[$i]}
    case $scene in
        shared:*) path=$SHARED/rtrace/${scene#shared:} ;;
        *) path=$ROOT/$scene ;;
    esac
    if [ ! -f "$path" ]; then
        python3 "$PY" error "$name" "$mode" "scene not found: $path"
        ERRORS=$((ERRORS + 1)); continue
    fi
    dir=$WORK/$name
    mkdir -p "$dir"
    link_inputs "$path" "$dir"
    base=$(basename "$path")
    flags=()
    if ! flagtext=$(prismtext_flags "$opts" 2>"$dir/flags.err"); then
        python3 "$PY" error "$name" "$mode" "$(cat "$dir/flags.err")"
        ERRORS=$((ERRORS + 1)); continue
    fi
    while IFS= read -r f; do [ -n "$f" ] && flags+=("$f"); done <<<"$flagtext"

    # Both renders at once (2 cores): RTrace in the background, prismtext in the foreground.
    # shellcheck disable=SC2086 # RTrace's options are words
    (cd "$dir" && exec timeout "$TIMEOUT" "$RT_BIN" "w$W" "h$H" O1 V0 $opts "$base" rt.ppm) \
        >"$dir/rt.log" 2>&1 &
    rt_pid=$!
    pt_rc=0
    if [ -z "$PT_PROBLEM" ]; then
        (cd "$dir" && exec timeout "$TIMEOUT" "$PT_BIN" render "$base" --width "$W" --height "$H" \
            -o pt.ppm --quiet ${flags[@]+"${flags[@]}"}) >"$dir/pt.log" 2>&1 || pt_rc=$?
    fi
    rt_rc=0
    wait "$rt_pid" || rt_rc=$?
    if [ -n "$KEEP" ]; then
        cp "$dir/rt.log" "$KEEP/$name.rtrace.log" 2>/dev/null
        cp "$dir/pt.log" "$KEEP/$name.prismtext.log" 2>/dev/null
    fi

    problem=
    if [ $rt_rc -ne 0 ] || [ ! -s "$dir/rt.ppm" ]; then
        [ $rt_rc = 124 ] && problem="RTrace: timed out after ${TIMEOUT}s" ||
            problem="RTrace (exit $rt_rc, options: w$W h$H O1 V0${opts:+ $opts}): $(brief "$dir/rt.log")"
    fi
    if [ -n "$PT_PROBLEM" ]; then
        problem="${problem:+$problem; }prismtext: $PT_PROBLEM"
    elif [ $pt_rc -ne 0 ] || [ ! -s "$dir/pt.ppm" ]; then
        [ $pt_rc = 124 ] && p="timed out after ${TIMEOUT}s" ||
            p="(exit $pt_rc, flags: ${flags[*]:-none}): $(brief "$dir/pt.log")"
        problem="${problem:+$problem; }prismtext $p"
    fi
    if [ -n "$problem" ]; then
        python3 "$PY" error "$name" "$mode" "$problem"
        ERRORS=$((ERRORS + 1))
        if [ -n "$KEEP" ] && [ -s "$dir/rt.ppm" ]; then
            cp "$dir/rt.ppm" "$KEEP/$name.rtrace.ppm"
            [ -n "$PNG" ] && python3 "$PY" png "$dir/rt.ppm" "$KEEP/$name.rtrace.png"
        fi
        continue
    fi
    extra_args=()
    [ -n "$KEEP" ] && extra_args=(--keep "$KEEP" $PNG)
    [ $STRICT = 1 ] && extra_args+=(--strict)
    # Deviation measures: `acne` rectangles need RTrace's picture with I1 (its switch against
    # invalid self-intersections), `sky` rectangles the scene's background colour (the first
    # line after `Colors`).
    case " $devs" in
        *" acne:"*)
            # shellcheck disable=SC2086 # RTrace's options are words
            (cd "$dir" && exec timeout "$TIMEOUT" "$RT_BIN" "w$W" "h$H" O1 V0 $opts I1 "$base" \
                rt-i1.ppm) >"$dir/rt-i1.log" 2>&1
            extra_args+=(--ref-i1 "$dir/rt-i1.ppm") ;;
    esac
    case " $devs" in
        *" sky:"*)
            bg=$(awk 'f && NF { print $1 "," $2 "," $3; exit } /^Colors/ { f = 1 }' "$path")
            extra_args+=(--background "$bg") ;;
    esac
    out=$(python3 "$PY" diff "$name" "$mode" "$dir/rt.ppm" "$dir/pt.ppm" --dev "$devs" \
        ${extra_args[@]+"${extra_args[@]}"})
    rc=$?
    printf '%s\n' "$out"
    if [ $rc -ne 0 ]; then ERRORS=$((ERRORS + 1))
    elif head -1 <<<"$out" | grep -q 'PASS$'; then PASSES=$((PASSES + 1))
    else FAILS=$((FAILS + 1))
    fi
    rm -f "$dir"/*.ppm
done
echo
echo "${#NAMES[@]} entries: $PASSES pass, $FAILS miss the goal, $ERRORS error(s); $((SECONDS - START)) s"
echo "goal: >= 99.5% of pixels within 2/255 and none beyond 8/255 (block4: 4x4-block means);"
echo "documented deviations (rows ending in 'dev') are outside the goal"
[ -n "$KEEP" ] && echo "pictures in $KEEP"
status=0
[ $REQUIRE = 1 ] && [ $ERRORS -gt 0 ] && status=1
[ $STRICT = 1 ] && [ $((FAILS + ERRORS)) -gt 0 ] && status=1
exit $status
