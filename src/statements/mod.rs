//! The statements of the language, each defined in one place: its module holds its syntax as
//! help shows it, its parser, and what it does to the lesson. Everything else about statements
//! (the keywords a line may start with, the words that end an expression, the options
//! suggested at the end of a line, the forms the grammar fuzzer writes) is derived from those
//! definitions by the [`statements!`] list below, so a statement left out is a compile error.

use std::sync::LazyLock;

use crate::error::{Error, ErrorKind};
use crate::eval::Evaluator;
use crate::limits::{MAX_ERRORS, MAX_EVALUATIONS, MAX_REPEAT};
use crate::model::Lesson;
use crate::source::{Source, Span};
use crate::syntax::form;
use crate::syntax::parser::Parser;
use crate::syntax::suggestion::suggest;
use crate::value::Value;

mod statement;
pub use statement::{Statement, Syntax};

/// Declares the statements: each `module::Type` implements [`Statement`].
macro_rules! statements {
    ($($module:ident :: $kind:ident),* $(,)?) => {
        $(pub mod $module;)*

        /// What a statement says.
        #[derive(Debug, Clone, PartialEq)]
        pub enum StatementKind {
            $(
                #[doc = concat!("`", stringify!($module), "`")]
                $kind($module::$kind),
            )*
        }

        /// The syntax of every statement, in the order the docs list them.
        pub const SYNTAXES: &[Syntax] = &[$(<$module::$kind as Statement>::SYNTAX,)*];

        impl StatementKind {
            /// Parses the statement that starts with `keyword`, if there is one.
            fn parse(keyword: &str, p: &mut Parser<'_>) -> Option<Result<Self, Error>> {
                $(
                    if keyword == <$module::$kind as Statement>::SYNTAX.keyword {
                        return Some(<$module::$kind as Statement>::parse(p).map(Self::$kind));
                    }
                )*
                None
            }

            /// How it is written.
            #[must_use]
            pub fn syntax(&self) -> &'static Syntax {
                match self {
                    $(Self::$kind(_) => &<$module::$kind as Statement>::SYNTAX,)*
                }
            }

            fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
                match self {
                    $(Self::$kind(statement) => statement.evaluate(ev, span),)*
                }
            }
        }
    };
}

statements! {
    lesson::Lesson,
    say::Say,
    step::Step,
    frame::Frame,
    vector::Vector,
    let_value::Let,
    set::Set,
    symbol::Symbol,
    define::Define,
    rotate::Rotate,
    move_frame::Move,
    multiply::Multiply,
    map::Map,
    euler::Euler,
    slerp::Slerp,
    interpolate::Interpolate,
    plot::Plot,
    trace::Trace,
    hide::Hide,
    view::View,
    label::Label,
    together::Together,
    repeat::Repeat,
    end::End,
    expand::Expand,
    drift::Drift,
    data::Data,
    integrate::Integrate,
    follow::Follow,
    ask::Ask,
    expect::Expect,
}

impl StatementKind {
    /// The name the statement defines, if it defines one.
    #[must_use]
    pub fn defines(&self) -> Option<&crate::syntax::ast::Name> {
        match self {
            Self::Let(s) => Some(&s.name),
            Self::Frame(s) => Some(&s.name),
            Self::Vector(s) => Some(&s.name),
            Self::Symbol(s) => Some(&s.name),
            Self::Define(s) => Some(&s.name),
            Self::Data(s) => Some(&s.name),
            Self::Drift(s) => Some(&s.name),
            Self::Map(s) => Some(&s.name),
            Self::Expand(s) => s.name.as_ref(),
            Self::Repeat(s) => s.counter.as_ref(),
            _ => None,
        }
    }
}

/// A whole lesson file, as written.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Script {
    /// The statements, in order.
    pub statements: Vec<StatementLine>,
}

/// One statement, with its place.
#[derive(Debug, Clone, PartialEq)]
pub struct StatementLine {
    /// The whole statement.
    pub span: Span,
    /// What it says.
    pub kind: StatementKind,
}

/// The words a line may start with.
#[must_use]
pub fn keywords() -> Vec<&'static str> {
    SYNTAXES.iter().map(|s| s.keyword).collect()
}

/// The words that end an expression, because a statement's form goes on with them: derived
/// from every form there is.
pub fn stop_words() -> &'static [&'static str] {
    static WORDS: LazyLock<Vec<&'static str>> = LazyLock::new(|| {
        let mut words = Vec::new();
        for form in SYNTAXES.iter().flat_map(|s| s.forms) {
            for word in form::words_after_values(&form::read(form)) {
                if !words.contains(&word) {
                    words.push(word);
                }
            }
        }
        words
    });
    &WORDS
}

