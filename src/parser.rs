//! Tokens → the syntax tree ([`crate::ast`]).
//!
//! One statement a line. A line that cannot be parsed gets one error and is skipped, and parsing
//! goes on with the next line, so a teacher sees every mistake of a file at once.

use crate::ast::{
    BinaryOp, EulerOrder, Expr, ExprKind, Method, Name, Narration, Plotted, Relation, Rotation, Script, Space,
    Statement, StatementKind, Text, Unit,
};
use crate::error::{Error, ErrorKind};
use crate::lexer::{Token, TokenKind, lex, lex_range};
use crate::source::{Source, Span};
use crate::suggestion::suggest;

/// The words a statement starts with.
pub const STATEMENTS: [&str; 18] = [
    "lesson",
    "say",
    "step",
    "frame",
    "vector",
    "let",
    "symbol",
    "rotate",
    "multiply",
    "map",
    "euler",
    "slerp",
    "interpolate",
    "plot",
    "expand",
    "drift",
    "ask",
    "expect",
];

/// Words that end an expression: they belong to the statement around it, so `q frames 30` is not
/// read as a product of `q` and `frames`.
pub const KEYWORDS: [&str; 24] = [
    "answer",
    "hint",
    "at",
    "color",
    "in",
    "as",
    "by",
    "to",
    "frames",
    "right",
    "within",
    "up",
    "long",
    "components",
    "every",
    "steps",
    "about",
    "global",
    "local",
    "deg",
    "rad",
    "°",
    "degrees",
    "radians",
];

/// How deeply expressions may nest; deeper is an error rather than a stack overflow.
pub const MAX_DEPTH: usize = 64;

type Result<T> = std::result::Result<T, Error>;

/// Parses a lesson's text. Returns the statements that could be read and every error found.
#[must_use]
pub fn parse(source: &Source) -> (Script, Vec<Error>) {
    let (tokens, mut errors) = lex(source);
    let mut parser = Parser { source, tokens, pos: 0, errors: Vec::new() };
    let script = parser.script();
    errors.append(&mut parser.errors);
    errors.sort_by_key(|error| error.span.start);
    (script, errors)
}

struct Parser<'a> {
    source: &'a Source,
    tokens: Vec<Token>,
    pos: usize,
    errors: Vec<Error>,
}

