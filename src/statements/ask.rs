//! `ask "QUESTION" answer VALUE`: a question for the class, answered at the next step.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::{ANSWER_TOLERANCE, Evaluator};
use crate::model::Question;
use crate::syntax::ast::{Expr, Narration};
use crate::syntax::parser::Parser;
use crate::value::Value;
use crate::source::Span;

/// `ask "QUESTION" answer VALUE [within TOLERANCE] [hint "TEXT"]`
#[derive(Debug, Clone, PartialEq)]
pub struct Ask {
    /// The question, with its `{{ expression }}` placeholders, filled in as a `say`'s are.
    pub question: Narration,
    /// The answer.
    pub answer: Expr,
    /// How far an answer may be off and count as right; a default if absent.
    pub tolerance: Option<Expr>,
    /// What to tell a student whose answer is wrong.
    pub hint: Option<Narration>,
}

impl Statement for Ask {
    const SYNTAX: Syntax = Syntax {
        keyword: "ask",
        forms: &["ask QUESTION answer VALUE [within TOLERANCE] [hint HINT]"],
        summary: "a question for the class, whose answer the lesson computes and reveals at the next step; the tolerance is in the answer's unit (degrees for an angle)",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let question = p.narration()?;
        p.keyword(&["answer"])?;
        let answer = p.expr()?;
        let (mut tolerance, mut hint) = (None, None);
        loop {
            if tolerance.is_none() && p.eat("within") {
                tolerance = Some(p.expr()?);
            } else if hint.is_none() && p.eat("hint") {
                hint = Some(p.narration()?);
            } else {
                break;
            }
        }
        Ok(Self { question, answer, tolerance, hint })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let answer = ev.value(&self.answer)?;
        // Answers are read in the answer's own unit, degrees for an angle, and so is the
        // tolerance: `within 0.5` is half a degree, as is `within 0.5deg`.
        let angles = matches!(answer, Value::Angle(_) | Value::Angles(_));
        let tolerance = match &self.tolerance {
            Some(expr) => ev.tolerance(expr, angles, true)?,
            None if angles => ANSWER_TOLERANCE.to_radians(),
            None => ANSWER_TOLERANCE,
        };
        let hint = self.hint.as_ref().map(|hint| ev.narration(hint)).transpose()?;
        let line = ev.line_of(span);
        let text = ev.one_line(&self.question)?;
        ev.push_question(Question { text, answer, tolerance, hint, line });
        Ok(())
    }
}