/// The optional words that may still follow a statement, for suggestions at the end of a line.
fn options_after(syntax: &Syntax) -> Vec<&'static str> {
    let mut words = Vec::new();
    for form in syntax.forms {
        for word in form::option_words(&form::read(form)) {
            if !words.contains(&word) {
                words.push(word);
            }
        }
    }
    words
}

/// Parses a lesson's text. Returns the statements that could be read and every error found.
///
/// One statement a line. A line that cannot be parsed gets one error and is skipped, and parsing
/// goes on with the next line, so a teacher sees every mistake of a file at once.
#[must_use]
pub fn parse(source: &Source) -> (Script, Vec<Error>) {
    let (mut p, mut errors) = Parser::new(source, stop_words());
    let mut statements = Vec::new();
    let mut grammar_errors = 0;
    loop {
        p.skip_newlines();
        if p.at_end() {
            break;
        }
        match statement(&mut p) {
            Ok(statement) => statements.push(statement),
            Err(error) => {
                // Text the lexer could not read was reported already; a grammar error on its
                // line would only repeat that.
                if !p.line_has_invalid_token() {
                    errors.push(error);
                    grammar_errors += 1;
                }
                if grammar_errors >= MAX_ERRORS {
                    break;
                }
                p.skip_line();
            }
        }
    }
    errors.sort_by_key(|error| error.span.start);
    (Script { statements }, errors)
}

fn statement(p: &mut Parser<'_>) -> Result<StatementLine, Error> {
    let start = p.peek().span.start;
    let Some(word) = p.peek_word().map(str::to_owned) else {
        return Err(p.expected("a statement", &[]));
    };
    let keyword_span = p.advance().span;
    let Some(parsed) = StatementKind::parse(&word, p) else {
        let statements = keywords();
        let suggestion = suggest(&word, statements.iter().copied());
        return Err(Error::new(keyword_span, ErrorKind::UnknownStatement { found: word, suggestion, statements }));
    };
    let kind = parsed?;
    let span = Span::new(start, p.previous_end());
    if let Some(unit) = p.unit_ended_expression() {
        let found = p.peek().kind.describe();
        return Err(Error::new(p.peek().span, ErrorKind::UnitEndedExpression { unit, found }));
    }
    if !p.at_end_of_line() {
        return Err(p.expected("the end of the line", &options_after(kind.syntax())));
    }
    Ok(StatementLine { span, kind })
}

