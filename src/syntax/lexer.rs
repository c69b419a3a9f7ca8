//! Lesson text → tokens, each with its span.
//!
//! The language is line based, so a line break is a token ([`TokenKind::Newline`]); a `#` starts
//! a comment that runs to the end of the line. A `"""` text block may span lines.

use crate::error::{Error, ErrorKind};
use crate::source::{Source, Span};

/// One token.
#[derive(Debug, Clone, PartialEq)]
pub struct Token {
    /// What it is.
    pub kind: TokenKind,
    /// Where it is.
    pub span: Span,
}

/// The kinds of token.
#[derive(Debug, Clone, PartialEq)]
pub enum TokenKind {
    /// A word: a statement, keyword, name, unit or function. `°` is a word too.
    Word(String),
    /// A number literal, `2`, `0.5`, `1e-12`.
    Number(f64),
    /// A string, `"…"` or `"""…"""`, with escapes and block indentation resolved.
    Str(String),
    /// `(`
    LParen,
    /// `)`
    RParen,
    /// `,`
    Comma,
    /// `=`
    Equals,
    /// `+`
    Plus,
    /// `-` or `−`
    Minus,
    /// `*` or `·`
    Star,
    /// `/`
    Slash,
    /// `^`
    Caret,
    /// `<`
    Less,
    /// `>`
    Greater,
    /// `.` right after a name or `)`, before a component: `v.x`, `q.w`, `a.2`.
    Dot,
    /// The end of a line.
    Newline,
    /// Text that could not be read; an [`Error`] was reported for it already.
    Invalid,
    /// The end of the text.
    Eof,
}

impl TokenKind {
    /// How the token is named in messages.
    #[must_use]
    pub fn describe(&self) -> String {
        match self {
            Self::Word(word) => format!("`{word}`"),
            Self::Number(_) => "a number".into(),
            Self::Str(_) => "a string".into(),
            Self::LParen => "`(`".into(),
            Self::RParen => "`)`".into(),
            Self::Comma => "`,`".into(),
            Self::Equals => "`=`".into(),
            Self::Plus => "`+`".into(),
            Self::Minus => "`-`".into(),
            Self::Star => "`*`".into(),
            Self::Slash => "`/`".into(),
            Self::Caret => "`^`".into(),
            Self::Less => "`<`".into(),
            Self::Greater => "`>`".into(),
            Self::Dot => "`.`".into(),
            Self::Newline | Self::Eof => "the end of the line".into(),
            Self::Invalid => "unreadable text".into(),
        }
    }
}

/// Splits a source into tokens, ending with [`TokenKind::Eof`]. Text that cannot be read becomes
/// [`TokenKind::Invalid`] and an error, and reading goes on, so that every error of a file is
/// reported at once.
#[must_use]
pub fn lex(source: &Source) -> (Vec<Token>, Vec<Error>) {
    let (tokens, mut errors) = lex_range(source.text(), 0, source.text().len());
    let mut all: Vec<Error> = source.invalid_utf8().iter().map(|&span| Error::new(span, ErrorKind::NotUtf8)).collect();
    all.append(&mut errors);
    (tokens, all)
}

/// Splits the bytes `start..end` of `text` into tokens, with spans into the whole `text`: for
/// the expressions inside a narration's `{{ … }}`.
#[must_use]
pub fn lex_range(text: &str, start: usize, end: usize) -> (Vec<Token>, Vec<Error>) {
    let mut lexer = Lexer { text: &text[..end], pos: start, tokens: Vec::new(), errors: Vec::new() };
    lexer.run();
    (lexer.tokens, lexer.errors)
}

struct Lexer<'a> {
    /// The text up to the end of the range being read.
    text: &'a str,
    pos: usize,
    tokens: Vec<Token>,
    errors: Vec<Error>,
}

