#!/usr/bin/env python3
"""Writes the benchmark scene twice, for prismtext (scenes/benchmark.sff) and for POV-Ray 3.7
(tests/bench/benchmark.pov): a wall of 24 lines of DejaVu Sans text (> 2,000 glyphs) standing in
front of a back wall, one point light with shadows, purely diffuse surfaces (no reflection or
refraction rays), so both programs trace the same rays: one camera ray per pixel and one shadow
ray per hit.

Frames: the SFF scene is right-handed (camera on +z looking toward -z); POV-Ray is left-handed
(+z into the screen), so every z is negated in the .pov file. Text: SFF extrudes each glyph from
z = 0 to z = -DEPTH; POV-Ray's text object from z = 0 to z = +DEPTH, which is the same solid
after the flip.

Usage: python3 tests/bench/gen_benchmark.py   (from the project root)
"""
import math
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LINES = 24
COLS = 110
LINE_GAP = 1.25
DEPTH = 0.3
WALL_Z = -1.0
WIDTH, HEIGHT = 1920, 1080

WORDS = (
    "The quick brown fox jumps over the lazy dog. Pack my box with five dozen liquor jugs! "
    "Sphinx of black quartz, judge my vow; how vexingly quick daft zebras jump 0123456789. "
    "Prisms: a planar figure extruded along a vector (Kajiya 1983) - text as a primitive. "
)


def lines():
    out = []
    text = WORDS * 40
    pos = 0
    for i in range(LINES):
        line = text[pos:pos + COLS].strip()
        out.append(line)
        pos += COLS + 7 * i % 13
    return out


def main():
    ls = lines()
    glyphs = sum(len(l.replace(" ", "")) for l in ls)
    # DejaVu Sans averages about 0.52 em per character of this text: the block is about 57 x 30 em.
    block_w = COLS * 0.52
    block_h = LINES * LINE_GAP
    cx, cy = block_w / 2, -block_h / 2 + 1.0
    eye = (cx - 1.0, cy + 6.0, 56.0)
    look = (cx, cy, 0.0)
    half_h = 29.5
    half_v = math.degrees(math.atan(math.tan(math.radians(half_h)) * HEIGHT / WIDTH))
    light = (cx - 18.0, cy + 22.0, 60.0)

    sff = []
    sff.append("View")
    sff.append("%g %g %g - Eye point" % eye)
    sff.append("%g %g %g - Look point" % look)
    sff.append("0 1 0 - Up vector")
    sff.append("%g %.6f - Half view angles (square pixels at %dx%d)" % (half_h, half_v, WIDTH, HEIGHT))
    sff.append("Colors")
    sff.append("0.3 0.4 0.55 - Background")
    sff.append("0.2 0.2 0.2 - Ambient")
    sff.append("Lights")
    sff.append("1 %g %g %g -1 -1 -1 - Point light, no fall-off (as POV-Ray's default)" % light)
    sff.append("")
    sff.append("Surfaces")
    sff.append("1 0.85 0.82 0.75 0.8 0.8 0.8 0 0 0 1 0 0 0 0 - 1 wall, diffuse")
    sff.append("1 0.15 0.3 0.8 0.8 0.8 0.8 0 0 0 1 0 0 0 0 - 2 text, diffuse")
    sff.append("")
    sff.append("Objects")
    sff.append("5 1 1.0 %g %g %g 200 200 1 - Back wall" % (cx, cy, WALL_Z))
    sff.append("4 1 2 3 4")
    sff.append("")
    sff.append("1 1 0")
    sff.append("-1 1 0")
    sff.append("-1 -1 0")
    sff.append("1 -1 0")
    sff.append("")
    sff.append("7 2 1 -")
    sff.append("ORIENTATION 1 0 0 0 1 0 0 0 -1")
    sff.append("SCALE 1 1 %g" % DEPTH)
    sff.append("SPACING 0")
    sff.append("FONT DejaVuSans.ppf")
    sff.append("ENCODING ascii.ppe")
    for i, l in enumerate(ls):
        sff.append('AT 0 %g 0 "%s"' % (-i * LINE_GAP, l))
    sff.append("")
    sff.append("")
    sff.append("End")
    sff.append("Benchmark: %d lines, %d glyphs of DejaVu Sans, written by tests/bench/gen_benchmark.py" % (LINES, glyphs))
    sff.append("(which also writes the POV-Ray twin, tests/bench/benchmark.pov). Render as in the benchmark:")
    sff.append("  prismtext render scenes/benchmark.sff -o bench.png --width %d --height %d --aa 0" % (WIDTH, HEIGHT))
    with open(os.path.join(ROOT, "scenes", "benchmark.sff"), "w") as f:
        f.write("\n".join(sff) + "\n")

    z = lambda v: (v[0], v[1], -v[2])
    pov = []
    pov.append("// POV-Ray 3.7 twin of scenes/benchmark.sff, written by tests/bench/gen_benchmark.py.")
    pov.append("// z is negated (POV-Ray is left-handed). Render: povray +W%d +H%d -A +WT1 benchmark.pov" % (WIDTH, HEIGHT))
    pov.append("#version 3.7;")
    pov.append("#ifndef (FontFile) #declare FontFile = \"DejaVuSans.ttf\"; #end")
    pov.append("global_settings { assumed_gamma 1.0 max_trace_level 1 }")
    pov.append("camera { perspective location <%g, %g, %g> look_at <%g, %g, %g>" % (z(eye) + z(look)))
    pov.append("  right x*%d/%d up y angle %g }" % (WIDTH, HEIGHT, 2 * half_h))
    pov.append("background { rgb <0.3, 0.4, 0.55> }")
    pov.append("light_source { <%g, %g, %g> color rgb 1 }" % z(light))
    pov.append("polygon { 5, <-200,-200,0>, <200,-200,0>, <200,200,0>, <-200,200,0>, <-200,-200,0>")
    pov.append("  translate <%g, %g, %g>" % (cx, cy, -WALL_Z))
    pov.append("  pigment { rgb <0.85, 0.82, 0.75> } finish { ambient 0.2 diffuse 0.8 } }")
    pov.append("#declare TextFinish = finish { ambient 0.2 diffuse 0.8 }")
    for i, l in enumerate(ls):
        s = l.replace("\\", "\\\\").replace('"', '\\"')
        pov.append('text { ttf FontFile "%s" %g, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, %g, 0> }'
                   % (s, DEPTH, -i * LINE_GAP))
    with open(os.path.join(ROOT, "tests", "bench", "benchmark.pov"), "w") as f:
        f.write("\n".join(pov) + "\n")
    print("wrote scenes/benchmark.sff and tests/bench/benchmark.pov: %d glyphs" % glyphs)


if __name__ == "__main__":
    main()
