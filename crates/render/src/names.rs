//! File names for pieces: only `[A-Za-z0-9_-]` kept (anything else becomes `_`), never empty,
//! unique within a garment (a clash gets `-2`, `-3`, … in piece order).

use std::collections::HashSet;

/// Safe, unique file stems for `names`, in order.
pub fn file_stems<'a>(names: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let mut used = HashSet::new();
    names
        .into_iter()
        .map(|n| {
            let mut s: String = n
                .chars()
                .map(|c| if c.is_ascii_alphanumeric() || c == '_' || c == '-' { c } else { '_' })
                .collect();
            if s.is_empty() {
                s = "piece".to_string();
            }
            let base = s.clone();
            let mut k = 2;
            while !used.insert(s.to_ascii_lowercase()) {
                s = format!("{base}-{k}");
                k += 1;
            }
            s
        })
        .collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn stems_are_safe_and_unique() {
        let s = super::file_stems(["front", "a/b", "", "front", "FRONT", "../x"]);
        assert_eq!(s, ["front", "a_b", "piece", "front-2", "FRONT-3", "___x"]);
    }
}
