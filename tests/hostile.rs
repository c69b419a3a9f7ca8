//! Broken and hostile lessons, and hostile output paths: a clear error and the right exit code,
//! never a panic (101), a hang or a stack overflow; nothing lost, nothing half-written.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

use crate::support::{code, folder_with, quatlesson, stderr, stdout};

/// Checks `text` as a lesson file and returns the run's output.
fn check(text: &[u8]) -> std::process::Output {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("hostile.lesson"), text).unwrap();
    quatlesson(dir.path(), &["check", "hostile.lesson"])
}

/// Asserts a clean rejection: exit 1, the file's location in the message, and `expected` in it.
fn rejected(text: &[u8], location: &str, expected: &str) {
    let output = check(text);
    let message = stderr(&output);
    assert_eq!(code(&output), 1, "{message}");
    assert!(message.contains(&format!("--> hostile.lesson:{location}")), "no {location} in\n{message}");
    assert!(message.contains(expected), "no {expected:?} in\n{message}");
}

#[test]
fn deeply_nested_expressions() {
    let deep = format!("frame body\nvector v = ({}1{}, 0, 0)\n", "(".repeat(100_000), ")".repeat(100_000));
    rejected(deep.as_bytes(), "2:", "nested more than 64 levels deep");
    let minus = format!("vector v = ({}1, 0, 0)\n", "-".repeat(100_000));
    rejected(minus.as_bytes(), "1:", "nested more than 64 levels deep");
}

#[test]
fn a_line_of_a_megabyte() {
    let line = format!("frame body\nrotate body global x 90deg {}\n", "$".repeat(1 << 20));
    rejected(line.as_bytes(), "2:28", "unexpected character `$`");
    // One error for the run of them, and the message is not a megabyte long.
    assert!(stderr(&check(line.as_bytes())).len() < 2_000);
    let say = format!("say \"{}\"\n", "word ".repeat(200_000));
    assert_eq!(code(&check(say.as_bytes())), 0);
}

#[test]
fn a_file_of_a_hundred_thousand_lines() {
    // Good lines: a long lesson, quickly evaluated.
    let good: String = "frame body\nstep \"many\"\n".to_owned() + &"rotate body global x 1deg\n".repeat(100_000);
    let output = check(good.as_bytes());
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    // Bad lines: the first hundred errors, then a stop.
    let bad = "rotat body global x 1deg\n".repeat(100_000);
    let output = check(bad.as_bytes());
    assert_eq!(code(&output), 1);
    let message = stderr(&output);
    assert!(message.contains("--> hostile.lesson:1:1") && message.contains("--> hostile.lesson:100:1"), "{message}");
    assert!(!message.contains("--> hostile.lesson:101:1"), "at most 100 errors are shown");
    assert!(message.contains("hostile.lesson: 100 errors; stopped reading there"), "{message}");
}

#[test]
fn bytes_that_are_not_text() {
    rejected(b"frame body\nvector v = (0, 1, \xff)\n", "2:19", "this byte is not UTF-8 text");
    rejected(b"frame body\0\n", "1:11", "NUL byte (U+0000)");
}

#[test]
fn axes_without_a_direction_and_angles_out_of_range() {
    rejected(b"frame body\nrotate body global (0, 0, 0) 90deg\n", "2:20", "has no direction");
    rejected(b"frame body\nrotate body global (0/0, 0, 0) 90deg\n", "2:21", "NaN, not a finite number");
    rejected(b"frame body\nrotate body global x 1e308deg\n", "2:22", "an angle may be at most 360000°");
    rejected(b"frame body\nrotate body global x 1e999deg\n", "2:22", "inf, not a finite number");
}

#[test]
fn names_unknown_or_twice() {
    rejected(b"frame body\nrotate boyd global x 90deg\n", "2:8", "did you mean `body`?");
    rejected(b"frame body\nvector body = (1, 0, 0)\n", "2:8", "`body` is already defined");
}

#[test]
fn motions_of_no_frames_or_too_many() {
    rejected(b"frame a\nframe b\nslerp a to b frames 0\n", "3:21", "a whole number from 1 to 1999999, found 0");
    rejected(b"frame a\nrotate a global x 90deg frames 1e12\n", "2:32", "found 1000000000000");
    let many = "frame a\n".to_owned() + &"rotate a global x 1deg frames 900000\n".repeat(3);
    rejected(many.as_bytes(), "4:", "more than 2000000 animation frames");
    // A drift sampled at every one of ten million steps asks for too many frames: refused
    // before the ten million steps are computed.
    rejected(b"drift d about x by 1deg steps 10000000 every 1\n", "1:7", "more than 2000000 animation frames");
}