impl Lexer<'_> {
    fn peek(&self) -> Option<char> {
        self.text[self.pos..].chars().next()
    }

    fn rest(&self) -> &str {
        &self.text[self.pos..]
    }

    fn push(&mut self, kind: TokenKind, start: usize) {
        self.tokens.push(Token { kind, span: Span::new(start, self.pos) });
    }

    fn run(&mut self) {
        while let Some(c) = self.peek() {
            let start = self.pos;
            self.pos += c.len_utf8();
            let kind = match c {
                '\n' => TokenKind::Newline,
                ' ' | '\u{A0}' => continue,
                '#' => {
                    self.pos = self.rest().find('\n').map_or(self.text.len(), |i| self.pos + i);
                    continue;
                }
                '(' => TokenKind::LParen,
                ')' => TokenKind::RParen,
                ',' => TokenKind::Comma,
                '=' => TokenKind::Equals,
                '+' => TokenKind::Plus,
                '-' | '−' => TokenKind::Minus,
                '*' | '·' | '×' => TokenKind::Star,
                '/' => TokenKind::Slash,
                '^' => TokenKind::Caret,
                '<' => TokenKind::Less,
                '>' => TokenKind::Greater,
                '°' => TokenKind::Word("°".into()),
                '"' => self.string(start),
                // Touching a name or `)`, a component follows: `v.x`, `angles.2`, `f(a).w`.
                '.' if self.tokens.last().is_some_and(|t| {
                    t.span.end == start && matches!(t.kind, TokenKind::Word(_) | TokenKind::RParen)
                }) =>
                {
                    TokenKind::Dot
                }
                c if c.is_ascii_digit() || (c == '.' && self.peek().is_some_and(|d| d.is_ascii_digit())) => {
                    self.number(start)
                }
                c if c.is_ascii_alphabetic() || c == '_' => {
                    self.eat_while(|c| c.is_ascii_alphanumeric() || c == '_');
                    TokenKind::Word(self.text[start..self.pos].to_owned())
                }
                '\u{FFFD}' => TokenKind::Invalid, // reported as not UTF-8 already
                c => {
                    // A run of characters the language does not know is one error, not many.
                    self.eat_while(|c| !c.is_whitespace() && is_unexpected(c));
                    self.errors.push(Error::new(Span::new(start, self.pos), ErrorKind::UnexpectedCharacter(c)));
                    TokenKind::Invalid
                }
            };
            self.push(kind, start);
        }
        let end = self.text.len();
        self.tokens.push(Token { kind: TokenKind::Eof, span: Span::new(end, end) });
    }

    fn eat_while(&mut self, keep: impl Fn(char) -> bool) {
        let len = self.rest().find(|c: char| !keep(c)).unwrap_or(self.rest().len());
        self.pos += len;
    }

    /// A number: digits, an optional fraction and an optional exponent. A unit written right
    /// after it (`90deg`) is a separate word token that touches it.
    fn number(&mut self, start: usize) -> TokenKind {
        self.eat_while(|c| c.is_ascii_digit() || c == '.' || c == '_');
        let rest = self.rest().as_bytes();
        let exponent_digits = match rest {
            [b'e' | b'E', b'+' | b'-', d, ..] if d.is_ascii_digit() => 2,
            [b'e' | b'E', d, ..] if d.is_ascii_digit() => 1,
            _ => 0,
        };
        if exponent_digits > 0 {
            self.pos += exponent_digits;
            self.eat_while(|c| c.is_ascii_digit());
        }
        let literal = &self.text[start..self.pos];
        match literal.replace('_', "").parse::<f64>() {
            Ok(value) => TokenKind::Number(value),
            Err(_) => {
                self.errors.push(Error::new(Span::new(start, self.pos), ErrorKind::BadNumber(literal.to_owned())));
                TokenKind::Invalid
            }
        }
    }

    fn string(&mut self, start: usize) -> TokenKind {
        if self.rest().starts_with("\"\"") {
            self.pos += 2;
            return self.text_block(start);
        }
        let mut value = String::new();
        while let Some(c) = self.peek().filter(|&c| c != '\n') {
            self.pos += c.len_utf8();
            match c {
                '"' => return TokenKind::Str(value),
                '\\' => match self.peek() {
                    Some(e @ ('"' | '\\' | 'n' | 't')) => {
                        self.pos += 1;
                        value.push(match e {
                            'n' => '\n',
                            't' => '\t',
                            e => e,
                        });
                    }
                    Some(e) if e != '\n' => {
                        let at = self.pos - 1;
                        self.pos += e.len_utf8();
                        self.errors.push(Error::new(Span::new(at, self.pos), ErrorKind::UnknownEscape(e)));
                    }
                    _ => value.push('\\'),
                },
                c => value.push(c),
            }
        }
        self.errors.push(Error::new(Span::new(start, start + 1), ErrorKind::UnterminatedString));
        TokenKind::Invalid
    }

    /// `"""` … `"""`: kept as written, but for the line break right after the opening quotes and
    /// the indentation common to all its lines (so a block may be indented with the lesson).
    fn text_block(&mut self, start: usize) -> TokenKind {
        let Some(len) = self.rest().find("\"\"\"") else {
            self.pos = self.text.len();
            self.errors.push(Error::new(Span::new(start, start + 3), ErrorKind::UnterminatedTextBlock));
            return TokenKind::Invalid;
        };
        let body = &self.text[self.pos..self.pos + len];
        self.pos += len + 3;
        TokenKind::Str(dedent(body))
    }
}

