//! Tokens → the syntax tree ([`crate::ast`]).
//!
//! One statement a line. A line that cannot be parsed gets one error and is skipped, and parsing
//! goes on with the next line, so a teacher sees every mistake of a file at once.

use crate::ast::{Axis, BinaryOp, Expr, ExprKind, Name, Script, Space, Statement, StatementKind, Text, Unit, Value};
use crate::error::{Error, ErrorKind};
use crate::lexer::{Token, TokenKind, lex};
use crate::source::{Source, Span};
use crate::suggestion::suggest;

/// The words a statement starts with.
pub const STATEMENTS: [&str; 9] = ["lesson", "say", "step", "frame", "vector", "rotate", "map", "slerp", "expect"];

/// How deeply expressions may nest; deeper is an error rather than a stack overflow.
pub const MAX_DEPTH: usize = 64;

/// The functions an expression may call, with their number of arguments.
pub const FUNCTIONS: [(&str, usize); 10] = [
    ("sqrt", 1),
    ("sin", 1),
    ("cos", 1),
    ("tan", 1),
    ("asin", 1),
    ("acos", 1),
    ("atan", 1),
    ("atan2", 2),
    ("abs", 1),
    ("exp", 1),
];

/// The named constants.
pub const CONSTANTS: [(&str, f64); 2] = [("pi", std::f64::consts::PI), ("tau", std::f64::consts::TAU)];

type Result<T> = std::result::Result<T, Error>;

/// Parses a lesson's text. Returns the statements that could be read and every error found.
#[must_use]
pub fn parse(source: &Source) -> (Script, Vec<Error>) {
    let (tokens, mut errors) = lex(source);
    let mut parser = Parser { tokens, pos: 0, errors: Vec::new() };
    let script = parser.script();
    errors.append(&mut parser.errors);
    errors.sort_by_key(|error| error.span.start);
    (script, errors)
}

struct Parser {
    tokens: Vec<Token>,
    pos: usize,
    errors: Vec<Error>,
}

impl Parser {
    fn peek(&self) -> &Token {
        &self.tokens[self.pos]
    }

    fn peek_kind(&self) -> &TokenKind {
        &self.peek().kind
    }

    fn advance(&mut self) -> Token {
        let token = self.tokens[self.pos].clone();
        if token.kind != TokenKind::Eof {
            self.pos += 1;
        }
        token
    }

    fn previous_end(&self) -> usize {
        self.pos.checked_sub(1).map_or(0, |i| self.tokens[i].span.end)
    }

    fn peek_word(&self) -> Option<&str> {
        match self.peek_kind() {
            TokenKind::Word(word) => Some(word),
            _ => None,
        }
    }

