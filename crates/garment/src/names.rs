//! The name rule shared by piece names and segment ids: `[A-Za-z0-9_-]+`.
//!
//! Names end up in seam references (`piece.segment`), file names and report tables, so they carry
//! no dots, spaces or separators.

/// True when `name` is non-empty and made only of ASCII letters, digits, `_` and `-`.
pub fn is_valid_name(name: &str) -> bool {
    !name.is_empty() && name.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
}

/// Segment ids of a piece, for messages: `'a', 'b', 'c'`.
pub(crate) fn segment_list(piece: &crate::Piece) -> String {
    quoted_list(piece.boundary.iter().map(|s: &crate::Segment| s.id.as_str()))
}

/// Names for messages: `'a', 'b', 'c'` (at most 12, then `…`).
pub(crate) fn quoted_list<'a>(names: impl Iterator<Item = &'a str>) -> String {
    let names: Vec<&str> = names.collect();
    let mut out: Vec<String> = names.iter().take(12).map(|n| format!("'{n}'")).collect();
    if names.len() > 12 {
        out.push(format!("… ({} in all)", names.len()));
    }
    if out.is_empty() { "(none)".to_string() } else { out.join(", ") }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn name_rule() {
        assert!(is_valid_name("front"));
        assert!(is_valid_name("e3a"));
        assert!(is_valid_name("dart_l-2"));
        assert!(!is_valid_name(""));
        assert!(!is_valid_name("front.side"));
        assert!(!is_valid_name("fr ont"));
        assert!(!is_valid_name("größe"));
    }
}
