//! What can be wrong with a lesson: every error is a [`Span`] and an [`ErrorKind`].
//!
//! The kinds are typed; [`crate::diagnostic`] turns a list of them into the text a teacher reads.

use crate::source::Span;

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

/// Where an error's first name was defined, for "first defined here" notes.
#[derive(Debug, Clone, PartialEq)]
pub struct Earlier {
    /// The first definition.
    pub span: Span,
    /// What to say there.
    pub label: &'static str,
}

/// What is wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ErrorKind {
    // --- Reading the text ---
    /// Bytes that are not UTF-8.
    #[error("this byte is not UTF-8 text")]
    NotUtf8,
    /// A character no token starts with.
    #[error("unexpected character {}", describe_char(*.0))]
    UnexpectedCharacter(char),
    /// `"…` without the closing quote on the same line.
    #[error("this string has no closing `\"` on its line")]
    UnterminatedString,
    /// `"""…` without the closing `"""`.
    #[error("this text block has no closing `\"\"\"`")]
    UnterminatedTextBlock,
    /// `\q` in a string.
    #[error("unknown escape `\\{0}` in a string")]
    UnknownEscape(char),
    /// `1e`, `1.2.3`.
    #[error("`{0}` is not a number")]
    BadNumber(String),

    // --- Grammar ---
    /// A line that starts with a word that is no statement.
    #[error("unknown statement `{found}`")]
    UnknownStatement {
        /// The word.
        found: String,
        /// The nearest statement.
        suggestion: Option<String>,
    },
    /// Something else than the grammar allows here.
    #[error("expected {expected}, found {found}")]
    Expected {
        /// What would fit, as prose: "`global` or `local`".
        expected: String,
        /// What is there, as prose.
        found: String,
        /// The nearest word that would fit.
        suggestion: Option<String>,
    },
    /// `{{` in narration without `}}`.
    #[error("this `{{{{` has no closing `}}}}`")]
    UnclosedPlaceholder,
    /// Parentheses or operators nested past [`crate::parser::MAX_DEPTH`].
    #[error("this expression is nested more than {limit} levels deep")]
    TooDeep {
        /// The limit.
        limit: usize,
    },

    // --- Names ---
    /// A name that was never defined.
    #[error("unknown {wanted} `{name}`")]
    UnknownName {
        /// The name.
        name: String,
        /// What kind of thing was wanted: "frame", "vector", "frame or vector".
        wanted: &'static str,
        /// The nearest defined name.
        suggestion: Option<String>,
    },
    /// `color teal`.
    #[error("unknown colour `{name}`")]
    UnknownColor {
        /// The name.
        name: String,
        /// The nearest colour.
        suggestion: Option<String>,
    },
    /// A name of the wrong kind: a vector where a frame is needed.
    #[error("`{name}` is a {found}, not a {wanted}")]
    WrongKind {
        /// The name.
        name: String,
        /// What it is.
        found: &'static str,
        /// What was wanted.
        wanted: &'static str,
    },
    /// A name defined twice.
    #[error("`{name}` is already defined")]
    Duplicate {
        /// The name.
        name: String,
        /// Where it was first defined.
        first: Span,
    },
    /// `x`, `y`, `z` name axes.
    #[error("`{0}` is the name of an axis and cannot name a frame or vector")]
    ReservedName(String),
    /// A second `lesson` title.
    #[error("the lesson already has a title")]
    SecondTitle {
        /// Where the first title is.
        first: Span,
    },

    // --- Numbers and expressions ---
    /// `foo(1)`.
    #[error("unknown function `{name}`")]
    UnknownFunction {
        /// The name.
        name: String,
        /// The nearest function.
        suggestion: Option<String>,
    },
    /// `foo` in an expression.
    #[error("unknown name `{name}`")]
    UnknownConstant {
        /// The name.
        name: String,
        /// The nearest constant or function.
        suggestion: Option<String>,
    },
    /// `sqrt(1, 2)`.
    #[error("`{function}` takes {expected} argument{}, found {found}", plural(*.expected))]
    ArgumentCount {
        /// The function.
        function: String,
        /// How many it takes.
        expected: usize,
        /// How many it was given.
        found: usize,
    },
    /// An angle added to a plain number, and the like.
    #[error("{0}")]
    Units(String),
    /// A plain number where an angle is needed.
    #[error("this angle has no unit")]
    AngleWithoutUnit,
    /// `90deg deg`.
    #[error("this angle already has a unit")]
    UnitTwice,
    /// An angle where a plain number is needed.
    #[error("expected a plain number, found an angle")]
    UnexpectedAngle,
    /// An angle past [`crate::evaluator::MAX_ANGLE_DEG`].
    #[error("an angle may be at most {max_deg}° (a thousand turns)")]
    AngleTooLarge {
        /// The limit, in degrees.
        max_deg: f64,
    },
    /// `1/0`, `sqrt(-1)`, `1e308 * 10`.
    #[error("this evaluates to {0}, not a finite number")]
    NotFinite(f64),

    // --- Values ---
    /// A value of the wrong kind.
    #[error("expected {expected}, found {found}")]
    Type {
        /// What was needed: "a quaternion".
        expected: &'static str,
        /// What was there: "a vector".
        found: &'static str,
    },
    /// `expect a < b` where a or b is not a number or an angle.
    #[error("`<` and `>` compare numbers or angles")]
    NotComparable,
    /// An axis sequence that is not one of the twelve.
    #[error("`{0}` is not an Euler axis sequence")]
    BadSequence(String),
    /// `multiply v by …` with v off the XY plane.
    #[error("`{0}` is not in the XY plane, so it is not a complex number x + y i")]
    NotInPlane(String),
    /// `multiply v by q` with q not complex.
    #[error("a point of the plane is multiplied by a complex number a + b i, with no j or k part")]
    NotComplex,
    /// `drift … steps 0`.
    #[error("a drift composes a whole number of rotations from 1 to {max}, found {found}")]
    DriftSteps {
        /// The limit.
        max: u64,
        /// What was given.
        found: f64,
    },
    /// A tuple of the wrong length.
    #[error("{what} needs {expected} numbers, found {found}")]
    TupleLength {
        /// "a quaternion (w, x, y, z)".
        what: &'static str,
        /// How many numbers.
        expected: usize,
        /// How many were given.
        found: usize,
    },
    /// A frame's quaternion is not unit.
    #[error("a frame's quaternion must be unit, but this one has norm {}", crate::format::short(*.norm))]
    NotUnit {
        /// Its norm.
        norm: f64,
    },
    /// A rotation about an axis with no direction.
    #[error("{0}")]
    Axis(#[from] crate::math::AxisError),
    /// A vector rotated about a local axis.
    #[error("`{0}` is a vector: it has no local axes")]
    LocalAxisOfVector(String),
    /// `frames 0`, `frames 2.5`, `frames 1e9`.
    #[error("the number of frames must be a whole number from 1 to {max}, found {found}")]
    FrameCount {
        /// The largest allowed.
        max: u64,
        /// What was given.
        found: f64,
    },
    /// The whole lesson asks for too many animation frames.
    #[error("the lesson asks for more than {max} animation frames in all")]
    TooManyFrames {
        /// The limit.
        max: u64,
    },
    /// More steps or names than a lesson may have.
    #[error("a lesson may have at most {max} {what}")]
    TooMany {
        /// What there are too many of.
        what: &'static str,
        /// The limit.
        max: usize,
    },
    /// An `expand` that would write more than a narration can hold.
    #[error("this expansion has more than {max} terms")]
    ExpansionTooLarge {
        /// The limit.
        max: usize,
    },
    /// `within -1`.
    #[error("a tolerance must be a positive number, found {0}")]
    BadTolerance(f64),

    // --- Checks ---
    /// An `expect a < b` or `expect a > b` that does not hold.
    #[error("expectation failed: {left} {sign} {right} does not hold")]
    InequalityFailed {
        /// The left value, formatted.
        left: String,
        /// `<` or `>`.
        sign: &'static str,
        /// The right value, formatted.
        right: String,
    },
    /// An `expect` that does not hold.
    #[error("expectation failed: `{name}` differs from the expected value by {}", crate::format::magnitude(*.max_difference))]
    ExpectFailed {
        /// What was checked.
        name: String,
        /// The expected value, formatted.
        expected: String,
        /// The actual value, formatted.
        actual: String,
        /// actual − expected, formatted.
        difference: String,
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

impl ErrorKind {
    /// The short text under the caret.
    #[must_use]
    pub fn label(&self) -> String {
        match self {
            Self::NotUtf8 => "not UTF-8".into(),
            Self::UnexpectedCharacter(_) => "not part of the lesson language".into(),
            Self::UnterminatedString => "string starts here".into(),
            Self::UnterminatedTextBlock => "text block starts here".into(),
            Self::UnknownEscape(_) => "use `\\\"`, `\\\\`, `\\n` or `\\t`".into(),
            Self::BadNumber(_) => "not a number".into(),
            Self::UnknownStatement { .. } => "not a statement".into(),
            Self::UnclosedPlaceholder => "opened here".into(),
            Self::Type { expected, .. } => format!("expected {expected}"),
            Self::NotComparable => "not numbers".into(),
            Self::BadSequence(_) => "not a sequence".into(),
            Self::NotInPlane(_) => "has a z component".into(),
            Self::NotComplex => "has a j or k part".into(),
            Self::DriftSteps { .. } => "not a number of steps".into(),
            Self::InequalityFailed { .. } => "does not hold".into(),
            Self::Expected { expected, .. } => format!("expected {expected}"),
            Self::TooDeep { .. } => "too deep".into(),
            Self::UnknownName { wanted, .. } => format!("no {wanted} has this name"),
            Self::UnknownColor { .. } => "not a colour".into(),
            Self::WrongKind { wanted, .. } => format!("expected a {wanted}"),
            Self::Duplicate { .. } => "defined again here".into(),
            Self::ReservedName(_) => "reserved".into(),
            Self::SecondTitle { .. } => "second title".into(),
            Self::UnknownFunction { .. } => "unknown function".into(),
            Self::UnknownConstant { .. } => "not defined".into(),
            Self::ArgumentCount { .. } => "wrong number of arguments".into(),
            Self::Units(_) => "units do not match".into(),
            Self::AngleWithoutUnit => "needs `deg` or `rad`".into(),
            Self::UnitTwice => "second unit".into(),
            Self::UnexpectedAngle => "remove the unit".into(),
            Self::NotFinite(_) => "not finite".into(),
            Self::AngleTooLarge { .. } => "too large".into(),
            Self::TupleLength { expected, .. } => format!("expected {expected} numbers"),
            Self::NotUnit { .. } => "not unit".into(),
            Self::Axis(_) => "no direction".into(),
            Self::LocalAxisOfVector(_) => "a vector has no local axes".into(),
            Self::FrameCount { .. } => "not a number of frames".into(),
            Self::TooManyFrames { .. } | Self::TooMany { .. } | Self::ExpansionTooLarge { .. } => {
                "past the limit".into()
            }
            Self::BadTolerance(_) => "not a positive number".into(),
            Self::ExpectFailed { tolerance, .. } => format!("not within {}", crate::format::magnitude(*tolerance)),
        }
    }

    /// A hint on how to fix it.
    #[must_use]
    pub fn help(&self) -> Option<String> {
        let did_you_mean = |s: &Option<String>| s.as_ref().map(|s| format!("did you mean `{s}`?"));
        match self {
            Self::UnknownStatement { suggestion, .. } => did_you_mean(suggestion).or_else(|| {
                Some(format!(
                    "a line starts with one of {}",
                    crate::parser::STATEMENTS.map(|s| format!("`{s}`")).join(", ")
                ))
            }),
            Self::Expected { suggestion, .. }
            | Self::UnknownName { suggestion, .. }
            | Self::UnknownFunction { suggestion, .. }
            | Self::UnknownColor { suggestion, .. }
            | Self::UnknownConstant { suggestion: suggestion @ Some(_), .. } => did_you_mean(suggestion),
            Self::Type { expected: "a quaternion (w, x, y, z)", found: "a vector" } => {
                Some("three numbers make a vector (x, y, z); a quaternion has four, scalar first: (w, x, y, z)".into())
            }
            Self::BadSequence(_) => Some(format!("use one of {}", crate::math::euler::SEQUENCES.join(", "))),
            Self::UnknownConstant { suggestion: None, .. } => Some(
                "define it before this line, with `let`, `symbol`, `frame` or `vector`; or write `*` between factors".into(),
            ),
            Self::UnclosedPlaceholder => Some("a value in narration is written `{{ expression }}`".into()),
            Self::AngleWithoutUnit => Some("write the unit after the number: `90deg`, `-45deg` or `pi/2 rad`".into()),
            Self::NotUnit { .. } => Some("divide by the norm, or write exact values such as `sqrt(2)/2`".into()),
            Self::LocalAxisOfVector(_) => {
                Some("rotate the vector about a global axis, or `map` a frame's local axis into a vector first".into())
            }
            Self::ExpectFailed { negative_matches: true, .. } => Some(
                "the negative of the expected value matches: −q is the same rotation as q, so add `up to sign` if either will do"
                    .into(),
            ),
            Self::ReservedName(_) => Some("choose another name, such as `v` or `body`".into()),
            Self::UnexpectedCharacter('\t') => Some("use spaces, not tabs, inside a statement".into()),
            _ => None,
        }
    }

    /// Further lines: the values of a failed check.
    #[must_use]
    pub fn notes(&self) -> Vec<String> {
        match self {
            Self::ExpectFailed { expected, actual, difference, up_to_sign, .. } => {
                let mut notes = vec![
                    format!("expected   {expected}"),
                    format!("actual     {actual}"),
                    format!("difference {difference}"),
                ];
                if *up_to_sign {
                    notes.push("the sign was free: this is the nearer of the two".into());
                }
                notes
            }
            _ => Vec::new(),
        }
    }

    /// Whether this error may only echo a line that could not be parsed: an unknown (or
    /// wrongly kinded) name that such a line mentions, and so may have defined.
    #[must_use]
    pub fn may_be_defined_on(&self, broken_lines: &[&str]) -> bool {
        let name = match self {
            Self::UnknownName { name, .. } | Self::WrongKind { name, .. } => name,
            _ => return false,
        };
        broken_lines
            .iter()
            .any(|line| line.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).any(|word| word == name))
    }

    /// A second place to point at.
    #[must_use]
    pub fn earlier(&self) -> Option<Earlier> {
        match self {
            Self::Duplicate { first, .. } => Some(Earlier { span: *first, label: "first defined here" }),
            Self::SecondTitle { first } => Some(Earlier { span: *first, label: "first title here" }),
            _ => None,
        }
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
