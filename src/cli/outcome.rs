//! How a command's work ended: each lesson's [`Failure`], the run's worst [`Outcome`] (its exit
//! code), and [`say`], which writes a line and stops quietly when the reader has gone.

use std::io::Write as _;

use crate::error::diagnostic::LessonErrors;

/// How a run ended, worst last.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Outcome {
    Success = 0,
    LessonWrong = 1,
    CommandFailed = 2,
    /// Stopped by Ctrl-C or a kill, after cleaning up.
    Interrupted = 130,
}

/// Why one lesson's work did not happen.
pub(crate) enum Failure {
    /// The lesson is wrong.
    Lesson(Box<LessonErrors>),
    /// The command could not do its work.
    Command(anyhow::Error),
    /// Nothing more to do: standard output was closed (the reader has all it wants) or Ctrl-C
    /// was pressed. Not reported.
    Stop,
}

impl From<anyhow::Error> for Failure {
    fn from(error: anyhow::Error) -> Self {
        if is_closed_pipe(&error) { Self::Stop } else { Self::Command(error) }
    }
}

/// Whether an error comes from writing to a reader that stopped reading.
pub(crate) fn is_closed_pipe(error: &anyhow::Error) -> bool {
    error
        .chain()
        .any(|cause| cause.downcast_ref::<std::io::Error>().is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe))
}

/// Writes a line to standard output; a closed pipe is [`Failure::Stop`].
pub(crate) fn say(line: std::fmt::Arguments<'_>) -> Result<(), Failure> {
    let mut stdout = std::io::stdout().lock();
    writeln!(stdout, "{line}").and_then(|()| stdout.flush()).map_err(|error| {
        if error.kind() == std::io::ErrorKind::BrokenPipe {
            Failure::Stop
        } else {
            Failure::Command(anyhow::Error::new(error).context("cannot write to standard output"))
        }
    })
}
