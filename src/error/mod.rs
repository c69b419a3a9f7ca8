//! What can be wrong with a lesson: every error is a [`Span`] and an [`ErrorKind`].
//!
//! The kinds carry typed payloads (values as [`Value`]s, kinds as [`Kind`]s); each kind's
//! message, label, hint and notes are written in one place, [`ErrorKind::describe`].
//! [`diagnostic`] turns a list of errors into the text a teacher reads.

pub mod diagnostic;
pub mod warning;

use crate::format::{fixed, magnitude, short};
use crate::math::AxisError;
use crate::source::Span;
use crate::value::{Kind, Operator, Value};

/// One thing wrong with a lesson, at a place in its text.
#[derive(Debug, Clone, PartialEq)]
pub struct Error {
    /// Where.
    pub span: Span,
    /// What (boxed, so that results stay small on the happy path).
    pub kind: Box<ErrorKind>,
}

impl Error {
    /// An error of `kind` at `span`.
    #[must_use]
    pub fn new(span: Span, kind: ErrorKind) -> Self {
        Self { span, kind: Box::new(kind) }
    }
}

/// A moment looked at, for messages.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moment {
    /// The animation frame of its step: 1 for the first that moves.
    pub frame: u64,
    /// How many the step has.
    pub of: u64,
    /// The step, by its number.
    pub step: usize,
    /// The time `t` then, if the step's motion has a clock.
    pub time: Option<f64>,
}

/// A second place to point at, for "first defined here" notes.
#[derive(Debug, Clone, PartialEq)]
pub struct Earlier {
    /// The first definition.
    pub span: Span,
    /// What to say there.
    pub label: &'static str,
}

/// Everything a teacher is told about an error.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Description {
    /// The headline: what is wrong.
    pub message: String,
    /// The short text under the caret.
    pub label: String,
    /// How to fix it.
    pub help: Option<String>,
    /// Further lines: the values of a failed check.
    pub notes: Vec<String>,
    /// A second place to point at.
    pub earlier: Option<Earlier>,
}

/// What is wrong.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(test, derive(strum::EnumDiscriminants), strum_discriminants(derive(strum::EnumIter)))]
pub enum ErrorKind {
    // --- Reading the text ---
    /// Bytes that are not UTF-8.
    NotUtf8,
    /// A character no token starts with.
    UnexpectedCharacter(char),
    /// `"…` without the closing quote on the same line.
    UnterminatedString,
    /// `"""…` without the closing `"""`.
    UnterminatedTextBlock,
    /// `\q` in a string.
    UnknownEscape(char),
    /// `1e`, `1.2.3`.
    BadNumber(String),

    // --- Grammar ---
    /// A line that starts with a word that is no statement.
    UnknownStatement {
        /// The word.
        found: String,
        /// The nearest statement.
        suggestion: Option<String>,
        /// Every statement there is.
        statements: Vec<&'static str>,
    },
    /// Something else than the grammar allows here.
    Expected {
        /// What would fit, as prose: "`global` or `local`".
        expected: String,
        /// What is there, as prose.
        found: String,
        /// The nearest word that would fit.
        suggestion: Option<String>,
    },
    /// `{{` in narration without `}}`.
    UnclosedPlaceholder,
    /// A placeholder's format after `:` that is none: `{{ x :g4 }}`.
    BadNumberFormat {
        /// What was written.
        found: String,
    },
    /// Parentheses or operators nested past [`crate::limits::MAX_DEPTH`].
    TooDeep {
        /// The limit.
        limit: usize,
    },

    // --- Names ---
    /// A name that was never defined.
    UnknownName {
        /// The name.
        name: String,
        /// What kind of thing was wanted: "frame", "vector", "frame or vector".
        wanted: &'static str,
        /// The nearest defined name.
        suggestion: Option<String>,
    },
    /// `color teal`.
    UnknownColor {
        /// The name.
        name: String,
        /// The nearest colour.
        suggestion: Option<String>,
    },
    /// A name of the wrong kind: a vector where a frame is needed.
    WrongKind {
        /// The name.
        name: String,
        /// What it is.
        found: &'static str,
        /// What was wanted.
        wanted: &'static str,
    },
    /// A name defined twice.
    Duplicate {
        /// The name.
        name: String,
        /// Where it was first defined.
        first: Span,
    },
    /// A name the language already gives a meaning: an axis, a unit, a constant.
    ReservedName {
        /// The name.
        name: String,
        /// What it names: "an axis", "a constant".
        meaning: &'static str,
    },
    /// A second `view`.
    SecondView {
        /// Where the first is.
        first: Span,
    },
    /// `view from (0, 0, 0)`: no direction.
    NoViewDirection,
    /// A second `lesson` title.
    SecondTitle {
        /// Where the first title is.
        first: Span,
    },

