#!/bin/sh
# Regenerates every converted font in fonts/ and every encoding in encodings/ from Debian's
# font packages, with the project's own converter:
#
#   apt-get install -y fonts-dejavu-core fonts-urw-base35 fonts-freefont-otf
#   sh fonts/regenerate.sh
#
# Each font is a subset (see the --unicodes lists) to keep fonts/ small (< 10 MB); drop the
# --unicodes option to convert a whole font. The license texts beside the fonts are copied by
# hand (they do not change): see fonts/README.md.
set -eu
cd "$(dirname "$0")/.."
P="cargo run --release -q -p prismtext --"
cargo build --release -q -p prismtext

DJ=/usr/share/fonts/truetype/dejavu
URW=/usr/share/fonts/type1/urw-base35
FF=/usr/share/fonts/opentype/freefont

# The default text font: Latin, Greek, Cyrillic, punctuation, currency, letterlike symbols,
# arrows, mathematical operators, geometric shapes, miscellaneous symbols, ligatures.
SANS=U+0020-007E,U+00A0-024F,U+02B0-02FF,U+0370-03FF,U+0400-04FF,U+1E00-1EFF,U+2000-206F
SANS=$SANS,U+20A0-20CF,U+2100-214F,U+2190-21FF,U+2200-22FF,U+25A0-25FF,U+2600-26FF,U+FB00-FB06
# Western European text: Latin-1, Latin Extended-A, Greek letters, typographic punctuation.
LATIN=U+0020-007E,U+00A0-017F,U+0192,U+02C6-02DD,U+0391-03C9,U+2013-2014,U+2018-201E
LATIN=$LATIN,U+2020-2022,U+2026,U+2030,U+2039-203A,U+20AC,U+2122,U+2212,U+FB01-FB02

$P convert $DJ/DejaVuSans.ttf --unicodes $SANS -o fonts/DejaVuSans.ppf
$P convert $DJ/DejaVuSerif.ttf --unicodes $LATIN -o fonts/DejaVuSerif.ppf
$P convert $DJ/DejaVuSansMono.ttf --unicodes $LATIN -o fonts/DejaVuSansMono.ppf
# Type 1 originals (their .afm beside them supplies the kerning).
$P convert $URW/NimbusRoman-Regular.t1 --unicodes $LATIN -o fonts/NimbusRoman-Regular.ppf
$P convert $URW/D050000L.t1 -o fonts/D050000L.ppf
$P convert $URW/StandardSymbolsPS.t1 -o fonts/StandardSymbolsPS.ppf
# Music: FreeSerif's Musical Symbols block; the G clef under the paper's name /Clave_sol/.
$P convert $FF/FreeSerif.otf --unicodes U+1D100-1D1FF --rename g_clef=Clave_sol \
    -o fonts/Musica.ppf

# Encodings. ascii, standard and isolatin1 are fixed name tables; latin1, cp1252 and unicode
# take their names from the default font.
$P encoding ascii -o encodings/ascii.ppe
$P encoding standard -o encodings/standard.ppe
$P encoding isolatin1 -o encodings/isolatin1.ppe
$P encoding latin1 --font fonts/DejaVuSans.ppf -o encodings/latin1.ppe
$P encoding cp1252 --font fonts/DejaVuSans.ppf -o encodings/cp1252.ppe
$P encoding unicode --font fonts/DejaVuSans.ppf -o encodings/unicode.ppe
$P encoding builtin --font $URW/D050000L.t1 -o encodings/dingbats.ppe
$P encoding builtin --font $URW/StandardSymbolsPS.t1 -o encodings/symbol.ppe
$P encoding unicode --font fonts/Musica.ppf -o encodings/music.ppe
