//! `ask "QUESTION" answer VALUE`: a question for the class, answered at the next step; with
//! `accept CONDITION`, every answer that meets the condition is right.

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::condition::{self, Outcome};
use crate::eval::{ANSWER_TOLERANCE, Evaluator};
use crate::model::Question;
use crate::model::condition::{Compare, Condition, Side};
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
    /// What makes an answer right, if not only `answer`: `LEFT = RIGHT`, `<` or `>`, naming
    /// `answer`.
    pub accept: Option<(Expr, Compare, Expr)>,
    /// How far an answer (or a condition's sides) may be off and count as right; a default if
    /// absent.
    pub tolerance: Option<Expr>,
    /// What to tell a student whose answer is wrong.
    pub hint: Option<Narration>,
}

impl Statement for Ask {
    const SYNTAX: Syntax = Syntax {
        keyword: "ask",
        forms: &["ask QUESTION answer VALUE [accept CONDITION] [within TOLERANCE] [hint HINT]"],
        summary: "a question for the class, whose answer the lesson computes and reveals at the next step; with accept, any answer that meets the condition (`=`, `<` or `>`, naming `answer`) is right; the tolerance is in the unit of what is compared (degrees for an angle)",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let question = p.narration()?;
        p.keyword(&["answer"])?;
        let answer = p.expr()?;
        let (mut accept, mut tolerance, mut hint) = (None, None, None);
        loop {
            if accept.is_none() && p.eat("accept") {
                let left = p.expr()?;
                let compare = match p.peek_kind() {
                    TokenKind::Equals => Compare::Equal,
                    TokenKind::Less => Compare::Less,
                    TokenKind::Greater => Compare::Greater,
                    _ => return Err(p.expected("`=`, `<` or `>`", &[])),
                };
                p.advance();
                accept = Some((left, compare, p.expr()?));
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
        let accept = self.accept.as_ref().map(|accept| self.condition(ev, accept, answer)).transpose()?;
        // Answers are read in the unit of what is compared, degrees for an angle, and so is the
        // tolerance: `within 0.5` is half a degree, as is `within 0.5deg`.
        let compared = match &accept {
            Some(condition) => condition::value(&condition.left.term, answer).unwrap_or(answer),
            None => answer,
        };
        let angles = matches!(compared, Value::Angle(_) | Value::Angles(_));
        let tolerance = match &self.tolerance {
            Some(expr) => ev.tolerance(expr, angles, true)?,
            None if angles => ANSWER_TOLERANCE.to_radians(),
            None => ANSWER_TOLERANCE,
        };
        if let Some(condition) = &accept {
            let outcome = condition::judge(condition, answer, tolerance);
            let (left, _, right) = self.accept.as_ref().expect("a condition was written");
            let whole = left.span.to(right.span);
            match outcome {
                Outcome::Holds => {}
                // Of the kinds the answer has, the condition cannot be worked out at all.
                Outcome::Fails(kind) if !value_dependent(&kind) => return Err(Error { span: whole, kind }),
                outcome => {
                    let why = condition::explain(condition, &outcome, tolerance, "it");
                    return Err(Error::new(whole, ErrorKind::OwnAnswerRefused { answer, why }));
                }
            }
        }
        let hint = self.hint.as_ref().map(|hint| ev.narration(hint)).transpose()?;
        let line = ev.line_of(span);
        let text = ev.one_line(&self.question)?;
        ev.push_question(Question { text, answer, tolerance, hint, line, accept });
        Ok(())
    }
}

impl Ask {
    /// The condition, each side folded to what a page can work out.
    fn condition(&self, ev: &Evaluator<'_>, (left, compare, right): &(Expr, Compare, Expr), answer: Value) -> Result<Condition, Error> {
        let whole = left.span.to(right.span);
        if !condition::computable(answer.kind()) {
            return Err(Error::new(self.answer.span, ErrorKind::ConditionOfKind(answer.kind())));
        }
        if !condition::names_answer(left) && !condition::names_answer(right) {
            return Err(Error::new(whole, ErrorKind::ConditionWithoutAnswer));
        }
        let side = |expr: &Expr| -> Result<Side, Error> {
            Ok(Side { text: ev.source().slice(expr.span).to_owned(), term: condition::fold(ev, expr)? })
        };
        Ok(Condition { text: ev.source().slice(whole).to_owned(), left: side(left)?, compare: *compare, right: side(right)? })
    }
}

/// Whether a condition that failed for one answer may hold for another of the same kind: a
/// zero length or a division by zero, rather than kinds that do not combine.
fn value_dependent(kind: &ErrorKind) -> bool {
    matches!(kind, ErrorKind::NotFinite(_) | ErrorKind::NoDirection { .. } | ErrorKind::NotUnit { .. })
}