    // --- Numbers and expressions ---
    /// `foo(1)`.
    UnknownFunction {
        /// The name.
        name: String,
        /// The nearest function.
        suggestion: Option<String>,
        /// Every function there is: the language's, then the lesson's.
        functions: Vec<String>,
    },
    /// `define sqrt(x) = …`: the name of a built-in function.
    BuiltinFunctionName {
        /// The name.
        name: String,
    },
    /// A `define` whose body calls the function being defined.
    CallsItself {
        /// The function.
        name: String,
    },
    /// A `define` one call of which would evaluate more than
    /// [`crate::limits::MAX_DEFINITION_TERMS`] terms.
    DefinitionTooLarge {
        /// The terms one call would evaluate.
        terms: u64,
        /// The limit.
        max: u64,
    },
    /// A `define` that calls definitions nested deeper than
    /// [`crate::limits::MAX_DEFINITION_DEPTH`].
    DefinitionTooDeep {
        /// The limit.
        max: usize,
    },
    /// A call of a lesson's function with the wrong number of arguments.
    DefinitionArguments {
        /// The function.
        name: String,
        /// Its parameters.
        parameters: Vec<String>,
        /// The arguments written.
        found: usize,
        /// Where the function is defined.
        definition: Span,
    },
    /// An error in the body of a lesson's function, at a call; the error points into the body.
    InDefinition {
        /// The call the lesson's line makes.
        call: Span,
        /// The functions called, from that call's to the one whose body has the error.
        through: Vec<String>,
        /// What is wrong in the body.
        inner: Box<ErrorKind>,
    },
    /// A `define` with more than [`crate::limits::MAX_PARAMETERS`] parameters.
    TooManyParameters {
        /// The limit.
        max: usize,
    },
    /// A call of a lesson's function whose definition has an error.
    BrokenFunction {
        /// The function.
        name: String,
        /// Where it is defined.
        definition: Span,
    },
    /// A lesson's function named without a call, as a value.
    FunctionAsValue {
        /// The function.
        name: String,
    },
    /// `foo` in an expression.
    UnknownConstant {
        /// The name.
        name: String,
        /// The nearest constant or function.
        suggestion: Option<String>,
        /// Two names it is made of, `bi` of `b` and `i`: a product written without its space.
        glued: Option<(String, String)>,
        /// Where a later line defines it.
        later: Option<Span>,
    },
    /// `90deg - atan2(2, 4) rad`: a unit after a space applies to the whole sum before it, so
    /// the angle and the number being added are the teacher's two terms.
    UnitOverSum {
        /// The unit, as written.
        unit: String,
        /// The last term, as written.
        term: String,
    },
    /// `sqrt(1, 2)`: the wrong number of arguments.
    ArgumentCount {
        /// The function.
        function: &'static str,
        /// The numbers of arguments it takes.
        takes: String,
        /// The same, in a few words for the label.
        short: String,
        /// Whether the numbers taken call for "arguments", not "argument".
        plural: bool,
        /// How it is written, in each of its forms.
        forms: &'static [&'static str],
        /// How many it was given.
        found: usize,
    },
    /// Two values an operator does not combine: an angle added to a plain number, say.
    Incompatible {
        /// The operator.
        op: Operator,
        /// The left operand's kind.
        left: Kind,
        /// The right operand's kind.
        right: Kind,
    },
    /// `dot(1, (1, 0, 0))`.
    DotOf {
        /// The left argument's kind.
        left: Kind,
        /// The right argument's kind.
        right: Kind,
    },
    /// `angle(1, (1, 0, 0))`.
    AngleOf {
        /// The left argument's kind.
        left: Kind,
        /// The right argument's kind.
        right: Kind,
    },
    /// A plain number where an angle is needed.
    AngleWithoutUnit,
    /// `90deg deg`.
    UnitTwice,
    /// An angle where a plain number is needed.
    UnexpectedAngle,
    /// An angle past [`crate::limits::MAX_ANGLE_DEG`].
    AngleTooLarge {
        /// The limit, in degrees.
        max_deg: f64,
    },
    /// `1/0`, `sqrt(-1)`, `1e308 * 10`.
    NotFinite(f64),

    // --- Values ---
    /// A value of the wrong kind.
    Type {
        /// What was needed: "a quaternion (w, x, y, z)".
        expected: &'static str,
        /// What was there.
        found: Kind,
    },
    /// `expect a < b` where a or b is not a number or an angle.
    NotComparable,
    /// An axis sequence that is not one of the twelve.
    BadSequence(String),
    /// `multiply v by …` with v off the XY plane.
    NotInPlane(String),
    /// `multiply v by q` with q not complex.
    NotComplex,
    /// `drift … steps 0`.
    DriftSteps {
        /// The limit.
        max: u64,
        /// What was given.
        found: f64,
    },
    /// A tuple of the wrong length.
    TupleLength {
        /// "a tuple".
        what: &'static str,
        /// How many numbers.
        expected: usize,
        /// How many were given.
        found: usize,
    },
    /// A frame's quaternion is not unit.
    NotUnit {
        /// Its norm.
        norm: f64,
    },
    /// A rotation about an axis with no direction.
    Axis(AxisError),
    /// `normalize` of a vector or quaternion too short to have a direction: zero, or a length
    /// that is rounding noise.
    NoDirection {
        /// `vector` or `quaternion`.
        what: &'static str,
        /// Its length.
        length: f64,
    },
    /// `axis(q)` of the identity.
    NoAxis,
    /// `for 0 seconds`.
    BadDuration(f64),
    /// `quat(M)` of a matrix that is not a rotation.
    NotRotation {
        /// `max |MᵀM − I|`.
        orthogonality: f64,
        /// Its determinant.
        det: f64,
    },
    /// `entry(M, 4, 1)`.
    NoEntry(f64),
    /// A negative or infinite weight in `weighted_mean`.
    BadWeight(f64),
    /// A mean of no weight at all.
    NoMean,
    /// `speeds(F)` of a frame whose speed is not plotted.
    NotPlotted {
        /// The frame.
        frame: String,
        /// "speed" or "norm".
        what: &'static str,
    },
    /// `swept(X)` of something that never moved.
    NeverMoved(String),
    /// `v.w`, `q.a`, `(1).x`: a component the value does not have.
    NoComponent {
        /// The value's kind.
        kind: Kind,
        /// The component asked for.
        name: String,
        /// The components it has.
        components: &'static [&'static str],
    },
    /// A vector rotated about a local axis.
    LocalAxisOfVector(String),
    /// `rotate FRAME local AXIS to ANGLE` where the frame's swing away from the axis is a half
    /// turn, so that its angle about the axis is undefined.
    NoJointAngle {
        /// The frame.
        frame: String,
    },
    /// `frames 0`, `frames 2.5`, `frames 1e9`.
    FrameCount {
        /// The largest allowed.
        max: u64,
        /// What was given.
        found: f64,
    },
    /// The whole lesson asks for too many animation frames.
    TooManyFrames {
        /// The limit.
        max: u64,
    },
    /// `together` inside `together`.
    NestedTogether {
        /// Where the open one starts.
        open: Span,
    },
    /// `end` without `together`.
    EndWithoutTogether,
    /// `together` never ended.
    UnclosedTogether,
    /// A `step` between `together` and `end`.
    StepInTogether {
        /// Where the open one starts.
        open: Span,
    },
    /// `repeat 1e6`, `repeat 2.5`.
    RepeatCount {
        /// The limit.
        max: u64,
        /// What was given.
        found: f64,
    },
    /// `repeat` without its `end`.
    UnclosedRepeat,
    /// A name defined between `repeat` and `end`.
    DefinedInRepeat {
        /// The name.
        name: String,
    },
    /// Past [`crate::limits::MAX_EVALUATIONS`].
    TooManyEvaluations {
        /// The limit.
        max: u64,
    },
    /// More steps or names than a lesson may have.
    TooMany {
        /// What there are too many of.
        what: &'static str,
        /// The limit.
        max: usize,
    },
    /// An `expand` that would write more than a narration can hold.
    ExpansionTooLarge {
        /// The limit.
        max: usize,
    },
    /// An `expand` of more factors than a narration can hold.
    TooManyFactors {
        /// The limit.
        max: usize,
    },
    /// `expand a / b` with b not a nonzero number.
    ExpandDivisor,
    /// `expand q^n` with n not a small whole number.
    ExpandPower {
        /// The largest power.
        max: u32,
    },
    /// `expand` of something that is not a quaternion with number or symbol coefficients.
    ExpandCoefficient,
    /// `within -1`.
    BadTolerance(f64),

    // --- Checks ---
    /// An `expect a < b` or `expect a > b` that does not hold.
    InequalityFailed {
        /// The left value.
        left: Value,
        /// `<` or `>`.
        sign: &'static str,
        /// The right value.
        right: Value,
    },
    /// `expect … throughout` in a step with no motion yet.
    ThroughoutWithoutMotion,
    /// `expect … throughout` between `together` and `end`.
    ThroughoutInTogether {
        /// Where the `together` starts.
        open: Span,
    },
    /// Past [`crate::limits::MAX_THROUGHOUT_TERMS`].
    TooManyThroughout {
        /// The limit.
        max: u64,
    },
    /// A name `throughout` looks at before it is defined, or a plot's value before its first.
    NotThereYet {
        /// The name.
        name: String,
    },
    /// A function of a whole motion (`speeds`, `swept`) in `expect … throughout`.
    WholeMotionThroughout {
        /// The function.
        function: &'static str,
    },
    /// `increasing` or `decreasing` without `throughout`.
    TrendWithoutThroughout,
    /// `expect … increasing throughout` that falls somewhere, or `decreasing` that rises.
    NotMonotone {
        /// What was checked, as written.
        name: String,
        /// `increasing` or `decreasing`.
        trend: &'static str,
        /// Its value the frame before.
        before: Value,
        /// Its value at the frame it fails.
        after: Value,
        /// How far it may go the wrong way.
        tolerance: f64,
    },
    /// A check of `expect … throughout` that fails at one moment of the step.
    FailedAt {
        /// Where.
        moment: Moment,
        /// How it fails there.
        failure: Box<ErrorKind>,
    },
    /// A `follow` whose formula at `t = 0` is not where the frame is.
    FollowJumps {
        /// Where the frame is.
        frame: Value,
        /// The formula at `t = 0`.
        start: Value,
    },
    /// A table of samples that cannot be read, or is wrong.
    Data(crate::data::DataError),
    /// `columns 2 to 5`: not three columns.
    ColumnWidth {
        /// How many were asked for.
        found: usize,
    },
    /// `column 0`, `column 1.5`.
    ColumnNumber(f64),
    /// `in furlongs`.
    UnknownDataUnit {
        /// What was written.
        found: String,
        /// The units there are.
        units: Vec<&'static str>,
    },
    /// `imu.gyr`.
    NoColumnNamed {
        /// The table.
        table: String,
        /// The name asked for.
        name: String,
        /// The table's columns.
        columns: Vec<String>,
    },
    /// A table's name used as a value.
    TableAsValue {
        /// The table.
        name: String,
        /// Its columns.
        columns: Vec<String>,
    },
    /// `sample(imu.gyro, 0)`, or past the last row.
    SampleIndex {
        /// The row asked for.
        found: f64,
        /// How many there are.
        rows: usize,
    },
    /// A filter's gain below 0, or not finite.
    BadGain(f64),
    /// `fused with` on an angular velocity `in world`.
    FusedInWorld,
    /// A table of one row, which no step can be taken in.
    TooFewSamples,
    /// Not a table's column of the kind wanted.
    NotAColumn {
        /// What was wanted.
        wanted: &'static str,
    },
    /// Columns of two tables in one `integrate`.
    OtherTable,
    /// An `expect` that does not hold.
    ExpectFailed {
        /// What was checked, as written.
        name: String,
        /// The expected value (its negative, when `up to sign` found that nearer).
        expected: Value,
        /// The actual value.
        actual: Value,
        /// The largest component of the difference.
        max_difference: f64,
        /// The tolerance it had to be within.
        tolerance: f64,
        /// Whether −expected was accepted too.
        up_to_sign: bool,
        /// Whether −expected would have passed, had `up to sign` been written.
        negative_matches: bool,
    },
}

