//! Where in a JSON text a parse error lies, as a field path (`pieces[3].uv[17][1]`): a JSON
//! parser reports a line and column, and "1:964567: expected value" does not say which field of a
//! one-line file holds the `NaN` or where a truncated file stops. [`json_path_at`] scans the text
//! up to that position, keeping the stack of object keys and array indices it is inside.

/// One open container.
enum Frame {
    /// An object, with the key whose value is being read (once its `:` is seen).
    Object { key: Option<String>, in_value: bool },
    /// An array, with the index of the element being read.
    Array { index: usize },
}

/// Byte offset of 1-based (line, column) in `text`, clamped to its length.
fn offset_of(text: &str, line: usize, column: usize) -> usize {
    let mut start = 0;
    for _ in 1..line.max(1) {
        match text[start..].find('\n') {
            Some(i) => start += i + 1,
            None => return text.len(),
        }
    }
    (start + column.saturating_sub(1)).min(text.len())
}

/// The field path of the value at 1-based (`line`, `column`) of `text` (`"(top level)"` outside
/// every container).
pub fn json_path_at(text: &str, line: usize, column: usize) -> String {
    let end = offset_of(text, line, column);
    let bytes = &text.as_bytes()[..end];
    let mut stack: Vec<Frame> = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'"' => {
                let start = i + 1;
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' {
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
                if let Some(Frame::Object { key, in_value: false }) = stack.last_mut() {
                    let stop = i.min(bytes.len());
                    *key = Some(String::from_utf8_lossy(&bytes[start..stop]).into_owned());
                }
            }
            b'{' => stack.push(Frame::Object { key: None, in_value: false }),
            b'[' => stack.push(Frame::Array { index: 0 }),
            b'}' | b']' => {
                stack.pop();
            }
            b':' => {
                if let Some(Frame::Object { in_value, .. }) = stack.last_mut() {
                    *in_value = true;
                }
            }
            b',' => match stack.last_mut() {
                Some(Frame::Array { index }) => *index += 1,
                Some(Frame::Object { key, in_value }) => {
                    *key = None;
                    *in_value = false;
                }
                None => {}
            },
            _ => {}
        }
        i += 1;
    }
    let mut path = String::new();
    for f in &stack {
        match f {
            Frame::Object { key: Some(k), .. } => {
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(k);
            }
            Frame::Object { key: None, .. } => {}
            Frame::Array { index } => path.push_str(&format!("[{index}]")),
        }
    }
    if path.is_empty() { "(top level)".into() } else { path }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)] // tests may unwrap
mod tests {
    use super::*;

    #[test]
    fn names_the_field_of_a_nan_and_of_a_truncation() {
        let text = r#"{"tile_mm": 60, "pieces": [{"name": "a\"b", "uv": [[[0, 1], [2, NaN]]]}]}"#;
        let col = text.find("NaN").unwrap() + 1;
        assert_eq!(json_path_at(text, 1, col), "pieces[0].uv[0][1][1]");
        let text = "{\"tile_mm\": 60,\n \"pieces\": [{\"name\": \"a\"}, {\"vertices\": [[1, 2], [3";
        assert_eq!(json_path_at(text, 2, 99), "pieces[1].vertices[1][0]");
        assert_eq!(json_path_at("{\"a\": 1, \"b\": x}", 1, 15), "b");
        assert_eq!(json_path_at("nope", 1, 1), "(top level)");
    }
}
