//! Errors → the text a teacher reads: file, line and column, the line itself, a caret under the
//! offending text, and a hint. Rendered by `annotate-snippets`, the renderer rustc and cargo use.

use annotate_snippets::{AnnotationKind, Group, Level, Renderer, Snippet};

use super::warning::Warning;
use super::{Description, Error};
use crate::limits::MAX_ERRORS;
use crate::source::{Source, Span};

/// Every error of one lesson file, with the file's text to point into.
#[derive(Debug, Clone)]
pub struct LessonErrors {
    /// The file.
    pub source: Source,
    /// What is wrong with it, in the order of the text.
    pub errors: Vec<Error>,
}

impl LessonErrors {
    /// All the errors as text, then a line that counts them; with `color`, styled for a
    /// terminal.
    #[must_use]
    pub fn render(&self, color: bool) -> String {
        let mut out = self.render_messages(color);
        let count = self.errors.len();
        if count >= MAX_ERRORS {
            out.push_str(&format!("{}: {count} errors; stopped reading there\n", self.source.name()));
        } else {
            out.push_str(&format!("{}: {}\n", self.source.name(), crate::format::count(count, "error", "errors")));
        }
        out
    }

    /// The errors as text, each followed by a blank line, without the count: for a student's
    /// answer, which is not a file.
    #[must_use]
    pub fn render_messages(&self, color: bool) -> String {
        let renderer = if color { Renderer::styled() } else { Renderer::plain() };
        let mut out = String::new();
        for error in self.errors.iter().take(MAX_ERRORS) {
            out.push_str(&renderer.render(&self.report(error)));
            out.push_str("\n\n");
        }
        out
    }

    fn report<'a>(&'a self, error: &'a Error) -> Vec<Group<'a>> {
        report(&self.source, Level::ERROR, error.span, error.kind.describe())
    }
}

/// Every warning of one lesson file: what will look wrong, though every value is right.
#[derive(Debug, Clone)]
pub struct LessonWarnings {
    /// The file.
    pub source: Source,
    /// What will look wrong, in the order of the text.
    pub warnings: Vec<Warning>,
}

impl LessonWarnings {
    /// Every warning as text, each followed by a blank line; with `color`, styled for a terminal.
    #[must_use]
    pub fn render(&self, color: bool) -> String {
        let renderer = if color { Renderer::styled() } else { Renderer::plain() };
        let mut out = String::new();
        for warning in &self.warnings {
            out.push_str(&renderer.render(&report(
                &self.source,
                Level::WARNING,
                warning.span,
                warning.kind.describe(),
            )));
            out.push_str("\n\n");
        }
        out
    }
}

/// One error or warning: the headline, the line with a caret and its label, the earlier place,
/// the notes and the hint.
fn report<'a>(source: &'a Source, level: Level<'a>, span: Span, description: Description) -> Vec<Group<'a>> {
    let mut group = level.primary_title(description.message).element(snippet(
        source,
        span,
        AnnotationKind::Primary,
        description.label,
    ));
    if let Some(earlier) = description.earlier {
        group = group.element(snippet(source, earlier.span, AnnotationKind::Context, earlier.label.to_owned()));
    }
    for note in description.notes {
        group = group.element(Level::NOTE.message(note));
    }
    if let Some(help) = description.help {
        group = group.element(Level::HELP.message(help));
    }
    vec![group]
}

/// The lines a span covers, annotated. Only those lines are handed to the renderer, so a long
/// file costs nothing per error.
fn snippet(
    source: &Source,
    span: Span,
    kind: AnnotationKind,
    label: String,
) -> Snippet<'_, annotate_snippets::Annotation<'_>> {
    let text = source.text();
    let line_start = text[..span.start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[span.end..].find('\n').map_or(text.len(), |i| span.end + i);
    let line = source.position(span.start).line + 1;
    Snippet::source(&text[line_start..line_end])
        .line_start(line)
        .path(source.name())
        .annotation(kind.span(span.start - line_start..span.end - line_start).label(label))
}

impl std::fmt::Display for LessonErrors {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.render(false).trim_end())
    }
}

impl std::error::Error for LessonErrors {}
