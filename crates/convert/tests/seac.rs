//! Type 1 `seac` accented characters are resolved: a small Type 1 font written here (eexec and
//! charstring encryption as in the Adobe Type 1 specification, chapters 6 and 7) holds A, acute
//! and Aacute = seac(A, acute, offset 150 100); the converted Aacute must be A's contour plus
//! acute's contour moved by the offset. No available font uses seac, hence the hand-made one.

use kurbo::Point;
use prismtext_convert::{convert, ConvertOptions};
use prismtext_ppf::Element;

fn num(out: &mut Vec<u8>, v: i32) {
    match v {
        -107..=107 => out.push((v + 139) as u8),
        108..=1131 => {
            let w = v - 108;
            out.extend([(w / 256 + 247) as u8, (w % 256) as u8]);
        }
        -1131..=-108 => {
            let w = -v - 108;
            out.extend([(w / 256 + 251) as u8, (w % 256) as u8]);
        }
        _ => {
            out.push(255);
            out.extend(v.to_be_bytes());
        }
    }
}

/// A charstring from numbers and operator codes (`Err(op)`; 12 x is written `Err(1200 + x)`).
fn charstring(items: &[Result<i32, u16>]) -> Vec<u8> {
    let mut out = Vec::new();
    for it in items {
        match *it {
            Ok(v) => num(&mut out, v),
            Err(op) if op >= 1200 => out.extend([12, (op - 1200) as u8]),
            Err(op) => out.push(op as u8),
        }
    }
    out
}

fn encrypt(plain: &[u8], mut r: u16) -> Vec<u8> {
    plain
        .iter()
        .map(|&p| {
            let c = p ^ (r >> 8) as u8;
            r = (u16::from(c).wrapping_add(r))
                .wrapping_mul(52845)
                .wrapping_add(22719);
            c
        })
        .collect()
}

const HSBW: u16 = 13;
const RMOVETO: u16 = 21;
const RLINETO: u16 = 5;
const CLOSEPATH: u16 = 9;
const ENDCHAR: u16 = 14;
const SEAC: u16 = 1206;

fn font() -> Vec<u8> {
    let glyphs: Vec<(&str, Vec<u8>)> = vec![
        (
            ".notdef",
            charstring(&[Ok(0), Ok(500), Err(HSBW), Err(ENDCHAR)]),
        ),
        (
            "A",
            charstring(&[
                Ok(0),
                Ok(600),
                Err(HSBW),
                Ok(100),
                Ok(0),
                Err(RMOVETO),
                Ok(200),
                Ok(400),
                Err(RLINETO),
                Ok(200),
                Ok(-400),
                Err(RLINETO),
                Err(CLOSEPATH),
                Err(ENDCHAR),
            ]),
        ),
        (
            "acute",
            charstring(&[
                Ok(0),
                Ok(300),
                Err(HSBW),
                Ok(100),
                Ok(500),
                Err(RMOVETO),
                Ok(100),
                Ok(0),
                Err(RLINETO),
                Ok(0),
                Ok(100),
                Err(RLINETO),
                Ok(-100),
                Ok(0),
                Err(RLINETO),
                Err(CLOSEPATH),
                Err(ENDCHAR),
            ]),
        ),
        (
            // asb adx ady bchar achar seac: A is code 65, acute 194 in StandardEncoding.
            "Aacute",
            charstring(&[
                Ok(0),
                Ok(600),
                Err(HSBW),
                Ok(0),
                Ok(150),
                Ok(100),
                Ok(65),
                Ok(194),
                Err(SEAC),
            ]),
        ),
    ];
    let mut private = Vec::new();
    private.extend_from_slice(
        b"dup /Private 8 dict dup begin\n/RD {string currentfile exch readstring pop} executeonly def\n\
          /ND {noaccess def} executeonly def\n/NP {noaccess put} executeonly def\n\
          /lenIV 4 def\n/BlueValues [] def\n/password 5839 def\n/MinFeature {16 16} def\n\
          /Subrs 0 array\nND\n",
    );
    private.extend_from_slice(
        format!("2 index /CharStrings {} dict dup begin\n", glyphs.len()).as_bytes(),
    );
    for (name, cs) in &glyphs {
        let mut plain = vec![0u8; 4];
        plain.extend(cs);
        let enc = encrypt(&plain, 4330);
        private.extend_from_slice(format!("/{name} {} RD ", enc.len()).as_bytes());
        private.extend(enc);
        private.extend_from_slice(b" ND\n");
    }
    private.extend_from_slice(
        b"end\nend\nreadonly put\nnoaccess put\ndup /FontName get exch definefont pop\n\
          mark currentfile closefile\n",
    );
    let mut plain = vec![0u8; 4];
    plain.extend(private);
    let encrypted = encrypt(&plain, 55665);
    let mut out = Vec::new();
    out.extend_from_slice(
        b"%!PS-AdobeFont-1.0: TestSeac 001\n11 dict begin\n\
          /FontInfo 2 dict dup begin /FamilyName (TestSeac) readonly def end readonly def\n\
          /FontName /TestSeac def\n/Encoding StandardEncoding def\n/PaintType 0 def\n\
          /FontType 1 def\n/FontMatrix [0.001 0 0 0.001 0 0] readonly def\n\
          /FontBBox {0 0 1000 1000} readonly def\ncurrentdict end\ncurrentfile eexec\n",
    );
    for (i, b) in encrypted.iter().enumerate() {
        out.extend_from_slice(format!("{b:02x}").as_bytes());
        if i % 32 == 31 {
            out.push(b'\n');
        }
    }
    out.push(b'\n');
    for _ in 0..8 {
        out.extend_from_slice(&[b'0'; 64]);
        out.push(b'\n');
    }
    out.extend_from_slice(b"cleartomark\n");
    out
}

fn starts(c: &prismtext_ppf::Contour) -> Vec<Point> {
    c.elements
        .iter()
        .map(|e| match e {
            Element::Line { start } => *start,
            Element::Cubic { .. } => panic!("only lines here"),
        })
        .collect()
}

#[test]
fn seac_accents_are_composed() {
    let c = convert(&font(), &ConvertOptions::default()).unwrap();
    assert_eq!(c.report.format, "Type 1");
    assert!(c.report.skipped.is_empty(), "{:?}", c.report.skipped);
    let a = c.font.glyph("A").unwrap();
    let acute = c.font.glyph("acute").unwrap();
    let composed = c.font.glyph("Aacute").unwrap();
    assert_eq!(
        starts(&a.contours[0]),
        [
            Point::new(0.1, 0.0),
            Point::new(0.3, 0.4),
            Point::new(0.5, 0.0)
        ]
    );
    assert_eq!(composed.contours.len(), 2);
    assert_eq!(starts(&composed.contours[0]), starts(&a.contours[0]));
    let moved: Vec<Point> = starts(&acute.contours[0])
        .into_iter()
        .map(|p| Point::new(p.x + 0.15, p.y + 0.1))
        .collect();
    let got = starts(&composed.contours[1]);
    for (g, m) in got.iter().zip(&moved) {
        assert!((*g - *m).hypot() < 1e-12, "{got:?} vs {moved:?}");
    }
    assert_eq!(composed.advance, Some(0.6));
}
