//! Built-in character → glyph name fallback for printable ASCII and Latin-1 letters, used when
//! an encoding has no entry for a character and the font declares no Unicode values for it.
//! Where the PostScript names changed over time, the older name of the 1992 fonts is tried
//! second (`quoteright` for the apostrophe, `minus` for the hyphen, `quoteleft` for the grave).

/// Candidate glyph names for a Unicode scalar value, most likely first.
pub fn names_for(c: u32) -> Vec<String> {
    let ch = match char::from_u32(c) {
        Some(ch) => ch,
        None => return Vec::new(),
    };
    if ch.is_ascii_alphabetic() {
        return vec![ch.to_string()];
    }
    let fixed: &[&str] = match ch {
        '0' => &["zero"],
        '1' => &["one"],
        '2' => &["two"],
        '3' => &["three"],
        '4' => &["four"],
        '5' => &["five"],
        '6' => &["six"],
        '7' => &["seven"],
        '8' => &["eight"],
        '9' => &["nine"],
        '!' => &["exclam"],
        '"' => &["quotedbl"],
        '#' => &["numbersign"],
        '$' => &["dollar"],
        '%' => &["percent"],
        '&' => &["ampersand"],
        '\'' => &["quotesingle", "quoteright"],
        '(' => &["parenleft"],
        ')' => &["parenright"],
        '*' => &["asterisk"],
        '+' => &["plus"],
        ',' => &["comma"],
        '-' => &["hyphen", "minus"],
        '.' => &["period"],
        '/' => &["slash"],
        ':' => &["colon"],
        ';' => &["semicolon"],
        '<' => &["less"],
        '=' => &["equal"],
        '>' => &["greater"],
        '?' => &["question"],
        '@' => &["at"],
        '[' => &["bracketleft"],
        '\\' => &["backslash"],
        ']' => &["bracketright"],
        '^' => &["asciicircum"],
        '_' => &["underscore"],
        '`' => &["grave", "quoteleft"],
        '{' => &["braceleft"],
        '|' => &["bar"],
        '}' => &["braceright"],
        '~' => &["asciitilde"],
        '\u{2019}' => &["quoteright"],
        '\u{2018}' => &["quoteleft"],
        '\u{2212}' => &["minus"],
        _ => &[],
    };
    let mut v: Vec<String> = fixed.iter().map(|s| s.to_string()).collect();
    // The AGL convention for any other character.
    v.push(format!("uni{c:04X}"));
    v
}