impl Parser<'_> {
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

    fn at_end_of_line(&self) -> bool {
        matches!(self.peek_kind(), TokenKind::Newline | TokenKind::Eof)
    }

    /// An error at the next token.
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
                        // Text the lexer could not read was reported already; a grammar error
                        // on its line would only repeat that.
                        if !self.line_has_invalid_token() {
                            self.errors.push(error);
                        }
                        if self.errors.len() >= crate::evaluator::MAX_ERRORS {
                            break;
                        }
                        self.skip_line();
                    }
                },
            }
        }
        Script { statements }
    }

    fn line_has_invalid_token(&self) -> bool {
        let start = self.tokens[..self.pos].iter().rposition(|t| t.kind == TokenKind::Newline).map_or(0, |i| i + 1);
        self.tokens[start..]
            .iter()
            .take_while(|t| !matches!(t.kind, TokenKind::Newline | TokenKind::Eof))
            .any(|t| t.kind == TokenKind::Invalid)
    }

    fn skip_line(&mut self) {
        while !self.at_end_of_line() {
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
            "say" => StatementKind::Say(self.narration()?),
            "step" => StatementKind::Step(self.text()?),
            "frame" => self.frame()?,
            "vector" => self.vector()?,
            "let" => {
                let (name, value) = self.definition("the value")?;
                StatementKind::Let { name, value }
            }
            "symbol" => {
                let (name, value) = self.definition("the symbol")?;
                StatementKind::Symbol { name, value }
            }
            "rotate" => self.rotate()?,
            "multiply" => self.multiply()?,
            "map" => self.map()?,
            "euler" => self.euler()?,
            "slerp" => self.interpolate(Some(Method::Slerp))?,
            "interpolate" => self.interpolate(None)?,
            "plot" => self.plot()?,
            "expand" => self.expand()?,
            "drift" => self.drift()?,
            "ask" => self.ask()?,
            "expect" => self.expect()?,
            _ => {
                let suggestion = suggest(&word, STATEMENTS);
                return Err(Error::new(keyword_span, ErrorKind::UnknownStatement { found: word, suggestion }));
            }
        };
        let span = Span::new(start, self.previous_end());
        if !self.at_end_of_line() {
            return Err(self.expected("the end of the line", options_after(&kind)));
        }
        Ok(Statement { span, kind })
    }

    fn text(&mut self) -> Result<Text> {
        match self.peek_kind().clone() {
            TokenKind::Str(text) => Ok(Text { text, span: self.advance().span }),
            _ => Err(self.expected("a string in double quotes", &[])),
        }
    }

    /// A string whose `{{ expression }}` placeholders are parsed as expressions.
    fn narration(&mut self) -> Result<Narration> {
        let Text { text, span } = self.text()?;
        let raw = self.source.slice(span);
        let mut values = Vec::new();
        let mut rest = 0;
        while let Some(open) = raw[rest..].find("{{") {
            let inner_start = rest + open + 2;
            let Some(close) = raw[inner_start..].find("}}") else {
                let at = span.start + rest + open;
                return Err(Error::new(Span::new(at, at + 2), ErrorKind::UnclosedPlaceholder));
            };
            let inner_end = inner_start + close;
            values.push(self.placeholder(span.start + inner_start, span.start + inner_end)?);
            rest = inner_end + 2;
        }
        let pieces = split_placeholders(&text);
        if pieces.len() != values.len() + 1 {
            // Escapes inside a placeholder made the written and the read text disagree.
            return Err(Error::new(span, ErrorKind::UnclosedPlaceholder));
        }
        Ok(Narration { pieces, values, span })
    }

    fn placeholder(&mut self, start: usize, end: usize) -> Result<Expr> {
        let (tokens, errors) = lex_range(self.source.text(), start, end);
        if let Some(error) = errors.into_iter().next() {
            return Err(error);
        }
        let mut inner = Parser { source: self.source, tokens, pos: 0, errors: Vec::new() };
        if inner.at_end_of_line() {
            return Err(inner.expected("an expression", &[]));
        }
        let expr = inner.expr_with_unit(0)?;
        if !inner.at_end_of_line() {
            return Err(inner.expected("`}}`", &[]));
        }
        Ok(expr)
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

    fn equals(&mut self, what: &str) -> Result<()> {
        if self.eat_kind(&TokenKind::Equals) { Ok(()) } else { Err(self.expected(format!("`=` and {what}"), &[])) }
    }

    /// `NAME = EXPR`
    fn definition(&mut self, what: &str) -> Result<(Name, Expr)> {
        let name = self.name(what)?;
        self.equals("its value")?;
        Ok((name, self.expr_with_unit(0)?))
    }

    fn frame(&mut self) -> Result<StatementKind> {
        let name = self.name("the new frame")?;
        let value = if self.eat_kind(&TokenKind::Equals) { Some(self.expr_with_unit(0)?) } else { None };
        let at = if self.eat("at") { Some(self.expr_with_unit(0)?) } else { None };
        Ok(StatementKind::Frame { name, value, at })
    }

    fn vector(&mut self) -> Result<StatementKind> {
        let name = self.name("the new vector")?;
        self.equals("the vector's value")?;
        let value = self.expr_with_unit(0)?;
        let (mut frame, mut at, mut color) = (None, None, None);
        loop {
            if frame.is_none() && self.eat("in") {
                frame = Some(self.name("the frame whose coordinates these are")?);
            } else if at.is_none() && self.eat("at") {
                at = Some(self.expr_with_unit(0)?);
            } else if color.is_none() && self.eat("color") {
                color = Some(self.name("a colour")?);
            } else {
                break;
            }
        }
        Ok(StatementKind::Vector { name, value, frame, at, color })
    }

    fn frames_option(&mut self) -> Result<Option<Expr>> {
        Ok(if self.eat("frames") { Some(self.expr_with_unit(0)?) } else { None })
    }

    fn rotate(&mut self) -> Result<StatementKind> {
        let target = self.name("the frame or vector to rotate")?;
        let how = match self.keyword(&["global", "local", "by"])? {
            "by" => {
                let quaternion = self.expr_with_unit(0)?;
                Rotation::By { quaternion, right: self.eat("right") }
            }
            space => {
                let axis = self.axis()?;
                let angle = self.expr_with_unit(0)?;
                let space = match space {
                    "global" => Space::Global,
                    _ if self.eat("right") => Space::LocalRight,
                    _ => Space::Local,
                };
                Rotation::Axis { space, axis, angle }
            }
        };
        let frames = self.frames_option()?;
        Ok(StatementKind::Rotate { target, how, frames })
    }

    fn multiply(&mut self) -> Result<StatementKind> {
        let target = self.name("the vector to multiply")?;
        self.keyword(&["by"])?;
        let by = self.expr_with_unit(0)?;
        let frames = self.frames_option()?;
        Ok(StatementKind::Multiply { target, by, frames })
    }

    fn map(&mut self) -> Result<StatementKind> {
        let frame = self.name("the frame whose axis is mapped")?;
        self.keyword(&["local"])?;
        let axis = self.axis()?;
        self.keyword(&["as"])?;
        let name = self.name("the new world vector")?;
        let color = if self.eat("color") { Some(self.name("a colour")?) } else { None };
        Ok(StatementKind::Map { frame, axis, name, color })
    }

    fn euler(&mut self) -> Result<StatementKind> {
        let frame = self.name("the frame to turn")?;
        let order = match self.keyword(&["extrinsic", "intrinsic"])? {
            "extrinsic" => EulerOrder::Extrinsic,
            _ => EulerOrder::Intrinsic,
        };
        let sequence = self.name("an axis sequence such as `xyz` or `zxz`")?;
        let angles = self.atom(0)?;
        let frames = self.frames_option()?;
        Ok(StatementKind::Euler { frame, order, sequence, angles, frames })
    }

    fn interpolate(&mut self, method: Option<Method>) -> Result<StatementKind> {
        let frame = self.name("the frame to move")?;
        self.keyword(&["to"])?;
        let target = self.name("the frame to move to")?;
        let method = match method {
            Some(method) => method,
            None => {
                self.keyword(&["by"])?;
                match self.keyword(&["slerp", "nlerp", "lerp", "euler"])? {
                    "slerp" => Method::Slerp,
                    "nlerp" => Method::Nlerp,
                    "lerp" => Method::Lerp,
                    _ => Method::Euler(self.name("an axis sequence such as `xyz`")?),
                }
            }
        };
        let (mut long, mut frames) = (false, None);
        loop {
            if !long && self.eat("long") {
                long = true;
            } else if frames.is_none() && self.eat("frames") {
                frames = Some(self.expr_with_unit(0)?);
            } else {
                break;
            }
        }
        Ok(StatementKind::Interpolate { frame, target, method, long, frames })
    }

    fn plot(&mut self) -> Result<StatementKind> {
        let frame = self.name("the frame to plot")?;
        let quantity = match self.keyword(&["speed", "norm"])? {
            "speed" => Plotted::Speed,
            _ => Plotted::Norm,
        };
        Ok(StatementKind::Plot { frame, quantity })
    }

    fn expand(&mut self) -> Result<StatementKind> {
        let expr = self.expr_with_unit(0)?;
        let (mut components, mut name) = (false, None);
        loop {
            if !components && self.eat("components") {
                components = true;
            } else if name.is_none() && self.eat("as") {
                name = Some(self.name("the result")?);
            } else {
                break;
            }
        }
        Ok(StatementKind::Expand { expr, components, name })
    }

    fn drift(&mut self) -> Result<StatementKind> {
        let name = self.name("the frame that shows the drift")?;
        self.keyword(&["about"])?;
        let axis = self.axis()?;
        self.keyword(&["by"])?;
        let angle = self.expr_with_unit(0)?;
        self.keyword(&["steps"])?;
        let steps = self.expr_with_unit(0)?;
        let every = if self.eat("every") { Some(self.expr_with_unit(0)?) } else { None };
        Ok(StatementKind::Drift { name, axis, angle, steps, every })
    }

    fn ask(&mut self) -> Result<StatementKind> {
        let question = self.text()?;
        self.keyword(&["answer"])?;
        let answer = self.expr_with_unit(0)?;
        let (mut tolerance, mut hint) = (None, None);
        loop {
            if tolerance.is_none() && self.eat("within") {
                tolerance = Some(self.expr_with_unit(0)?);
            } else if hint.is_none() && self.eat("hint") {
                hint = Some(self.narration()?);
            } else {
                break;
            }
        }
        Ok(StatementKind::Ask { question, answer, tolerance, hint })
    }

    fn expect(&mut self) -> Result<StatementKind> {
        let left = self.expr_with_unit(0)?;
        let relation = match self.peek_kind() {
            TokenKind::Equals => Relation::Equal,
            TokenKind::Less => Relation::Less,
            TokenKind::Greater => Relation::Greater,
            _ => return Err(self.expected("`=`, `<` or `>`", &[])),
        };
        self.advance();
        let right = self.expr_with_unit(0)?;
        let (mut tolerance, mut up_to_sign) = (None, false);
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
        Ok(StatementKind::Expect { left, relation, right, tolerance, up_to_sign })
    }

    /// An axis: `x`, `y`, `z`, `(ax, ay, az)`, a vector's name, or any expression in parentheses.
    /// Only an atom, so that `rotate body global v -45deg` is not read as `v - 45deg`.
    fn axis(&mut self) -> Result<Expr> {
        match self.peek_kind() {
            TokenKind::Word(_) | TokenKind::LParen => self.atom(0),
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

    /// `unary (('*' | '/') unary | unary)*`: two factors side by side multiply, `b i`.
    fn term(&mut self, depth: usize) -> Result<Expr> {
        let mut left = self.unary(depth)?;
        loop {
            let op = match self.peek_kind() {
                TokenKind::Star => BinaryOp::Mul,
                TokenKind::Slash => BinaryOp::Div,
                _ if self.starts_factor() && juxtaposable(&left) => {
                    let right = self.power(depth)?;
                    left = binary(BinaryOp::Mul, left, right);
                    continue;
                }
                _ => return Ok(left),
            };
            self.advance();
            let right = self.unary(depth)?;
            left = binary(op, left, right);
        }
    }

    /// Whether the next token starts a factor written next to the previous one.
    fn starts_factor(&self) -> bool {
        match self.peek_kind() {
            TokenKind::LParen | TokenKind::Number(_) => true,
            TokenKind::Word(word) => !KEYWORDS.contains(&word.as_str()),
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
            return Ok(binary(BinaryOp::Pow, base, exponent));
        }
        Ok(base)
    }

    /// A number (with a unit written against it, `90deg`), a name, a call `f(…)` (the
    /// parenthesis against the name), `( … )` or a tuple `(a, b, …)`.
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
pub fn parse_expression(source: &Source) -> std::result::Result<Expr, Vec<Error>> {
    let (tokens, errors) = lex(source);
    if !errors.is_empty() {
        return Err(errors);
    }
    let mut parser = Parser { source, tokens, pos: 0, errors: Vec::new() };
    while parser.eat_kind(&TokenKind::Newline) {}
    if parser.peek_kind() == &TokenKind::Eof {
        return Err(vec![parser.expected("a value", &[])]);
    }
    let expr = parser.expr_with_unit(0).map_err(|e| vec![e])?;
    while parser.eat_kind(&TokenKind::Newline) {}
    if parser.peek_kind() != &TokenKind::Eof {
        return Err(vec![parser.expected("the end of the answer", &[])]);
    }
    Ok(expr)
}

/// The optional words that may still follow a statement, for suggestions.
fn options_after(kind: &StatementKind) -> &'static [&'static str] {
    match kind {
        StatementKind::Rotate { .. } => &["frames", "right"],
        StatementKind::Multiply { .. } | StatementKind::Euler { .. } => &["frames"],
        StatementKind::Interpolate { .. } => &["frames", "long"],
        StatementKind::Expect { .. } => &["within", "up"],
        StatementKind::Ask { .. } => &["within", "hint"],
        StatementKind::Frame { .. } => &["at"],
        StatementKind::Vector { .. } => &["at", "in", "color"],
        StatementKind::Map { .. } => &["color"],
        StatementKind::Expand { .. } => &["components", "as"],
        StatementKind::Drift { .. } => &["every"],
        _ => &[],
    }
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
    match &left.kind {
        ExprKind::Binary(BinaryOp::Mul, _, right) => juxtaposable(right),
        ExprKind::Tuple(_) | ExprKind::Unit(..) => false,
        _ => true,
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
        [first, second] => format!("{first} or {second}"),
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
    fn every_form_of_the_worked_example_issue_parses() {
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
        assert!(matches!(
            &statements[9],
            StatementKind::Rotate { how: Rotation::Axis { space: Space::LocalRight, .. }, .. }
        ));
        assert!(matches!(&statements[15], StatementKind::Expect { up_to_sign: true, .. }));
        // `v -45deg` is the axis v and the angle -45°, not a difference.
        let StatementKind::Rotate { how: Rotation::Axis { axis, angle, .. }, .. } = &statements[17] else { panic!() };
        assert!(matches!(&axis.kind, ExprKind::Name(n) if n.text == "v"));
        assert!(matches!(angle.kind, ExprKind::Negate(_)));
    }

    #[test]
    fn units_bind_to_a_touching_number_or_to_the_whole_expression() {
        let statements = parse_ok("rotate b global x pi/2 rad\nrotate b global x 1 + 45deg");
        let StatementKind::Rotate { how: Rotation::Axis { angle, .. }, .. } = &statements[0] else { panic!() };
        assert!(matches!(angle.kind, ExprKind::Unit(_, Unit::Radians)));
        let StatementKind::Rotate { how: Rotation::Axis { angle, .. }, .. } = &statements[1] else { panic!() };
        assert!(matches!(angle.kind, ExprKind::Binary(BinaryOp::Add, _, _)));
    }

    #[test]
    fn factors_side_by_side_multiply_but_keywords_end_an_expression() {
        let statements = parse_ok("let p = (a + b i) j\nrotate v by q(x, 90deg) frames 30\nlet c = f (1)");
        let StatementKind::Let { value, .. } = &statements[0] else { panic!() };
        assert!(matches!(value.kind, ExprKind::Binary(BinaryOp::Mul, _, _)));
        assert!(matches!(&statements[1], StatementKind::Rotate { how: Rotation::By { .. }, frames: Some(_), .. }));
        // A parenthesis apart from a name multiplies; against it, it calls.
        let StatementKind::Let { value, .. } = &statements[2] else { panic!() };
        assert!(matches!(value.kind, ExprKind::Binary(BinaryOp::Mul, _, _)));
    }

    #[test]
    fn narration_placeholders_are_expressions() {
        let statements = parse_ok("say \"q is {{ q(x, 90deg) }} and {{1/2}}.\"");
        let StatementKind::Say(narration) = &statements[0] else { panic!() };
        assert_eq!(narration.pieces, ["q is ", " and ", "."]);
        assert_eq!(narration.values.len(), 2);
        assert_eq!(errors("say \"open {{ 1 \""), [ErrorKind::UnclosedPlaceholder]);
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
