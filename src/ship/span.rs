//! Byte offsets in the ship file → 1-based line/column and the TOML key path around them.

use std::ops::Range;

/// 1-based line and column (in characters) of a byte offset.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LineCol {
    pub line: usize,
    pub column: usize,
}

/// Line and column of `offset` in `text` (offsets past the end map to the end).
pub fn line_col(text: &str, offset: usize) -> LineCol {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = text[line_start..offset].chars().count() + 1;
    LineCol { line, column }
}

/// Line/column of the start of `span`, if any.
pub fn span_line_col(text: &str, span: Option<Range<usize>>) -> Option<LineCol> {
    span.map(|s| line_col(text, s.start))
}

/// Best-effort key path at `offset`: the enclosing `[table]` / `[[array]]` header (array tables
/// numbered from 1, e.g. `condition[2]`) followed by the key written on that line, if any.
pub fn key_path_at(text: &str, offset: usize) -> Option<String> {
    let mut section: Option<String> = None;
    let mut counts: Vec<(String, usize)> = Vec::new();
    let mut start = 0;
    for line in text.split_inclusive('\n') {
        let end = start + line.len();
        let t = strip_comment(line).trim();
        if let Some(inner) = t.strip_prefix("[[").and_then(|s| s.strip_suffix("]]")) {
            let name = inner.trim().to_string();
            let n = match counts.iter_mut().find(|(k, _)| *k == name) {
                Some((_, c)) => {
                    *c += 1;
                    *c
                }
                None => {
                    counts.push((name.clone(), 1));
                    1
                }
            };
            section = Some(format!("{name}[{n}]"));
        } else if let Some(inner) = t.strip_prefix('[').and_then(|s| s.strip_suffix(']')) {
            section = Some(inner.trim().to_string());
        }
        if offset < end || end == text.len() {
            let key = t
                .split_once('=')
                .map(|(k, _)| k.trim().trim_matches('"').to_string())
                .filter(|k| !k.is_empty() && !k.starts_with('['));
            return match (section, key) {
                (Some(s), Some(k)) => Some(format!("{s}.{k}")),
                (None, Some(k)) => Some(k),
                (s, None) => s,
            };
        }
        start = end;
    }
    section
}

fn strip_comment(line: &str) -> &str {
    // Good enough for headers and keys: a '#' inside a quoted key is not expected here.
    line.split('#').next().unwrap_or("")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_column_are_one_based() {
        let t = "a = 1\nbé = 2\n";
        assert_eq!(line_col(t, 0), LineCol { line: 1, column: 1 });
        let off = t.find('=').unwrap();
        assert_eq!(line_col(t, off), LineCol { line: 1, column: 3 });
        let off = t.rfind('=').unwrap();
        assert_eq!(line_col(t, off), LineCol { line: 2, column: 4 });
    }

    #[test]
    fn key_path_numbers_array_tables() {
        let t =
            "name = \"x\"\n[[condition]]\nkg = 1\n[[condition]]\nkgg = 2\n[hull]\nunits = \"m\"\n";
        assert_eq!(key_path_at(t, 0).as_deref(), Some("name"));
        let off = t.find("kgg").unwrap();
        assert_eq!(key_path_at(t, off).as_deref(), Some("condition[2].kgg"));
        let off = t.find("units").unwrap();
        assert_eq!(key_path_at(t, off).as_deref(), Some("hull.units"));
        let off = t.find("[hull]").unwrap();
        assert_eq!(key_path_at(t, off).as_deref(), Some("hull"));
    }
}
