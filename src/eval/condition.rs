//! `ask … accept CONDITION`: a condition folded to a [`Term`] tree when the lesson is evaluated,
//! and that tree worked out for each answer a student gives.
//!
//! The page of a lesson grades answers without the evaluator, in `site.js`, so a condition may
//! do to `answer` only what that script does too: `+ - * /`, `-`, a component, and the
//! functions of [`Function::ALL`]. Every operation here mirrors the language's own: the
//! operators are [`arith::binary`], and each function is checked against the evaluator's on
//! random values in the tests below.

use glam::DQuat;

use super::{ANSWER_TOLERANCE, Evaluator, Result, arith, functions};
use crate::error::{Error, ErrorKind, QUATERNION};
use crate::limits::MAX_CONDITION_TERMS;
use crate::math;
use crate::model::condition::{Clause, Compare, Component, Condition, Function, Term};
use crate::syntax::ast::{Expr, ExprKind};
use crate::value::{Kind, Value, comparable};

/// The name the student's answer goes by in a condition.
pub const ANSWER: &str = "answer";

/// Whether `expr` names the student's answer anywhere.
#[must_use]
pub fn names_answer(expr: &Expr) -> bool {
    let mut found = false;
    expr.visit(&mut |e| found |= e.word() == Some(ANSWER));
    found
}

/// Whether `expr` is written as its value: a number, a tuple of numbers, either with a sign or
/// a unit.
#[must_use]
pub fn is_literal(expr: &Expr) -> bool {
    match &expr.kind {
        ExprKind::Number(_) => true,
        ExprKind::Negate(inner) | ExprKind::Unit(inner, _) => is_literal(inner),
        ExprKind::Tuple(items) => items.iter().all(is_literal),
        _ => false,
    }
}

/// `expr` as a term: each part that does not name `answer` worked out now, the rest kept as
/// operations a page can compute.
///
/// # Errors
///
/// If a part without `answer` fails to evaluate, or `answer` meets an operation a page cannot
/// compute, or the condition holds more than [`MAX_CONDITION_TERMS`] operations on it.
///
/// `terms` counts the operations on `answer` folded so far, over every side of a condition.
pub fn fold(ev: &Evaluator<'_>, expr: &Expr, terms: &mut usize) -> Result<Term> {
    if !names_answer(expr) {
        let value = ev.value(expr)?;
        if !computable(value.kind()) {
            return Err(Error::new(expr.span, ErrorKind::NotInCondition { what: value.kind().article().into() }));
        }
        return Ok(Term::Value(value));
    }
    let refused = |what: String| Err(Error::new(expr.span, ErrorKind::NotInCondition { what }));
    count(terms, expr.span)?;
    match &expr.kind {
        ExprKind::Name(_) => Ok(Term::Answer),
        ExprKind::Negate(inner) => Ok(Term::Negate(Box::new(fold(ev, inner, terms)?))),
        ExprKind::Chain(first, rest) => {
            let mut term = fold(ev, first, terms)?;
            for (op, next) in rest {
                if *op == crate::value::Operator::Pow {
                    return refused("`^`".into());
                }
                term = Term::Binary(*op, Box::new(term), Box::new(fold(ev, next, terms)?));
                // Each node of the chain counts: a chain of n terms folds to a tree n deep.
                count(terms, next.span)?;
            }
            Ok(term)
        }
        ExprKind::Call(name, args) => {
            let Some(function) = Function::named(&name.text) else {
                return refused(format!("`{}`", name.text));
            };
            let definition = functions::get(function.name()).expect("every condition function is a function");
            if !definition.arity.accepts(args.len()) {
                return Err(Error::new(name.span, definition.argument_count(args.len())));
            }
            Ok(Term::Call(function, args.iter().map(|arg| fold(ev, arg, terms)).collect::<Result<_>>()?))
        }
        ExprKind::Component(base, name) => match Component::named(&name.text) {
            Some(component) => Ok(Term::Component(Box::new(fold(ev, base, terms)?), component)),
            None => refused(format!("`.{}`", name.text)),
        },
        ExprKind::Power(..) => refused("`^`".into()),
        ExprKind::Tuple(_) => refused("a tuple built from it".into()),
        ExprKind::Unit(..) => refused("a unit after it".into()),
        ExprKind::Number(_) => unreachable!("a number does not name `answer`"),
    }
}

