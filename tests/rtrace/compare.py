#!/usr/bin/env python3
"""Pixel comparison for tests/rtrace/compare.sh (Python 3 standard library only).

Subcommands:
  header                          print the table's header
  diff NAME MODE RT.ppm PT.ppm    compare two binary P6 PPMs, print the entry's row(s)
       [--dev "KIND:x0,y0,x1,y1 ..."]  documented deviations: rectangles excluded from the
                                  goal, in pixels of a 320x240 picture (scaled to the real
                                  size), x0,y0 inclusive, x1,y1 exclusive; KIND names the
                                  artefact measure (below)
       [--ref-i1 RT_I1.ppm]       RTrace's picture rendered with I1 (needed by `acne`)
       [--background R,G,B]       the scene's background colour, 0..1 (needed by `sky`)
       [--strict]                 the entry's verdict is FAIL when a deviation does not hold
       [--keep DIR] [--png]       write NAME.rtrace.ppm, NAME.prismtext.ppm, NAME.diff.ppm
                                  (and .png copies with --png) into DIR
  error NAME MODE MESSAGE         print an ERROR row
  png IN.ppm OUT.png              convert a PPM to PNG (to look at a picture)

Modes: `exact` compares pixels; `block4` compares the means of 4x4-pixel blocks (each pixel
counts with its block's difference), for scenes whose random samples legitimately differ.
A difference is the largest channel difference, in 1/255 units. Goal: at least 99.5% of the
pixels within 2/255 and none beyond 8/255.

Artefact measures of the deviation rectangles (each counted in RTrace's picture and in
prismtext's, inside the rectangle, and printed on the deviation rows):
  acne  RTrace's invalid self-intersections (text walls shadowing or reflecting themselves).
        RTrace's own switch I1 ("avoids some problems with invalid self-intersections"; its
        manual: "Scenes with text objects should be traced with this parameter equal to 1")
        is the reference: RTrace's count is the pixels its default picture changes by more
        than 8/255 against its I1 picture, prismtext's count the pixels by which prismtext's
        picture differs from RTrace's I1 picture by more than 8/255 (in the entry's mode).
  lit   light RTrace lets through an occluder it skips (the inside of an open cone: RTrace
        takes cones as convex, so their own shadow rays skip them, 9.3): RTrace's count is the
        pixels where its picture is brighter than prismtext's by more than 8/255 in some
        channel, prismtext's the pixels where prismtext's is brighter than RTrace's: the
        artefact only ever adds light.
  dark  light RTrace takes away twice (its light cache counts a transparent occluder a second
        time in light modes 1 and 2, 5.6): the same with darker for brighter.
  sky   the background seen through a surface that should hide it (rays leaving a glass
        object through a face lying on the ground pass the ground, 9.7): pixels whose colour
        is s x Bg within 8/255 in every channel (any s, largest channel at least 24/255), not
        Bg itself and not next to a Bg pixel of either picture (a silhouette against the sky
        mixes Bg with a darker colour and is no artefact).
A deviation holds when RTrace's count is above 0 (else the rectangle hides nothing and must
go) and prismtext's count is at most 0.5% of the rectangle's pixels (the goal's own allowance
for pixels beyond 2/255) or one sample's footprint (4 pixels in exact mode: every corner ray
is shared by 4 pixels; 16 in block4 mode: a 4x4 block), whichever is larger: it admits the
odd corner ray that is a tie for both programs (a checker cell edge on x = 0, a ray grazing
a wall's edge). A deviation without a KIND has no measure and never
holds. Without --strict a failing deviation is only reported on its row.

Exit status of `diff`: 0 when the comparison ran (whatever the result), 2 when it could not
(unreadable picture, different sizes); 1 on bad usage.
"""

import os
import struct
import sys
import zlib

GOAL_WITHIN2 = 99.5  # percent of pixels within 2/255
REF_W, REF_H = 320, 240  # deviation rectangles are written for this size

COLUMNS = "{:<22} {:<7} {:>7} {:>9} {:>9} {:>5}  {}"


def read_ppm(path):
    """(width, height, bytes) of a binary P6 PPM with maxval 255 (comments allowed)."""
    with open(path, "rb") as f:
        data = f.read()
    fields = []
    pos = 0
    while len(fields) < 4:
        while pos < len(data) and data[pos : pos + 1].isspace():
            pos += 1
        if pos < len(data) and data[pos : pos + 1] == b"#":
            while pos < len(data) and data[pos : pos + 1] not in (b"\n", b"\r"):
                pos += 1
            continue
        start = pos
        while pos < len(data) and not data[pos : pos + 1].isspace():
            pos += 1
        if start == pos:
            raise ValueError(f"{path}: truncated PPM header")
        fields.append(data[start:pos])
    pos += 1  # the single white space after maxval
    if fields[0] != b"P6":
        raise ValueError(f"{path}: not a binary PPM (P6), starts with {fields[0][:8]!r}")
    w, h, maxval = int(fields[1]), int(fields[2]), int(fields[3])
    if maxval != 255:
        raise ValueError(f"{path}: maxval {maxval}, expected 255")
    pixels = data[pos : pos + 3 * w * h]
    if len(pixels) != 3 * w * h:
        raise ValueError(f"{path}: {len(pixels)} pixel bytes, expected {3 * w * h}")
    return w, h, pixels


