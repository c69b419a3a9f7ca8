//! The command line, driven as a user drives it: exit codes, output, files written and not.

use crate::support::{code, folder_with, project, quatlesson, stderr, stdout};

const GOOD: &str = "lesson \"A quarter turn\"\nframe body\nstep \"Turn\"\nrotate body global x 90deg\n\
                    expect body = (sqrt(2)/2, sqrt(2)/2, 0, 0)\n";
const BROKEN: &str = "lesson \"Broken\"\nframe body\nrotate body globl x 90deg\n";

#[test]
fn check_passes_on_the_project_lessons() {
    let output = quatlesson(project(), &["check", "lessons"]);
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    assert!(stdout(&output).contains("ok lessons/"), "{}", stdout(&output));
}

#[test]
fn a_wrong_lesson_exits_1_with_its_errors() {
    let dir = folder_with(&[("broken.lesson", BROKEN)]);
    let output = quatlesson(dir.path(), &["check", "broken.lesson"]);
    assert_eq!(code(&output), 1);
    let text = stderr(&output);
    assert!(text.contains("--> broken.lesson:3:13"), "{text}");
    assert!(text.contains("did you mean `global`?"), "{text}");
}

#[test]
fn a_failed_expect_exits_1() {
    let dir = folder_with(&[("wrong.lesson", &GOOD.replace("sqrt(2)/2, 0, 0)", "0.5, 0, 0)"))]);
    let output = quatlesson(dir.path(), &["check", "wrong.lesson"]);
    assert_eq!(code(&output), 1);
    assert!(stderr(&output).contains("expectation failed"), "{}", stderr(&output));
}

#[test]
fn a_missing_file_or_a_usage_error_exits_2() {
    let dir = folder_with(&[]);
    let output = quatlesson(dir.path(), &["check", "nowhere.lesson"]);
    assert_eq!(code(&output), 2);
    assert!(stderr(&output).contains("cannot read nowhere.lesson"), "{}", stderr(&output));
    assert_eq!(code(&quatlesson(dir.path(), &["frobnicate"])), 2);
    assert_eq!(code(&quatlesson(dir.path(), &["record"])), 2);
}

#[test]
fn values_are_stable_and_start_with_step_0() {
    let first = quatlesson(project(), &["values", "lessons/06-worked-example.lesson"]);
    let second = quatlesson(project(), &["values", "lessons/06-worked-example.lesson"]);
    assert_eq!(code(&first), 0);
    assert_eq!(first.stdout, second.stdout);
    let text = stdout(&first);
    assert!(
        text.contains(
            "step 0: Start\n  frame body (w, x, y, z) = (1.000000000, 0.000000000, 0.000000000, 0.000000000)"
        ),
        "{text}"
    );
    assert!(!text.contains("-0.000000000"), "negative zero is folded: {text}");
}

#[test]
fn values_as_json_have_the_documented_shape() {
    let output = quatlesson(project(), &["values", "--json", "lessons/06-worked-example.lesson"]);
    assert_eq!(code(&output), 0);
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).expect("valid JSON");
    assert_eq!(json["lesson"], "Global X, then the new local Y, then the new local Z");
    assert_eq!(json["file"], "lessons/06-worked-example.lesson");
    let steps = json["steps"].as_array().unwrap();
    assert_eq!(steps[0]["step"], 0);
    let last = steps.last().unwrap();
    for component in ["w", "x", "y", "z"] {
        assert!((last["frames"]["body"][component].as_f64().unwrap() - 0.5).abs() < 1e-15);
    }
    assert_eq!(last["vectors"]["z_world"]["x"].as_f64().unwrap(), 1.0);
    assert!(last["vectors"]["z_world"]["y"].as_f64().unwrap().abs() < 1e-15);
}

#[test]
fn list_shows_titles_and_step_counts() {
    let output = quatlesson(project(), &["list", "lessons"]);
    assert_eq!(code(&output), 0);
    let text = stdout(&output);
    assert!(text.contains("06-worked-example.lesson"), "{text}");
    assert!(text.contains("7 steps  Global X, then the new local Y, then the new local Z"), "{text}");
}

#[test]
fn record_writes_one_recording_per_lesson_into_the_folder() {
    let dir = folder_with(&[("a.lesson", GOOD), ("b.lesson", GOOD)]);
    let output = quatlesson(dir.path(), &["record", "."]);
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    assert!(dir.path().join("recordings/a.rrd").is_file());
    assert!(dir.path().join("recordings/b.rrd").is_file());
    let output = quatlesson(dir.path(), &["record", "a.lesson", "--out-dir", "out"]);
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    assert!(dir.path().join("out/a.rrd").is_file());
    let output = quatlesson(dir.path(), &["record", "a.lesson", "b.lesson", "-o", "one.rrd"]);
    assert_eq!(code(&output), 2, "-o names one file");
}