#[test]
fn too_many_steps_or_names() {
    let steps = "step \"s\"\n".repeat(2_001);
    rejected(steps.as_bytes(), "2001:6", "a lesson may have at most 2000 steps");
    let names: String = (0..1_001).map(|i| format!("let v{i} = 1\n")).collect();
    rejected(
        names.as_bytes(),
        "1001:5",
        "a lesson may have at most 1000 frames, vectors, values, symbols, tables and functions",
    );
}

#[test]
fn an_expansion_too_large_to_write() {
    let symbols: String = (0..12).map(|i| format!("symbol s{i} = 1\n")).collect();
    let factors: String = (0..12).map(|i| format!("(1 + s{i} i + s{i} j + s{i} k)")).collect();
    rejected(format!("{symbols}expand {factors}\n").as_bytes(), "13:", "this expansion has more than 400 terms");
}

#[test]
fn a_lesson_file_too_large_to_read() {
    let dir = tempfile::tempdir().unwrap();
    let file = std::fs::File::create(dir.path().join("huge.lesson")).unwrap();
    file.set_len(17 << 20).unwrap();
    let output = quatlesson(dir.path(), &["check", "huge.lesson"]);
    assert_eq!(code(&output), 2);
    assert!(stderr(&output).contains("a lesson may have at most 16777216 (16 MiB)"), "{}", stderr(&output));
}

#[test]
fn windows_line_endings_and_a_byte_order_mark_read_as_meant() {
    let unix = "lesson \"Turn\"\nframe body\nstep \"Turn\"\nrotate body global x 90deg\nexpect body = q(x, 90deg)\n";
    let windows = format!("\u{feff}{}", unix.replace('\n', "\r\n"));
    let dir = folder_with(&[("unix.lesson", unix), ("windows.lesson", &windows)]);
    let a = quatlesson(dir.path(), &["values", "unix.lesson"]);
    let b = quatlesson(dir.path(), &["values", "windows.lesson"]);
    assert_eq!(code(&b), 0, "{}", stderr(&b));
    assert_eq!(a.stdout, b.stdout);
    // And an error in such a file is at the column the teacher sees.
    let broken = "\u{feff}frame body\r\nrotate body globl x 90deg\r\n";
    let output = check(broken.as_bytes());
    assert!(stderr(&output).contains("--> hostile.lesson:2:13"), "{}", stderr(&output));
}

// --- Output paths ---

const GOOD: &str = "lesson \"Turn\"\nframe body\nstep \"Turn\"\nrotate body global x 90deg\n";

