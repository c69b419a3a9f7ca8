//! The syntax tree of a lesson: what each line says, with the span of every part.
//!
//! Nothing here is evaluated yet: numbers are [`Expr`]s, names are unresolved [`Name`]s.

use crate::source::Span;

/// A whole lesson file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Script {
    /// The statements, in order.
    pub statements: Vec<Statement>,
}

/// One statement, usually one line.
#[derive(Debug, Clone, PartialEq)]
pub struct Statement {
    /// The whole statement.
    pub span: Span,
    /// What it says.
    pub kind: StatementKind,
}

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

/// The statements of the language.
#[derive(Debug, Clone, PartialEq)]
pub enum StatementKind {
    /// `lesson "TITLE"`
    Lesson(Text),
    /// `say "MARKDOWN"`
    Say(Text),
    /// `step "TITLE"`
    Step(Text),
    /// `frame NAME [= QUATERNION] [at (x, y, z)]`
    Frame {
        /// Its name.
        name: Name,
        /// Its starting orientation; the identity if absent.
        value: Option<Value>,
        /// Where it is drawn; the origin if absent.
        at: Option<Value>,
    },
    /// `vector NAME = VECTOR [at (x, y, z)]`
    Vector {
        /// Its name.
        name: Name,
        /// Its value.
        value: Value,
        /// Where its arrow starts; the origin if absent.
        at: Option<Value>,
    },
    /// `rotate TARGET (global|local) AXIS ANGLE [right] [frames N]`
    Rotate {
        /// The frame or vector turned.
        target: Name,
        /// About whose axis.
        space: Space,
        /// The axis.
        axis: Axis,
        /// The angle, with its unit.
        angle: Expr,
        /// How many animation frames; a default if absent.
        frames: Option<Expr>,
    },
    /// `map FRAME local AXIS as NAME`
    Map {
        /// The frame whose axis is mapped.
        frame: Name,
        /// The local axis.
        axis: Axis,
        /// The new world vector.
        name: Name,
    },
    /// `slerp FRAME to FRAME [frames N]`
    Slerp {
        /// The frame that moves.
        frame: Name,
        /// The frame it moves to.
        target: Name,
        /// How many animation frames; a default if absent.
        frames: Option<Expr>,
    },
    /// `expect NAME = VALUE [within TOLERANCE] [up to sign]`
    Expect {
        /// What is checked.
        name: Name,
        /// What it should be.
        value: Value,
        /// The largest difference allowed in any component; a default if absent.
        tolerance: Option<Expr>,
        /// Whether `−value` passes too (for quaternions: the same rotation).
        up_to_sign: bool,
    },
}

/// Whose axes a rotation is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Space {
    /// The world's: `q ← g q`.
    Global,
    /// The body's, mapped into the world and left-multiplied: `q ← q(q a q⁻¹, θ) q`.
    Local,
    /// The body's, by the side note's right product: `q ← q q(a, θ)`.
    LocalRight,
}

/// An axis.
#[derive(Debug, Clone, PartialEq)]
pub enum Axis {
    /// `x`, `y` or `z`: index 0, 1 or 2.
    Basis(usize, Span),
    /// `(ax, ay, az)`.
    Tuple(Vec<Expr>, Span),
    /// A vector's name.
    Named(Name),
}

impl Axis {
    /// Where it is written.
    #[must_use]
    pub fn span(&self) -> Span {
        match self {
            Self::Basis(_, span) | Self::Tuple(_, span) => *span,
            Self::Named(name) => name.span,
        }
    }
}

/// A value: a tuple of numbers or the name of a frame or vector.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// `(a, b, …)`.
    Tuple(Vec<Expr>, Span),
    /// A frame's or vector's name.
    Named(Name),
}

impl Value {
    /// Where it is written.
    #[must_use]
    pub fn span(&self) -> Span {
        match self {
            Self::Tuple(_, span) => *span,
            Self::Named(name) => name.span,
        }
    }
}

/// A number expression: `1/2`, `sqrt(2)/2`, `-pi/4`, `cos(45deg)`, `90deg`, `pi/2 rad`.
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
    /// A named constant, `pi` or `tau`.
    Constant(Name),
    /// `-e`.
    Negate(Box<Expr>),
    /// `a + b`, `a * b`, …
    Binary(BinaryOp, Box<Expr>, Box<Expr>),
    /// `f(a, …)`.
    Call(Name, Vec<Expr>),
    /// `e deg`, `e rad`: an angle.
    Unit(Box<Expr>, Unit),
}

/// The binary operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinaryOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `^`
    Pow,
}

/// The units of angle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// `deg` or `°`.
    Degrees,
    /// `rad`.
    Radians,
}