/// Evaluates a parsed lesson.
///
/// `parse_failed` says that some lines could not be parsed: the statements that were are still
/// evaluated, for the errors each has on its own, but no `expect` is tested, since the state is
/// incomplete (see also [`ErrorKind::may_be_defined_on`]). Likewise, after a statement fails,
/// no later `expect` is tested; a failed `expect` itself changes nothing.
///
/// # Errors
///
/// Every error found, in the order of the text.
pub fn evaluate(source: &Source, script: &Script, parse_failed: bool) -> Result<Lesson, Vec<Error>> {
    let mut ev = Evaluator::new(source, stop_words(), parse_failed);
    let mut errors: Vec<Error> = Vec::new();
    let statements = &script.statements;
    // The `repeat`s and `together`s open, innermost last: an `end` closes the innermost.
    let mut blocks: Vec<Block> = Vec::new();
    let ends = matching_ends(statements);
    let mut evaluated = 0_u64;
    let mut at = 0;
    while at < statements.len() {
        if errors.len() >= MAX_ERRORS {
            break;
        }
        let statement = &statements[at];
        evaluated += 1;
        if evaluated > MAX_EVALUATIONS {
            errors.push(Error::new(statement.span, ErrorKind::TooManyEvaluations { max: MAX_EVALUATIONS }));
            break;
        }
        let result = match &statement.kind {
            StatementKind::Repeat(repeat) => {
                let count = repeat_count(&ev, repeat);
                if count == Ok(0) {
                    // Never: on after its `end`.
                    if let Some(end) = ends[at] {
                        at = end + 1;
                        continue;
                    }
                    Err(Error::new(statement.span, ErrorKind::UnclosedRepeat))
                } else {
                    // A count that is wrong still opens the block, once, so that what is
                    // inside is checked and its `end` closes it.
                    let counter = repeat.counter.as_ref().map(|name| name.text.clone());
                    if let Some(name) = &counter {
                        ev.bind(name, Value::Number(1.0));
                    }
                    ev.enter_repeat();
                    let times = *count.as_ref().unwrap_or(&1);
                    blocks.push(Block::Repeat { start: at, count: times, done: 1, counter, span: statement.span });
                    count.map(|_| ())
                }
            }
            StatementKind::End(_) => match blocks.last_mut() {
                Some(Block::Repeat { start, count, done, counter, .. }) => {
                    if *done < *count {
                        *done += 1;
                        if counter.is_some() {
                            ev.rebind(Value::Number(*done as f64));
                        }
                        at = *start + 1;
                        continue;
                    }
                    if counter.is_some() {
                        ev.unbind();
                    }
                    ev.leave_repeat();
                    blocks.pop();
                    Ok(())
                }
                Some(Block::Together) => {
                    blocks.pop();
                    statement.kind.evaluate(&mut ev, statement.span)
                }
                None => statement.kind.evaluate(&mut ev, statement.span),
            },
            StatementKind::Together(_) => {
                blocks.push(Block::Together);
                statement.kind.evaluate(&mut ev, statement.span)
            }
            kind => kind.evaluate(&mut ev, statement.span),
        };
        // What follows every frame (expressions plotted, paths traced) is drawn up to now, so
        // that the next line reads it; in a `together`, once its motions are all laid out.
        let result = result.and_then(|()| if ev.in_together() { Ok(()) } else { ev.catch_up() });
        if let Err(error) = result {
            // A failed check changes nothing; any other error leaves the state unlike the
            // teacher meant it.
            if !error.kind.is_failed_check() {
                ev.mark_unreliable();
            }
            errors.push(error);
        }
        at += 1;
    }
    // Past the limits the blocks are left open, and are not the teacher's mistake.
    let stopped = errors.len() >= MAX_ERRORS || evaluated > MAX_EVALUATIONS;
    for block in blocks.iter().filter(|_| !stopped) {
        if let Block::Repeat { span, .. } = block {
            errors.push(Error::new(*span, ErrorKind::UnclosedRepeat));
        }
    }
    if let Some(error) = ev.unclosed_together() {
        errors.push(error);
    }
    if let Err(error) = ev.catch_up() {
        errors.push(error);
    }
    let lesson = ev.finish();
    for error in &mut errors {
        point_to_later_definition(error, statements);
    }
    if errors.is_empty() {
        Ok(lesson)
    } else {
        errors.sort_by_key(|error| error.span.start);
        errors.dedup();
        Err(errors)
    }
}

/// An unknown name that a later line defines says where: a `say` before its `let`.
fn point_to_later_definition(error: &mut Error, statements: &[StatementLine]) {
    if let ErrorKind::UnknownConstant { name, later: later @ None, .. } = &mut *error.kind {
        *later = statements
            .iter()
            .filter(|statement| statement.span.start > error.span.end)
            .find_map(|statement| statement.kind.defines().filter(|defined| defined.text == *name))
            .map(|defined| defined.span);
    }
}

/// A block of statements open while a lesson is carried out.
enum Block {
    /// A `repeat`: where it starts, how many times, how many begun.
    Repeat { start: usize, count: u64, done: u64, counter: Option<String>, span: Span },
    /// A `together`.
    Together,
}

/// How many times a `repeat` repeats.
fn repeat_count(ev: &Evaluator<'_>, repeat: &repeat::Repeat) -> Result<u64, Error> {
    let found = ev.number(&repeat.count)?;
    if found.fract() != 0.0 || !(0.0..=MAX_REPEAT as f64).contains(&found) {
        return Err(Error::new(repeat.count.span, ErrorKind::RepeatCount { max: MAX_REPEAT, found }));
    }
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "a whole number, checked")]
    Ok(found as u64)
}

/// For each statement that opens a block, the `end` that closes it, found in one pass, so
/// that skipping a block (`repeat 0`) costs nothing however often it is skipped.
fn matching_ends(statements: &[StatementLine]) -> Vec<Option<usize>> {
    let mut ends = vec![None; statements.len()];
    let mut open = Vec::new();
    for (at, statement) in statements.iter().enumerate() {
        match statement.kind {
            StatementKind::Repeat(_) | StatementKind::Together(_) => open.push(at),
            StatementKind::End(_) => {
                if let Some(start) = open.pop() {
                    ends[start] = Some(at);
                }
            }
            _ => {}
        }
    }
    ends
}

#[cfg(test)]
mod tests;