/// Whether no token starts with `c`.
fn is_unexpected(c: char) -> bool {
    !(c.is_ascii_alphanumeric() || "_#()=,+-−*·×/^<>°\".\u{FFFD}".contains(c))
}

fn dedent(body: &str) -> String {
    let body = body.strip_prefix('\n').unwrap_or(body);
    // The closing quotes on a line of their own leave that line's indentation behind.
    let body = match body.rfind('\n') {
        Some(i) if body[i + 1..].trim().is_empty() => &body[..i],
        _ => body,
    };
    let indent = body
        .lines()
        .filter(|line| !line.trim().is_empty())
        .map(|line| line.len() - line.trim_start_matches(' ').len())
        .min()
        .unwrap_or(0);
    body.lines().map(|line| line.get(indent..).unwrap_or("").trim_end()).collect::<Vec<_>>().join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(text: &str) -> Vec<TokenKind> {
        let (tokens, errors) = lex(&Source::new("t", text));
        assert_eq!(errors, []);
        tokens.into_iter().map(|t| t.kind).collect()
    }

    fn word(w: &str) -> TokenKind {
        TokenKind::Word(w.into())
    }

    #[test]
    fn a_statement() {
        assert_eq!(
            kinds("rotate body global x 90deg # comment\n"),
            [
                word("rotate"),
                word("body"),
                word("global"),
                word("x"),
                TokenKind::Number(90.0),
                word("deg"),
                TokenKind::Newline,
                TokenKind::Eof
            ]
        );
    }

    #[test]
    fn numbers() {
        assert_eq!(kinds("1e-12 0.5 .5 2E3")[..4], [1e-12, 0.5, 0.5, 2000.0].map(TokenKind::Number));
        // `1e` is a number followed by the word `e`: the parser says what is wrong with that.
        assert_eq!(kinds("1e")[..2], [TokenKind::Number(1.0), word("e")]);
    }

    #[test]
    fn a_bad_number_is_an_error() {
        let (_, errors) = lex(&Source::new("t", "1.2.3"));
        assert_eq!(*errors[0].kind, ErrorKind::BadNumber("1.2.3".into()));
    }

    #[test]
    fn strings_and_escapes() {
        assert_eq!(kinds(r#"say "a \"b\" \\ c""#)[1], TokenKind::Str(r#"a "b" \ c"#.into()));
    }

    #[test]
    fn text_blocks_keep_their_text() {
        let text = "say \"\"\"\n    # Title\n\n    body *text*\n      indented\n    \"\"\"\nstep";
        assert_eq!(kinds(text)[1], TokenKind::Str("# Title\n\nbody *text*\n  indented".into()));
    }

    #[test]
    fn unterminated_strings_are_errors() {
        let (_, errors) = lex(&Source::new("t", "say \"abc\nsay \"\"\"x"));
        let kinds: Vec<_> = errors.into_iter().map(|e| *e.kind).collect();
        assert_eq!(kinds, [ErrorKind::UnterminatedString, ErrorKind::UnterminatedTextBlock]);
    }

    #[test]
    fn unexpected_characters_are_errors_and_lexing_goes_on() {
        let (tokens, errors) = lex(&Source::new("t", "a $$$ b \0 c"));
        assert_eq!(errors.len(), 2);
        assert_eq!(errors[0].span, Span::new(2, 5), "a run of them is one error");
        assert_eq!(tokens.len(), 6);
    }
}
