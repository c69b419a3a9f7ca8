//! The language's reference, `lessons/README.md`, is kept with the tables the parser and the
//! evaluator are made from: every statement's every form and every function is documented
//! there, so a form or a function added without its docs fails here.

use quatlesson::eval::functions::FUNCTIONS;
use quatlesson::statements::SYNTAXES;
use quatlesson::syntax::form::{self, Item};

fn reference() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/lessons/README.md")).unwrap()
}

/// The words a form is written with, its options' included: `rotate`, `by`, `right`, `frames`.
fn words(items: &[Item], out: &mut Vec<&'static str>) {
    for item in items {
        match item {
            Item::Words(words) => out.extend(words),
            Item::Optional(inner) => self::words(inner, out),
            Item::Symbol(_) | Item::Slot(..) => {}
        }
    }
}

#[test]
fn every_form_of_every_statement_has_a_heading_with_all_its_words() {
    let reference = reference();
    let headings: Vec<&str> = reference.lines().filter(|line| line.starts_with("### `")).collect();
    let mut missing = Vec::new();
    for syntax in SYNTAXES {
        for written in syntax.forms {
            let mut wanted = Vec::new();
            words(&form::read(written), &mut wanted);
            // A heading may show several forms, as `view top|front|side …`, `view from …` does.
            let documented = headings.iter().any(|heading| {
                let heading_words: Vec<&str> =
                    heading.split(|c: char| !(c.is_alphanumeric() || c == '_')).filter(|w| !w.is_empty()).collect();
                let names_it = heading_words.first() == Some(&syntax.keyword)
                    || heading.contains(&format!("`{}`", syntax.keyword));
                names_it && wanted.iter().all(|w| heading_words.contains(w))
            });
            if !documented {
                missing.push(*written);
            }
        }
    }
    assert!(
        missing.is_empty(),
        "forms with no heading in lessons/README.md that has all their words:\n{}",
        missing.join("\n")
    );
}

#[test]
fn every_function_is_in_the_reference() {
    let reference = reference();
    let missing: Vec<&str> = FUNCTIONS
        .iter()
        .map(|f| f.name)
        .filter(|name| !reference.contains(&format!("`{name}(")) && !reference.contains(&format!("`{name}`")))
        .collect();
    assert!(missing.is_empty(), "functions lessons/README.md does not show: {missing:?}");
}

#[test]
fn the_example_of_define_runs_and_its_checks_hold() {
    let reference = reference();
    let section = &reference[reference.find("### `define").expect("a heading for `define`")..];
    let block = section.split("```").nth(1).expect("an example after the heading");
    let lesson = quatlesson::compile(&quatlesson::source::Source::new("define.lesson", block))
        .unwrap_or_else(|errors| panic!("{}", errors.render(false)));
    assert_eq!(lesson.steps.iter().map(|step| step.checks.len()).sum::<usize>(), 2);
}

#[test]
fn the_example_of_poses_and_their_4x4_matrices_runs_and_its_checks_hold() {
    let reference = reference();
    let table = reference.find("| `matrix4(pose)`, `matrix4(q)` |").expect("matrix4 in the reference of poses");
    let block = reference[table..].split("```").nth(1).expect("an example after the table");
    // The chain of frames the example names, as the section before it builds one.
    let text = format!(
        "frame shoulder = q(z, 30deg) at (0, 0, 1)\nframe elbow in shoulder = q(y, 45deg) at (1, 0, 0)\n\
         frame tool in elbow = q(x, 60deg) at (0.8, 0, 0)\nstep \"chain\"\n{block}"
    );
    let lesson = quatlesson::compile(&quatlesson::source::Source::new("poses.lesson", &text))
        .unwrap_or_else(|errors| panic!("{}", errors.render(false)));
    assert_eq!(lesson.check_count(), 6);
}

#[test]
fn the_example_of_accept_runs_and_quiz_grades_by_its_conditions() {
    let reference = reference();
    let section = &reference[reference.find("#### `accept CONDITION`").expect("a heading for `accept`")..];
    let block = section.split("```").nth(1).expect("an example after the heading");
    let lesson = quatlesson::compile(&quatlesson::source::Source::new("accept.lesson", block))
        .unwrap_or_else(|errors| panic!("{}", errors.render(false)));
    // Right answers other than the lesson's own, each after a wrong one.
    let answers = "(0, 1, 0, 0)\n(0, 0, 1, 0)\n(1, 1, 0)\n(0, 0, -2)\n(0.5, 0.866, 0, 0)\n(0.9239, 0.3827, 0, 0)\n";
    let mut out = Vec::new();
    let score = quatlesson::interactive::quiz::run(
        &lesson,
        &mut answers.as_bytes(),
        &mut out,
        quatlesson::interactive::quiz::Style { color: false, echo: true },
    )
    .unwrap();
    let out = String::from_utf8(out).unwrap();
    assert_eq!((score.right, score.first_try), (3, 0), "{out}");
    assert!(
        out.contains(
            "Not quite: with your answer, `rotate(answer, a)` is (1, 0, 0) and `-a` is (−1, 0, 0): they differ by 2 \
             in a component, and must agree within 0.01."
        ),
        "{out}"
    );
    assert!(
        out.contains("Right. With your answer, `rotate(answer, a) = -a` holds. The lesson's own answer is k."),
        "{out}"
    );
    // A literal side is not said twice; of comparisons joined by `and`, the first that fails.
    assert!(
        out.contains("with your answer, `angle(answer)` is 119.998544°, so `angle(answer) < 60deg` does not hold"),
        "{out}"
    );
}
