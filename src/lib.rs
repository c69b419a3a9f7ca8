//! quatlesson: lessons on 3D rotations with quaternions, recorded for the Rerun viewer.
//!
//! The pipeline, one module a stage:
//!
//! 1. [`source`]: a lesson file's text, and positions in it;
//! 2. [`lexer`] and [`parser`]: text → the syntax tree of [`ast`], every part with its span;
//! 3. [`evaluator`]: the tree → an evaluated [`lesson::Lesson`], plain data: steps, frames,
//!    vectors, traced paths, plots, narration, checks; the rotation math lives in [`math`],
//!    values and their arithmetic in [`value`], symbolic products in [`symbolic`];
//! 4. outputs that read that data: [`recording`] (a Rerun `.rrd`), [`values`] (text and JSON),
//!    [`snapshot`] (values kept beside each lesson, compared).
//!
//! Errors are [`error::Error`]s (a span and a kind), turned into text by [`diagnostic`].

pub mod ast;
pub mod atomic;
pub mod cli;
pub mod diagnostic;
pub mod error;
pub mod evaluator;
pub mod format;
pub mod lesson;
pub mod lexer;
pub mod math;
pub mod narration;
pub mod parser;
pub mod present;
pub mod quiz;
pub mod recording;
pub mod snapshot;
pub mod source;
pub mod suggestion;
pub mod symbolic;
pub mod terminal;
pub mod timing;
pub mod value;
pub mod values;

use diagnostic::LessonErrors;
use lesson::Lesson;
use source::Source;

/// Parses and evaluates a lesson, testing every `expect`.
///
/// # Errors
///
/// Every error of the file, syntax and evaluation alike.
pub fn compile(source: &Source) -> Result<Lesson, LessonErrors> {
    let (script, mut errors) = parser::parse(source);
    let parse_failed = !errors.is_empty();
    match evaluator::evaluate(source, &script, parse_failed) {
        Ok(lesson) if errors.is_empty() => return Ok(lesson),
        Ok(_) => {}
        Err(more) if parse_failed => {
            let broken: Vec<&str> = errors.iter().map(|e| source.line_text(e.span.start)).collect();
            errors.extend(more.into_iter().filter(|e| !e.kind.may_be_defined_on(&broken)));
        }
        Err(more) => errors.extend(more),
    }
    errors.sort_by_key(|error| error.span.start);
    errors.dedup();
    errors.truncate(evaluator::MAX_ERRORS);
    Err(LessonErrors { source: source.clone(), errors })
}