#[test]
fn a_failed_run_leaves_the_earlier_recording_untouched_and_nothing_half_written() {
    let dir = folder_with(&[("turn.lesson", GOOD)]);
    assert_eq!(code(&quatlesson(dir.path(), &["record", "turn.lesson", "-o", "turn.rrd"])), 0);
    let before = std::fs::read(dir.path().join("turn.rrd")).unwrap();

    std::fs::write(dir.path().join("turn.lesson"), BROKEN).unwrap();
    assert_eq!(code(&quatlesson(dir.path(), &["record", "turn.lesson", "-o", "turn.rrd"])), 1);
    assert_eq!(std::fs::read(dir.path().join("turn.rrd")).unwrap(), before);
    let names: Vec<String> =
        std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    let mut names = names;
    names.sort();
    assert_eq!(names, ["turn.lesson", "turn.rrd"]);
}

#[test]
fn an_unwritable_destination_exits_2_naming_the_path() {
    let dir = folder_with(&[("turn.lesson", GOOD)]);
    let output = quatlesson(dir.path(), &["record", "turn.lesson", "-o", "missing/folder/turn.rrd"]);
    assert_eq!(code(&output), 2);
    assert!(stderr(&output).contains("missing/folder/turn.rrd"), "{}", stderr(&output));
}

/// Runs the binary with its standard output a pipe whose reader has gone, as
/// `quatlesson … | head -n 1` leaves it.
fn with_closed_stdout(dir: &std::path::Path, args: &[&str], input: &str) -> std::process::Output {
    use std::io::Write as _;
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .stdin(std::process::Stdio::piped())
        .stdout(writer)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let _ = child.stdin.take().unwrap().write_all(input.as_bytes());
    child.wait_with_output().unwrap()
}

#[test]
fn a_closed_stdout_ends_every_command_quietly() {
    let dir = folder_with(&[("turn.lesson", GOOD)]);
    let lessons = project().join("lessons");
    let lessons = lessons.to_str().unwrap();
    let worked = format!("{lessons}/06-worked-example.lesson");
    let commands: [(&[&str], &str); 10] = [
        (&["list", lessons], ""),
        (&["check", lessons], ""),
        (&["values", &worked], ""),
        (&["values", "--json", &worked], ""),
        (&["snapshot", lessons], ""),
        (&["snapshot", "--update", "turn.lesson"], ""),
        (&["record", "turn.lesson", "-o", "turn.rrd"], ""),
        (&["play", &worked], ""),
        (&["quiz", &worked], "(0, 0, 1)\n(0.5, 0.5, 0.5, 0.5)\n(1, 0, 0)\n"),
        (&["--help"], ""),
    ];
    for (args, input) in commands {
        let output = with_closed_stdout(dir.path(), args, input);
        assert_eq!(code(&output), 0, "{args:?}: {}", stderr(&output));
        assert_eq!(stderr(&output), "", "{args:?}");
    }
    assert!(dir.path().join("turn.rrd").is_file(), "the recording is written before its line is printed");
}

#[test]
fn counts_are_singular_or_plural_as_they_need() {
    let one = "frame body at (4, 4, 0)\nstep \"Turn\"\nrotate body global x 90deg\nexpect body = q(x, 90deg)\n";
    let dir = folder_with(&[("one.lesson", one)]);
    let output = quatlesson(dir.path(), &["check", "one.lesson"]);
    assert_eq!(stdout(&output), "ok one.lesson: 1 step, 1 check holds\n");
    let output = quatlesson(dir.path(), &["list", "."]);
    assert_eq!(stdout(&output), format!("{:<36}   1 step   one\n", "one.lesson"));
}

#[test]
fn two_lessons_of_one_name_are_not_recorded_into_one_file() {
    let dir = folder_with(&[("turn.lesson", "frame b\nstep \"a\"\nrotate b global x 90deg\n")]);
    std::fs::create_dir(dir.path().join("other")).unwrap();
    std::fs::write(dir.path().join("other/turn.lesson"), "frame c\n").unwrap();
    let output = quatlesson(dir.path(), &["record", "turn.lesson", "other/turn.lesson", "--out-dir", "out"]);
    assert_eq!(code(&output), 2, "{}", stderr(&output));
    assert!(
        stderr(&output).contains("turn.lesson and other/turn.lesson would both be recorded to out/turn.rrd"),
        "{}",
        stderr(&output)
    );
    assert!(!dir.path().join("out/turn.rrd").exists(), "nothing was recorded");
}

