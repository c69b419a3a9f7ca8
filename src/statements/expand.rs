//! `expand PRODUCT`: a product of quaternions written out term by term into the narration.

use std::fmt::Write as _;

use glam::DQuat;

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::{Entity, Evaluator};
use crate::format::short;
use crate::limits::{MAX_EXPAND_FACTORS, MAX_EXPAND_POWER, MAX_EXPAND_TERMS};
use crate::math::symbolic::{Poly, Quat, Symbol, component_form, partial_product};
use crate::syntax::ast::{Expr, ExprKind, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;
use crate::value::{Operator, Value};

/// `expand PRODUCT [components] [as NAME]`
#[derive(Debug, Clone, PartialEq)]
pub struct Expand {
    /// The product to expand.
    pub product: Expr,
    /// Whether to show the component form too.
    pub components: bool,
    /// A name for the result.
    pub name: Option<Name>,
}

impl Statement for Expand {
    const SYNTAX: Syntax = Syntax {
        keyword: "expand",
        forms: &["expand PRODUCT [components] [as NAME]"],
        summary: "writes a product of quaternions into the narration term by term, as section 6 of the note does",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let product = p.expr()?;
        let (mut components, mut name) = (false, None);
        loop {
            if !components && p.eat("components") {
                components = true;
            } else if name.is_none() && p.eat("as") {
                name = Some(p.name("the result")?);
            } else {
                break;
            }
        }
        Ok(Self { product, components, name })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let symbols = ev.symbols();
        let expansion = expand(&self.product, &symbols, self.components, &|e| ev.value(e))?;
        ev.say(&expansion.markdown);
        if let Some(name) = &self.name {
            let definition = ev.source().slice(self.product.span).to_owned();
            ev.define_value(name, Entity::Let(Value::Quat(expansion.value)), &definition)?;
        }
        Ok(())
    }
}

/// What `expand` writes and computes.
#[derive(Debug, Clone, PartialEq)]
pub struct Expansion {
    /// The derivation, in markdown.
    pub markdown: String,
    /// The product with the symbols' values substituted.
    pub value: DQuat,
}

/// Expands `expr`, a product of quaternions whose coefficients are numbers or `symbols`.
/// Parts that are neither (calls, angles, other names) are computed by `numeric` and enter as
/// numbers.
///
/// # Errors
///
/// If a part cannot be a quaternion coefficient, `numeric` fails, or the product is too large
/// to write out.
pub fn expand(
    expr: &Expr,
    symbols: &[Symbol],
    components: bool,
    numeric: &dyn Fn(&Expr) -> Result<Value, Error>,
) -> Result<Expansion, Error> {
    let converter = Converter { symbols, numeric };
    let factors = factors(expr);
    if factors.len() > MAX_EXPAND_FACTORS {
        return Err(Error::new(expr.span, ErrorKind::TooManyFactors { max: MAX_EXPAND_FACTORS }));
    }
    let mut markdown = String::new();
    let mut product = converter.factor(&factors[0])?;
    if factors.len() == 1 {
        let _ = writeln!(markdown, "**{}**", product.sum());
    }
    for factor in &factors[1..] {
        let right = converter.factor(factor)?;
        let partial_products = product.terms().len() * right.terms().len();
        if partial_products > MAX_EXPAND_TERMS {
            return Err(Error::new(factor.span(), ErrorKind::ExpansionTooLarge { max: MAX_EXPAND_TERMS }));
        }
        let _ = writeln!(markdown, "**{} · {}**\n", product.factor(), right.factor());
        for (l, r) in product.terms().iter().flat_map(|l| right.terms().into_iter().map(move |r| (l.clone(), r))) {
            let _ = writeln!(markdown, "- {}", partial_product(&l, &r));
        }
        let next = product.mul(&right);
        let _ = writeln!(markdown, "\nCollecting like terms: **{}**\n", next.sum());
        if components {
            let _ = writeln!(markdown, "{}", component_form(&product, &right, &next));
        }
        product = next;
    }
    let value = product.eval(symbols);
    let used: Vec<&Symbol> = symbols.iter().filter(|(name, _, _)| product.uses(name)).collect();
    if !used.is_empty() {
        let given: Vec<String> = used
            .iter()
            .map(|(name, value, text)| {
                let text = crate::format::written(text.trim());
                if text == short(*value) {
                    format!("{name} = {text}")
                } else {
                    format!("{name} = {text} ≈ {}", short(*value))
                }
            })
            .collect();
        let mut computed: Vec<String> = Vec::new();
        for poly in product.0.iter().filter(|poly| !poly.is_constant()) {
            let line = format!("{} = {}", poly, short(poly.eval(symbols)));
            if !computed.contains(&line) {
                computed.push(line);
            }
        }
        let _ = writeln!(
            markdown,
            "With {}: {}, so the product is **{}**.",
            join_and(&given),
            computed.join(", "),
            Quat::constant(value).sum()
        );
    }
    Ok(Expansion { markdown: markdown.trim_end().to_owned(), value })
}

/// A factor of a product: a term of the chain, or the terms up to a division taken together,
/// as `a b / c` is `(a b) / c`.
struct Factor<'a> {
    first: &'a Expr,
    rest: &'a [(Operator, Expr)],
}

