//! What can be wrong with a lesson: every error is a [`Span`] and an [`ErrorKind`].
//!
//! The kinds (`kind.rs`) carry typed payloads (values as [`crate::value::Value`]s, kinds as
//! [`crate::value::Kind`]s); each kind's message, label, hint and notes are written in one
//! place, [`ErrorKind::describe`] (`describe.rs`). [`diagnostic`] turns a list of errors into the
//! text a teacher reads.

mod describe;
pub mod diagnostic;
mod kind;
pub mod warning;

pub use kind::{ErrorKind, Moment};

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

/// A second place to point at, for "first defined here" notes.
#[derive(Debug, Clone, PartialEq)]
pub struct Earlier {
    /// The first definition.
    pub span: Span,
    /// What to say there.
    pub label: &'static str,
}

/// Everything a teacher is told about an error.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Description {
    /// The headline: what is wrong.
    pub message: String,
    /// The short text under the caret.
    pub label: String,
    /// How to fix it.
    pub help: Option<String>,
    /// Further lines: the values of a failed check.
    pub notes: Vec<String>,
    /// A second place to point at.
    pub earlier: Option<Earlier>,
}

/// What a quaternion argument is called in messages.
pub const QUATERNION: &str = "a quaternion (w, x, y, z)";

#[cfg(test)]
mod tests;
