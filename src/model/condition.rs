//! `ask … accept CONDITION`: what makes a student's answer right when more than one is, as a
//! small tree that `quiz` and a lesson's page both evaluate for each answer.
//!
//! Everything in the condition that does not depend on `answer` was worked out when the lesson
//! was evaluated, so the tree holds only values, `answer`, and the few operations a page can
//! compute without the evaluator (see `eval::condition`, and `judgeCondition` in `site.js`).

use crate::value::{Operator, Value};

/// A condition on `answer`: one comparison, or several joined by `and`, all of which must hold.
#[derive(Debug, Clone, PartialEq)]
pub struct Condition {
    /// As written, for messages: `rotate(answer, a) = -a`.
    pub text: String,
    /// Its comparisons, in order.
    pub clauses: Vec<Clause>,
}

/// One comparison of a condition: `LEFT = RIGHT`, `LEFT < RIGHT` or `LEFT > RIGHT`.
#[derive(Debug, Clone, PartialEq)]
pub struct Clause {
    /// As written.
    pub text: String,
    /// The left side.
    pub left: Side,
    /// How the sides must compare.
    pub compare: Compare,
    /// The right side.
    pub right: Side,
    /// For `=`: how far apart the sides may be in any component, in their unit (radians for
    /// angles).
    pub tolerance: f64,
}

/// One side of a comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct Side {
    /// As written: `rotate(answer, a)`.
    pub text: String,
    /// Whether it is written as its value, `45deg` or `(0, 0, 1)`: a message need not say
    /// what it is.
    pub literal: bool,
    /// What it computes.
    pub term: Term,
}

/// How a condition's sides must compare.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Compare {
    /// Equal within the question's tolerance, in every component.
    Equal,
    /// Less than (numbers or angles).
    Less,
    /// Greater than (numbers or angles).
    Greater,
}

impl Compare {
    /// As written.
    #[must_use]
    pub fn sign(self) -> &'static str {
        match self {
            Self::Equal => "=",
            Self::Less => "<",
            Self::Greater => ">",
        }
    }
}

/// What a side computes from the answer.
#[derive(Debug, Clone, PartialEq)]
pub enum Term {
    /// A value worked out when the lesson was evaluated.
    Value(Value),
    /// The student's answer.
    Answer,
    /// `-t`.
    Negate(Box<Term>),
    /// `a + b`, `a - b`, `a b`, `a / b`, as the language combines them.
    Binary(Operator, Box<Term>, Box<Term>),
    /// A function of the language applied to terms.
    Call(Function, Vec<Term>),
    /// `t.x`: a component of a vector (x, y, z) or of a quaternion (w, x, y, z).
    Component(Box<Term>, Component),
}

/// The functions a condition may apply to a term that depends on the answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Function {
    /// `rotate(q, v)`, the sandwich.
    Rotate,
    /// `dot(a, b)`.
    Dot,
    /// `cross(a, b)`.
    Cross,
    /// `norm(x)`.
    Norm,
    /// `normalize(x)`.
    Normalize,
    /// `angle(q)` or `angle(a, b)`.
    Angle,
    /// `inv(q)`.
    Inv,
    /// `conj(q)`.
    Conj,
}

impl Function {
    /// Every one, in the order the docs list them.
    pub const ALL: [Function; 8] =
        [Self::Rotate, Self::Dot, Self::Cross, Self::Norm, Self::Normalize, Self::Angle, Self::Inv, Self::Conj];

    /// Its name in the language.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Rotate => "rotate",
            Self::Dot => "dot",
            Self::Cross => "cross",
            Self::Norm => "norm",
            Self::Normalize => "normalize",
            Self::Angle => "angle",
            Self::Inv => "inv",
            Self::Conj => "conj",
        }
    }

    /// The function of that name, if a condition may apply it to the answer.
    #[must_use]
    pub fn named(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|function| function.name() == name)
    }
}

/// A component a condition may read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Component {
    /// A quaternion's real part.
    W,
    /// x.
    X,
    /// y.
    Y,
    /// z.
    Z,
}

impl Component {
    /// The component of that name.
    #[must_use]
    pub fn named(name: &str) -> Option<Self> {
        match name {
            "w" => Some(Self::W),
            "x" => Some(Self::X),
            "y" => Some(Self::Y),
            "z" => Some(Self::Z),
            _ => None,
        }
    }

    /// Its name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::W => "w",
            Self::X => "x",
            Self::Y => "y",
            Self::Z => "z",
        }
    }
}