    /// An error at the next token, unless it is [`TokenKind::Invalid`]: that was reported
    /// when it was read.
    fn expected(&self, expected: impl Into<String>, candidates: &[&str]) -> Error {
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

    fn script(&mut self) -> Script {
        let mut statements = Vec::new();
        loop {
            match self.peek_kind() {
                TokenKind::Eof => break,
                TokenKind::Newline => {
                    self.advance();
                }
                _ => match self.statement() {
                    Ok(statement) => statements.push(statement),
                    Err(error) => {
                        if !self.line_has_invalid_token() {
                            self.errors.push(error);
                        }
                        self.skip_line();
                    }
                },
            }
        }
        Script { statements }
    }

    /// Whether the current line holds text the lexer could not read (and reported already);
    /// a grammar error on such a line would only repeat that.
    fn line_has_invalid_token(&self) -> bool {
        let start = self.tokens[..self.pos].iter().rposition(|t| t.kind == TokenKind::Newline).map_or(0, |i| i + 1);
        self.tokens[start..]
            .iter()
            .take_while(|t| !matches!(t.kind, TokenKind::Newline | TokenKind::Eof))
            .any(|t| t.kind == TokenKind::Invalid)
    }

    fn skip_line(&mut self) {
        while !matches!(self.peek_kind(), TokenKind::Newline | TokenKind::Eof) {
            self.advance();
        }
    }

    fn statement(&mut self) -> Result<Statement> {
        let start = self.peek().span.start;
        let Some(word) = self.peek_word().map(str::to_owned) else {
            return Err(self.expected("a statement", &[]));
        };
        let keyword_span = self.advance().span;
        let kind = match word.as_str() {
            "lesson" => StatementKind::Lesson(self.text()?),
            "say" => StatementKind::Say(self.text()?),
            "step" => StatementKind::Step(self.text()?),
            "frame" => self.frame()?,
            "vector" => self.vector()?,
            "rotate" => self.rotate()?,
            "map" => self.map()?,
            "slerp" => self.slerp()?,
            "expect" => self.expect()?,
            _ => {
                let suggestion = suggest(&word, STATEMENTS);
                return Err(Error::new(keyword_span, ErrorKind::UnknownStatement { found: word, suggestion }));
            }
        };
        let span = Span::new(start, self.previous_end());
        if !matches!(self.peek_kind(), TokenKind::Newline | TokenKind::Eof) {
            return Err(self.expected("the end of the line", &self.options_after(&kind)));
        }
        Ok(Statement { span, kind })
    }

    /// The optional words that may still follow a statement, for suggestions.
    fn options_after(&self, kind: &StatementKind) -> Vec<&'static str> {
        match kind {
            StatementKind::Rotate { .. } | StatementKind::Slerp { .. } => vec!["frames", "right"],
            StatementKind::Expect { .. } => vec!["within", "up"],
            StatementKind::Frame { .. } | StatementKind::Vector { .. } => vec!["at"],
            _ => Vec::new(),
        }
    }

    fn text(&mut self) -> Result<Text> {
        match self.peek_kind().clone() {
            TokenKind::Str(text) => Ok(Text { text, span: self.advance().span }),
            _ => Err(self.expected("a string in double quotes", &[])),
        }
    }

    fn name(&mut self, what: &str) -> Result<Name> {
        match self.peek_kind().clone() {
            TokenKind::Word(text) => Ok(Name { text, span: self.advance().span }),
            _ => Err(self.expected(format!("the name of {what}"), &[])),
        }
    }