def write_ppm(path, w, h, pixels):
    with open(path, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (w, h))
        f.write(bytes(pixels))


def write_png(path, w, h, pixels):
    """A minimal RGB8 PNG (no filtering), enough to look at a picture."""
    raw = bytearray()
    row = 3 * w
    for y in range(h):
        raw.append(0)
        raw += pixels[y * row : (y + 1) * row]

    def chunk(kind, body):
        c = struct.pack(">I", len(body)) + kind + body
        return c + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(bytes(raw), 6))
    png += chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


KINDS = ("acne", "sky", "lit", "dark")
ARTEFACT_TOL = 8  # a pixel is changed beyond 8/255 (the goal's threshold)
OWN_BOUND = 0.005  # prismtext's artefact count may be at most 0.5% of a rectangle's pixels
# ... or one sample's footprint: a corner ray is shared by 4 pixels (RTrace's p0 and prismtext's
# default both average the 4 corner rays of a pixel), a block4 difference spans a 4x4 block.
FOOTPRINT = {"exact": 4, "block4": 16}
SKY_MIN = 24  # a sky-tinted pixel has a channel of at least 24/255 (darker ones have no hue)


def parse_rects(text, w, h):
    """Deviation rectangles (kind, x0, y0, x1, y1), scaled from 320x240 to w x h."""
    rects = []
    for item in text.split():
        kind = ""
        if ":" in item:
            kind, item = item.split(":", 1)
            if kind not in KINDS:
                raise ValueError(f"unknown deviation kind {kind!r} (want one of {KINDS})")
        parts = item.split(",")
        if len(parts) != 4:
            raise ValueError(f"bad deviation rectangle {item!r} (want x0,y0,x1,y1)")
        x0, y0, x1, y1 = (float(p) for p in parts)
        sx, sy = w / REF_W, h / REF_H
        rects.append(
            (
                kind,
                max(0, int(x0 * sx)),
                max(0, int(y0 * sy)),
                min(w, int(round(x1 * sx))),
                min(h, int(round(y1 * sy))),
            )
        )
    return rects


def pixel_diffs(w, h, a, b):
    """Largest channel difference of every pixel."""
    return [
        max(abs(a[i] - b[i]), abs(a[i + 1] - b[i + 1]), abs(a[i + 2] - b[i + 2]))
        for i in range(0, 3 * w * h, 3)
    ]


def block_diffs(w, h, a, b, n=4):
    """Every pixel gets the largest channel difference of its n x n block's means."""
    out = [0.0] * (w * h)
    for by in range(0, h, n):
        for bx in range(0, w, n):
            sa = [0, 0, 0]
            sb = [0, 0, 0]
            idx = []
            for y in range(by, min(by + n, h)):
                for x in range(bx, min(bx + n, w)):
                    p = y * w + x
                    idx.append(p)
                    i = 3 * p
                    sa[0] += a[i]
                    sa[1] += a[i + 1]
                    sa[2] += a[i + 2]
                    sb[0] += b[i]
                    sb[1] += b[i + 1]
                    sb[2] += b[i + 2]
            k = len(idx)
            d = max(abs(sa[c] - sb[c]) for c in range(3)) / k
            for p in idx:
                out[p] = d
    return out


def rect_pixels(rect):
    _, x0, y0, x1, y1 = rect
    return [(x, y) for y in range(y0, y1) for x in range(x0, x1)]


def acne_counts(w, rect, diffs_rt, diffs_pt):
    """(RTrace, prismtext) pixels of the rectangle beyond 8/255 from RTrace's I1 picture."""
    pix = [y * w + x for x, y in rect_pixels(rect)]
    return (sum(1 for p in pix if diffs_rt[p] > ARTEFACT_TOL),
            sum(1 for p in pix if diffs_pt[p] > ARTEFACT_TOL))


