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

/// A lesson beside its data: its name is its path, so that `data … from FILE` finds FILE.
fn render_beside_data(path: &Path) -> String {
    let relative = path.strip_prefix(env!("CARGO_MANIFEST_DIR")).unwrap_or(path);
    let bytes = std::fs::read(path).expect("read the fixture");
    match quatlesson::compile(&Source::from_bytes(relative.to_string_lossy().into_owned(), &bytes)) {
        Ok(_) => panic!("{} should not compile", path.display()),
        Err(errors) => errors.render(false),
    }
}

#[test]
fn bad_data_is_refused_with_the_file_s_line_and_column() {
    insta::glob!("fixtures/data/*.lesson", |path| {
        insta::assert_snapshot!(render_beside_data(path));
    });
}

/// The values of a lesson read beside the data fixtures, or its errors.
fn compiled_beside_data(text: &str) -> Result<quatlesson::model::Lesson, String> {
    let name = "tests/fixtures/data/generated.lesson";
    quatlesson::compile(&Source::new(name, text)).map_err(|errors| errors.render(false))
}

#[test]
fn a_spreadsheet_s_bom_crlf_semicolons_and_quotes_read_as_the_plain_file() {
    let read = |file: &str| {
        let lesson = compiled_beside_data(&format!(
            "data imu from \"{file}\" with time = column 1 in s, gyro = columns 2 to 4 in deg/s, accel = columns 5 to 7 in g\n\
             let first = sample(imu.gyro, 1)\nlet last = sample(imu.accel, 4)\nlet t = sample(imu.time, 4)\n"
        ))
        .unwrap_or_else(|e| panic!("{file}: {e}"));
        quatlesson::output::values::text(&lesson)
    };
    let plain = read("good.csv");
    assert!(plain.contains("let imu_rows = 4"), "{plain}");
    assert_eq!(read("spreadsheet.csv"), plain);
    assert_eq!(read("quoted.csv"), plain);
}

#[test]
fn a_table_over_the_limit_or_behind_a_link_out_of_the_folder_is_refused_unread() {
    let dir = tempfile::tempdir().unwrap();
    let big = dir.path().join("big.csv");
    std::fs::File::create(&big).unwrap().set_len(quatlesson::limits::MAX_DATA_BYTES + 1).unwrap();
    let secret = tempfile::tempdir().unwrap();
    std::fs::write(secret.path().join("id_ed25519"), "-----BEGIN OPENSSH PRIVATE KEY-----\n").unwrap();
    #[cfg(unix)]
    std::os::unix::fs::symlink(secret.path().join("id_ed25519"), dir.path().join("key.csv")).unwrap();
    let lesson = dir.path().join("l.lesson");
    let compile = |file: &str| {
        let text = format!("data imu from \"{file}\" with time = column 1 in s\n");
        quatlesson::compile(&Source::new(lesson.to_string_lossy().into_owned(), &text)).unwrap_err().render(false)
    };
    let too_large = compile("big.csv");
    assert!(too_large.contains("has more than 268435456 bytes"), "{too_large}");
    #[cfg(unix)]
    {
        // A pipe in the folder is refused at once, not waited on.
        let fifo = std::ffi::CString::new(dir.path().join("pipe.csv").to_string_lossy().into_owned()).unwrap();
        // SAFETY: a valid C string; mkfifo only creates the file.
        assert_eq!(unsafe { libc::mkfifo(fifo.as_ptr(), 0o600) }, 0);
        let piped = compile("pipe.csv");
        assert!(piped.contains("not a regular file"), "{piped}");
        let linked = compile("key.csv");
        assert!(linked.contains("is outside the lesson's folder"), "{linked}");
        assert!(!linked.contains("OPENSSH"), "{linked}");
    }
}