/// One more operation on `answer`, refused past [`MAX_CONDITION_TERMS`].
fn count(terms: &mut usize, span: crate::source::Span) -> Result<()> {
    *terms += 1;
    if *terms > MAX_CONDITION_TERMS {
        return Err(Error::new(span, ErrorKind::ConditionTooLong { limit: MAX_CONDITION_TERMS }));
    }
    Ok(())
}

/// The kinds of value a condition computes with.
#[must_use]
pub fn computable(kind: Kind) -> bool {
    matches!(kind, Kind::Number | Kind::Angle | Kind::Vector | Kind::Quat)
}

/// What `term` is for `answer`.
///
/// # Errors
///
/// As the language's own operations fail, and for a result that is not finite.
pub fn value(term: &Term, answer: Value) -> std::result::Result<Value, Box<ErrorKind>> {
    let value = match term {
        Term::Value(value) => *value,
        Term::Answer => answer,
        Term::Negate(inner) => value(inner, answer)?.negate(),
        Term::Binary(op, left, right) => arith::binary(*op, value(left, answer)?, value(right, answer)?)?,
        Term::Component(inner, component) => component_of(value(inner, answer)?, *component)?,
        Term::Call(function, args) => {
            let args = args.iter().map(|arg| value(arg, answer)).collect::<std::result::Result<Vec<_>, _>>()?;
            apply(*function, &args)?
        }
    };
    match value.components().into_iter().find(|x| !x.is_finite()) {
        Some(x) => Err(Box::new(ErrorKind::NotFinite(x))),
        None => Ok(value),
    }
}

fn component_of(value: Value, component: Component) -> std::result::Result<Value, Box<ErrorKind>> {
    let x = match (value, component) {
        (Value::Vector(v), Component::X) => v.x,
        (Value::Vector(v), Component::Y) => v.y,
        (Value::Vector(v), Component::Z) => v.z,
        (Value::Quat(q), Component::W) => q.w,
        (Value::Quat(q), Component::X) => q.x,
        (Value::Quat(q), Component::Y) => q.y,
        (Value::Quat(q), Component::Z) => q.z,
        _ => {
            let kind = value.kind();
            let components = super::expr::components_of(kind);
            return Err(Box::new(ErrorKind::NoComponent { kind, name: component.name().into(), components }));
        }
    };
    Ok(Value::Number(x))
}

