//! Every lesson's values against the snapshot kept beside it, by the same `snapshot` command
//! that course maintainers run on their own lessons.

use crate::support::{code, folder_with, project, quatlesson, stdout};

#[test]
fn every_lesson_matches_its_snapshot() {
    let output = quatlesson(project(), &["snapshot", "lessons"]);
    assert_eq!(code(&output), 0, "{}{}", stdout(&output), crate::support::stderr(&output));
}

const LESSON: &str = "lesson \"Turn\"\nframe body\nstep \"Quarter turn\"\nrotate body global x 90deg\n";

#[test]
fn a_changed_value_is_shown_with_its_step_name_old_and_new() {
    let dir = folder_with(&[("turn.lesson", LESSON)]);
    assert_eq!(code(&quatlesson(dir.path(), &["snapshot", "--update", "turn.lesson"])), 0);
    assert!(dir.path().join("turn.values").is_file());
    assert_eq!(code(&quatlesson(dir.path(), &["snapshot", "turn.lesson"])), 0);

    std::fs::write(dir.path().join("turn.lesson"), LESSON.replace("90deg", "45deg")).unwrap();
    let output = quatlesson(dir.path(), &["snapshot", "."]);
    assert_eq!(code(&output), 1);
    let text = stdout(&output);
    assert!(text.contains("step 1: Quarter turn, frame body (w, x, y, z):"), "{text}");
    assert!(text.contains("old (0.707106781, 0.707106781, 0.000000000, 0.000000000)"), "{text}");
    assert!(text.contains("new (0.923879533, 0.382683432, 0.000000000, 0.000000000)"), "{text}");
}

#[test]
fn a_missing_snapshot_fails() {
    let dir = folder_with(&[("turn.lesson", LESSON)]);
    let output = quatlesson(dir.path(), &["snapshot", "turn.lesson"]);
    assert_eq!(code(&output), 1);
    assert!(stdout(&output).contains("no snapshot"), "{}", stdout(&output));
}
