//! `follow FRAME with EXACT for SECONDS seconds in N steps`: a frame moved along a formula of the
//! time `t`, frame by frame, so that a lesson can show a known motion as it happens and not only
//! where it ends.

use glam::DQuat;

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::{Evaluator, UNIT_TOLERANCE};
use crate::limits::MAX_TICKS;
use crate::math;
use crate::source::Span;
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::value::Value;

/// The statement.
#[derive(Debug, Clone, PartialEq)]
pub struct Follow {
    /// The frame that moves.
    pub frame: Name,
    /// Its orientation, in its parent's coordinates, an expression of `t`.
    pub exact: Expr,
    /// How long, in seconds.
    pub seconds: Expr,
    /// In how many animation frames.
    pub steps: Expr,
}

impl Statement for Follow {
    const SYNTAX: Syntax = Syntax {
        keyword: "follow",
        forms: &["follow FRAME with EXACT for SECONDS seconds in N steps"],
        summary: "moves a frame along an orientation written as a formula of the time t, one animation frame per step, from t = 0 where the frame is",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let frame = p.name("the frame that moves")?;
        p.keyword(&["with"])?;
        let exact = p.expr()?;
        p.keyword(&["for"])?;
        let seconds = p.expr()?;
        p.keyword(&["seconds"])?;
        p.keyword(&["in"])?;
        let steps = p.expr()?;
        p.keyword(&["steps"])?;
        Ok(Self { frame, exact, seconds, steps })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let index = ev.frame(&self.frame)?;
        ev.ensure_shown(index, self.frame.span)?;
        ev.no_moving_names(&self.exact, &self.frame.text, "follow")?;
        let seconds = ev.number(&self.seconds)?;
        if !(seconds.is_finite() && seconds > 0.0) {
            return Err(Error::new(self.seconds.span, ErrorKind::BadDuration(seconds)));
        }
        let steps = ev.frame_count(Some(&self.steps), 1.0)?;
        ev.next_ticks(self.steps.span, steps)?;
        let dt = seconds / steps as f64;
        let at = |t: f64| ev.with_bound("t", Value::Number(t), |ev| ev.unit_quat(&self.exact));
        // From where the frame is: a formula that starts elsewhere would jump, and the lesson
        // would show a motion that is not the formula's.
        let (now, start) = (ev.orientation(index), at(0.0)?);
        if math::rotation_angle_between(now, start) > UNIT_TOLERANCE {
            return Err(Error::new(
                self.exact.span,
                ErrorKind::FollowJumps { frame: Value::Quat(now), start: Value::Quat(start) },
            ));
        }
        let capacity = usize::try_from(steps).unwrap_or(0).min(MAX_TICKS as usize);
        let mut orientations: Vec<DQuat> = Vec::with_capacity(capacity);
        for k in 1..=steps {
            orientations.push(at(k as f64 * dt)?);
        }
        let first = ev.animate_computed(index, orientations);
        ev.start_clock(first - 1, dt);
        // Played on its own clock, as an `integrate` beside it is.
        ev.time_motion(first, first + steps - 1, seconds);
        Ok(())
    }
}
