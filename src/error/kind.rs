//! What can be wrong, as a typed kind: its payloads are values ([`Value`]) and kinds
//! ([`Kind`]), never text already written. [`super::describe`] writes each kind's words.

use crate::math::AxisError;
use crate::source::Span;
use crate::value::{Kind, Operator, Value};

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
    /// In a `together`, an `integrate`'s ω or a `follow`'s formula that names another frame or
    /// vector: it would be read before or after the motions beside it, not as they move.
    MovesInTogether {
        /// The frame or vector.
        name: String,
        /// `integrate` or `follow`.
        statement: &'static str,
    },
    /// `… atan2(y, x) rad - 60deg`: the unit after a space ended the expression, and an operator
    /// follows.
    UnitEndedExpression {
        /// The unit.
        unit: String,
        /// What follows, as prose.
        found: String,
    },
    /// `series(NAME)` where no `plot … as NAME` is.
    NotAnExpressionPlot {
        /// The name.
        name: String,
    },
    /// `frame NAME = POSE at (x, y, z)`: a pose has its position already.
    PoseAndAt,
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
    /// `entry(M, 4, 1)` of a 3×3 matrix.
    NoEntry {
        /// The row or column asked for.
        found: f64,
        /// How many rows and columns the matrix has.
        size: usize,
    },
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
    /// `hide` of a vector or a frame already hidden.
    AlreadyHidden {
        /// `"vector"` or `"frame"`.
        what: &'static str,
        /// Its name.
        name: String,
        /// Where it was hidden.
        hidden: Span,
    },
    /// `hide` of words no label shows.
    NoSuchLabel {
        /// The words, as written.
        written: String,
        /// The labels shown, as written.
        shown: Vec<String>,
    },
    /// `hide paths of` a vector or a frame that shows no path.
    NoPathsShown {
        /// `"vector"` or `"frame"`.
        what: &'static str,
        /// Its name.
        name: String,
    },
    /// `hide` of a frame that something still shown is placed in.
    HidesHolder {
        /// The frame.
        frame: String,
        /// What is placed in it: "frame `b`" or "vector `v`".
        held: String,
        /// Where that was defined.
        held_span: Span,
    },
    /// `hide world axes` once a step has begun: the world's axes are drawn for a whole lesson
    /// or not at all.
    WorldAxesLate {
        /// Where the first step begins.
        first_step: Span,
    },
    /// `hide world axes` a second time.
    WorldAxesHiddenTwice {
        /// Where they were hidden first.
        hidden: Span,
    },
    /// A motion of a vector or a frame after `hide`.
    MovesHidden {
        /// `"vector"` or `"frame"`.
        what: &'static str,
        /// Its name.
        name: String,
        /// Where it was hidden.
        hidden: Span,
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
    /// `ask … accept CONDITION` where the condition does something to `answer` that a lesson's
    /// page cannot work out.
    NotInCondition {
        /// What: "`slerp`", "a matrix".
        what: String,
    },
    /// `ask … accept CONDITION` with more operations on `answer` than a page should work out.
    ConditionTooLong {
        /// The most it may have.
        limit: usize,
    },
    /// `ask … accept CONDITION` whose condition does not name `answer`.
    ConditionWithoutAnswer,
    /// `ask … accept CONDITION` of an answer that is not a number, angle, vector or quaternion.
    ConditionOfKind(Kind),
    /// `ask … accept CONDITION` that the lesson's own answer does not meet.
    OwnAnswerRefused {
        /// The lesson's answer.
        answer: Value,
        /// Why: the sides' values, or what could not be worked out.
        why: String,
    },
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
