//! Splitting a command-line string into text items, with the SFF conventions: a space advances
//! without a glyph, `/name/` is a glyph by name (`/slash/` for the slash itself).

use prismtext_scene::TextItem;

/// A malformed `/name/` in a command-line string.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ItemError {
    /// White space inside the name.
    #[error("glyph name '/{0}' holds white space (write the slash itself as /slash/)")]
    SpaceInName(String),
    /// The string ends before the closing `/`.
    #[error("unterminated glyph name '/{0}' (write the slash itself as /slash/)")]
    Unterminated(String),
    /// `//`.
    #[error("empty glyph name '//' (write the slash itself as /slash/)")]
    EmptyName,
}

/// The items of one line. `Err` names an unterminated or empty `/name/`.
pub fn parse_items(s: &str) -> Result<Vec<TextItem>, ItemError> {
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
                        Some(ch) if ch.is_whitespace() => return Err(ItemError::SpaceInName(name)),
                        Some(ch) => name.push(ch),
                        None => return Err(ItemError::Unterminated(name)),
                    }
                }
                if name.is_empty() {
                    return Err(ItemError::EmptyName);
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
        assert_eq!(parse_items("a/b"), Err(ItemError::Unterminated("b".into())));
        assert_eq!(
            parse_items("/a b/"),
            Err(ItemError::SpaceInName("a".into()))
        );
        assert_eq!(parse_items("//"), Err(ItemError::EmptyName));
    }
}
