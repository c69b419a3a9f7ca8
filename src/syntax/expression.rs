//! The expression grammar, over the [`Parser`]'s cursor: sums, products (a factor beside
//! another multiplies), unary minus, powers, calls, tuples and units, nested at most
//! [`MAX_DEPTH`] deep.

use super::ast::{Expr, ExprKind, Name, Unit};
use super::lexer::TokenKind;
use super::parser::{Parser, Result};
use super::suggestion::suggest;
use crate::error::{Error, ErrorKind};
use crate::limits::MAX_DEPTH;
use crate::source::Span;
use crate::value::Operator;

impl Parser<'_> {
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
    pub(super) fn expr_with_unit(&mut self, depth: usize) -> Result<Expr> {
        let expr = self.sum(depth)?;
        Ok(match self.unit() {
            Some((unit, span)) => Expr { span: expr.span.to(span), kind: ExprKind::Unit(Box::new(expr), unit) },
            None => expr,
        })
    }
    pub(super) fn unit(&mut self) -> Option<(Unit, Span)> {
        let unit = Unit::from_word(self.peek_word()?)?;
        Some((unit, self.advance().span))
    }
    pub(super) fn deeper(&self, depth: usize) -> Result<usize> {
        if depth >= MAX_DEPTH {
            return Err(Error::new(self.peek().span, ErrorKind::TooDeep { limit: MAX_DEPTH }));
        }
        Ok(depth + 1)
    }
    /// `term (('+' | '-') term)*`, as one chain.
    pub(super) fn sum(&mut self, depth: usize) -> Result<Expr> {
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
    pub(super) fn term(&mut self, depth: usize) -> Result<Expr> {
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
    pub(super) fn starts_factor(&self) -> bool {
        match self.peek_kind() {
            TokenKind::LParen | TokenKind::Number(_) => true,
            TokenKind::Word(word) => Unit::from_word(word).is_none() && !self.stop_words.contains(&word.as_str()),
            _ => false,
        }
    }
    /// `('-' | '+') unary | power`
    pub(super) fn unary(&mut self, depth: usize) -> Result<Expr> {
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
    pub(super) fn power(&mut self, depth: usize) -> Result<Expr> {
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
    pub(super) fn atom(&mut self, depth: usize) -> Result<Expr> {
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
    pub(super) fn bare_atom(&mut self, depth: usize) -> Result<Expr> {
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
    pub(super) fn list(&mut self, depth: usize) -> Result<Vec<Expr>> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::Source;
    use crate::syntax::parser::parse_expression;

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