/// A function of the language on values, as `functions.rs` computes it on expressions.
fn apply(function: Function, args: &[Value]) -> std::result::Result<Value, Box<ErrorKind>> {
    let wrong = |expected: &'static str, found: &Value| Box::new(ErrorKind::Type { expected, found: found.kind() });
    let quat = |value: &Value| value.as_quat().ok_or_else(|| wrong(QUATERNION, value));
    // A unit quaternion, written as one or as a number: what `angle` takes.
    let unit = |value: &Value| {
        let q = match *value {
            Value::Quat(q) => q,
            Value::Number(n) => DQuat::from_xyzw(0.0, 0.0, 0.0, n),
            _ => return Err(wrong(QUATERNION, value)),
        };
        // Within a student's rounding of unit length, as the answer is read: where the
        // language wants 1e-6, 0.9239 + 0.3827 i is a rotation here.
        let norm = q.length();
        if (norm - 1.0).abs() > ANSWER_TOLERANCE {
            return Err(Box::new(ErrorKind::NotUnit { norm }));
        }
        Ok(q / norm)
    };
    Ok(match (function, args) {
        (Function::Rotate, [q, v]) => match v {
            Value::Vector(v) => Value::Vector(math::sandwich(quat(q)?, *v)),
            other => return Err(wrong("a vector (x, y, z)", other)),
        },
        (Function::Dot, [a, b]) => functions::dot_of(*a, *b)?,
        (Function::Cross, [a, b]) => match (a, b) {
            (Value::Vector(a), Value::Vector(b)) => Value::Vector(a.cross(*b)),
            (Value::Vector(_), other) | (other, _) => return Err(wrong("a vector (x, y, z)", other)),
        },
        (Function::Norm, [x]) => functions::norm_of(*x)?,
        (Function::Normalize, [x]) => functions::normalized_value(*x)?,
        (Function::Angle, [q]) => Value::Angle(math::rotation_angle_between(DQuat::IDENTITY, unit(q)?)),
        (Function::Angle, [a, b]) => match (a, b) {
            (Value::Vector(a), Value::Vector(b)) => Value::Angle(functions::angle_of_vectors(*a, *b)?),
            (Value::Quat(p), Value::Quat(q)) => Value::Angle(math::rotation_angle_between(*p, *q)),
            (Value::Quat(_), Value::Number(_)) | (Value::Number(_), Value::Quat(_)) => {
                Value::Angle(math::rotation_angle_between(unit(a)?, unit(b)?))
            }
            _ => return Err(Box::new(ErrorKind::AngleOf { left: a.kind(), right: b.kind() })),
        },
        (Function::Inv, [q]) => Value::Quat(functions::inverse_of(quat(q)?)?),
        (Function::Conj, [q]) => Value::Quat(quat(q)?.conjugate()),
        _ => unreachable!("the argument count was checked when the condition was folded"),
    })
}

/// How a condition went for one answer.
#[derive(Debug, Clone, PartialEq)]
#[expect(clippy::large_enum_variant, reason = "made once an answer, and read at once")]
pub enum Outcome {
    /// Every comparison holds.
    Holds,
    /// The comparison `clause` was worked out and does not hold.
    Unmet {
        /// Which comparison, from 0.
        clause: usize,
        /// The left side's value.
        left: Value,
        /// The right side's value.
        right: Value,
        /// For `=`: how far apart the sides are, in their worst component.
        by: Option<f64>,
    },
    /// The comparison `clause` cannot be worked out for this answer.
    Fails {
        /// Which comparison, from 0.
        clause: usize,
        /// Why.
        why: Box<ErrorKind>,
    },
}

/// How far past a bound a comparison may be and still count as at it: the rounding of a few
/// operations, so that `angle(q(x, 30deg))`, 29.999999999999993°, is within 15° of 45°, and a
/// turn of 90° is not more than 90° whichever way it was written.
pub const ROUNDING: f64 = 1e-9;

/// Whether `condition` holds for `answer`.
#[must_use]
pub fn judge(condition: &Condition, answer: Value) -> Outcome {
    for (index, clause) in condition.clauses.iter().enumerate() {
        match judge_clause(clause, answer) {
            Ok(None) => {}
            Ok(Some((left, right, by))) => return Outcome::Unmet { clause: index, left, right, by },
            Err(why) => return Outcome::Fails { clause: index, why },
        }
    }
    Outcome::Holds
}

type Unmet = Option<(Value, Value, Option<f64>)>;

fn judge_clause(clause: &Clause, answer: Value) -> std::result::Result<Unmet, Box<ErrorKind>> {
    let (left, right) = (value(&clause.left.term, answer)?, value(&clause.right.term, answer)?);
    let tolerance = clause.tolerance;
    let slack = |bound: f64| ROUNDING * bound.abs().max(1.0);
    match clause.compare {
        Compare::Equal => {
            let (a, b) = comparable(left, right).ok_or(Box::new(ErrorKind::NotComparable))?;
            let by = a.max_difference(&b, 1.0);
            Ok((by > tolerance + slack(tolerance) || by.is_nan()).then_some((left, right, Some(by))))
        }
        Compare::Less | Compare::Greater => match (scalar(left), scalar(right)) {
            (Some(a), Some(b)) if left.kind() == right.kind() => {
                let holds = if clause.compare == Compare::Less { a < b - slack(b) } else { a > b + slack(b) };
                Ok((!holds).then_some((left, right, None)))
            }
            _ => Err(Box::new(ErrorKind::NotComparable)),
        },
    }
}

