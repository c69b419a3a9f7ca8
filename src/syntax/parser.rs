//! Tokens → syntax: the primitives every statement's parser is built from (names, strings,
//! narration, keywords), and expressions with their precedence.
//!
//! Expressions nest at most [`MAX_DEPTH`] deep (brackets, signs, powers, calls); a chain of
//! terms is a list, so no input within the file limit can overflow the stack.

use super::ast::{Expr, ExprKind, Name, Narration, NumberFormat, Text, Unit};
use super::lexer::{Token, TokenKind, lex, lex_range};
use super::suggestion::suggest;
use crate::error::{Error, ErrorKind};
use crate::limits::MAX_DEPTH;
use crate::source::{Source, Span};
use crate::value::Operator;

/// The result of parsing one part.
pub type Result<T> = std::result::Result<T, Error>;

/// A cursor over the tokens of a lesson, or of one `{{ … }}` placeholder.
pub struct Parser<'a> {
    source: &'a Source,
    tokens: Vec<Token>,
    pos: usize,
    /// Words that end an expression, because they belong to the statement around it.
    stop_words: &'a [&'static str],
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

    /// An axis: `x`, `y`, `z`, `(ax, ay, az)`, a vector's name, or any expression in parentheses.
    /// Only an atom, so that `rotate body global v -45deg` is not read as `v - 45deg`.
    ///
    /// # Errors
    ///
    /// If no atom is next.
    pub fn axis(&mut self) -> Result<Expr> {
        match self.peek_kind() {
            TokenKind::Word(_) | TokenKind::LParen => self.atom(0),
            _ => Err(self.expected("an axis: `x`, `y`, `z`, `(ax, ay, az)` or a vector's name", &[])),
        }
    }

    /// A tuple or another atom, such as the three angles of an `euler` statement.
    ///
    /// # Errors
    ///
    /// If no atom is next.
    pub fn tuple(&mut self) -> Result<Expr> {
        self.atom(0)
    }

    /// An expression, then a unit that applies to all of it: `pi/2 rad`.
    ///
    /// # Errors
    ///
    /// If the tokens are not an expression, or nest too deep.
    pub fn expr(&mut self) -> Result<Expr> {
        self.expr_with_unit(0)
    }

    fn expr_with_unit(&mut self, depth: usize) -> Result<Expr> {
        let expr = self.sum(depth)?;
        Ok(match self.unit() {
            Some((unit, span)) => Expr { span: expr.span.to(span), kind: ExprKind::Unit(Box::new(expr), unit) },
            None => expr,
        })
    }

    fn unit(&mut self) -> Option<(Unit, Span)> {
        let unit = Unit::from_word(self.peek_word()?)?;
        Some((unit, self.advance().span))
    }

    fn deeper(&self, depth: usize) -> Result<usize> {
        if depth >= MAX_DEPTH {
            return Err(Error::new(self.peek().span, ErrorKind::TooDeep { limit: MAX_DEPTH }));
        }
        Ok(depth + 1)
    }

    /// `term (('+' | '-') term)*`, as one chain.
    fn sum(&mut self, depth: usize) -> Result<Expr> {
        let depth = self.deeper(depth)?;
        let first = self.term(depth)?;
        let mut rest = Vec::new();
        loop {
            let op = match self.peek_kind() {
                TokenKind::Plus => Operator::Add,
                TokenKind::Minus => Operator::Sub,
                _ => return Ok(chain(first, rest)),
            };
            self.advance();
            rest.push((op, self.term(depth)?));
        }
    }

    /// `unary (('*' | '/') unary | power)*`, as one chain: two factors side by side multiply,
    /// `b i`.
    fn term(&mut self, depth: usize) -> Result<Expr> {
        let first = self.unary(depth)?;
        let mut rest: Vec<(Operator, Expr)> = Vec::new();
        loop {
            let op = match self.peek_kind() {
                TokenKind::Star => Operator::Mul,
                TokenKind::Slash => Operator::Div,
                _ if self.starts_factor() && juxtaposable(rest.last().map_or(&first, |(_, last)| last)) => {
                    let right = self.power(depth)?;
                    rest.push((Operator::Mul, right));
                    continue;
                }
                _ => return Ok(chain(first, rest)),
            };
            self.advance();
            rest.push((op, self.unary(depth)?));
        }
    }

    /// Whether the next token starts a factor written next to the previous one.
    fn starts_factor(&self) -> bool {
        match self.peek_kind() {
            TokenKind::LParen | TokenKind::Number(_) => true,
            TokenKind::Word(word) => Unit::from_word(word).is_none() && !self.stop_words.contains(&word.as_str()),
            _ => false,
        }
    }

    /// `('-' | '+') unary | power`
    fn unary(&mut self, depth: usize) -> Result<Expr> {
        let start = self.peek().span;
        match self.peek_kind() {
            TokenKind::Minus => {
                self.advance();
                let depth = self.deeper(depth)?;
                let operand = self.unary(depth)?;
                Ok(Expr { span: start.to(operand.span), kind: ExprKind::Negate(Box::new(operand)) })
            }
            TokenKind::Plus => {
                self.advance();
                let depth = self.deeper(depth)?;
                self.unary(depth)
            }
            _ => self.power(depth),
        }
    }

    /// `atom ['^' unary]`
    fn power(&mut self, depth: usize) -> Result<Expr> {
        let base = self.atom(depth)?;
        if self.eat_kind(&TokenKind::Caret) {
            let depth = self.deeper(depth)?;
            let exponent = self.unary(depth)?;
            let span = base.span.to(exponent.span);
            return Ok(Expr { span, kind: ExprKind::Power(Box::new(base), Box::new(exponent)) });
        }
        Ok(base)
    }

    /// A number (with a unit written against it, `90deg`), a name, a call `f(…)` (the
    /// parenthesis against the name), `( … )` or a tuple `(a, b, …)`.
    fn atom(&mut self, depth: usize) -> Result<Expr> {
        let mut expr = self.bare_atom(depth)?;
        // `v.x`, `euler_angles(q, intrinsic, zyx).2`: a component of what precedes, each one a
        // level deeper, so that a run of them cannot nest past the limit.
        let mut depth = depth;
        while self.eat_kind(&TokenKind::Dot) {
            depth = self.deeper(depth)?;
            let token = self.peek().clone();
            let text = match &token.kind {
                TokenKind::Word(word) => word.clone(),
                #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "a whole number, checked")]
                TokenKind::Number(n) if n.fract() == 0.0 && *n >= 0.0 && *n < 1e6 => (*n as u64).to_string(),
                _ => return Err(self.expected("a component after `.`, such as `x`, `w` or `2`", &[])),
            };
            self.advance();
            let name = Name { text, span: token.span };
            expr = Expr { span: expr.span.to(token.span), kind: ExprKind::Component(Box::new(expr), name) };
        }
        Ok(expr)
    }

    fn bare_atom(&mut self, depth: usize) -> Result<Expr> {
        let token = self.peek().clone();
        match token.kind {
            TokenKind::Number(value) => {
                self.advance();
                let number = Expr { span: token.span, kind: ExprKind::Number(value) };
                let touching = self.peek().span.start == token.span.end;
                if touching && let Some((unit, span)) = self.unit() {
                    return Ok(Expr { span: token.span.to(span), kind: ExprKind::Unit(Box::new(number), unit) });
                }
                if touching && let TokenKind::Word(word) = self.peek_kind() {
                    let suggestion = suggest(word, ["deg", "rad"]);
                    let found = format!("`{word}`");
                    let expected = "`deg` or `rad`".into();
                    return Err(Error::new(self.peek().span, ErrorKind::Expected { expected, found, suggestion }));
                }
                Ok(number)
            }
            TokenKind::Word(word) => {
                self.advance();
                let name = Name { text: word, span: token.span };
                let touching = self.peek().span.start == token.span.end;
                if touching && self.peek_kind() == &TokenKind::LParen {
                    self.advance();
                    let depth = self.deeper(depth)?;
                    let args = self.list(depth)?;
                    let span = token.span.to(Span::new(token.span.start, self.previous_end()));
                    return Ok(Expr { span, kind: ExprKind::Call(name, args) });
                }
                Ok(Expr { span: token.span, kind: ExprKind::Name(name) })
            }
            TokenKind::LParen => {
                self.advance();
                let depth = self.deeper(depth)?;
                let mut items = self.list(depth)?;
                let span = token.span.to(Span::new(token.span.start, self.previous_end()));
                if items.len() == 1 {
                    let inner = items.pop().expect("one item");
                    return Ok(Expr { span, kind: inner.kind });
                }
                Ok(Expr { span, kind: ExprKind::Tuple(items) })
            }
            _ => Err(self.expected("a number, a name or `(`", &[])),
        }
    }

    /// `expr, expr, … )`, after the opening parenthesis.
    fn list(&mut self, depth: usize) -> Result<Vec<Expr>> {
        let mut items = vec![self.expr_with_unit(depth)?];
        while self.eat_kind(&TokenKind::Comma) {
            items.push(self.expr_with_unit(depth)?);
        }
        if !self.eat_kind(&TokenKind::RParen) {
            return Err(self.expected("`,` or `)`", &[]));
        }
        Ok(items)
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

/// Whether a factor may follow `left` with nothing between: not after a tuple or an angle with
/// its unit, so that `90deg frame 30` and `(1, 0, 0) withn 1e-9` are the typos they look like.
fn juxtaposable(left: &Expr) -> bool {
    let mut last = left;
    loop {
        match &last.kind {
            ExprKind::Chain(_, rest) => match rest.last() {
                Some((Operator::Mul, factor)) => last = factor,
                _ => return true,
            },
            ExprKind::Tuple(_) | ExprKind::Unit(..) => return false,
            _ => return true,
        }
    }
}

/// One term, or a chain of them.
fn chain(first: Expr, rest: Vec<(Operator, Expr)>) -> Expr {
    match rest.last() {
        None => first,
        Some((_, last)) => {
            let span = first.span.to(last.span);
            Expr { span, kind: ExprKind::Chain(Box::new(first), rest) }
        }
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    fn expression(text: &str) -> Expr {
        parse_expression(&Source::new("t", text), &["frames"]).unwrap()
    }

    #[test]
    fn units_bind_to_a_touching_number_or_to_the_whole_expression() {
        assert!(matches!(expression("pi/2 rad").kind, ExprKind::Unit(_, Unit::Radians)));
        assert!(matches!(expression("1 + 45deg").kind, ExprKind::Chain(..)));
    }

    #[test]
    fn factors_side_by_side_multiply_and_a_call_touches_its_parenthesis() {
        let ExprKind::Chain(_, rest) = expression("(a + b i) j").kind else { panic!() };
        assert_eq!(rest[0].0, Operator::Mul);
        assert!(matches!(expression("f(1)").kind, ExprKind::Call(..)));
        assert!(matches!(expression("f (1)").kind, ExprKind::Chain(..)));
    }

    #[test]
    fn a_chain_is_one_list_however_long() {
        let text = vec!["1"; 200_000].join(" + ");
        let ExprKind::Chain(_, rest) = expression(&text).kind else { panic!() };
        assert_eq!(rest.len(), 199_999);
        let text = vec!["i"; 200_000].join(" ");
        let ExprKind::Chain(_, rest) = expression(&text).kind else { panic!() };
        assert_eq!(rest.len(), 199_999);
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_crash() {
        let source = Source::new("t", &format!("({}1{}, 0, 0)", "(".repeat(10_000), ")".repeat(10_000)));
        let errors = parse_expression(&source, &[]).unwrap_err();
        assert_eq!(*errors[0].kind, ErrorKind::TooDeep { limit: MAX_DEPTH });
        let source = Source::new("t", &format!("({}1, 0, 0)", "-".repeat(10_000)));
        let errors = parse_expression(&source, &[]).unwrap_err();
        assert_eq!(*errors[0].kind, ErrorKind::TooDeep { limit: MAX_DEPTH });
    }
}
