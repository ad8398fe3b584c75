//! Where in a JSON document a parser error happened, as a path (`pieces[0].segments[2].to`), and
//! the one-line message a garment file's JSON error becomes.
//!
//! serde_json reports a line and column only. This module walks the text up to that position with
//! a small tokenizer (strings with escapes, brackets, `:` and `,`) keeping a stack of open
//! containers — for an object the key being read, for an array the index — which is exactly the
//! path of the value the parser was in. Linear in the text before the position; never fails (a
//! position past the end gives the path at the end).
//!
//! Messages: a syntax error (bad token, NaN, a truncated file) reads
//! `not valid JSON: <serde's words>; <hint>`; a shape error (a string where a number belongs, a
//! missing field) reads `<path>: <serde's words>`.

use serde_json::error::Category;

/// One open container.
enum Frame {
    /// An object: the key most recently read, and whether the next string is a key.
    Object { key: Option<String>, expecting_key: bool },
    /// An array: the index of the element being read.
    Array { index: usize },
}

/// Byte offset of the character at 1-based `line`, `column` (serde_json counts columns in bytes
/// and points at the last character it read, e.g. the `}` of an object missing a field).
fn offset_of(text: &str, line: usize, column: usize) -> usize {
    let mut start = 0;
    for _ in 1..line {
        match text[start..].find('\n') {
            Some(i) => start += i + 1,
            None => return text.len(),
        }
    }
    (start + column.saturating_sub(1)).min(text.len())
}

/// The path of the value being read at byte `end`; `""` at the top level.
pub(crate) fn path_before(text: &str, end: usize) -> String {
    let bytes = text.as_bytes();
    let mut stack: Vec<Frame> = Vec::new();
    let mut i = 0;
    while i < end.min(bytes.len()) {
        match bytes[i] {
            b'{' => stack.push(Frame::Object { key: None, expecting_key: true }),
            b'[' => stack.push(Frame::Array { index: 0 }),
            b'}' | b']' => {
                stack.pop();
            }
            b',' => match stack.last_mut() {
                Some(Frame::Array { index }) => *index += 1,
                Some(Frame::Object { key, expecting_key }) => {
                    *key = None;
                    *expecting_key = true;
                }
                None => {}
            },
            b':' => {
                if let Some(Frame::Object { expecting_key, .. }) = stack.last_mut() {
                    *expecting_key = false;
                }
            }
            b'"' => {
                let (s, next) = read_string(bytes, i + 1);
                if let Some(Frame::Object { key, expecting_key: true }) = stack.last_mut() {
                    *key = Some(s);
                }
                i = next;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    render(&stack)
}

/// The string starting after its opening quote at `i` (escapes kept as written, which is enough
/// for a path) and the index after its closing quote.
fn read_string(bytes: &[u8], mut i: usize) -> (String, usize) {
    let start = i;
    while i < bytes.len() {
        match bytes[i] {
            b'\\' => i += 2,
            b'"' => {
                let s = String::from_utf8_lossy(&bytes[start..i]).into_owned();
                return (s, i + 1);
            }
            _ => i += 1,
        }
    }
    (String::from_utf8_lossy(&bytes[start.min(bytes.len())..]).into_owned(), bytes.len())
}

/// `a.b[3].c`, keys that are not plain names quoted; long keys cut to 40 characters.
fn render(stack: &[Frame]) -> String {
    let mut out = String::new();
    for frame in stack {
        match frame {
            Frame::Object { key: Some(k), .. } => {
                let plain = !k.is_empty()
                    && k.len() <= 40
                    && k.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-');
                if plain {
                    if !out.is_empty() {
                        out.push('.');
                    }
                    out.push_str(k);
                } else {
                    let short: String = k.chars().take(40).collect();
                    out.push_str(&format!("[{short:?}]"));
                }
            }
            Frame::Object { key: None, .. } => {}
            Frame::Array { index } => out.push_str(&format!("[{index}]")),
        }
    }
    out
}

/// A hint for a syntax error, by serde_json's words.
fn syntax_hint(message: &str) -> &'static str {
    if message.starts_with("EOF while parsing") {
        "the file ends in the middle (is it truncated?); check it was written completely"
    } else if message.starts_with("expected value") {
        "numbers are written like 12.5 or -3e2; NaN, Infinity and unquoted words are not JSON"
    } else if message.starts_with("number out of range") {
        "the number is beyond what a 64-bit float holds; garment coordinates are millimetres \
         to centimetres"
    } else if message.starts_with("trailing") {
        "remove what follows the end of the document, or the comma before a closing bracket"
    } else {
        "check the brackets, commas and quotes there"
    }
}

/// The message for a serde_json error on `text`: path and words, without serde's position suffix.
pub(crate) fn describe(text: &str, e: &serde_json::Error) -> String {
    let (line, column) = (e.line(), e.column());
    let full = e.to_string();
    let suffix = format!(" at line {line} column {column}");
    let words = full.strip_suffix(&suffix).unwrap_or(&full);
    let words: String = if words.chars().count() > 200 {
        words.chars().take(200).chain("…".chars()).collect()
    } else {
        words.to_string()
    };
    match e.classify() {
        Category::Syntax | Category::Eof => {
            format!("not valid JSON: {words}; {}", syntax_hint(&words))
        }
        Category::Data | Category::Io => {
            let mut path = path_before(text, offset_of(text, line, column));
            if words.starts_with("missing field") {
                // Reported at the object's closing brace: the path names the object.
                if let Some(cut) = path.rfind(['.', '[']).filter(|&c| !path[c..].starts_with("[")) {
                    path.truncate(cut);
                }
            }
            if path.is_empty() { words } else { format!("{path}: {words}") }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_of_positions() {
        let t = r#"{"pieces": [{"name": "a", "start": [0, "x"]}]}"#;
        let at = t.find("\"x\"").map(|i| i + 3).unwrap_or(0);
        assert_eq!(path_before(t, at), "pieces[0].start[1]");
        assert_eq!(path_before(t, 0), "");
        let t = r#"{"a b": {"c": [1, 2, {"d\"e": 3"#;
        assert_eq!(path_before(t, t.len()), r#"["a b"].c[2]["d\\\"e"]"#);
    }

    #[test]
    fn messages_name_the_field_or_say_not_json() {
        #[derive(serde::Deserialize)]
        #[allow(dead_code)]
        struct P {
            start: [f64; 2],
        }
        #[derive(serde::Deserialize)]
        #[allow(dead_code)]
        struct F {
            pieces: Vec<P>,
        }
        let t = "{\"pieces\": [{\"start\": [0, \"ten\"]}]}";
        let e = serde_json::from_str::<F>(t).err().map(|e| describe(t, &e));
        assert_eq!(
            e.as_deref(),
            Some("pieces[0].start[1]: invalid type: string \"ten\", expected f64")
        );
        let t = "{\"pieces\": [{\"start\": [0, NaN]}]}";
        let e = serde_json::from_str::<F>(t).err().map(|e| describe(t, &e));
        assert!(e.is_some_and(|m| m.starts_with("not valid JSON: expected value; numbers")));
        let t = "{\"pieces\": [{\"start\": [0, 1";
        let e = serde_json::from_str::<F>(t).err().map(|e| describe(t, &e));
        assert!(e.is_some_and(|m| m.contains("truncated")));
        let t = "{\"pieces\": [{\"start\": [0, 1]}, {\"x\": 1}]}";
        let e = serde_json::from_str::<F>(t).err().map(|e| describe(t, &e));
        assert_eq!(e.as_deref(), Some("pieces[1]: missing field `start`"));
    }
}
