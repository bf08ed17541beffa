//! Splitting a command-line string into text items, with the SFF conventions: a space advances
//! without a glyph, `/name/` is a glyph by name (`/slash/` for the slash itself).

use prismtext_scene::TextItem;

/// The items of one line. `Err` names an unterminated or empty `/name/`.
pub fn parse_items(s: &str) -> Result<Vec<TextItem>, String> {
    let mut items = Vec::new();
    let mut chars = s.chars();
    while let Some(c) = chars.next() {
        match c {
            ' ' => items.push(TextItem::Space),
            '/' => {
                let mut name = String::new();
                loop {
                    match chars.next() {
                        Some('/') => break,
                        Some(ch) if ch.is_whitespace() => {
                            return Err(format!(
                                "glyph name '/{name}' holds white space (write the slash itself as /slash/)"
                            ))
                        }
                        Some(ch) => name.push(ch),
                        None => {
                            return Err(format!(
                                "unterminated glyph name '/{name}' (write the slash itself as /slash/)"
                            ))
                        }
                    }
                }
                if name.is_empty() {
                    return Err("empty glyph name '//' (write the slash itself as /slash/)".into());
                }
                items.push(TextItem::Named(name));
            }
            c => items.push(TextItem::Char(c as u32)),
        }
    }
    Ok(items)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_spaces_and_chars() {
        assert_eq!(
            parse_items("a /at/ b").unwrap(),
            vec![
                TextItem::Char('a' as u32),
                TextItem::Space,
                TextItem::Named("at".into()),
                TextItem::Space,
                TextItem::Char('b' as u32)
            ]
        );
        assert!(parse_items("a/b").is_err());
        assert!(parse_items("//").is_err());
    }
}
