//! The syntax tree of a lesson: what each line says, with the span of every part.
//!
//! Nothing here is evaluated yet: numbers and values are [`Expr`]s, names are unresolved
//! [`Name`]s.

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

/// Narration: text with `{{ expression }}` placeholders, filled in when the lesson is evaluated.
#[derive(Debug, Clone, PartialEq)]
pub struct Narration {
    /// The text between placeholders; one more than `values`.
    pub pieces: Vec<String>,
    /// The placeholders' expressions.
    pub values: Vec<Expr>,
    /// Where, quotes included.
    pub span: Span,
}

/// The statements of the language (see `lessons/README.md`).
#[derive(Debug, Clone, PartialEq)]
pub enum StatementKind {
    /// `lesson "TITLE"`
    Lesson(Text),
    /// `say "MARKDOWN"`
    Say(Narration),
    /// `step "TITLE"`
    Step(Text),
    /// `frame NAME [= QUATERNION] [at (x, y, z)]`
    Frame {
        /// Its name.
        name: Name,
        /// Its starting orientation; the identity if absent.
        value: Option<Expr>,
        /// Where it is drawn; the origin if absent.
        at: Option<Expr>,
    },
    /// `vector NAME = VECTOR [in FRAME] [at (x, y, z)] [color COLOR]`
    Vector {
        /// Its name.
        name: Name,
        /// Its value.
        value: Expr,
        /// The frame whose coordinates it is given in, and which carries it; the world if absent.
        frame: Option<Name>,
        /// Where its arrow starts; the origin (of its frame) if absent.
        at: Option<Expr>,
        /// Its colour; one of a palette, in order, if absent.
        color: Option<Name>,
    },
    /// `let NAME = EXPR`: a named value, not drawn.
    Let {
        /// Its name.
        name: Name,
        /// Its value.
        value: Expr,
    },
    /// `symbol NAME = EXPR`: a named number that `expand` keeps as a letter.
    Symbol {
        /// Its name.
        name: Name,
        /// Its value.
        value: Expr,
    },
    /// `rotate TARGET (global|local) AXIS ANGLE [right]` or `rotate TARGET by QUATERNION [right]`,
    /// then `[frames N]`.
    Rotate {
        /// The frame or vector turned.
        target: Name,
        /// How.
        how: Rotation,
        /// How many animation frames; a default if absent.
        frames: Option<Expr>,
    },
    /// `multiply VECTOR by COMPLEX [frames N]`: a point of the XY plane, read as the complex
    /// number `x + y i`, multiplied on the left.
    Multiply {
        /// The vector.
        target: Name,
        /// The complex number (a quaternion `w + x i`).
        by: Expr,
        /// How many animation frames; a default if absent.
        frames: Option<Expr>,
    },
    /// `map FRAME local AXIS as NAME [color COLOR]`
    Map {
        /// The frame whose axis is mapped.
        frame: Name,
        /// The local axis.
        axis: Expr,
        /// The new world vector.
        name: Name,
        /// Its colour.
        color: Option<Name>,
    },
    /// `euler FRAME (extrinsic|intrinsic) SEQUENCE (A1, A2, A3) [frames N]`
    Euler {
        /// The frame turned.
        frame: Name,
        /// About the world's axes or the body's.
        order: EulerOrder,
        /// The axes, `xyz`, `zxz`, …
        sequence: Name,
        /// The three angles, in the order they are applied.
        angles: Expr,
        /// Animation frames for each of the three turns; a default if absent.
        frames: Option<Expr>,
    },
    /// `slerp FRAME to OTHER [long] [frames N]` and
    /// `interpolate FRAME to OTHER by METHOD [long] [frames N]`
    Interpolate {
        /// The frame that moves.
        frame: Name,
        /// The frame it moves to.
        target: Name,
        /// How.
        method: Method,
        /// Whether to take the long way round (towards the farther of `±OTHER`).
        long: bool,
        /// How many animation frames; a default if absent.
        frames: Option<Expr>,
    },
    /// `plot FRAME (speed|norm)`
    Plot {
        /// The frame.
        frame: Name,
        /// What to plot.
        quantity: Plotted,
    },
    /// `expand EXPR [components] [as NAME]`
    Expand {
        /// The product to expand.
        expr: Expr,
        /// Whether to show the component form too.
        components: bool,
        /// A name for the result.
        name: Option<Name>,
    },
    /// `drift NAME about AXIS by ANGLE steps N [every K]`
    Drift {
        /// The frame that shows the composed rotation.
        name: Name,
        /// The axis of each small rotation.
        axis: Expr,
        /// The angle of each small rotation.
        angle: Expr,
        /// How many rotations are composed.
        steps: Expr,
        /// How often the errors are sampled; a default if absent.
        every: Option<Expr>,
    },
    /// `ask "QUESTION" answer EXPR [within TOLERANCE] [hint "TEXT"]`: a question for the class,
    /// whose answer the lesson computes and reveals at the next step.
    Ask {
        /// The question.
        question: Text,
        /// The answer.
        answer: Expr,
        /// How far an answer may be off and count as right; a default if absent.
        tolerance: Option<Expr>,
        /// What to tell a student whose answer is wrong.
        hint: Option<Narration>,
    },
    /// `expect LEFT = RIGHT [within TOLERANCE] [up to sign]`, or `<` or `>`.
    Expect {
        /// What is checked.
        left: Expr,
        /// How it must compare.
        relation: Relation,
        /// What it should be.
        right: Expr,
        /// The largest difference allowed in any component; a default if absent.
        tolerance: Option<Expr>,
        /// Whether `−right` passes too (for quaternions: the same rotation).
        up_to_sign: bool,
    },
}

/// How a `rotate` turns its target.
#[derive(Debug, Clone, PartialEq)]
pub enum Rotation {
    /// About an axis by an angle.
    Axis {
        /// Whose axes.
        space: Space,
        /// The axis.
        axis: Expr,
        /// The angle, with its unit.
        angle: Expr,
    },
    /// By a quaternion: `q ← g q` (or `q ← q g` with `right`), `v ← g v g⁻¹`.
    By {
        /// The quaternion.
        quaternion: Expr,
        /// Whether to multiply on the right.
        right: bool,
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

/// Euler angles about the world's axes or about the body's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EulerOrder {
    /// About the world's axes, each turn left-multiplied: `q = q₃ q₂ q₁`.
    Extrinsic,
    /// About the body's moving axes, mapped and left-multiplied: `q = q₁ q₂ q₃` in the end.
    Intrinsic,
}

/// How to interpolate between two orientations.
#[derive(Debug, Clone, PartialEq)]
pub enum Method {
    /// Along the great arc at constant speed.
    Slerp,
    /// Linear, then normalised: the same arc, uneven speed.
    Nlerp,
    /// Linear, not normalised: the quaternion leaves the unit sphere.
    Lerp,
    /// Linear in the Euler angles of the given sequence (intrinsic).
    Euler(Name),
}

/// What `plot` shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Plotted {
    /// The angle turned per animation frame, in degrees.
    Speed,
    /// The quaternion's norm.
    Norm,
}

/// How an `expect` compares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    /// Equal within the tolerance.
    Equal,
    /// Less than.
    Less,
    /// Greater than.
    Greater,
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
    /// `-e`.
    Negate(Box<Expr>),
    /// `a + b`, `a * b`, `a b`, …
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
    /// `*`, or two factors side by side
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