def signed_counts(w, h, rect, a, b, mode, sign):
    """(RTrace, prismtext) pixels of the rectangle where RTrace's picture is brighter (sign
    +1) or darker (sign -1) than prismtext's in some channel by more than 8/255, and where
    prismtext's is, the other way round (block4: 4x4-block means)."""
    n = 1 if mode == "exact" else 4
    c_rt = c_pt = 0
    for x, y in rect_pixels(rect):
        bx, by = x - x % n, y - y % n
        sa = [0, 0, 0]
        sb = [0, 0, 0]
        k = 0
        for yy in range(by, min(by + n, h)):
            for xx in range(bx, min(bx + n, w)):
                i = 3 * (yy * w + xx)
                for c in range(3):
                    sa[c] += a[i + c]
                    sb[c] += b[i + c]
                k += 1
        d = [sign * (sa[c] - sb[c]) / k for c in range(3)]
        if max(d) > ARTEFACT_TOL:
            c_rt += 1
        if -min(d) > ARTEFACT_TOL:
            c_pt += 1
    return c_rt, c_pt


def sky_counts(w, h, rect, pictures, bg):
    """(RTrace, prismtext) sky-tinted pixels of the rectangle (see the module's notes)."""

    def is_bg(px, p):
        return all(abs(px[3 * p + c] - bg[c]) <= ARTEFACT_TOL for c in range(3))

    near_bg = bytearray(w * h)
    for px in pictures:
        for p in range(w * h):
            if is_bg(px, p):
                x, y = p % w, p // w
                for yy in range(max(0, y - 1), min(h, y + 2)):
                    for xx in range(max(0, x - 1), min(w, x + 2)):
                        near_bg[yy * w + xx] = 1
    bb = sum(c * c for c in bg)
    out = []
    for px in pictures:
        n = 0
        for x, y in rect_pixels(rect):
            p = y * w + x
            v = px[3 * p : 3 * p + 3]
            if near_bg[p] or max(v) < SKY_MIN or bb == 0:
                continue
            s = sum(v[c] * bg[c] for c in range(3)) / bb
            if all(abs(v[c] - s * bg[c]) <= ARTEFACT_TOL for c in range(3)):
                n += 1
        out.append(n)
    return tuple(out)


def fmt_pct(count, total):
    if total == 0:
        return "-"
    return f"{100.0 * count / total:.3f}"


def row(name, mode, diffs, members, goal, verdict_override=None):
    total = len(members)
    over2 = sum(1 for p in members if diffs[p] > 2)
    over8 = sum(1 for p in members if diffs[p] > 8)
    worst = max((diffs[p] for p in members), default=0)
    worst_s = f"{worst:.0f}" if float(worst).is_integer() else f"{worst:.1f}"
    if isinstance(goal, str):
        verdict = goal
    elif goal:
        ok = total > 0 and 100.0 * (total - over2) / total >= GOAL_WITHIN2 and over8 == 0
        verdict = "PASS" if ok else "FAIL"
        if verdict_override:
            verdict = verdict_override
    else:
        verdict = "(documented deviations, not in the goal)"
    print(COLUMNS.format(name, mode, total, fmt_pct(over2, total), fmt_pct(over8, total),
                         worst_s, verdict))


