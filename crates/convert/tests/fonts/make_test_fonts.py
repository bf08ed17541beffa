#!/usr/bin/env python3
"""Makes the small test fonts in this folder from Debian's font packages (fontTools needed:
`pip install fonttools`; packages fonts-dejavu-core, fonts-urw-base35). Run from this folder.
The outputs are committed, so the tests need neither Python nor font packages."""
import shutil
from fontTools import subset
from fontTools.ttLib import TTFont, newTable
from fontTools.ttLib.ttCollection import TTCollection
from fontTools.fontBuilder import FontBuilder
from fontTools.pens.ttGlyphPen import TTGlyphPen
from fontTools.ttLib.tables._g_l_y_f import GlyphCoordinates
from fontTools.ttLib.tables.TupleVariation import TupleVariation

DEJAVU = "/usr/share/fonts/truetype/dejavu/"
URW_OTF = "/usr/share/fonts/opentype/urw-base35/"
URW_T1 = "/usr/share/fonts/type1/urw-base35/"
LATIN = "U+0020-007E,U+00A0-00FF,U+0131,U+0152-0153,U+0160-0161,U+0178,U+017D-017E,U+0192," \
        "U+02C6,U+02DC,U+2013-2014,U+2018-201E,U+2020-2022,U+2026,U+2030,U+2039-203A,U+20AC,U+2122,U+2212"


def sub(src, dst, unicodes, extra=()):
    args = [src, f"--unicodes={unicodes}", f"--output-file={dst}", "--layout-features=kern",
            "--name-IDs=*", "--name-languages=*", "--notdef-outline", *extra]
    if "--no-glyph-names" not in extra:
        args.append("--glyph-names")
    subset.main(args)


# TrueType with composites, GPOS kern (class pairs) and a kern table, post format 2 names.
sub(DEJAVU + "DejaVuSans.ttf", "DejaVuSans-subset.ttf", LATIN, ["--legacy-kern"])
# The same without glyph names (post format 3): names must come from the AGL and uniXXXX.
sub(DEJAVU + "DejaVuSans.ttf", "DejaVuSans-noname.ttf", "U+0020-007E,U+00E9,U+2212,U+FB01",
    ["--no-glyph-names"])
# CFF OpenType with GPOS kerning.
sub(URW_OTF + "NimbusSans-Regular.otf", "NimbusSans-subset.otf", LATIN)
# A collection of two fonts.
sub(DEJAVU + "DejaVuSerif.ttf", "serif.tmp.ttf", "U+0020-007E")
sub(DEJAVU + "DejaVuSansMono.ttf", "mono.tmp.ttf", "U+0020-007E")
c = TTCollection()
c.fonts = [TTFont("serif.tmp.ttf"), TTFont("mono.tmp.ttf")]
c.save("DejaVu-pair.ttc")
# Type 1, with its AFM (kerning) - whole files, as URW ships them.
shutil.copy(URW_T1 + "NimbusSans-Regular.t1", ".")
shutil.copy(URW_T1 + "NimbusSans-Regular.afm", ".")
shutil.copy(URW_T1 + "D050000L.t1", ".")
shutil.copy(URW_T1 + "D050000L.afm", ".")

# A variable TrueType font made here: glyph "square" is the box (100,0)-(500,400) at wght=400
# and (100,0)-(800,400) at wght=700 (its right side moves by 300 units), advance 600 -> 900.
fb = FontBuilder(1000, isTTF=True)
fb.setupGlyphOrder([".notdef", "square"])
fb.setupCharacterMap({0x25A0: "square"})
pen = TTGlyphPen(None)
pen.moveTo((100, 0)); pen.lineTo((100, 400)); pen.lineTo((500, 400)); pen.lineTo((500, 0))
pen.closePath()
empty = TTGlyphPen(None).glyph()
fb.setupGlyf({".notdef": empty, "square": pen.glyph()})
fb.setupHorizontalMetrics({".notdef": (500, 0), "square": (600, 100)})
fb.setupHorizontalHeader(ascent=800, descent=-200)
fb.setupNameTable({"familyName": "Prismtext Var Test", "styleName": "Regular"})
fb.setupOS2(sTypoAscender=800, sTypoDescender=-200, usWinAscent=800, usWinDescent=200)
fb.setupPost()
axes = [("wght", 400, 400, 700, "Weight")]
instances = [dict(location=dict(wght=400), stylename="Regular"),
             dict(location=dict(wght=700), stylename="Bold")]
fb.setupFvar(axes, instances)
# gvar: points 2 and 3 (the right side) move +300 in x at wght=700; phantom point 1 (advance)
# moves +300 too.
deltas = [(0, 0), (0, 0), (300, 0), (300, 0), (0, 0), (300, 0), (0, 0), (0, 0)]
fb.setupGvar({"square": [TupleVariation({"wght": (0, 1.0, 1.0)}, deltas)]})
fb.save("VarSquare.ttf")

import os
os.remove("serif.tmp.ttf"); os.remove("mono.tmp.ttf")

# CFF2: the same Nimbus Sans subset with its CFF table converted to CFF2.
from fontTools.ttLib import TTFont
from fontTools.cffLib.CFFToCFF2 import convertCFFToCFF2
cff2 = TTFont("NimbusSans-subset.otf")
convertCFFToCFF2(cff2)
cff2.save("NimbusSans-subset-cff2.otf")