impl From<AxisError> for ErrorKind {
    fn from(error: AxisError) -> Self {
        Self::Axis(error)
    }
}

impl ErrorKind {
    /// Whether this is an `expect` that does not hold: the lesson's state is as the teacher
    /// meant it, so later statements are still evaluated and their failures still reported.
    #[must_use]
    pub fn is_failed_check(&self) -> bool {
        match self {
            Self::ExpectFailed { .. } | Self::InequalityFailed { .. } | Self::NotMonotone { .. } => true,
            Self::FailedAt { failure, .. } => failure.is_failed_check(),
            Self::InDefinition { inner, .. } => inner.is_failed_check(),
            _ => false,
        }
    }

    /// The message, the label under the caret, the hint and the notes: each kind's words, in
    /// one place.
    #[must_use]
    #[expect(clippy::too_many_lines, reason = "one arm per kind, each the whole of its text")]
    pub fn describe(&self) -> Description {
        let did_you_mean = |s: &Option<String>| s.as_ref().map(|s| format!("did you mean `{s}`?"));
        let text =
            |message: String, label: &str| Description { message, label: label.into(), ..Description::default() };
        match self {
            Self::NotUtf8 => text("this byte is not UTF-8 text".into(), "not UTF-8"),
            Self::UnexpectedCharacter(c) => Description {
                help: match c {
                    '\t' => Some("use spaces, not tabs, inside a statement".into()),
                    '.' => Some("a component is written right after its value, with no space: `v.x`, `q.w`, `angles.2`".into()),
                    _ => None,
                },
                ..text(format!("unexpected character {}", describe_char(*c)), "not part of the lesson language")
            },
            Self::UnterminatedString => {
                text("this string has no closing `\"` on its line".into(), "this string is never closed")
            }
            Self::UnterminatedTextBlock => {
                text("this text block has no closing `\"\"\"`".into(), "this text block is never closed")
            }
            Self::UnknownEscape(c) => Description {
                help: Some("the escapes are `\\\"`, `\\\\`, `\\n` and `\\t`".into()),
                ..text(format!("unknown escape `\\{c}` in a string"), "not an escape")
            },
            Self::BadNumber(literal) => text(format!("`{literal}` is not a number"), "not a number"),
            Self::UnknownStatement { found, suggestion, statements } => Description {
                help: did_you_mean(suggestion).or_else(|| {
                    let all: Vec<String> = statements.iter().map(|s| format!("`{s}`")).collect();
                    Some(format!("a line starts with one of {}", all.join(", ")))
                }),
                ..text(format!("unknown statement `{found}`"), "not a statement")
            },
            Self::Expected { expected, found, suggestion } => Description {
                help: did_you_mean(suggestion),
                ..text(format!("expected {expected}, found {found}"), &format!("expected {expected}"))
            },
            Self::UnclosedPlaceholder => Description {
                help: Some("a value in narration is written `{{ expression }}`".into()),
                ..text("this `{{` has no closing `}}`".into(), "never closed")
            },
            Self::BadNumberFormat { found } => Description {
                help: Some(format!(
                    "write `:eN` for scientific notation or `:fN` for N digits after the point, N up to {}: `{{{{ x :e3 }}}}`",
                    crate::format::NumberFormat::MAX_DIGITS
                )),
                ..text(format!("`{found}` is not a number format"), "not a number format")
            },
            Self::TooDeep { limit } => {
                text(format!("this expression is nested more than {limit} levels deep"), &format!("{limit} levels deep here"))
            }
            Self::UnknownName { name, wanted, suggestion } => Description {
                help: did_you_mean(suggestion),
                ..text(format!("unknown {wanted} `{name}`"), &format!("no {wanted} has this name"))
            },
            Self::UnknownColor { name, suggestion } => {
                Description { help: did_you_mean(suggestion), ..text(format!("unknown colour `{name}`"), "not a colour") }
            }
            Self::WrongKind { name, found, wanted } => {
                text(format!("`{name}` is a {found}, not a {wanted}"), &format!("a {found}, not a {wanted}"))
            }
            Self::Duplicate { name, first } => Description {
                earlier: Some(Earlier { span: *first, label: "first defined here" }),
                help: Some(format!(
                    "choose another name; a name is defined once (a `let` takes a new value with `set {name} = …`, a frame or vector changes by a motion)"
                )),
                ..text(format!("`{name}` is already defined"), "defined again")
            },
            Self::ReservedName { name, meaning } => Description {
                help: Some("choose another name, such as `v` or `body`".into()),
                ..text(
                    format!("`{name}` is the name of {meaning} and cannot name anything else"),
                    &format!("already {meaning}"),
                )
            },
            Self::SecondView { first } => Description {
                help: Some("a lesson is seen from one place; keep the view that serves every step".into()),
                earlier: Some(Earlier { span: *first, label: "first view here" }),
                ..text("the lesson already has a view".into(), "second view")
            },
            Self::NoViewDirection => Description {
                help: Some("give the direction the class looks from, such as `view from (1, -1.6, 0.9)`".into()),
                ..text("(0, 0, 0) is no direction to look from".into(), "no direction")
            },
            Self::SecondTitle { first } => Description {
                earlier: Some(Earlier { span: *first, label: "first title here" }),
                ..text("the lesson already has a title".into(), "second title")
            },
            Self::UnknownFunction { name, suggestion, functions } => Description {
                help: Some({
                    let all: Vec<String> = functions.iter().map(|f| format!("`{f}`")).collect();
                    match did_you_mean(suggestion) {
                        Some(hint) => format!("{hint} The functions are {}", all.join(", ")),
                        None => format!("the functions are {}", all.join(", ")),
                    }
                }),
                ..text(format!("unknown function `{name}`"), "no function has this name")
            },
            Self::BuiltinFunctionName { name } => Description {
                help: Some("choose another name for the lesson's own function".into()),
                ..text(format!("`{name}` is a function of the language and cannot be defined again"), "already a function")
            },
            Self::CallsItself { name } => Description {
                help: Some(
                    "a function of the lesson may call those defined before it, not itself; repeat a step with `repeat` and `set`".into(),
                ),
                ..text(format!("`{name}` calls itself"), "the function being defined")
            },
            Self::DefinitionTooLarge { terms, max } => Description {
                help: Some("a call evaluates its body with the bodies of the functions it calls: call them fewer times, or store a result with `let`".into()),
                ..text(format!("one call of this function would evaluate {terms} terms, more than {max}"), "too many terms for one call")
            },
            Self::DefinitionTooDeep { max } => Description {
                help: Some("define fewer layers of functions calling functions".into()),
                ..text(format!("functions call functions more than {max} deep here"), "calls nested too deep")
            },
            Self::DefinitionArguments { name, parameters, found, definition } => {
                let count = parameters.len();
                Description {
                    earlier: Some(Earlier { span: *definition, label: "defined here" }),
                    help: Some(format!("write it `{name}({})`", parameters.join(", "))),
                    ..text(
                        format!("`{name}` takes {count} argument{}, found {found}", plural(count)),
                        &format!("takes {count}, not {found}"),
                    )
                }
            }
            Self::InDefinition { call, through, inner } => {
                let mut description = inner.describe();
                let called = match through.as_slice() {
                    [only] => format!("in `{only}`, called from this line"),
                    [first, rest @ ..] => {
                        let rest: Vec<String> = rest.iter().map(|f| format!("`{f}`")).collect();
                        format!("in {}, called by `{first}`, called from this line", rest.join(", called by "))
                    }
                    [] => "in a function of the lesson".into(),
                };
                if let ErrorKind::UnknownConstant { suggestion: None, later: None, glued: None, .. } = **inner {
                    description.help = Some(
                        "a function's body sees its parameters and the lesson's names, not a caller's `t` or counter: pass it as a parameter, `define f(…, t) = …`".into(),
                    );
                }
                if description.earlier.is_none() {
                    description.earlier = Some(Earlier { span: *call, label: "in this call" });
                    description.notes.insert(0, called);
                } else {
                    description.notes.insert(0, called.replace(", called from this line", ""));
                }
                description
            }
            Self::TooManyParameters { max } => Description {
                help: Some("pass a vector or a quaternion where several numbers go together".into()),
                ..text(format!("a function takes at most {max} parameters"), "one parameter too many")
            },
            Self::BrokenFunction { name, definition } => Description {
                earlier: Some(Earlier { span: *definition, label: "defined here, with an error" }),
                help: Some("fix the error in its definition first".into()),
                ..text(format!("`{name}` cannot be called: its definition has an error"), "its definition has an error")
            },
            Self::FunctionAsValue { name } => Description {
                help: Some(format!("call it with its arguments, `{name}(…)`")),
                ..text(format!("`{name}` is a function of the lesson, not a value"), "a function, not called")
            },
            Self::UnknownConstant { name, suggestion, glued, later } => Description {
                earlier: later.map(|span| Earlier { span, label: "defined here, later" }),
                help: match (later, glued) {
                    (Some(_), _) => Some(format!("`{name}` is defined after this line: move its definition before it")),
                    (None, Some((a, b))) => Some(format!("for the product of `{a}` and `{b}`, write `{a} {b}` or `{a} * {b}`")),
                    (None, None) => did_you_mean(suggestion).or_else(|| {
                        Some("define it before this line, with `let`, `symbol`, `frame` or `vector`".into())
                    }),
                },
                ..text(format!("unknown name `{name}`"), "not defined")
            },
            Self::UnitOverSum { unit, term } => Description {
                help: Some(format!(
                    "a unit written after a space applies to the whole expression before it; for the last term alone, bracket it: `({term} {unit})`"
                )),
                ..text("cannot add or subtract an angle and a number".into(), &format!("`{unit}` applies to all of this"))
            },
            Self::ArgumentCount { function, takes, short, plural: many, forms, found } => {
                let counts = takes;
                let last = if *many { 2 } else { 1 };
                let forms: Vec<String> = forms.iter().map(|f| format!("`{f}`")).collect();
                Description {
                    help: Some(format!("write it {}", forms.join(" or "))),
                    ..text(
                        format!("`{function}` takes {counts} argument{}, found {found}", plural(last)),
                        &format!("takes {short}, not {found}"),
                    )
                }
            }
            Self::Incompatible { op, left, right } => {
                let message = match op {
                    Operator::Pow => format!("cannot raise {} to the power of {}", left.article(), right.article()),
                    _ if left == right => format!("cannot {} two {}", op.verb(), left.plural()),
                    _ => format!("cannot {} {} and {}", op.verb(), left.article(), right.article()),
                };
                let label = if matches!((left, right), (Kind::Angle, Kind::Number) | (Kind::Number, Kind::Angle)) {
                    "units do not match".to_owned()
                } else {
                    format!("{} and {} do not {}", left.article(), right.article(), op.verb())
                };
                text(message, &label)
            }
            Self::DotOf { left, right } => text(
                format!("cannot take the dot product of {} and {}", left.article(), right.article()),
                "not two vectors or two quaternions",
            ),
            Self::AngleOf { left, right } => text(
                format!(
                    "the angle is between two vectors or two orientations, not {} and {}",
                    left.article(),
                    right.article()
                ),
                "not two vectors or two orientations",
            ),
            Self::AngleWithoutUnit => Description {
                help: Some("write the unit after the number: `90deg`, `-45deg` or `pi/2 rad`".into()),
                ..text("this angle has no unit".into(), "needs `deg` or `rad`")
            },
            Self::UnitTwice => text("this angle already has a unit".into(), "second unit"),
            Self::UnexpectedAngle => Description {
                help: Some("remove the unit: here a plain number is wanted".into()),
                ..text("expected a plain number, found an angle".into(), "an angle")
            },
            Self::AngleTooLarge { max_deg } => {
                text(format!("an angle may be at most {max_deg}° (a thousand turns)"), &format!("more than {max_deg}°"))
            }
            Self::NotFinite(x) => text(format!("this evaluates to {x}, not a finite number"), "not finite"),
            Self::Type { expected, found } => Description {
                help: (*expected == QUATERNION && *found == Kind::Vector).then(|| {
                    "three numbers make a vector (x, y, z); a quaternion has four, scalar first: (w, x, y, z)".into()
                }),
                ..text(format!("expected {expected}, found {}", found.article()), &format!("expected {expected}"))
            },
            Self::NotComparable => text("`<` and `>` compare numbers or angles".into(), "not two numbers or two angles"),
            Self::BadSequence(found) => Description {
                help: Some(format!("use one of {}", crate::math::euler::SEQUENCES.join(", "))),
                ..text(format!("`{found}` is not an Euler axis sequence"), "not one of the twelve sequences")
            },
            Self::NotInPlane(name) => {
                text(format!("`{name}` is not in the XY plane, so it is not a complex number x + y i"), "has a z component")
            }
            Self::NotComplex => text(
                "a point of the plane is multiplied by a complex number a + b i, with no j or k part".into(),
                "has a j or k part",
            ),
            Self::DriftSteps { max, found } => text(
                format!("a drift composes a whole number of rotations from 1 to {max}, found {found}"),
                &format!("not a whole number from 1 to {max}"),
            ),
            Self::TupleLength { what, expected, found } => {
                text(format!("{what} needs {expected} numbers, found {found}"), &format!("expected {expected} numbers"))
            }
            Self::NotUnit { norm } => Description {
                help: Some("divide by the norm, or write exact values such as `sqrt(2)/2`".into()),
                ..text(
                    format!("a frame's quaternion must be unit, but this one has norm {}", short(*norm)),
                    &format!("norm {}, not 1", short(*norm)),
                )
            },
            Self::Axis(error) => text(error.to_string(), "no direction"),
            Self::NoAxis => Description {
                help: Some("the identity turns by 0° about every axis; compare `angle(q)` with 0deg first".into()),
                ..text("the identity rotation has no axis".into(), "turns by 0°")
            },
            Self::NotRotation { orthogonality, det } => Description {
                help: Some(if *orthogonality > crate::math::matrix::ROTATION_TOLERANCE {
                    format!(
                        "a rotation matrix has orthonormal columns and determinant 1; these columns are not orthonormal: transpose(M)·M differs from the identity by up to {}",
                        magnitude(*orthogonality)
                    )
                } else {
                    format!(
                        "a rotation matrix has orthonormal columns and determinant 1; these are orthonormal, but the determinant is {}, so the matrix is a mirror (a reflection), not a rotation",
                        crate::format::signed(*det)
                    )
                }),
                ..text("this matrix is not a rotation, so it has no quaternion".into(), "not a rotation")
            },
            Self::BadDuration(found) => text(
                format!("a time must be a finite number of seconds, more than 0, not {}", short(*found)),
                "not a time",
            ),
            Self::NoEntry(found) => {
                text(format!("a 3×3 matrix's rows and columns are 1, 2 and 3, not {}", short(*found)), "not 1, 2 or 3")
            }
            Self::BadWeight(found) => {
                text(format!("a weight must be a finite number, 0 or more, not {}", short(*found)), "not a weight")
            }
            Self::NoMean => Description {
                help: Some("give at least one orientation a positive weight; orientations spread evenly, such as 1 and i (no turn, and a half turn about x), have no one mean".into()),
                ..text("these orientations have no mean: no weight, or no orientation nearer to all of them than another".into(), "no mean")
            },
            Self::NoComponent { kind, name, components } => Description {
                help: Some(if components.is_empty() {
                    match kind {
                        Kind::Matrix => "a matrix's entries are `entry(M, row, column)`, from 1".into(),
                        _ => format!("{} has no components", kind.article()),
                    }
                } else {
                    let all: Vec<String> = components.iter().map(|c| format!("`.{c}`")).collect();
                    format!("{} has {}", kind.article(), all.join(", "))
                }),
                ..text(format!("{} has no component `{name}`", kind.article()), "no such component")
            },
            Self::NotPlotted { frame, what } => Description {
                help: Some(if *what == "error" {
                    format!("an error is plotted by `integrate {frame} … against EXACT`, and only after it")
                } else if *what == "tilt" {
                    format!("a tilt is plotted by `integrate {frame} with GYRO at TIME … fused with ACCEL gain K`, and only after it")
                } else {
                    format!("write `plot {frame} {what}` before the motions it should follow")
                }),
                ..text(format!("`{frame}`'s {what} is not plotted, or not yet"), "no such plot so far")
            },
            Self::NeverMoved(name) => text(format!("`{name}` has not moved yet: it swept no angle"), "never moved"),
            Self::NoJointAngle { frame } => Description {
                help: Some("turn it by an angle instead, `rotate FRAME local AXIS ANGLE`, or about another axis".into()),
                ..text(
                    format!("`{frame}` is tilted a half turn away from this axis, so it has no angle about it to turn to"),
                    "no angle about this axis",
                )
            },
            Self::LocalAxisOfVector(name) => Description {
                help: Some(
                    "rotate the vector about a global axis, or `map` a frame's local axis into a vector first".into(),
                ),
                ..text(format!("`{name}` is a vector: it has no local axes"), "a vector has no local axes")
            },
            Self::FrameCount { max, found } => text(
                format!("the number of frames must be a whole number from 1 to {max}, found {found}"),
                &format!("not a whole number from 1 to {max}"),
            ),
            Self::TooManyFrames { max } => {
                text(format!("the lesson asks for more than {max} animation frames in all"), "past the limit")
            }
            Self::NestedTogether { open } => Description {
                help: Some("end the first with `end` before starting another".into()),
                earlier: Some(Earlier { span: *open, label: "the first starts here" }),
                ..text("`together` inside `together`".into(), "already together")
            },
            Self::EndWithoutTogether => Description {
                help: Some("`end` closes a `together` or a `repeat` block".into()),
                ..text("`end` without `together` or `repeat`".into(), "nothing to end")
            },
            Self::UnclosedTogether => Description {
                help: Some("write `end` after the last motion that plays at once".into()),
                ..text("this `together` has no `end`".into(), "never ended")
            },
            Self::StepInTogether { open } => Description {
                help: Some("end the motions with `end` before the next step".into()),
                earlier: Some(Earlier { span: *open, label: "together starts here" }),
                ..text("a step cannot start between `together` and `end`".into(), "inside together")
            },
            Self::RepeatCount { max, found } => text(
                format!("a `repeat` repeats a whole number of times from 0 to {max}, not {}", short(*found)),
                &format!("not a whole number from 0 to {max}"),
            ),
            Self::UnclosedRepeat => Description {
                help: Some("write `end` after the last statement to repeat".into()),
                ..text("this `repeat` has no `end`".into(), "never ended")
            },
            Self::DefinedInRepeat { name } => Description {
                help: Some(format!("define `{name}` before the `repeat`, and change it inside with `set {name} = …` (a `let`) or a motion (a frame or vector)")),
                ..text(format!("`{name}` is defined inside a `repeat`, and would be defined again the second time round"), "defined again each time round")
            },
            Self::TooManyEvaluations { max } => Description {
                help: Some("repeat fewer times, or fewer statements".into()),
                ..text(format!("the lesson carries out more than {max} statements, counting each time round a `repeat`"), "past the limit")
            },
            Self::TooMany { what, max } => text(format!("a lesson may have at most {max} {what}"), "past the limit"),
            Self::ExpansionTooLarge { max } => text(format!("this expansion has more than {max} terms"), "past the limit"),
            Self::TooManyFactors { max } => {
                text(format!("an `expand` writes out at most {max} factors"), "past the limit")
            }
            Self::ExpandDivisor => text("`expand` divides only by a nonzero number".into(), "not a nonzero number"),
            Self::ExpandPower { max } => {
                text(format!("`expand` raises only to a whole power from 0 to {max}"), &format!("not a whole number from 0 to {max}"))
            }
            Self::ExpandCoefficient => text(
                "`expand` multiplies quaternions with number or symbol coefficients".into(),
                "not a number or a symbol",
            ),
            Self::BadTolerance(found) => {
                text(format!("a tolerance must be a positive number, found {found}"), "not a positive number")
            }
            Self::ThroughoutWithoutMotion => Description {
                help: Some("`throughout` checks every frame of the motions of its step, or of the last step that moved, so it goes after them; a state is checked without `throughout`".into()),
                ..text("`throughout` has no motion to check: nothing has moved yet".into(), "no motion yet")
            },
            Self::ThroughoutInTogether { open } => Description {
                help: Some("put the check after the `end` of the motions it is about".into()),
                earlier: Some(Earlier { span: *open, label: "together starts here" }),
                ..text("`throughout` between `together` and `end`: these motions are not laid out yet".into(), "inside together")
            },
            Self::TooManyThroughout { max } => Description {
                help: Some("a `throughout` evaluates its check at every frame of the motion: check fewer frames (a shorter motion, or a step of its own), or a shorter expression".into()),
                ..text(
                    format!("the lesson's `throughout` checks would evaluate more than {max} terms in all, each check's terms once a frame"),
                    "one check too many",
                )
            },
            Self::NotThereYet { name } => Description {
                help: Some(format!("`throughout` looks at every frame of a step's motions; define `{name}` before them, or check it after a step of its own")),
                ..text(format!("`{name}` is not there yet when the motions `throughout` checks begin"), "not there yet")
            },
            Self::WholeMotionThroughout { function } => Description {
                help: Some(format!("`{function}` already covers the whole motion: check it without `throughout`")),
                ..text(format!("`{function}` sums up a whole motion, so it has no value at one frame of it"), "a whole motion")
            },
            Self::TrendWithoutThroughout => Description {
                help: Some("add `throughout`: `expect EXPR increasing throughout` compares every frame of the step's motions with the one before".into()),
                ..text("`increasing` and `decreasing` compare frame with frame, so they need `throughout`".into(), "needs throughout")
            },
            Self::NotMonotone { name, trend, before, after, tolerance } => Description {
                notes: vec![format!("the frame before  {}", before.labelled()), format!("this frame        {}", after.labelled())],
                ..text(
                    format!(
                        "expectation failed: `{name}` is not {trend}: it goes the other way by more than {}",
                        match after {
                            Value::Angle(_) => format!("{}°", magnitude(tolerance.to_degrees())),
                            _ => magnitude(*tolerance),
                        }
                    ),
                    if *trend == "increasing" { "falls here" } else { "rises here" },
                )
            },
            Self::FailedAt { moment, failure } => {
                let inner = failure.describe();
                let time = moment.time.map_or_else(String::new, |t| format!(", t = {} s", magnitude(t)));
                let held = match moment.frame {
                    1 => String::new(),
                    2 => "frame 1 holds; ".into(),
                    n => format!("frames 1 to {} hold; ", n - 1),
                };
                let mut notes = vec![format!(
                    "{held}frame {}{time} of the {} of step {} is the first that does not",
                    moment.frame, moment.of, moment.step
                )];
                notes.extend(inner.notes);
                let message = inner.message.replacen(
                    "expectation failed:",
                    &format!("expectation failed at frame {} of step {}{time}:", moment.frame, moment.step),
                    1,
                );
                Description { message, notes, ..inner }
            }
            Self::FollowJumps { frame, start } => Description {
                help: Some("`follow` moves the frame along the formula from t = 0, so the formula must start where the frame is: set the frame there first, or change the formula".into()),
                notes: vec![format!("the frame      {}", frame.labelled()), format!("formula at t=0 {}", start.labelled())],
                ..text("the formula does not start where the frame is".into(), "would jump")
            },
            Self::Data(error) => {
                use crate::data::DataError as D;
                let (label, help) = match error {
                    D::Unreadable { .. } => ("cannot be read", Some("the path is relative to the lesson's folder; copy the file there, e.g. into `data/` beside the lesson".to_owned())),
                    D::Outside { .. } => ("outside the lesson's folder", Some("copy the file into the lesson's folder, e.g. into `data/` beside it: a lesson never reads elsewhere, so a shared folder of lessons cannot read a key or a password".to_owned())),
                    D::TooLarge { .. } => ("too large", Some("keep the rows and columns the lesson uses, or every n-th row".to_owned())),
                    D::Empty { .. } => ("no samples", None),
                    D::NoColumn { .. } => ("no such column", Some("columns are counted from 1, as the header lists them".to_owned())),
                    D::HeaderUnit { .. } => ("another unit", Some("give the column the unit its header names, or check that it is the column meant".to_owned())),
                    D::NoHeader { .. } => ("no header", Some("the first row names the columns, e.g. `Time (s),Gyroscope X (deg/s),…`".to_owned())),
                    D::RowLength { .. } => ("a row of another length", None),
                    D::NotNumber { .. } => ("not a number", Some("every cell of the columns the lesson reads must be a finite number: no text, NaN or infinity".to_owned())),
                    D::TimeBackwards { .. } => ("time does not go on", Some("sort the rows by time, and drop repeated rows".to_owned())),
                    D::Malformed { .. } => ("cannot be read as CSV", None),
                };
                Description { help, ..text(error.to_string(), label) }
            }
            Self::ColumnWidth { found } => Description {
                help: Some("a vector is three columns side by side, `columns 2 to 4`; a time is one column".into()),
                ..text(format!("a column is one number or a vector of three, not {found}"), "not 1 or 3 columns")
            },
            Self::ColumnNumber(found) => text(format!("columns are numbered from 1, as the header lists them, not {}", short(*found)), "not a column"),
            Self::UnknownDataUnit { found, units } => Description {
                help: Some(format!("the units are {}", units.iter().map(|u| format!("`{u}`")).collect::<Vec<_>>().join(", "))),
                ..text(format!("`{found}` is not a unit a column can be in"), "not a unit")
            },
            Self::NoColumnNamed { table, name, columns } => Description {
                help: Some(format!("`{table}` has {}", columns.iter().map(|c| format!("`{table}.{c}`")).collect::<Vec<_>>().join(", "))),
                ..text(format!("the table `{table}` has no column `{name}`"), "no such column")
            },
            Self::TableAsValue { name, columns } => Description {
                help: Some(format!("a table's columns are its values: {}", columns.iter().map(|c| format!("`{name}.{c}`")).collect::<Vec<_>>().join(", "))),
                ..text(format!("`{name}` is a table, not a value"), "a table")
            },
            Self::SampleIndex { found, rows } => text(
                format!("the rows are numbered from 1 to {rows}, not {}", short(*found)),
                "no such row",
            ),
            Self::BadGain(found) => text(format!("a filter's gain is a finite number, 0 or more, in 1/s, not {}", short(*found)), "not a gain"),
            Self::FusedInWorld => Description {
                help: Some("write `in body`: a gyroscope and an accelerometer strapped to a body measure in its axes".into()),
                ..text("`fused with` corrects a gyroscope's body-axis readings; these are in the world's axes".into(), "in world")
            },
            Self::TooFewSamples => text("a table of one row has no step to integrate: it needs two samples at least".into(), "one sample"),
            Self::NotAColumn { wanted } => Description {
                help: Some("a table's columns are named by `data … with NAME = columns FIRST to LAST in UNIT`: a gyroscope in deg/s or rad/s, an accelerometer in g or m/s^2, times in s or ms".into()),
                ..text(format!("this is not {wanted}"), "not such a column")
            },
            Self::OtherTable => text("the columns of one `integrate` come from one table".into(), "another table"),
            Self::NoDirection { what, length } => Description {
                help: Some(format!(
                    "below a length of {} a {what}'s direction is rounding noise; check how it was computed (a difference of nearly equal values, say), or handle that case apart",
                    crate::format::precise(crate::math::MIN_AXIS_LENGTH)
                )),
                ..text(
                    format!(
                        "a {what} of length {} has no direction to normalise to",
                        if *length == 0.0 { "0".to_owned() } else { crate::format::precise(*length) }
                    ),
                    "no direction",
                )
            },
            Self::InequalityFailed { left, sign, right } => text(
                format!("expectation failed: {} {sign} {} does not hold", left.precise(), right.precise()),
                "does not hold",
            ),
            Self::ExpectFailed { name, expected, actual, max_difference, tolerance, up_to_sign, negative_matches } => {
                let mut notes = vec![
                    format!("expected   {}", expected.labelled()),
                    format!("actual     {}", actual.labelled()),
                    format!("difference {}", difference_text(&actual.minus(expected))),
                ];
                if *up_to_sign {
                    notes.push("the sign was free: this is the nearer of the two".into());
                }
                // An angle's difference in the degrees its notes are written in.
                let amount = |x: f64| match expected {
                    Value::Angle(_) => format!("{}°", magnitude(x.to_degrees())),
                    _ => magnitude(x),
                };
                Description {
                    help: negative_matches.then(|| {
                        "the negative of the expected value matches: −q is the same rotation as q, so add `up to sign` if either will do"
                            .into()
                    }),
                    notes,
                    ..text(
                        format!("expectation failed: `{name}` differs from the expected value by {}", amount(*max_difference)),
                        &format!("not within {}", amount(*tolerance)),
                    )
                }
            }
        }
    }