impl Factor<'_> {
    fn span(&self) -> Span {
        self.rest.last().map_or(self.first.span, |(_, last)| self.first.span.to(last.span))
    }
}

/// The factors of a product written `a * b * c` or `a b c`. Division binds what comes before it
/// into one factor: `a b / c d` has the factors `a b / c` and `d`.
fn factors(expr: &Expr) -> Vec<Factor<'_>> {
    let ExprKind::Chain(first, rest) = &expr.kind else {
        return vec![Factor { first: expr, rest: &[] }];
    };
    if !matches!(rest[0].0, Operator::Mul | Operator::Div) {
        return vec![Factor { first: expr, rest: &[] }];
    }
    let grouped = rest.iter().rposition(|(op, _)| *op == Operator::Div).map_or(0, |i| i + 1);
    let mut all = vec![Factor { first, rest: &rest[..grouped] }];
    all.extend(rest[grouped..].iter().map(|(_, factor)| Factor { first: factor, rest: &[] }));
    all
}

fn join_and(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

struct Converter<'a> {
    symbols: &'a [Symbol],
    numeric: &'a dyn Fn(&Expr) -> Result<Value, Error>,
}

impl Converter<'_> {
    fn factor(&self, factor: &Factor<'_>) -> Result<Quat, Error> {
        self.chain(factor.first, factor.rest)
    }

    /// A chain of terms, combined left to right.
    fn chain(&self, first: &Expr, rest: &[(Operator, Expr)]) -> Result<Quat, Error> {
        let mut value = self.quat(first)?;
        for (op, term) in rest {
            // The product so far, as an error points at it.
            let span = first.span.to(term.span);
            value = match op {
                Operator::Add => value.add(&self.quat(term)?),
                Operator::Sub => value.add(&self.quat(term)?.scale(-1.0)),
                Operator::Mul => checked_mul(&value, &self.quat(term)?, span)?,
                Operator::Div => match (self.numeric)(term)? {
                    Value::Number(d) if d != 0.0 => value.scale(1.0 / d),
                    _ => return Err(Error::new(term.span, ErrorKind::ExpandDivisor)),
                },
                Operator::Pow => unreachable!("a power is not a chain"),
            };
        }
        Ok(value)
    }

    fn quat(&self, expr: &Expr) -> Result<Quat, Error> {
        Ok(match &expr.kind {
            ExprKind::Number(x) => Quat::scalar(Poly::constant(*x)),
            ExprKind::Name(name) => match name.text.as_str() {
                "i" => Quat::unit(1),
                "j" => Quat::unit(2),
                "k" => Quat::unit(3),
                text if self.symbols.iter().any(|(s, _, _)| s == text) => Quat::scalar(Poly::symbol(text)),
                _ => self.numeric(expr)?,
            },
            ExprKind::Tuple(items) if items.len() == 4 || items.len() == 3 => {
                let offset = 4 - items.len();
                let mut parts = [Poly::default(), Poly::default(), Poly::default(), Poly::default()];
                for (slot, item) in parts[offset..].iter_mut().zip(items) {
                    *slot = self.quat(item)?.into_scalar().ok_or_else(|| not_coefficient(item))?;
                }
                Quat(parts)
            }
            ExprKind::Negate(inner) => self.quat(inner)?.scale(-1.0),
            ExprKind::Chain(first, rest) => self.chain(first, rest)?,
            ExprKind::Power(base, exponent) => match (self.numeric)(exponent)? {
                Value::Number(n) if n.fract() == 0.0 && (0.0..=f64::from(MAX_EXPAND_POWER)).contains(&n) => {
                    let base_value = self.quat(base)?;
                    let mut product = Quat::scalar(Poly::constant(1.0));
                    for _ in 0..n as u32 {
                        product = checked_mul(&product, &base_value, expr.span)?;
                    }
                    product
                }
                _ => return Err(Error::new(exponent.span, ErrorKind::ExpandPower { max: MAX_EXPAND_POWER })),
            },
            _ => self.numeric(expr)?,
        })
    }

    fn numeric(&self, expr: &Expr) -> Result<Quat, Error> {
        match (self.numeric)(expr)? {
            Value::Number(x) => Ok(Quat::scalar(Poly::constant(x))),
            value => value.as_quat().map(Quat::constant).ok_or_else(|| not_coefficient(expr)),
        }
    }
}

/// `a b`, unless it would have too many terms to write out.
fn checked_mul(a: &Quat, b: &Quat, span: Span) -> Result<Quat, Error> {
    let product = a.terms().len().saturating_mul(b.terms().len());
    if product > MAX_EXPAND_TERMS * MAX_EXPAND_TERMS {
        return Err(Error::new(span, ErrorKind::ExpansionTooLarge { max: MAX_EXPAND_TERMS }));
    }
    let result = a.mul(b);
    if result.terms().len() > MAX_EXPAND_TERMS {
        return Err(Error::new(span, ErrorKind::ExpansionTooLarge { max: MAX_EXPAND_TERMS }));
    }
    Ok(result)
}

fn not_coefficient(expr: &Expr) -> Error {
    Error::new(expr.span, ErrorKind::ExpandCoefficient)
}