def cmd_diff(args):
    dev = ""
    keep = None
    png = False
    ref_i1 = None
    background = None
    strict = False
    pos = []
    i = 0
    while i < len(args):
        if args[i] == "--dev":
            dev = args[i + 1]
            i += 2
        elif args[i] == "--ref-i1":
            ref_i1 = args[i + 1]
            i += 2
        elif args[i] == "--background":
            background = args[i + 1]
            i += 2
        elif args[i] == "--strict":
            strict = True
            i += 1
        elif args[i] == "--keep":
            keep = args[i + 1]
            i += 2
        elif args[i] == "--png":
            png = True
            i += 1
        else:
            pos.append(args[i])
            i += 1
    if len(pos) != 4:
        print("usage: compare.py diff NAME MODE RT.ppm PT.ppm [--dev R] [--keep DIR] [--png]",
              file=sys.stderr)
        return 1
    name, mode, rt_path, pt_path = pos
    try:
        w, h, a = read_ppm(rt_path)
        w2, h2, b = read_ppm(pt_path)
        if (w, h) != (w2, h2):
            raise ValueError(f"sizes differ: RTrace {w}x{h}, prismtext {w2}x{h2}")
        rects = parse_rects(dev, w, h)
        if mode not in ("exact", "block4"):
            raise ValueError(f"unknown mode {mode!r}")
        ref = None
        if any(r[0] == "acne" for r in rects):
            if not ref_i1:
                raise ValueError("an acne deviation needs RTrace's I1 picture (--ref-i1)")
            w3, h3, ref = read_ppm(ref_i1)
            if (w3, h3) != (w, h):
                raise ValueError(f"sizes differ: RTrace I1 {w3}x{h3}, RTrace {w}x{h}")
        bg = None
        if any(r[0] == "sky" for r in rects):
            if not background:
                raise ValueError("a sky deviation needs the background colour (--background)")
            bg = [min(255, int(256 * float(v) + 0.5)) for v in background.split(",")]
            if len(bg) != 3:
                raise ValueError(f"bad background colour {background!r}")
    except (OSError, ValueError) as e:
        print_error(name, mode, str(e))
        return 2
    measure = pixel_diffs if mode == "exact" else block_diffs
    diffs = measure(w, h, a, b)
    excluded = bytearray(w * h)
    for _, x0, y0, x1, y1 in rects:
        for y in range(y0, y1):
            for x in range(x0, x1):
                excluded[y * w + x] = 1
    inside = [p for p in range(w * h) if not excluded[p]]
    # The artefact measure of every rectangle, and whether the deviation holds.
    notes = []
    broken = []
    if ref is not None:
        d_rt, d_pt = measure(w, h, a, ref), measure(w, h, b, ref)
    for k, rect in enumerate(rects):
        kind, x0, y0, x1, y1 = rect
        npix = (x1 - x0) * (y1 - y0)
        label = f"#{k + 1} {kind or '(no kind)'} {x0},{y0},{x1},{y1}"
        if kind == "acne":
            c_rt, c_pt = acne_counts(w, rect, d_rt, d_pt)
            what = "pixels off RTrace-I1"
        elif kind == "sky":
            c_rt, c_pt = sky_counts(w, h, rect, (a, b), bg)
            what = "sky-tinted"
        elif kind == "lit":
            c_rt, c_pt = signed_counts(w, h, rect, a, b, mode, 1)
            what = "pixels brighter than the other picture's"
        elif kind == "dark":
            c_rt, c_pt = signed_counts(w, h, rect, a, b, mode, -1)
            what = "pixels darker than the other picture's"
        else:
            notes.append(f"{label}: no artefact measure")
            broken.append(f"#{k + 1}")
            continue
        bound = max(int(OWN_BOUND * npix), FOOTPRINT[mode])
        why = []
        if c_rt == 0:
            why.append("RTrace shows no artefact: the rectangle must go")
        if c_pt > bound:
            why.append(f"prismtext's count is above {bound}")
        notes.append(f"{label} ({npix} px): RTrace {c_rt} {what}, prismtext {c_pt}"
                     f" (bound {bound}){': ' + '; '.join(why) if why else ''}")
        if why:
            broken.append(f"#{k + 1}")
    override = None
    if broken and strict:
        override = "FAIL (deviations not holding: " + ", ".join(broken) + ")"
    row(name, mode, diffs, inside, True, override)
    if rects:
        if broken:
            dev_verdict = "(documented deviations; NOT HOLDING: " + ", ".join(broken) + ")"
        else:
            dev_verdict = "(documented deviations, not in the goal; all hold)"
        row("  " + name + " dev", mode, diffs, [p for p in range(w * h) if excluded[p]],
            dev_verdict)
        for note in notes:
            print("    " + note)
    if keep:
        os.makedirs(keep, exist_ok=True)
        img = bytearray(3 * w * h)
        for p in range(w * h):
            v = min(255, int(diffs[p] * 8))
            if excluded[p]:
                img[3 * p : 3 * p + 3] = bytes((v // 2, v // 2, min(255, v + 60)))
            elif diffs[p] > 8:
                img[3 * p : 3 * p + 3] = bytes((255, v // 4, v // 4))
            else:
                img[3 * p : 3 * p + 3] = bytes((v, v, v))
        pictures = (("rtrace", a), ("prismtext", b), ("diff", img))
        if ref is not None:
            pictures += (("rtrace-i1", ref),)
        for label, pix in pictures:
            write_ppm(os.path.join(keep, f"{name}.{label}.ppm"), w, h, pix)
            if png:
                write_png(os.path.join(keep, f"{name}.{label}.png"), w, h, pix)
    return 0


def print_error(name, mode, message):
    msg = " ".join(message.split())
    if len(msg) > 300:
        msg = msg[:297] + "..."
    print(COLUMNS.format(name, mode, "-", "-", "-", "-", "ERROR: " + msg))


def main(argv):
    if not argv:
        print(__doc__, file=sys.stderr)
        return 1
    cmd, args = argv[0], argv[1:]
    if cmd == "header":
        print(COLUMNS.format("scene", "mode", "pixels", ">2/255 %", ">8/255 %", "max", "goal"))
        print(COLUMNS.format("-" * 22, "-" * 7, "-" * 7, "-" * 9, "-" * 9, "-" * 5, "-" * 4))
        return 0
    if cmd == "diff":
        return cmd_diff(args)
    if cmd == "error" and len(args) == 3:
        print_error(*args)
        return 0
    if cmd == "png" and len(args) == 2:
        try:
            w, h, pix = read_ppm(args[0])
        except (OSError, ValueError) as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
        write_png(args[1], w, h, pix)
        return 0
    print(__doc__, file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
