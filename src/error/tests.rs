//! Every error kind has an example, and says what is wrong.

use super::kind::ErrorKindDiscriminants;
use super::*;
use crate::math::AxisError;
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
        ErrorKind::DefinitionArguments { name: "f".into(), parameters: vec!["a".into()], found: 2, definition: span },
        ErrorKind::InDefinition { call: span, through: vec!["f".into()], inner: Box::new(ErrorKind::UnitTwice) },
        ErrorKind::FunctionAsValue { name: "f".into() },
        ErrorKind::BrokenFunction { name: "f".into(), definition: span },
        ErrorKind::TooManyParameters { max: 16 },
        ErrorKind::PoseAndAt,
        ErrorKind::UnitEndedExpression { unit: "rad".into(), found: "`-`".into() },
        ErrorKind::NotAnExpressionPlot { name: "err".into() },
        ErrorKind::MovesInTogether { name: "late".into(), statement: "integrate" },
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
        ErrorKind::NoEntry { found: 4.0, size: 3 },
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
        ErrorKind::AlreadyHidden { what: "vector", name: "v".into(), hidden: span },
        ErrorKind::MovesHidden { what: "frame", name: "b".into(), hidden: span },
        ErrorKind::HidesHolder { frame: "b".into(), held: "vector `v`".into(), held_span: span },
        ErrorKind::WorldAxesLate { first_step: span },
        ErrorKind::WorldAxesHiddenTwice { hidden: span },
        ErrorKind::NoSuchLabel { written: "\"30°\"".into(), shown: vec!["\"60°\"".into()] },
        ErrorKind::NoPathsShown { what: "frame", name: "b".into() },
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
        ErrorKind::NotInCondition { what: "`slerp`".into() },
        ErrorKind::ConditionTooLong { limit: 256 },
        ErrorKind::ConditionWithoutAnswer,
        ErrorKind::ConditionOfKind(Kind::Angles),
        ErrorKind::OwnAnswerRefused { answer: Value::Number(1.0), why: "with it, `answer` is 1 and `2` is 2".into() },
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
        ErrorKind::FollowJumps { frame: Value::Quat(glam::DQuat::IDENTITY), start: Value::Quat(glam::DQuat::IDENTITY) },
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
