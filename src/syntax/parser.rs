//! Tokens → syntax: the primitives every statement's parser is built from (names, strings,
//! narration, keywords), and expressions with their precedence.
//!
//! Expressions nest at most [`MAX_DEPTH`] deep (brackets, signs, powers, calls); a chain of
//! terms is a list, so no input within the file limit can overflow the stack.

use super::ast::{Expr, Name, Narration, NumberFormat, Text, Unit};
use super::lexer::{Token, TokenKind, lex, lex_range};
use super::suggestion::suggest;
use crate::error::{Error, ErrorKind};
use crate::source::{Source, Span};

/// The result of parsing one part.
pub type Result<T> = std::result::Result<T, Error>;

/// A cursor over the tokens of a lesson, or of one `{{ … }}` placeholder.
pub struct Parser<'a> {
    pub(super) source: &'a Source,
    pub(super) tokens: Vec<Token>,
    pub(super) pos: usize,
    /// Words that end an expression, because they belong to the statement around it.
    pub(super) stop_words: &'a [&'static str],
}

impl<'a> Parser<'a> {
    /// A parser of a whole source. Errors of reading its text come with it.
    #[must_use]
    pub fn new(source: &'a Source, stop_words: &'a [&'static str]) -> (Self, Vec<Error>) {
        let (tokens, errors) = lex(source);
        (Self { source, tokens, pos: 0, stop_words }, errors)
    }

    /// The lesson's text.
    #[must_use]
    pub fn source(&self) -> &'a Source {
        self.source
    }

    /// The next token.
    #[must_use]
    pub fn peek(&self) -> &Token {
        &self.tokens[self.pos]
    }

    /// The kind of the next token.
    #[must_use]
    pub fn peek_kind(&self) -> &TokenKind {
        &self.peek().kind
    }

    /// Takes the next token (the end of the text stays put).
    pub fn advance(&mut self) -> Token {
        let token = self.tokens[self.pos].clone();
        if token.kind != TokenKind::Eof {
            self.pos += 1;
        }
        token
    }

    /// Where the last token taken ends.
    #[must_use]
    pub fn previous_end(&self) -> usize {
        self.pos.checked_sub(1).map_or(0, |i| self.tokens[i].span.end)
    }

    /// The next token, if it is a word.
    #[must_use]
    pub fn peek_word(&self) -> Option<&str> {
        match self.peek_kind() {
            TokenKind::Word(word) => Some(word),
            _ => None,
        }
    }

    /// The token after the next, if it is a word: to tell `plot body speed` from `plot angle(…)`.
    #[must_use]
    pub fn peek_second_word(&self) -> Option<&str> {
        match self.tokens.get(self.pos + 1).map(|t| &t.kind) {
            Some(TokenKind::Word(word)) => Some(word),
            _ => None,
        }
    }

    /// The unit the last token taken is, if it was written after a space and so ended the
    /// expression before it (`atan2(y, x) rad`), and an operator comes next: the teacher meant
    /// to go on.
    #[must_use]
    pub fn unit_ended_expression(&self) -> Option<String> {
        let last = self.tokens.get(self.pos.checked_sub(1)?)?;
        let before = self.tokens.get(self.pos.checked_sub(2)?)?;
        let TokenKind::Word(word) = &last.kind else { return None };
        let operator = matches!(
            self.peek_kind(),
            TokenKind::Plus | TokenKind::Minus | TokenKind::Star | TokenKind::Slash | TokenKind::Caret
        );
        (Unit::from_word(word).is_some() && last.span.start > before.span.end && operator).then(|| word.clone())
    }

    /// Whether the line (or the text) ends here.
    #[must_use]
    pub fn at_end_of_line(&self) -> bool {
        matches!(self.peek_kind(), TokenKind::Newline | TokenKind::Eof)
    }

    /// Whether the text ends here.
    #[must_use]
    pub fn at_end(&self) -> bool {
        self.peek_kind() == &TokenKind::Eof
    }

