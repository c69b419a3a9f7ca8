//! `play` in a pseudo-terminal, as a presenter drives it: keys act at once, even while a
//! step's animation plays.

use std::io::{Read as _, Write as _};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use portable_pty::{Child, CommandBuilder, PtySize, native_pty_system};

use crate::support::project;

const RIGHT: &[u8] = b"\x1b[C";
const LEFT: &[u8] = b"\x1b[D";

/// A `play` session in a pseudo-terminal, each rotation taking a minute, so an animation can
/// only end early if a key ends it.
struct Session {
    child: Box<dyn Child + Send + Sync>,
    keys: Box<dyn std::io::Write + Send>,
    screen: Arc<Mutex<Vec<u8>>>,
    /// How much of the screen's output has been looked at.
    seen: usize,
    saved: PathBuf,
}

impl Session {
    fn start(dir: &Path) -> Self {
        let pair = native_pty_system()
            .openpty(PtySize { rows: 40, cols: 120, pixel_width: 0, pixel_height: 0 })
            .expect("a pseudo-terminal");
        let saved = dir.join("session.rrd");
        let mut command = CommandBuilder::new(env!("CARGO_BIN_EXE_quatlesson"));
        command.args(["play", "lessons/06-worked-example.lesson", "--seconds-per-rotation", "60", "--save"]);
        command.arg(&saved);
        command.cwd(project());
        command.env("NO_COLOR", "1");
        command.env("TERM", "xterm");
        let child = pair.slave.spawn_command(command).expect("play starts");
        drop(pair.slave);
        let mut reader = pair.master.try_clone_reader().unwrap();
        let keys = pair.master.take_writer().unwrap();
        let screen = Arc::new(Mutex::new(Vec::new()));
        let into = Arc::clone(&screen);
        std::thread::spawn(move || {
            // Keeps the master open as long as the child writes.
            let _master = pair.master;
            let mut buffer = [0; 4096];
            while let Ok(n) = reader.read(&mut buffer) {
                if n == 0 {
                    break;
                }
                into.lock().unwrap().extend_from_slice(&buffer[..n]);
            }
        });
        Self { child, keys, screen, seen: 0, saved }
    }

    fn press(&mut self, key: &[u8]) {
        self.keys.write_all(key).unwrap();
        self.keys.flush().unwrap();
    }

    /// Waits until the screen shows `text` after what was seen so far.
    fn expect(&mut self, text: &str, within: Duration) {
        let deadline = Instant::now() + within;
        loop {
            {
                let screen = self.screen.lock().unwrap();
                let new = &screen[self.seen..];
                if let Some(at) = new.windows(text.len()).position(|w| w == text.as_bytes()) {
                    self.seen += at + text.len();
                    return;
                }
                assert!(
                    Instant::now() < deadline,
                    "the screen did not show {text:?} within {within:?}; it showed\n{}",
                    String::from_utf8_lossy(new)
                );
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// Waits for the session to end, and returns its exit code.
    fn ended(&mut self, within: Duration) -> u32 {
        let deadline = Instant::now() + within;
        loop {
            if let Some(status) = self.child.try_wait().unwrap() {
                return status.exit_code();
            }
            assert!(Instant::now() < deadline, "play did not end within {within:?}");
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        let _ = self.child.kill();
    }
}

/// Far less than the minute an animation takes.
const AT_ONCE: Duration = Duration::from_secs(10);

#[test]
fn the_first_right_arrow_finishes_the_animation_and_a_second_goes_on() {
    let dir = tempfile::tempdir().unwrap();
    let mut session = Session::start(dir.path());
    session.expect("step 0 of 7", Duration::from_secs(30));
    session.press(b"\r");
    session.expect("step 1 of 7 · → finish", AT_ONCE);
    std::thread::sleep(Duration::from_millis(300));
    session.press(RIGHT);
    session.expect("step 1 of 7 · Enter/→ next", AT_ONCE);
    session.press(RIGHT);
    session.expect("step 2 of 7", AT_ONCE);
    session.press(LEFT);
    session.expect("step 1 of 7", AT_ONCE);
    session.press(b"q");
    assert_eq!(session.ended(AT_ONCE), 0);
    let chunks = crate::recording::read_rrd_leniently(&session.saved);
    // Step 2 carried on from step 1, shown whole; going back to step 1 cleared the scene and sent
    // its state again.
    let clears = chunks.iter().filter(|c| c.entity_path().to_string() == "/world/frames").count();
    assert_eq!(clears, 2, "cleared at the start and on going back");
    // The saved session shows v turned the whole way, (0, 1, 0) onto Z.
    let v: rerun::components::Vector3D =
        crate::recording::last_value(&chunks, "/world/vectors/v", rerun::Arrows3D::descriptor_vectors().component);
    crate::assert_close!(glam::DVec3::new(v.0.0[0].into(), v.0.0[1].into(), v.0.0[2].into()), glam::DVec3::Z, 1e-6);
    crate::recording::verify(&session.saved);
}

#[test]
fn left_arrow_and_q_act_during_an_animation() {
    let dir = tempfile::tempdir().unwrap();
    let mut session = Session::start(dir.path());
    session.expect("step 0 of 7", Duration::from_secs(30));
    session.press(b"\r");
    session.expect("step 1 of 7 · → finish", AT_ONCE);
    session.press(LEFT);
    session.expect("step 0 of 7", AT_ONCE);
    session.press(b"\r");
    session.expect("step 1 of 7 · → finish", AT_ONCE);
    session.press(b"q");
    assert_eq!(session.ended(AT_ONCE), 0);
    crate::recording::verify(&session.saved);
}

#[test]
fn ctrl_c_during_an_animation_quits_at_once_and_saves_the_session() {
    let dir = tempfile::tempdir().unwrap();
    let mut session = Session::start(dir.path());
    session.expect("step 0 of 7", Duration::from_secs(30));
    session.press(b"\r");
    session.expect("step 1 of 7 · → finish", AT_ONCE);
    session.press(b"\x03");
    assert_eq!(session.ended(AT_ONCE), 130);
    crate::recording::verify(&session.saved);
}
