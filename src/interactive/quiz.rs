//! `quatlesson quiz`: a lesson's questions, asked in the terminal, each answer checked against the
//! one the lesson computed.
//!
//! Input is read a line at a time, so piped answers work as typed ones do. A student answers in
//! the lesson language: `(0, 0, 1)`, `(1/2, 1/2, 1/2, 1/2)`, `sqrt(2)/2`, `90deg` (a plain
//! number, where an angle is asked for, is read as degrees).

use std::io::{BufRead, Write};

use crate::model::{Lesson, Question};
use crate::value::Value;

/// How many tries a question gets.
pub const TRIES: usize = 3;

/// How a quiz went: what a grade book keeps (`quiz --json`).
#[derive(Debug, Clone, PartialEq, Eq, Default, serde::Serialize)]
pub struct Score {
    /// The lesson's questions.
    pub questions: usize,
    /// Questions asked: fewer if the answers ran out.
    pub asked: usize,
    /// Answered right, on any try.
    pub right: usize,
    /// Answered right on the first try.
    pub first_try: usize,
    /// Each question asked, in turn.
    pub answers: Vec<Answered>,
}

impl Score {
    /// Whether every question was answered right.
    #[must_use]
    pub fn full_marks(&self) -> bool {
        self.right == self.questions
    }
}

/// How one question went.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Answered {
    /// The step that asks it.
    pub step: usize,
    /// The question.
    pub question: String,
    /// Whether it was answered right.
    pub right: bool,
    /// How many answers it took, or were given.
    pub tries: usize,
}

/// What an answer was.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// Right.
    Right,
    /// Right, as `−q`: the same rotation.
    OtherSign,
    /// Wrong, by this much in the worst component.
    Wrong(f64),
    /// An answer that does not meet the question's `accept` condition: why, in words.
    Refused(String),
    /// Not even the right kind of value: a vector for a quaternion, say.
    WrongKind {
        /// What was given.
        given: &'static str,
        /// What the answer is.
        expected: &'static str,
    },
}

/// `given` read as the question asks: a plain number where an angle is asked for is degrees, a
/// number where a quaternion is asked for is that real quaternion (`-1` for i²).
#[must_use]
pub fn as_asked(question: &Question, given: Value) -> Value {
    match (question.answer, given) {
        (Value::Angle(_), Value::Number(degrees)) => Value::Angle(degrees.to_radians()),
        (Value::Angles(_), Value::Vector(degrees)) => Value::Angles(degrees.to_array().map(f64::to_radians)),
        (Value::Quat(_), Value::Number(n)) => Value::Quat(glam::DQuat::from_xyzw(0.0, 0.0, 0.0, n)),
        _ => given,
    }
}

/// Judges `given` against the question's answer.
#[must_use]
pub fn judge(question: &Question, given: Value) -> Verdict {
    let given = as_asked(question, given);
    if question.answer.kind() != given.kind() {
        return Verdict::WrongKind { given: given.kind().article(), expected: question.answer.kind().article() };
    }
    if let Some(condition) = &question.accept {
        return match crate::eval::condition::judge(condition, given) {
            crate::eval::condition::Outcome::Holds => Verdict::Right,
            outcome => Verdict::Refused(crate::eval::condition::explain(condition, &outcome, "your answer")),
        };
    }
    let answer = question.answer;
    let difference = |sign: f64| answer.max_difference(&given, sign);
    if difference(1.0) <= question.tolerance {
        Verdict::Right
    } else if matches!(answer, Value::Quat(_)) && difference(-1.0) <= question.tolerance {
        Verdict::OtherSign
    } else {
        Verdict::Wrong(difference(1.0))
    }
}

/// How a quiz talks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Style {
    /// Colour the verdicts.
    pub color: bool,
    /// Repeat each answer after the prompt: for answers piped in, which the terminal did not show.
    pub echo: bool,
}

