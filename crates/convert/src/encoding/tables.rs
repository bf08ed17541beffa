//! Fixed code tables: PostScript ISOLatin1Encoding (PLRM 3rd ed., appendix E) and the upper half
//! of Windows code page 1252. StandardEncoding comes from read-fonts.

/// ISOLatin1Encoding codes 0x90..=0xFF (below 0x90 it is StandardEncoding's 0x20..=0x7E with
/// `minus` at 0x2D). `None` = undefined.
#[rustfmt::skip]
pub(crate) const ISO_LATIN1_HIGH: [Option<&str>; 112] = [
    // 0x90
    Some("dotlessi"), Some("grave"), Some("acute"), Some("circumflex"), Some("tilde"),
    Some("macron"), Some("breve"), Some("dotaccent"), Some("dieresis"), None, Some("ring"),
    Some("cedilla"), None, Some("hungarumlaut"), Some("ogonek"), Some("caron"),
    // 0xA0
    Some("space"), Some("exclamdown"), Some("cent"), Some("sterling"), Some("currency"),
    Some("yen"), Some("brokenbar"), Some("section"), Some("dieresis"), Some("copyright"),
    Some("ordfeminine"), Some("guillemotleft"), Some("logicalnot"), Some("hyphen"),
    Some("registered"), Some("macron"),
    // 0xB0
    Some("degree"), Some("plusminus"), Some("twosuperior"), Some("threesuperior"),
    Some("acute"), Some("mu"), Some("paragraph"), Some("periodcentered"), Some("cedilla"),
    Some("onesuperior"), Some("ordmasculine"), Some("guillemotright"), Some("onequarter"),
    Some("onehalf"), Some("threequarters"), Some("questiondown"),
    // 0xC0
    Some("Agrave"), Some("Aacute"), Some("Acircumflex"), Some("Atilde"), Some("Adieresis"),
    Some("Aring"), Some("AE"), Some("Ccedilla"), Some("Egrave"), Some("Eacute"),
    Some("Ecircumflex"), Some("Edieresis"), Some("Igrave"), Some("Iacute"),
    Some("Icircumflex"), Some("Idieresis"),
    // 0xD0
    Some("Eth"), Some("Ntilde"), Some("Ograve"), Some("Oacute"), Some("Ocircumflex"),
    Some("Otilde"), Some("Odieresis"), Some("multiply"), Some("Oslash"), Some("Ugrave"),
    Some("Uacute"), Some("Ucircumflex"), Some("Udieresis"), Some("Yacute"), Some("Thorn"),
    Some("germandbls"),
    // 0xE0
    Some("agrave"), Some("aacute"), Some("acircumflex"), Some("atilde"), Some("adieresis"),
    Some("aring"), Some("ae"), Some("ccedilla"), Some("egrave"), Some("eacute"),
    Some("ecircumflex"), Some("edieresis"), Some("igrave"), Some("iacute"),
    Some("icircumflex"), Some("idieresis"),
    // 0xF0
    Some("eth"), Some("ntilde"), Some("ograve"), Some("oacute"), Some("ocircumflex"),
    Some("otilde"), Some("odieresis"), Some("divide"), Some("oslash"), Some("ugrave"),
    Some("uacute"), Some("ucircumflex"), Some("udieresis"), Some("yacute"), Some("thorn"),
    Some("ydieresis"),
];

/// Windows-1252 bytes 0x80..=0x9F as Unicode scalar values (`None` = undefined byte). The other
/// bytes equal their Unicode code points.
#[rustfmt::skip]
pub(crate) const CP1252_HIGH: [Option<u32>; 32] = [
    Some(0x20AC), None, Some(0x201A), Some(0x0192), Some(0x201E), Some(0x2026), Some(0x2020),
    Some(0x2021), Some(0x02C6), Some(0x2030), Some(0x0160), Some(0x2039), Some(0x0152), None,
    Some(0x017D), None, None, Some(0x2018), Some(0x2019), Some(0x201C), Some(0x201D),
    Some(0x2022), Some(0x2013), Some(0x2014), Some(0x02DC), Some(0x2122), Some(0x0161),
    Some(0x203A), Some(0x0153), None, Some(0x017E), Some(0x0178),
];
