//! A lesson's text, and positions in it.
//!
//! Positions are byte offsets into the text, 0-based; they are shown to people 1-based, as
//! `lessons/01.lesson:3:7` (line 3, column 7, counting characters).

use std::ops::Range;

/// A range of bytes in a [`Source`]'s text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Span {
    /// First byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

impl Span {
    /// The span from `start` to `end`.
    #[must_use]
    pub const fn new(start: usize, end: usize) -> Self {
        Self { start, end }
    }

    /// The span covering both `self` and `other`.
    #[must_use]
    pub fn to(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }

    /// The byte range, for slicing.
    #[must_use]
    pub fn range(self) -> Range<usize> {
        self.start..self.end
    }
}

/// A line and column, both 0-based; [`std::fmt::Display`] shows them 1-based as `line:column`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Position {
    /// 0-based line.
    pub line: usize,
    /// 0-based column, in characters.
    pub column: usize,
}

impl std::fmt::Display for Position {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}", self.line + 1, self.column + 1)
    }
}

/// A lesson file's name and text, as a teacher means it: a UTF-8 byte-order mark is dropped and
/// Windows line endings (`\r\n`) read as `\n`.
#[derive(Debug, Clone)]
pub struct Source {
    name: String,
    text: String,
    line_starts: Vec<usize>,
    /// Where the bytes were not UTF-8: spans of U+FFFD in `text`.
    invalid_utf8: Vec<Span>,
}

impl Source {
    /// A source from text that is already a `String`.
    #[must_use]
    pub fn new(name: impl Into<String>, text: &str) -> Self {
        Self::from_bytes(name, text.as_bytes())
    }

    /// A source from a file's bytes. Bytes that are not UTF-8 are kept as U+FFFD and listed by
    /// [`Source::invalid_utf8`], so they can be pointed at.
    #[must_use]
    pub fn from_bytes(name: impl Into<String>, bytes: &[u8]) -> Self {
        let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
        let mut text = String::with_capacity(bytes.len());
        let mut invalid_utf8 = Vec::new();
        for chunk in bytes.utf8_chunks() {
            push_without_cr(&mut text, chunk.valid());
            if !chunk.invalid().is_empty() {
                let start = text.len();
                text.push(char::REPLACEMENT_CHARACTER);
                invalid_utf8.push(Span::new(start, text.len()));
            }
        }
        let line_starts = std::iter::once(0).chain(text.match_indices('\n').map(|(i, _)| i + 1)).collect();
        Self { name: name.into(), text, line_starts, invalid_utf8 }
    }

    /// The name shown in messages, usually the path as the user gave it.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The text.
    #[must_use]
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The text a span covers.
    #[must_use]
    pub fn slice(&self, span: Span) -> &str {
        &self.text[span.range()]
    }

    /// Where the file's bytes were not UTF-8.
    #[must_use]
    pub fn invalid_utf8(&self) -> &[Span] {
        &self.invalid_utf8
    }

    /// The line and column of a byte offset.
    #[must_use]
    pub fn position(&self, offset: usize) -> Position {
        let line = self.line_starts.partition_point(|&start| start <= offset) - 1;
        let line_start = self.line_starts[line];
        let offset = offset.min(self.text.len());
        let column = self.text[line_start..floor_char_boundary(&self.text, offset)].chars().count();
        Position { line, column }
    }

    /// The whole line that holds a byte offset, without its line break.
    #[must_use]
    pub fn line_text(&self, offset: usize) -> &str {
        let line = self.position(offset).line;
        let start = self.line_starts[line];
        let end = self.line_starts.get(line + 1).map_or(self.text.len(), |next| next - 1);
        &self.text[start..end.max(start)]
    }

    /// `name:line:column` of a byte offset, 1-based.
    #[must_use]
    pub fn location(&self, offset: usize) -> String {
        format!("{}:{}", self.name, self.position(offset))
    }
}

fn push_without_cr(text: &mut String, valid: &str) {
    let mut rest = valid;
    while let Some(i) = rest.find("\r\n") {
        text.push_str(&rest[..i]);
        rest = &rest[i + 1..];
    }
    text.push_str(rest);
}

fn floor_char_boundary(text: &str, mut offset: usize) -> usize {
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    offset
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_are_zero_based_and_shown_one_based() {
        let source = Source::new("a.lesson", "ab\ncd\n");
        assert_eq!(source.position(0), Position { line: 0, column: 0 });
        assert_eq!(source.position(4), Position { line: 1, column: 1 });
        assert_eq!(source.location(4), "a.lesson:2:2");
        assert_eq!(source.location(6), "a.lesson:3:1");
    }

    #[test]
    fn columns_count_characters() {
        let source = Source::new("a", "say \"90°\" x");
        assert_eq!(source.position(11).column, 10);
    }

    #[test]
    fn bom_and_crlf_are_read_as_meant() {
        let source = Source::from_bytes("a", b"\xEF\xBB\xBFab\r\ncd\r\n");
        assert_eq!(source.text(), "ab\ncd\n");
        assert_eq!(source.location(3), "a:2:1");
    }

    #[test]
    fn invalid_utf8_is_kept_and_located() {
        let source = Source::from_bytes("a", b"ok\nx\xFFy\n");
        assert_eq!(source.text(), "ok\nx\u{FFFD}y\n");
        assert_eq!(source.invalid_utf8().len(), 1);
        assert_eq!(source.location(source.invalid_utf8()[0].start), "a:2:2");
    }
}
