//! The syntax of expressions and of the pieces statements are made of: names, strings,
//! narration. Nothing here is evaluated yet: numbers and values are [`Expr`]s, names are
//! unresolved [`Name`]s.
//!
//! A chain of terms, `1 + 2 − 3` or `a b / c`, is one [`ExprKind::Chain`] holding a list, so a
//! chain of any length is as shallow as one of two terms: evaluating it, walking it and
//! dropping it never recurse once per term.

pub use crate::format::NumberFormat;
use crate::source::Span;
use crate::value::Operator;

/// A name as written.
#[derive(Debug, Clone, PartialEq)]
pub struct Name {
    /// The text.
    pub text: String,
    /// Where.
    pub span: Span,
}

/// A string as written.
#[derive(Debug, Clone, PartialEq)]
pub struct Text {
    /// The text, escapes resolved.
    pub text: String,
    /// Where, quotes included.
    pub span: Span,
}

/// Narration: text with `{{ expression }}` placeholders, filled in when the lesson is evaluated.
#[derive(Debug, Clone, PartialEq)]
pub struct Narration {
    /// The text between placeholders; one more than `values`.
    pub pieces: Vec<String>,
    /// The placeholders' expressions.
    pub values: Vec<Expr>,
    /// How each placeholder writes its numbers, `{{ x :e3 }}`; the default if `None`.
    pub formats: Vec<Option<NumberFormat>>,
    /// Where, quotes included.
    pub span: Span,
}

/// An expression: `1/2`, `sqrt(2)/2`, `-pi/4`, `cos(45deg)`, `pi/2 rad`, `(0, 1, 0)`,
/// `q(x, 90deg) * body`, `a + b i`.
#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    /// Where.
    pub span: Span,
    /// What.
    pub kind: ExprKind,
}

/// The forms of an expression.
#[derive(Debug, Clone, PartialEq)]
pub enum ExprKind {
    /// A literal.
    Number(f64),
    /// A name: a constant (`pi`), an axis (`x`), a unit quaternion (`i`), a frame, a vector, a
    /// `let` or a `symbol`.
    Name(Name),
    /// `(a, b, c)` or `(w, x, y, z)`.
    Tuple(Vec<Expr>),
    /// `v.x`, `q.w`, `angles.2`, `pose.position`: one component of a value.
    Component(Box<Expr>, Name),
    /// `-e`.
    Negate(Box<Expr>),
    /// Terms combined left to right: `a + b − c` (with [`Operator::Add`] and [`Operator::Sub`])
    /// or `a * b / c`, `a b` (with [`Operator::Mul`] and [`Operator::Div`]). The first term,
    /// then each further one with the operator before it; never empty, never [`Operator::Pow`].
    Chain(Box<Expr>, Vec<(Operator, Expr)>),
    /// `base ^ exponent`.
    Power(Box<Expr>, Box<Expr>),
    /// `f(a, …)`.
    Call(Name, Vec<Expr>),
    /// `e deg`, `e rad`: an angle.
    Unit(Box<Expr>, Unit),
}

impl Expr {
    /// Visits the expression and every expression inside it, outermost first.
    pub fn visit(&self, visit: &mut impl FnMut(&Expr)) {
        visit(self);
        match &self.kind {
            ExprKind::Number(_) | ExprKind::Name(_) => {}
            ExprKind::Tuple(items) | ExprKind::Call(_, items) => items.iter().for_each(|item| item.visit(visit)),
            ExprKind::Component(inner, _) | ExprKind::Negate(inner) | ExprKind::Unit(inner, _) => inner.visit(visit),
            ExprKind::Chain(first, rest) => {
                first.visit(visit);
                rest.iter().for_each(|(_, term)| term.visit(visit));
            }
            ExprKind::Power(base, exponent) => {
                base.visit(visit);
                exponent.visit(visit);
            }
        }
    }
}

/// The units of angle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// `deg` or `°`.
    Degrees,
    /// `rad`.
    Radians,
}

impl Unit {
    /// The words that write a unit, and what each means.
    pub const WORDS: [(&'static str, Unit); 5] = [
        ("deg", Unit::Degrees),
        ("°", Unit::Degrees),
        ("degrees", Unit::Degrees),
        ("rad", Unit::Radians),
        ("radians", Unit::Radians),
    ];

    /// The unit a word writes.
    #[must_use]
    pub fn from_word(word: &str) -> Option<Unit> {
        Self::WORDS.iter().find(|(w, _)| *w == word).map(|(_, unit)| *unit)
    }

    /// Radians in one of this unit.
    #[must_use]
    pub fn radians(self) -> f64 {
        match self {
            Unit::Degrees => std::f64::consts::PI / 180.0,
            Unit::Radians => 1.0,
        }
    }
}

impl Expr {
    /// The name, if the expression is a bare name: for the words some calls take
    /// (`euler(intrinsic, xyz, …)`).
    #[must_use]
    pub fn word(&self) -> Option<&str> {
        self.word_name().map(|name| name.text.as_str())
    }

    /// The name, if the expression is a single word.
    #[must_use]
    pub fn word_name(&self) -> Option<&Name> {
        match &self.kind {
            ExprKind::Name(name) => Some(name),
            _ => None,
        }
    }
}