fn scalar(value: Value) -> Option<f64> {
    match value {
        Value::Number(x) | Value::Angle(x) => Some(x),
        _ => None,
    }
}

/// Why `outcome` is not [`Outcome::Holds`], in words: "with your answer, `rotate(answer, a)` is
/// (0, 1, 0) and `-a` is (−1, 0, 0): they differ by 1 in a component, and must agree within
/// 0.01". `whose` is "your answer" or "it".
#[must_use]
pub fn explain(condition: &Condition, outcome: &Outcome, whose: &str) -> String {
    match outcome {
        Outcome::Holds => format!("with {whose}, `{}` holds", condition.text),
        Outcome::Fails { clause, why } => {
            format!("with {whose}, `{}` cannot be worked out: {}", condition.clauses[*clause].text, reason(why))
        }
        Outcome::Unmet { clause, left, right, by } => {
            let clause = &condition.clauses[*clause];
            let mut sides = format!("with {whose}, `{}` is {}", clause.left.text, written(*left));
            if !clause.right.literal {
                sides.push_str(&format!(" and `{}` is {}", clause.right.text, written(*right)));
            }
            match by {
                Some(by) => {
                    let angles = matches!(left, Value::Angle(_));
                    let units = |x: f64| if angles { written(Value::Angle(x)) } else { written(Value::Number(x)) };
                    let component = if left.components().len() > 1 { " in a component" } else { "" };
                    format!(
                        "{sides}: they differ by {}{component}, and must agree within {}",
                        units(*by),
                        units(clause.tolerance)
                    )
                }
                None => format!("{sides}, so `{}` does not hold", clause.text),
            }
        }
    }
}

/// Why a condition cannot be worked out for an answer, in a student's words (and the page's).
fn reason(why: &ErrorKind) -> String {
    match why {
        ErrorKind::NotFinite(_) => "it divides by zero".into(),
        ErrorKind::NoDirection { what, .. } => format!("a {what} of length below 1e-12 has no direction"),
        ErrorKind::NotUnit { norm } => format!(
            "`angle` needs a rotation's quaternion, of length 1, and this one has length {}",
            written(Value::Number(*norm))
        ),
        other => other.to_string(),
    }
}

