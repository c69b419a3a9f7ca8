//! Broken lessons pin the full text of their errors, caret and hint included.

use std::path::Path;

use quatlesson::source::Source;

fn render(path: &Path) -> String {
    let bytes = std::fs::read(path).expect("read the fixture");
    let name = format!("fixtures/errors/{}", path.file_name().unwrap().to_string_lossy());
    match quatlesson::compile(&Source::from_bytes(name, &bytes)) {
        Ok(_) => panic!("{} should not compile", path.display()),
        Err(errors) => errors.render(false),
    }
}

#[test]
fn error_messages() {
    insta::glob!("fixtures/errors/*.lesson", |path| {
        insta::assert_snapshot!(render(path));
    });
}

#[test]
fn an_error_on_line_1_is_at_column_1_like_any_other() {
    let errors = quatlesson::compile(&Source::new("a.lesson", "rotat body global x 90deg\n  rotat body")).unwrap_err();
    let text = errors.render(false);
    assert!(text.contains("--> a.lesson:1:1\n"), "{text}");
    assert!(text.contains("--> a.lesson:2:3\n"), "{text}");
}

#[test]
fn colour_is_only_used_when_asked_for() {
    let errors = quatlesson::compile(&Source::new("a.lesson", "rotat")).unwrap_err();
    assert!(!errors.render(false).contains('\u{1b}'));
    assert!(errors.render(true).contains('\u{1b}'));
}
