//! Symbolic Hamilton products, written out the way section 6 of the note does it: each partial
//! product with the rule it used (`ji = −k`, `ki = j`), like terms collected.
//!
//! Coefficients are polynomials in named symbols with real coefficients; a quaternion is four of
//! them, for `1`, `i`, `j`, `k`. Turning a lesson's expression into these is `expand`'s
//! ([`crate::statements::expand`]).

use std::collections::BTreeMap;
use std::fmt::Write as _;

use glam::DQuat;

use crate::format::short;

/// A symbol with its value and the text that defined it: `("a", 0.7071…, "sqrt(2)/2")`.
pub type Symbol = (String, f64, String);

/// A product of symbols with their powers, sorted by name: `a² b` is `[("a", 2), ("b", 1)]`.
pub type Monomial = Vec<(String, u32)>;

/// A polynomial in the symbols.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Poly(BTreeMap<Monomial, f64>);

/// Coefficients this close to a whole number are written as one.
const WHOLE: f64 = 1e-12;

impl Poly {
    pub fn constant(c: f64) -> Self {
        Self::from_terms([(Vec::new(), c)])
    }

    pub fn symbol(name: &str) -> Self {
        Self::from_terms([(vec![(name.to_owned(), 1)], 1.0)])
    }

    pub fn from_terms(terms: impl IntoIterator<Item = (Monomial, f64)>) -> Self {
        let mut poly = Self::default();
        for (monomial, c) in terms {
            *poly.0.entry(monomial).or_insert(0.0) += c;
        }
        poly.0.retain(|_, c| c.abs() > WHOLE);
        poly
    }

    pub fn is_zero(&self) -> bool {
        self.0.is_empty()
    }

    pub fn is_constant(&self) -> bool {
        self.0.keys().all(Vec::is_empty)
    }

    pub fn add(&self, other: &Self) -> Self {
        Self::from_terms(self.0.iter().chain(&other.0).map(|(m, c)| (m.clone(), *c)))
    }

    pub fn scale(&self, s: f64) -> Self {
        Self::from_terms(self.0.iter().map(|(m, c)| (m.clone(), c * s)))
    }

    pub fn mul(&self, other: &Self) -> Self {
        Self::from_terms(
            self.0.iter().flat_map(|(ma, ca)| other.0.iter().map(move |(mb, cb)| (times(ma, mb), ca * cb))),
        )
    }

    pub fn eval(&self, symbols: &[Symbol]) -> f64 {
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
    pub fn terms(&self) -> Vec<(Monomial, f64)> {
        let mut terms: Vec<(Monomial, f64)> = self.0.iter().map(|(m, c)| (m.clone(), *c)).collect();
        terms.sort_by(|(a, _), (b, _)| degree(b).cmp(&degree(a)).then_with(|| a.cmp(b)));
        terms
    }

    pub fn single_term(&self) -> bool {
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
pub struct Term {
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
pub fn partial_product(left: &Term, right: &Term) -> String {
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
pub struct Quat(pub [Poly; 4]);

impl Quat {
    pub fn scalar(p: Poly) -> Self {
        Self([p, Poly::default(), Poly::default(), Poly::default()])
    }

    pub fn unit(u: usize) -> Self {
        let mut parts = [Poly::default(), Poly::default(), Poly::default(), Poly::default()];
        parts[u] = Poly::constant(1.0);
        Self(parts)
    }

    pub fn constant(q: DQuat) -> Self {
        Self([q.w, q.x, q.y, q.z].map(Poly::constant))
    }

    pub fn into_scalar(self) -> Option<Poly> {
        let [w, x, y, z] = self.0;
        (x.is_zero() && y.is_zero() && z.is_zero()).then_some(w)
    }

    pub fn add(&self, other: &Self) -> Self {
        Self([0, 1, 2, 3].map(|u| self.0[u].add(&other.0[u])))
    }

    pub fn scale(&self, s: f64) -> Self {
        Self([0, 1, 2, 3].map(|u| self.0[u].scale(s)))
    }

    pub fn mul(&self, other: &Self) -> Self {
        let mut parts = [Poly::default(), Poly::default(), Poly::default(), Poly::default()];
        for a in 0..4 {
            for b in 0..4 {
                let (sign, unit) = unit_product(a, b);
                parts[unit] = parts[unit].add(&self.0[a].mul(&other.0[b]).scale(sign));
            }
        }
        Self(parts)
    }

    pub fn terms(&self) -> Vec<Term> {
        (0..4)
            .flat_map(|unit| self.0[unit].terms().into_iter().map(move |(monomial, c)| Term { c, monomial, unit }))
            .collect()
    }

    pub fn eval(&self, symbols: &[Symbol]) -> DQuat {
        let [w, x, y, z] = [0, 1, 2, 3].map(|u| self.0[u].eval(symbols));
        DQuat::from_xyzw(x, y, z, w)
    }

    pub fn uses(&self, symbol: &str) -> bool {
        self.0.iter().any(|p| p.0.keys().any(|m| m.iter().any(|(name, _)| name == symbol)))
    }

    /// `(a² − b²) j + 2ab k`
    pub fn sum(&self) -> String {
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
    pub fn factor(&self) -> String {
        if self.terms().len() > 1 { format!("({})", self.sum()) } else { self.sum() }
    }
}

/// The product written component by component, as section 6 does it for `q_x v`.
pub fn component_form(p: &Quat, q: &Quat, product: &Quat) -> String {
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