    /// One of `words`, returned.
    fn keyword(&mut self, words: &[&'static str]) -> Result<&'static str> {
        if let Some(word) = self.peek_word()
            && let Some(found) = words.iter().find(|w| **w == word)
        {
            self.advance();
            return Ok(found);
        }
        Err(self.expected(one_of(words), words))
    }

    fn eat(&mut self, word: &str) -> bool {
        let found = self.peek_word() == Some(word);
        if found {
            self.advance();
        }
        found
    }

    fn eat_kind(&mut self, kind: &TokenKind) -> bool {
        let found = self.peek_kind() == kind;
        if found {
            self.advance();
        }
        found
    }

    fn frame(&mut self) -> Result<StatementKind> {
        let name = self.name("the new frame")?;
        let value =
            if self.eat_kind(&TokenKind::Equals) { Some(self.value("a quaternion (w, x, y, z)")?) } else { None };
        let at = self.at()?;
        Ok(StatementKind::Frame { name, value, at })
    }

    fn vector(&mut self) -> Result<StatementKind> {
        let name = self.name("the new vector")?;
        if !self.eat_kind(&TokenKind::Equals) {
            return Err(self.expected("`=` and the vector's value", &[]));
        }
        let value = self.value("a vector (x, y, z)")?;
        let at = self.at()?;
        Ok(StatementKind::Vector { name, value, at })
    }

    fn at(&mut self) -> Result<Option<Value>> {
        if !self.eat("at") {
            return Ok(None);
        }
        let (items, span) = self.tuple()?;
        Ok(Some(Value::Tuple(items, span)))
    }

    fn rotate(&mut self) -> Result<StatementKind> {
        let target = self.name("the frame or vector to rotate")?;
        let mut space = match self.keyword(&["global", "local"])? {
            "global" => Space::Global,
            _ => Space::Local,
        };
        let axis = self.axis()?;
        let angle = self.expr_with_unit(0)?;
        let mut frames = None;
        loop {
            if space == Space::Local && self.eat("right") {
                space = Space::LocalRight;
            } else if frames.is_none() && self.eat("frames") {
                frames = Some(self.expr_with_unit(0)?);
            } else {
                break;
            }
        }
        Ok(StatementKind::Rotate { target, space, axis, angle, frames })
    }

    fn map(&mut self) -> Result<StatementKind> {
        let frame = self.name("the frame whose axis is mapped")?;
        self.keyword(&["local"])?;
        let axis = self.axis()?;
        self.keyword(&["as"])?;
        let name = self.name("the new world vector")?;
        Ok(StatementKind::Map { frame, axis, name })
    }

    fn slerp(&mut self) -> Result<StatementKind> {
        let frame = self.name("the frame to move")?;
        self.keyword(&["to"])?;
        let target = self.name("the frame to move to")?;
        let frames = if self.eat("frames") { Some(self.expr_with_unit(0)?) } else { None };
        Ok(StatementKind::Slerp { frame, target, frames })
    }

    fn expect(&mut self) -> Result<StatementKind> {
        let name = self.name("the frame or vector to check")?;
        if !self.eat_kind(&TokenKind::Equals) {
            return Err(self.expected("`=` and the expected value", &[]));
        }
        let value = self.value("the expected value")?;
        let mut tolerance = None;
        let mut up_to_sign = false;
        loop {
            if tolerance.is_none() && self.eat("within") {
                tolerance = Some(self.expr_with_unit(0)?);
            } else if !up_to_sign && self.eat("up") {
                self.keyword(&["to"])?;
                self.keyword(&["sign"])?;
                up_to_sign = true;
            } else {
                break;
            }
        }
        Ok(StatementKind::Expect { name, value, tolerance, up_to_sign })
    }

    fn value(&mut self, what: &str) -> Result<Value> {
        match self.peek_kind() {
            TokenKind::LParen => {
                let (items, span) = self.tuple()?;
                Ok(Value::Tuple(items, span))
            }
            TokenKind::Word(_) => Ok(Value::Named(self.name(what)?)),
            _ => Err(self.expected(format!("{what}, or a name"), &[])),
        }
    }

    /// `( expr, expr, … )`
    fn tuple(&mut self) -> Result<(Vec<Expr>, Span)> {
        let open = self.peek().span;
        if !self.eat_kind(&TokenKind::LParen) {
            return Err(self.expected("`(`", &[]));
        }
        let mut items = vec![self.expr_with_unit(1)?];
        while self.eat_kind(&TokenKind::Comma) {
            items.push(self.expr_with_unit(1)?);
        }
        if !self.eat_kind(&TokenKind::RParen) {
            return Err(self.expected("`,` or `)`", &[]));
        }
        Ok((items, open.to(Span::new(open.start, self.previous_end()))))
    }

    fn axis(&mut self) -> Result<Axis> {
        match self.peek_kind().clone() {
            TokenKind::Word(word) => {
                let span = self.advance().span;
                Ok(match word.as_str() {
                    "x" => Axis::Basis(0, span),
                    "y" => Axis::Basis(1, span),
                    "z" => Axis::Basis(2, span),
                    _ => Axis::Named(Name { text: word, span }),
                })
            }
            TokenKind::LParen => {
                let (items, span) = self.tuple()?;
                Ok(Axis::Tuple(items, span))
            }
            _ => Err(self.expected("an axis: `x`, `y`, `z`, `(ax, ay, az)` or a vector's name", &[])),
        }
    }

    /// An expression, then a unit that applies to all of it: `pi/2 rad`.
    fn expr_with_unit(&mut self, depth: usize) -> Result<Expr> {
        let expr = self.expr(depth)?;
        Ok(match self.unit() {
            Some((unit, span)) => Expr { span: expr.span.to(span), kind: ExprKind::Unit(Box::new(expr), unit) },
            None => expr,
        })
    }

    fn unit(&mut self) -> Option<(Unit, Span)> {
        let unit = match self.peek_word()? {
            "deg" | "°" | "degrees" => Unit::Degrees,
            "rad" | "radians" => Unit::Radians,
            _ => return None,
        };
        Some((unit, self.advance().span))
    }

    fn deeper(&self, depth: usize) -> Result<usize> {
        if depth >= MAX_DEPTH {
            return Err(Error::new(self.peek().span, ErrorKind::TooDeep { limit: MAX_DEPTH }));
        }
        Ok(depth + 1)
    }

    /// `term (('+' | '-') term)*`
    fn expr(&mut self, depth: usize) -> Result<Expr> {
        let depth = self.deeper(depth)?;
        let mut left = self.term(depth)?;
        loop {
            let op = match self.peek_kind() {
                TokenKind::Plus => BinaryOp::Add,
                TokenKind::Minus => BinaryOp::Sub,
                _ => return Ok(left),
            };
            self.advance();
            let right = self.term(depth)?;
            left = binary(op, left, right);
        }
    }

    /// `unary (('*' | '/') unary)*`
    fn term(&mut self, depth: usize) -> Result<Expr> {
        let mut left = self.unary(depth)?;
        loop {
            let op = match self.peek_kind() {
                TokenKind::Star => BinaryOp::Mul,
                TokenKind::Slash => BinaryOp::Div,
                _ => return Ok(left),
            };
            self.advance();
            let right = self.unary(depth)?;
            left = binary(op, left, right);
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
            return Ok(binary(BinaryOp::Pow, base, exponent));
        }
        Ok(base)
    }

    /// A number (with a unit written against it, `90deg`), a constant, a call or `( … )`.
    fn atom(&mut self, depth: usize) -> Result<Expr> {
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
                    return Err(Error::new(
                        self.peek().span,
                        ErrorKind::Expected {
                            expected: "`deg` or `rad`".into(),
                            found: format!("`{word}`"),
                            suggestion,
                        },
                    ));
                }
                Ok(number)
            }
            TokenKind::Word(word) => {
                self.advance();
                let name = Name { text: word, span: token.span };
                if self.eat_kind(&TokenKind::LParen) {
                    let depth = self.deeper(depth)?;
                    let mut args = vec![self.expr_with_unit(depth)?];
                    while self.eat_kind(&TokenKind::Comma) {
                        args.push(self.expr_with_unit(depth)?);
                    }
                    if !self.eat_kind(&TokenKind::RParen) {
                        return Err(self.expected("`,` or `)`", &[]));
                    }
                    let span = token.span.to(Span::new(token.span.start, self.previous_end()));
                    return Ok(Expr { span, kind: ExprKind::Call(name, args) });
                }
                Ok(Expr { span: token.span, kind: ExprKind::Constant(name) })
            }
            TokenKind::LParen => {
                self.advance();
                let depth = self.deeper(depth)?;
                let inner = self.expr_with_unit(depth)?;
                if !self.eat_kind(&TokenKind::RParen) {
                    return Err(self.expected("`)`", &[]));
                }
                let span = token.span.to(Span::new(token.span.start, self.previous_end()));
                Ok(Expr { span, kind: inner.kind })
            }
            _ => Err(self.expected("a number", &[])),
        }
    }
}

