//! The text of each step, in markdown: what the viewer's narration panel shows and what `play`
//! renders in the terminal. It is built from the lesson alone.

use crate::format::{quat_with, signed, vec3_with};
use crate::model::{Lesson, Question};
use crate::value::Value;

/// An answer as the class reads it; a quaternion both as (w, x, y, z) and as the note writes it.
fn answer_text(question: &Question) -> String {
    let answer = match question.answer {
        Value::Quat(q) => {
            format!("(w, x, y, z) = {} = {}", quat_with(q, signed), question.answer.short())
        }
        answer => answer.short(),
    };
    match &question.accept {
        Some(condition) => format!("{answer}, or any answer for which `{}` holds", condition.text),
        None => answer,
    }
}

/// The narration of a step: its title, the teacher's text, then what the step changed and the
/// checks that held.
#[must_use]
pub fn markdown(lesson: &Lesson, index: usize) -> String {
    let step = &lesson.steps[index];
    // A recording cut at a step still says how long the whole lesson is.
    let count = lesson.step_count;
    let mut out = if index == 0 {
        format!("# {}\n\n", lesson.title)
    } else {
        format!("## Step {index} of {count}: {}\n\n", step.title)
    };
    // The answers to the questions of the step before.
    if let Some(previous) = index.checked_sub(1).map(|p| &lesson.steps[p]) {
        for question in &previous.questions {
            out.push_str(&format!(
                "> **Answer:** {}  \n> to the question: *{}*\n\n",
                answer_text(question),
                question.text
            ));
        }
    }
    if !step.narration.is_empty() {
        out.push_str(&step.narration);
        out.push_str("\n\n");
    }
    // The values this step defined or `set`; the others were shown with their steps.
    let earlier: &[_] = index.checked_sub(1).map_or(&[], |previous| &lesson.steps[previous].lets);
    let new_lets: Vec<_> = step
        .lets
        .iter()
        .enumerate()
        .filter(|(i, named)| earlier.get(*i).is_none_or(|before| before.value != named.value))
        .map(|(_, named)| named)
        .filter(|named| !lesson.quiet.contains(&named.name))
        .collect();
    // What this step moved or made; the rest is as the earlier steps left it.
    let ticks = lesson.ticks_of_step(index);
    // Tracks are in the order of definition, as are a step's values.
    let frames: Vec<_> = step
        .frames
        .iter()
        .zip(&lesson.frames)
        .filter(|(_, f)| f.orientation.changes_in(&ticks))
        .map(|(f, _)| f)
        .collect();
    let vectors: Vec<_> =
        step.vectors.iter().zip(&lesson.vectors).filter(|(_, v)| v.track.changes_in(&ticks)).map(|(v, _)| v).collect();
    let hidden_in_step = |at: Option<u64>| at.is_some_and(|at| ticks.contains(&at));
    let hidden: Vec<String> = lesson
        .frames
        .iter()
        .filter(|f| hidden_in_step(f.hidden_at()))
        .map(|f| format!("frame `{}`", f.name))
        .chain(lesson.vectors.iter().filter(|v| hidden_in_step(v.hidden_at())).map(|v| format!("vector `{}`", v.name)))
        .collect();
    // Paths taken away on their own, by their owner's name, once for all its motions.
    let mut erased: Vec<String> = Vec::new();
    for path in lesson.paths.iter().filter(|p| hidden_in_step(p.until)) {
        let what = if lesson.vectors.iter().any(|v| v.name == path.owner) { "vector" } else { "frame" };
        let entry = format!("the paths of {what} `{}`", path.owner);
        if !erased.contains(&entry) {
            erased.push(entry);
        }
    }
    let hidden: Vec<String> = hidden.into_iter().chain(erased).collect();
    if !frames.is_empty() || !vectors.is_empty() || !new_lets.is_empty() || !hidden.is_empty() {
        out.push_str("**What this step changed**\n\n");
        for frame in frames {
            out.push_str(&format!("- frame `{}`: (w, x, y, z) = {}\n", frame.name, quat_with(frame.value, signed)));
        }
        for vector in vectors {
            let frame = lesson.frame_of_vector(&vector.name).map_or_else(String::new, |f| format!(" in {f}"));
            out.push_str(&format!(
                "- vector `{}`: (x, y, z){frame} = {}\n",
                vector.name,
                vec3_with(vector.value, signed)
            ));
        }
        for named in new_lets {
            out.push_str(&format!("- `{}` = {}\n", named.name, named.value.short()));
        }
        for what in hidden {
            out.push_str(&format!("- {what}: hidden\n"));
        }
    }
    let last = index + 1 == lesson.steps.len() && !lesson.cut;
    for question in &step.questions {
        out.push_str(&format!("\n> **Question:** {}\n", question.text));
        if last {
            out.push_str(&format!(">\n> **Answer:** {}\n", answer_text(question)));
        } else {
            out.push_str(">\n> *Think before you go on: the next step shows the answer.*\n");
        }
    }
    if !step.checks.is_empty() {
        out.push_str("\n**Checked**\n\n");
        // As plain text, which reads as the narration does, not as grey code; a long list is
        // cut short, so that the checks do not crowd out what the step says.
        let (shown, rest) = step.checks.split_at(step.checks.len().min(LISTED_CHECKS));
        for check in shown {
            let claim = check.text.strip_prefix("expect").map_or(check.text.as_str(), str::trim_start);
            out.push_str(&format!("- ✔ {}\n", escape_markdown(&crate::format::written(claim))));
        }
        if let (Some(first), Some(last)) = (rest.first(), rest.last()) {
            let lines = if first.line == last.line {
                format!("line {}", first.line)
            } else {
                format!("lines {}–{}", first.line, last.line)
            };
            out.push_str(&format!(
                "- ✔ and {} more, {lines} of the lesson\n",
                crate::format::count(rest.len(), "check", "checks")
            ));
        }
    }
    out
}

/// How many of a step's checks its narration lists one by one.
const LISTED_CHECKS: usize = 4;

/// Text that markdown shows as written.
fn escape_markdown(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if matches!(c, '\\' | '`' | '*' | '_' | '[' | ']' | '<' | '>' | '#' | '|' | '~') {
            out.push('\\');
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::Source;

    const LESSON: &str = "frame b\nstep \"one\"\nask \"Where?\" answer (1, 0, 0)\nstep \"two\"\n";

    #[test]
    fn a_question_is_answered_at_the_next_step() {
        let lesson = crate::compile(&Source::new("q.lesson", LESSON)).unwrap();
        assert!(markdown(&lesson, 1).contains("**Question:** Where?"));
        assert!(markdown(&lesson, 1).contains("the next step shows the answer"));
        assert!(markdown(&lesson, 2).contains("> **Answer:** (1, 0, 0)"));
    }

    #[test]
    fn a_lesson_cut_short_does_not_give_the_answer_away_and_counts_all_its_steps() {
        let lesson = crate::compile(&Source::new("q.lesson", LESSON)).unwrap().until_step(1);
        let text = markdown(&lesson, 1);
        assert!(text.contains("the next step shows the answer") && !text.contains("Answer:"), "{text}");
        assert!(text.starts_with("## Step 1 of 2: one"), "{text}");
    }

    #[test]
    fn checks_read_as_plain_text() {
        let lesson = crate::compile(&Source::new("c.lesson", "frame b_1\nexpect b_1 * b_1 = b_1 * b_1\n")).unwrap();
        let text = markdown(&lesson, 0);
        assert!(text.contains("- ✔ b\\_1 · b\\_1 = b\\_1 · b\\_1\n"), "{text}");
    }
}