/// A value as a condition's messages write it, here and on the page: each component to six
/// decimals at most, angles in degrees.
#[must_use]
pub fn written(value: Value) -> String {
    let number = |x: f64| crate::format::magnitude(x).replace('-', "−");
    match value {
        Value::Angle(x) => format!("{}°", number(x.to_degrees())),
        Value::Number(x) => number(x),
        other => format!("({})", other.components().into_iter().map(number).collect::<Vec<_>>().join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::*;
    use crate::source::Source;

    /// A value of each kind a condition computes with, from eight numbers.
    fn a_value(kind: u8, c: [f64; 4]) -> Value {
        match kind % 5 {
            0 => Value::Number(c[0]),
            1 => Value::Angle(c[0]),
            2 => Value::Vector(DVec3::new(c[0], c[1], c[2])),
            3 => Value::Quat(DQuat::from_xyzw(c[1], c[2], c[3], c[0])),
            // A unit quaternion, which `angle(q)` wants.
            _ => Value::Quat(DQuat::from_xyzw(c[1], c[2], c[3], c[0]).normalize()),
        }
    }

    /// How the language writes a value, exactly.
    fn written(value: Value) -> String {
        let c: Vec<String> = value.components().iter().map(|x| format!("{x:?}")).collect();
        match value {
            Value::Angle(_) => format!("({}) rad", c[0]),
            Value::Number(_) => format!("({})", c[0]),
            _ => format!("({})", c.join(", ")),
        }
    }

    /// The evaluator's value of `text`, with `a` and `b` bound; `None` if it refuses it.
    fn evaluated(text: &str, a: Value, b: Value) -> Option<Value> {
        let source =
            Source::new("t.lesson", &format!("let a = {}\nlet b = {}\nlet r = {text}\n", written(a), written(b)));
        let lesson = crate::compile(&source).ok()?;
        lesson.steps[0].lets.iter().find(|named| named.name == "r").map(|named| named.value)
    }

    /// Every operation a condition may apply gives what the language gives, to the bit, and
    /// fails where it fails: every operation, on every pair of kinds, at values drawn at random.
    #[test]
    fn each_operation_is_the_language_s() {
        // xorshift64*, so that a failure names values that come again.
        let mut state = 0x9E37_79B9_7F4A_7C15_u64;
        let mut draw = || {
            [0; 4].map(|_| {
                state ^= state >> 12;
                state ^= state << 25;
                state ^= state >> 27;
                (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
            })
        };
        let (mut computed, mut refused) = (0, 0);
        for _ in 0..3 {
            for (ka, kb) in (0..5u8).flat_map(|ka| (0..5u8).map(move |kb| (ka, kb))) {
                let (a, b) = (a_value(ka, draw()), a_value(kb, draw()));
                for which in 0..19 {
                    let (text, term) = operation(which, b);
                    match (value(&term, a).ok(), evaluated(&text, a, b)) {
                        (Some(ours), Some(theirs)) => {
                            assert!(
                                ours.kind() == theirs.kind() && ours.components() == theirs.components(),
                                "{text} with a = {a:?}, b = {b:?}: ours {ours:?}, the language's {theirs:?}"
                            );
                            computed += 1;
                        }
                        (None, None) => refused += 1,
                        (ours, theirs) => {
                            panic!("{text} with a = {a:?}, b = {b:?}: ours {ours:?}, the language's {theirs:?}")
                        }
                    }
                }
            }
        }
        // Both outcomes were seen often: the comparison is not of two refusals.
        assert!(computed > 600 && refused > 200, "{computed} computed, {refused} refused");
    }

    /// Operation `which` of 19, on `answer` (and `b`), as written and as a term.
    fn operation(which: usize, b: Value) -> (String, Term) {
        use crate::value::Operator;
        let answer = || Box::new(Term::Answer);
        match which {
            0..=3 => {
                let (op, sign) =
                    [(Operator::Add, "+"), (Operator::Sub, "-"), (Operator::Mul, "*"), (Operator::Div, "/")][which];
                (format!("a {sign} b"), Term::Binary(op, answer(), Box::new(Term::Value(b))))
            }
            4 => ("-a".to_owned(), Term::Negate(answer())),
            5..=8 => {
                let component = [Component::W, Component::X, Component::Y, Component::Z][which - 5];
                (format!("a.{}", component.name()), Term::Component(answer(), component))
            }
            9..=16 => {
                let function = Function::ALL[which - 9];
                match function {
                    Function::Norm | Function::Normalize | Function::Inv | Function::Conj => {
                        (format!("{}(a)", function.name()), Term::Call(function, vec![Term::Answer]))
                    }
                    _ => {
                        (format!("{}(a, b)", function.name()), Term::Call(function, vec![Term::Answer, Term::Value(b)]))
                    }
                }
            }
            17 => ("angle(a)".to_owned(), Term::Call(Function::Angle, vec![Term::Answer])),
            _ => ("rotate(b, a)".to_owned(), Term::Call(Function::Rotate, vec![Term::Value(b), Term::Answer])),
        }
    }
}