fn binary(op: BinaryOp, left: Expr, right: Expr) -> Expr {
    Expr { span: left.span.to(right.span), kind: ExprKind::Binary(op, Box::new(left), Box::new(right)) }
}

/// "`a`", "`a` or `b`", "one of `a`, `b` or `c`".
fn one_of(words: &[&str]) -> String {
    let quoted: Vec<String> = words.iter().map(|w| format!("`{w}`")).collect();
    match quoted.as_slice() {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] if init.len() == 1 => format!("{} or {last}", init[0]),
        [init @ .., last] => format!("one of {} or {last}", init.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_ok(text: &str) -> Vec<StatementKind> {
        let (script, errors) = parse(&Source::new("t", text));
        assert_eq!(errors, []);
        script.statements.into_iter().map(|s| s.kind).collect()
    }

    fn errors(text: &str) -> Vec<ErrorKind> {
        parse(&Source::new("t", text)).1.into_iter().map(|e| *e.kind).collect()
    }

    #[test]
    fn every_form_of_the_issue_parses() {
        let text = r#"
lesson "Global X, then the new local Y, then the new local Z"
say "Markdown narration for the current step."
say """
A longer markdown block, kept as written.
"""
frame body                          # an orientation state
frame other = (0.5, 0.5, 0.5, 0.5)  # (w, x, y, z)
vector v = (0, 1, 0)
step "Rotate about global X by 90°"
rotate body global x 90deg
rotate body local y 90deg
rotate body local y 90deg right
rotate v global x 90deg
map body local z as z_world
slerp body to other frames 60
expect body = (0.5, 0.5, 0.5, 0.5)
expect z_world = (1, 0, 0) within 1e-12
expect body = (-0.5, -0.5, -0.5, -0.5) up to sign
rotate body global (1, 1, 0) pi/2 rad
rotate body global v -45deg
vector w = (1/2, sqrt(2)/2, -pi/4)
vector u = (cos(45deg), 0, 0)
"#;
        let statements = parse_ok(text);
        assert_eq!(statements.len(), 20);
        assert!(matches!(&statements[9], StatementKind::Rotate { space: Space::LocalRight, .. }));
        assert!(matches!(&statements[15], StatementKind::Expect { up_to_sign: true, .. }));
    }

    #[test]
    fn units_bind_to_a_touching_number_or_to_the_whole_expression() {
        let statements = parse_ok("rotate b global x pi/2 rad\nrotate b global x 1 + 45deg");
        let StatementKind::Rotate { angle, .. } = &statements[0] else { panic!() };
        assert!(matches!(angle.kind, ExprKind::Unit(_, Unit::Radians)));
        let StatementKind::Rotate { angle, .. } = &statements[1] else { panic!() };
        assert!(matches!(angle.kind, ExprKind::Binary(BinaryOp::Add, _, _)));
    }

    #[test]
    fn unknown_statements_get_a_suggestion() {
        assert_eq!(
            errors("rotat body global x 90deg"),
            [ErrorKind::UnknownStatement { found: "rotat".into(), suggestion: Some("rotate".into()) }]
        );
    }

    #[test]
    fn every_bad_line_is_reported() {
        let found = errors(
            "frame body\nrotate body globl x 90deg\nrotate body global x 90deg extra\nexpect body (1, 0, 0, 0)\n",
        );
        assert_eq!(found.len(), 3, "{found:?}");
        assert!(matches!(&found[0], ErrorKind::Expected { suggestion: Some(s), .. } if s == "global"));
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_crash() {
        let text = format!("vector v = ({}1{}, 0, 0)", "(".repeat(10_000), ")".repeat(10_000));
        assert_eq!(errors(&text), [ErrorKind::TooDeep { limit: MAX_DEPTH }]);
        let text = format!("vector v = ({}1, 0, 0)", "-".repeat(10_000));
        assert_eq!(errors(&text), [ErrorKind::TooDeep { limit: MAX_DEPTH }]);
    }

    #[test]
    fn a_bad_character_is_reported_once() {
        assert_eq!(errors("rotate body global x 90deg $"), [ErrorKind::UnexpectedCharacter('$')]);
    }
}
