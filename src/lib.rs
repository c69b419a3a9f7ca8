//! quatlesson: lessons on 3D rotations with quaternions, recorded for the Rerun viewer.
//!
//! The pipeline, one folder a stage, data flowing one way:
//!
//! 1. [`syntax`]: a lesson file's text → tokens → expressions and the pieces statements are
//!    made of, every part with its span;
//! 2. [`statements`]: each statement of the language, defined in one place (its syntax, its
//!    parser, what it does), on top of [`syntax`] and [`eval`];
//! 3. [`eval`]: the state a lesson builds up, expressions and the functions they call → an
//!    evaluated [`model::Lesson`], plain data: steps, frames, vectors, traced paths, plots,
//!    narration, checks; the rotation math lives in [`math`], values in [`value`];
//! 4. [`output`]: what reads that data: a Rerun recording, text and JSON values, snapshots,
//!    narration;
//! 5. [`interactive`]: presenting in class, quizzes and live streaming, on top of all of it.
//!
//! Errors are [`error::Error`]s (a span and a typed kind), turned into text by
//! [`error::diagnostic`]. Every limit is in [`limits`].

pub mod cli;
pub mod data;
pub mod error;
pub mod eval;
pub mod format;
pub mod interactive;
pub mod limits;
pub mod math;
pub mod model;
pub mod output;
pub mod source;
pub mod statements;
pub mod syntax;
pub mod value;

use error::diagnostic::LessonErrors;
use model::Lesson;
use source::Source;
use value::Value;

/// Parses and evaluates a lesson, testing every `expect`.
///
/// # Errors
///
/// Every error of the file, syntax and evaluation alike.
pub fn compile(source: &Source) -> Result<Lesson, LessonErrors> {
    let (script, mut errors) = statements::parse(source);
    let parse_failed = !errors.is_empty();
    match statements::evaluate(source, &script, parse_failed) {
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
    errors.truncate(limits::MAX_ERRORS);
    Err(LessonErrors { source: source.clone(), errors })
}

/// Reads and evaluates a single expression with nothing defined but the built-in names: a
/// student's answer to a question.
///
/// # Errors
///
/// Every error found.
pub fn evaluate_answer(text: &str) -> Result<Value, LessonErrors> {
    let source = Source::new("answer", text);
    let errors = match syntax::parser::parse_expression(&source, statements::stop_words()) {
        Ok(expr) => match eval::Evaluator::new(&source, statements::stop_words(), false).value(&expr) {
            Ok(value) => return Ok(value),
            Err(error) => vec![error],
        },
        Err(errors) => errors,
    };
    Err(LessonErrors { source, errors })
}
