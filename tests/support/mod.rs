//! What the tests share: approximate equality that says by how much, and the real binary.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use glam::{DQuat, DVec3, DVec4};

/// Something with components to compare.
pub trait Components: Copy + std::fmt::Debug {
    /// The components, in a fixed order.
    fn components(self) -> Vec<f64>;
}

impl Components for DVec3 {
    fn components(self) -> Vec<f64> {
        self.to_array().to_vec()
    }
}

impl Components for DQuat {
    fn components(self) -> Vec<f64> {
        DVec4::from(self).to_array().to_vec()
    }
}

impl Components for f64 {
    fn components(self) -> Vec<f64> {
        vec![self]
    }
}

/// The largest component-wise difference.
pub fn max_difference<T: Components>(a: T, b: T) -> f64 {
    a.components().iter().zip(b.components()).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// Asserts `|a − b| ≤ tolerance` in every component, printing both values and the difference.
#[macro_export]
macro_rules! assert_close {
    ($a:expr, $b:expr, $tolerance:expr $(,)?) => {{
        let (a, b) = ($a, $b);
        let difference = $crate::support::max_difference(a, b);
        assert!(
            difference <= $tolerance,
            "assert_close failed\n  left:  {:?}\n  right: {:?}\n  max difference {:e} > tolerance {:e}\n  at {}:{}",
            a,
            b,
            difference,
            $tolerance,
            file!(),
            line!()
        );
    }};
}

/// Asserts that two quaternions are the same rotation: equal up to sign (q and −q rotate
/// every vector alike), printing both and the nearer difference.
#[macro_export]
macro_rules! assert_same_rotation {
    ($a:expr, $b:expr, $tolerance:expr $(,)?) => {{
        let (a, b): (glam::DQuat, glam::DQuat) = ($a, $b);
        let difference = $crate::support::max_difference(a, b).min($crate::support::max_difference(a, -b));
        assert!(
            difference <= $tolerance,
            "assert_same_rotation failed\n  left:  {:?}\n  right: {:?} (or its negative)\n  max difference {:e} > tolerance {:e}",
            a, b, difference, $tolerance
        );
    }};
}

/// The project's folder.
pub fn project() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A path in the project.
pub fn project_path(relative: &str) -> PathBuf {
    project().join(relative)
}

/// How many lessons the course has: the `.lesson` files in `lessons/`.
pub fn course_size() -> usize {
    std::fs::read_dir(project_path("lessons"))
        .unwrap()
        .filter(|entry| entry.as_ref().unwrap().path().extension().is_some_and(|e| e == "lesson"))
        .count()
}

/// Runs the real `quatlesson` binary in `dir`.
pub fn quatlesson(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .output()
        .expect("the binary runs")
}

/// Standard output as text.
pub fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// Standard error as text.
pub fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// The exit code, which must exist (no signal).
pub fn code(output: &Output) -> i32 {
    output.status.code().expect("exited, not killed")
}

/// A fresh temporary folder holding a copy of the given lessons.
pub fn folder_with(lessons: &[(&str, &str)]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("a temporary folder");
    for (name, text) in lessons {
        std::fs::write(dir.path().join(name), text).expect("write a lesson");
    }
    dir
}

/// Whether the tests run as root, for whom file permissions do not stop a write.
pub fn is_root() -> bool {
    // SAFETY: geteuid has no preconditions and cannot fail.
    unsafe { libc::geteuid() == 0 }
}

/// Runs the real `quatlesson` binary in `dir` with files limited to `max_bytes`
/// (`RLIMIT_FSIZE`), as a full disk limits them: a write past it fails with "File too large".
pub fn quatlesson_with_file_limit(dir: &Path, args: &[&str], max_bytes: u64) -> Output {
    use std::os::unix::process::CommandExt as _;
    let mut command = Command::new(env!("CARGO_BIN_EXE_quatlesson"));
    command.args(args).current_dir(dir).env("NO_COLOR", "1");
    // SAFETY: between fork and exec the child only calls `signal` and `setrlimit`, which are
    // async-signal-safe, on values of its own.
    unsafe {
        command.pre_exec(move || {
            // Past the limit the kernel sends SIGXFSZ, which would kill the child: ignored, the
            // write returns EFBIG instead, as a full disk's returns ENOSPC.
            libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
            let limit = libc::rlimit { rlim_cur: max_bytes, rlim_max: max_bytes };
            if libc::setrlimit(libc::RLIMIT_FSIZE, &limit) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    command.output().expect("the binary runs")
}

/// The official Rerun command-line tool, for the tests that compare with it: `$RERUN_CLI`, or
/// `rerun` on the `PATH`. `.ci/run` installs it; these tests are `#[ignore]`d without it.
pub fn rerun_cli() -> PathBuf {
    if let Some(path) = std::env::var_os("RERUN_CLI") {
        return PathBuf::from(path);
    }
    std::env::var_os("PATH")
        .and_then(|paths| std::env::split_paths(&paths).map(|dir| dir.join("rerun")).find(|p| p.is_file()))
        .expect("this test needs the official Rerun CLI (pip install rerun-sdk==0.36.3): set RERUN_CLI or put `rerun` on the PATH")
}

/// xorshift64*: small, seedable, the same everywhere.
pub struct Rng(pub u64);

impl Rng {
    /// The next number.
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// A number in `0..n`.
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }

    /// True one time in `n`.
    pub fn one_in(&mut self, n: usize) -> bool {
        self.below(n) == 0
    }

    /// One of `items`.
    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }

    /// A number in `[low, high)`.
    pub fn between(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Everything a lesson goes through, short of writing a file: parse, evaluate, values as text
/// and JSON, each step's narration rendered for the terminal, and (when `record` is set and the
/// lesson is not too long) the recording, whole and cut at a step.
pub fn exercise(bytes: &[u8], record: bool) -> bool {
    let source = quatlesson::source::Source::from_bytes("fuzz.lesson", bytes);
    match quatlesson::compile(&source) {
        Ok(lesson) => {
            let _ = quatlesson::output::values::text(&lesson);
            let _ = quatlesson::output::values::json(&lesson);
            for index in 0..lesson.steps.len() {
                let markdown = quatlesson::output::narration::markdown(&lesson, index);
                let _ = quatlesson::interactive::terminal::render(&markdown, 80, false);
            }
            if record && lesson.ticks <= 20_000 {
                let pace = quatlesson::output::timing::Pace::default();
                let (rec, _storage) = rerun::RecordingStreamBuilder::new("fuzz").memory().unwrap();
                quatlesson::output::recording::send_lesson(&lesson, &rec, pace).unwrap();
                let cut = lesson.clone().until_step(lesson.last_step() / 2);
                quatlesson::output::recording::send_lesson(&cut, &rec, pace).unwrap();
            }
            true
        }
        Err(errors) => {
            let _ = errors.render(false);
            false
        }
    }
}

/// A free port on 127.0.0.1, for a server a test starts.
#[must_use]
pub fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port()
}

/// Waits, a minute at most, until something listens at `port` on 127.0.0.1.
pub fn wait_for_port(port: u16) {
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(std::time::Instant::now() < deadline, "nothing listens at {port}");
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
}

/// `quatlesson play LESSON --web` on a free port, run from the project in a terminal of its
/// own (without one it prints every step and exits), listening; keys are typed into `keys`.
pub struct PlayWeb {
    /// The process.
    pub child: Box<dyn portable_pty::Child + Send + Sync>,
    /// Its terminal's keyboard.
    pub keys: Box<dyn std::io::Write + Send>,
    /// The page's port.
    pub port: u16,
}

impl PlayWeb {
    /// Starts presenting `lesson`, with `args` after `--web --port P`.
    #[must_use]
    pub fn start(lesson: &str, args: &[&str]) -> Self {
        use portable_pty::{CommandBuilder, PtySize, native_pty_system};
        let port = free_port();
        let pair =
            native_pty_system().openpty(PtySize { rows: 40, cols: 120, pixel_width: 0, pixel_height: 0 }).unwrap();
        let mut command = CommandBuilder::new(env!("CARGO_BIN_EXE_quatlesson"));
        command.args(["play", lesson, "--web", "--port", &port.to_string()]);
        command.args(args);
        command.cwd(project());
        command.env("NO_COLOR", "1");
        let child = pair.slave.spawn_command(command).unwrap();
        drop(pair.slave);
        let mut reader = pair.master.try_clone_reader().unwrap();
        std::thread::spawn(move || std::io::copy(&mut reader, &mut std::io::sink()));
        let keys = pair.master.take_writer().unwrap();
        wait_for_port(port);
        Self { child, keys, port }
    }

    /// Types `keys`.
    pub fn press(&mut self, keys: &[u8]) {
        self.keys.write_all(keys).unwrap();
    }

    /// Quits, as the presenter would.
    pub fn quit(mut self) {
        self.press(b"q");
        let _ = self.child.wait();
    }
}

/// `quatlesson serve ARGS` on a free port, run in `dir`, listening, until dropped.
pub struct Served {
    /// The process.
    pub child: std::process::Child,
    /// Its port.
    pub port: u16,
}

impl Served {
    /// Starts serving, and waits until it listens.
    #[must_use]
    pub fn start(dir: &Path, args: &[&str]) -> Self {
        let port = free_port();
        let child = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
            .arg("serve")
            .args(args)
            .args(["--port", &port.to_string()])
            .current_dir(dir)
            .env("NO_COLOR", "1")
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        wait_for_port(port);
        Self { child, port }
    }

    /// The address of `path` on it.
    #[must_use]
    pub fn url(&self, path: &str) -> String {
        format!("http://127.0.0.1:{}/{path}", self.port)
    }
}

impl Drop for Served {
    fn drop(&mut self) {
        stop(&mut self.child);
    }
}

/// Stops a `serve` or `play` as `kill` or Ctrl-C would (SIGTERM), so that it removes the folder
/// it serves from, and waits for it; one still running after ten seconds is killed outright. A
/// server killed outright leaves its folder (about 80 MB) behind.
pub fn stop(child: &mut std::process::Child) {
    // One already reaped must not be signalled: its pid may be another process's by now.
    if child.try_wait().ok().flatten().is_some() {
        return;
    }
    let pid = libc::pid_t::try_from(child.id()).expect("a pid");
    // SAFETY: kill with a pid and a signal number touches no memory of ours.
    unsafe { libc::kill(pid, libc::SIGTERM) };
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(10);
    while child.try_wait().ok().flatten().is_none() {
        if std::time::Instant::now() > deadline {
            let _ = child.kill();
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let _ = child.wait();
}

/// A watchdog for the fuzzers: an input still running after [`Watchdog::LIMIT`] is a hang. It
/// is kept in `target/fuzz-failures` as `NAME.lesson` and the test process ends, failed. The
/// limit is far above any honest input (the slowest take well under a second), so a busy
/// machine does not fail the run; speed is measured in the benches.
pub struct Watchdog {
    current: std::sync::Arc<std::sync::Mutex<Option<Watched>>>,
}

/// The input being watched: its name, its bytes and when it began.
type Watched = (String, Vec<u8>, std::time::Instant);

impl Watchdog {
    /// How long an input may run.
    pub const LIMIT: std::time::Duration = std::time::Duration::from_secs(120);

    /// Starts watching.
    pub fn start() -> Self {
        let current = std::sync::Arc::new(std::sync::Mutex::new(None::<Watched>));
        let watched = std::sync::Arc::clone(&current);
        std::thread::spawn(move || {
            loop {
                std::thread::sleep(std::time::Duration::from_secs(1));
                // The fuzzer is done when only this thread holds the input: it stops watching.
                if std::sync::Arc::strong_count(&watched) == 1 {
                    return;
                }
                if let Some((name, input, began)) = &*watched.lock().unwrap()
                    && began.elapsed() > Self::LIMIT
                {
                    let dir = project_path("target/fuzz-failures");
                    std::fs::create_dir_all(&dir).unwrap();
                    let path = dir.join(format!("hang-{name}.lesson"));
                    std::fs::write(&path, input).unwrap();
                    eprintln!("input {name} has run for {:?}: kept as {}", Self::LIMIT, path.display());
                    std::process::exit(3);
                }
            }
        });
        Self { current }
    }

    /// Watches `input`, called `name`, from now until the next, or until the watchdog is dropped.
    pub fn watch(&self, name: String, input: &[u8]) {
        *self.current.lock().unwrap() = Some((name, input.to_vec(), std::time::Instant::now()));
    }
}
