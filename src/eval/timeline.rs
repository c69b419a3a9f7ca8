//! The lesson's ticks: where the next motion starts, and motions played `together`.

use super::state::Together;
use super::{Evaluator, Result, ticks_after};
use crate::error::{Error, ErrorKind};
use crate::source::Span;

impl Evaluator<'_> {
    /// The latest tick taken.
    #[must_use]
    pub fn tick(&self) -> u64 {
        self.timeline.tick
    }
    /// Whether a `together` is open.
    #[must_use]
    pub fn in_together(&self) -> bool {
        self.timeline.together.is_some()
    }
    /// Starts motions that play at once.
    ///
    /// # Errors
    ///
    /// If some already do.
    pub fn start_together(&mut self, span: Span) -> Result<()> {
        if let Some(open) = self.timeline.together {
            return Err(Error::new(span, ErrorKind::NestedTogether { open: open.span }));
        }
        let tick = self.timeline.tick;
        self.timeline.together = Some(Together { span, start: tick, end: tick });
        Ok(())
    }
    /// Ends motions that play at once: they are one motion of the timeline, as long as the
    /// longest, and the lesson goes on after it.
    ///
    /// # Errors
    ///
    /// If none were started.
    pub fn end_together(&mut self, span: Span) -> Result<()> {
        let Some(together) = self.timeline.together.take() else {
            return Err(Error::new(span, ErrorKind::EndWithoutTogether));
        };
        if together.end > together.start {
            self.timeline.motions.push((together.start + 1, together.end));
        }
        self.timeline.tick = together.end;
        Ok(())
    }
    /// A `together` the lesson never ended, as an error.
    #[must_use]
    pub fn unclosed_together(&self) -> Option<Error> {
        self.timeline.together.map(|open| Error::new(open.span, ErrorKind::UnclosedTogether))
    }
    /// Where a motion of the track last changed at `last_tick` starts: now; in an open
    /// `together`, when the track's own motions in it so far have ended, so that each thing's
    /// motions there play one after another and different things' at once.
    pub(super) fn motion_start(&self, last_tick: u64) -> u64 {
        match self.timeline.together {
            Some(open) => open.start.max(last_tick),
            None => self.timeline.tick,
        }
    }
    /// Takes the ticks of a motion through `start + 1 ..= end`: a motion of the timeline of its
    /// own, or one of an open `together`'s.
    pub(super) fn take_motion(&mut self, start: u64, end: u64) {
        match &mut self.timeline.together {
            Some(open) => open.end = open.end.max(end),
            None => {
                if end > start {
                    self.timeline.motions.push((start + 1, end));
                }
                self.timeline.tick = end;
            }
        }
    }
    /// Reserves `count` more ticks, returning the last.
    ///
    /// # Errors
    ///
    /// Past [`MAX_TICKS`] in all.
    pub fn next_ticks(&self, span: Span, count: u64) -> Result<u64> {
        ticks_after(self.timeline.tick, span, count)
    }
}