    /// Whether this error may only echo a line that could not be parsed: an unknown (or
    /// wrongly kinded) name that such a line mentions, and so may have defined.
    #[must_use]
    pub fn may_be_defined_on(&self, broken_lines: &[&str]) -> bool {
        let name = match self {
            Self::UnknownName { name, .. } | Self::WrongKind { name, .. } | Self::UnknownFunction { name, .. } => name,
            Self::InDefinition { inner, .. } => return inner.may_be_defined_on(broken_lines),
            _ => return false,
        };
        broken_lines
            .iter()
            .any(|line| line.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).any(|word| word == name))
    }
}

impl std::fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.describe().message)
    }
}

/// What a quaternion argument is called in messages.
pub const QUATERNION: &str = "a quaternion (w, x, y, z)";

/// A difference written as a value of its kind: angles in degrees, a matrix as its nine
/// components row by row.
fn difference_text(difference: &Value) -> String {
    match difference {
        Value::Matrix(_) => {
            let components: Vec<String> = difference.components().into_iter().map(fixed).collect();
            format!("{} = ({})", difference.label(), components.join(", "))
        }
        other => other.labelled(),
    }
}

fn describe_char(c: char) -> String {
    match c {
        '\0' => "NUL byte (U+0000)".into(),
        '\t' => "tab".into(),
        c if c.is_control() || c.is_whitespace() => format!("U+{:04X}", u32::from(c)),
        c => format!("`{c}`"),
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::value::{Kind, Operator, Value};

    /// One error of every kind. The match in `every_kind_is_here` has no `_` arm, so a new kind
    /// does not compile until it is added here.
    fn one_of_each() -> Vec<ErrorKind> {
        let span = Span::new(0, 1);
        vec![
            ErrorKind::NotUtf8,
            ErrorKind::UnexpectedCharacter('$'),
            ErrorKind::UnterminatedString,
            ErrorKind::UnterminatedTextBlock,
            ErrorKind::UnknownEscape('q'),
            ErrorKind::BadNumber("1.2.3".into()),
            ErrorKind::UnknownStatement { found: "rotat".into(), suggestion: None, statements: vec!["rotate"] },
            ErrorKind::Expected { expected: "`global`".into(), found: "`globl`".into(), suggestion: None },
            ErrorKind::UnclosedPlaceholder,
            ErrorKind::BadNumberFormat { found: "g4".into() },
            ErrorKind::TooDeep { limit: 64 },
            ErrorKind::UnknownName { name: "b".into(), wanted: "frame", suggestion: None },
            ErrorKind::UnknownColor { name: "teal".into(), suggestion: None },
            ErrorKind::WrongKind { name: "v".into(), found: "vector", wanted: "frame" },
            ErrorKind::Duplicate { name: "v".into(), first: span },
            ErrorKind::ReservedName { name: "pi".into(), meaning: "a constant" },
            ErrorKind::SecondTitle { first: span },
            ErrorKind::SecondView { first: span },
            ErrorKind::NoViewDirection,
            ErrorKind::UnknownFunction { name: "det".into(), suggestion: None, functions: vec!["dot".into()] },
            ErrorKind::UnknownConstant { name: "foo".into(), suggestion: None, glued: None, later: None },
            ErrorKind::UnitOverSum { unit: "rad".into(), term: "atan2(2, 4)".into() },
            ErrorKind::BuiltinFunctionName { name: "sqrt".into() },
            ErrorKind::CallsItself { name: "f".into() },
            ErrorKind::DefinitionTooLarge { terms: 20_000, max: 10_000 },
            ErrorKind::DefinitionTooDeep { max: 8 },
            ErrorKind::DefinitionArguments {
                name: "f".into(),
                parameters: vec!["a".into()],
                found: 2,
                definition: span,
            },
            ErrorKind::InDefinition { call: span, through: vec!["f".into()], inner: Box::new(ErrorKind::UnitTwice) },
            ErrorKind::FunctionAsValue { name: "f".into() },
            ErrorKind::BrokenFunction { name: "f".into(), definition: span },
            ErrorKind::TooManyParameters { max: 16 },
            ErrorKind::ArgumentCount {
                function: "euler",
                takes: "3 or 5".into(),
                short: "3 or 5".into(),
                plural: true,
                forms: &["euler(…)"],
                found: 4,
            },
            ErrorKind::Incompatible { op: Operator::Add, left: Kind::Vector, right: Kind::Matrix },
            ErrorKind::DotOf { left: Kind::Angle, right: Kind::Vector },
            ErrorKind::AngleOf { left: Kind::Number, right: Kind::Quat },
            ErrorKind::AngleWithoutUnit,
            ErrorKind::UnitTwice,
            ErrorKind::UnexpectedAngle,
            ErrorKind::AngleTooLarge { max_deg: 360_000.0 },
            ErrorKind::NotFinite(f64::INFINITY),
            ErrorKind::Type { expected: QUATERNION, found: Kind::Vector },
            ErrorKind::NotComparable,
            ErrorKind::BadSequence("xxy".into()),
            ErrorKind::NotInPlane("v".into()),
            ErrorKind::NotComplex,
            ErrorKind::DriftSteps { max: 10, found: 0.0 },
            ErrorKind::TupleLength { what: "a tuple", expected: 4, found: 5 },
            ErrorKind::NotUnit { norm: 1.05 },
            ErrorKind::Axis(AxisError::Zero { length: 0.0 }),
            ErrorKind::NoDirection { what: "vector", length: 0.0 },
            ErrorKind::NoAxis,
            ErrorKind::NotRotation { orthogonality: 0.1, det: 1.0 },
            ErrorKind::NoEntry(4.0),
            ErrorKind::BadDuration(0.0),
            ErrorKind::BadWeight(-1.0),
            ErrorKind::NoMean,
            ErrorKind::NotPlotted { frame: "b".into(), what: "speed" },
            ErrorKind::NoComponent { kind: Kind::Vector, name: "w".into(), components: &["x", "y", "z"] },
            ErrorKind::NeverMoved("b".into()),
            ErrorKind::LocalAxisOfVector("v".into()),
            ErrorKind::NoJointAngle { frame: "wrist".into() },
            ErrorKind::FrameCount { max: 10, found: 0.0 },
            ErrorKind::TooManyFrames { max: 10 },
            ErrorKind::NestedTogether { open: span },
            ErrorKind::EndWithoutTogether,
            ErrorKind::UnclosedTogether,
            ErrorKind::StepInTogether { open: span },
            ErrorKind::RepeatCount { max: 10, found: 11.0 },
            ErrorKind::UnclosedRepeat,
            ErrorKind::DefinedInRepeat { name: "a".into() },
            ErrorKind::TooManyEvaluations { max: 10 },
            ErrorKind::TooMany { what: "steps", max: 10 },
            ErrorKind::ExpansionTooLarge { max: 400 },
            ErrorKind::TooManyFactors { max: 64 },
            ErrorKind::ExpandDivisor,
            ErrorKind::ExpandPower { max: 8 },
            ErrorKind::ExpandCoefficient,
            ErrorKind::BadTolerance(-1.0),
            ErrorKind::InequalityFailed { left: Value::Number(2.0), sign: "<", right: Value::Number(1.0) },
            ErrorKind::Data(crate::data::DataError::Outside { file: "../x.csv".into() }),
            ErrorKind::ColumnWidth { found: 4 },
            ErrorKind::ColumnNumber(0.0),
            ErrorKind::UnknownDataUnit { found: "mph".into(), units: vec!["s"] },
            ErrorKind::NoColumnNamed { table: "imu".into(), name: "gyr".into(), columns: vec!["gyro".into()] },
            ErrorKind::TableAsValue { name: "imu".into(), columns: vec!["gyro".into()] },
            ErrorKind::SampleIndex { found: 0.0, rows: 3 },
            ErrorKind::BadGain(-1.0),
            ErrorKind::FusedInWorld,
            ErrorKind::TooFewSamples,
            ErrorKind::NotAColumn { wanted: "a column of times" },
            ErrorKind::OtherTable,
            ErrorKind::ThroughoutWithoutMotion,
            ErrorKind::ThroughoutInTogether { open: span },
            ErrorKind::TooManyThroughout { max: 10 },
            ErrorKind::NotThereYet { name: "b".into() },
            ErrorKind::WholeMotionThroughout { function: "swept" },
            ErrorKind::TrendWithoutThroughout,
            ErrorKind::NotMonotone {
                name: "e".into(),
                trend: "increasing",
                before: Value::Number(2.0),
                after: Value::Number(1.0),
                tolerance: 1e-9,
            },
            ErrorKind::FailedAt {
                moment: Moment { frame: 3, of: 10, step: 1, time: Some(0.2) },
                failure: Box::new(ErrorKind::InequalityFailed {
                    left: Value::Number(2.0),
                    sign: "<",
                    right: Value::Number(1.0),
                }),
            },
            ErrorKind::FollowJumps {
                frame: Value::Quat(glam::DQuat::IDENTITY),
                start: Value::Quat(glam::DQuat::IDENTITY),
            },
            ErrorKind::ExpectFailed {
                name: "v".into(),
                expected: Value::Number(1.0),
                actual: Value::Number(2.0),
                max_difference: 1.0,
                tolerance: 1e-9,
                up_to_sign: false,
                negative_matches: false,
            },
        ]
    }

    #[test]
    fn every_kind_is_here() {
        use strum::IntoEnumIterator;
        let examples: Vec<ErrorKindDiscriminants> = one_of_each().iter().map(ErrorKindDiscriminants::from).collect();
        for kind in ErrorKindDiscriminants::iter() {
            assert_eq!(examples.iter().filter(|&&e| e == kind).count(), 1, "one example of {kind:?}");
        }
    }

    #[test]
    fn every_label_says_what_is_wrong() {
        for kind in one_of_each() {
            let description = kind.describe();
            assert!(!description.message.is_empty(), "{kind:?}");
            let label = description.label;
            // A label is not a hint (those go in `help`), nor a word that fits any error.
            for vague in ["", "error", "invalid", "wrong", "bad", "reserved", "too large", "remove the unit"] {
                assert_ne!(label, vague, "{kind:?}");
            }
            assert!(!label.starts_with("use "), "a hint, not a label: {kind:?}");
            // "units do not match" only where units are what does not match.
            if label == "units do not match" {
                assert!(
                    matches!(
                        kind,
                        ErrorKind::Incompatible { left: Kind::Angle, right: Kind::Number, .. }
                            | ErrorKind::Incompatible { left: Kind::Number, right: Kind::Angle, .. }
                    ),
                    "{kind:?}"
                );
            }
        }
    }
}