/// Asks every question of `lesson` in order, reading answers from `input` and writing to
/// `output`. Stops early, with the score so far, if the input ends.
///
/// # Errors
///
/// If reading or writing fails.
pub fn run(lesson: &Lesson, input: &mut dyn BufRead, output: &mut dyn Write, style: Style) -> std::io::Result<Score> {
    let color = style.color;
    let questions: Vec<(usize, &Question)> = lesson.questions().collect();
    let mut score = Score { questions: questions.len(), ..Score::default() };
    if questions.is_empty() {
        writeln!(output, "quiz: {} asks no questions: a lesson asks them with `ask`.", lesson.title)?;
        return Ok(score);
    }
    writeln!(output, "quiz: {} ({})", lesson.title, crate::format::count(questions.len(), "question", "questions"))?;
    writeln!(
        output,
        "Answer with a number, an angle (90deg), a vector (x, y, z) or a quaternion (w, x, y, z);\n\
         expressions such as sqrt(2)/2 work too."
    )?;
    'questions: for (number, (step, question)) in questions.iter().enumerate() {
        let title = &lesson.steps[*step].title;
        writeln!(output, "\nQuestion {} of {} (step {step}: {title})", number + 1, questions.len())?;
        writeln!(output, "{}", question.text)?;
        score.asked += 1;
        score.answers.push(Answered { step: *step, question: question.text.clone(), right: false, tries: 0 });
        let mut tries = 0;
        while tries < TRIES {
            write!(output, "> ")?;
            output.flush()?;
            let mut line = String::new();
            if input.read_line(&mut line)? == 0 {
                writeln!(output, "\n(no more answers)")?;
                break 'questions;
            }
            let text = line.trim();
            if style.echo {
                writeln!(output, "{text}")?;
            }
            if text.is_empty() {
                continue;
            }
            let given = match read_answer(text) {
                Ok(value) => value,
                // What is wrong, as the page says it; the lesson error's hints are for an author.
                Err(reason) => {
                    writeln!(output, "That is not a value I can read ({reason}); try again.")?;
                    writeln!(
                        output,
                        "Write a number (0.5, sqrt(2)/2), an angle (90deg), a vector (0, 1, 0) or a quaternion (1, 0, 0, 0)."
                    )?;
                    continue;
                }
            };
            tries += 1;
            if let Some(last) = score.answers.last_mut() {
                last.tries = tries;
            }
            match judge(question, given) {
                Verdict::Right => match &question.accept {
                    Some(condition) => writeln!(
                        output,
                        "{} With your answer, `{}` holds. The lesson's own answer is {}.",
                        mark("Right.", color),
                        condition.text,
                        question.answer.short()
                    )?,
                    None => writeln!(output, "{}", mark("Right.", color))?,
                },
                Verdict::OtherSign => {
                    writeln!(
                        output,
                        "{} You gave −q: it is the same rotation, because the sandwich (−q) v (−q)⁻¹ \
                         equals q v q⁻¹, so q and −q turn every vector alike. The lesson's answer is {}.",
                        mark("Right.", color),
                        question.answer.short()
                    )?;
                }
                Verdict::Wrong(by) => {
                    writeln!(output, "{}", wrong(question, as_asked(question, given), by))?;
                    hint_or_answer(output, question, tries)?;
                    continue;
                }
                Verdict::Refused(why) => {
                    writeln!(output, "Not quite: {why}.")?;
                    hint_or_answer(output, question, tries)?;
                    continue;
                }
                Verdict::WrongKind { given, expected } => {
                    writeln!(output, "That is {given}, but the answer is {expected}.")?;
                    hint_or_answer(output, question, tries)?;
                    continue;
                }
            }
            score.right += 1;
            if let Some(last) = score.answers.last_mut() {
                last.right = true;
            }
            if tries == 1 {
                score.first_try += 1;
            }
            continue 'questions;
        }
    }
    writeln!(output, "\nScore: {} of {} right ({} on the first try).", score.right, questions.len(), score.first_try)?;
    Ok(score)
}

/// What is wrong with an answer off by `by`: which component is off, what counts as right, and,
/// for a quaternion, that a rotation's has length 1 when this one has not.
fn wrong(question: &Question, given: Value, by: f64) -> String {
    let answer = question.answer.components();
    let offs: Vec<f64> = answer.iter().zip(given.components()).map(|(a, b)| (a - b).abs()).collect();
    let worst = offs.iter().enumerate().fold(0, |worst, (i, off)| if *off > offs[worst] { i } else { worst });
    let what = match question.answer {
        Value::Vector(_) => format!("its {} component", ["x", "y", "z"][worst]),
        Value::Quat(_) => format!("its {} component", ["w", "x", "y", "z"][worst]),
        Value::Angles(_) => format!("its {} angle", ["first", "second", "third"][worst]),
        _ => "it".to_owned(),
    };
    let mut text = format!(
        "Not quite: {what} is off by {}; an answer within {} of the lesson's counts as right.",
        in_units(question, by),
        in_units(question, question.tolerance)
    );
    if let (Value::Quat(_), Value::Quat(q)) = (question.answer, given) {
        let length = q.length();
        if (length - 1.0).abs() > question.tolerance.max(1e-3) {
            text.push_str(&format!(
                " A rotation's quaternion has length 1; this one has length {}.",
                crate::format::magnitude(length)
            ));
        }
    }
    text
}