    /// An error at the next token: `expected`, and the nearest of `candidates` to what is there.
    #[must_use]
    pub fn expected(&self, expected: impl Into<String>, candidates: &[&str]) -> Error {
        let token = self.peek();
        let suggestion = match &token.kind {
            TokenKind::Word(word) => suggest(word, candidates.iter().copied()),
            _ => None,
        };
        Error::new(
            token.span,
            ErrorKind::Expected { expected: expected.into(), found: token.kind.describe(), suggestion },
        )
    }

    /// Whether the line the cursor is on holds text the lexer could not read (reported already).
    #[must_use]
    pub fn line_has_invalid_token(&self) -> bool {
        let start = self.tokens[..self.pos].iter().rposition(|t| t.kind == TokenKind::Newline).map_or(0, |i| i + 1);
        self.tokens[start..]
            .iter()
            .take_while(|t| !matches!(t.kind, TokenKind::Newline | TokenKind::Eof))
            .any(|t| t.kind == TokenKind::Invalid)
    }

    /// Skips to the end of the line.
    pub fn skip_line(&mut self) {
        while !self.at_end_of_line() {
            self.advance();
        }
    }

    /// Skips line breaks.
    pub fn skip_newlines(&mut self) {
        while self.eat_kind(&TokenKind::Newline) {}
    }

    /// A string.
    ///
    /// # Errors
    ///
    /// If the next token is not one.
    pub fn text(&mut self) -> Result<Text> {
        match self.peek_kind().clone() {
            TokenKind::Str(text) => Ok(Text { text, span: self.advance().span }),
            _ => Err(self.expected("a string in double quotes", &[])),
        }
    }

    /// A string whose `{{ expression }}` placeholders are parsed as expressions.
    ///
    /// # Errors
    ///
    /// If the next token is not a string, or a placeholder is unclosed or not an expression.
    pub fn narration(&mut self) -> Result<Narration> {
        let Text { text, span } = self.text()?;
        let raw = self.source.slice(span);
        let (mut values, mut formats) = (Vec::new(), Vec::new());
        let mut rest = 0;
        while let Some(open) = raw[rest..].find("{{") {
            let inner_start = rest + open + 2;
            let Some(close) = raw[inner_start..].find("}}") else {
                let at = span.start + rest + open;
                return Err(Error::new(Span::new(at, at + 2), ErrorKind::UnclosedPlaceholder));
            };
            let inner_end = inner_start + close;
            let (value, format) = self.placeholder(span.start + inner_start, span.start + inner_end)?;
            values.push(value);
            formats.push(format);
            rest = inner_end + 2;
        }
        let pieces = split_placeholders(&text);
        if pieces.len() != values.len() + 1 {
            // Escapes inside a placeholder made the written and the read text disagree.
            return Err(Error::new(span, ErrorKind::UnclosedPlaceholder));
        }
        Ok(Narration { pieces, values, formats, span })
    }

    /// A placeholder's expression, and its format after a `:` (`{{ x :e3 }}`): no expression holds
    /// a `:`, so the last one starts the format.
    fn placeholder(&mut self, start: usize, end: usize) -> Result<(Expr, Option<NumberFormat>)> {
        let inner = &self.source.text()[start..end];
        let (end, format) = match inner.rfind(':') {
            Some(colon) => {
                let written = inner[colon + 1..].trim();
                let at = Span::new(start + colon, end);
                let format = NumberFormat::parse(written)
                    .ok_or_else(|| Error::new(at, ErrorKind::BadNumberFormat { found: written.to_owned() }))?;
                (start + colon, Some(format))
            }
            None => (end, None),
        };
        Ok((self.placeholder_expr(start, end)?, format))
    }

