//! What every statement is: how it is written ([`Syntax`]) and how it is read and carried
//! out ([`Statement`]). A leaf: each statement's file implements these, and the list in
//! `mod.rs` names each statement, without either importing the other.

use crate::error::Error;
use crate::eval::Evaluator;
use crate::source::Span;
use crate::syntax::parser::Parser;

/// How a statement is written: what help shows, and what the grammar is derived from.
#[derive(Debug, Clone, Copy)]
pub struct Syntax {
    /// The word it starts with.
    pub keyword: &'static str,
    /// Its forms, in the notation of [`crate::syntax::form`].
    pub forms: &'static [&'static str],
    /// What it does, in a line.
    pub summary: &'static str,
}

/// A statement of the language.
pub trait Statement: Sized {
    /// How it is written.
    const SYNTAX: Syntax;

    /// Reads the rest of its line, after the keyword.
    ///
    /// # Errors
    ///
    /// If the line is not one of its forms.
    fn parse(p: &mut Parser<'_>) -> Result<Self, Error>;

    /// Carries it out; `span` is the whole statement's.
    ///
    /// # Errors
    ///
    /// If a value cannot be computed, a name is wrong, a limit is passed or a check fails.
    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error>;
}
