//! `ask "QUESTION" answer VALUE`: a question for the class, answered at the next step; with
//! `accept CONDITION`, every answer that meets the condition is right.

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::condition::{self, Outcome};
use crate::eval::{ANSWER_TOLERANCE, Evaluator};
use crate::model::Question;
use crate::model::condition::{Clause, Compare, Condition, Side};
use crate::syntax::TokenKind;
use crate::syntax::ast::{Expr, Narration};
use crate::syntax::parser::Parser;
use crate::value::Value;
use crate::source::Span;

/// `ask "QUESTION" answer VALUE [accept CONDITION] [within TOLERANCE] [hint "TEXT"]`
#[derive(Debug, Clone, PartialEq)]
pub struct Ask {
    /// The question, with its `{{ expression }}` placeholders, filled in as a `say`'s are.
    pub question: Narration,
    /// The answer.
    pub answer: Expr,
    /// What makes an answer right, if not only `answer`: comparisons `LEFT = RIGHT`, `<` or
    /// `>`, joined by `and`, each naming `answer`.
    pub accept: Vec<(Expr, Compare, Expr)>,
    /// How far an answer (or a condition's sides) may be off and count as right; a default if
    /// absent.
    pub tolerance: Option<Expr>,
    /// What to tell a student whose answer is wrong.
    pub hint: Option<Narration>,
}

impl Statement for Ask {
    const SYNTAX: Syntax = Syntax {
        keyword: "ask",
        forms: &["ask QUESTION answer VALUE [accept CONDITION [and CONDITION]] [within TOLERANCE] [hint HINT]"],
        summary: "a question for the class, whose answer the lesson computes and reveals at the next step; with accept, any answer that meets the conditions (`=`, `<` or `>`, each naming `answer`, joined by `and`) is right; the tolerance is in the unit of what is compared (degrees for an angle)",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let question = p.narration()?;
        p.keyword(&["answer"])?;
        let answer = p.expr()?;
        let (mut accept, mut tolerance, mut hint) = (Vec::new(), None, None);
        loop {
            if accept.is_empty() && p.eat("accept") {
                loop {
                    let left = p.expr()?;
                    let compare = match p.peek_kind() {
                        TokenKind::Equals => Compare::Equal,
                        TokenKind::Less => Compare::Less,
                        TokenKind::Greater => Compare::Greater,
                        _ => return Err(p.expected("`=`, `<` or `>`", &[])),
                    };
                    p.advance();
                    accept.push((left, compare, p.expr()?));
                    if !p.eat("and") {
                        break;
                    }
                }
            } else if tolerance.is_none() && p.eat("within") {
                tolerance = Some(p.expr()?);
            } else if hint.is_none() && p.eat("hint") {
                hint = Some(p.narration()?);
            } else {
                break;
            }
        }
        Ok(Self { question, answer, accept, tolerance, hint })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let answer = ev.value(&self.answer)?;
        // Answers are read in the unit of what is compared, degrees for an angle, and so is the
        // tolerance: `within 0.5` is half a degree, as is `within 0.5deg`.
        let tolerance_for = |ev: &Evaluator<'_>, compared: Value| {
            let angles = matches!(compared, Value::Angle(_) | Value::Angles(_));
            match &self.tolerance {
                Some(expr) => ev.tolerance(expr, angles, true),
                None if angles => Ok(ANSWER_TOLERANCE.to_radians()),
                None => Ok(ANSWER_TOLERANCE),
            }
        };
        let accept = if self.accept.is_empty() { None } else { Some(self.condition(ev, answer, tolerance_for)?) };
        if let Some(condition) = &accept {
            match condition::judge(condition, answer) {
                Outcome::Holds => {}
                // Of the kinds the answer has, the condition cannot be worked out at all.
                Outcome::Fails { clause, why } if !value_dependent(&why) => {
                    let (left, _, right) = &self.accept[clause];
                    return Err(Error { span: left.span.to(right.span), kind: why });
                }
                outcome @ (Outcome::Unmet { clause, .. } | Outcome::Fails { clause, .. }) => {
                    let (left, _, right) = &self.accept[clause];
                    let why = condition::explain(condition, &outcome, "it");
                    return Err(Error::new(left.span.to(right.span), ErrorKind::OwnAnswerRefused { answer, why }));
                }
            }
        }
        let tolerance = tolerance_for(ev, answer)?;
        let hint = self.hint.as_ref().map(|hint| ev.narration(hint)).transpose()?;
        let line = ev.line_of(span);
        let text = ev.one_line(&self.question)?;
        ev.push_question(Question { text, answer, tolerance, hint, line, accept });
        Ok(())
    }
}

impl Ask {
    /// The condition, each side folded to what a page can work out.
    fn condition(
        &self,
        ev: &Evaluator<'_>,
        answer: Value,
        tolerance_for: impl Fn(&Evaluator<'_>, Value) -> Result<f64, Error>,
    ) -> Result<Condition, Error> {
        if !condition::computable(answer.kind()) {
            return Err(Error::new(self.answer.span, ErrorKind::ConditionOfKind(answer.kind())));
        }
        let mut terms = 0;
        let mut clauses = Vec::new();
        for (left, compare, right) in &self.accept {
            let whole = left.span.to(right.span);
            if !condition::names_answer(left) && !condition::names_answer(right) {
                return Err(Error::new(whole, ErrorKind::ConditionWithoutAnswer));
            }
            let mut side = |expr: &Expr| -> Result<Side, Error> {
                Ok(Side {
                    text: ev.source().slice(expr.span).to_owned(),
                    literal: condition::is_literal(expr),
                    term: condition::fold(ev, expr, &mut terms)?,
                })
            };
            let (left_side, right_side) = (side(left)?, side(right)?);
            // The unit of what is compared, as the lesson's own answer makes it.
            let compared = condition::value(&left_side.term, answer).unwrap_or(answer);
            clauses.push(Clause {
                text: ev.source().slice(whole).to_owned(),
                left: left_side,
                compare: *compare,
                right: right_side,
                tolerance: tolerance_for(ev, compared)?,
            });
        }
        let (first, last) = (&self.accept[0].0, &self.accept[self.accept.len() - 1].2);
        Ok(Condition { text: ev.source().slice(first.span.to(last.span)).to_owned(), clauses })
    }
}

/// Whether a condition that failed for one answer may hold for another of the same kind: a
/// zero length or a division by zero, rather than kinds that do not combine.
fn value_dependent(kind: &ErrorKind) -> bool {
    matches!(kind, ErrorKind::NotFinite(_) | ErrorKind::NoDirection { .. } | ErrorKind::NotUnit { .. })
}