/// A difference in the answer's own unit: degrees for an angle.
fn in_units(question: &Question, x: f64) -> String {
    match question.answer {
        Value::Angle(_) | Value::Angles(_) => format!("{}°", crate::format::magnitude(x.to_degrees())),
        _ => crate::format::magnitude(x),
    }
}

fn hint_or_answer(output: &mut dyn Write, question: &Question, tries: usize) -> std::io::Result<()> {
    if tries >= TRIES {
        return match &question.accept {
            Some(condition) => writeln!(
                output,
                "One answer is {}: any answer for which `{}` holds is right.",
                question.answer.short(),
                condition.text
            ),
            None => writeln!(output, "The answer is {}.", question.answer.short()),
        };
    }
    match &question.hint {
        Some(hint) => writeln!(output, "Hint: {hint}\nTry again."),
        None => writeln!(output, "Try again."),
    }
}

fn mark(text: &str, color: bool) -> String {
    use crossterm::style::Stylize as _;
    if color { text.green().bold().to_string() } else { text.to_owned() }
}

/// A student's answer, read as an expression of the lesson language (constants, axes, units and
/// functions, but none of the lesson's names), or the messages saying why it cannot be read.
fn read_answer(text: &str) -> Result<Value, String> {
    crate::evaluate_answer(text)
        .map_err(|errors| errors.errors.first().map_or_else(|| "it is empty".to_owned(), |e| e.kind.describe().message))
}

/// The score as a grade book reads it: the lesson's file and title, and [`Score`]'s fields.
#[must_use]
pub fn json(file: &str, lesson: &Lesson, score: &Score) -> String {
    #[derive(serde::Serialize)]
    struct Graded<'a> {
        file: &'a str,
        lesson: &'a str,
        #[serde(flatten)]
        score: &'a Score,
        full_marks: bool,
    }
    let graded = Graded { file, lesson: &lesson.title, score, full_marks: score.full_marks() };
    serde_json::to_string(&graded).expect("a score is plain data")
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DQuat, DVec3};

    fn question(answer: Value) -> Question {
        Question { text: "?".into(), answer, tolerance: 0.01, hint: None, line: 1, accept: None }
    }

    #[test]
    fn answers_are_judged_with_a_tolerance_and_up_to_sign() {
        let q = question(Value::Quat(DQuat::from_xyzw(0.5, 0.5, 0.5, 0.5)));
        assert_eq!(judge(&q, Value::Quat(DQuat::from_xyzw(0.5, 0.5, 0.5, 0.501))), Verdict::Right);
        assert_eq!(judge(&q, Value::Quat(DQuat::from_xyzw(-0.5, -0.5, -0.5, -0.5))), Verdict::OtherSign);
        assert!(matches!(judge(&q, Value::Quat(DQuat::IDENTITY)), Verdict::Wrong(_)));
        assert!(matches!(judge(&q, Value::Vector(DVec3::X)), Verdict::WrongKind { .. }));
    }

    #[test]
    fn a_plain_number_for_an_angle_is_degrees() {
        let q = question(Value::Angle(std::f64::consts::FRAC_PI_2));
        assert_eq!(judge(&q, Value::Number(90.0)), Verdict::Right);
    }

    #[test]
    fn an_angle_s_tolerance_is_in_degrees() {
        let mut q = question(Value::Angle(31.5f64.to_radians()));
        q.tolerance = 0.5f64.to_radians();
        assert_eq!(judge(&q, Value::Number(31.8)), Verdict::Right);
        assert!(matches!(judge(&q, Value::Number(20.0)), Verdict::Wrong(by) if (by.to_degrees() - 11.5).abs() < 1e-9));
        assert_eq!(in_units(&q, q.tolerance), "0.5°");
        let angles = question(Value::Angles([0.5, 0.25, -1.0].map(f64::to_radians)));
        assert_eq!(judge(&angles, Value::Vector(glam::DVec3::new(0.5, 0.25, -1.0))), Verdict::Right);
    }

    #[test]
    fn answers_are_read_in_the_lesson_language() {
        assert_eq!(read_answer("(sqrt(2)/2, 0, 0, sqrt(2)/2)").map(|v| v.kind().article()), Ok("a quaternion"));
        assert!(read_answer("(1, 0").unwrap_err().contains("expected"));
    }
}