    fn placeholder_expr(&mut self, start: usize, end: usize) -> Result<Expr> {
        let (tokens, errors) = lex_range(self.source.text(), start, end);
        if let Some(error) = errors.into_iter().next() {
            return Err(error);
        }
        let mut inner = Parser { source: self.source, tokens, pos: 0, stop_words: self.stop_words };
        if inner.at_end_of_line() {
            return Err(inner.expected("an expression", &[]));
        }
        let expr = inner.expr()?;
        if !inner.at_end_of_line() {
            return Err(inner.expected("`}}`", &[]));
        }
        Ok(expr)
    }

    /// A name: of something new, or of a frame or vector.
    ///
    /// # Errors
    ///
    /// If the next token is not a word.
    pub fn name(&mut self, what: &str) -> Result<Name> {
        match self.peek_kind().clone() {
            TokenKind::Word(text) => Ok(Name { text, span: self.advance().span }),
            _ => Err(self.expected(format!("the name of {what}"), &[])),
        }
    }

    /// One of `words`, returned.
    ///
    /// # Errors
    ///
    /// If the next token is none of them; the nearest is suggested.
    pub fn keyword(&mut self, words: &[&'static str]) -> Result<&'static str> {
        if let Some(word) = self.peek_word()
            && let Some(found) = words.iter().find(|w| **w == word)
        {
            self.advance();
            return Ok(found);
        }
        Err(self.expected(one_of(words), words))
    }

    /// Takes `word` if it is next.
    pub fn eat(&mut self, word: &str) -> bool {
        let found = self.peek_word() == Some(word);
        if found {
            self.advance();
        }
        found
    }

    /// Takes a token of `kind` if it is next.
    pub fn eat_kind(&mut self, kind: &TokenKind) -> bool {
        let found = self.peek_kind() == kind;
        if found {
            self.advance();
        }
        found
    }

    /// `=`, before `what`.
    ///
    /// # Errors
    ///
    /// If `=` is not next.
    pub fn equals(&mut self, what: &str) -> Result<()> {
        if self.eat_kind(&TokenKind::Equals) { Ok(()) } else { Err(self.expected(format!("`=` and {what}"), &[])) }
    }

    /// The expression after `word`, if `word` is next.
    ///
    /// # Errors
    ///
    /// If `word` is there but no expression follows it.
    pub fn option(&mut self, word: &str) -> Result<Option<Expr>> {
        Ok(if self.eat(word) { Some(self.expr()?) } else { None })
    }
}

/// Parses a single expression, such as a student's answer to a question.
///
/// # Errors
///
/// Every error found.
pub fn parse_expression(source: &Source, stop_words: &[&'static str]) -> std::result::Result<Expr, Vec<Error>> {
    let (mut parser, errors) = Parser::new(source, stop_words);
    if !errors.is_empty() {
        return Err(errors);
    }
    parser.skip_newlines();
    if parser.at_end() {
        return Err(vec![parser.expected("a value", &[])]);
    }
    let expr = parser.expr().map_err(|e| vec![e])?;
    parser.skip_newlines();
    if !parser.at_end() {
        return Err(vec![parser.expected("the end of the answer", &[])]);
    }
    Ok(expr)
}

/// The text around the `{{ … }}` placeholders.
fn split_placeholders(text: &str) -> Vec<String> {
    let mut pieces = Vec::new();
    let mut rest = text;
    while let Some(open) = rest.find("{{") {
        pieces.push(rest[..open].to_owned());
        match rest[open..].find("}}") {
            Some(close) => rest = &rest[open + close + 2..],
            None => return pieces,
        }
    }
    pieces.push(rest.to_owned());
    pieces
}

/// "`a`", "`a` or `b`", "one of `a`, `b` or `c`".
#[must_use]
pub fn one_of(words: &[&str]) -> String {
    match words {
        [] => String::new(),
        [one] => format!("`{one}`"),
        [first, second] => format!("`{first}` or `{second}`"),
        [init @ .., last] => format!("one of {} or `{last}`", crate::format::ticked(init, ", ")),
    }
}
