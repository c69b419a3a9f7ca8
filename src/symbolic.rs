//! Symbolic Hamilton products, FOILed term by term the way section 6 of the note does it: each
//! partial product with the rule it used (`ji = −k`, `ki = j`), like terms collected, then the
//! symbols' values substituted.
//!
//! Coefficients are polynomials in the lesson's `symbol`s with real coefficients; a quaternion is
//! four of them, for `1`, `i`, `j`, `k`.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use glam::DQuat;

use crate::ast::{BinaryOp, Expr, ExprKind};
use crate::error::{Error, ErrorKind};
use crate::format::short;
use crate::value::Value;

/// What `expand` writes and computes.
#[derive(Debug, Clone, PartialEq)]
pub struct Expansion {
    /// The derivation, in markdown.
    pub markdown: String,
    /// The product with the symbols' values substituted.
    pub value: DQuat,
}

/// A symbol with its value and the text that defined it: `("a", 0.7071…, "sqrt(2)/2")`.
pub type Symbol = (String, f64, String);

/// The most factors a power may multiply out.
const MAX_POWER: f64 = 8.0;

/// The most terms a product may have, and so the most partial products listed for one factor.
pub const MAX_TERMS: usize = 400;

/// Expands `expr`, a product of quaternions whose coefficients are numbers or `symbols`.
/// Parts that are neither (calls, angles, other names) are computed by `numeric` and enter as
/// numbers.
///
/// # Errors
///
/// If a part cannot be a quaternion coefficient, or `numeric` fails.
pub fn expand(
    expr: &Expr,
    symbols: &[Symbol],
    components: bool,
    numeric: &dyn Fn(&Expr) -> Result<Value, Error>,
) -> Result<Expansion, Error> {
    let converter = Converter { symbols, numeric };
    let factors = factors(expr);
    let mut markdown = String::new();
    let mut product = converter.quat(factors[0])?;
    if factors.len() == 1 {
        let _ = writeln!(markdown, "**{}**", product.sum());
    }
    for factor in &factors[1..] {
        let right = converter.quat(factor)?;
        let partial_products = product.terms().len() * right.terms().len();
        if partial_products > MAX_TERMS {
            return Err(Error::new(factor.span, ErrorKind::ExpansionTooLarge { max: MAX_TERMS }));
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
                if text.trim() == short(*value) {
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

/// The factors of a product written `a * b * c` or `a b c`.
fn factors(expr: &Expr) -> Vec<&Expr> {
    match &expr.kind {
        ExprKind::Binary(BinaryOp::Mul, left, right) => {
            let mut all = factors(left);
            all.extend(factors(right));
            all
        }
        _ => vec![expr],
    }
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
            ExprKind::Binary(op @ (BinaryOp::Add | BinaryOp::Sub), left, right) => {
                let sign = if *op == BinaryOp::Add { 1.0 } else { -1.0 };
                self.quat(left)?.add(&self.quat(right)?.scale(sign))
            }
            ExprKind::Binary(BinaryOp::Mul, left, right) => checked_mul(&self.quat(left)?, &self.quat(right)?, expr)?,
            ExprKind::Binary(BinaryOp::Div, left, right) => match (self.numeric)(right)? {
                Value::Number(d) if d != 0.0 => self.quat(left)?.scale(1.0 / d),
                _ => {
                    return Err(Error::new(
                        right.span,
                        ErrorKind::Units("`expand` divides only by a nonzero number".into()),
                    ));
                }
            },
            ExprKind::Binary(BinaryOp::Pow, base, exponent) => match (self.numeric)(exponent)? {
                Value::Number(n) if n.fract() == 0.0 && (0.0..=MAX_POWER).contains(&n) => {
                    let base_value = self.quat(base)?;
                    let mut product = Quat::scalar(Poly::constant(1.0));
                    for _ in 0..n as u32 {
                        product = checked_mul(&product, &base_value, expr)?;
                    }
                    product
                }
                _ => {
                    let message = format!("`expand` raises only to a whole power from 0 to {MAX_POWER}");
                    return Err(Error::new(exponent.span, ErrorKind::Units(message)));
                }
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
fn checked_mul(a: &Quat, b: &Quat, expr: &Expr) -> Result<Quat, Error> {
    let product = a.terms().len().saturating_mul(b.terms().len());
    if product > MAX_TERMS * MAX_TERMS {
        return Err(Error::new(expr.span, ErrorKind::ExpansionTooLarge { max: MAX_TERMS }));
    }
    let result = a.mul(b);
    if result.terms().len() > MAX_TERMS {
        return Err(Error::new(expr.span, ErrorKind::ExpansionTooLarge { max: MAX_TERMS }));
    }
    Ok(result)
}

fn not_coefficient(expr: &Expr) -> Error {
    Error::new(expr.span, ErrorKind::Units("`expand` multiplies quaternions with number or symbol coefficients".into()))
}

/// A product of symbols with their powers, sorted by name: `a² b` is `[("a", 2), ("b", 1)]`.
type Monomial = Vec<(String, u32)>;

/// A polynomial in the symbols.
#[derive(Debug, Clone, Default, PartialEq)]
struct Poly(BTreeMap<Monomial, f64>);

/// Coefficients this close to a whole number are written as one.
const WHOLE: f64 = 1e-12;

impl Poly {
    fn constant(c: f64) -> Self {
        Self::from_terms([(Vec::new(), c)])
    }

    fn symbol(name: &str) -> Self {
        Self::from_terms([(vec![(name.to_owned(), 1)], 1.0)])
    }

    fn from_terms(terms: impl IntoIterator<Item = (Monomial, f64)>) -> Self {
        let mut poly = Self::default();
        for (monomial, c) in terms {
            *poly.0.entry(monomial).or_insert(0.0) += c;
        }
        poly.0.retain(|_, c| c.abs() > WHOLE);
        poly
    }

    fn is_zero(&self) -> bool {
        self.0.is_empty()
    }

    fn is_constant(&self) -> bool {
        self.0.keys().all(Vec::is_empty)
    }

    fn add(&self, other: &Self) -> Self {
        Self::from_terms(self.0.iter().chain(&other.0).map(|(m, c)| (m.clone(), *c)))
    }

    fn scale(&self, s: f64) -> Self {
        Self::from_terms(self.0.iter().map(|(m, c)| (m.clone(), c * s)))
    }

    fn mul(&self, other: &Self) -> Self {
        Self::from_terms(
            self.0.iter().flat_map(|(ma, ca)| other.0.iter().map(move |(mb, cb)| (times(ma, mb), ca * cb))),
        )
    }

    fn eval(&self, symbols: &[Symbol]) -> f64 {
        self.0
            .iter()
            .map(|(monomial, c)| {
                monomial.iter().fold(*c, |product, (name, power)| {
                    let value = symbols.iter().find(|(s, _, _)| s == name).map_or(f64::NAN, |(_, v, _)| *v);
                    product * value.powi(*power as i32)
                })
            })
            .sum()
    }

    /// The terms, highest degree first.
    fn terms(&self) -> Vec<(Monomial, f64)> {
        let mut terms: Vec<(Monomial, f64)> = self.0.iter().map(|(m, c)| (m.clone(), *c)).collect();
        terms.sort_by(|(a, _), (b, _)| degree(b).cmp(&degree(a)).then_with(|| a.cmp(b)));
        terms
    }

    fn single_term(&self) -> bool {
        self.0.len() <= 1
    }
}

fn degree(monomial: &Monomial) -> u32 {
    monomial.iter().map(|(_, p)| p).sum()
}

fn times(a: &Monomial, b: &Monomial) -> Monomial {
    let mut powers: BTreeMap<String, u32> = BTreeMap::new();
    for (name, power) in a.iter().chain(b) {
        *powers.entry(name.clone()).or_insert(0) += power;
    }
    powers.into_iter().collect()
}

impl std::fmt::Display for Poly {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let terms = self.terms();
        if terms.is_empty() {
            return f.write_str("0");
        }
        for (index, (monomial, c)) in terms.iter().enumerate() {
            let text = term_text(*c, monomial);
            match (index, text.strip_prefix('−')) {
                (0, _) => f.write_str(&text)?,
                (_, Some(rest)) => write!(f, " − {rest}")?,
                (_, None) => write!(f, " + {text}")?,
            }
        }
        Ok(())
    }
}

/// `2ab`, `−b²`, `a`, `0.5`: a coefficient and its symbols.
fn term_text(c: f64, monomial: &Monomial) -> String {
    let symbols = monomial_text(monomial);
    let magnitude = c.abs();
    let number =
        if (magnitude - magnitude.round()).abs() < WHOLE { format!("{}", magnitude.round()) } else { short(magnitude) };
    let body = match (symbols.is_empty(), number.as_str()) {
        (true, _) => number,
        (false, "1") => symbols,
        (false, _) => format!("{number}{symbols}"),
    };
    if c < 0.0 { format!("−{body}") } else { body }
}

fn monomial_text(monomial: &Monomial) -> String {
    let separator = if monomial.iter().all(|(name, _)| name.chars().count() == 1) { "" } else { "·" };
    monomial.iter().map(|(name, power)| format!("{name}{}", superscript(*power))).collect::<Vec<_>>().join(separator)
}

fn superscript(power: u32) -> String {
    if power == 1 {
        return String::new();
    }
    power
        .to_string()
        .chars()
        .map(|d| "⁰¹²³⁴⁵⁶⁷⁸⁹".chars().nth(d.to_digit(10).unwrap_or(0) as usize).unwrap_or(d))
        .collect()
}

/// `1`, `i`, `j`, `k`.
const UNITS: [&str; 4] = ["", "i", "j", "k"];

/// The product of two units: its sign and unit. `i j = +k`, `j i = −k`, `i i = −1`.
fn unit_product(a: usize, b: usize) -> (f64, usize) {
    match (a, b) {
        (0, u) | (u, 0) => (1.0, u),
        (a, b) if a == b => (-1.0, 0),
        // i j = k, j k = i, k i = j; the other way round, the negative.
        (a, b) => {
            let third = 6 - a - b;
            let cyclic = (a % 3) + 1 == b;
            (if cyclic { 1.0 } else { -1.0 }, third)
        }
    }
}

/// One term of a quaternion: a coefficient, its symbols and a unit.
#[derive(Debug, Clone)]
struct Term {
    c: f64,
    monomial: Monomial,
    unit: usize,
}

impl Term {
    fn text(&self) -> String {
        let coefficient = term_text(self.c, &self.monomial);
        with_unit(&coefficient, self.unit)
    }
}

/// `2ab` and `k` → `2ab k`; `1` and `k` → `k`; `−1` and `k` → `−k`.
fn with_unit(coefficient: &str, unit: usize) -> String {
    match (coefficient, unit) {
        (c, 0) => c.to_owned(),
        ("1", u) => UNITS[u].to_owned(),
        ("−1", u) => format!("−{}", UNITS[u]),
        (c, u) => format!("{c} {}", UNITS[u]),
    }
}

/// `a j · (−b i) = −ab (ji) = −ab (−k) = ab k, using ji = −k`
fn partial_product(left: &Term, right: &Term) -> String {
    let right_text = if right.c < 0.0 { format!("({})", right.text()) } else { right.text() };
    let c = left.c * right.c;
    let monomial = times(&left.monomial, &right.monomial);
    let (sign, unit) = unit_product(left.unit, right.unit);
    let result = Term { c: c * sign, monomial: monomial.clone(), unit }.text();
    let head = format!("{} · {right_text}", left.text());
    if left.unit == 0 || right.unit == 0 {
        return format!("{head} = {result}");
    }
    let coefficient = term_text(c, &monomial);
    let pair = if left.unit == right.unit {
        format!("{}²", UNITS[left.unit])
    } else {
        format!("{}{}", UNITS[left.unit], UNITS[right.unit])
    };
    let signed_unit = if unit == 0 {
        format!("{}1", if sign < 0.0 { "−" } else { "" })
    } else {
        with_unit(if sign < 0.0 { "−1" } else { "1" }, unit)
    };
    let mut chain = vec![head];
    chain.push(if coefficient == "1" { pair.clone() } else { format!("{coefficient} ({pair})") });
    if sign < 0.0 && coefficient != "1" {
        chain.push(format!("{coefficient} ({signed_unit})"));
    }
    if chain.last() != Some(&result) {
        chain.push(result);
    }
    format!("{}, using {pair} = {signed_unit}", chain.join(" = "))
}

/// A quaternion with polynomial coefficients for `1`, `i`, `j`, `k`.
#[derive(Debug, Clone, PartialEq)]
struct Quat([Poly; 4]);

impl Quat {
    fn scalar(p: Poly) -> Self {
        Self([p, Poly::default(), Poly::default(), Poly::default()])
    }

    fn unit(u: usize) -> Self {
        let mut parts = [Poly::default(), Poly::default(), Poly::default(), Poly::default()];
        parts[u] = Poly::constant(1.0);
        Self(parts)
    }

    fn constant(q: DQuat) -> Self {
        Self([q.w, q.x, q.y, q.z].map(Poly::constant))
    }

    fn into_scalar(self) -> Option<Poly> {
        let [w, x, y, z] = self.0;
        (x.is_zero() && y.is_zero() && z.is_zero()).then_some(w)
    }

    fn add(&self, other: &Self) -> Self {
        Self([0, 1, 2, 3].map(|u| self.0[u].add(&other.0[u])))
    }

    fn scale(&self, s: f64) -> Self {
        Self([0, 1, 2, 3].map(|u| self.0[u].scale(s)))
    }

    fn mul(&self, other: &Self) -> Self {
        let mut parts = [Poly::default(), Poly::default(), Poly::default(), Poly::default()];
        for a in 0..4 {
            for b in 0..4 {
                let (sign, unit) = unit_product(a, b);
                parts[unit] = parts[unit].add(&self.0[a].mul(&other.0[b]).scale(sign));
            }
        }
        Self(parts)
    }

    fn terms(&self) -> Vec<Term> {
        (0..4)
            .flat_map(|unit| self.0[unit].terms().into_iter().map(move |(monomial, c)| Term { c, monomial, unit }))
            .collect()
    }

    fn eval(&self, symbols: &[Symbol]) -> DQuat {
        let [w, x, y, z] = [0, 1, 2, 3].map(|u| self.0[u].eval(symbols));
        DQuat::from_xyzw(x, y, z, w)
    }

    fn uses(&self, symbol: &str) -> bool {
        self.0.iter().any(|p| p.0.keys().any(|m| m.iter().any(|(name, _)| name == symbol)))
    }

    /// `(a² − b²) j + 2ab k`
    fn sum(&self) -> String {
        let mut out = String::new();
        for (unit, poly) in self.0.iter().enumerate() {
            if poly.is_zero() {
                continue;
            }
            let text = if poly.single_term() || unit == 0 {
                with_unit(&poly.to_string(), unit)
            } else {
                format!("({poly}) {}", UNITS[unit])
            };
            match (out.is_empty(), text.strip_prefix('−')) {
                (true, _) => out.push_str(&text),
                (false, Some(rest)) => {
                    let _ = write!(out, " − {rest}");
                }
                (false, None) => {
                    let _ = write!(out, " + {text}");
                }
            }
        }
        if out.is_empty() { "0".into() } else { out }
    }

    /// The sum in parentheses when it has more than one term.
    fn factor(&self) -> String {
        if self.terms().len() > 1 { format!("({})", self.sum()) } else { self.sum() }
    }
}

/// The product written component by component, as section 6 does it for `q_x v`.
fn component_form(p: &Quat, q: &Quat, product: &Quat) -> String {
    const NAMES: [&str; 4] = ["scalar", "x", "y", "z"];
    // For each component of p q: the (sign, index in p, index in q) of its four products.
    const PRODUCTS: [[(f64, usize, usize); 4]; 4] = [
        [(1.0, 0, 0), (-1.0, 1, 1), (-1.0, 2, 2), (-1.0, 3, 3)],
        [(1.0, 0, 1), (1.0, 1, 0), (1.0, 2, 3), (-1.0, 3, 2)],
        [(1.0, 0, 2), (-1.0, 1, 3), (1.0, 2, 0), (1.0, 3, 1)],
        [(1.0, 0, 3), (1.0, 1, 2), (-1.0, 2, 1), (1.0, 3, 0)],
    ];
    let operand = |poly: &Poly| {
        let text = poly.to_string();
        if poly.single_term() && !text.starts_with('−') { text } else { format!("({text})") }
    };
    let mut out = format!("Component by component, {} · {}:\n\n", components_tuple(p), components_tuple(q));
    for (component, products) in PRODUCTS.iter().enumerate() {
        let mut line = String::new();
        for (n, &(sign, a, b)) in products.iter().enumerate() {
            let term = format!("{}·{}", operand(&p.0[a]), operand(&q.0[b]));
            match (n, sign < 0.0) {
                (0, _) => line.push_str(&term),
                (_, true) => line.push_str(&format!(" − {term}")),
                (_, false) => line.push_str(&format!(" + {term}")),
            }
        }
        out.push_str(&format!("- {} = {line} = {}\n", NAMES[component], product.0[component]));
    }
    out
}

fn components_tuple(q: &Quat) -> String {
    let parts: Vec<String> = q.0.iter().map(ToString::to_string).collect();
    format!("({})", parts.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_unit_table() {
        assert_eq!(unit_product(1, 2), (1.0, 3)); // ij = k
        assert_eq!(unit_product(2, 1), (-1.0, 3)); // ji = −k
        assert_eq!(unit_product(2, 3), (1.0, 1)); // jk = i
        assert_eq!(unit_product(3, 2), (-1.0, 1)); // kj = −i
        assert_eq!(unit_product(3, 1), (1.0, 2)); // ki = j
        assert_eq!(unit_product(1, 3), (-1.0, 2)); // ik = −j
        assert_eq!(unit_product(2, 2), (-1.0, 0)); // j² = −1
    }

    #[test]
    fn polynomials_are_written_like_the_note() {
        let (a, b) = (Poly::symbol("a"), Poly::symbol("b"));
        let difference = a.mul(&a).add(&b.mul(&b).scale(-1.0));
        assert_eq!(difference.to_string(), "a² − b²");
        assert_eq!(a.mul(&b).scale(2.0).to_string(), "2ab");
        let q = Quat([Poly::default(), Poly::default(), difference, a.mul(&b).scale(2.0)]);
        assert_eq!(q.sum(), "(a² − b²) j + 2ab k");
    }

    #[test]
    fn a_partial_product_names_its_rule() {
        let aj = Term { c: 1.0, monomial: vec![("a".into(), 1)], unit: 2 };
        let minus_bi = Term { c: -1.0, monomial: vec![("b".into(), 1)], unit: 1 };
        assert_eq!(partial_product(&aj, &minus_bi), "a j · (−b i) = −ab (ji) = −ab (−k) = ab k, using ji = −k");
        let bk = Term { c: 1.0, monomial: vec![("b".into(), 1)], unit: 3 };
        assert_eq!(partial_product(&bk, &minus_bi), "b k · (−b i) = −b² (ki) = −b² j, using ki = j");
        let a = Term { c: 1.0, monomial: vec![("a".into(), 1)], unit: 0 };
        assert_eq!(partial_product(&aj, &a), "a j · a = a² j");
        let i = Term { c: 1.0, monomial: Vec::new(), unit: 1 };
        assert_eq!(partial_product(&i, &i), "i · i = i² = −1, using i² = −1");
    }
}