#[test]
fn a_recording_lands_in_the_chosen_folder_whatever_the_lesson_is_called() {
    let dir = tempfile::tempdir().unwrap();
    let lessons = dir.path().join("in");
    std::fs::create_dir(&lessons).unwrap();
    for name in ["..lesson", "...lesson", "a b.lesson"] {
        std::fs::write(lessons.join(name), GOOD).unwrap();
    }
    std::fs::create_dir(dir.path().join("out")).unwrap();
    for name in ["..lesson", "...lesson", "a b.lesson"] {
        let output = quatlesson(dir.path(), &["record", &format!("in/{name}"), "--out-dir", "out"]);
        assert_eq!(code(&output), 0, "{name}: {}", stderr(&output));
    }
    let mut written: Vec<String> = std::fs::read_dir(dir.path().join("out"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    written.sort();
    assert_eq!(written, ["a b.rrd", "lesson.rrd"]);
    let outside: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(outside.len(), 2, "nothing beside `in` and `out`: {outside:?}");
}

/// A folder the tests cannot write in: one without write permission, or, for root (whom
/// permissions do not stop), a read-only tmpfs mounted for the test.
struct ReadOnly {
    dir: tempfile::TempDir,
    mounted: bool,
}

impl ReadOnly {
    fn new() -> Self {
        let dir = tempfile::tempdir().unwrap();
        if !crate::support::is_root() {
            std::fs::set_permissions(dir.path(), std::os::unix::fs::PermissionsExt::from_mode(0o555)).unwrap();
            return Self { dir, mounted: false };
        }
        let status = Command::new("mount").args(["-t", "tmpfs", "-o", "ro,size=1m", "tmpfs"]).arg(dir.path()).status();
        assert!(
            status.is_ok_and(|s| s.success()),
            "as root, this test mounts a read-only tmpfs, since permissions do not stop root; mounting at {} failed",
            dir.path().display()
        );
        Self { dir, mounted: true }
    }

    fn path(&self) -> &Path {
        self.dir.path()
    }
}

impl Drop for ReadOnly {
    fn drop(&mut self) {
        if self.mounted {
            let _ = Command::new("umount").arg(self.dir.path()).status();
        } else {
            let _ = std::fs::set_permissions(self.dir.path(), std::os::unix::fs::PermissionsExt::from_mode(0o755));
        }
    }
}

#[test]
fn an_unwritable_folder_exits_2_naming_the_path() {
    let read_only = ReadOnly::new();
    let dir = folder_with(&[("turn.lesson", GOOD)]);
    let target = read_only.path().join("turn.rrd");
    let output = quatlesson(dir.path(), &["record", "turn.lesson", "-o", target.to_str().unwrap()]);
    assert_eq!(code(&output), 2);
    let message = stderr(&output);
    assert!(message.contains(read_only.path().to_str().unwrap()), "{message}");
    assert!(!message.contains(".turn.rrd."), "the temporary file is not the user's business: {message}");
    assert!(message.contains("(os error"), "the system's reason: {message}");
    // A file where the folder should be, likewise.
    std::fs::write(dir.path().join("blocked"), "").unwrap();
    let output = quatlesson(dir.path(), &["record", "turn.lesson", "--out-dir", "blocked/out"]);
    assert_eq!(code(&output), 2);
    assert!(stderr(&output).contains("blocked/out"), "{}", stderr(&output));
}

#[test]
fn a_missing_folder_is_named_with_what_to_do() {
    let dir = folder_with(&[("turn.lesson", GOOD)]);
    let output = quatlesson(dir.path(), &["record", "turn.lesson", "-o", "missing/dir/x.rrd"]);
    assert_eq!(code(&output), 2);
    assert_eq!(
        stderr(&output),
        "error: cannot record turn.lesson: cannot write missing/dir/x.rrd: the folder missing/dir does not exist; \
         create it first (`mkdir -p missing/dir`)\n"
    );
}

#[test]
fn a_full_disk_exits_2_and_leaves_the_earlier_recording_untouched() {
    let small = folder_with(&[("turn.lesson", GOOD), ("long.lesson", &GOOD.replace("90deg", "3600deg frames 40000"))]);
    let limit = 256 << 10;
    let output =
        crate::support::quatlesson_with_file_limit(small.path(), &["record", "turn.lesson", "-o", "turn.rrd"], limit);
    assert_eq!(code(&output), 0, "a small recording fits: {}", stderr(&output));
    let before = std::fs::read(small.path().join("turn.rrd")).unwrap();
    let output =
        crate::support::quatlesson_with_file_limit(small.path(), &["record", "long.lesson", "-o", "turn.rrd"], limit);
    assert_eq!(code(&output), 2, "{}", stdout(&output));
    assert!(stderr(&output).contains("cannot write turn.rrd: File too large"), "{}", stderr(&output));
    assert_eq!(std::fs::read(small.path().join("turn.rrd")).unwrap(), before);
    let mut names: Vec<String> = std::fs::read_dir(small.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["long.lesson", "turn.lesson", "turn.rrd"], "no temporary file is left");
}

#[test]
fn ctrl_c_during_record_leaves_no_partial_file_and_the_earlier_recording_untouched() {
    // 0.18° a frame: every one of the two million frames is a row, seconds of work.
    let frames =
        "frame body\nvector v = (1, 0, 0)\nstep \"long\"\nrotate body global (1, 2, 3) 360000deg frames 1999000\n";
    let dir = folder_with(&[("long.lesson", frames), ("turn.lesson", GOOD)]);
    assert_eq!(code(&quatlesson(dir.path(), &["record", "turn.lesson", "-o", "out.rrd"])), 0);
    let before = std::fs::read(dir.path().join("out.rrd")).unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(["record", "long.lesson", "-o", "out.rrd"])
        .current_dir(dir.path())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Ready when the recording has begun: its temporary file stands beside the target.
    let started = std::time::Instant::now();
    let begun = || std::fs::read_dir(dir.path()).unwrap().count() > 3;
    while !begun() {
        assert!(started.elapsed() < Duration::from_secs(120), "the recording never began");
        std::thread::sleep(Duration::from_millis(5));
    }
    let status = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(status.success());
    let output = child.wait_with_output().unwrap();
    assert_eq!(code(&output), 130, "{}", stderr(&output));
    assert_eq!(std::fs::read(dir.path().join("out.rrd")).unwrap(), before);
    let mut names: Vec<String> =
        std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    assert_eq!(names, ["long.lesson", "out.rrd", "turn.lesson"]);
}

// --- Reproducible ---

#[test]
fn two_runs_give_identical_values_and_recordings() {
    let project = crate::support::project();
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.rrd"), dir.path().join("b.rrd"));
    for path in [&a, &b] {
        let output =
            quatlesson(project, &["record", "lessons/11-slerp-and-what-it-beats.lesson", "-o", path.to_str().unwrap()]);
        assert_eq!(code(&output), 0, "{}", stderr(&output));
    }
    crate::recording::assert_same_recording(&a, &b);
    let first = quatlesson(project, &["values", "--json", "lessons/11-slerp-and-what-it-beats.lesson"]);
    let second = quatlesson(project, &["values", "--json", "lessons/11-slerp-and-what-it-beats.lesson"]);
    assert_eq!(first.stdout, second.stdout);
}

#[test]
#[ignore = "needs the official Rerun CLI (pip install rerun-sdk==0.36.3); .ci/run installs it"]
fn the_official_rerun_cli_finds_two_runs_equal() {
    let project = crate::support::project();
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.rrd"), dir.path().join("b.rrd"));
    for path in [&a, &b] {
        let output =
            quatlesson(project, &["record", "lessons/11-slerp-and-what-it-beats.lesson", "-o", path.to_str().unwrap()]);
        assert_eq!(code(&output), 0, "{}", stderr(&output));
    }
    let compare = Command::new(crate::support::rerun_cli()).args(["rrd", "compare"]).args([&a, &b]).output().unwrap();
    assert!(compare.status.success(), "{}", String::from_utf8_lossy(&compare.stderr));
}

// --- Shapes: long and flat is as hostile as deep ---

/// A chain of 200 000 terms, `first op term op term …`, in a file of a few hundred kilobytes.
fn chain(term: &str, op: &str) -> String {
    vec![term; 200_000].join(op)
}

#[test]
fn flat_chains_of_any_length_evaluate_without_overflowing_the_stack() {
    for (text, expected) in [
        (chain("1", "+"), "200000"),
        (chain("1", "*"), "1"),
        (chain("1", "-"), "-199998"),
        (chain("i", " "), "1"),
        (chain("1", " "), "1"),
    ] {
        let lesson = format!("let a = {text}\nexpect a = {expected}\nsay \"{{{{ {text} }}}}\"\n");
        let output = check(lesson.as_bytes());
        assert_eq!(code(&output), 0, "{}", &stderr(&output)[..stderr(&output).len().min(2_000)]);
    }
    // 2 2 2 … is 2^200000: too large, and said so.
    rejected(format!("let a = {}\n", chain("2", " ")).as_bytes(), "1:9", "not a finite number");
}

#[test]
fn a_condition_on_an_answer_of_any_length_is_bounded_whatever_its_shape() {
    let ask = |condition: &str| format!("ask \"Q\" answer 1 accept {condition}\n");
    // Flat: 200 000 operations on `answer`, on one side or the other.
    rejected(
        ask(&format!("{} = 200000", chain("answer", "+"))).as_bytes(),
        "1:",
        "more than 256 operations on `answer`",
    );
    rejected(ask(&format!("1 = {}", chain("answer", "*"))).as_bytes(), "1:", "more than 256 operations on `answer`");
    // Flat in comparisons: 200 000 joined by `and`.
    rejected(ask(&chain("answer = 1", " and ")).as_bytes(), "1:", "more than 256 operations on `answer`");
    // Flat, with `answer` once: the rest is worked out where the `ask` stands.
    let output = check(ask(&format!("answer + ({}) = 200001", chain("1", "+"))).as_bytes());
    assert_eq!(code(&output), 0, "{}", &stderr(&output)[..stderr(&output).len().min(2_000)]);
    // Deep, through every way a term nests.
    for (open, close) in [("(", ")"), ("-(", ")"), ("norm(", ")"), ("dot(", ", 1)")] {
        let deep = format!("{}answer{}", open.repeat(100_000), close.repeat(100_000));
        rejected(ask(&format!("{deep} = 1")).as_bytes(), "1:", "nested more than 64 levels deep");
    }
}

#[test]
fn wide_tuples_and_long_products_to_expand_are_errors() {
    rejected(format!("vector v = ({})\n", chain("1", ",")).as_bytes(), "1:12", "a tuple needs 4 numbers, found 200000");
    rejected(format!("expand {}\n", chain("i", " ")).as_bytes(), "1:8", "an `expand` writes out at most 64 factors");
}

#[test]
fn a_device_that_never_ends_is_refused_at_the_size_limit() {
    let dir = tempfile::tempdir().unwrap();
    let output = quatlesson(dir.path(), &["check", "/dev/zero"]);
    assert_eq!(code(&output), 2);
    assert!(stderr(&output).contains("/dev/zero has more than 16777216 bytes"), "{}", stderr(&output));
}

/// A named pipe in `dir`, fed with `bytes` over and over (or once) by a thread of its own.
fn fifo(dir: &Path, name: &str, bytes: &'static [u8], forever: bool) -> std::path::PathBuf {
    use std::io::Write as _;
    let path = dir.join(name);
    let c_path = std::ffi::CString::new(path.to_str().unwrap()).unwrap();
    // SAFETY: a valid, NUL-terminated path.
    assert_eq!(unsafe { libc::mkfifo(c_path.as_ptr(), 0o644) }, 0, "mkfifo");
    let writer_path = path.clone();
    std::thread::spawn(move || {
        let Ok(mut pipe) = std::fs::OpenOptions::new().write(true).open(writer_path) else { return };
        loop {
            // The reader closing the pipe ends the writing.
            if pipe.write_all(bytes).is_err() || !forever {
                return;
            }
        }
    });
    path
}

#[test]
fn a_pipe_is_read_like_a_file_within_the_size_limit() {
    let dir = tempfile::tempdir().unwrap();
    let good = fifo(dir.path(), "good.lesson", b"frame body\nstep \"Turn\"\nrotate body global x 90deg\n", false);
    let output = quatlesson(dir.path(), &["check", good.to_str().unwrap()]);
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    assert!(stdout(&output).contains("1 step, 0 checks hold"), "{}", stdout(&output));
    let endless = fifo(dir.path(), "endless.lesson", &[b'#'; 4096], true);
    let output = quatlesson(dir.path(), &["check", endless.to_str().unwrap()]);
    assert_eq!(code(&output), 2);
    assert!(stderr(&output).contains("has more than 16777216 bytes"), "{}", stderr(&output));
}

#[test]
fn repetitions_in_every_shape_stop_at_the_limits() {
    // Deep: 100 000 `repeat`s, one inside the other, each once: carried out without recursion.
    let deep = format!("frame f\n{}rotate f global z 1deg\n{}", "repeat 1\n".repeat(100_000), "end\n".repeat(100_000));
    let output = check(deep.as_bytes());
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    // Deep and doubling: would be 2^30 times round, stopped at the limit.
    let doubling = format!("let n = 0\n{}set n = n + 1\n{}", "repeat 2\n".repeat(30), "end\n".repeat(30));
    rejected(doubling.as_bytes(), "", "more than 1000000 statements");
    // A block skipped many times over, with a long body: skipping costs nothing.
    let skipped = format!("frame f\nrepeat 10000\nrepeat 0\n{}end\nend\n", "rotate f global z 1deg\n".repeat(200_000));
    let output = check(skipped.as_bytes());
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    // Flat: the most times round, and past it.
    let flat = "frame f\nrepeat 10000\nrotate f global z 1deg\nend\n";
    assert_eq!(code(&check(flat.as_bytes())), 0);
    rejected(b"frame f\nrepeat 10001\nrotate f global z 1deg\nend\n", "2:8", "from 0 to 10000, not 10001");
    rejected(b"repeat 1e300\nend\n", "1:8", "not a whole number");
    rejected(b"repeat -1\nend\n", "1:8", "not a whole number");
    rejected(b"repeat 2\nlet a = 1\n", "1:1", "has no `end`");
    rejected(b"end\n", "1:1", "`end` without `together` or `repeat`");
}

#[test]
fn many_motions_trace_at_most_the_limit_of_paths() {
    // 6° a turn, two animation frames: traced (a jump of one frame is not).
    let text = "frame f\nrepeat 5000\nrotate f global z 6deg\nend\n";
    let lesson = quatlesson::compile(&quatlesson::source::Source::new("many.lesson", text)).unwrap();
    assert_eq!(lesson.paths.len(), quatlesson::limits::MAX_PATHS);
    // Every motion still plays: the frame turned 5 000 times by 6°.
    let turned = quatlesson::math::quat_from_axis_angle(glam::DVec3::Z, 30_000_f64.to_radians()).unwrap();
    let last = lesson.steps.last().unwrap().frames[0].value;
    assert!(quatlesson::math::rotation_angle_between(last, turned) < 1e-9);
}