#[test]
fn several_lessons_recorded_at_once_are_reported_in_the_order_given() {
    let lessons: Vec<(String, String)> = (0..12)
        .map(|n| (format!("l{n:02}.lesson"), format!("frame b\nstep \"s\"\nrotate b global z {n}0deg\n")))
        .collect();
    let named: Vec<(&str, &str)> = lessons.iter().map(|(n, t)| (n.as_str(), t.as_str())).collect();
    let dir = folder_with(&named);
    // Given out of name order, on purpose.
    let mut args = vec!["record", "--out-dir", "out"];
    let order: Vec<&str> = named.iter().rev().map(|(n, _)| *n).collect();
    args.extend(&order);
    let output = quatlesson(dir.path(), &args);
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    let reported: Vec<String> =
        stdout(&output).lines().map(|l| l.split_whitespace().nth(1).unwrap_or_default().to_owned()).collect();
    assert_eq!(reported, order);
}

#[test]
fn check_warns_like_a_compiler_and_deny_warnings_fails() {
    let dir = folder_with(&[("seen.lesson", "frame a at (3, 0, 0)\nframe b = q(z, 40deg) at (3, 0, 0)\n")]);
    let output = quatlesson(dir.path(), &["check", "seen.lesson"]);
    assert_eq!(code(&output), 0, "a warning is not an error");
    assert_eq!(stdout(&output), "ok seen.lesson: 0 steps, 0 checks hold, 1 warning\n");
    let text = stderr(&output);
    assert!(text.starts_with("warning: frames `b` and `a` are drawn at one place, turned differently"), "{text}");
    assert!(text.contains("--> seen.lesson:2:1"), "file, line and column: {text}");
    assert!(
        text.contains(
            "help: place one elsewhere with `at (x, y, z)`; if it is meant, end the statement with `overlapping`"
        ),
        "{text}"
    );
    assert_eq!(code(&quatlesson(dir.path(), &["check", "--deny-warnings", "seen.lesson"])), 1);
    // Said to be meant: silent.
    std::fs::write(
        dir.path().join("seen.lesson"),
        "frame a at (3, 0, 0)\nframe b = q(z, 40deg) at (3, 0, 0) overlapping\n",
    )
    .unwrap();
    let output = quatlesson(dir.path(), &["check", "--deny-warnings", "seen.lesson"]);
    assert_eq!((code(&output), stderr(&output).as_str()), (0, ""));
}

#[test]
fn the_lessons_use_only_characters_the_viewer_draws_and_no_raw_tex() {
    // Rendered together on one page of the web viewer 0.36.3 and looked at: every one is drawn.
    const DRAWN: &str = "°±²³·¹½×âûαβγθπφψω–—…′″⁻₀₁₂₃←→−√≈≠✔\u{307}";
    for entry in std::fs::read_dir(project().join("lessons")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "lesson") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        for c in text.chars().filter(|c| !c.is_ascii()) {
            assert!(DRAWN.contains(c), "{}: {c:?} (U+{:04X}) has not been seen drawn", path.display(), u32::from(c));
        }
        for tex in ["^{", "_{", "\\frac", "\\cdot", "\\theta"] {
            assert!(!text.contains(tex), "{}: raw TeX {tex}", path.display());
        }
    }
}

#[test]
fn help_prints_a_command_a_statement_or_a_function_from_the_language_s_own_tables() {
    use quatlesson::cli::help::help;
    // Every statement's every form and every function's, as the tables that make the language
    // hold them: what help says cannot drift from what the parser reads.
    for syntax in quatlesson::statements::SYNTAXES {
        let out = help(Some(syntax.keyword)).unwrap();
        for form in syntax.forms {
            assert!(out.contains(form), "help {} does not show {form}", syntax.keyword);
        }
        assert!(out.contains(syntax.summary));
    }
    for function in quatlesson::eval::functions::FUNCTIONS {
        let out = help(Some(function.name)).unwrap();
        assert!(function.forms.iter().all(|form| out.contains(form)), "{}", function.name);
    }
    // `slerp` is both, and says so.
    let slerp = help(Some("slerp")).unwrap();
    assert!(slerp.contains("statement `slerp`") && slerp.contains("function `slerp`"), "{slerp}");
    assert!(help(Some("statements")).unwrap().contains("integrate"));
    // Through the command line: a command's help is clap's, with the program's name in its usage;
    // a typo is refused, with the nearest word.
    let dir = folder_with(&[]);
    let quiz = stdout(&quatlesson(dir.path(), &["help", "quiz"]));
    assert!(quiz.contains("Usage: quatlesson quiz"), "{quiz}");
    let typo = quatlesson(dir.path(), &["help", "rotat"]);
    assert_eq!(code(&typo), 2);
    assert!(stderr(&typo).contains("did you mean `rotate`?"), "{}", stderr(&typo));
}
